<?xml version="1.0"?>
<!-- A FROG-like soft hand: the collision envelope, not the CAD (graspkit's own model;
     grasp metadata in frog.yaml). Five fingers on a circle of radius 45 mm above a disc
     palm, each three links (30, 30 and 25 mm long, 12 mm wide, 16 mm thick) joined by two
     flexure joints, all closed by one cable. Here the flexures are revolute joints
     0-80 degrees; the cable is the first finger's base flexure, every other flexure
     follows it and keeps closing on its own once a link nearer the palm is blocked (a
     cable-driven finger wraps). Each flexure carries a torsion spring (springs in the
     sidecar) that the simulator uses; the kinematic closing ignores it.
     Assumptions: each flexure's effort, 0.1 N m (about 20 N of cable tension at a 5 mm
     lever, a small servo pulling the cable); the flexure spring, 0.02 N m/rad relaxed
     straight (a silicone flexure about 12 mm wide; the soft-hand papers measure such
     fingers, not this number). -->
<robot name="frog">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.01"/>
      <geometry>
        <cylinder radius="0.055" length="0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l0">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l1">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l2">
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry>
        <box size="0.012 0.016 0.025"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l0">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l1">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l2">
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry>
        <box size="0.012 0.016 0.025"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l0">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l1">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l2">
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry>
        <box size="0.012 0.016 0.025"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l0">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l1">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l2">
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry>
        <box size="0.012 0.016 0.025"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l0">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l1">
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry>
        <box size="0.012 0.016 0.03"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l2">
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry>
        <box size="0.012 0.016 0.025"/>
      </geometry>
    </collision>
  </link>
  <joint name="f0_j0" type="fixed">
    <origin xyz="0.045 0 0" rpy="0 -0 -1.5707963267948963"/>
    <parent link="palm"/>
    <child link="f0_l0"/>
  </joint>
  <joint name="f1_j0" type="fixed">
    <origin xyz="0.013905764746872634 0.04279754323328191 0" rpy="0 -0 -0.31415926535897937"/>
    <parent link="palm"/>
    <child link="f1_l0"/>
  </joint>
  <joint name="f2_j0" type="fixed">
    <origin xyz="-0.036405764746872626 0.026450336353161297 0" rpy="0 -0 0.9424777960769379"/>
    <parent link="palm"/>
    <child link="f2_l0"/>
  </joint>
  <joint name="f3_j0" type="fixed">
    <origin xyz="-0.03640576474687264 -0.026450336353161286 0" rpy="0 -0 2.199114857512855"/>
    <parent link="palm"/>
    <child link="f3_l0"/>
  </joint>
  <joint name="f4_j0" type="fixed">
    <origin xyz="0.013905764746872626 -0.042797543233281915 0" rpy="0 -0 -2.827433388230814"/>
    <parent link="palm"/>
    <child link="f4_l0"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f0_l0"/>
    <child link="f0_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f1_l0"/>
    <child link="f1_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f2_l0"/>
    <child link="f2_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f3_l0"/>
    <child link="f3_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f4_l0"/>
    <child link="f4_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f0_l1"/>
    <child link="f0_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f1_l1"/>
    <child link="f1_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f2_l1"/>
    <child link="f2_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f3_l1"/>
    <child link="f3_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <origin xyz="0 0 0.03"/>
    <parent link="f4_l1"/>
    <child link="f4_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.3962634015954636" effort="0.1" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
</robot>
