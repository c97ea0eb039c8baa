<?xml version="1.0"?>
<!-- A BOP-like parallel jaw with belt fingers: the collision envelope, not the CAD
     (graspkit's own model; grasp metadata in bop.yaml). Two fingers about 38 x 86 x 28 mm
     (x, z, y), tilted 6 degrees inward so the tips meet first, each carrying two
     independent belts side by side (driving them in opposite directions turns an object
     in hand); each finger's collision is its two belt strips, 16 mm wide with a 6 mm gap
     between them (our assumption: the thesis gives no belt width), so that the simulator
     gives each belt its own contacts and a sphere touches both. Mount frame at the flange, +z toward the fingers; housing 80 x 100 x 60 mm;
     the fingers slide along +-y (joint value: distance from the grasp plane to each
     finger's inner face at its root, 0-60 mm). G is midway along the fingers, 103 mm from
     the flange. The 40 N jaw effort is an assumption (no published figure: graspkit's
     default squeeze for parallel jaws). -->
<robot name="bop">
  <link name="housing">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry>
        <box size="0.08 0.1 0.06"/>
      </geometry>
    </collision>
  </link>
  <link name="left_finger">
    <collision>
      <origin xyz="-0.011 0.009428582614646727 0.10422783998658289" rpy="0.10471975511965977 -0 0"/>
      <geometry>
        <box size="0.016 0.028 0.086"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.011 0.009428582614646727 0.10422783998658289" rpy="0.10471975511965977 -0 0"/>
      <geometry>
        <box size="0.016 0.028 0.086"/>
      </geometry>
    </collision>
  </link>
  <link name="right_finger">
    <collision>
      <origin xyz="-0.011 -0.009428582614646727 0.10422783998658289" rpy="-0.10471975511965977 0 0"/>
      <geometry>
        <box size="0.016 0.028 0.086"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.011 -0.009428582614646727 0.10422783998658289" rpy="-0.10471975511965977 0 0"/>
      <geometry>
        <box size="0.016 0.028 0.086"/>
      </geometry>
    </collision>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <origin xyz="0 0 0"/>
    <parent link="housing"/>
    <child link="left_finger"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.06" effort="40" velocity="0"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <origin xyz="0 0 0"/>
    <parent link="housing"/>
    <child link="right_finger"/>
    <axis xyz="-0 -1 -0"/>
    <limit lower="0" upper="0.06" effort="40" velocity="0"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
