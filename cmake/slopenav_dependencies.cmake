# The dependencies of each part of slopenav, and the options that choose the parts.
#
#   core (always): common msgs mapping planning qp control kdtree lio nav
#                  Eigen 3.4, yaml-cpp, fmt, Threads
#   SLOPENAV_BUILD_SIM:   world vehicle sim eval and the `slopenav` program
#                         + Embree 3, nlohmann_json, CLI11, spdlog
#   SLOPENAV_BUILD_BENCH: the benchmarks' peers (needs SIM) + OctoMap, nanoflann, Ipopt
#   SLOPENAV_BUILD_ROS:   the ROS 1 adapter, its node, the simulator node and the bag commands
#                         (needs SIM) + roscpp, rosbag_storage, the message packages, gencpp
# Each option defaults to ON when its dependencies are found; set to ON, a missing dependency is
# an error naming it.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# slopenav_part(OPTION DOC FOUND_VAR...): declares OPTION, ON by default when every FOUND_VAR is true.
macro(slopenav_part option doc)
  set(_slopenav_found ON)
  foreach(_var ${ARGN})
    if(NOT ${_var})
      set(_slopenav_found OFF)
    endif()
  endforeach()
  option(${option} "${doc}" ${_slopenav_found})
endmacro()

find_package(embree 3 QUIET)
find_package(nlohmann_json 3 QUIET)
find_package(CLI11 QUIET)
find_package(spdlog QUIET)
slopenav_part(SLOPENAV_BUILD_SIM "Build the simulator, the evaluation and the slopenav program"
              embree_FOUND nlohmann_json_FOUND CLI11_FOUND spdlog_FOUND)
if(SLOPENAV_BUILD_SIM)
  find_package(embree 3 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(spdlog REQUIRED)
endif()

find_package(octomap QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
slopenav_part(SLOPENAV_BUILD_BENCH "Build the benchmarks and their peers (OctoMap, nanoflann, Ipopt)"
              SLOPENAV_BUILD_SIM octomap_FOUND IPOPT_FOUND NANOFLANN_INCLUDE_DIR)
if(SLOPENAV_BUILD_BENCH)
  if(NOT SLOPENAV_BUILD_SIM)
    message(FATAL_ERROR "SLOPENAV_BUILD_BENCH needs SLOPENAV_BUILD_SIM (the benchmarks fly the simulator)")
  endif()
  find_package(octomap REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
endif()

include(${CMAKE_CURRENT_LIST_DIR}/slopenav_ros_dependencies.cmake)
