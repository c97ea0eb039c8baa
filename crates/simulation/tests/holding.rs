//! The holding-force test on the built-in FROG (thesis §4.2.1): a cylinder gripped along
//! its side slides out at μ times the grip (the quasi-static friction limit), hard mode
//! holds far more than soft, the force limit and the object's leaving end a pull, and bad
//! input is refused.

use graspkit_geometry::shapes;
use graspkit_gripper::Gripper;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{CableCloseOptions, TensionLimit};
use graspkit_simulation::holding::{
    HoldingEnd, HoldingOptions, HoldingOutcome, HoldingSample, holding_test,
};
use graspkit_spatial::{Pose, Rotation, Vec3};

/// A 70 mm cylinder, 100 mm long along z, centred on the origin.
fn cylinder() -> SimObject {
    SimObject::new(&shapes::cylinder(0.035, 0.1, 64), None, 1000.0, 200).unwrap()
}

/// Fingers down, the palm `depth` above the object's centre.
fn from_above(g: &Gripper, depth: f64) -> Pose {
    Pose::from_parts(
        Vec3::new(0.0, 0.0, depth - g.X_EG().translation.z),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    )
}

fn pull(limit: TensionLimit, mu: f64, max_force: f64) -> HoldingOutcome {
    let g = builtin("frog").unwrap();
    let mut close = CableCloseOptions {
        limit,
        duration: 30.0,
        ..CableCloseOptions::default()
    };
    close.settings.mu = mu;
    close.settings.link_density = 1020.0;
    let options = HoldingOptions {
        close,
        speed: 0.02,
        max_force,
        ..HoldingOptions::default()
    };
    // The cylinder's top 5 mm under the palm.
    holding_test(&g, &cylinder(), &from_above(&g, 0.055), &options).unwrap()
}

/// The mean force and grip over the pull while every link that gripped still touches, N.
fn sliding(out: &HoldingOutcome) -> (f64, f64) {
    let n = out.grasp_contacts.len();
    let held: Vec<_> = out
        .samples
        .iter()
        .filter(|s| s.links >= n && s.extension > 0.01)
        .collect();
    assert!(held.len() > 20, "only {} samples held", held.len());
    let mean = |f: fn(&&HoldingSample) -> f64| held.iter().map(f).sum::<f64>() / held.len() as f64;
    (mean(|s| s.force), mean(|s| s.grip))
}

#[test]
fn a_cylinder_slides_out_at_mu_times_the_grip_and_then_leaves() {
    let mu = 0.5;
    let out = pull(TensionLimit::Constant(10.0), mu, 250.0);
    assert!(out.settled);
    let (force, grip) = sliding(&out);
    // Quasi-static Coulomb friction along the cylinder's axis: F = μ Σ N.
    assert!(
        (force - mu * grip).abs() < 0.05 * mu * grip,
        "sliding at {force:.2} N, mu x grip = {:.2} N",
        mu * grip
    );
    // Sliding opens the fingers a little (the friction on the tilted distal links turns
    // them out): the grip falls from the close's, it does not vanish.
    let closed: f64 = out.grasp_contacts.iter().map(|c| c.1).sum();
    assert!(
        grip < closed && grip > 0.4 * closed,
        "{grip:.1} N of {closed:.1} N"
    );
    assert_eq!(out.end, HoldingEnd::Left);
    let last = out.samples.last().unwrap();
    assert!(last.force.abs() < 0.05 * out.peak, "{last:?}");
    // The fingers slid off the 100 mm side, not sooner.
    assert!(
        out.samples
            .iter()
            .any(|s| s.extension > 0.06 && s.links > 0)
    );
}

#[test]
fn hard_mode_holds_many_times_what_soft_mode_does() {
    let hard = pull(TensionLimit::Constant(10.0), 1.0, 250.0);
    // Soft mode's cap: a flat f_nc of 0.5 N plus c + ε = 0.4 N.
    let soft = pull(
        TensionLimit::Table {
            position: vec![0.0],
            tension: vec![0.5],
            offset: 0.4,
        },
        1.0,
        250.0,
    );
    assert!(
        hard.peak > 5.0 * soft.peak && soft.peak > 0.0,
        "hard {:.2} N, soft {:.2} N",
        hard.peak,
        soft.peak
    );
}

#[test]
fn the_force_limit_ends_a_pull() {
    let out = pull(TensionLimit::Constant(10.0), 1.0, 8.0);
    assert_eq!(out.end, HoldingEnd::ForceLimit);
    assert!(out.samples.last().unwrap().force > 8.0);
    assert!(out.samples.last().unwrap().extension < 0.01);
}

#[test]
fn bad_pulls_are_refused() {
    let g = builtin("frog").unwrap();
    for options in [
        HoldingOptions {
            speed: 0.0,
            ..HoldingOptions::default()
        },
        HoldingOptions {
            max_force: f64::NAN,
            ..HoldingOptions::default()
        },
        HoldingOptions {
            max_extension: 1.0,
            speed: 1e-4,
            ..HoldingOptions::default()
        },
        HoldingOptions {
            fixture_mass: -1.0,
            ..HoldingOptions::default()
        },
    ] {
        assert!(holding_test(&g, &cylinder(), &from_above(&g, 0.055), &options).is_err());
    }
    let parallel = builtin("robotiq-2f85").unwrap();
    let e = holding_test(
        &parallel,
        &cylinder(),
        &from_above(&parallel, 0.055),
        &HoldingOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("no tendon"), "{e}");
}
