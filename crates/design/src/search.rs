//! The search (Algorithm 1): add modules one at a time; for each total, try every
//! configuration in enumeration order with a grasp planner and return the first
//! configuration whose best grasp reaches Q_desired on every object.
//!
//! Two planners: the paper's (a fixed number of seeded wrist poses and pre-shapes, each
//! approaching along the palm normal until the object is hit, closing the fingers until
//! they stop, and scoring the contacts with epsilon) and, as an option, the simulated
//! annealing planner of `graspkit-planner`. The configurations of one total are evaluated
//! in parallel, and the first success in enumeration order wins, so the answer is the
//! sequential one whatever the thread count.

use crate::bounds::{modules_per_finger, modules_per_finger_max, modules_per_finger_min};
use crate::enumerate::{Configuration, configurations_among};
use crate::modular::{BaseType, ModularDescription, ModuleSpec, modular};
use graspkit_geometry::SurfaceSampler;
use graspkit_geometry::enclosing::minimum_enclosing_sphere;
use graspkit_gripper::Gripper;
use graspkit_mechanics::approach::{TOUCHING_CLEARANCE, approach_to};
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::{ContactChoice, Grasp, PlanContext, PlanObject, Planner};
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// The grasp planner run on each configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DesignPlanner {
    /// The paper's: [`DesignOptions::poses`] seeded approach-and-close grasps.
    Sampled,
    /// Simulated annealing over eigengrasps and wrist pose: `restarts` runs of `steps`.
    Annealing { restarts: u64, steps: u64 },
}

impl DesignPlanner {
    pub fn as_str(self) -> &'static str {
        match self {
            DesignPlanner::Sampled => "sampled",
            DesignPlanner::Annealing { .. } => "sa",
        }
    }
}

/// Settings of the search (defaults as in the paper where it gives them).
#[derive(Clone, Debug, PartialEq)]
pub struct DesignOptions {
    /// Q_desired: the epsilon a grasp must reach (0.1: "a human would consider it stable").
    pub q_desired: f64,
    pub module: ModuleSpec,
    /// Overrides M (modules per finger).
    pub max_modules_per_finger: Option<usize>,
    /// Wrist poses and pre-shapes tried per configuration and object (50).
    pub poses: usize,
    /// Also approach along the object's principal axes ([`axis_rays`]: 72 more poses per
    /// configuration and object, the same for every seed). Off by default: the paper's
    /// planner draws every ray at random.
    pub axis_rays: bool,
    /// Give up after this many modules in all.
    pub max_modules: usize,
    pub mu: f64,
    pub edges: usize,
    pub seed: u64,
    pub planner: DesignPlanner,
    /// The base layouts tried (all three by default).
    pub bases: Vec<BaseType>,
    /// The orientations a module may be mounted at (radians): every module after a
    /// finger's first takes each of them in turn, for every partition and base
    /// ([`crate::enumerate::assemblies`]); `[0]`: all modules parallel, the paper's default.
    pub twists: Vec<f64>,
}

impl Default for DesignOptions {
    fn default() -> Self {
        DesignOptions {
            q_desired: 0.1,
            module: ModuleSpec::Y1,
            max_modules_per_finger: None,
            poses: 50,
            axis_rays: false,
            max_modules: 12,
            mu: 0.5,
            edges: 8,
            seed: 1,
            planner: DesignPlanner::Sampled,
            bases: BaseType::ALL.to_vec(),
            twists: vec![0.0],
        }
    }
}

/// One configuration tried: the quality it reached (the worst over objects of each
/// object's best grasp), its best grasp of each object, and where it came in the search.
#[derive(Clone, Debug)]
pub struct Trial {
    pub configuration: Configuration,
    pub epsilon: f64,
    /// The best grasp found on each object (None when no closed, collision-free grasp
    /// touched it), in the order of the objects.
    pub grasps: Vec<Option<Grasp>>,
    /// Iteration i of Algorithm 1: the total module count m(i).
    pub iteration: usize,
    /// Position within the iteration, from 1.
    pub step: usize,
    /// Wall time of this configuration's planning, seconds.
    pub seconds: f64,
}

