//! Belt primitives on BOP in the physics simulator: the twist map against the motion the
//! belts produce, open- and closed-loop accuracy, the belt motor's stall.

use graspkit_geometry::shapes;
use graspkit_gripper::Gripper;
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::control::{ControlSettings, LoopKind, belt_geometry, contact_frame, hold};
use graspkit_inhand::{PoseSensor, Primitive, belt_speeds, run_primitive, twist_of};
use graspkit_simulation::{SimObject, SimSettings, object};
use graspkit_spatial::{Pose, Rotation, Vec3};
use std::f64::consts::PI;

fn bop() -> Gripper {
    builtin("bop").unwrap()
}

fn settings() -> SimSettings {
    SimSettings {
        mu: 0.5,
        ..SimSettings::default()
    }
}

/// A 50 g object: a 50 mm cube, a 50 × 50 mm cylinder (its axis along x of G) or a 50 mm
/// sphere, with the grasp at its centre.
fn object(kind: &str) -> (SimObject, Pose) {
    let (mesh, X_OG) = match kind {
        "cube" => (shapes::cuboid(Vec3::splat(0.05)), Pose::IDENTITY),
        "cylinder" => (
            shapes::cylinder(0.025, 0.05, 48),
            Pose::from_rotation(Rotation::from_axis_angle(Vec3::Y, PI / 2.0)),
        ),
        _ => (shapes::sphere(0.025, 48, 24), Pose::IDENTITY),
    };
    let o = SimObject::new(&mesh, Some(0.05), 1000.0, object::DEFAULT_HULL_DIRECTIONS).unwrap();
    (o, X_OG)
}

fn run(kind: &str, p: Primitive, amount: f64, mode: LoopKind) -> graspkit_inhand::PrimitiveRun {
    let g = bop();
    let (o, X_OG) = object(kind);
    let mut r = hold(&g, &o, &X_OG, 10.0, true, &settings());
    run_primitive(
        &mut r,
        &g,
        p,
        amount,
        mode,
        &ControlSettings::default(),
        &mut PoseSensor::exact(),
    )
}

#[test]
fn the_twist_map_predicts_the_motion_the_belts_make() {
    // Run each primitive's pattern at 10 mm/s on the fastest belt for 0.2 s and compare
    // the object's measured twist in C with what twist_of predicts for those speeds.
    let g = bop();
    for (kind, p) in [
        ("sphere", Primitive::Translate),
        ("sphere", Primitive::Pitch),
        ("cylinder", Primitive::Pitch),
        ("cube", Primitive::Translate),
    ] {
        let (o, X_OG) = object(kind);
        let mut r = hold(&g, &o, &X_OG, 10.0, false, &settings());
        let X_GC = contact_frame(&r.world);
        let geometry = belt_geometry(&r.world, &g, &X_GC);
        let mut speeds = belt_speeds(&geometry, p.unit());
        let top = speeds.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        speeds.iter_mut().for_each(|s| *s *= 0.01 / top);
        let predicted = twist_of(&geometry, &speeds).unwrap();
        let X_CO0 = X_GC.inverse() * graspkit_inhand::control::grasp_now(&r.world);
        for (i, &s) in speeds.iter().enumerate() {
            r.world.set_belt_speed(i, s);
        }
        let t = 0.2;
        let dt = settings().dt;
        for _ in 0..(t / dt).round() as usize {
            let X = r.X_WE0;
            r.advance(&g, X);
        }
        let X_CO = X_GC.inverse() * graspkit_inhand::control::grasp_now(&r.world);
        let moved = X_CO * X_CO0.inverse();
        let (axis, angle) = moved.rotation.to_axis_angle();
        let w = axis * angle / t;
        let (measured, want) = match p {
            Primitive::Translate => (moved.translation.z / t, predicted.vz),
            Primitive::Pitch => (w.x, predicted.wx),
            Primitive::Roll => (w.y, predicted.wy),
        };
        eprintln!("{kind} {p:?}: measured {measured:.4}, predicted {want:.4}");
        assert!(
            (measured - want).abs() < 0.1 * want.abs(),
            "{kind} {p:?}: measured {measured}, predicted {want}"
        );
    }
}

#[test]
fn translation_open_loop_moves_a_cube_by_the_belt_travel() {
    let r = run("cube", Primitive::Translate, 0.02, LoopKind::Open);
    eprintln!("{:?} error {}", r.change, r.error);
    assert!(r.finished && r.held);
    assert!((r.change.z - 0.02).abs() < 1e-3, "{:?}", r.change);
    assert!(r.error < 1e-3, "error {}", r.error);
}

#[test]
fn closed_loop_pitch_turns_a_sphere_and_a_cylinder_half_a_turn() {
    let c = ControlSettings::default();
    for kind in ["sphere", "cylinder"] {
        let r = run(kind, Primitive::Pitch, PI, LoopKind::Closed);
        eprintln!(
            "{kind}: {:?} error {} in {} s",
            r.change, r.error, r.duration
        );
        assert!(r.finished && r.held, "{kind}: {r:?}");
        // The controller stops inside its thresholds (the true change lags the estimate
        // by the settle after the belts stop).
        assert!(
            (r.change.pitch - PI).abs() < 2.0 * c.threshold_angle,
            "{kind}: {:?}",
            r.change
        );
        assert!(
            r.change.z.abs() < 2.0 * c.threshold_z,
            "{kind}: {:?}",
            r.change
        );
        assert!(r.error < 5e-3, "{kind}: error {}", r.error);
    }
}

#[test]
fn a_stalled_belt_motor_moves_nothing() {
    // With a 0.05 N stall force the belts stop under the object's first resistance;
    // with the default 40 N the same pattern moves the cube 10 mm in 0.5 s.
    let g = bop();
    let (o, X_OG) = object("cube");
    let moved = |stall: f64| {
        let s = SimSettings {
            belt_stall_force: stall,
            ..settings()
        };
        let mut r = hold(&g, &o, &X_OG, 10.0, true, &s);
        let z0 = graspkit_inhand::control::grasp_now(&r.world).translation.z;
        r.world.set_all_belt_speeds(-0.02);
        for _ in 0..(0.5 / s.dt).round() as usize {
            let X = r.X_WE0;
            r.advance(&g, X);
        }
        (graspkit_inhand::control::grasp_now(&r.world).translation.z - z0).abs()
    };
    let (free, stalled) = (moved(40.0), moved(0.05));
    eprintln!("moved {free} m free, {stalled} m stalled");
    assert!((free - 0.01).abs() < 1e-3, "free belts moved it {free} m");
    assert!(stalled < 1e-3, "stalled belts moved it {stalled} m");
}

#[test]
#[ignore = "known: rigid contacts on the 6 mm gap between a finger's belts; see docs/inhand.md"]
fn roll_turns_a_cylinder_half_a_turn() {
    let r = run("cylinder", Primitive::Roll, PI, LoopKind::Closed);
    eprintln!("{:?} error {}", r.change, r.error);
    assert!(r.finished && r.held && r.error < 5e-3, "{r:?}");
}
