set(report_template ${PROJECT_SOURCE_DIR}/web/report.html)
set(report_source ${CMAKE_CURRENT_BINARY_DIR}/report_template.cpp)
add_custom_command(
  OUTPUT ${report_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${report_template} -DOUTPUT=${report_source}
          -DNAMESPACE=slopenav::eval -DSYMBOL=kReportTemplate -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${report_template} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the flight report template")

slopenav_module(eval
  SOURCES truth_registration.cpp assistant.cpp baseline_assistant.cpp closed_loop.cpp metrics.cpp voxel_cloud.cpp report.cpp flight.cpp experiments.cpp campaign.cpp ${report_source}
  DEPS slopenav::sim slopenav::nav nlohmann_json::nlohmann_json spdlog::spdlog)
