//! Modular grippers generated from a description: fingers as chains of identical 1-DoF
//! modules on a base of type linear, circular or opposable (the modular-grasping paper's
//! Fig. 2–3). The design search ([`crate::search`]) enumerates these descriptions.

use graspkit_gripper::GripperError;
use graspkit_gripper::model::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

/// One module: a link `length` long with a square `width` × `width` cross-section and one
/// revolute joint at its base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModuleSpec {
    /// Metres.
    pub length: f64,
    /// Metres.
    pub width: f64,
    /// Servo stall torque, N·m.
    pub torque_limit: f64,
    /// Kilograms.
    pub mass: f64,
    /// Joint range, radians (symmetric about straight).
    pub range: f64,
}

impl ModuleSpec {
    /// The paper's "Y1" module: 80 mm long, 50 × 50 mm (the paper's figures), an RC servo
    /// of 1.5 N·m stall torque, 60 g and ±90° (assumptions: the paper gives neither the
    /// mass nor the torque, and `graspkit design` says so under its table).
    pub const Y1: ModuleSpec = ModuleSpec {
        length: 0.08,
        width: 0.05,
        torque_limit: 1.5,
        mass: 0.06,
        range: PI / 2.0,
    };
}

/// How the fingers stand on the base.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    /// In one row along x, all bending toward -y.
    Linear,
    /// Evenly around a circle, bending toward its centre.
    Circular,
    /// Two facing rows (the first half of the fingers at +y, the rest at -y).
    Opposable,
    /// The paper's one-opposable-finger base: the first (longest) finger alone at -y as a
    /// thumb, facing the others in a row at +y. For three fingers it differs from
    /// [`BaseType::Opposable`], which sets the last finger alone, only when the fingers
    /// differ in length.
    Thumb,
}

impl BaseType {
    /// In the search's order.
    pub const ALL: [BaseType; 4] = [
        BaseType::Linear,
        BaseType::Circular,
        BaseType::Opposable,
        BaseType::Thumb,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            BaseType::Linear => "linear",
            BaseType::Circular => "circular",
            BaseType::Opposable => "opposable",
            BaseType::Thumb => "thumb",
        }
    }
}

/// A modular gripper: the base layout and the number of modules in each finger.
#[derive(Clone, Debug, PartialEq)]
pub struct ModularDescription {
    pub base: BaseType,
    pub fingers: Vec<usize>,
    pub module: ModuleSpec,
    /// The assembly: per finger, the orientation (radians) about the finger's axis of each
    /// module after the first, relative to the first (`fingers[f] - 1` values; empty
    /// lists mean all 0). 0: the module's joint parallel to the first's, bending in the
    /// same plane; π/2: a yaw joint on a pitch finger, as in the modular-grasping paper's
    /// aircraft-model experiment, where each module's orientation is chosen.
    pub orientations: Vec<Vec<f64>>,
}

impl ModularDescription {
    /// Module `i`'s orientation in finger `f` (0 for the first and when not given).
    fn orientation(&self, f: usize, i: usize) -> f64 {
        match i {
            0 => 0.0,
            _ => self
                .orientations
                .get(f)
                .and_then(|o| o.get(i - 1))
                .copied()
                .unwrap_or(0.0),
        }
    }
}

impl ModularDescription {
    /// The `modular` built-in: two opposing fingers of two Y1 modules each.
    pub fn default_pair() -> ModularDescription {
        ModularDescription {
            base: BaseType::Opposable,
            fingers: vec![2, 2],
            module: ModuleSpec::Y1,
            orientations: vec![],
        }
    }
}

/// Base plate thickness, metres.
const BASE_THICKNESS: f64 = 0.02;

/// Half extents of one finger's base plate module, in the finger's frame (x across the
/// finger, -y the way it bends): as wide as the fingers' pitch, reaching from the finger's
/// back face one module length past its inner face, so that a finger can press an object
/// onto its plate (the paper mounts "each finger on its own base plate module" and shows
/// a single finger wrapping a bottle against it, Fig. 4; the plate's size is not given:
/// this one is an assumption).
fn plate_half(m: &ModuleSpec) -> Vec3 {
    Vec3::new(
        0.75 * m.width,
        0.5 * (m.width + m.length),
        0.5 * BASE_THICKNESS,
    )
}

