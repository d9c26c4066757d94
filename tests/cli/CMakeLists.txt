slopenav_test(test_cli
  SOURCES test_options.cpp
  DEPS slopenav::cli)
