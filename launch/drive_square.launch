<!-- Drive a square on odometry (the five-state sequencer), then stop; the node ends when done.
     roslaunch warmup_project drive_square.launch sim:=true               empty world, 1 m sides
     roslaunch warmup_project drive_square.launch sim:=true world:=room turn:=right score:=true
     roslaunch warmup_project drive_square.launch                         on a real Neato's driver -->
<launch>
  <arg name="sim" default="false" doc="start neato_sim; false: a real robot's driver is running"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="scan" default="scan" doc="the scan topic the behaviours read: scan, or stable_scan on a Noetic Neato (stamped at the sweep; its scan comes 0.2 to 0.4 s after it, stamped on the way out)"/>
  <arg name="world" default="empty" doc="world name in worlds/ or a YAML path (empty or room fit)"/>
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

  <arg name="side_m" default="1.0" doc="side length, m"/>
  <arg name="sides" default="4" doc="number of sides"/>
  <arg name="turn" default="left" doc="turn direction at each corner"/>
  <arg name="linear_mps" default="0.3" doc="top speed on a side, m/s"/>
  <arg name="angular_radps" default="2.0" doc="top turn rate, rad/s"/>
  <arg name="position_tolerance_m" default="0.005" doc="side end tolerance, m"/>
  <arg name="angle_tolerance_rad" default="0.01" doc="turn end tolerance, rad"/>
  <arg name="fit_square" default="true" doc="plan the square where the laser sees room for it: of the four with a corner at the start and the same turns, the first free one (control/square_fit.py; false: always straight on)"/>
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

  <!-- When the square is done the node ends; on a robot (sim:=false) the whole launch ends with it (the watchdog
       sends a last zero Twist); in the simulator, the simulator stays up to be looked at -->
  <!-- only when asked: a remap of scan around this file (a group's) must still hold -->
  <remap if="$(eval scan != 'scan')" from="scan" to="$(arg scan)"/>
  <remap if="$(arg bump_2017)" from="bump" to="bump_std"/>
  <include if="$(arg bump_2017)" file="$(find warmup_project)/launch/bump_2017.launch"/>
  <include if="$(eval guard and not (guard_on_robot and not sim))" file="$(find warmup_project)/launch/guard.launch"/>

  <node pkg="warmup_project" type="drive_square" name="drive_square" output="screen"
        required="$(eval not sim)">
    <remap if="$(eval guard or (guard_on_robot and not sim))" from="cmd_vel" to="cmd_vel_in"/>
    <param name="side_m" value="$(arg side_m)"/>
    <param name="sides" value="$(arg sides)"/>
    <param name="turn" value="$(arg turn)"/>
    <param name="linear_mps" value="$(arg linear_mps)"/>
    <param name="angular_radps" value="$(arg angular_radps)"/>
    <param name="position_tolerance_m" value="$(arg position_tolerance_m)"/>
    <param name="angle_tolerance_rad" value="$(arg angle_tolerance_rad)"/>
    <param name="fit_square" value="$(arg fit_square)"/>
    <param name="rate_hz" value="$(arg rate_hz)"/>
  </node>

  <node if="$(arg score)" pkg="warmup_project" type="score" name="score" output="screen">
    <param name="task" value="square"/>
    <param name="world" value="$(arg world)"/>
    <param name="side_m" value="$(arg side_m)"/>
    <param name="result" value="$(arg result)"/>
  </node>
</launch>
