<!-- Obstacle avoidance: drive to a goal (relative to the start) through obstacles, along a planned path.
     roslaunch warmup_project obstacle_avoid.launch sim:=true rviz:=true          the obstacles world
         A* over a local grid, pure pursuit along the path (rviz: tick "Obstacle avoid grid")
     roslaunch warmup_project obstacle_avoid.launch sim:=true method:=field       the potential field
     roslaunch warmup_project obstacle_avoid.launch sim:=true method:=field2017   the original's plain field
     roslaunch warmup_project obstacle_avoid.launch sim:=true world:=$(rospack find warmup_project)/worlds/fields/field_03.yaml
         goal_file:=$(rospack find warmup_project)/worlds/fields/goals/field_03.yaml
     roslaunch warmup_project obstacle_avoid.launch goal_x:=2.0 goal_y:=0.5      on a real Neato's driver -->
<launch>
  <arg name="sim" default="false" doc="start neato_sim; false: a real robot's driver is running"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="scan" default="scan" doc="the scan topic the behaviours read: scan, or stable_scan on a Noetic Neato (stamped at the sweep; its scan comes 0.2 to 0.4 s after it, stamped on the way out)"/>
  <arg name="world" default="obstacles" doc="world name in worlds/ or a YAML path"/>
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

  <arg name="goal_file" default="" doc="a YAML file with goal_x and goal_y (worlds/fields/goals/); overrides goal_x, goal_y"/>
  <arg name="goal_x" default="3.5" doc="goal ahead of the start pose, m (the obstacles world's goal)"/>
  <arg name="goal_y" default="0.0" doc="goal left of the start pose, m"/>
  <arg name="goal_tolerance_m" default="0.1" doc="done within this of the goal, m"/>
  <arg name="method" default="planner" doc="'planner' (A* over a local grid, pure pursuit along the path, bump reflex), 'field' (the potential field with symmetry break, escape and bump reflex) or 'field2017' (the original's plain field)"/>
  <arg name="attract_gain" default="1.0" doc="attraction far from the goal"/>
  <arg name="attract_scale_m" default="0.5" doc="attraction is gain*tanh(d/scale), m"/>
  <arg name="repel_gain" default="0.35" doc="repulsion per unit of 1/clearance"/>
  <arg name="influence_m" default="1.0" doc="obstacle points nearer than this repel, m"/>
  <arg name="corridor_margin_m" default="0.09" doc="field: the corridor to the goal is the body plus this each side, m"/>
  <arg name="ahead_m" default="1.0" doc="field: how far ahead the corridor is checked, m"/>
  <arg name="memory_s" default="1.0" doc="obstacle points are remembered this long (fills the missing beams): field's forces; planner's arc guard and bump reflex, s"/>
  <arg name="stuck_window_s" default="4.0" doc="field: progress is judged over this, s"/>
  <arg name="stuck_progress_m" default="0.15" doc="field: less progress than this over the window is a local minimum, m"/>
  <arg name="follow_m" default="0.45" doc="field: escape keeps the boundary this far, m"/>
  <arg name="escape_max_s" default="20.0" doc="field: longest escape, s"/>
  <arg name="cruise_mps" default="0.25" doc="forward speed with the way clear, m/s"/>
  <arg name="turn_gain" default="2.0" doc="turn rate per radian of bearing to the force, 1/s"/>
  <arg name="backoff_s" default="0.6" doc="on a bump, back off this long, s"/>
  <arg name="bump_turn_s" default="0.8" doc="then turn away this long, s"/>
  <arg name="bump_stuck_s" default="3.0" doc="switches pressed this long through the reflex are stuck: ignored until they release (0: never), s"/>
  <arg name="planner_margin_m" default="0.02" doc="planner: paths keep the body plus at least this off what the grid holds, m"/>
  <arg name="planner_safe_margin_m" default="0.07" doc="planner: ... and this where there is a way so wide, m"/>
  <arg name="lookahead_m" default="0.3" doc="planner: pure pursuit steers for the point of the path this far ahead, m"/>
  <arg name="arc_clearance_m" default="0.07" doc="planner: a pursuit command whose next 1.2 s of arc come nearer than this to the remembered scan points is steered (a few arcs beside it, control/arc_clearance.py) and slowed (0: never), m"/>
  <arg name="near_memory_s" default="3.0" doc="planner: the arc guard also keeps the points within 0.4 m of the body this long, s (0: only the last ~memory_s): what the laser stops seeing up close, a wall end seen edge on or missed by its dropouts"/>
  <arg name="unreachable_s" default="3.0" doc="planner: no way to the goal for this long: stop, outcome 'unreachable', s"/>
  <arg name="scan_match" default="true" doc="planner: correct odometry by matching each scan to the grid (perception/scan_match.py); false: odometry alone"/>
  <arg name="give_up_s" default="60.0" doc="planner: not 0.3 m nearer the goal than ever before for this long: stop, outcome 'unreachable' (0: never), s"/>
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

  <!-- At the goal the node ends; on a robot (sim:=false) the whole launch ends with it (the watchdog
       sends a last zero Twist); in the simulator, the simulator stays up to be looked at -->
  <!-- only when asked: a remap of scan around this file (a group's) must still hold -->
  <remap if="$(eval scan != 'scan')" from="scan" to="$(arg scan)"/>
  <remap if="$(arg bump_2017)" from="bump" to="bump_std"/>
  <include if="$(arg bump_2017)" file="$(find warmup_project)/launch/bump_2017.launch"/>
  <include if="$(eval guard and not (guard_on_robot and not sim))" file="$(find warmup_project)/launch/guard.launch"/>

  <node pkg="warmup_project" type="obstacle_avoid" name="obstacle_avoid" output="screen"
        required="$(eval not sim)">
    <remap if="$(eval guard or (guard_on_robot and not sim))" from="cmd_vel" to="cmd_vel_in"/>
    <param unless="$(eval goal_file != '')" name="goal_x" value="$(arg goal_x)"/>
    <param unless="$(eval goal_file != '')" name="goal_y" value="$(arg goal_y)"/>
    <rosparam if="$(eval goal_file != '')" command="load" file="$(arg goal_file)"/>
    <param name="goal_tolerance_m" value="$(arg goal_tolerance_m)"/>
    <param name="method" value="$(arg method)"/>
    <param name="attract_gain" value="$(arg attract_gain)"/>
    <param name="attract_scale_m" value="$(arg attract_scale_m)"/>
    <param name="repel_gain" value="$(arg repel_gain)"/>
    <param name="influence_m" value="$(arg influence_m)"/>
    <param name="corridor_margin_m" value="$(arg corridor_margin_m)"/>
    <param name="ahead_m" value="$(arg ahead_m)"/>
    <param name="memory_s" value="$(arg memory_s)"/>
    <param name="stuck_window_s" value="$(arg stuck_window_s)"/>
    <param name="stuck_progress_m" value="$(arg stuck_progress_m)"/>
    <param name="follow_m" value="$(arg follow_m)"/>
    <param name="escape_max_s" value="$(arg escape_max_s)"/>
    <param name="cruise_mps" value="$(arg cruise_mps)"/>
    <param name="turn_gain" value="$(arg turn_gain)"/>
    <param name="backoff_s" value="$(arg backoff_s)"/>
    <param name="bump_turn_s" value="$(arg bump_turn_s)"/>
    <param name="bump_stuck_s" value="$(arg bump_stuck_s)"/>
    <param name="planner_margin_m" value="$(arg planner_margin_m)"/>
    <param name="planner_safe_margin_m" value="$(arg planner_safe_margin_m)"/>
    <param name="lookahead_m" value="$(arg lookahead_m)"/>
    <param name="arc_clearance_m" value="$(arg arc_clearance_m)"/>
    <param name="near_memory_s" value="$(arg near_memory_s)"/>
    <param name="unreachable_s" value="$(arg unreachable_s)"/>
    <param name="scan_match" value="$(arg scan_match)"/>
    <param name="give_up_s" value="$(arg give_up_s)"/>
    <param name="rate_hz" value="$(arg rate_hz)"/>
  </node>

  <node if="$(arg score)" pkg="warmup_project" type="score" name="score" output="screen">
    <param name="task" value="goal"/>
    <param name="world" value="$(arg world)"/>
    <param unless="$(eval goal_file != '')" name="goal_x" value="$(arg goal_x)"/>
    <param unless="$(eval goal_file != '')" name="goal_y" value="$(arg goal_y)"/>
    <rosparam if="$(eval goal_file != '')" command="load" file="$(arg goal_file)"/>
    <param name="result" value="$(arg result)"/>
  </node>
</launch>
