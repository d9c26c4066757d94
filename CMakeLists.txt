cmake_minimum_required(VERSION 3.22)
project(slopenav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SLOPENAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SLOPENAV_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

include(cmake/slopenav_module.cmake)

# The configuration shipped with the project; every program can be pointed elsewhere with --config.
set(SLOPENAV_CONFIG_DIR "${CMAKE_SOURCE_DIR}/config")
set(SLOPENAV_WEB_DIR "${CMAKE_SOURCE_DIR}/web")

# Modules in dependency order.
set(SLOPENAV_MODULES common cli msgs world vehicle sim mapping planning qp control kdtree lio nav eval)
foreach(module IN LISTS SLOPENAV_MODULES)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(bench)
add_subdirectory(apps/slopenav)

if(SLOPENAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
