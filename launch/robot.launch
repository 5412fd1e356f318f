<launch>
  <!-- The system on a real robot (no simulator): a TurtleBot2 with a Hokuyo provides /scan,
       /odom and TF; Kobuki listens on /mobile_base/commands/velocity. The goal is in the
       map frame (which starts as the odom frame, or is the SLAM node's). -->
  <arg name="goal"/>
  <arg name="method" default="cae"/>
  <arg name="model" default="$(find cae_explore)/models/pretrained.npz"/>
  <arg name="cmd_vel" default="/mobile_base/commands/velocity"/>
  <!-- params/profiles/NAME/{robot,explorer,policy}.yaml: turtlebot2_urg04lx or turtlebot2_utm30lx -->
  <arg name="profile" default="turtlebot2_urg04lx"/>
  <!-- parameters: the profile's robot.yaml laser_x/y/yaw/upside_down; tf: the robot's own TF tree -->
  <arg name="laser_mount" default="parameters"/>
  <!-- false: no time-to-collision shield on the explorer's tracked people -->
  <arg name="shield" default="true"/>
  <!-- internal: the explorer matches each scan to its own map and publishes /map and TF
       map -> odom; external: a SLAM node already running on the robot (slam_toolbox,
       gmapping, cartographer) publishes both, and the explorer reads them. -->
  <arg name="map_source" default="internal"/>

  <!-- Both required: either refusing to start (a bad parameter, a missing model) ends the
       launch with its message, instead of leaving the other one running alone. -->
  <node pkg="cae_explore" type="explorer_node" name="cae_explorer" output="screen"
        required="true">
    <rosparam command="load" file="$(find cae_explore)/params/explorer.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <rosparam command="load"
              file="$(find cae_explore)/params/profiles/$(arg profile)/explorer.yaml"/>
    <rosparam command="load" ns="robot"
              file="$(find cae_explore)/params/profiles/$(arg profile)/robot.yaml"/>
    <param name="method" value="$(arg method)"/>
    <param name="controller" value="external"/>
    <param name="laser_mount" value="$(arg laser_mount)"/>
    <param name="map_source" value="$(arg map_source)"/>
    <rosparam param="goal" subst_value="true">$(arg goal)</rosparam>
  </node>
  <node pkg="cae_explore" type="policy_node" name="cae_policy" output="screen" required="true">
    <rosparam command="load" file="$(find cae_explore)/params/policy.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <rosparam command="load"
              file="$(find cae_explore)/params/profiles/$(arg profile)/policy.yaml"/>
    <rosparam command="load" ns="robot"
              file="$(find cae_explore)/params/profiles/$(arg profile)/robot.yaml"/>
    <param name="model" value="$(arg model)"/>
    <param name="laser_mount" value="$(arg laser_mount)"/>
    <param name="shield" value="$(arg shield)"/>
    <remap from="waypoint" to="cae_explorer/waypoint"/>
    <remap from="status" to="cae_explorer/status"/>
    <remap from="people" to="cae_explorer/people"/>
    <remap from="people_unseen" to="cae_explorer/people_unseen"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
