# `slopenav bench lio`: the kd-tree against nanoflann, and the estimator on simulated flights.
foreach(part kdtree estimator)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The command itself: both parts in one run, one JSON object.
add_library(slopenav_bench_lio STATIC bench_lio.cpp)
add_library(slopenav::bench_lio ALIAS slopenav_bench_lio)
target_include_directories(slopenav_bench_lio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slopenav_bench_lio PUBLIC CLI11::CLI11
                      PRIVATE slopenav::bench_common slopenav::cli slopenav::bench_lio_estimator slopenav::bench_kdtree nlohmann_json::nlohmann_json spdlog::spdlog)
slopenav_target_defaults(slopenav_bench_lio)
