//! Modular gripper design as a use case (`graspkit design`): the request, the module file,
//! the search's table, and the written gripper with its best grasps.

use crate::error::{Error, Result, read_text, write_file};
use crate::gripper::write_gripper;
use crate::mesh::{Household, positive};
use crate::object::{PlanObject, object_name, prepare_object};
pub use graspkit_design::DesignProgress;
use graspkit_design::modular::{BaseType, ModuleSpec};
use graspkit_design::paper::{PaperTrial, TABLE_I};
use graspkit_design::{DesignOptions, DesignPlanner, Trial, gripper_of};
use graspkit_grasp_file::Syntax;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A design request; [`DesignRequest::new`] has `graspkit design`'s defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignRequest {
    /// The gripper must grasp each of these meshes (metres before `scale`).
    pub objects: Vec<PathBuf>,
    pub scale: f64,
    /// Q_desired, the Ferrari–Canny epsilon a grasp must reach.
    pub q_desired: f64,
    /// M (None: M_min = ⌈R/l⌉ within the torque bound).
    pub max_modules_per_finger: Option<usize>,
    /// Sampled planner: wrist poses and pre-shapes per configuration and object.
    pub poses: usize,
    /// Sampled planner: also approach along the object's principal axes (72 poses more,
    /// the same for every seed; `graspkit_design::search::axis_rays`).
    #[serde(default)]
    pub axis_rays: bool,
    pub max_modules: usize,
    pub planner: DesignPlannerSpec,
    pub bases: Vec<BaseName>,
    /// Assembly orientations, degrees.
    pub twists: Vec<f64>,
    pub mu: f64,
    pub seed: u64,
    /// A module YAML file (None: the Y1 module).
    pub module: Option<PathBuf>,
    /// Write the gripper and its best grasps into this folder.
    pub out: Option<PathBuf>,
}

impl DesignRequest {
    pub fn new(objects: Vec<PathBuf>) -> DesignRequest {
        DesignRequest {
            objects,
            scale: 1.0,
            q_desired: 0.1,
            max_modules_per_finger: None,
            poses: 50,
            axis_rays: false,
            max_modules: 12,
            planner: DesignPlannerSpec::Sampled,
            bases: BaseName::ALL.to_vec(),
            twists: vec![0.0],
            mu: 0.5,
            seed: 1,
            module: None,
            out: None,
        }
    }
}

/// The planner run on each configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "name", rename_all = "snake_case", deny_unknown_fields)]
pub enum DesignPlannerSpec {
    /// The paper's seeded approach-and-close grasps.
    Sampled,
    /// Simulated annealing, `restarts` runs of `steps`.
    Sa { restarts: u64, steps: u64 },
}

/// A base layout (modular-grasping paper, Fig. 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BaseName {
    Linear,
    Circular,
    /// Two facing rows.
    Opposable,
    /// One finger (the longest) facing the rest: the paper's one-opposable-finger base.
    Thumb,
}

impl BaseName {
    pub const ALL: [BaseName; 4] = [
        BaseName::Linear,
        BaseName::Circular,
        BaseName::Opposable,
        BaseName::Thumb,
    ];
}

/// A module description file (SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModuleFile {
    /// Metres.
    pub length: f64,
    /// Metres (square cross-section).
    pub width: f64,
    /// Servo stall torque, N·m.
    pub torque_limit: f64,
    /// Kilograms.
    pub mass: f64,
    /// Joint range either side of straight, radians.
    pub range: f64,
}

/// Reads a module file; errors name the file and the field.
pub fn read_module(path: &Path) -> Result<ModuleSpec> {
    let name = path.display().to_string();
    let text = read_text(path)?;
    let m: ModuleFile =
        serde_saphyr::from_str(&text).map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
    // Upper bounds a real module keeps far from; 1e308 overflowed the collision
    // queries into a panic.
    for (field, v, max) in [
        ("length", m.length, 1.0),
        ("width", m.width, 1.0),
        ("torque_limit", m.torque_limit, 1e4),
        ("mass", m.mass, 100.0),
        ("range", m.range, std::f64::consts::TAU),
    ] {
        positive(field, v).map_err(|e| e.context(&name))?;
        if v > max {
            return Err(Error::bad_input(format!(
                "{name}: {field} must be at most {max}, got {v:e}"
            )));
        }
    }
    Ok(ModuleSpec {
        length: m.length,
        width: m.width,
        torque_limit: m.torque_limit,
        mass: m.mass,
        range: m.range,
    })
}

