# Frontend timings for `slopenav bench plan` (plan_frontend_bench.hpp). The synthetic flight's map
# is the planner tests' dense grid (tests/planning/dense_grid_map.hpp, header-only).
add_library(slopenav_bench_plan_frontend STATIC plan_frontend_bench.cpp synthetic_flight.cpp)
target_include_directories(slopenav_bench_plan_frontend
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
target_link_libraries(slopenav_bench_plan_frontend PUBLIC slopenav::planning nlohmann_json::nlohmann_json)
slopenav_target_defaults(slopenav_bench_plan_frontend)
