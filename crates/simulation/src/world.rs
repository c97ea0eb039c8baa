//! A gripper and an object in a rapier world.
//!
//! World frame W is the object's mesh frame O at the start, with gravity along −z of W.
//! The palm (the gripper's root link) is a kinematic body that follows a commanded wrist
//! trajectory; every other link is a dynamic body joined to its parent by a rapier joint at
//! the URDF joint frame, driven by a force-based motor whose force or torque is capped.

use crate::belts::{Belt, belt_contacts, update_belts};
use crate::build::{add_joints, add_links, add_object, physics_world, rigid_to_root};
use crate::drive::{FOLLOW_DAMPING, FOLLOW_STIFFNESS, flexure_motor, joint_axis, with_stop};
pub use crate::drive::{JointDrive, Wrap};
use crate::hooks::ContactHooks;
use crate::object::SimObject;
use crate::viscoelastic::{FlexureState, Viscoelastic};
use graspkit_gripper::{Gripper, JointKind};
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use rapier3d_f64::prelude::*;

/// Engine settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimSettings {
    /// Time step, seconds: 1/960 s with 4 substeps (the solver work of 1/240 s with 16).
    /// At 1/240 s with 8 substeps, with the jaws' back-drive damping, a 50 g box between
    /// 40 N jaws jittered at 2.4 mm/s and a 12 mm plate was held by 25 of 58 planned
    /// grasps (58 now, as in MuJoCo); without the damping the plate fell out of 56 and a
    /// 35 g lemon out of 32 of 40. It costs 3.8 times the time per lift test
    /// (docs/benchmarks.md).
    pub dt: f64,
    /// Friction coefficient of every contact between hand and object.
    pub mu: f64,
    /// Density of the gripper's links, kg/m³ (an assumption: URDFs here carry no inertia).
    pub link_density: f64,
    /// rapier's substeps per step (4 at 1/960 s; 2 let a 50 g box between 40 N jaws
    /// creep 1.9 mm in 5 s).
    pub solver_iterations: usize,
    /// PGS iterations per substep: with one (rapier's default) a held object crept down
    /// the jaws by centimetres over a lift at four times the friction it needed (measured
    /// with per-point friction and contact recycling; see docs/benchmarks.md for the
    /// friction-limit check at 2 and 4).
    pub pgs_iterations: usize,
    /// PGS iterations when a joint's parent is itself jointed (fingers with several
    /// phalanges): with 4, two limits active at once along a chain gave way (a proximal
    /// joint 2 rad past its stop under 1 N·m, reproduced with rapier alone); 16 hold.
    pub chain_pgs_iterations: usize,
    /// rapier's length unit, metres: its allowed penetration (0.005 length units, 5 mm at
    /// its default of 1 m) and prediction distance scale with it; grasping needs
    /// sub-millimetre contacts.
    pub length_unit: f64,
    /// Natural frequency of rapier's soft contacts, Hz (its default, 30, lets a 40 N
    /// squeeze sink a light jaw 8 mm into the object; 300 keeps it under 0.5 mm).
    pub contact_hz: f64,
    /// Natural frequency of the joints' constraints, Hz.
    pub joint_hz: f64,
    /// rapier's contact recycling (reusing last step's contacts while bodies barely move)
    /// once the hand moves. Off: with it, a 0.3 kg bottle held with twenty times the
    /// friction it needs crept 3 cm down the jaws during the shake (0 of 20 planned grasps
    /// held; 16 without). While closing it stays on: without it the reported contact
    /// forces jitter by ±30 % step to step.
    pub contact_recycling: bool,
    /// Reduced-coordinate (multibody) joints instead of impulse joints. Off by default:
    /// they keep joint limits exactly, but a two-jaw lift held at 0.76 of the friction
    /// limit m (g + a) / (2 μ) (impulse joints: 1.05), i.e. they over-grip.
    pub multibody: bool,
    /// Once gravity is on, hand–object contacts resist spin about their normal with the
    /// patch's mean lever arm instead of its corners' ([`crate::patch`]): without it, two
    /// pads held a box gripped 5–9 cm from its centre of mass at 0.55 of the squeeze the
    /// limit surface needs (`tests/quasi_static.rs`).
    pub patch_torsion: bool,
    /// Once squeezing, each driven joint without a spring resists motion with up to this
    /// fraction of its effort (a gear train is not freely back-drivable); see
    /// [`GraspWorld::squeeze`].
    pub jaw_damping: f64,
    /// Force along its drive at which a belt's motor stalls, N. 40: BOP's gearbox is
    /// sized so its belts slip before the motor stalls at a 40 N contact force and μ = 1
    /// (thesis §3.1.2); the motor's own figure is not published (an assumption).
    pub belt_stall_force: f64,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            dt: 1.0 / 960.0,
            mu: 0.8,
            link_density: 1500.0,
            solver_iterations: 4,
            pgs_iterations: 4,
            chain_pgs_iterations: 16,
            length_unit: 0.1,
            contact_hz: 300.0,
            joint_hz: 1.0e6,
            contact_recycling: false,
            multibody: false,
            patch_torsion: true,
            jaw_damping: 0.1,
            belt_stall_force: 40.0,
        }
    }
}