/// One row of the paper's Table I.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrialRow {
    pub iteration: usize,
    pub step: usize,
    pub modules: usize,
    pub fingers: Vec<usize>,
    pub base: &'static str,
    /// Per finger, each module's orientation after the first, relative to it (radians).
    pub orientations: Vec<Vec<f64>>,
    pub epsilon: f64,
    pub seconds: f64,
}

impl TrialRow {
    fn of(t: &Trial) -> TrialRow {
        TrialRow {
            iteration: t.iteration,
            step: t.step,
            modules: t.configuration.modules(),
            fingers: t.configuration.fingers.clone(),
            base: t.configuration.base.as_str(),
            orientations: t.configuration.orientations.clone(),
            epsilon: t.epsilon,
            seconds: t.seconds,
        }
    }
}

/// The module the search built from, and whether its mass and torque (which set M_max by
/// Eq. 2) are the Y1 module's assumed values rather than a module file's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModuleUsed {
    /// `Y1`, or `file` for a module file.
    pub name: &'static str,
    /// Metres.
    pub length: f64,
    /// Metres.
    pub width: f64,
    /// Kilograms.
    pub mass: f64,
    /// N·m.
    pub torque_limit: f64,
    /// True for the built-in Y1: the paper gives its size, not its mass or servo torque.
    pub assumed: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModuleBounds {
    pub min: usize,
    pub max: usize,
    pub used: usize,
}

/// The search's outcome; `graspkit design --json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignReport {
    /// The first configuration reaching Q_desired.
    pub found: Option<TrialRow>,
    /// The highest-quality configuration tried.
    pub best: Option<TrialRow>,
    pub modules_per_finger: ModuleBounds,
    pub module: ModuleUsed,
    pub planner: &'static str,
    /// The paper's own Table I, when the request is its experiment: the built-in ketchup
    /// bottle alone, unscaled.
    pub paper_table: Option<&'static [PaperTrial]>,
    /// Every configuration tried, in the paper's order.
    pub trials: Vec<TrialRow>,
    /// Files written (`out`).
    pub written: Vec<String>,
    pub seconds: f64,
    /// The caller stopped the search ([`design_until`]); only present when true.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub interrupted: bool,
    #[serde(skip)]
    pub warnings: Vec<String>,
    /// The request's Q_desired and module limit, for the conclusion.
    #[serde(skip)]
    pub q_desired: f64,
    #[serde(skip)]
    pub max_modules: usize,
}

fn options(req: &DesignRequest) -> Result<DesignOptions> {
    if req.objects.is_empty() {
        return Err(Error::bad_input("design needs at least one object"));
    }
    positive("q_desired", req.q_desired)?;
    let numbers_ok = req.mu.is_finite() && req.mu >= 0.0;
    if !numbers_ok {
        return Err(Error::bad_input("mu must be >= 0"));
    }
    let zero_sa = matches!(req.planner, DesignPlannerSpec::Sa { restarts, steps } if restarts == 0 || steps == 0);
    if req.poses == 0 || req.max_modules == 0 || req.max_modules_per_finger == Some(0) || zero_sa {
        return Err(Error::bad_input(
            "poses, max modules, modules per finger, SA restarts and SA steps must be at least 1",
        ));
    }
    if req.axis_rays && req.planner != DesignPlannerSpec::Sampled {
        return Err(Error::bad_input(
            "axis rays are approaches of the sampled planner; the SA planner has none",
        ));
    }
    if let Some(t) = req.twists.iter().find(|t| !t.is_finite()) {
        return Err(Error::bad_input(format!(
            "twists: {t} is not an angle in degrees"
        )));
    }
    let module = match &req.module {
        None => ModuleSpec::Y1,
        Some(p) => read_module(p)?,
    };
    let mut bases = Vec::new();
    for b in &req.bases {
        let b = match b {
            BaseName::Linear => BaseType::Linear,
            BaseName::Circular => BaseType::Circular,
            BaseName::Opposable => BaseType::Opposable,
            BaseName::Thumb => BaseType::Thumb,
        };
        if !bases.contains(&b) {
            bases.push(b);
        }
    }
    Ok(DesignOptions {
        module,
        q_desired: req.q_desired,
        max_modules_per_finger: req.max_modules_per_finger,
        poses: req.poses,
        axis_rays: req.axis_rays,
        max_modules: req.max_modules,
        mu: req.mu,
        seed: req.seed,
        planner: match req.planner {
            DesignPlannerSpec::Sampled => DesignPlanner::Sampled,
            DesignPlannerSpec::Sa { restarts, steps } => {
                DesignPlanner::Annealing { restarts, steps }
            }
        },
        bases,
        twists: req.twists.iter().map(|t| t.to_radians()).collect(),
        ..DesignOptions::default()
    })
}

