//! The search (Algorithm 1): add modules one at a time; for each total, try every
//! configuration in enumeration order with the paper's planner — a fixed number of seeded
//! wrist poses and pre-shapes, each approaching along the palm normal until the object is
//! hit, closing the fingers until they stop, and scoring the contacts with epsilon — and
//! return the first configuration whose best grasp reaches Q_desired on every object.
//! The configurations of one total are evaluated in parallel, and the first success in
//! enumeration order wins, so the answer is the sequential one.

use crate::bounds::{modules_per_finger, modules_per_finger_max, modules_per_finger_min};
use crate::enumerate::{Configuration, configurations};
use graspkit_gripper::approach::approach;
use graspkit_gripper::modular::{ModularDescription, ModuleSpec, modular};
use graspkit_gripper::{Gripper, evaluate_grasp};
use graspkit_planner::PlanObject;
use graspkit_spatial::Vec3;
use parry3d_f64::math::{Pose, Rotation};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Settings of the search (defaults as in the paper where it gives them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignOptions {
    /// Q_desired: the epsilon a grasp must reach (0.1: "a human would consider it stable").
    pub q_desired: f64,
    pub module: ModuleSpec,
    /// Overrides M (modules per finger).
    pub max_modules_per_finger: Option<usize>,
    /// Wrist poses and pre-shapes tried per configuration and object (50).
    pub poses: usize,
    /// Give up after this many modules in all.
    pub max_modules: usize,
    pub mu: f64,
    pub edges: usize,
    pub seed: u64,
}

impl Default for DesignOptions {
    fn default() -> Self {
        DesignOptions {
            q_desired: 0.1,
            module: ModuleSpec::Y1,
            max_modules_per_finger: None,
            poses: 50,
            max_modules: 12,
            mu: 0.5,
            edges: 8,
            seed: 1,
        }
    }
}

/// One configuration tried and the best quality it reached (the worst over objects).
#[derive(Clone, Debug, PartialEq)]
pub struct Trial {
    pub configuration: Configuration,
    pub epsilon: f64,
}

/// The outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignResult {
    /// The first configuration reaching Q_desired, if any within `max_modules`.
    pub found: Option<Trial>,
    /// Every configuration evaluated, in enumeration order.
    pub trials: Vec<Trial>,
    pub modules_per_finger_min: usize,
    pub modules_per_finger_max: usize,
    /// M, the modules per finger the search used.
    pub modules_per_finger: usize,
}

/// The best epsilon of `poses` seeded approach-and-close grasps of `g` on `object`.
pub fn best_grasp_quality(
    g: &Gripper,
    object: &PlanObject,
    options: &DesignOptions,
    seed: u64,
) -> f64 {
    let frame = object.frame(options.mu, options.edges);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Far enough that the open hand starts clear of the object.
    let reach: f64 = g.links.len().max(1) as f64 * options.module.length;
    let start = object.bounding_radius + reach + 0.05;
    let open = g.open_posture();
    let mut best = 0.0f64;
    for _ in 0..options.poses {
        // Approach direction uniform on the sphere, a random roll about it, and a pre-shape
        // between fully open and half closed.
        let z: f64 = 2.0 * rng.random::<f64>() - 1.0;
        let phi: f64 = rng.random::<f64>() * std::f64::consts::TAU;
        let s = (1.0 - z * z).max(0.0).sqrt();
        let dir = Vec3::new(s * phi.cos(), s * phi.sin(), z);
        let roll: f64 = rng.random::<f64>() * std::f64::consts::TAU;
        let closing: f64 = rng.random::<f64>() * 0.5;
        let rotation =
            Rotation::from_rotation_arc(Vec3::Z, dir) * Rotation::from_axis_angle(Vec3::Z, roll);
        let X_OG = Pose::from_parts(object.bounding_center - dir * start, rotation);
        let q0: Vec<f64> = g
            .joints
            .iter()
            .zip(&open)
            .map(|(j, &o)| o + closing * (j.upper - j.lower) * j.closing_velocity.signum())
            .collect();
        let mut q0 = q0;
        g.clamp(&mut q0);
        g.apply_mimic(&mut q0);
        let a = approach(g, &X_OG, &q0, &object.query, 2.0 * start);
        if a.touching.is_none() {
            continue;
        }
        let r = evaluate_grasp(g, &object.query, &frame, &a.X_OG, &q0, true);
        if r.collision.is_empty() && r.self_collision.is_empty() {
            best = best.max(r.quality.epsilon);
        }
    }
    best
}

impl DesignResult {
    /// The trial with the highest epsilon (the first of equals): what the search got
    /// closest with when nothing reached Q_desired.
    pub fn best(&self) -> Option<&Trial> {
        self.trials
            .iter()
            .fold(None, |b: Option<&Trial>, t| match b {
                Some(b) if b.epsilon >= t.epsilon => Some(b),
                _ => Some(t),
            })
    }
}

/// Runs the search over `objects` (the gripper must reach Q_desired on each).
pub fn design(objects: &[PlanObject], options: &DesignOptions) -> DesignResult {
    let radius = objects
        .iter()
        .map(|o| o.bounding_radius)
        .fold(0.0, f64::max);
    let m_min = modules_per_finger_min(radius, options.module.length);
    let m_max = modules_per_finger_max(&options.module);
    let per_finger = modules_per_finger(m_min, m_max, options.max_modules_per_finger);
    let mut trials = Vec::new();
    let mut index = 0u64;
    for m in 1..=options.max_modules.max(1) {
        let configs: Vec<(u64, Configuration)> = configurations(m, per_finger)
            .map(|c| {
                index += 1;
                (index, c)
            })
            .collect();
        let scored: Vec<Trial> = configs
            .par_iter()
            .map(|(i, c)| {
                let desc = ModularDescription {
                    base: c.base,
                    fingers: c.fingers.clone(),
                    module: options.module,
                };
                let epsilon = match modular(&desc) {
                    Ok(g) => objects
                        .iter()
                        .enumerate()
                        .map(|(k, o)| {
                            best_grasp_quality(&g, o, options, options.seed ^ (i << 8) ^ k as u64)
                        })
                        .fold(f64::INFINITY, f64::min),
                    Err(_) => 0.0,
                };
                Trial {
                    configuration: c.clone(),
                    epsilon: if epsilon.is_finite() { epsilon } else { 0.0 },
                }
            })
            .collect();
        for t in scored {
            let ok = t.epsilon >= options.q_desired;
            trials.push(t.clone());
            if ok {
                return DesignResult {
                    found: Some(t),
                    trials,
                    modules_per_finger_min: m_min,
                    modules_per_finger_max: m_max,
                    modules_per_finger: per_finger,
                };
            }
        }
    }
    DesignResult {
        found: None,
        trials,
        modules_per_finger_min: m_min,
        modules_per_finger_max: m_max,
        modules_per_finger: per_finger,
    }
}
