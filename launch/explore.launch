<launch>
  <!-- The whole system: simulator, explorer (CAE or GDAE) and the TD3 policy driving to the
       explorer's local goals. Ends by itself when the exploration ends (required explorer
       with shutdown_on_done). The goal is in the map frame, which starts as the odom frame,
       at the robot's start pose: the default is the cafeteria's goal, (27.5, 13.5) from (1.5, 1.5). -->
  <arg name="world" default="$(find cae_explore)/worlds/cafeteria.yaml"/>
  <arg name="goal" default="[26.0, 12.0]"/>
  <arg name="method" default="cae"/>
  <arg name="model" default="$(find cae_explore)/models/pretrained.npz"/>
  <arg name="real_time_factor" default="1.0"/>
  <!-- The simulator waits for the policy's command after each scan: a busy machine slows
       the run instead of changing it (off: the simulator never waits). -->
  <arg name="lockstep" default="true"/>
  <arg name="pedestrians" default="true"/>  <!-- false: the world without its people -->
  <arg name="seed" default="0"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(optenv ROS_HOME /tmp)/explore.bag"/>
  <arg name="time_limit" default="0.0"/>
  <!-- false keeps the nodes up after the outcome (rostest reads the bag then). -->
  <arg name="shutdown_on_done" default="true"/>
  <arg name="end_on_contact" default="true"/>  <!-- a contact ends the run: collision -->
  <arg name="rviz" default="false"/>
  <arg name="run_name" default="$(eval arg('world').split('/')[-1].rsplit('.', 1)[0])"/>

  <arg name="laser" default=""/>  <!-- the simulator's laser: "" = the world's (sim.launch) -->
  <!-- parameters (params/robot.yaml laser_x, ...) or tf (the simulator publishes the mount) -->
  <arg name="laser_mount" default="parameters"/>
  <!-- false: no time-to-collision shield on the explorer's tracked people -->
  <arg name="shield" default="true"/>

  <include file="$(find cae_explore)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="laser" value="$(arg laser)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="pedestrians" value="$(arg pedestrians)"/>
  </include>

  <node pkg="cae_explore" type="explorer_node" name="cae_explorer" output="screen"
        required="true">
    <rosparam command="load" file="$(find cae_explore)/params/explorer.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <param name="method" value="$(arg method)"/>
    <param name="controller" value="external"/>
    <param name="shutdown_on_done" value="$(arg shutdown_on_done)"/>
    <param name="world" value="$(arg run_name)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="end_on_contact" value="$(arg end_on_contact)"/>
    <param name="laser_mount" value="$(arg laser_mount)"/>
    <rosparam param="goal" subst_value="true">$(arg goal)</rosparam>
  </node>

  <include file="$(find cae_explore)/launch/policy.launch">
    <arg name="model" value="$(arg model)"/>
    <arg name="laser_mount" value="$(arg laser_mount)"/>
    <arg name="shield" value="$(arg shield)"/>
  </include>

  <!-- cae_explore's recorder, not rosbag record: it stays on loopback (see ros/recorder.py) -->
  <node if="$(arg record)" pkg="cae_explore" type="record_node" name="record">
    <param name="bag" value="$(arg bag)"/>
    <rosparam param="topics">[/odom, /scan, /base_pose_ground_truth, /pedestrians, /map,
      /cae_explorer/status, /cae_explorer/candidates, /cae_explorer/waypoint, /cmd_vel,
      /cae_explore/run_info, /contacts, /cae_explorer/people, /cae_explorer/people_unseen,
      /cae_explorer/trajectory]</rosparam>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find cae_explore)/rviz/explore.rviz"/>
</launch>