/// Runs the design search on the current rayon pool; `progress` sees each configuration.
pub fn design(
    req: &DesignRequest,
    progress: &(dyn Fn(DesignProgress) + Sync),
) -> Result<DesignReport> {
    design_until(req, progress, &|| false)
}

/// As [`design`], asking `stop` before each batch of configurations; a stopped search
/// reports what it evaluated, `interrupted`, and writes nothing.
pub fn design_until(
    req: &DesignRequest,
    progress: &(dyn Fn(DesignProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<DesignReport> {
    options(req)?;
    let objects = (req.objects.iter())
        .map(|path| prepare_object(path, req.scale, &path.display().to_string()))
        .collect::<Result<Vec<_>>>()?;
    design_objects(req, &objects, progress, stop)
}

/// As [`design_until`] on `objects` prepared by the caller (meshes at `req.scale`), one
/// per `req.objects`, whose paths name them in the grasp files written and the report.
pub fn design_objects(
    req: &DesignRequest,
    objects: &[PlanObject],
    progress: &(dyn Fn(DesignProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<DesignReport> {
    let options = options(req)?;
    if objects.len() != req.objects.len() {
        return Err(Error::bad_input(format!(
            "{} objects prepared for {} named",
            objects.len(),
            req.objects.len()
        )));
    }
    let warnings: Vec<String> = (objects.iter().zip(&req.objects))
        .flat_map(|(o, p)| {
            o.warnings
                .iter()
                .map(move |w| format!("{}: {w}", p.display()))
        })
        .collect();
    let start = std::time::Instant::now();
    let r = graspkit_design::design_until(objects, &options, progress, stop);
    let seconds = start.elapsed().as_secs_f64();
    let mut written = Vec::new();
    if let (Some(dir), Some(f)) = (&req.out, &r.found) {
        let g = gripper_of(&f.configuration, &options.module)?;
        written.push(write_gripper(&g, dir)?.urdf);
        for (k, (o, grasp)) in objects.iter().zip(&f.grasps).enumerate() {
            let Some(grasp) = grasp else { continue };
            let frame = o.frame(options.mu, options.edges);
            let mut grasp = grasp.clone();
            grasp.compute_volume(&frame);
            let file = graspkit_planner::records::grasp_file(
                o,
                &req.objects[k].display().to_string(),
                req.scale,
                &g,
                &frame,
                std::slice::from_ref(&grasp),
            );
            let path = dir.join(format!("grasps-{}.yaml", object_name(&req.objects[k])));
            write_file(&path, file.to_text(Syntax::Yaml).as_bytes())?;
            written.push(path);
        }
    }
    Ok(DesignReport {
        found: r.found.as_ref().map(TrialRow::of),
        best: r.best().map(TrialRow::of),
        modules_per_finger: ModuleBounds {
            min: r.modules_per_finger_min,
            max: r.modules_per_finger_max,
            used: r.modules_per_finger,
        },
        module: ModuleUsed {
            name: if req.module.is_some() { "file" } else { "Y1" },
            length: options.module.length,
            width: options.module.width,
            mass: options.module.mass,
            torque_limit: options.module.torque_limit,
            assumed: req.module.is_none(),
        },
        planner: options.planner.as_str(),
        paper_table: match req.objects.as_slice() {
            [one]
                if req.scale == 1.0
                    && crate::mesh::builtin_object(one) == Some(Household::Ketchup) =>
            {
                Some(&TABLE_I[..])
            }
            _ => None,
        },
        trials: r.trials.iter().map(TrialRow::of).collect(),
        written: written.iter().map(|p| p.display().to_string()).collect(),
        seconds,
        interrupted: r.interrupted,
        warnings,
        q_desired: req.q_desired,
        max_modules: req.max_modules,
    })
}
