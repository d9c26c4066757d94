slopenav_module(msgs
  SOURCES mid360_pattern.cpp registered_frame.cpp
  DEPS slopenav::common)