/// The outcome.
#[derive(Clone, Debug)]
pub struct DesignResult {
    /// The first configuration reaching Q_desired, if any within `max_modules`.
    pub found: Option<Trial>,
    /// Every configuration evaluated, in enumeration order.
    pub trials: Vec<Trial>,
    pub modules_per_finger_min: usize,
    pub modules_per_finger_max: usize,
    /// M, the modules per finger the search used.
    pub modules_per_finger: usize,
    /// The caller stopped the search ([`design_until`]) before it found or ran out.
    pub interrupted: bool,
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

/// Where a running search is, for a progress display.
#[derive(Clone, Copy, Debug)]
pub struct DesignProgress {
    /// The iteration's total module count.
    pub modules: usize,
    /// Configurations evaluated so far (all iterations).
    pub evaluated: usize,
    /// Best epsilon so far.
    pub best: f64,
}

/// The modular gripper of `c` built from `module`.
pub fn gripper_of(
    c: &Configuration,
    module: &ModuleSpec,
) -> Result<Gripper, graspkit_gripper::GripperError> {
    modular(&ModularDescription {
        base: c.base,
        fingers: c.fingers.clone(),
        module: *module,
        orientations: c.orientations.clone(),
    })
}

/// Edges sharper than this (radians) keep their facets' normals when approach rays are
/// drawn: 30°, so a box stays a box and a 12-sided cylinder is smooth.
const SMOOTHING_CREASE: f64 = std::f64::consts::FRAC_PI_6;

/// The best of `poses` seeded approach-and-close grasps of `g` on `object` (the paper's
/// planner), or None when none closes on it without collision.
pub fn best_sampled_grasp(
    g: &Gripper,
    object: &PlanObject,
    options: &DesignOptions,
    seed: u64,
) -> Option<Grasp> {
    let frame = object.frame(options.mu, options.edges);
    let ctx = PlanContext::new(object, g, frame, &ContactChoice::All).ok()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Far enough that the open hand starts clear of the object.
    let reach: f64 = g.links().len().max(1) as f64 * options.module.length;
    let start = object.bounding_radius + reach + 0.05;
    let open = g.open_posture();
    let mut best: Option<Grasp> = None;
    // Rays along the smooth surface's normal: a faceted sphere's facet normals miss its
    // centre by up to half a facet angle, which costs a power grasp most of its epsilon.
    let surface = SurfaceSampler::smooth(&object.mesh, SMOOTHING_CREASE);
    let fixed = if options.axis_rays {
        axis_rays(object)
    } else {
        Vec::new()
    };
    for pose in 0..fixed.len() + options.poses {
        // OpenRAVE's grasp planner (the paper's) approaches along rays into the surface:
        // a point drawn by area, the palm normal along its inward normal, a random roll
        // about it, and a pre-shape between fully open and half closed. The axis rays
        // come first, so the random ones draw the same numbers with or without them.
        let ray = fixed.get(pose).copied().unwrap_or_else(|| {
            let s = surface.sample(&mut rng);
            ApproachRay {
                aim: s.point,
                dir: -s.smooth_normal,
                roll: rng.random::<f64>() * std::f64::consts::TAU,
                closing: rng.random::<f64>() * 0.5,
            }
        });
        let (dir, closing) = (ray.dir, ray.closing);
        let rotation = Rotation::from_rotation_arc(Vec3::Z, dir)
            * Rotation::from_axis_angle(Vec3::Z, ray.roll);
        let X_OG = Pose::from_parts(ray.aim - dir * start, rotation);
        let mut q0: Vec<f64> = g
            .joints()
            .iter()
            .zip(&open)
            .map(|(j, &o)| o + closing * (j.upper - j.lower) * j.closing_velocity.signum())
            .collect();
        g.clamp(&mut q0);
        g.apply_mimic(&mut q0);
        let a = approach_to(
            g,
            &X_OG,
            &q0,
            &object.query,
            2.0 * start,
            TOUCHING_CLEARANCE,
        );
        if a.touching.is_none() {
            continue;
        }
        if let Some(grasp) = ctx.close_and_score(&a.X_OG, &q0, None, "approach", seed, pose as u64)
            && best.as_ref().is_none_or(|b| grasp.epsilon > b.epsilon)
        {
            best = Some(grasp);
        }
    }
    best
}

/// One approach: the palm normal (+z of G) along the unit `dir` (in O) on the line through
/// `aim` (in O, metres), rolled by `roll` (radians) about it, the fingers closed by
/// `closing` (a fraction of their range) before the approach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApproachRay {
    pub aim: Vec3,
    pub dir: Vec3,
    pub roll: f64,
    pub closing: f64,
}

