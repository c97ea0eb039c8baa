//! The tendon simulator on the built-in FROG: the route's geometry is the transmission
//! (quasi-static balance of every flexure), the motor's cap holds, the bowden tube's
//! capstan, the proximal-first closing, the backstops, and bad input.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_gripper::{Backstop, Gripper};
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{
    CableCloseOptions, CableCloseOutcome, TensionLimit, cable_close, interpolate,
};
use graspkit_spatial::{Pose, Rotation, Vec3};

fn frog() -> Gripper {
    builtin("frog").unwrap()
}

fn ball(r: f64) -> SimObject {
    SimObject::new(&shapes::sphere(r, 32, 16), Some(0.1), 1000.0, 200).unwrap()
}

/// The hand above the origin, fingers down, the palm `depth` above the object's centre.
fn from_above(g: &Gripper, depth: f64) -> Pose {
    Pose::from_parts(
        Vec3::new(0.0, 0.0, depth - g.X_EG().translation.z),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    )
}

fn close(g: &Gripper, object: Option<(f64, f64)>, options: CableCloseOptions) -> CableCloseOutcome {
    let (r, depth) = object.unwrap_or((0.02, 0.5));
    let options = CableCloseOptions {
        with_object: object.is_some(),
        ..options
    };
    cable_close(g, &ball(r), &from_above(g, depth), &options).unwrap()
}

#[test]
fn every_flexure_balances_the_cable_through_the_routes_moment_arm() {
    // Gravity off, no contact, the spool still winding: each flexure's spring torque
    // k (q - rest) equals the hand's tension times -dL/dq_j, the route's own geometry.
    let g = frog();
    let options = CableCloseOptions {
        duration: 4.0,
        gravity: false,
        ..CableCloseOptions::default()
    };
    let out = close(&g, None, options);
    let tension = out.samples.last().unwrap().hand_tension;
    assert!(tension > 0.05, "{tension}");
    let arms = g.tendon().unwrap().moment_arms(&g, &out.q);
    let mut checked = 0;
    for (j, joint) in g.joints().iter().enumerate() {
        let Some(s) = joint.spring else { continue };
        let spring = s.stiffness * (out.q[j] - s.rest);
        let cable = tension * arms[j];
        assert!(
            (spring - cable).abs() <= 0.05 * spring.abs(),
            "{}: spring {spring:.5} N·m, cable {cable:.5} N·m",
            joint.name
        );
        checked += 1;
    }
    assert_eq!(checked, 10);
}

#[test]
fn the_proximal_flexure_closes_first_seen_from_the_cable() {
    let g = frog();
    let out = close(
        &g,
        None,
        CableCloseOptions {
            duration: 3.0,
            ..CableCloseOptions::default()
        },
    );
    for finger in 0..5 {
        let q1 = out.q[g.joint_index(&format!("f{finger}_j1")).unwrap()];
        let q2 = out.q[g.joint_index(&format!("f{finger}_j2")).unwrap()];
        assert!(
            q1 > 0.1 && q2 < 0.5 * q1,
            "finger {finger}: proximal {q1}, distal {q2}"
        );
    }
}

#[test]
fn hard_mode_caps_the_tension_and_settles_on_the_object() {
    let g = frog();
    let out = close(&g, Some((0.035, 0.058)), CableCloseOptions::default());
    assert!(out.settled);
    let most = out.samples.iter().map(|s| s.tension).fold(0.0, f64::max);
    assert!(most <= 10.0 + 1e-9 && most > 9.9, "{most}");
    // The bowden tube: the hand gets e^(-μθ) of the spool's tension while it winds in.
    let eta = g.tendon().unwrap().closing_efficiency();
    let winding = out
        .samples
        .iter()
        .find(|s| s.tension > 1.0 && s.tension < 9.0)
        .unwrap();
    assert!(
        (winding.hand_tension - eta * winding.tension).abs() < 1e-9,
        "{winding:?}"
    );
    assert_eq!(out.contacts.len(), 5, "{:?}", out.contacts);
    // The spool never runs ahead of its commanded speed.
    let speed = 3.1 * g.tendon().unwrap().spool_radius;
    for w in out.samples.windows(2) {
        assert!(w[1].position - w[0].position <= speed * (w[1].time - w[0].time) + 1e-9);
    }
}

