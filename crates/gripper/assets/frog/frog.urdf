<?xml version="1.0"?>
<!-- graspkit's FROG (thesis ch. 4, §4.1.1), collision envelope only; grasp metadata,
     flexure springs and the cable in frog.yaml. Written by scripts/frog_asset.py.
     From the thesis: five fingers, each three links joined by two flexures; one
     tension-controlled cable routed around the backs of the fingers over roller guides,
     through the first finger's proximal flexure centre to a 23 mm spool; 10 N design
     tension; teflon bowden tube (mu 0.1) the only sliding friction; 180 mm across, ideal
     largest grasp 130 mm; proximal joint softer than the distal seen from the cable.
     Assumed (the thesis gives no drawing dimensions): finger centre lines on a 72 mm
     radius (inner faces 130 mm apart), links 20 (glued base), 38 (proximal)
     and 40 mm (distal), 20 mm wide, 14 mm thick; flexure axes on the link centre
     line, the proximal bending -20..50 degrees, the distal -20..40 (then the tips meet; further, the
     guides meet near the hand's axis and the cable's pentagon folds); a guide on each distal link's back, 32 mm up it
     (near the tip: the long lever the thesis's 4.7 eps / 1.6 eps contact forces imply);
     the cable a pentagon through the guides, anchored at finger 0's guide and
     leaving from it to the spool through that finger's proximal flexure centre; the
     bowden tube a quarter turn (pi/2 rad; the thesis gives its mu, not its wrap). Flexures: proximal 0.048 N m/rad (the instantaneous
     stiffness of graspkit's reference flexure, crates/frog), distal twice that (thicker,
     so it bends little before the proximal link touches), a backstop adding 2.4 N m/rad
     below straight. The joint efforts (0.8 N m) are for the kinematic planner only: the
     simulator drives the cable. -->
<robot name="frog">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.01"/>
      <geometry>
        <cylinder radius="0.09" length="0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l0">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.014 0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l1">
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry>
        <box size="0.02 0.014 0.038"/>
      </geometry>
    </collision>
  </link>
  <link name="f0_l2">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.02 0.014 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l0">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.014 0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l1">
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry>
        <box size="0.02 0.014 0.038"/>
      </geometry>
    </collision>
  </link>
  <link name="f1_l2">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.02 0.014 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l0">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.014 0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l1">
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry>
        <box size="0.02 0.014 0.038"/>
      </geometry>
    </collision>
  </link>
  <link name="f2_l2">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.02 0.014 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l0">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.014 0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l1">
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry>
        <box size="0.02 0.014 0.038"/>
      </geometry>
    </collision>
  </link>
  <link name="f3_l2">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.02 0.014 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l0">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.014 0.02"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l1">
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry>
        <box size="0.02 0.014 0.038"/>
      </geometry>
    </collision>
  </link>
  <link name="f4_l2">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.02 0.014 0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="f0_j0" type="fixed">
    <origin xyz="0.072 0 0" rpy="0 0 -1.5708"/>
    <parent link="palm"/>
    <child link="f0_l0"/>
  </joint>
  <joint name="f1_j0" type="fixed">
    <origin xyz="0.0222492 0.0684761 0" rpy="0 0 -0.314159"/>
    <parent link="palm"/>
    <child link="f1_l0"/>
  </joint>
  <joint name="f2_j0" type="fixed">
    <origin xyz="-0.0582492 0.0423205 0" rpy="0 0 0.942478"/>
    <parent link="palm"/>
    <child link="f2_l0"/>
  </joint>
  <joint name="f3_j0" type="fixed">
    <origin xyz="-0.0582492 -0.0423205 0" rpy="0 0 2.19911"/>
    <parent link="palm"/>
    <child link="f3_l0"/>
  </joint>
  <joint name="f4_j0" type="fixed">
    <origin xyz="0.0222492 -0.0684761 0" rpy="0 0 3.45575"/>
    <parent link="palm"/>
    <child link="f4_l0"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <origin xyz="0 0 0.02"/>
    <parent link="f0_l0"/>
    <child link="f0_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.872665" effort="0.8" velocity="0"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <origin xyz="0 0 0.02"/>
    <parent link="f1_l0"/>
    <child link="f1_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.872665" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <origin xyz="0 0 0.02"/>
    <parent link="f2_l0"/>
    <child link="f2_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.872665" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <origin xyz="0 0 0.02"/>
    <parent link="f3_l0"/>
    <child link="f3_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.872665" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <origin xyz="0 0 0.02"/>
    <parent link="f4_l0"/>
    <child link="f4_l1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.872665" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <origin xyz="0 0 0.038"/>
    <parent link="f0_l1"/>
    <child link="f0_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.698132" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <origin xyz="0 0 0.038"/>
    <parent link="f1_l1"/>
    <child link="f1_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.698132" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <origin xyz="0 0 0.038"/>
    <parent link="f2_l1"/>
    <child link="f2_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.698132" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <origin xyz="0 0 0.038"/>
    <parent link="f3_l1"/>
    <child link="f3_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.698132" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <origin xyz="0 0 0.038"/>
    <parent link="f4_l1"/>
    <child link="f4_l2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.698132" effort="0.8" velocity="0"/>
    <mimic joint="f0_j1" multiplier="1" offset="0"/>
  </joint>
</robot>
