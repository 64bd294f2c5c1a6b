<!-- Person following.
     roslaunch warmup_project person_follow.launch sim:=true            the simulator's person world
     roslaunch warmup_project person_follow.launch sim:=true method:=baseline   the original's method
     roslaunch warmup_project person_follow.launch                      a real Neato's driver is running -->
<launch>
  <arg name="sim" default="false" doc="start neato_sim; false: a real robot's driver is running"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="scan" default="scan" doc="the scan topic the behaviours read: scan, or stable_scan on a Noetic Neato (stamped at the sweep; its scan comes 0.2 to 0.4 s after it, stamped on the way out)"/>
  <arg name="world" default="person" doc="simulator world: a name in worlds/ or a YAML path"/>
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

  <arg name="follow_m" default="0.8" doc="distance to keep to the person, m (the laser sees nothing under 0.2 m)"/>
  <arg name="method" default="tracker" doc="'tracker' (leg clusters, walls out, a gated track) or 'baseline' (the original's centre of mass of the front window)"/>
  <arg name="window_bearing_rad" default="0.7854" doc="half-width of the front window, rad (baseline: the points averaged; tracker: where a track may start)"/>
  <arg name="window_range_m" default="2.0" doc="depth of the front window, m"/>
  <arg name="k_distance" default="1.2" doc="m/s of speed per m of distance error"/>
  <arg name="k_bearing" default="2.0" doc="rad/s of turn per rad of bearing"/>
  <arg name="feedforward" default="1.0" doc="tracker: fraction of the person's forward speed added to the command (0: the original law)"/>
  <arg name="gate_m" default="0.35" doc="tracker: a candidate this near the track's prediction continues it, m"/>
  <arg name="coast_s" default="1.0" doc="tracker: keep the track this long unseen, s"/>
  <arg name="max_reverse_mps" default="0.3" doc="fastest backing off, m/s"/>
  <arg name="stop_ahead_m" default="0.32" doc="no driving on with something this near ahead in the body's way (from the centre), m; slower before it (0: off)"/>
  <arg name="detour_rad" default="1.5707963" doc="tracker: with something on the straight way to the person, steer at the nearest heading, in 10 deg steps, at most this far off the person's bearing, whose way is free for 0.8 m (0: never, wait behind it), rad"/>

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

  <node pkg="warmup_project" type="person_follow" name="person_follow" output="screen">
    <remap if="$(eval guard or (guard_on_robot and not sim))" from="cmd_vel" to="cmd_vel_in"/>
    <param name="follow_m" value="$(arg follow_m)"/>
    <param name="method" value="$(arg method)"/>
    <param name="window_bearing_rad" value="$(arg window_bearing_rad)"/>
    <param name="window_range_m" value="$(arg window_range_m)"/>
    <param name="k_distance" value="$(arg k_distance)"/>
    <param name="k_bearing" value="$(arg k_bearing)"/>
    <param name="feedforward" value="$(arg feedforward)"/>
    <param name="gate_m" value="$(arg gate_m)"/>
    <param name="coast_s" value="$(arg coast_s)"/>
    <param name="max_reverse_mps" value="$(arg max_reverse_mps)"/>
    <param name="stop_ahead_m" value="$(arg stop_ahead_m)"/>
    <param name="detour_rad" value="$(arg detour_rad)"/>
  </node>

  <node if="$(arg score)" pkg="warmup_project" type="score" name="score" output="screen">
    <param name="task" value="person"/>
    <param name="world" value="$(arg world)"/>
    <param name="follow_m" value="$(arg follow_m)"/>
    <param name="result" value="$(arg result)"/>
  </node>
</launch>
