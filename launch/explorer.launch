<launch>
  <!-- The explorer node alone (a robot or simulator must provide scan, odom and TF). -->
  <arg name="method" default="cae"/>
  <arg name="controller" default="simple"/>
  <arg name="goal" default=""/>
  <node pkg="cae_explore" type="explorer_node" name="cae_explorer" output="screen">
    <rosparam command="load" file="$(find cae_explore)/params/explorer.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <param name="method" value="$(arg method)"/>
    <param name="controller" value="$(arg controller)"/>
    <rosparam param="goal" if="$(eval arg('goal') != '')" subst_value="true">$(arg goal)</rosparam>
  </node>
</launch>
