<!-- The Neato simulator (neato_sim) at the root namespace: /scan, /odom, /bump, /sim/ground_truth...
     Every other launch file includes this one with sim:=true and passes these args on. -->
<launch>
  <arg name="world" default="room" doc="a name from worlds/ or a path to a YAML world"/>
  <arg name="speed" default="1.0" doc="real-time factor; 0 or negative = as fast as possible"/>
  <arg name="seed" default="0" doc="seed of every random draw"/>
  <arg name="noise" default="true" doc="false: exact sensors (exact ranges, every beam returns, exact odometry)"/>
  <arg name="profile" default="neato" doc="what to imitate: neato (the real robot) or gazebo (the course's Gazebo Neato)"/>
  <arg name="no_return" default="" doc="a missing beam reads 0.0 ('zero', the robot) or inf ('inf'); '' = the profile's"/>
  <arg name="dropouts" default="" doc="missing beams: per_scan, surface (persistent, as on the robot) or none; '' = the profile's (neato: per_scan, gazebo: none)"/>
  <arg name="cmd_timeout_s" default="0.0" doc="stop after this long without a command, sim s; 0 = never, like the driver"/>
  <arg name="tick_s" default="0.01" doc="simulation step, sim seconds"/>
  <arg name="clock_every" default="1" doc="publish /clock every this many ticks (5: fast runs go faster)"/>
  <arg name="pace_lag_s" default="0.0" doc="hold the clock when the latest command is older than this, sim s; 0 = never, like a real robot"/>
  <arg name="scan_latency_s" default="0.0" doc="how long after its sweep a scan goes out, sim s"/>
  <arg name="sensor_period_s" default="0.05" doc="odom, tf, bump, accel and encoders every this long, sim s"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/warmup.rviz"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="warmup_project" type="neato_sim" name="neato_sim" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="noise" value="$(arg noise)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="no_return" value="$(arg no_return)"/>
    <param name="dropouts" value="$(arg dropouts)"/>
    <param name="cmd_timeout_s" value="$(arg cmd_timeout_s)"/>
    <param name="tick_s" value="$(arg tick_s)"/>
    <param name="clock_every" value="$(arg clock_every)"/>
    <param name="pace_lag_s" value="$(arg pace_lag_s)"/>
    <param name="scan_latency_s" value="$(arg scan_latency_s)"/>
    <param name="sensor_period_s" value="$(arg sensor_period_s)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find warmup_project)/rviz/warmup.rviz"/>
</launch>