/// Approaches along the object's principal axes, as GraspIt!'s primitive-based planner
/// aligns its pre-grasps with a shape's axes: for each axis a, both ways, and each other
/// axis b, the ray along a through the centroid and ½ of the object's half extent to
/// either side along b, with G's x axis along b and across it; the hand open. 72 rays
/// (3 · 2 · 2 · 3 · 2), the same for every seed. A single finger wrapping a bottle
/// against the palm needs the bottle across the finger's bending plane and beside its
/// root, a narrow set of random rays (docs/benchmarks.md, Table I).
pub fn axis_rays(object: &PlanObject) -> Vec<ApproachRay> {
    let a = &object.axes;
    let half_extent = |u: Vec3| {
        object
            .mesh
            .vertices()
            .iter()
            .map(|v| (*v - a.centroid).dot(u).abs())
            .fold(0.0, f64::max)
    };
    let mut out = Vec::with_capacity(72);
    for i in 0..3 {
        for sign in [-1.0, 1.0] {
            let dir = sign * a.axes[i];
            let r0 = Rotation::from_rotation_arc(Vec3::Z, dir);
            for b in [a.axes[(i + 1) % 3], a.axes[(i + 2) % 3]] {
                let h = half_extent(b);
                // The roll that puts G's x axis along b.
                let along = b.dot(r0 * Vec3::Y).atan2(b.dot(r0 * Vec3::X));
                for offset in [-0.5, 0.0, 0.5] {
                    for turn in [0.0, std::f64::consts::FRAC_PI_2] {
                        out.push(ApproachRay {
                            aim: a.centroid + offset * h * b,
                            dir,
                            roll: along + turn,
                            closing: 0.0,
                        });
                    }
                }
            }
        }
    }
    out
}

/// The best grasp of `restarts` simulated-annealing runs of `steps` steps each.
pub fn best_annealing_grasp(
    g: &Gripper,
    object: &PlanObject,
    options: &DesignOptions,
    seed: u64,
    restarts: u64,
    steps: u64,
) -> Option<Grasp> {
    let frame = object.frame(options.mu, options.edges);
    let ctx = PlanContext::new(object, g, frame, &ContactChoice::All).ok()?;
    let planner = Annealing {
        options: AnnealingOptions {
            steps: steps.max(1),
            ..AnnealingOptions::default()
        },
    };
    (0..restarts)
        .flat_map(|r| planner.restart(&ctx, seed, r).grasps)
        .fold(None, |best: Option<Grasp>, g| match best {
            Some(b) if b.epsilon >= g.epsilon => Some(b),
            _ => Some(g),
        })
}

/// A seed for configuration `c` from its content (FNV-1a over fingers, base and
/// assembly), so a configuration is planned alike whatever else the search enumerates:
/// restricting the bases or allowing more orientations leaves the other configurations'
/// qualities unchanged.
fn configuration_seed(c: &Configuration) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    for &x in &c.fingers {
        eat(x as u64);
    }
    eat(u64::MAX);
    eat(c.base as u64);
    // An assembly that one global twist t described before orientations were per module
    // (every finger's modules at t, 0, t, …; t = 0 for all parallel) hashes as that t did,
    // so those configurations keep their seeds and results.
    match global_twist(c) {
        Some(t) => eat(t.to_bits()),
        None => {
            for &o in c.orientations.iter().flatten() {
                eat(o.to_bits());
            }
            eat(u64::MAX);
        }
    }
    h
}

/// The t of an assembly with every module after a finger's first at t, 0, t, 0, …
fn global_twist(c: &Configuration) -> Option<f64> {
    let t = c
        .orientations
        .iter()
        .flatten()
        .next()
        .copied()
        .unwrap_or(0.0);
    c.orientations
        .iter()
        .all(|o| {
            o.iter()
                .enumerate()
                .all(|(i, &v)| v == if i % 2 == 0 { t } else { 0.0 })
        })
        .then_some(t)
}

