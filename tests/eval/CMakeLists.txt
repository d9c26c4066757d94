slopenav_test(test_eval
  SOURCES test_truth_registration.cpp test_metrics.cpp test_flight.cpp test_campaign.cpp test_baseline_assistant.cpp test_closed_loop.cpp
  DEPS slopenav::eval)
# The simulator tests' scenario helpers (header-only).
target_include_directories(test_eval PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)

# The flight report in a real headless browser (Debian's Chromium through playwright-core):
# a short assisted flight, then the page must load offline without console errors and draw.
add_test(NAME ReportRendersInChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_report.sh $<TARGET_FILE:slopenav> ${PROJECT_SOURCE_DIR}/web
                 ${CMAKE_CURRENT_BINARY_DIR}/report_check)
set_tests_properties(ReportRendersInChromium PROPERTIES TIMEOUT 600)

# Every `slopenav bench` subject on a short workload: it runs and prints the issues' figures.
if(SLOPENAV_BUILD_BENCH)
  add_test(NAME BenchCommandsPrintTheirFigures
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.sh $<TARGET_FILE:slopenav> ${CMAKE_CURRENT_BINARY_DIR}/bench_check)
  set_tests_properties(BenchCommandsPrintTheirFigures PROPERTIES TIMEOUT 600)
endif()

# Same seed, same bytes: every file `slopenav sim` writes, across two runs.
add_test(NAME SimRecordingIsByteIdenticalForTheSameSeed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sim_determinism.sh $<TARGET_FILE:slopenav>
                 ${CMAKE_CURRENT_BINARY_DIR}/sim_determinism_check)
set_tests_properties(SimRecordingIsByteIdenticalForTheSameSeed PROPERTIES TIMEOUT 300)

# Bad input to the program (numbers, outputs, scenario files, a failing campaign flight, a start
# inside a box): a clear message and a non-zero exit before any flight.
add_test(NAME BadInputIsRefusedBeforeAnyFlight
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.sh $<TARGET_FILE:slopenav> ${SLOPENAV_CONFIG_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bad_input_check)
set_tests_properties(BadInputIsRefusedBeforeAnyFlight PROPERTIES TIMEOUT 300)
