# The ROS 1 programs: slopenav_node (the stack on the drone) and slopenav_sim_node (the simulator
# over ROS, for software in the loop). Both publish and subscribe, so both are C++17 and see only
# slopenav/ros/transport.hpp (ROS 1's serialization does not compile as C++20).
foreach(program slopenav_node slopenav_sim_node)
  add_executable(${program} ${program}.cpp)
  set_target_properties(${program} PROPERTIES CXX_STANDARD 17)
  target_link_libraries(${program} PRIVATE slopenav::ros_ports)
  target_compile_definitions(${program} PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}")
  slopenav_target_defaults(${program})
endforeach()
