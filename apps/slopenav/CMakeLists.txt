add_executable(slopenav main.cpp cmd_scenarios.cpp cmd_sim.cpp cmd_fly.cpp cmd_experiments.cpp cmd_campaign.cpp)
target_link_libraries(slopenav PRIVATE slopenav::eval slopenav::cli CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(slopenav PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}"
                                            SLOPENAV_WEB_DIR="${SLOPENAV_WEB_DIR}")
target_link_libraries(slopenav PRIVATE slopenav::bench_map)
target_link_libraries(slopenav PRIVATE slopenav::bench_sim)
target_link_libraries(slopenav PRIVATE slopenav::bench_lio)
target_link_libraries(slopenav PRIVATE slopenav::bench_plan)
slopenav_target_defaults(slopenav)