/// A joint as rapier holds it: reduced-coordinate (multibody) joints keep chains exact; a
/// joint that would close a loop falls back to an impulse joint.
#[derive(Clone, Copy, Debug)]
pub(crate) enum JointHandle {
    Multibody(MultibodyJointHandle),
    Impulse(ImpulseJointHandle),
    /// A fixed joint between links moved together with the palm (no rapier joint).
    Rigid,
}

/// The joint data of `h` in `world`, to change its motor.
fn joint_data(world: &mut PhysicsWorld, h: JointHandle) -> Option<&mut GenericJoint> {
    match h {
        JointHandle::Impulse(h) => world.impulse_joints.get_mut(h, true).map(|j| &mut j.data),
        JointHandle::Multibody(h) => {
            let (mb, link) = world.multibody_joints.get_mut(h)?;
            mb.link_mut(link).map(|l| &mut l.joint.data)
        }
        JointHandle::Rigid => None,
    }
}

/// Collision groups: hand links touch the object only (never each other).
pub(crate) const HAND: Group = Group::GROUP_1;
pub(crate) const OBJECT: Group = Group::GROUP_2;
/// The table of a pick from a surface ([`GraspWorld::add_support`]).
pub(crate) const SUPPORT: Group = Group::GROUP_3;

/// Half extents of the support's slab, metres: wider than any object and hand here.
const SUPPORT_HALF: Vec3 = Vec3::new(1.0, 1.0, 0.05);

/// The simulated scene.
pub struct GraspWorld {
    pub world: PhysicsWorld,
    pub object: RigidBodyHandle,
    pub object_collider: ColliderHandle,
    /// One body per gripper link (link 0, the palm, is kinematic).
    pub links: Vec<RigidBodyHandle>,
    /// Per gripper joint: its rapier joint.
    joints: Vec<JointHandle>,
    pub drives: Vec<JointDrive>,
    /// `X_GE`: the mount frame E in the grasp frame G.
    pub X_GE: Pose,
    /// The start value of every joint.
    pub q0: Vec<f64>,
    kinds: Vec<JointKind>,
    /// Joint frames and axes, for applying actuator efforts.
    frames: Vec<(usize, usize, Pose, Vec3)>,
    /// Joint limits (lower, upper).
    limits: Vec<(f64, f64)>,
    /// Joint springs (rest, stiffness): they act on driven joints too once squeezing.
    springs: Vec<Option<(f64, f64)>>,
    /// Back-drive resistance of squeezing drives, as a fraction of their effort.
    jaw_damping: f64,
    /// Signed efforts applied per joint while squeezing (after [`GraspWorld::squeeze`]).
    efforts: Vec<(usize, f64)>,
    /// The gripper's belts (active surfaces), in its order.
    belts: Vec<Belt>,
    /// Force at which a belt's motor stalls, N.
    belt_stall_force: f64,
    /// The table under the object, once added.
    pub(crate) support: Option<ColliderHandle>,
    /// Links other than the palm held to it by fixed joints (kinematic, moved with it),
    /// with their pose in the palm's frame E.
    fixed_to_palm: Vec<(usize, Pose)>,
    /// Per joint: its viscoelastic flexure's state, once set ([`GraspWorld::set_viscoelastic`]).
    viscoelastic: Vec<Option<FlexureState>>,
}

