//! A Velvet Fingers-like gripper (two fingers, each a proximal and a distal phalanx on a
//! palm; one actuated open/close DoF; underactuated distal joints). The collision envelope,
//! not the CAD.
//!
//! Palm 80 × 100 × 40 mm from the mount frame E (+z toward the fingers). Fingers stand on
//! the palm top at y = ±40 mm and flex about ±x toward each other; phalanges 60 mm
//! (proximal) and 50 mm (distal) long, 30 mm wide, 20 mm thick. The distal joints follow
//! the proximal ones at half rate until the proximal phalanx is blocked, then wrap on
//! (`keeps_closing`): an object at the fingertips is pinched by the distal phalanges, one
//! deep in the hand is enveloped by both. Contact sets: `pinch` (distal inner faces) and
//! `envelope` (proximal inner faces and palm). A conveyor belt runs along the inner face of
//! each phalanx (active surfaces), pulling the object toward the palm.

use crate::model::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;

const PALM_TOP: f64 = 0.04;
const PROXIMAL: f64 = 0.06;
const DISTAL: f64 = 0.05;
const HALF_THICK: f64 = 0.01;
/// Torque of the actuated proximal joints, N·m (an assumption: a small geared DC motor
/// through the finger tendon; the Velvet Fingers papers give no figure).
const PROXIMAL_TORQUE: f64 = 1.0;
/// The distal joint's return spring (an assumption): soft enough that the closing torque
/// folds it once the proximal phalanx is blocked, stiff enough to hold it straight in air.
const DISTAL_SPRING: JointSpring = JointSpring {
    stiffness: 0.05,
    rest: 0.0,
};

fn phalanx(name: String, length: f64) -> Link {
    Link {
        name,
        collision: vec![Collision::bar(length, 0.015, HALF_THICK)],
    }
}

/// Virtual contacts on a phalanx's inner face (link -y side after the finger's yaw).
fn inner_face(link: usize, length: f64) -> Vec<VirtualContact> {
    let mut v = Vec::new();
    for x in [-0.01, 0.01] {
        for t in [0.25, 0.5, 0.8] {
            v.push(VirtualContact {
                link,
                p_L: Vec3::new(x, -HALF_THICK, t * length),
                n_L: Vec3::NEG_Y,
            });
        }
    }
    v
}

pub fn velvet() -> Gripper {
    let palm = Link {
        name: "palm".into(),
        collision: vec![Collision::cuboid(
            Pose::from_translation(Vec3::new(0.0, 0.0, 0.5 * PALM_TOP)),
            Vec3::new(0.04, 0.05, 0.5 * PALM_TOP),
        )],
    };
    let mut links = vec![palm];
    let mut joints: Vec<Joint> = Vec::new();
    let mut pinch = Vec::new();
    let mut envelope = Vec::new();
    // Each finger's frame is turned about z so that its local -y faces the other finger.
    for (side, y, yaw) in [("left", 0.04, 0.0), ("right", -0.04, std::f64::consts::PI)] {
        finger(
            &mut links,
            &mut joints,
            [&mut pinch, &mut envelope],
            (side, y, yaw),
        );
    }
    for x in [-0.02, 0.02] {
        for y in [-0.015, 0.015] {
            envelope.push(VirtualContact {
                link: 0,
                p_L: Vec3::new(x, y, PALM_TOP),
                n_L: Vec3::Z,
            });
        }
    }
    let dof = joints.len();
    let mut basis = vec![0.0; dof];
    basis[0] = 1.0;
    let mean: Vec<f64> = joints
        .iter()
        .map(|j| if j.mimic.is_none() { 0.65 } else { 0.0 })
        .collect();
    let eigengrasps = Eigengrasps {
        mean,
        basis: vec![basis],
        bounds: vec![(-0.95, 0.95)],
    };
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
    let belts = belts(&links);
    Gripper::new(
        "velvet",
        "velvet",
        links,
        joints,
        Pose::from_translation(Vec3::new(0.0, 0.0, 0.1)),
        eigengrasps,
        sets,
    )
    .and_then(|g| g.with_active_surfaces(belts))
    // The Velvet Fingers paper plans along surface normals (its Algorithm 1).
    .map(|g| g.with_planner("normal"))
    .expect("the built-in velvet gripper is valid")
}

/// One finger on side `side` at `y` on the palm, turned by `yaw` so that its local -y
/// faces the other finger: a driven proximal phalanx and a distal one that follows at
/// half its angle and wraps on against its spring; virtual contacts to `[pinch, envelope]`.
fn finger(
    links: &mut Vec<Link>,
    joints: &mut Vec<Joint>,
    [pinch, envelope]: [&mut Vec<VirtualContact>; 2],
    (side, y, yaw): (&str, f64, f64),
) {
    let proximal = links.len();
    links.push(phalanx(format!("{side}_proximal"), PROXIMAL));
    let distal = links.len();
    links.push(phalanx(format!("{side}_distal"), DISTAL));
    let master = if side == "left" {
        None
    } else {
        Some(Mimic {
            joint: 0,
            multiplier: 1.0,
            offset: 0.0,
        })
    };
    joints.push(Joint {
        name: format!("{side}_proximal_joint"),
        kind: JointKind::Revolute,
        parent: 0,
        child: proximal,
        X_PJ: Pose::from_parts(
            Vec3::new(0.0, y, PALM_TOP),
            graspkit_spatial::Rotation::from_axis_angle(Vec3::Z, yaw),
        ),
        axis: Vec3::X,
        lower: -0.3,
        upper: 1.6,
        mimic: master,
        closing_velocity: 1.0,
        keeps_closing: false,
        effort: Some(PROXIMAL_TORQUE),
        spring: None,
    });
    joints.push(Joint {
        name: format!("{side}_distal_joint"),
        kind: JointKind::Revolute,
        parent: proximal,
        child: distal,
        X_PJ: Pose::from_translation(Vec3::new(0.0, 0.0, PROXIMAL)),
        axis: Vec3::X,
        lower: 0.0,
        upper: 1.6,
        mimic: Some(Mimic {
            joint: 0,
            multiplier: 0.5,
            offset: 0.0,
        }),
        closing_velocity: 0.0,
        keeps_closing: true,
        effort: None,
        spring: Some(DISTAL_SPRING),
    });
    pinch.extend(inner_face(distal, DISTAL));
    envelope.extend(inner_face(proximal, PROXIMAL));
}

/// One belt along the inner face of each phalanx; its contact side runs toward the palm
/// (local -z), pulling the object in.
fn belts(links: &[Link]) -> Vec<ActiveSurface> {
    [
        "left_proximal",
        "left_distal",
        "right_proximal",
        "right_distal",
    ]
    .iter()
    .map(|name| {
        let link = links
            .iter()
            .position(|l| l.name == *name)
            .expect("link exists");
        let length = if name.ends_with("proximal") {
            PROXIMAL
        } else {
            DISTAL
        };
        ActiveSurface {
            name: format!("{name}_belt"),
            link,
            p_L: Vec3::new(0.0, -HALF_THICK, 0.5 * length),
            n_L: Vec3::NEG_Y,
            drive_L: Vec3::NEG_Z,
            length,
            width: 0.03,
        }
    })
    .collect()
}
