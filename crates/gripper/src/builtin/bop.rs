//! A BOP-like parallel jaw: two fingers about 38 × 86 × 28 mm (x, z, y), tilted 6° inward
//! so the tips meet first, each carrying two independent belts side by side (driving them
//! in opposite directions turns an object in hand). The collision envelope, not the CAD.
//!
//! Mount frame E at the flange, +z toward the fingers; housing 80 × 100 × 60 mm; the
//! fingers slide along ±y (joint value: distance from the grasp plane to each finger's
//! inner face at its root, 0–60 mm). G is midway along the fingers, 103 mm from the flange.

use crate::model::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

const HOUSING: f64 = 0.06;
const LENGTH: f64 = 0.086;
const HALF_THICK: f64 = 0.014;
const HALF_WIDTH: f64 = 0.019;
const TILT: f64 = 6.0 * std::f64::consts::PI / 180.0;

pub fn bop() -> Gripper {
    let housing = Link {
        name: "housing".into(),
        collision: vec![Collision::cuboid(
            Pose::from_translation(Vec3::new(0.0, 0.0, 0.5 * HOUSING)),
            Vec3::new(0.04, 0.05, 0.5 * HOUSING),
        )],
    };
    let mut links = vec![housing];
    let mut joints = Vec::new();
    let mut belts = Vec::new();
    let mut pads = Vec::new();
    for (name, side) in [("left_finger", 1.0), ("right_finger", -1.0)] {
        let link = links.len();
        // Finger frame F: origin at the root of the inner face, z along the finger, tilted
        // about x so that the tip leans toward the grasp plane.
        let X_LF = Pose::from_parts(
            Vec3::new(0.0, 0.0, HOUSING),
            Rotation::from_axis_angle(Vec3::X, side * TILT),
        );
        let center = Vec3::new(0.0, side * HALF_THICK, 0.5 * LENGTH);
        links.push(Link {
            name: name.into(),
            collision: vec![Collision::cuboid(
                X_LF * Pose::from_translation(center),
                Vec3::new(HALF_WIDTH, HALF_THICK, 0.5 * LENGTH),
            )],
        });
        joints.push(Joint {
            name: format!("{name}_joint"),
            kind: JointKind::Prismatic,
            parent: 0,
            child: link,
            X_PJ: Pose::IDENTITY,
            axis: Vec3::Y * side,
            lower: 0.0,
            upper: 0.06,
            mimic: if side > 0.0 {
                None
            } else {
                Some(Mimic {
                    joint: 0,
                    multiplier: 1.0,
                    offset: 0.0,
                })
            },
            closing_velocity: -1.0,
            keeps_closing: false,
            // An assumption (no published figure): 40 N per jaw, graspkit's default
            // squeeze for parallel jaws.
            effort: Some(40.0),
            spring: None,
        });
        let inward = X_LF.rotation * Vec3::new(0.0, -side, 0.0);
        let along = X_LF.rotation * Vec3::Z;
        for (k, x) in [-0.5 * HALF_WIDTH, 0.5 * HALF_WIDTH]
            .into_iter()
            .enumerate()
        {
            let p = X_LF * Vec3::new(x, 0.0, 0.5 * LENGTH);
            belts.push(ActiveSurface {
                name: format!("{name}_belt{k}"),
                link,
                p_L: p,
                n_L: inward,
                drive_L: -along,
                length: LENGTH,
                width: HALF_WIDTH,
            });
            for t in [0.2, 0.5, 0.8, 0.95] {
                pads.push(VirtualContact {
                    link,
                    p_L: X_LF * Vec3::new(x, 0.0, t * LENGTH),
                    n_L: inward,
                });
            }
        }
    }
    let eigengrasps = Eigengrasps {
        mean: vec![0.03, 0.03],
        basis: vec![vec![1.0, 1.0]],
        bounds: vec![(-0.03, 0.03)],
    };
    let X_EG = Pose::from_translation(Vec3::new(0.0, 0.0, HOUSING + 0.5 * LENGTH));
    Gripper::new(
        "bop",
        "bop",
        links,
        joints,
        X_EG,
        eigengrasps,
        vec![ContactSet {
            name: "pinch".into(),
            contacts: pads,
        }],
    )
    .and_then(|g| g.with_active_surfaces(belts))
    .expect("the built-in bop gripper is valid")
}
