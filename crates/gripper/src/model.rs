//! The gripper model: a kinematic tree of links and joints with couplings, the grasp frame,
//! eigengrasps and virtual contacts.

use crate::error::GripperError;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use parry3d_f64::shape::SharedShape;

/// One collision shape of a link, at `X_LS` (shape frame S in link frame L, metres).
#[derive(Clone)]
pub struct Collision {
    pub X_LS: Pose,
    pub shape: SharedShape,
}

impl Collision {
    /// A box with half extents `half` (metres) at `X_LS`.
    pub fn cuboid(X_LS: Pose, half: Vec3) -> Collision {
        Collision {
            X_LS,
            shape: SharedShape::cuboid(half.x, half.y, half.z),
        }
    }

    /// A bar `length` long along the link's +z from its origin, with a cross-section of
    /// `2 half_x` × `2 half_y` (metres): a phalanx, a finger segment, a module.
    pub fn bar(length: f64, half_x: f64, half_y: f64) -> Collision {
        Collision::cuboid(
            Pose::from_translation(Vec3::new(0.0, 0.0, 0.5 * length)),
            Vec3::new(half_x, half_y, 0.5 * length),
        )
    }
}

/// A rigid body of the gripper.
#[derive(Clone)]
pub struct Link {
    pub name: String,
    pub collision: Vec<Collision>,
}

/// How a joint moves its child link (shared with the arms of `graspkit-robot`).
pub use graspkit_spatial::JointKind;

/// A coupled joint: `q = multiplier * q_master + offset` (URDF `<mimic>`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// Index of the master joint in [`Gripper::joints`].
    pub joint: usize,
    pub multiplier: f64,
    pub offset: f64,
}

/// A joint between a parent and a child link.
#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub parent: usize,
    pub child: usize,
    /// Joint frame J in the parent link frame P at zero joint value.
    pub X_PJ: Pose,
    /// Unit axis in J.
    pub axis: Vec3,
    /// Limits (radians or metres), `lower <= upper`.
    pub lower: f64,
    pub upper: f64,
    pub mimic: Option<Mimic>,
    /// Rate of change of this joint while the hand closes, relative to the other joints
    /// of the hand (sign gives the closing direction; 0: does not move when closing).
    /// Ignored for mimic joints, which follow their master.
    pub closing_velocity: f64,
    /// For a mimic joint: keeps closing on its own after a link it does not move has been
    /// stopped by the object (underactuated fingers wrapping around an object).
    pub keeps_closing: bool,
    /// Largest force (N, prismatic) or torque (N·m, revolute) the joint's actuator or
    /// transmission applies (URDF `<limit effort>`); None when not given.
    pub effort: Option<f64>,
    /// A spring acting on the joint (flexures, passive joints of underactuated fingers).
    pub spring: Option<JointSpring>,
}

/// How the hand closes on an object in a pick (what the simulator's lift test does before
/// it lifts).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClosingMode {
    /// The object floats, gravity off, while the fingers close, each driven on its own
    /// until it touches: the first to arrive pushes the object until the others do (a
    /// compliant wrist or a self-centring hand).
    #[default]
    Free,
    /// The object rests on a table under gravity while the fingers close, as in a pick
    /// from a surface: the table holds it up and its friction resists the push; a hand
    /// that would start inside the table cannot grasp.
    OnSupport,
}

impl ClosingMode {
    pub const ALL: [ClosingMode; 2] = [ClosingMode::Free, ClosingMode::OnSupport];
}

/// A linear spring on a joint: generalised force `-stiffness (q - rest)` (N/m and N for a
/// prismatic joint, N·m/rad and N·m for a revolute one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSpring {
    pub stiffness: f64,
    /// Joint value at which the spring is relaxed (metres or radians).
    pub rest: f64,
    /// A stop that stiffens the joint below an angle (flexure backstops).
    pub backstop: Option<crate::tendon::Backstop>,
}

