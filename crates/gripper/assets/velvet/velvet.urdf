<?xml version="1.0"?>
<!-- A Velvet Fingers-like gripper: the collision envelope, not the CAD (graspkit's own
     model; grasp metadata in velvet.yaml). Two fingers, each a proximal and a distal
     phalanx on a palm, one actuated open/close DoF, underactuated distal joints.
     Palm 80 x 100 x 40 mm from the mount frame (+z toward the fingers). The fingers stand
     on the palm top at y = +-40 mm and flex about +-x toward each other; phalanges 60 mm
     (proximal) and 50 mm (distal) long, 30 mm wide, 20 mm thick. The distal joints follow
     the proximal ones at half rate until the proximal phalanx is blocked, then wrap on
     (keeps_closing): an object at the fingertips is pinched by the distal phalanges, one
     deep in the hand is enveloped by both. A conveyor belt runs along the inner face of
     each phalanx (active_surfaces), its contact side moving toward the palm.
     Assumptions (the Velvet Fingers papers give no figures): the proximal joints' torque,
     1 N m (a small geared DC motor through the finger tendon); the distal return spring,
     0.05 N m/rad (soft enough that the closing torque folds it once the proximal phalanx
     is blocked, stiff enough to hold it straight in air). -->
<robot name="velvet">
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry>
        <box size="0.08 0.1 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="left_proximal">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry>
        <box size="0.03 0.02 0.06"/>
      </geometry>
    </collision>
  </link>
  <link name="left_distal">
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry>
        <box size="0.03 0.02 0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="right_proximal">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry>
        <box size="0.03 0.02 0.06"/>
      </geometry>
    </collision>
  </link>
  <link name="right_distal">
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry>
        <box size="0.03 0.02 0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="left_proximal_joint" type="revolute">
    <origin xyz="0 0.04 0.04"/>
    <parent link="palm"/>
    <child link="left_proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="0"/>
  </joint>
  <joint name="right_proximal_joint" type="revolute">
    <origin xyz="0 -0.04 0.04" rpy="0 -0 3.141592653589793"/>
    <parent link="palm"/>
    <child link="right_proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="0"/>
    <mimic joint="left_proximal_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="left_distal_joint" type="revolute">
    <origin xyz="0 0 0.06"/>
    <parent link="left_proximal"/>
    <child link="left_distal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.6" effort="0" velocity="0"/>
    <mimic joint="left_proximal_joint" multiplier="0.5" offset="0"/>
  </joint>
  <joint name="right_distal_joint" type="revolute">
    <origin xyz="0 0 0.06"/>
    <parent link="right_proximal"/>
    <child link="right_distal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.6" effort="0" velocity="0"/>
    <mimic joint="left_proximal_joint" multiplier="0.5" offset="0"/>
  </joint>
</robot>
