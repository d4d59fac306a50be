<launch>
  <!-- One scenario through the whole node set at its `ci` profile, recorded, with the checks of
       tests/ros/test_scenario_run.cpp. Included by tests/ros/scenarios/<name>.test, which name the
       scenario and its expectations (tests/ros/scenarios/<name>.yaml). -->
  <arg name="scenario"/>
  <arg name="implement" default=""/>
  <!-- A fresh folder per run: files left by an earlier run must not pass for this one's. -->
  <arg name="out" default="/tmp/$(anon tillage_sim_rostest)_$(arg scenario)"/>
  <arg name="cloud_period" default="0.05"/>
  <include file="$(find tillage_sim)/launch/scenario.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="implement" value="$(arg implement)"/>
    <arg name="profile" value="ci"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="bed_cache" value=""/>
    <arg name="record" value="true"/>
    <arg name="cloud_period" value="$(arg cloud_period)"/>
    <arg name="stop_when_done" value="false"/>
  </include>
  <test test-name="scenario_run_$(arg scenario)" pkg="tillage_sim" type="test_scenario_run" time-limit="600">
    <rosparam command="load" file="$(find tillage_sim)/tests/ros/scenarios/$(arg scenario).yaml"/>
    <param name="out" value="$(arg out)"/>
    <param name="cloud_period" value="$(arg cloud_period)"/>
  </test>
</launch>