/// A preset contact point on a link: `p_L` (metres) with outward unit normal `n_L`, in the
/// link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VirtualContact {
    pub link: usize,
    pub p_L: Vec3,
    pub n_L: Vec3,
}

/// A named set of virtual contacts (e.g. `pinch` on fingertips, `envelope` on phalanges).
#[derive(Clone, Debug, PartialEq)]
pub struct ContactSet {
    pub name: String,
    pub contacts: Vec<VirtualContact>,
}

/// A driven surface on a link (a conveyor belt): a `length` × `width` rectangle (metres)
/// centred at `p_L` with outward unit normal `n_L`, moving material along the unit drive
/// direction `drive_L` (positive belt speed), all in the link frame. Used to pull objects
/// in or turn them in hand (Velvet Fingers, BOP).
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveSurface {
    pub name: String,
    pub link: usize,
    pub p_L: Vec3,
    pub n_L: Vec3,
    pub drive_L: Vec3,
    pub length: f64,
    pub width: f64,
}

/// Eigengrasps: the joint posture `p = p_m + Σ a_i e_i` from amplitudes `a` (the
/// "Reconfigurable Grasp Planning Pipeline" paper, Eq. 13), over all joints (mimic joints
/// are then overwritten from their masters).
#[derive(Clone, Debug, PartialEq)]
pub struct Eigengrasps {
    pub mean: Vec<f64>,
    pub basis: Vec<Vec<f64>>,
    /// Amplitude bounds per eigengrasp.
    pub bounds: Vec<(f64, f64)>,
}

/// A gripper: links (index 0 is the root, whose frame is the mount frame E), joints in
/// an order where every parent comes before its child, the grasp frame `X_EG`, and grasp
/// metadata. Built only through [`Gripper::new`] and its `with_*` methods, which check
/// the description, and read through its accessors: a `Gripper` is always valid.
#[derive(Clone)]
pub struct Gripper {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    /// Grasp frame G in the mount frame E (CONVENTIONS.md: +z approach, +y closing).
    pub(crate) X_EG: Pose,
    pub(crate) eigengrasps: Eigengrasps,
    pub(crate) contact_sets: Vec<ContactSet>,
    /// Driven surfaces (belts) on links; set with [`Gripper::with_active_surfaces`].
    pub(crate) active_surfaces: Vec<ActiveSurface>,
    /// The grasp planner that suits this hand (`sa`, `normal`, `antipodal`), from the
    /// sidecar's `planner`; None: the application picks by the hand's kinematics.
    pub(crate) planner: Option<String>,
    /// How the hand closes in a pick (the sidecar's `closing_mode`).
    pub(crate) closing_mode: ClosingMode,
    /// The cable of a tendon-driven hand; set with [`Gripper::with_tendon`].
    pub(crate) tendon: Option<crate::tendon::Tendon>,
    /// `parent_joint[l]`: the joint whose child is link l (None for the root).
    parent_joint: Vec<Option<usize>>,
}

