# `slopenav bench map`: the occupancy map against OctoMap on the same frames.
add_library(slopenav_bench_map STATIC bench_map.cpp map_benchmark.cpp simulated_flight.cpp synthetic_flight.cpp)
add_library(slopenav::bench_map ALIAS slopenav_bench_map)
target_include_directories(slopenav_bench_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(slopenav_bench_map PRIVATE slopenav::bench_common slopenav::cli PUBLIC slopenav::mapping CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE slopenav::sim slopenav::eval ${OCTOMAP_LIBRARIES} spdlog::spdlog)
target_compile_definitions(slopenav_bench_map PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}")
slopenav_target_defaults(slopenav_bench_map)
