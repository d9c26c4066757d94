# The ROS 1 packages of the adapter (Debian's ROS 1, found through their CMake configs: Debian's
# `pkg-config rosbag` is broken, its pluginlib being the ROS 2 build). Those configs run a Python
# step with whatever python3 comes first on PATH, and gencpp needs the system's Python with its
# genmsg: both use SLOPENAV_ROS_PYTHON.
set(SLOPENAV_ROS_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python that runs ROS 1's CMake steps and gencpp")
set(Python3_EXECUTABLE ${SLOPENAV_ROS_PYTHON})
set(PYTHON_EXECUTABLE ${SLOPENAV_ROS_PYTHON})

set(SLOPENAV_ROS_PACKAGES roscpp rosbag_storage std_msgs geometry_msgs sensor_msgs nav_msgs
                          visualization_msgs tf2_msgs rosgraph_msgs)
set(_slopenav_ros_found_vars)
foreach(package ${SLOPENAV_ROS_PACKAGES})
  find_package(${package} QUIET)
  list(APPEND _slopenav_ros_found_vars ${package}_FOUND)
endforeach()
# gencpp's generator, run directly (its CMake config would pull in catkin's whole environment).
find_file(SLOPENAV_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(SLOPENAV_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
# The message definitions of the standard packages the adapter uses (Debian's ros-*-msgs).
set(SLOPENAV_ROS_SHARE /usr/share CACHE PATH "Where ROS 1's <package>/msg/*.msg definitions are")
set(SLOPENAV_ROS_MESSAGE_PACKAGES std_msgs actionlib_msgs geometry_msgs sensor_msgs nav_msgs visualization_msgs tf2_msgs
                                  rosgraph_msgs)
find_path(SLOPENAV_STD_MSGS_DIR Header.msg PATHS ${SLOPENAV_ROS_SHARE}/std_msgs/msg NO_DEFAULT_PATH)
find_path(SLOPENAV_GEOMETRY_MSGS_DIR Vector3.msg PATHS ${SLOPENAV_ROS_SHARE}/geometry_msgs/msg NO_DEFAULT_PATH)
if(EXISTS ${SLOPENAV_ROS_PYTHON})
  set(_slopenav_ros_python_found ON)
else()
  set(_slopenav_ros_python_found OFF)
endif()
slopenav_part(SLOPENAV_BUILD_ROS "Build the ROS 1 adapter: slopenav_node, the simulator node, replay and bag recording"
              SLOPENAV_BUILD_SIM _slopenav_ros_python_found SLOPENAV_GENCPP SLOPENAV_GENCPP_TEMPLATES
              SLOPENAV_STD_MSGS_DIR SLOPENAV_GEOMETRY_MSGS_DIR ${_slopenav_ros_found_vars})
if(SLOPENAV_BUILD_ROS)
  if(NOT SLOPENAV_BUILD_SIM)
    message(FATAL_ERROR "SLOPENAV_BUILD_ROS needs SLOPENAV_BUILD_SIM (replay writes the flight report)")
  endif()
  foreach(package ${SLOPENAV_ROS_PACKAGES})
    find_package(${package} REQUIRED)
  endforeach()
  foreach(var SLOPENAV_GENCPP SLOPENAV_GENCPP_TEMPLATES SLOPENAV_STD_MSGS_DIR SLOPENAV_GEOMETRY_MSGS_DIR)
    if(NOT ${var})
      message(FATAL_ERROR "SLOPENAV_BUILD_ROS: ${var} not found (Debian packages python3-gencpp, ros-std-msgs, ros-geometry-msgs)")
    endif()
  endforeach()
  # One imported target for all of ROS 1's include folders and libraries the adapter uses.
  add_library(slopenav_ros1 INTERFACE)
  foreach(package ${SLOPENAV_ROS_PACKAGES})
    target_include_directories(slopenav_ros1 SYSTEM INTERFACE ${${package}_INCLUDE_DIRS})
    target_link_libraries(slopenav_ros1 INTERFACE ${${package}_LIBRARIES})
  endforeach()
endif()