impl Gripper {
    /// Checks the description and builds the gripper. `source` (a file or built-in name)
    /// appears in errors. Joints may come in any order; they are sorted parent-first (mimic
    /// indices and eigengrasp vectors, given in the caller's order, follow the sort).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        source: &str,
        name: &str,
        links: Vec<Link>,
        joints: Vec<Joint>,
        X_EG: Pose,
        eigengrasps: Eigengrasps,
        contact_sets: Vec<ContactSet>,
    ) -> Result<Gripper, GripperError> {
        let check = crate::validate::Check { source };
        check.links(&links)?;
        let parent_joint = check.joints(&links, &joints)?;
        check.tree(&links, &joints, &parent_joint)?;
        let (joints, order) = crate::validate::parent_first(joints, &parent_joint);
        let mut parent_joint = vec![None; links.len()];
        for (j, joint) in joints.iter().enumerate() {
            parent_joint[joint.child] = Some(j);
        }
        let eigengrasps = check.eigengrasps(eigengrasps, &order)?;
        check.contact_sets(&contact_sets, links.len())?;
        Ok(Gripper {
            name: name.to_string(),
            links,
            joints,
            X_EG,
            eigengrasps,
            contact_sets,
            active_surfaces: Vec::new(),
            planner: None,
            closing_mode: ClosingMode::Free,
            tendon: None,
            parent_joint,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// Links; index 0 is the root, whose frame is the mount frame E.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// Joints, every parent before its child.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The grasp frame G in the mount frame E (CONVENTIONS.md: +z approach, +y closing).
    pub fn X_EG(&self) -> Pose {
        self.X_EG
    }

    pub fn eigengrasps(&self) -> &Eigengrasps {
        &self.eigengrasps
    }

    /// Named virtual contact sets; the first is the default.
    pub fn contact_sets(&self) -> &[ContactSet] {
        &self.contact_sets
    }

    /// Driven surfaces (belts) on links.
    pub fn active_surfaces(&self) -> &[ActiveSurface] {
        &self.active_surfaces
    }

    /// The grasp planner that suits this hand, from the sidecar (None: the application
    /// picks by the hand's kinematics).
    pub fn planner(&self) -> Option<&str> {
        self.planner.as_deref()
    }

    /// The same gripper under another name.
    pub fn with_name(mut self, name: &str) -> Gripper {
        self.name = name.to_string();
        self
    }

    /// Adds active surfaces, checking that their links exist and their frames are sound.
    pub fn with_active_surfaces(
        mut self,
        surfaces: Vec<ActiveSurface>,
    ) -> Result<Gripper, GripperError> {
        for a in &surfaces {
            let el = || format!("active surface '{}'", a.name);
            if a.link >= self.links.len() {
                return Err(GripperError::new(
                    &self.name,
                    el(),
                    "its link does not exist",
                ));
            }
            let (n, d) = (a.n_L.length(), a.drive_L.length());
            if !((n - 1.0).abs() < 1e-6
                && (d - 1.0).abs() < 1e-6
                && a.n_L.dot(a.drive_L).abs() < 1e-6)
            {
                return Err(GripperError::new(
                    &self.name,
                    el(),
                    "normal and drive must be orthogonal unit vectors",
                ));
            }
            if !(a.length > 0.0
                && a.width > 0.0
                && a.length.is_finite()
                && a.width.is_finite()
                && a.p_L.is_finite())
            {
                return Err(GripperError::new(
                    &self.name,
                    el(),
                    "length and width must be positive, the centre finite",
                ));
            }
        }
        self.active_surfaces = surfaces;
        Ok(self)
    }

    /// How the hand closes in a pick, for the simulator's lift test.
    pub fn closing_mode(&self) -> ClosingMode {
        self.closing_mode
    }

    /// The same gripper closing in `mode`.
    pub fn with_closing_mode(mut self, mode: ClosingMode) -> Gripper {
        self.closing_mode = mode;
        self
    }

    /// The same gripper with `planner` as its default grasp planner.
    pub fn with_planner(mut self, planner: &str) -> Gripper {
        self.planner = Some(planner.to_string());
        self
    }

    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The joint whose child is `link` (None for the root).
    pub fn parent_joint(&self, link: usize) -> Option<usize> {
        self.parent_joint[link]
    }

    /// Whether no joint moves link `link` relative to the mount: the root and its fixed
    /// children (the palm, a base plate).
    pub fn is_fixed_to_root(&self, link: usize) -> bool {
        let mut l = link;
        while let Some(j) = self.parent_joint.get(l).copied().flatten() {
            if self.joints[j].kind != JointKind::Fixed {
                return false;
            }
            l = self.joints[j].parent;
        }
        true
    }

    /// Overwrites mimic joints from their masters.
    pub fn apply_mimic(&self, q: &mut [f64]) {
        for (j, joint) in self.joints.iter().enumerate() {
            if let Some(m) = joint.mimic {
                q[j] = m.multiplier * q[m.joint] + m.offset;
            }
        }
    }

    /// Clamps every joint to its limits, then applies couplings.
    pub fn clamp(&self, q: &mut [f64]) {
        for (v, joint) in q.iter_mut().zip(&self.joints) {
            *v = v.clamp(joint.lower, joint.upper);
        }
        self.apply_mimic(q);
    }

    /// The hand as it moves through free space at eigengrasp amplitudes `amplitudes`: the
    /// [`Gripper::posture`], with every underactuated joint (`keeps_closing`) that has a
    /// spring at the spring's rest (within limits), as nothing pushes it away from there.
    /// The Velvet Fingers paper (§III) plans with this model: one proximal angle α and
    /// extended distal links; closing (`graspkit_mechanics::close`) starts from the
    /// coupled [`Gripper::posture`] at the same amplitudes.
    pub fn approach_posture(&self, amplitudes: &[f64]) -> Vec<f64> {
        let mut q = self.posture(amplitudes);
        for (v, joint) in q.iter_mut().zip(&self.joints) {
            if let (true, Some(spring)) = (joint.keeps_closing, joint.spring) {
                *v = spring.rest.clamp(joint.lower, joint.upper);
            }
        }
        q
    }

    /// Joint values from eigengrasp amplitudes: `p_m + Σ a_i e_i`, amplitudes clamped to
    /// their bounds, joints to their limits, couplings applied.
    pub fn posture(&self, amplitudes: &[f64]) -> Vec<f64> {
        let eg = &self.eigengrasps;
        let mut q = eg.mean.clone();
        for ((e, a), (lo, hi)) in eg.basis.iter().zip(amplitudes).zip(&eg.bounds) {
            let a = a.clamp(*lo, *hi);
            for (qj, ej) in q.iter_mut().zip(e) {
                *qj += a * ej;
            }
        }
        self.clamp(&mut q);
        q
    }

    /// The hand fully open: every actuated joint at the limit its closing motion moves
    /// away from (joints that do not close at their lower limit), couplings applied.
    pub fn open_posture(&self) -> Vec<f64> {
        let mut q: Vec<f64> = self
            .joints
            .iter()
            .map(|j| {
                if j.kind == JointKind::Fixed {
                    0.0
                } else if j.closing_velocity < 0.0 {
                    j.upper
                } else {
                    j.lower
                }
            })
            .collect();
        self.apply_mimic(&mut q);
        q
    }

    /// Joints that are driven directly (not fixed, not mimic).
    pub fn actuated_joints(&self) -> impl Iterator<Item = usize> + '_ {
        self.joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.kind != JointKind::Fixed && j.mimic.is_none())
            .map(|(i, _)| i)
    }

    /// The contact set called `name`.
    pub fn contact_set(&self, name: &str) -> Option<&ContactSet> {
        self.contact_sets.iter().find(|s| s.name == name)
    }

    /// For a parallel jaw (every moving joint prismatic, jaws meeting at the lower limits,
    /// as in every built-in jaw and the Franka hand): the opening at joints `q`, the sum of
    /// each jaw's travel from its lower limit (metres). None for any other hand.
    pub fn jaw_opening(&self, q: &[f64]) -> Option<f64> {
        let moving = || {
            self.joints
                .iter()
                .zip(q)
                .filter(|(j, _)| j.kind != JointKind::Fixed)
        };
        if moving().next().is_none() || moving().any(|(j, _)| j.kind != JointKind::Prismatic) {
            return None;
        }
        Some(moving().map(|(j, v)| v - j.lower).sum())
    }

    /// The widest jaw opening (metres), for a parallel jaw (see [`Gripper::jaw_opening`]).
    pub fn max_jaw_opening(&self) -> Option<f64> {
        let upper: Vec<f64> = self.joints.iter().map(|j| j.upper).collect();
        self.jaw_opening(&upper)
    }
}
