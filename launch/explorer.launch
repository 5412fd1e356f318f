<launch>
  <!-- The explorer node alone (a robot or simulator must provide scan, odom and TF). -->
  <arg name="method" default="cae"/>
  <arg name="controller" default="simple"/>
  <arg name="goal" default=""/>
  <!-- internal: scan matching to its own map (publishes map, TF map -> odom) | external:
       a SLAM node's map and TF -->
  <arg name="map_source" default="internal"/>
  <node pkg="cae_explore" type="explorer_node" name="cae_explorer" output="screen">
    <rosparam command="load" file="$(find cae_explore)/params/explorer.yaml"/>
    <rosparam command="load" file="$(find cae_explore)/params/robot.yaml" ns="robot"/>
    <param name="method" value="$(arg method)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="map_source" value="$(arg map_source)"/>
    <rosparam param="goal" if="$(eval arg('goal') != '')" subst_value="true">$(arg goal)</rosparam>
  </node>
</launch>
