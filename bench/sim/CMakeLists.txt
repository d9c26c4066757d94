# `slopenav bench sim`: LiDAR simulation and Embree ray-casting throughput, pattern coverage, and
# the whole simulator's realtime factor.
add_library(slopenav_bench_sim STATIC bench_sim.cpp)
add_library(slopenav::bench_sim ALIAS slopenav_bench_sim)
target_include_directories(slopenav_bench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slopenav_bench_sim PRIVATE slopenav::bench_common slopenav::cli PUBLIC slopenav::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE spdlog::spdlog)
target_compile_definitions(slopenav_bench_sim PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}")
slopenav_target_defaults(slopenav_bench_sim)
