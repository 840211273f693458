<?xml version="1.0"?>
<!-- A 0.2 m cube of 2 kg, inertia m a²/6 about its centre (the box_incline scenario). -->
<robot name="box">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.013333333333333334" ixy="0" ixz="0" iyy="0.013333333333333334" iyz="0"
               izz="0.013333333333333334"/>
    </inertial>
    <collision>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
    </collision>
  </link>
</robot>
