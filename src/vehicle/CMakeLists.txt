slopenav_module(vehicle
  SOURCES quadrotor_params.cpp quadrotor.cpp mixer.cpp rate_autopilot.cpp
          imu_model.cpp wind_model.cpp battery.cpp gimbal.cpp manual_flight_controller.cpp
          pilot_script.cpp pilot_emulator.cpp vehicle_config.cpp
  DEPS slopenav::common slopenav::msgs)
