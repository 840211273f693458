<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
  <joint name="j" type="revolute">
</robot>
