# `slopenav bench lio`: the kd-tree against nanoflann, and the estimator on simulated flights.
foreach(part kdtree)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
