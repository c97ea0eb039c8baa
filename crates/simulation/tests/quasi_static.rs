//! The lift test against quasi-static friction limits beyond the linear one (issue 14):
//! torsion of flat pads holding a box away from its centre of mass.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

const G: f64 = 9.80665;

/// The robotiq-2f85's pad: 22 mm along x of G, 38 mm along z (its URDF).
const PAD: (f64, f64) = (0.022, 0.038);

/// The largest load `s · (f_z, τ_y)` one flat patch of `size` (uniform pressure, total
/// normal force `normal`, friction `mu`) carries, for a load direction `(f_z, τ_y)`: an
/// in-plane force along z and a moment about the patch normal through its centre.
///
/// The patch's friction wrenches form a convex set W whose support function is
/// h(u) = μ p ∫ |u_f + u_τ · r⊥| dA (each area element's friction of at most μ p dA, in
/// the direction that maximises the projection); the largest s with s · w in W is
/// min over u of h(u) / (u · w) (Goyal, Ruina & Papadopoulos's limit surface, computed
/// exactly rather than by the ellipsoid approximation). u_x = 0 by the patch's symmetry.
fn patch_capacity(size: (f64, f64), normal: f64, mu: f64, load: (f64, f64)) -> f64 {
    let n = 120;
    let (a, b) = size;
    let p = normal / (a * b);
    let cell = (a / n as f64) * (b / n as f64);
    let mut best = f64::INFINITY;
    // Directions u = (u_z, u_τ) on a half circle, with u_τ scaled by the patch size so
    // the sweep is even.
    for k in 0..2000 {
        let phi = std::f64::consts::PI * (k as f64 + 0.5) / 2000.0 - std::f64::consts::FRAC_PI_2;
        let (uz, ut) = (phi.cos(), phi.sin() / (0.5 * a.hypot(b)));
        let dot = uz * load.0 + ut * load.1;
        if dot <= 0.0 {
            continue;
        }
        let mut h = 0.0;
        for i in 0..n {
            let x = -a / 2.0 + a * (i as f64 + 0.5) / n as f64;
            for j in 0..n {
                let z = -b / 2.0 + b * (j as f64 + 0.5) / n as f64;
                // A unit friction t at (x, z) in the patch's x–z plane gives the force t
                // and the moment r × t about the normal y: τ_y = z t_x − x t_z.
                // u · (t, τ) = t_x (u_τ z) + t_z (u_z − u_τ x).
                h += (ut * z).hypot(uz - ut * x);
            }
        }
        best = best.min(mu * p * cell * h / dot);
    }
    best
}

/// The squeeze F per jaw at which two pads just hold a box of `mass` grasped `d` from its
/// centre of mass (along x of G, gravity along −z of G's pad plane): each pad carries half
/// of (m g, m g d).
fn torsion_limit(mass: f64, d: f64, mu: f64) -> f64 {
    let w = (mass * G / 2.0, mass * G * d / 2.0);
    // The capacity is linear in the squeeze: s(F) = F · s(1).
    1.0 / patch_capacity(PAD, 1.0, mu, w)
}

/// From above, G's +z (approach) down −z of O, closing along y of O, G at `p`.
fn from_above_at(p: Vec3) -> Pose {
    Pose::from_parts(p, Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI))
}

/// Lift test of a 240 × 50 × 60 mm box of `mass` held still for a second, gripped `d`
/// along x from its centre of mass with `force` per jaw: (held, slip). Held means it
/// slipped less than 8 mm: a box that starts to turn stops only once its moment arm has
/// shrunk below the capacity (at 0.85 F*, 32° later: 22 mm at d = 5 cm), and held ones
/// slip under 3 mm.
fn torsion_run(mass: f64, d: f64, force: f64, mu: f64) -> (bool, f64) {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.24, 0.05, 0.06));
    let o = SimObject::new(&m, Some(mass), 1000.0, 64).unwrap();
    let options = LiftOptions {
        jaw_force: force,
        lift: LiftProfile::ConstantAcceleration {
            acceleration: 0.0,
            duration: 1.0,
        },
        shake: None,
        hold_time: 0.0,
        max_slip: 0.008,
        settings: SimSettings {
            mu,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    };
    let X_OG = from_above_at(Vec3::new(d, 0.0, 0.0));
    let r = lift_test(&g, &o, &X_OG, &g.open_posture(), &options);
    assert!(
        !matches!(
            r.failure,
            Some(Failure::PenetratesAtStart { .. } | Failure::ClosedOnNothing)
        ),
        "{r:?}"
    );
    (r.success, r.slip)
}

