<!-- The command watchdog between the controllers (they publish cmd_vel_in) and the robot
     (cmd_vel). Included by every behaviour's launch file when guard:=true (the default). -->
<launch>
  <arg name="timeout_s" default="0.5" doc="stop when no command came for this long, s"/>
  <node pkg="warmup_project" type="cmd_guard" name="cmd_guard" output="log">
    <param name="timeout_s" value="$(arg timeout_s)"/>
  </node>
</launch>
