slopenav_test(test_vehicle
  SOURCES test_quadrotor.cpp test_rate_autopilot.cpp test_imu_model.cpp test_wind_model.cpp
          test_battery.cpp test_gimbal.cpp test_manual_flight.cpp
          test_pilot.cpp test_vehicle_config.cpp
  DEPS slopenav::vehicle)