#[test]
fn backstops_keep_the_distal_links_from_bending_back_on_a_fingertip_grasp() {
    let g = frog();
    let with = close(&g, Some((0.035, 0.058)), CableCloseOptions::default());
    let without = close(
        &without_backstops(&g),
        Some((0.035, 0.058)),
        CableCloseOptions::default(),
    );
    let back = |o: &CableCloseOutcome| {
        (0..5)
            .map(|f| o.q[g.joint_index(&format!("f{f}_j2")).unwrap()])
            .fold(f64::INFINITY, f64::min)
    };
    assert!(back(&with) > -0.06, "{}", back(&with));
    assert!(
        back(&without) < 2.0 * back(&with) - 0.05,
        "{} vs {}",
        back(&without),
        back(&with)
    );
}

fn without_backstops(g: &Gripper) -> Gripper {
    let dir = tempfile::tempdir().unwrap();
    let urdf = graspkit_gripper::export::export_gripper(g, dir.path()).unwrap();
    let yaml = urdf.with_extension("yaml");
    let text = std::fs::read_to_string(&yaml).unwrap();
    let mut out = String::new();
    let mut skip = 0;
    for line in text.lines() {
        if line.trim_start().starts_with("backstop:") {
            skip = 2;
            continue;
        }
        if skip > 0 {
            skip -= 1;
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    std::fs::write(&yaml, out).unwrap();
    let g2 = graspkit_gripper::urdf::load_gripper_files(&urdf, &yaml, &[]).unwrap();
    assert!(
        g2.joints()
            .iter()
            .all(|j| j.spring.is_none_or(|s| s.backstop.is_none()))
    );
    g2
}

#[test]
fn a_soft_limit_follows_its_table() {
    let limit = TensionLimit::Table {
        position: vec![0.0, 0.1, 0.2],
        tension: vec![0.0, 1.0, 3.0],
        offset: 0.5,
    };
    assert_eq!(limit.at(-1.0), 0.5);
    assert!((limit.at(0.05) - 1.0).abs() < 1e-12);
    assert!((limit.at(0.15) - 2.5).abs() < 1e-12);
    assert_eq!(limit.at(9.0), 3.5);
    assert_eq!(interpolate(&[], &[], 1.0), 0.0);
}

#[test]
fn a_hand_without_a_tendon_or_a_bad_duration_is_refused() {
    let object = ball(0.03);
    let X_OG = Pose::IDENTITY;
    let jaw = builtin("robotiq-2f85").unwrap();
    assert!(cable_close(&jaw, &object, &X_OG, &CableCloseOptions::default()).is_err());
    for duration in [f64::NAN, -1.0, 1e9] {
        let o = CableCloseOptions {
            duration,
            ..CableCloseOptions::default()
        };
        assert!(
            cable_close(&frog(), &object, &X_OG, &o).is_err(),
            "{duration}"
        );
    }
    let _ = Backstop {
        angle: 0.0,
        stiffness: 1.0,
    };
}

#[test]
fn the_lift_test_closes_a_tendon_hand_by_its_cable_and_holds() {
    // The ball just under the palm. It is held while the cable winds in and let go for
    // the lift; the motor
    // keeps its 10 N through the lift and shake.
    let g = frog();
    let object = SimObject::new(&shapes::sphere(0.035, 32, 16), Some(0.05), 1000.0, 200).unwrap();
    let q0 = vec![0.0; g.joints().len()];
    let r = graspkit_simulation::lift_test(
        &g,
        &object,
        &from_above(&g, 0.04),
        &q0,
        &Default::default(),
    );
    assert!(r.success, "{r:?}");
    assert_eq!(r.contacts_closed.len(), 5, "{:?}", r.contacts_closed);
    assert!(
        r.simulated > 6.0,
        "the cable close takes seconds: {}",
        r.simulated
    );
}
