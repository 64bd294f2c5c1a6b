<!-- Keyboard teleop. It reads the keyboard of the terminal roslaunch runs in.
     roslaunch warmup_project teleop.launch sim:=true    with the simulator
     (or in a terminal of its own: rosrun warmup_project teleop) -->
<launch>
  <arg name="sim" default="false" doc="start neato_sim"/>
  <arg name="bump_2017" default="false" doc="the robot runs the 2017-2018 driver (neato_node/Bump on /bump): relay it for the nodes (launch/bump_2017.launch)"/>
  <arg name="world" default="room" doc="world name in worlds/ or a YAML path"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/warmup.rviz"/>
  <arg name="speed" default="1" doc="simulator real-time factor"/>
  <arg name="seed" default="0" doc="simulator noise seed"/>
  <arg name="noise" default="true" doc="simulator sensor noise"/>
  <arg name="profile" default="neato" doc="simulator: neato (the real robot) or gazebo (the course\'s Gazebo Neato)"/>
  <arg name="tick_s" default="0.01" doc="simulator step, sim s"/>
  <arg name="clock_every" default="1" doc="simulator: /clock every this many ticks (5: faster fast runs)"/>
  <arg name="pace_lag_s" default="0.0" doc="simulator: hold the clock for a driver this late, sim s (tests: 0.25); 0 = never"/>
  <arg name="guard" default="true" doc="put cmd_guard between teleop and the robot"/>
  <arg name="guard_on_robot" default="false" doc="cmd_guard runs on the robot itself (roslaunch warmup_project guard.launch there, for a poor link): publish to its cmd_vel_in and start none here (ignored with sim:=true: the simulator is here)"/>
  <arg name="linear_mps" default="0.2" doc="forward speed at start, m/s"/>
  <arg name="angular_radps" default="1.0" doc="turn rate at start, rad/s"/>
  <arg name="key_timeout_s" default="0.0" doc="stop after this long with no key; 0 = never"/>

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
  <!-- teleop sends its command at ~rate_hz whether or not a key comes, so the guard's
       timeout only fires if teleop dies -->
  <remap if="$(arg bump_2017)" from="bump" to="bump_std"/>
  <include if="$(arg bump_2017)" file="$(find warmup_project)/launch/bump_2017.launch"/>
  <include if="$(eval guard and not (guard_on_robot and not sim))" file="$(find warmup_project)/launch/guard.launch"/>
  <node pkg="warmup_project" type="teleop" name="teleop" output="screen" required="true">
    <remap from="cmd_vel" to="$(eval 'cmd_vel_in' if guard or (guard_on_robot and not sim) else 'cmd_vel')"/>
    <param name="linear_mps" value="$(arg linear_mps)"/>
    <param name="angular_radps" value="$(arg angular_radps)"/>
    <param name="key_timeout_s" value="$(arg key_timeout_s)"/>
  </node>
</launch>