impl GraspWorld {
    /// The object at rest at the origin of W and the hand at `X_OG` with joints `q0`, each
    /// joint driven as `drives` says.
    pub fn new(
        gripper: &Gripper,
        object: &SimObject,
        X_OG: &Pose,
        q0: &[f64],
        drives: &[JointDrive],
        settings: &SimSettings,
    ) -> GraspWorld {
        let mut world = physics_world(gripper, settings);
        let (object_body, object_collider) = add_object(&mut world, object, settings);
        let X_OE = *X_OG * gripper.X_EG().inverse();
        let rigid = rigid_to_root(gripper);
        let (links, belts) = add_links(&mut world, gripper, &X_OE, q0, &rigid, settings);
        let joints = add_joints(&mut world, gripper, &links, q0, drives, &rigid, settings);
        let X_EW = world.bodies[links[0]].position().inverse();
        let fixed_to_palm = (1..links.len())
            .filter(|&l| rigid[l])
            .map(|l| (l, X_EW * *world.bodies[links[l]].position()))
            .collect();
        GraspWorld {
            world,
            object: object_body,
            object_collider,
            links,
            joints,
            drives: drives.to_vec(),
            X_GE: X_OG.inverse() * X_OE,
            q0: q0.to_vec(),
            kinds: gripper.joints().iter().map(|j| j.kind).collect(),
            frames: gripper
                .joints()
                .iter()
                .map(|j| (j.parent, j.child, j.X_PJ, j.axis.normalize_or(Vec3::X)))
                .collect(),
            limits: gripper
                .joints()
                .iter()
                .map(|j| (j.lower, j.upper))
                .collect(),
            springs: gripper
                .joints()
                .iter()
                .map(|j| j.spring.map(|s| (s.rest, s.stiffness)))
                .collect(),
            efforts: Vec::new(),
            jaw_damping: settings.jaw_damping,
            belts,
            belt_stall_force: settings.belt_stall_force,
            support: None,
            viscoelastic: Vec::new(),
            fixed_to_palm,
        }
    }

    /// Makes every flexure viscoelastic with `model`'s shape scaled by its stiffness,
    /// relaxed where its joint is now.
    pub fn set_viscoelastic(&mut self, model: &Viscoelastic) {
        let dt = self.world.integration_parameters.dt;
        self.viscoelastic = (0..self.drives.len())
            .map(|j| match self.drives[j] {
                JointDrive::Flexure {
                    rest, stiffness, ..
                } => Some(FlexureState::new(
                    model,
                    rest,
                    stiffness,
                    self.joint_value(j),
                    dt,
                )),
                _ => None,
            })
            .collect();
    }

    /// The support's pose in W when its top face is at height `top` (metres).
    pub fn support_pose(top: f64) -> Pose {
        Pose::from_translation(Vec3::new(0.0, 0.0, top - SUPPORT_HALF.z))
    }

    /// The support's shape: a slab, [`GraspWorld::support_pose`] placing it.
    pub fn support_shape() -> SharedShape {
        SharedShape::cuboid(SUPPORT_HALF.x, SUPPORT_HALF.y, SUPPORT_HALF.z)
    }

