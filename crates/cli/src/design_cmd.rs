//! `graspkit design`: the modular gripper design search.

use crate::error::{CliResult, input, print_json};
use clap::Args;
use graspkit_design::{DesignOptions, design};
use graspkit_gripper::modular::{ModularDescription, ModuleSpec, modular};
use graspkit_planner::PlanObject;
use serde_json::json;
use std::path::PathBuf;

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.04 -o ball.stl
  graspkit design --object ball.stl
  graspkit design --object ball.stl --object box.stl --q-desired 0.12 --export gripper/

Modules are the Y1 (80 mm, 50 × 50 mm, 1.5 N·m servo, 60 g). The search adds modules one
at a time and tries every finger partition and base layout (linear, circular, opposable);
the first configuration whose best of --poses approach-and-close grasps reaches
--q-desired on every object wins. No design found is not an error (exit 0).")]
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
    /// Wrist poses and pre-shapes per configuration and object.
    #[arg(long, default_value_t = 50)]
    pub poses: usize,
    /// Give up beyond this many modules in all.
    #[arg(long, default_value_t = 12)]
    pub max_modules: usize,
    #[arg(long, default_value_t = 0.5)]
    pub mu: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The module (YAML: length, width, torque_limit, mass, range; SI units); default Y1.
    #[arg(long, value_name = "module.yaml")]
    pub module: Option<PathBuf>,
    /// Multiply every object's coordinates by S first.
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Write the found gripper as URDF + sidecar into this folder.
    #[arg(long)]
    pub export: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: DesignArgs) -> CliResult {
    if !(a.q_desired.is_finite() && a.q_desired > 0.0) {
        return Err(input("--q-desired must be a positive number"));
    }
    let numbers_ok = a.mu.is_finite() && a.mu >= 0.0 && a.scale.is_finite() && a.scale > 0.0;
    if !numbers_ok {
        return Err(input("--mu must be >= 0 and --scale > 0"));
    }
    if a.poses == 0 || a.max_modules == 0 || a.max_modules_per_finger == Some(0) {
        return Err(input(
            "--poses, --max-modules and --max-modules-per-finger must be at least 1",
        ));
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
    let options = DesignOptions {
        module,
        q_desired: a.q_desired,
        max_modules_per_finger: a.max_modules_per_finger,
        poses: a.poses,
        max_modules: a.max_modules,
        mu: a.mu,
        seed: a.seed,
        ..DesignOptions::default()
    };
    let start = std::time::Instant::now();
    let r = design(&objects, &options);
    let secs = start.elapsed().as_secs_f64();
    if let (Some(dir), Some(f)) = (&a.export, &r.found) {
        let g = modular(&ModularDescription {
            base: f.configuration.base,
            fingers: f.configuration.fingers.clone(),
            module: options.module,
        })
        .map_err(input)?;
        let urdf = graspkit_gripper::export::export_gripper(&g, dir).map_err(input)?;
        eprintln!("wrote {}", urdf.display());
    }
    if a.json {
        return print_json(&json!({
            "found": r.found.as_ref().map(|f| json!({"base": f.configuration.base.as_str(), "fingers": f.configuration.fingers, "epsilon": f.epsilon})),
            "best": r.best().map(|f| json!({"base": f.configuration.base.as_str(), "fingers": f.configuration.fingers, "epsilon": f.epsilon})),
            "modules_per_finger": {"min": r.modules_per_finger_min, "max": r.modules_per_finger_max, "used": r.modules_per_finger},
            "trials": r.trials.iter().map(|t| json!({"base": t.configuration.base.as_str(), "fingers": t.configuration.fingers, "epsilon": t.epsilon})).collect::<Vec<_>>(),
            "seconds": secs,
        }));
    }
    for t in &r.trials {
        println!(
            "{:<10} {:<20} epsilon {:.4}",
            t.configuration.base.as_str(),
            format!("{:?}", t.configuration.fingers),
            t.epsilon
        );
    }
    match &r.found {
        Some(f) => eprintln!(
            "design: {} base, fingers of {:?} modules ({} modules), epsilon {:.4} >= {}; {} configurations in {:.2} s (M_min {}, M_max {}, M {})",
            f.configuration.base.as_str(),
            f.configuration.fingers,
            f.configuration.fingers.iter().sum::<usize>(),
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
