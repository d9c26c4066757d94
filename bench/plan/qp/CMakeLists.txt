# The QP part of `slopenav bench plan`: our ADMM solver on the MPC's QPs of a simulated approach,
# warm-started, rebuilt every tick, and against Ipopt (peer and oracle).
add_library(slopenav_bench_qp STATIC qp_bench.cpp)
add_library(slopenav::bench_qp ALIAS slopenav_bench_qp)
target_include_directories(slopenav_bench_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slopenav_bench_qp PUBLIC slopenav::control nlohmann_json::nlohmann_json
                      PRIVATE slopenav::qp_reference spdlog::spdlog)
slopenav_target_defaults(slopenav_bench_qp)