/// The plate module's box pose in the base frame for a finger at `p` turned by `yaw`.
fn plate_pose(m: &ModuleSpec, p: Vec3, yaw: f64) -> Pose {
    let r = Rotation::from_axis_angle(Vec3::Z, yaw);
    let in_finger = Vec3::new(0.0, -0.5 * m.length, -0.5 * BASE_THICKNESS);
    Pose::from_parts(p + r * in_finger, r)
}

/// Generates the gripper: a base plate module under each finger (together the root link),
/// each finger a chain of modules (module joints flex about the finger's local x toward
/// its local -y, all closing at the same rate), two eigengrasps (all joints together; a
/// curl weighted toward the tip), and a `modules` contact set on every module's inner face
/// and the plates' top faces. G sits above the plates' centroid, one module length up.
pub fn modular(desc: &ModularDescription) -> Result<Gripper, GripperError> {
    let name = gripper_name(desc);
    check(desc, &name)?;
    let m = desc.module;
    let placements = placements(desc);
    let plates: Vec<Pose> = placements
        .iter()
        .map(|&(p, yaw)| plate_pose(&m, p, yaw))
        .collect();
    let half = plate_half(&m);
    let base = Link {
        name: "base".into(),
        collision: plates.iter().map(|&X| Collision::cuboid(X, half)).collect(),
    };
    // G above the middle of the palm the plates make, one module length up.
    let mut center = plates.iter().fold(Vec3::ZERO, |s, X| s + X.translation) / plates.len() as f64;
    center.z = 0.0;
    let mut links = vec![base];
    let (joints, mut contacts, curl) = fingers(desc, &placements, &mut links);
    // The plates' top faces take part in the energy as the module faces do.
    for X in &plates {
        for s in [-0.5, 0.5] {
            let top = Vec3::new(0.0, s * half.y, half.z);
            contacts.push(VirtualContact {
                link: 0,
                p_L: *X * top,
                n_L: Vec3::Z,
            });
        }
    }
    let dof = joints.len();
    let eigengrasps = Eigengrasps {
        mean: vec![0.0; dof],
        basis: vec![vec![1.0; dof], curl],
        bounds: vec![(-m.range, m.range), (-m.range, m.range)],
    };
    let X_EG = Pose::from_translation(Vec3::new(center.x, center.y, m.length));
    Gripper::new(
        &name,
        &name,
        links,
        joints,
        X_EG,
        eigengrasps,
        vec![ContactSet {
            name: "modules".into(),
            contacts,
        }],
    )
}

/// `modular-BASE-N1-N2-…`, with `-fF-tDEG.DEG…` for each finger F with a turned module
/// (its modules' orientations after the first, degrees).
fn gripper_name(desc: &ModularDescription) -> String {
    let mut name = format!(
        "modular-{}-{}",
        desc.base.as_str(),
        desc.fingers
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join("-")
    );
    for (f, &n) in desc.fingers.iter().enumerate() {
        let turns: Vec<f64> = (1..n).map(|i| desc.orientation(f, i)).collect();
        if turns.iter().any(|&o| o != 0.0) {
            let degrees: Vec<String> = turns
                .iter()
                .map(|o| format!("{}", o.to_degrees().round()))
                .collect();
            name.push_str(&format!("-f{f}-t{}", degrees.join(".")));
        }
    }
    name
}

/// At least one module per finger, at most 64 in all, a sound module and finite
/// orientations, no more than the fingers have modules to turn.
fn check(desc: &ModularDescription, name: &str) -> Result<(), GripperError> {
    let m = desc.module;
    if desc.fingers.is_empty() || desc.fingers.contains(&0) {
        return Err(GripperError::new(
            name,
            "fingers",
            "every finger needs at least one module",
        ));
    }
    if desc.fingers.iter().sum::<usize>() > 64 {
        return Err(GripperError::new(
            name,
            "fingers",
            "at most 64 modules in all",
        ));
    }
    if !(m.length > 0.0
        && m.width > 0.0
        && m.range > 0.0
        && m.length.is_finite()
        && m.width.is_finite()
        && m.range.is_finite())
    {
        return Err(GripperError::new(
            name,
            "module",
            "length, width and range must be positive",
        ));
    }
    let fits = desc.orientations.len() <= desc.fingers.len()
        && desc
            .orientations
            .iter()
            .zip(&desc.fingers)
            .all(|(o, &n)| o.len() < n.max(1) && o.iter().all(|v| v.is_finite()));
    if !fits {
        return Err(GripperError::new(
            name,
            "orientations",
            "one finite angle per module after a finger's first, for at most every finger",
        ));
    }
    Ok(())
}