/// Plans configuration `c` on every object.
fn evaluate(
    c: &Configuration,
    objects: &[PlanObject],
    options: &DesignOptions,
) -> (f64, Vec<Option<Grasp>>) {
    let index = configuration_seed(c);
    let Ok(g) = gripper_of(c, &options.module) else {
        return (0.0, vec![None; objects.len()]);
    };
    let grasps: Vec<Option<Grasp>> = objects
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let seed = options.seed ^ index.rotate_left(8) ^ k as u64;
            match options.planner {
                DesignPlanner::Sampled => best_sampled_grasp(&g, o, options, seed),
                DesignPlanner::Annealing { restarts, steps } => {
                    best_annealing_grasp(&g, o, options, seed, restarts, steps)
                }
            }
        })
        .collect();
    let epsilon = grasps
        .iter()
        .map(|g| g.as_ref().map_or(0.0, |g| g.epsilon))
        .fold(f64::INFINITY, f64::min);
    (if epsilon.is_finite() { epsilon } else { 0.0 }, grasps)
}

/// Runs the search over `objects` (the gripper must reach Q_desired on each).
pub fn design(objects: &[PlanObject], options: &DesignOptions) -> DesignResult {
    design_with_progress(objects, options, &|_| {})
}

/// As [`design`], calling `progress` (from any worker thread) as each configuration
/// finishes. Runs on the current rayon pool (the caller's, or the global one).
pub fn design_with_progress(
    objects: &[PlanObject],
    options: &DesignOptions,
    progress: &(dyn Fn(DesignProgress) + Sync),
) -> DesignResult {
    design_until(objects, options, progress, &|| false)
}

/// As [`design_with_progress`], asking `stop` before each batch of configurations (a few
/// per thread): once it says yes, the search returns what it evaluated so far, marked
/// [`DesignResult::interrupted`] (Ctrl-C in Python).
pub fn design_until(
    objects: &[PlanObject],
    options: &DesignOptions,
    progress: &(dyn Fn(DesignProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> DesignResult {
    // Eq. 1's R: the exact minimum enclosing sphere (Welzl), not the planner's few-percent
    // bounding sphere, so that M_min is the paper's.
    let radius = objects
        .iter()
        .map(|o| minimum_enclosing_sphere(&o.mesh).radius)
        .fold(0.0, f64::max);
    let m_min = modules_per_finger_min(radius, options.module.length);
    let m_max = modules_per_finger_max(&options.module);
    let per_finger = modules_per_finger(m_min, m_max, options.max_modules_per_finger);
    let mut trials: Vec<Trial> = Vec::new();
    let evaluated = AtomicUsize::new(0);
    // Best epsilon so far as f64 bits: non-negative floats order like their bits.
    let best_bits = std::sync::atomic::AtomicU64::new(0);
    let result = |found: Option<Trial>, trials: Vec<Trial>, interrupted| DesignResult {
        found,
        trials,
        modules_per_finger_min: m_min,
        modules_per_finger_max: m_max,
        modules_per_finger: per_finger,
        interrupted,
    };
    for m in 1..=options.max_modules.max(1) {
        let configs: Vec<Configuration> =
            configurations_among(m, per_finger, &options.bases, &options.twists).collect();
        // Chunks of a few per thread: every configuration of a chunk runs even when an
        // earlier one succeeds, but none after the chunk does.
        let chunk = 2 * rayon::current_num_threads().max(1);
        for (c0, batch) in configs.chunks(chunk).enumerate() {
            if stop() {
                return result(None, trials, true);
            }
            let scored: Vec<Trial> = batch
                .par_iter()
                .enumerate()
                .map(|(s, c)| {
                    let step = c0 * chunk + s;
                    let t = Instant::now();
                    let (epsilon, grasps) = evaluate(c, objects, options);
                    let seconds = t.elapsed().as_secs_f64();
                    best_bits.fetch_max(epsilon.max(0.0).to_bits(), Ordering::Relaxed);
                    progress(DesignProgress {
                        modules: m,
                        evaluated: evaluated.fetch_add(1, Ordering::Relaxed) + 1,
                        best: f64::from_bits(best_bits.load(Ordering::Relaxed)),
                    });
                    Trial {
                        configuration: c.clone(),
                        epsilon,
                        grasps,
                        iteration: m,
                        step: step + 1,
                        seconds,
                    }
                })
                .collect();
            for t in scored {
                let ok = t.epsilon >= options.q_desired;
                trials.push(t.clone());
                if ok {
                    return result(Some(t), trials, false);
                }
            }
        }
    }
    result(None, trials, false)
}
