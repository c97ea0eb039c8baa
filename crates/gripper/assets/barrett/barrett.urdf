<?xml version="1.0"?>
<!-- A BarrettHand-like three-finger hand: the collision envelope, not the CAD (graspkit's
     own model; grasp metadata in barrett.yaml). Palm 90 x 90 x 80 mm from the mount frame
     (+z toward the fingers). Two fingers (F1, F2) stand at one edge of the palm top, 50 mm
     apart, and spread about their own z axes (F2 mirrors F1); the thumb (F3) stands
     opposite. Each finger: a proximal link 70 mm long and a distal link 56 mm long, 24 and
     22 mm thick; the proximal joint flexes 0-140 degrees, the distal joint is coupled to it
     (1/3 of its angle, as in the real hand's coupling). Joint torques of 1.5 N m are an
     assumption sized to a BarrettHand-class fingertip force of about 15 N at a 0.1 m lever,
     not a vendor figure. -->
<robot name="barrett">
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry>
        <box size="0.09 0.09 0.08"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_knuckle">
  </link>
  <link name="f1_proximal">
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry>
        <box size="0.024 0.024 0.07"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_distal">
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry>
        <box size="0.022 0.022 0.056"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_knuckle">
  </link>
  <link name="f2_proximal">
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry>
        <box size="0.024 0.024 0.07"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_distal">
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry>
        <box size="0.022 0.022 0.056"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_knuckle">
  </link>
  <link name="f3_proximal">
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry>
        <box size="0.024 0.024 0.07"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_distal">
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry>
        <box size="0.022 0.022 0.056"/>
      </geometry>
    </collision>
  </link>
  <joint name="f1_spread" type="revolute">
    <origin xyz="0.025 0.05 0.08"/>
    <parent link="palm"/>
    <child link="f1_knuckle"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.141592653589793" effort="1.5" velocity="0"/>
  </joint>
  <joint name="f2_spread" type="revolute">
    <origin xyz="-0.025 0.05 0.08"/>
    <parent link="palm"/>
    <child link="f2_knuckle"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="0" effort="1.5" velocity="0"/>
    <mimic joint="f1_spread" multiplier="-1" offset="0"/>
  </joint>
  <joint name="f3_spread" type="fixed">
    <origin xyz="0 -0.05 0.08" rpy="0 -0 3.141592653589793"/>
    <parent link="palm"/>
    <child link="f3_knuckle"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
  </joint>
  <joint name="f1_flex" type="revolute">
    <origin xyz="0 0 0"/>
    <parent link="f1_knuckle"/>
    <child link="f1_proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.443460952792061" effort="1.5" velocity="0"/>
  </joint>
  <joint name="f2_flex" type="revolute">
    <origin xyz="0 0 0"/>
    <parent link="f2_knuckle"/>
    <child link="f2_proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.443460952792061" effort="1.5" velocity="0"/>
  </joint>
  <joint name="f3_flex" type="revolute">
    <origin xyz="0 0 0"/>
    <parent link="f3_knuckle"/>
    <child link="f3_proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.443460952792061" effort="1.5" velocity="0"/>
  </joint>
  <joint name="f1_distal" type="revolute">
    <origin xyz="0 0 0.07"/>
    <parent link="f1_proximal"/>
    <child link="f1_distal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8144869842640204" effort="1.5" velocity="0"/>
    <mimic joint="f1_flex" multiplier="0.3333333333333333" offset="0"/>
  </joint>
  <joint name="f2_distal" type="revolute">
    <origin xyz="0 0 0.07"/>
    <parent link="f2_proximal"/>
    <child link="f2_distal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8144869842640204" effort="1.5" velocity="0"/>
    <mimic joint="f2_flex" multiplier="0.3333333333333333" offset="0"/>
  </joint>
  <joint name="f3_distal" type="revolute">
    <origin xyz="0 0 0.07"/>
    <parent link="f3_proximal"/>
    <child link="f3_distal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8144869842640204" effort="1.5" velocity="0"/>
    <mimic joint="f3_flex" multiplier="0.3333333333333333" offset="0"/>
  </joint>
</robot>