#[test]
fn torsion_oracle_matches_the_pure_cases() {
    // Pure force: μ F per pad. Pure moment: μ F r̄ with r̄ the patch's mean distance from
    // its centre (for a square of side a, a (√2 + asinh 1) / 6).
    let f = patch_capacity((0.02, 0.02), 10.0, 0.5, (1.0, 0.0));
    assert!((f - 5.0).abs() < 0.01, "{f}");
    let r_bar = 0.02 * (2f64.sqrt() + 1f64.asinh()) / 6.0;
    let t = patch_capacity((0.02, 0.02), 10.0, 0.5, (0.0, 1.0));
    assert!(
        (t - 5.0 * r_bar).abs() < 1e-3 * 5.0 * r_bar,
        "{t} vs {}",
        5.0 * r_bar
    );
}

#[test]
fn pads_hold_an_off_centre_box_iff_its_moment_is_below_their_torsional_friction() {
    let (mass, mu) = (1.0, 0.5);
    for d in [0.05, 0.07, 0.09] {
        let f_star = torsion_limit(mass, d, mu);
        let below = torsion_run(mass, d, 0.85 * f_star, mu);
        let above = torsion_run(mass, d, 1.15 * f_star, mu);
        eprintln!("d {d}: F* {f_star:.1} N; 0.85 F*: {below:?}; 1.15 F*: {above:?}");
        assert!(!below.0, "d {d}: held at 0.85 F* = {:.1} N", 0.85 * f_star);
        assert!(
            above.0,
            "d {d}: dropped at 1.15 F* = {:.1} N",
            1.15 * f_star
        );
    }
}

/// Holding statistics of a light object over `hold` seconds after closing with gravity
/// on and the hand still: (drift of the object in the palm's frame from the end of the
/// first half second, m; largest speed after it, m/s; largest gain of mechanical energy
/// over its value then, J).
fn hold_still(mass: f64, force: f64, hold: f64) -> (f64, f64, f64) {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(mass), 1000.0, 64).unwrap();
    let settings = SimSettings::default();
    let drives = lift::closing_drives(&g, force);
    let q0 = g.open_posture();
    let w = GraspWorld::new(&g, &o, &from_above_at(Vec3::ZERO), &q0, &drives, &settings);
    let mut run = lift::Run::new(w, &g, None);
    run.close(&g, 1.0, 0.1);
    run.world.set_gravity(true);
    run.world.set_patch_torsion(true);
    run.world.set_contact_recycling(settings.contact_recycling);
    let dt = settings.dt;
    let energy = |w: &GraspWorld| {
        let b = &w.world.bodies[w.object];
        let v = b.linvel();
        let om = b.angvel();
        let R = graspkit_spatial::Mat3::from_quat(b.position().rotation);
        let I_W = R * o.inertia * R.transpose();
        0.5 * mass * v.length_squared() + 0.5 * om.dot(I_W * om) + mass * G * b.center_of_mass().z
    };
    let in_palm = |w: &GraspWorld| (w.link_pose(0).inverse() * w.object_pose()).translation;
    let (mut ref_p, mut ref_e) = (Vec3::ZERO, 0.0);
    let (mut drift, mut speed, mut gain) = (0.0f64, 0.0f64, f64::NEG_INFINITY);
    let steps = (hold / dt).round() as usize;
    for k in 1..=steps {
        let X_WE0 = run.X_WE0;
        run.advance(&g, X_WE0);
        let t = k as f64 * dt;
        if (t - 0.5).abs() < 0.5 * dt {
            ref_p = in_palm(&run.world);
            ref_e = energy(&run.world);
        } else if t > 0.5 {
            drift = drift.max((in_palm(&run.world) - ref_p).length());
            speed = speed.max(run.world.world.bodies[run.world.object].linvel().length());
            gain = gain.max(energy(&run.world) - ref_e);
        }
    }
    (drift, speed, gain)
}

#[test]
fn a_light_object_under_a_hard_squeeze_neither_jitters_nor_gains_energy() {
    // 50 g between two 40 N jaws (80 times its weight) held still for 5 s. Measured: a
    // 0.17 mm drift with the jaws, 0.09 mm/s at most, no energy gain (1.9 mm at 1/240 s
    // with the jaws' damper, 0.77 mm at 1/960 s without it).
    let (drift, speed, gain) = hold_still(0.05, 40.0, 5.0);
    eprintln!("drift {drift:e} m, speed {speed:e} m/s, energy gain {gain:e} J");
    assert!(drift < 5e-4, "the object crept {drift} m in the hand");
    assert!(speed < 1e-3, "the object jittered at {speed} m/s");
    // Less than lifting it by 0.1 mm.
    assert!(gain < 0.05 * G * 1e-4, "the object gained {gain} J");
}

