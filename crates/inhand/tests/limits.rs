//! The primitives' force and torques on clamped objects (thesis §3.3.1): linear in the
//! grasp force, and what the capability model predicts from the contact geometry.

use graspkit_gripper::builtin::builtin;
use graspkit_inhand::Primitive;
use graspkit_inhand::limits::{capability, clamped_reading, linear_fit, test_object};
use graspkit_simulation::{SimObject, SimSettings, object};

fn settings() -> SimSettings {
    SimSettings {
        mu: 0.46,
        ..SimSettings::default()
    }
}

#[test]
fn clamped_force_and_torques_are_linear_in_grasp_force_and_match_sliding_friction() {
    // The belts slide on the clamped object, so each pushes with μ N: translation μ F on
    // the plate, pitch the couple μ (F/2) t over its thickness t (F the grasp force, twice
    // one finger's contact force). Roll has no closed form here (the cylinder's end face
    // meets each belt in a circular segment whose pressure rapier spreads over a few
    // points): linear only.
    let g = builtin("bop").unwrap();
    let mu = settings().mu;
    for p in Primitive::ALL {
        let (mesh, X_OG) = test_object(p);
        let o = SimObject::new(&mesh, Some(0.1), 1000.0, object::DEFAULT_HULL_DIRECTIONS).unwrap();
        let readings: Vec<_> = [10.0, 25.0, 40.0]
            .iter()
            .map(|&f| clamped_reading(&g, &o, &X_OG, p, f, &settings()))
            .collect();
        let (slope, intercept, r2) = linear_fit(&readings);
        eprintln!("{p:?}: {readings:?} slope {slope} intercept {intercept} R² {r2}");
        assert!(r2 >= 0.95, "{p:?}: R² {r2}");
        assert!(
            intercept.abs() < 0.05 * readings[2].value,
            "{p:?}: intercept {intercept}"
        );
        let oracle = match p {
            Primitive::Translate => Some(mu * 40.0),
            Primitive::Pitch => Some(mu * 20.0 * 0.006_35),
            Primitive::Roll => None,
        };
        if let Some(want) = oracle {
            let got = readings[2].value;
            assert!(
                (got - want).abs() < 0.05 * want,
                "{p:?}: {got} at 40 N, sliding friction gives {want}"
            );
        }
    }
}

#[test]
fn a_heavy_object_is_beyond_the_pitch_primitive_but_not_the_translation() {
    // BOP holds with its fingertips, about 30 mm from the plate's centre of mass at this
    // grasp: a 50 g plate needs m g d ≈ 0.015 N·m of pitch torque, 300 g 0.09 N·m, where
    // the 6.35 mm couple gives 0.059 N·m at 40 N. Translation needs m g against 18 N
    // for both.
    let g = builtin("bop").unwrap();
    let (mesh, X_OG) = test_object(Primitive::Pitch);
    let at = |mass: f64| {
        let o = SimObject::new(&mesh, Some(mass), 1000.0, object::DEFAULT_HULL_DIRECTIONS).unwrap();
        capability(&g, &o, &X_OG, 40.0, &settings())
    };
    let (light, heavy) = (at(0.05), at(0.3));
    eprintln!("{light:?}\n{heavy:?}");
    let by = |c: &[graspkit_inhand::limits::PrimitiveCapability], p| {
        *c.iter().find(|x| x.primitive == p).unwrap()
    };
    assert!(light.iter().all(|c| c.feasible), "{light:?}");
    assert!(by(&heavy, Primitive::Translate).feasible);
    assert!(!by(&heavy, Primitive::Pitch).feasible, "{heavy:?}");
    // The requirement scales with the mass, the capability not.
    let (l, h) = (by(&light, Primitive::Pitch), by(&heavy, Primitive::Pitch));
    assert!((h.required / l.required - 6.0).abs() < 1e-6);
    assert!((h.available - l.available).abs() < 0.05 * l.available);
}
