# The installed core used from a project of its own: install into a temporary prefix, then
# configure, build and run tests/install/consumer against it.
add_test(NAME InstalledCoreBuildsAndFliesInAConsumerProject
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/install_check ${CMAKE_CXX_COMPILER})
set_tests_properties(InstalledCoreBuildsAndFliesInAConsumerProject PROPERTIES TIMEOUT 600 LABELS tooling)