/// The robotiq-2f85 with round fingertips: each pad and finger body replaced by one
/// cylinder of radius `r` along the approach (z of G), its surface on the pad's plane.
fn round_tipped_jaw(r: f64) -> graspkit_gripper::Gripper {
    let urdf = include_str!("../../gripper/assets/robotiq_2f85/robotiq_2f85.urdf");
    let sidecar = include_str!("../../gripper/assets/robotiq_2f85/robotiq_2f85.yaml");
    let mut text = String::new();
    let mut finger_side = None;
    let mut skip = false;
    for line in urdf.lines() {
        if line.contains("<link name=\"left_finger\">") {
            finger_side = Some(1.0);
        } else if line.contains("<link name=\"right_finger\">") {
            finger_side = Some(-1.0);
        }
        if let Some(side) = finger_side {
            if line.contains("<collision>") {
                skip = true;
            } else if line.contains("</link>") {
                text.push_str(&format!(
                    "<collision><origin xyz=\"0 {} 0.15\"/><geometry><cylinder radius=\"{r}\" \
                     length=\"0.038\"/></geometry></collision>\n",
                    side * r
                ));
                finger_side = None;
            }
        }
        if skip {
            skip = !line.contains("</collision>");
            continue;
        }
        text.push_str(line);
        text.push('\n');
    }
    let no_meshes = |f: &str| Err(graspkit_geometry::MeshError::invalid(f, "no meshes"));
    graspkit_gripper::urdf::gripper_from_urdf(
        "round.urdf",
        &text,
        "round.yaml",
        sidecar,
        &no_meshes,
    )
    .unwrap()
}

/// Round fingertips of radius 10 mm squeeze a vertical 0.2 kg cylinder of radius `radius`
/// (gravity off) with the jaws' closing axis `e` beside its axis: how far the object has
/// moved across the closing axis by the end of closing and 1 s of squeezing, metres.
fn squeeze_out(radius: f64, e: f64, mu: f64) -> f64 {
    let g = round_tipped_jaw(0.01);
    let m = shapes::cylinder(radius, 0.06, 256);
    let o = SimObject::new(&m, Some(0.2), 1000.0, 2000).unwrap();
    let settings = SimSettings {
        mu,
        ..SimSettings::default()
    };
    let drives = lift::closing_drives(&g, 40.0);
    let X_OG = from_above_at(Vec3::new(e, 0.0, 0.0));
    let w = GraspWorld::new(&g, &o, &X_OG, &g.open_posture(), &drives, &settings);
    let mut run = lift::Run::new(w, &g, None);
    run.close(&g, 1.0, 0.1);
    run.world.set_patch_torsion(settings.patch_torsion);
    run.world.set_contact_recycling(settings.contact_recycling);
    for _ in 0..(1.0 / settings.dt) as usize {
        let X_WE0 = run.X_WE0;
        run.advance(&g, X_WE0);
    }
    run.world.object_pose().translation.x.abs()
}

/// Round fingertips squeeze a vertical cylinder of `radius` off its symmetry plane by e:
/// two parallel cylinders touch along the line joining their axes, so the normal leans by
/// α with sin α = e / (R + r) from the closing axis, and friction holds the object iff
/// tan α ≤ μ, whatever the squeeze. Checked at tan α = 0 and 0.8 μ (held) and 1.2 μ (out).
fn round_tips_hold_iff_tan_alpha_is_below_mu(radius: f64) {
    let mu: f64 = 0.5;
    for (k, held) in [(0.0, true), (0.8, true), (1.2, false)] {
        let alpha = (k * mu).atan();
        let e = (radius + 0.01) * alpha.sin();
        let moved = squeeze_out(radius, e, mu);
        eprintln!("R {radius}: tan α = {k} μ (e {e:.4}): moved {moved:.4} m");
        if held {
            assert!(
                moved < 2e-3,
                "R {radius}, tan α = {k} μ: squeezed out by {moved} m"
            );
        } else {
            assert!(moved > 5e-3, "R {radius}, tan α = {k} μ: held ({moved} m)");
        }
    }
}

#[test]
fn round_tips_squeeze_a_30_mm_cylinder_out_iff_the_normals_leave_the_friction_cone() {
    // Measured 2026-12-18: moved 0, 0.5 mm and 97 mm.
    round_tips_hold_iff_tan_alpha_is_below_mu(0.03);
}

/// Known disagreement (issue 14, docs/benchmarks.md "Quasi-static limits"): the 6 mm rod
/// holds on its symmetry plane and goes at 1.2 μ, but at 0.8 μ rapier throws it out
/// (0.85 m in the second; 2026-12-18). It holds while contacts are recycled, which the
/// lift test turns off once the hand moves (recycled contacts let held objects creep down
/// the jaws during the shake: 7 of 30 planned bottle grasps held instead of 28), and the
/// fault stays with per-point friction, 16–32 substeps, contacts at 1–3 kHz instead of
/// 300 Hz, warm-started joints, friction in the bias pass, no contact clustering and
/// polyhedral tips. Flat pads on the same thin rod hold.
#[test]
#[ignore = "known disagreement: rapier's fresh curved-on-curved contacts on a thin rod (issue 14)"]
fn round_tips_squeeze_a_6_mm_rod_out_iff_the_normals_leave_the_friction_cone() {
    round_tips_hold_iff_tan_alpha_is_below_mu(0.006);
}
