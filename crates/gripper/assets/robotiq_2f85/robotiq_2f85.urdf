<?xml version="1.0"?>
<!-- A Robotiq 2F-85-like parallel jaw: the collision envelope, not the CAD (graspkit's own
     model; the grasp metadata is in robotiq_2f85.yaml).
     Mount frame E (link base) at the flange, +z toward the fingers. Housing 75 x 90 x 100 mm
     from the flange; two fingers slide along +-y (the real linkage keeps the pads parallel);
     pads 22 mm wide (x), 38 mm long (z), 6 mm thick, centred 150 mm from the flange; behind
     each pad a 14 mm finger body reaches back to the housing. The effort limit is the upper
     end of the 2F-85 data sheet's 20-235 N grip force range. -->
<robot name="robotiq-2f85">
  <link name="base">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.075 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="left_finger">
    <!-- The pad, its inner face on the link's y = 0 plane. -->
    <collision>
      <origin xyz="0 0.003 0.15"/>
      <geometry><box size="0.022 0.006 0.038"/></geometry>
    </collision>
    <!-- The finger body behind the pad, from the housing (z = 0.1) to the pad tip. -->
    <collision>
      <origin xyz="0 0.013 0.1345"/>
      <geometry><box size="0.022 0.014 0.069"/></geometry>
    </collision>
  </link>
  <link name="right_finger">
    <collision>
      <origin xyz="0 -0.003 0.15"/>
      <geometry><box size="0.022 0.006 0.038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.013 0.1345"/>
      <geometry><box size="0.022 0.014 0.069"/></geometry>
    </collision>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="base"/>
    <child link="left_finger"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="base"/>
    <child link="right_finger"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
