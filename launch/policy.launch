<launch>
  <!-- The TD3 policy driving to the explorer's local goal (explorer with controller external). -->
  <arg name="model" default="$(find cae_explore)/models/pretrained.npz"/>
  <arg name="laser_mount" default="parameters"/>  <!-- or tf -->
  <!-- false: no time-to-collision shield on the explorer's tracked people -->
  <arg name="shield" default="true"/>
  <!-- required: a policy that cannot start (missing or mismatched model) ends the launch
       instead of leaving the robot without commands. -->
  <node pkg="cae_explore" type="policy_node" name="cae_policy" output="screen" required="true">
    <rosparam command="load" file="$(find cae_explore)/params/policy.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <param name="model" value="$(arg model)"/>
    <param name="laser_mount" value="$(arg laser_mount)"/>
    <param name="shield" value="$(arg shield)"/>
    <remap from="waypoint" to="cae_explorer/waypoint"/>
    <remap from="status" to="cae_explorer/status"/>
    <remap from="people" to="cae_explorer/people"/>
    <remap from="people_unseen" to="cae_explorer/people_unseen"/>
  </node>
</launch>
