slopenav_test(test_nav
  SOURCES test_navigation_stack.cpp test_truth_registration.cpp
  DEPS slopenav::nav slopenav::sim)
