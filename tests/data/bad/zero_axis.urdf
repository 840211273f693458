<?xml version="1.0"?>
<robot name="zero_axis">
  <link name="a"/>
  <link name="b"/>
  <joint name="spin" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>
</robot>
