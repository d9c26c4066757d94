slopenav_test(test_sim
  SOURCES test_scenario.cpp test_scenario_geometry.cpp test_simulator.cpp test_recording.cpp
  DEPS slopenav::sim)
