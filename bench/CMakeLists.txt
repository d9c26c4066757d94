# One benchmark library per subject (bench/<subject>/), each providing the `slopenav bench
# <subject>` subcommand.
add_library(slopenav_bench_common INTERFACE)
add_library(slopenav::bench_common ALIAS slopenav_bench_common)
target_include_directories(slopenav_bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(slopenav_bench_common INTERFACE nlohmann_json::nlohmann_json)

foreach(subject sim map plan lio)
  add_subdirectory(${subject})
endforeach()
