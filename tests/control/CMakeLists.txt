slopenav_test(test_control
  SOURCES test_triple_integrator.cpp test_mpc_problem.cpp test_reference_sampler.cpp test_flatness.cpp test_brake_law.cpp
          test_mpc_controller.cpp test_fallbacks.cpp
  DEPS slopenav::control)
# Replaces malloc to count allocations, so it runs in an executable of its own.
slopenav_test(test_control_allocation
  SOURCES test_control_allocation.cpp
  DEPS slopenav::control)
# The controller flying the real vehicle model (quadrotor dynamics and rate autopilot), part of
# the simulator.
if(SLOPENAV_BUILD_SIM)
  slopenav_test(test_control_closed_loop
    SOURCES test_closed_loop.cpp
    DEPS slopenav::control slopenav::vehicle)
endif()
