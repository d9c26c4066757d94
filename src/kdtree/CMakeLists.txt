slopenav_module(kdtree
  SOURCES incremental_kdtree.cpp
  DEPS slopenav::common)
