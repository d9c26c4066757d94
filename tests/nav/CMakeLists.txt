# The stack's tests fly the simulator (eval's closed loop).
if(SLOPENAV_BUILD_SIM)
  slopenav_test(test_nav
    SOURCES test_nav_config.cpp test_navigation_stack_inputs.cpp test_navigation_stack.cpp
    DEPS slopenav::nav slopenav::eval)
  # The simulator tests' scenario helpers (header-only).
  target_include_directories(test_nav PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
endif()
