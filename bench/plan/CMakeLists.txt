# `slopenav bench plan`: the frontend (path search, corridor) and the backend (QP) timings.
foreach(part frontend qp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The command itself: the flight's problems through both parts, one JSON object.
add_library(slopenav_bench_plan STATIC bench_plan.cpp)
add_library(slopenav::bench_plan ALIAS slopenav_bench_plan)
target_include_directories(slopenav_bench_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slopenav_bench_plan PUBLIC CLI11::CLI11
                      PRIVATE slopenav::bench_common slopenav::cli slopenav_bench_plan_frontend slopenav::bench_qp slopenav::eval nlohmann_json::nlohmann_json
                              spdlog::spdlog)
slopenav_target_defaults(slopenav_bench_plan)
