<launch>
  <!-- cae_explore's 2D simulator in place of Stage/Gazebo (mirrors stage_ros). -->
  <arg name="world" default="$(find cae_explore)/worlds/cafeteria.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <arg name="laser" default=""/>
  <arg name="lockstep" default="false"/>  <!-- wait for each scan's cmd_vel (params/sim.yaml) -->
  <arg name="pedestrians" default="true"/>  <!-- false: the world without its people -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="cae_explore" type="sim_node" name="cae_sim" output="screen" required="true">
    <rosparam command="load" file="$(find cae_explore)/params/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="pedestrians" value="$(arg pedestrians)"/>
    <remap from="decided" to="cae_explorer/decided"/>
    <!-- laser: a profile name (urg04lx, utm30lx) or a YAML mapping of overrides, e.g.
         "{profile: utm30lx, angle_min: 2.356, angle_max: -2.356}" (reversed order). -->
    <rosparam if="$(eval arg('laser') != '')" param="laser" subst_value="true">$(arg laser)</rosparam>
  </node>
</launch>
