//! A Robotiq 2F-85-like parallel jaw: the collision envelope, not the CAD.
//!
//! Mount frame E at the flange, +z toward the fingers. Housing 75 × 90 × 100 mm (x, y, z)
//! from the flange; two fingers slide along ±y (the real linkage keeps the pads parallel);
//! pads 22 mm wide (x), 38 mm long (z), 6 mm thick, centred 150 mm from the flange; behind
//! each pad a 14 mm finger body reaches back to the housing. Joint value `q` is the
//! distance from the grasp plane to each pad's inner face: 0–42.5 mm, i.e. a 0–85 mm opening.
//! G is midway between the pad centres: `X_EG` = 150 mm along +z.

use crate::model::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;

/// Half the maximum opening, metres.
pub const MAX_Q: f64 = 0.0425;
const PAD_Z: f64 = 0.15;

fn finger(name: &str, side: f64) -> Link {
    Link {
        name: name.into(),
        collision: vec![
            // Pad: inner face on the link's y = 0 plane.
            Collision::cuboid(
                Pose::from_translation(Vec3::new(0.0, side * 0.003, PAD_Z)),
                Vec3::new(0.011, 0.003, 0.019),
            ),
            // Finger body behind the pad, from the housing (z = 0.1) to the pad tip.
            Collision::cuboid(
                Pose::from_translation(Vec3::new(0.0, side * 0.013, 0.1345)),
                Vec3::new(0.011, 0.007, 0.0345),
            ),
        ],
    }
}

/// Virtual contacts on a pad: a grid `xs` across by `dzs` along the approach.
fn pad_grid(link: usize, side: f64, xs: &[f64], dzs: &[f64]) -> Vec<VirtualContact> {
    let mut v = Vec::new();
    for &x in xs {
        for &dz in dzs {
            v.push(VirtualContact {
                link,
                p_L: Vec3::new(x, 0.0, PAD_Z + dz),
                n_L: Vec3::new(0.0, -side, 0.0),
            });
        }
    }
    v
}

pub fn robotiq_2f85() -> Gripper {
    let base = Link {
        name: "base".into(),
        collision: vec![Collision::cuboid(
            Pose::from_translation(Vec3::new(0.0, 0.0, 0.05)),
            Vec3::new(0.0375, 0.045, 0.05),
        )],
    };
    let links = vec![
        base,
        finger("left_finger", 1.0),
        finger("right_finger", -1.0),
    ];
    let joint = |name: &str, child: usize, axis: Vec3, mimic: Option<Mimic>| Joint {
        name: name.into(),
        kind: JointKind::Prismatic,
        parent: 0,
        child,
        X_PJ: Pose::IDENTITY,
        axis,
        lower: 0.0,
        upper: MAX_Q,
        mimic,
        closing_velocity: -1.0,
        keeps_closing: false,
        // The 2F-85 data sheet's grip force range is 20–235 N; this is its upper end.
        effort: Some(235.0),
        spring: None,
    };
    let joints = vec![
        joint("left_finger_joint", 1, Vec3::Y, None),
        joint(
            "right_finger_joint",
            2,
            Vec3::NEG_Y,
            Some(Mimic {
                joint: 0,
                multiplier: 1.0,
                offset: 0.0,
            }),
        ),
    ];
    let eigengrasps = Eigengrasps {
        mean: vec![0.5 * MAX_Q, 0.5 * MAX_Q],
        basis: vec![vec![1.0, 1.0]],
        bounds: vec![(-0.5 * MAX_Q, 0.5 * MAX_Q)],
    };
    // The pipeline paper's ICR models (Fig. 8): more contact points model the pad better but
    // cost more per energy evaluation; `pinch` (3 × 5 per pad) is the default,
    // `pinch-line` (3 along the approach per pad) five times cheaper.
    let pads = |xs: &[f64], dzs: &[f64]| {
        let mut v = pad_grid(1, 1.0, xs, dzs);
        v.extend(pad_grid(2, -1.0, xs, dzs));
        v
    };
    let sets = vec![
        ContactSet {
            name: "pinch".into(),
            contacts: pads(&[-0.008, 0.0, 0.008], &[-0.016, -0.008, 0.0, 0.008, 0.016]),
        },
        ContactSet {
            name: "pinch-line".into(),
            contacts: pads(&[0.0], &[-0.016, 0.0, 0.016]),
        },
    ];
    Gripper::new(
        "robotiq-2f85",
        "robotiq-2f85",
        links,
        joints,
        Pose::from_translation(Vec3::new(0.0, 0.0, PAD_Z)),
        eigengrasps,
        sets,
    )
    .map(|g| g.with_planner("antipodal"))
    .expect("the built-in robotiq-2f85 is valid")
}
