slopenav_test(test_ros
  SOURCES test_rc_mapping.cpp test_conversions.cpp test_stack_adapter.cpp
  DEPS slopenav::ros slopenav::ros_bag
  LABELS unit)

# The message definitions against the real packages' md5s, computed from the .msg texts.
add_test(NAME RosMessageDefinitionsHaveTheRealMd5s
         COMMAND ${SLOPENAV_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_msg_md5.py ${PROJECT_SOURCE_DIR}/src/ros/msg
                 /usr/share)
set_tests_properties(RosMessageDefinitionsHaveTheRealMd5s PROPERTIES LABELS unit)

# A simulated flight recorded as a bag of the real topics, replayed through the whole stack.
add_test(NAME ReplayOfASimulatedBagWritesTheFlightOutputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.sh $<TARGET_FILE:slopenav> ${CMAKE_CURRENT_BINARY_DIR}/replay_check)
set_tests_properties(ReplayOfASimulatedBagWritesTheFlightOutputs PROPERTIES TIMEOUT 600 LABELS closed_loop)

# Software in the loop over ROS: its own master on a free loopback port, the simulator node and
# slopenav_node, 10 s of `narrow`.
add_test(NAME SitlOverRosFliesNarrowWithoutCollision
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sitl.sh $<TARGET_FILE:slopenav_node> $<TARGET_FILE:slopenav_sim_node>
                 ${SLOPENAV_CONFIG_DIR} ${SLOPENAV_ROS_PYTHON} ${CMAKE_CURRENT_BINARY_DIR}/sitl_check)
set_tests_properties(SitlOverRosFliesNarrowWithoutCollision PROPERTIES TIMEOUT 600 LABELS "tooling;closed_loop")
