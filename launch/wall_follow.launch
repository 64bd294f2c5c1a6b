<!-- Wall following: keep ~distance_m from the nearest wall, turning at inside and outside corners.
     roslaunch warmup_project wall_follow.launch sim:=true              in the corridor world
     roslaunch warmup_project wall_follow.launch sim:=true method:=corners   the corner states
     roslaunch warmup_project wall_follow.launch sim:=true side:=left   follow the inner island
     roslaunch warmup_project wall_follow.launch                        on a real Neato's driver -->
<launch>
  <arg name="sim" default="false" doc="start neato_sim; false: a real robot's driver is running"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="scan" default="scan" doc="the scan topic the behaviours read: scan, or stable_scan on a Noetic Neato (stamped at the sweep; its scan comes 0.2 to 0.4 s after it, stamped on the way out)"/>
  <arg name="world" default="corridor" doc="world name in worlds/ or a YAML path"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/warmup.rviz"/>
  <arg name="speed" default="1" doc="simulator real-time factor"/>
  <arg name="seed" default="1" doc="simulator noise seed"/>
  <arg name="noise" default="true" doc="simulator sensor noise"/>
  <arg name="profile" default="neato" doc="simulator: neato (the real robot) or gazebo (the course\'s Gazebo Neato)"/>
  <arg name="tick_s" default="0.01" doc="simulator step, sim s"/>
  <arg name="clock_every" default="1" doc="simulator: /clock every this many ticks (5: faster fast runs)"/>
  <arg name="pace_lag_s" default="0.0" doc="simulator: hold the clock for a driver this late, sim s (tests: 0.25); 0 = never"/>
  <arg name="guard" default="true" doc="put cmd_guard between the controller and the robot"/>
  <arg name="guard_on_robot" default="false" doc="cmd_guard runs on the robot itself (roslaunch warmup_project guard.launch there, for a poor link): publish to its cmd_vel_in and start none here (ignored with sim:=true: the simulator is here)"/>
  <arg name="score" default="false" doc="judge the run by ground truth (sim only): scorer node, figures on score/figures"/>
  <arg name="result" default="" doc="JSON file to write the figures to at shutdown ('' = none)"/>

  <arg name="method" default="contour" doc="contour: keep the nearest surface on the side at distance_m (control/wall_contour.py); corners: the wall law and its corner states (control/wall_law.py)"/>
  <arg name="distance_m" default="0.5" doc="distance to keep from the wall, m"/>
  <arg name="side" default="auto" doc="side of the wall: left, right, or auto (the nearest at start)"/>
  <arg name="linear_mps" default="0.2" doc="cruising speed, m/s"/>
  <arg name="kp_dist" default="4.0" doc="turn rate per m of distance error"/>
  <arg name="kp_angle" default="2.0" doc="turn rate per rad of angle error"/>
  <arg name="look_ahead_m" default="0.65" doc="a wall ahead nearer than this is an inside corner, m"/>
  <arg name="corner_turn_radps" default="1.0" doc="turn rate at an inside corner, rad/s"/>
  <arg name="memory_s" default="1.0" doc="the returns of this long of scans are used, s"/>
  <arg name="rate_hz" default="10.0" doc="control loop rate, Hz"/>

  <include if="$(arg sim)" file="$(find warmup_project)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="tick_s" value="$(arg tick_s)"/>
    <arg name="clock_every" value="$(arg clock_every)"/>
    <arg name="pace_lag_s" value="$(arg pace_lag_s)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <node if="$(eval not sim and rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find warmup_project)/rviz/warmup.rviz"/>

  <!-- only when asked: a remap of scan around this file (a group's) must still hold -->
  <remap if="$(eval scan != 'scan')" from="scan" to="$(arg scan)"/>
  <remap if="$(arg bump_2017)" from="bump" to="bump_std"/>
  <include if="$(arg bump_2017)" file="$(find warmup_project)/launch/bump_2017.launch"/>
  <include if="$(eval guard and not (guard_on_robot and not sim))" file="$(find warmup_project)/launch/guard.launch"/>

  <node pkg="warmup_project" type="wall_follow" name="wall_follow" output="screen" required="true">
    <remap if="$(eval guard or (guard_on_robot and not sim))" from="cmd_vel" to="cmd_vel_in"/>
    <param name="method" value="$(arg method)"/>
    <param name="distance_m" value="$(arg distance_m)"/>
    <param name="side" value="$(arg side)"/>
    <param name="linear_mps" value="$(arg linear_mps)"/>
    <param name="kp_dist" value="$(arg kp_dist)"/>
    <param name="kp_angle" value="$(arg kp_angle)"/>
    <param name="look_ahead_m" value="$(arg look_ahead_m)"/>
    <param name="corner_turn_radps" value="$(arg corner_turn_radps)"/>
    <param name="memory_s" value="$(arg memory_s)"/>
    <param name="rate_hz" value="$(arg rate_hz)"/>
  </node>

  <node if="$(arg score)" pkg="warmup_project" type="score" name="score" output="screen">
    <param name="task" value="wall"/>
    <param name="world" value="$(arg world)"/>
    <param name="distance_m" value="$(arg distance_m)"/>
    <param name="result" value="$(arg result)"/>
  </node>
</launch>
