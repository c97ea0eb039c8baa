//! A FROG-like soft hand: five fingers on a circle of radius 45 mm, each three links (30,
//! 30 and 25 mm long, 12 mm wide, 16 mm thick) joined by two flexure joints, all closed by one cable. Here the
//! flexures are revolute joints 0–80°; the cable is the first finger's base flexure, every
//! other flexure follows it and keeps closing on its own once a link nearer the palm is
//! blocked (a cable-driven finger wraps). Each flexure carries a torsion spring
//! ([`JointSpring`]) that the simulator uses; the kinematic closing here ignores it.

use crate::model::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use parry3d_f64::shape::SharedShape;
use std::f64::consts::PI;

const RADIUS: f64 = 0.045;
const LINKS: [f64; 3] = [0.03, 0.03, 0.025];
const HALF_THICK: f64 = 0.008;
const RANGE: f64 = 80.0 * PI / 180.0;
/// A flexure as a torsion spring, N·m/rad, relaxed straight (an assumption for a
/// silicone flexure about 12 mm wide; the soft-hand papers measure such fingers, not
/// this number).
const FLEXURE: JointSpring = JointSpring {
    stiffness: 0.02,
    rest: 0.0,
};

fn segment(name: String, length: f64) -> Link {
    Link {
        name,
        collision: vec![Collision::bar(length, 0.006, HALF_THICK)],
    }
}

pub fn frog() -> Gripper {
    // A disc under the finger roots (parry's cylinder axis is y: turned onto z).
    let palm = Link {
        name: "palm".into(),
        collision: vec![Collision {
            X_LS: Pose::from_parts(
                Vec3::new(0.0, 0.0, -0.01),
                Rotation::from_axis_angle(Vec3::X, PI / 2.0),
            ),
            shape: SharedShape::cylinder(0.01, RADIUS + 0.01),
        }],
    };
    let mut links = vec![palm];
    let mut joints: Vec<Joint> = Vec::new();
    let mut contacts = Vec::new();
    for f in 0..5 {
        let a = 2.0 * PI * f as f64 / 5.0;
        // Finger frame: at angle a on the circle, local -y toward the centre.
        let base = Pose::from_parts(
            Vec3::new(RADIUS * a.cos(), RADIUS * a.sin(), 0.0),
            Rotation::from_axis_angle(Vec3::Z, a - PI / 2.0),
        );
        let mut parent = 0;
        for (k, &len) in LINKS.iter().enumerate() {
            let link = links.len();
            links.push(segment(format!("f{f}_l{k}"), len));
            joints.push(Joint {
                name: format!("f{f}_j{k}"),
                kind: if k == 0 {
                    JointKind::Fixed
                } else {
                    JointKind::Revolute
                },
                parent,
                child: link,
                X_PJ: if k == 0 {
                    base
                } else {
                    Pose::from_translation(Vec3::new(0.0, 0.0, LINKS[k - 1]))
                },
                axis: Vec3::X,
                lower: 0.0,
                upper: if k == 0 { 0.0 } else { RANGE },
                mimic: None,
                closing_velocity: 0.0,
                keeps_closing: false,
                effort: None,
                spring: (k > 0).then_some(FLEXURE),
            });
            for t in [0.3, 0.7] {
                contacts.push(VirtualContact {
                    link,
                    p_L: Vec3::new(0.0, -HALF_THICK, t * len),
                    n_L: Vec3::NEG_Y,
                });
            }
            parent = link;
        }
    }
    // The cable: the first revolute joint drives, all other flexures follow and wrap on.
    let master = joints
        .iter()
        .position(|j| j.kind == JointKind::Revolute)
        .expect("a flexure");
    for (i, j) in joints.iter_mut().enumerate() {
        if j.kind != JointKind::Revolute {
            continue;
        }
        // Every flexure sees the cable's torque: about 20 N of tension at a 5 mm lever
        // (an assumption, a small servo pulling the cable).
        j.effort = Some(0.1);
        if i == master {
            j.closing_velocity = 1.0;
        } else {
            j.mimic = Some(Mimic {
                joint: master,
                multiplier: 1.0,
                offset: 0.0,
            });
            j.keeps_closing = true;
        }
    }
    let dof = joints.len();
    let mut basis = vec![0.0; dof];
    basis[master] = 1.0;
    let eigengrasps = Eigengrasps {
        mean: vec![0.0; dof],
        basis: vec![basis],
        bounds: vec![(0.0, RANGE)],
    };
    Gripper::new(
        "frog",
        "frog",
        links,
        joints,
        Pose::from_translation(Vec3::new(0.0, 0.0, 0.05)),
        eigengrasps,
        vec![ContactSet {
            name: "envelope".into(),
            contacts,
        }],
    )
    .expect("the built-in frog hand is valid")
}
