slopenav_module(nav
  SOURCES nav_config.cpp truth_registration.cpp navigation_stack.cpp
  DEPS slopenav::lio slopenav::mapping slopenav::planning slopenav::control)
