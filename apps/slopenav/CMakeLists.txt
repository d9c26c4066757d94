add_executable(slopenav main.cpp)
target_link_libraries(slopenav PRIVATE slopenav::common slopenav::msgs CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(slopenav PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}"
                                            SLOPENAV_WEB_DIR="${SLOPENAV_WEB_DIR}")
target_link_libraries(slopenav PRIVATE slopenav::bench_sim)
slopenav_target_defaults(slopenav)
