//! A BarrettHand-like three-finger hand: the collision envelope, not the CAD.
//!
//! Palm 90 × 90 × 80 mm from the mount frame E (+z toward the fingers). Two fingers (F1,
//! F2) stand at one edge of the palm top, 50 mm apart, and spread about their own z axes
//! (F2 mirrors F1); the thumb (F3) stands opposite. Each finger: a proximal link 70 mm long
//! and a distal link 56 mm long, 24 and 22 mm thick; the proximal joint flexes 0–140°, the
//! distal joint is coupled to it (1/3 of its angle, as in the real hand's coupling). Four
//! actuated joints: spread, and one flexion per finger; two eigengrasps (flex all, spread).

use crate::model::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

const PALM_TOP: f64 = 0.08;
const PROXIMAL: f64 = 0.07;
const DISTAL: f64 = 0.056;
const FLEX_MAX: f64 = 140.0 * std::f64::consts::PI / 180.0;

/// Virtual contacts on the inner face (link -y side) of a phalanx `length` long, `half`
/// thick.
fn inner_face(link: usize, length: f64, half: f64) -> Vec<VirtualContact> {
    [0.25, 0.5, 0.75, 0.92]
        .iter()
        .map(|t| VirtualContact {
            link,
            p_L: Vec3::new(0.0, -half, t * length),
            n_L: Vec3::NEG_Y,
        })
        .collect()
}

/// Joint torque (N·m): an assumption sized to a BarrettHand-class fingertip force of about
/// 15 N at a 0.1 m lever, not a vendor figure.
const EFFORT: Option<f64> = Some(1.5);

pub fn barrett() -> Gripper {
    let mut links = vec![Link {
        name: "palm".into(),
        collision: vec![Collision::cuboid(
            Pose::from_translation(Vec3::new(0.0, 0.0, 0.04)),
            Vec3::new(0.045, 0.045, 0.04),
        )],
    }];
    let mut joints = Vec::new();
    let mut pinch = Vec::new();
    let mut envelope = Vec::new();
    // Finger bases on the palm top; each finger's local -y points toward the palm centre
    // line so that flexing (rotation about local +x) curls it inward.
    let fingers = [
        ("f1", Vec3::new(0.025, 0.05, PALM_TOP), 0.0),
        ("f2", Vec3::new(-0.025, 0.05, PALM_TOP), 0.0),
        ("f3", Vec3::new(0.0, -0.05, PALM_TOP), std::f64::consts::PI),
    ];
    for (name, base, yaw) in fingers {
        finger(
            &mut links,
            &mut joints,
            [&mut pinch, &mut envelope],
            (name, base, yaw),
        );
    }
    let eigengrasps = eigengrasps(&joints);
    let sets = vec![
        ContactSet {
            name: "pinch".into(),
            contacts: pinch,
        },
        ContactSet {
            name: "envelope".into(),
            contacts: envelope,
        },
    ];
    Gripper::new(
        "barrett",
        "barrett",
        links,
        joints,
        Pose::from_translation(Vec3::new(0.0, 0.0, 0.13)),
        eigengrasps,
        sets,
    )
    .expect("the built-in barrett hand is valid")
}

/// One finger: a knuckle (spread joint; f3's fixed, f2's mirroring f1's), a proximal link
/// on the flex joint and a distal link that follows at a third of its angle and breaks
/// away; its virtual contacts go to `[pinch, envelope]`.
fn finger(
    links: &mut Vec<Link>,
    joints: &mut Vec<Joint>,
    [pinch, envelope]: [&mut Vec<VirtualContact>; 2],
    (name, base, yaw): (&str, Vec3, f64),
) {
    let knuckle = links.len();
    links.push(Link {
        name: format!("{name}_knuckle"),
        collision: vec![],
    });
    let proximal = links.len();
    links.push(Link {
        name: format!("{name}_proximal"),
        collision: vec![Collision::bar(PROXIMAL, 0.012, 0.012)],
    });
    let distal = links.len();
    links.push(Link {
        name: format!("{name}_distal"),
        collision: vec![Collision::bar(DISTAL, 0.011, 0.011)],
    });
    let (spread_lower, spread_upper, spread_mimic) = match name {
        "f1" => (0.0, std::f64::consts::PI, None),
        "f2" => (
            -std::f64::consts::PI,
            0.0,
            Some(Mimic {
                joint: 0,
                multiplier: -1.0,
                offset: 0.0,
            }),
        ),
        _ => (0.0, 0.0, None),
    };
    joints.push(Joint {
        name: format!("{name}_spread"),
        kind: if name == "f3" {
            JointKind::Fixed
        } else {
            JointKind::Revolute
        },
        parent: 0,
        child: knuckle,
        X_PJ: Pose::from_parts(base, Rotation::from_axis_angle(Vec3::Z, yaw)),
        axis: Vec3::Z,
        lower: spread_lower,
        upper: spread_upper,
        mimic: spread_mimic,
        closing_velocity: 0.0,
        keeps_closing: false,
        effort: if name == "f3" { None } else { EFFORT },
        spring: None,
    });
    let flex = joints.len();
    joints.push(Joint {
        name: format!("{name}_flex"),
        kind: JointKind::Revolute,
        parent: knuckle,
        child: proximal,
        X_PJ: Pose::IDENTITY,
        axis: Vec3::X,
        lower: 0.0,
        upper: FLEX_MAX,
        mimic: None,
        closing_velocity: 1.0,
        keeps_closing: false,
        effort: EFFORT,
        spring: None,
    });
    joints.push(Joint {
        name: format!("{name}_distal"),
        kind: JointKind::Revolute,
        parent: proximal,
        child: distal,
        X_PJ: Pose::from_translation(Vec3::new(0.0, 0.0, PROXIMAL)),
        axis: Vec3::X,
        lower: 0.0,
        upper: FLEX_MAX / 3.0,
        mimic: Some(Mimic {
            joint: flex,
            multiplier: 1.0 / 3.0,
            offset: 0.0,
        }),
        closing_velocity: 0.0,
        // Breakaway: the distal joint closes on after the proximal link is blocked.
        keeps_closing: true,
        effort: EFFORT,
        spring: None,
    });
    pinch.extend(inner_face(distal, DISTAL, 0.011));
    envelope.extend(inner_face(proximal, PROXIMAL, 0.012));
    envelope.extend(inner_face(distal, DISTAL, 0.011));
}

/// The two eigengrasps: all flex joints together, and the spread.
fn eigengrasps(joints: &[Joint]) -> Eigengrasps {
    // Joint order: f1_spread, f1_flex, f1_distal, f2_spread, f2_flex, …; mimic indices
    // above refer to that order (f2_spread mimics joint 0).
    let dof = joints.len();
    let mut flex_all = vec![0.0; dof];
    let mut spread = vec![0.0; dof];
    for (i, j) in joints.iter().enumerate() {
        if j.name.ends_with("_flex") {
            flex_all[i] = 1.0;
        }
        if j.name == "f1_spread" {
            spread[i] = 1.0;
        }
    }
    Eigengrasps {
        mean: joints
            .iter()
            .map(|j| {
                if j.name.ends_with("_flex") {
                    0.5 * FLEX_MAX
                } else {
                    0.0
                }
            })
            .collect(),
        basis: vec![flex_all, spread],
        bounds: vec![
            (-0.5 * FLEX_MAX, 0.5 * FLEX_MAX),
            (0.0, std::f64::consts::PI),
        ],
    }
}
