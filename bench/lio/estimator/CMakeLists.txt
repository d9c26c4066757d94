# The estimator part of `slopenav bench lio`: the LIO on simulated flights (also used by the LIO's
# simulator test).
add_library(slopenav_bench_lio_estimator STATIC lio_sim_flight.cpp lio_bench_flights.cpp bench_lio_estimator.cpp)
add_library(slopenav::bench_lio_estimator ALIAS slopenav_bench_lio_estimator)
target_include_directories(slopenav_bench_lio_estimator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slopenav_bench_lio_estimator PUBLIC slopenav::lio slopenav::sim slopenav::eval nlohmann_json::nlohmann_json
                      PRIVATE spdlog::spdlog)
slopenav_target_defaults(slopenav_bench_lio_estimator)
