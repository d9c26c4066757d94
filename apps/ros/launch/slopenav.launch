<!-- slopenav_node on the drone: start it beside livox_ros_driver2 and MAVROS.
     roslaunch slopenav.launch config_dir:=/path/to/config [rviz:=true] -->
<launch>
  <arg name="config_dir" doc="the folder of slopenav's YAML configuration (ros.yaml, nav.yaml, ...)"/>
  <arg name="node" default="slopenav_node" doc="the node's executable (build/bin/slopenav_node)"/>
  <arg name="rviz" default="false"/>
  <node name="slopenav" pkg="slopenav" type="$(arg node)" output="screen" required="true">
    <param name="config_dir" value="$(arg config_dir)"/>
  </node>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/slopenav.rviz"/>
</launch>
