slopenav_module(control
  SOURCES triple_integrator.cpp mpc_problem.cpp reference_sampler.cpp braking_profile.cpp brake_law.cpp flatness.cpp
          controller_config.cpp mpc_controller.cpp
  DEPS slopenav::common slopenav::msgs slopenav::qp)
