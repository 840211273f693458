<?xml version="1.0"?>
<robot name="no_type">
  <link name="a"/>
  <link name="b"/>
  <joint name="j"><parent link="a"/><child link="b"/></joint>
</robot>
