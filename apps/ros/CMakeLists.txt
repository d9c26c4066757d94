# The ROS 1 programs: slopenav_node (the stack on the drone) and slopenav_sim_node (the simulator
# over ROS, for software in the loop).
add_executable(slopenav_node slopenav_node.cpp)
target_link_libraries(slopenav_node PRIVATE slopenav::ros)
target_compile_definitions(slopenav_node PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}")
slopenav_target_defaults(slopenav_node)

add_executable(slopenav_sim_node slopenav_sim_node.cpp)
target_link_libraries(slopenav_sim_node PRIVATE slopenav::ros slopenav::eval)
target_compile_definitions(slopenav_sim_node PRIVATE SLOPENAV_CONFIG_DIR="${SLOPENAV_CONFIG_DIR}")
slopenav_target_defaults(slopenav_sim_node)
