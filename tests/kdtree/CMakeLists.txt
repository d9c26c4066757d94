slopenav_test(test_kdtree
  SOURCES test_kdtree_search.cpp test_kdtree_structure.cpp test_kdtree_downsampling.cpp
  DEPS slopenav::kdtree)
