<?xml version="1.0"?>
<robot name="unknown_type">
  <link name="a"/>
  <link name="b"/>
  <joint name="weird" type="helical"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
</robot>
