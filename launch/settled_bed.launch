<launch>
  <!-- Pour and settle a soil bed (the current default scenario). -->
  <arg name="profile" default="quick" doc="quick | standard | fine"/>
  <arg name="out" default="$(env PWD)/results/settled_bed" doc="output folder"/>
  <arg name="record" default="false" doc="record /clock and metrics with rosbag into out/run.bag"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="tillage_sim" type="soil_dem_node" name="soil_dem" output="screen" required="true">
    <param name="scenario" value="$(find tillage_sim)/config/scenarios/settled_bed.yaml"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="out" value="$(arg out)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        args="-O $(arg out)/run.bag /clock /soil_dem/metrics"/>
</launch>
