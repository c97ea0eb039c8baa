//! `graspkit design`: the modular gripper design search.

use crate::error::{CliResult, input, print_json};
use clap::{Args, ValueEnum};
use graspkit_design::{DesignOptions, DesignPlanner, Trial, design_with_progress, gripper_of};
use graspkit_grasp_file::Syntax;
use graspkit_gripper::modular::{BaseType, ModuleSpec};
use graspkit_planner::PlanObject;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::json;
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum PlannerKind {
    /// The paper's: --poses seeded approach-and-close grasps per configuration.
    Sampled,
    /// Simulated annealing over eigengrasps and wrist pose (--sa-restarts × --sa-steps).
    Sa,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum BaseArg {
    Linear,
    Circular,
    Opposable,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.04 -o ball.stl
  graspkit design --object ball.stl
  graspkit design --object ball.stl --object box.stl --q-desired 0.12 --out gripper/
  graspkit design --object ball.stl --planner sa --twists 0,90 --bases circular,opposable

Modules are the Y1 (80 mm, 50 × 50 mm, 1.5 N·m servo, 60 g) unless --module names a YAML
file. The search adds modules one at a time and tries every finger partition and base
layout (and assembly orientation, --twists), in the paper's order; the first
configuration whose best grasp reaches --q-desired on every object wins. The table on
stdout lists every configuration tried: iteration (total modules m), step, fingers, base,
twist, Q (epsilon, the worst object's) and time. The result is the same with any
--threads for the same --seed. No design found is not an error (exit 0).")]
pub struct DesignArgs {
    /// Target object meshes (the gripper must grasp each).
    #[arg(long, required = true)]
    pub object: Vec<PathBuf>,
    /// Q_desired: the Ferrari–Canny epsilon a grasp must reach.
    #[arg(long, default_value_t = 0.1)]
    pub q_desired: f64,
    /// Modules per finger M (default: M_min = ceil(R / l), within the torque bound).
    #[arg(long)]
    pub max_modules_per_finger: Option<usize>,
    /// Wrist poses and pre-shapes per configuration and object (sampled planner).
    #[arg(long, default_value_t = 50)]
    pub poses: usize,
    /// Give up beyond this many modules in all.
    #[arg(long, default_value_t = 12)]
    pub max_modules: usize,
    /// The planner run on each configuration.
    #[arg(long, value_enum, default_value = "sampled")]
    pub planner: PlannerKind,
    /// SA runs per configuration and object (--planner sa).
    #[arg(long, default_value_t = 4)]
    pub sa_restarts: u64,
    /// Steps per SA run (--planner sa).
    #[arg(long, default_value_t = 1500)]
    pub sa_steps: u64,
    /// Base layouts to try, comma-separated.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "linear,circular,opposable"
    )]
    pub bases: Vec<BaseArg>,
    /// Assembly orientations to try, degrees, comma-separated: every second module of a
    /// finger turned by this much about the finger's axis (0: all parallel; 90: alternating
    /// pitch and yaw joints).
    #[arg(long, value_delimiter = ',', default_value = "0")]
    pub twists: Vec<f64>,
    #[arg(long, default_value_t = 0.5)]
    pub mu: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores); the result does not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// The module (YAML: length, width, torque_limit, mass, range; SI units); default Y1.
    #[arg(long, value_name = "module.yaml")]
    pub module: Option<PathBuf>,
    /// Multiply every object's coordinates by S first.
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Write the found gripper (URDF + sidecar) and its best grasp of each object (grasp
    /// files, grasps-<object>.yaml) into this folder.
    #[arg(long, visible_alias = "export", value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the result as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// No progress display.
    #[arg(long, short)]
    pub quiet: bool,
}

fn trial_json(t: &Trial) -> serde_json::Value {
    json!({
        "iteration": t.iteration,
        "step": t.step,
        "modules": t.configuration.modules(),
        "fingers": t.configuration.fingers,
        "base": t.configuration.base.as_str(),
        "twist": t.configuration.twist,
        "epsilon": t.epsilon,
        "seconds": t.seconds,
    })
}

pub fn run(a: DesignArgs) -> CliResult {
    if !(a.q_desired.is_finite() && a.q_desired > 0.0) {
        return Err(input("--q-desired must be a positive number"));
    }
    let numbers_ok = a.mu.is_finite() && a.mu >= 0.0 && a.scale.is_finite() && a.scale > 0.0;
    if !numbers_ok {
        return Err(input("--mu must be >= 0 and --scale > 0"));
    }
    if a.poses == 0
        || a.max_modules == 0
        || a.max_modules_per_finger == Some(0)
        || a.threads == Some(0)
        || a.sa_restarts == 0
        || a.sa_steps == 0
    {
        return Err(input(
            "--poses, --max-modules, --max-modules-per-finger, --threads, --sa-restarts and --sa-steps must be at least 1",
        ));
    }
    if let Some(t) = a.twists.iter().find(|t| !t.is_finite()) {
        return Err(input(format!("--twists: {t} is not an angle in degrees")));
    }
    let mut objects = Vec::new();
    for path in &a.object {
        let mut mesh = graspkit_geometry::load_mesh(path)?;
        if a.scale != 1.0 {
            mesh = mesh.scaled(a.scale);
        }
        let name = path.display().to_string();
        let o = PlanObject::new(&name, mesh);
        for w in &o.warnings {
            eprintln!("warning: {name}: {w}");
        }
        objects.push(o);
    }
    let module = match &a.module {
        None => ModuleSpec::Y1,
        Some(p) => read_module(p)?,
    };
    let mut bases = Vec::new();
    for b in &a.bases {
        let b = match b {
            BaseArg::Linear => BaseType::Linear,
            BaseArg::Circular => BaseType::Circular,
            BaseArg::Opposable => BaseType::Opposable,
        };
        if !bases.contains(&b) {
            bases.push(b);
        }
    }
    let options = DesignOptions {
        module,
        q_desired: a.q_desired,
        max_modules_per_finger: a.max_modules_per_finger,
        poses: a.poses,
        max_modules: a.max_modules,
        mu: a.mu,
        seed: a.seed,
        planner: match a.planner {
            PlannerKind::Sampled => DesignPlanner::Sampled,
            PlannerKind::Sa => DesignPlanner::Annealing {
                restarts: a.sa_restarts,
                steps: a.sa_steps,
            },
        },
        bases,
        twists: a.twists.iter().map(|t| t.to_radians()).collect(),
        threads: a.threads,
        ..DesignOptions::default()
    };
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr())
    };
    bar.set_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    let start = std::time::Instant::now();
    let run = || {
        design_with_progress(&objects, &options, &|p| {
            bar.set_message(format!(
                "iteration {} (m = {} modules), {} configurations evaluated, best Q {:.4}",
                p.modules, p.modules, p.evaluated, p.best
            ));
            bar.tick();
        })
    };
    let r = run();
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    let mut written = Vec::new();
    if let (Some(dir), Some(f)) = (&a.out, &r.found) {
        let g = gripper_of(&f.configuration, &options.module).map_err(input)?;
        let urdf = graspkit_gripper::export::export_gripper(&g, dir).map_err(input)?;
        written.push(urdf);
        for (k, (o, grasp)) in objects.iter().zip(&f.grasps).enumerate() {
            let Some(grasp) = grasp else { continue };
            let frame = o.frame(options.mu, options.edges);
            let mut grasp = grasp.clone();
            grasp.compute_volume(&frame);
            let file = graspkit_planner::records::grasp_file(
                o,
                &a.object[k].display().to_string(),
                a.scale,
                &g,
                &frame,
                std::slice::from_ref(&grasp),
            );
            let stem = a.object[k]
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| format!("object{k}"));
            let path = dir.join(format!("grasps-{stem}.yaml"));
            file.write(&path, Syntax::Yaml)
                .map_err(|e| input(format!("{}: {e}", path.display())))?;
            written.push(path);
        }
    }
    for p in &written {
        eprintln!("wrote {}", p.display());
    }
    if a.json {
        return print_json(&json!({
            "found": r.found.as_ref().map(trial_json),
            "best": r.best().map(trial_json),
            "modules_per_finger": {"min": r.modules_per_finger_min, "max": r.modules_per_finger_max, "used": r.modules_per_finger},
            "planner": options.planner.as_str(),
            "trials": r.trials.iter().map(trial_json).collect::<Vec<_>>(),
            "written": written.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "seconds": secs,
        }));
    }
    println!(
        "{:>9} {:>4} {:>3}  {:<20} {:<10} {:>5}  {:>7} {:>8}",
        "iteration", "step", "m", "fingers {x_j}", "base", "twist", "Q", "time s"
    );
    for t in &r.trials {
        println!(
            "{:>9} {:>4} {:>3}  {:<20} {:<10} {:>5.0}  {:>7.4} {:>8.3}",
            t.iteration,
            t.step,
            t.configuration.modules(),
            format!("{:?}", t.configuration.fingers),
            t.configuration.base.as_str(),
            t.configuration.twist.to_degrees(),
            t.epsilon,
            t.seconds
        );
    }
    match &r.found {
        Some(f) => eprintln!(
            "design: {} base, fingers of {:?} modules ({} modules, twist {:.0}°), epsilon {:.4} >= {}; {} configurations in {:.2} s (M_min {}, M_max {}, M {})",
            f.configuration.base.as_str(),
            f.configuration.fingers,
            f.configuration.modules(),
            f.configuration.twist.to_degrees(),
            f.epsilon,
            a.q_desired,
            r.trials.len(),
            secs,
            r.modules_per_finger_min,
            r.modules_per_finger_max,
            r.modules_per_finger
        ),
        None => {
            let best = r
                .best()
                .map(|b| {
                    format!(
                        "; the best was {} base with fingers of {:?} modules at epsilon {:.4}",
                        b.configuration.base.as_str(),
                        b.configuration.fingers,
                        b.epsilon
                    )
                })
                .unwrap_or_default();
            eprintln!(
                "no design reached epsilon {} within {} modules ({} configurations in {:.2} s){best}",
                a.q_desired,
                a.max_modules,
                r.trials.len(),
                secs
            )
        }
    }
    Ok(())
}

/// A module description file.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ModuleFile {
    /// Metres.
    length: f64,
    /// Metres (square cross-section).
    width: f64,
    /// Servo stall torque, N·m.
    torque_limit: f64,
    /// Kilograms.
    mass: f64,
    /// Joint range either side of straight, radians.
    range: f64,
}

fn read_module(path: &std::path::Path) -> CliResult<ModuleSpec> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| input(format!("{name}: {e}")))?;
    let m: ModuleFile = serde_saphyr::from_str(&text).map_err(|e| input(format!("{name}: {e}")))?;
    for (field, v) in [
        ("length", m.length),
        ("width", m.width),
        ("torque_limit", m.torque_limit),
        ("mass", m.mass),
        ("range", m.range),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(input(format!(
                "{name}: {field} must be a positive number, got {v}"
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
