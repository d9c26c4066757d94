slopenav_module(cli
  SOURCES options.cpp
  DEPS slopenav::common CLI11::CLI11 fmt::fmt)
