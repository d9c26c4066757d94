# Common compile settings for every slopenav target: warnings on, and optional sanitizers.
function(slopenav_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SLOPENAV_SANITIZE_THREAD)
    target_compile_options(${target} PRIVATE -fsanitize=thread -g)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# slopenav_module(name SOURCES ... DEPS ...): one static library per module. Its public headers live
# in src/<name>/include/slopenav/<name>/ and are seen only by the targets that link the module, so
# an include of a module one does not depend on fails to build.
function(slopenav_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(slopenav_${name} STATIC ${ARG_SOURCES})
  add_library(slopenav::${name} ALIAS slopenav_${name})
  target_include_directories(slopenav_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(slopenav_${name} PUBLIC ${ARG_DEPS})
  slopenav_target_defaults(slopenav_${name})
endfunction()

# slopenav_test(name SOURCES ... DEPS ...): one GoogleTest executable registered with CTest.
function(slopenav_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}"
                                             SLOPENAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  slopenav_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
