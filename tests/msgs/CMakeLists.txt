slopenav_test(test_msgs
  SOURCES test_mid360_pattern.cpp test_registered_frame.cpp
  DEPS slopenav::msgs)
