<!-- A robot with the 2017-2018 driver, whose /bump is neato_node/Bump (every recording in
     ../shared/bags): bump_relay gives its switches to the nodes as the Noetic driver's
     std_msgs/Int8MultiArray on bump_std. Included by the behaviours' launch files with
     bump_2017:=true, which also remap their nodes' bump to bump_std. -->
<launch>
  <node pkg="warmup_project" type="bump_relay" name="bump_relay" output="screen">
    <remap from="bump_2017" to="bump"/>
    <remap from="bump" to="bump_std"/>
  </node>
</launch>
