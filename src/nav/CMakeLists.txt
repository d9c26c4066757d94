slopenav_module(nav
  SOURCES nav_config.cpp fallback_cause.cpp navigation_stack.cpp
  DEPS slopenav::lio slopenav::mapping slopenav::planning slopenav::control)
