# The kd-tree part of `slopenav bench lio`: our incremental kd-tree against nanoflann (header-only).
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
add_library(slopenav_bench_kdtree STATIC kdtree_bench.cpp)
add_library(slopenav::bench_kdtree ALIAS slopenav_bench_kdtree)
target_include_directories(slopenav_bench_kdtree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(slopenav_bench_kdtree SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(slopenav_bench_kdtree PUBLIC slopenav::kdtree nlohmann_json::nlohmann_json PRIVATE spdlog::spdlog)
slopenav_target_defaults(slopenav_bench_kdtree)