/// Each finger's base position on the plate and its yaw (so that its local -y points
/// where it bends), by the base layout (modular-grasping paper, Fig. 3).
fn placements(desc: &ModularDescription) -> Vec<(Vec3, f64)> {
    let m = desc.module;
    let k = desc.fingers.len();
    // Finger base positions and yaw (so that local -y points where the finger bends).
    let pitch = m.width * 1.5;
    match desc.base {
        BaseType::Linear => (0..k)
            .map(|i| {
                (
                    Vec3::new((i as f64 - 0.5 * (k - 1) as f64) * pitch, 0.0, 0.0),
                    0.0,
                )
            })
            .collect(),
        BaseType::Circular => {
            let radius = (pitch * k as f64 / (2.0 * PI)).max(m.width);
            (0..k)
                .map(|i| {
                    let a = 2.0 * PI * i as f64 / k as f64;
                    // Finger at angle a; its local -y must point to the centre: yaw = a - π/2.
                    (
                        Vec3::new(radius * a.cos(), radius * a.sin(), 0.0),
                        a - PI / 2.0,
                    )
                })
                .collect()
        }
        BaseType::Opposable => {
            let front = k.div_ceil(2);
            let back = k - front;
            let gap = 1.5 * m.length;
            (0..front)
                .map(|i| (Vec3::new(row(front, i, pitch), 0.5 * gap, 0.0), 0.0))
                .chain((0..back).map(|i| (Vec3::new(row(back, i, pitch), -0.5 * gap, 0.0), PI)))
                .collect()
        }
        BaseType::Thumb => {
            let gap = 1.5 * m.length;
            std::iter::once((Vec3::new(0.0, -0.5 * gap, 0.0), PI))
                .chain((0..k - 1).map(|i| (Vec3::new(row(k - 1, i, pitch), 0.5 * gap, 0.0), 0.0)))
                .collect()
        }
    }
}

/// The x of finger `i` of `n` in a row centred on the origin, `pitch` apart.
fn row(n: usize, i: usize, pitch: f64) -> f64 {
    (i as f64 - 0.5 * (n as f64 - 1.0)) * pitch
}

/// The fingers' module links (appended to `links`), their joints, the inner-face virtual
/// contacts, and the tip-weighted curl eigengrasp.
fn fingers(
    desc: &ModularDescription,
    placements: &[(Vec3, f64)],
    links: &mut Vec<Link>,
) -> (Vec<Joint>, Vec<VirtualContact>, Vec<f64>) {
    let m = desc.module;
    let mut joints = Vec::new();
    let mut contacts = Vec::new();
    let mut curl = Vec::new();
    for (f, (&n, &(p, yaw))) in desc.fingers.iter().zip(placements).enumerate() {
        let mut parent = 0;
        for i in 0..n {
            let child = links.len();
            links.push(Link {
                name: format!("f{f}_m{i}"),
                collision: vec![Collision::bar(m.length, 0.5 * m.width, 0.5 * m.width)],
            });
            let X_PJ = if i == 0 {
                Pose::from_parts(p, Rotation::from_axis_angle(Vec3::Z, yaw))
            } else {
                // Mounted turned from the previous module by the difference of their
                // orientations.
                let turn = desc.orientation(f, i) - desc.orientation(f, i - 1);
                Pose::from_parts(
                    Vec3::new(0.0, 0.0, m.length),
                    Rotation::from_axis_angle(Vec3::Z, turn),
                )
            };
            joints.push(Joint {
                name: format!("f{f}_j{i}"),
                kind: JointKind::Revolute,
                parent,
                child,
                X_PJ,
                axis: Vec3::X,
                lower: -m.range,
                upper: m.range,
                mimic: None,
                closing_velocity: 1.0,
                keeps_closing: false,
                effort: Some(m.torque_limit),
                spring: None,
            });
            curl.push((i + 1) as f64 / n as f64);
            for t in [0.3, 0.7] {
                contacts.push(VirtualContact {
                    link: child,
                    p_L: Vec3::new(0.0, -0.5 * m.width, t * m.length),
                    n_L: Vec3::NEG_Y,
                });
            }
            parent = child;
        }
    }
    (joints, contacts, curl)
}