    /// Adds a fixed table whose top face is at height `top` of W (metres), touching the
    /// object and the hand, with friction `mu` against both.
    pub fn add_support(&mut self, top: f64, mu: f64) {
        let collider = ColliderBuilder::new(Self::support_shape())
            .position(Self::support_pose(top))
            .friction(mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .collision_groups(InteractionGroups::new(
                SUPPORT,
                HAND | OBJECT,
                InteractionTestMode::And,
            ))
            .build();
        self.support = Some(self.world.colliders.insert(collider));
    }

    /// Pose of link `l` in W.
    pub fn link_pose(&self, l: usize) -> Pose {
        *self.world.bodies[self.links[l]].position()
    }

    /// Pose of the object's frame O in W.
    pub fn object_pose(&self) -> Pose {
        *self.world.bodies[self.object].position()
    }

    /// The grasp frame G in W (from the palm's pose).
    pub fn grasp_frame(&self) -> Pose {
        self.link_pose(0) * self.X_GE.inverse()
    }

    /// The present value of joint `j` (radians or metres), from the bodies' poses.
    pub fn joint_value(&self, j: usize) -> f64 {
        let (parent, child, X_PJ, axis) = self.frames[j];
        let X_JC = (self.link_pose(parent) * X_PJ).inverse() * self.link_pose(child);
        match self.kinds[j] {
            JointKind::Prismatic => X_JC.translation.dot(axis),
            JointKind::Revolute => {
                // Signed angle about the axis in (−π, π].
                let r = X_JC.rotation;
                let a = 2.0 * Vec3::new(r.x, r.y, r.z).dot(axis).atan2(r.w);
                if a > std::f64::consts::PI {
                    a - std::f64::consts::TAU
                } else if a <= -std::f64::consts::PI {
                    a + std::f64::consts::TAU
                } else {
                    a
                }
            }
            JointKind::Fixed => 0.0,
        }
    }

    /// The present value of every joint, in the gripper's joint order.
    pub fn joint_values(&self, gripper: &Gripper) -> Vec<f64> {
        (0..gripper.joints().len())
            .map(|j| self.joint_value(j))
            .collect()
    }

    /// Commands the palm, and the links fixed to it, to `X_WE` at the end of the next step.
    pub fn move_palm(&mut self, X_WE: Pose) {
        self.world.bodies[self.links[0]].set_next_kinematic_position(X_WE);
        for &(l, X_EL) in &self.fixed_to_palm {
            self.world.bodies[self.links[l]].set_next_kinematic_position(X_WE * X_EL);
        }
    }

    /// Switches rapier's contact recycling.
    pub fn set_contact_recycling(&mut self, on: bool) {
        self.world.integration_parameters.contact_recycling = on;
    }

    /// Switches the patch-torsion correction of the hand–object contacts (see
    /// [`crate::patch`]) on or off. Off while closing: rapier skips contact recycling for
    /// pairs with a hook, and closing's contact forces are read with recycling on.
    pub fn set_patch_torsion(&mut self, on: bool) {
        if let Some(c) = self.world.colliders.get_mut(self.object_collider) {
            c.set_active_hooks(if on {
                ActiveHooks::MODIFY_SOLVER_CONTACTS
            } else {
                ActiveHooks::empty()
            });
        }
    }

    /// Turns gravity on or off.
    pub fn set_gravity(&mut self, on: bool) {
        self.world.gravity = if on {
            Vec3::new(0.0, 0.0, -9.80665)
        } else {
            Vec3::ZERO
        };
    }

    /// From now on, every velocity-driven joint pushes toward closing with exactly its
    /// effort limit, applied as a force (prismatic) or torque (revolute) between its parent
    /// and child links, and its velocity motor is switched off. Why: a velocity motor in
    /// rapier's PGS solver only reaches the force that stops the light finger body in one
    /// step (a fraction of a newton for a 10 g jaw), not its force limit, so a blocked
    /// joint would barely squeeze; an applied effort is the force-controlled grasp itself.
    ///
    /// Underactuated joints ([`JointDrive::Follow`] with a [`Wrap`]) leave their master's
    /// position and are driven by their transmission's effort against their spring.
    pub fn squeeze(&mut self) {
        self.efforts.clear();
        for (j, d) in self.drives.iter().enumerate() {
            let axis = joint_axis(self.kinds[j]);
            let Some(joint) = joint_data(&mut self.world, self.joints[j]) else {
                continue;
            };
            let effort = match *d {
                JointDrive::Velocity { target, max_effort } => target.signum() * max_effort,
                JointDrive::Follow { wrap: Some(w), .. } => w.effort,
                _ => continue,
            };
            // The motor lets go; a flexure or return spring keeps resisting the actuator.
            match self.springs[j] {
                Some((rest, k)) => {
                    joint.set_motor_position(axis, rest, k, 0.02 * k);
                    joint.set_motor_max_force(axis, f64::MAX);
                }
                None => {
                    // The drive resists being back-driven (with up to `jaw_damping` of its
                    // effort): without it the jaws and the object between them, pushed by
                    // balanced efforts, kept the common velocity closing left them and
                    // drifted along the closing axis into an end stop (a 12 mm plate
                    // bounced out between the two stops; 2 of 58 grasps held, 58 with it).
                    joint.set_motor_velocity(axis, 0.0, 1.0);
                    joint.set_motor_max_force(axis, self.jaw_damping * effort.abs());
                }
            }
            self.efforts.push((j, effort));
        }
    }

    /// True once [`GraspWorld::squeeze`] has been called.
    pub fn squeezing(&self) -> bool {
        !self.efforts.is_empty()
    }

    fn apply_efforts(&mut self) {
        for &h in &self.links {
            if let Some(b) = self.world.bodies.get_mut(h) {
                b.reset_forces(true);
                b.reset_torques(true);
            }
        }
        for &(j, effort) in &self.efforts {
            // An actuator at its end stop pushes no further. Why: rapier's impulse-joint
            // limits give way (by up to a radian over a second, measured) under a steady
            // applied torque, where a real servo or tendon stops at its range.
            let (lower, upper) = self.limits[j];
            let q = self.joint_value(j);
            let margin = 1e-3;
            if (effort > 0.0 && q >= upper - margin) || (effort < 0.0 && q <= lower + margin) {
                continue;
            }
            let (parent, child, X_PJ, axis) = self.frames[j];
            let X_WJ = self.link_pose(parent) * X_PJ;
            let e = X_WJ.rotation * axis * effort;
            let prismatic = self.kinds[j] == JointKind::Prismatic;
            for (link, sign) in [(child, 1.0), (parent, -1.0)] {
                if let Some(b) = self.world.bodies.get_mut(self.links[link])
                    && b.is_dynamic()
                {
                    if prismatic {
                        b.add_force(e * sign, true);
                    } else {
                        b.add_torque(e * sign, true);
                    }
                }
            }
        }
    }

    /// Advances one step, first updating the targets of following joints.
    pub fn step(&mut self, gripper: &Gripper) {
        self.step_with(gripper, |_| {});
    }

    /// [`GraspWorld::step`] with `loads` adding forces to the bodies before the physics
    /// step (after the joint efforts; forces last one step).
    pub fn step_with(&mut self, gripper: &Gripper, loads: impl FnOnce(&mut PhysicsWorld)) {
        self.apply_efforts();
        self.update_flexures();
        loads(&mut self.world);
        if self
            .drives
            .iter()
            .any(|d| matches!(d, JointDrive::Follow { .. }))
        {
            let q = self.joint_values(gripper);
            for (j, d) in self.drives.iter().enumerate() {
                if let JointDrive::Follow {
                    master,
                    multiplier,
                    offset,
                    max_effort,
                    wrap,
                } = *d
                    && !(wrap.is_some() && self.squeezing())
                    && let Some(joint) = joint_data(&mut self.world, self.joints[j])
                {
                    let axis = joint_axis(self.kinds[j]);
                    joint.set_motor_position(
                        axis,
                        multiplier * q[master] + offset,
                        FOLLOW_STIFFNESS * max_effort.max(1e-3),
                        FOLLOW_DAMPING * max_effort.max(1e-3),
                    );
                }
            }
        }
        let hooks = ContactHooks {
            object: self.object_collider,
            belts: &self.belts,
        };
        self.world.step_with_events(&hooks, &());
        let dt = self.world.integration_parameters.dt;
        update_belts(
            &mut self.belts,
            &self.world,
            self.object_collider,
            self.belt_stall_force,
            dt,
        );
    }

    /// Flexure springs switch stiffness at their backstops; viscoelastic ones relax.
    fn update_flexures(&mut self) {
        for j in 0..self.drives.len() {
            let q = self.joint_value(j);
            let motor = match (self.viscoelastic.get_mut(j), self.drives[j]) {
                (
                    Some(Some(state)),
                    JointDrive::Flexure {
                        damping,
                        backstop,
                        closed,
                        ..
                    },
                ) => {
                    state.advance(q);
                    let (target, k) = with_stop(state.motor(), backstop, closed, q);
                    Some((target, k, damping))
                }
                _ => flexure_motor(&self.drives[j], || q),
            };
            if let Some((target, k, c)) = motor
                && let Some(joint) = joint_data(&mut self.world, self.joints[j])
            {
                joint.set_motor_position(joint_axis(self.kinds[j]), target, k, c);
            }
        }
    }

    /// The gripper's belts: commands, speeds, loads and travel.
    pub fn belts(&self) -> &[Belt] {
        &self.belts
    }

    /// Commands belt `i` (in the gripper's active-surface order) to run at `speed` m/s
    /// along its drive direction from the next step on.
    pub fn set_belt_speed(&mut self, i: usize, speed: f64) {
        if let Some(b) = self.belts.get_mut(i) {
            b.command = speed;
            b.speed = speed;
        }
    }

    /// Where each belt touches the object, in W: the mean of its contact points in the
    /// last step (None where a belt does not touch).
    pub fn belt_contacts(&self) -> Vec<Option<Vec3>> {
        belt_contacts(&self.belts, &self.world, self.object_collider)
    }

    /// Commands every belt to `speed` m/s (the Velvet pull-in).
    pub fn set_all_belt_speeds(&mut self, speed: f64) {
        for i in 0..self.belts.len() {
            self.set_belt_speed(i, speed);
        }
    }

    /// Applies `force` (N, in W) at the object's centre of mass for the next steps.
    pub fn push_object(&mut self, force: Vec3) {
        if let Some(b) = self.world.bodies.get_mut(self.object) {
            b.reset_forces(true);
            b.add_force(force, true);
        }
    }

    /// Makes the object a fixed body (clamped where it is now), or (false) dynamic again.
    pub fn fix_object(&mut self, fixed: bool) {
        if let Some(b) = self.world.bodies.get_mut(self.object) {
            let kind = if fixed {
                RigidBodyType::Fixed
            } else {
                RigidBodyType::Dynamic
            };
            b.set_body_type(kind, true);
        }
    }
}
