slopenav_test(test_lio
  SOURCES synthetic_world.cpp test_state_and_propagation.cpp test_initialisation.cpp test_undistortion.cpp
          test_registration_parts.cpp test_tum_and_config.cpp test_lio_flight.cpp
  DEPS slopenav::lio)
