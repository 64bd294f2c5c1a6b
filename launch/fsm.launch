<!-- The main demo: follow the person; when the bumper is hit drive a square; follow again.
     roslaunch warmup_project fsm.launch                 simulator + state machine + rviz
     roslaunch warmup_project fsm.launch headless:=true  no rviz (a terminal with no display)
     roslaunch warmup_project fsm.launch sim:=false      against a real Neato's driver -->
<launch>
  <arg name="sim" default="true" doc="start neato_sim; false: a real robot's driver is running"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="scan" default="scan" doc="the scan topic the behaviours read: scan, or stable_scan on a Noetic Neato (stamped at the sweep; its scan comes 0.2 to 0.4 s after it, stamped on the way out)"/>
  <arg name="world" default="fsm" doc="world name in worlds/ or a YAML path"/>
  <arg name="headless" default="false" doc="true: never start rviz"/>
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '' and not headless)"
       doc="start rviz with rviz/warmup.rviz (default: when there is a display)"/>
  <arg name="speed" default="1" doc="simulator real-time factor"/>
  <arg name="seed" default="1" doc="simulator noise seed"/>
  <arg name="noise" default="true" doc="simulator sensor noise"/>
  <arg name="profile" default="neato" doc="simulator: neato (the real robot) or gazebo (the course\'s Gazebo Neato)"/>
  <arg name="tick_s" default="0.01" doc="simulator step, sim s"/>
  <arg name="clock_every" default="1" doc="simulator: /clock every this many ticks (5: faster fast runs)"/>
  <arg name="pace_lag_s" default="0.0" doc="simulator: hold the clock for a driver this late, sim s (tests: 0.25); 0 = never"/>
  <arg name="guard" default="true" doc="put cmd_guard between the state machine and the robot"/>
  <arg name="guard_on_robot" default="false" doc="cmd_guard runs on the robot itself (roslaunch warmup_project guard.launch there, for a poor link): publish to its cmd_vel_in and start none here (ignored with sim:=true: the simulator is here)"/>
  <arg name="record" default="" doc="a bag path: record the run for plot_run"/>
  <arg name="initial_state" default="PERSON_FOLLOW" doc="the state the machine starts in"/>
  <arg name="follow_m" default="0.8" doc="distance to keep to the person, m (the laser sees nothing under 0.2 m)"/>
  <arg name="search_bearing_rad" default="3.14"
       doc="after a square the person may be anywhere: look for them within this bearing"/>
  <arg name="search_range_m" default="3.5" doc="and this range"/>
  <arg name="side_m" default="1.0" doc="side length, m"/>
  <arg name="fit_square" default="true" doc="plan the square where the laser sees room for it: of the four with a corner at the start and the same turns, the first free one (control/square_fit.py; false: always straight on)"/>
  <arg name="status_period_s" default="1.0" doc="live status line period, s; 0 = never"/>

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

  <node pkg="warmup_project" type="fsm" name="fsm" output="screen" required="true">
    <remap from="cmd_vel" to="$(eval 'cmd_vel_in' if guard or (guard_on_robot and not sim) else 'cmd_vel')"/>
    <param name="initial_state" value="$(arg initial_state)"/>
    <param name="status_period_s" value="$(arg status_period_s)"/>
    <param name="follow/follow_m" value="$(arg follow_m)"/>
    <param name="follow/window_bearing_rad" value="$(arg search_bearing_rad)"/>
    <param name="follow/window_range_m" value="$(arg search_range_m)"/>
    <param name="square/side_m" value="$(arg side_m)"/>
    <param name="square/fit_square" value="$(arg fit_square)"/>
  </node>

  <!-- the bumper from the keyboard of this terminal (b or space); in rviz, the Publish Point
       tool clicked on the robot; or `rosservice call /sim/press_bump` -->
  <node if="$(arg sim)" pkg="warmup_project" type="bump_key" name="bump_key" output="screen"/>

  <node if="$(eval record != '')" pkg="rosbag" type="record" name="record_run"
        args="-O $(arg record) /sim/ground_truth /odom /sim/person /fsm/state /bump"/>
</launch>
