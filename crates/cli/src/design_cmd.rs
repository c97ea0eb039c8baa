//! `graspkit design`: the modular gripper design search.

use crate::error::{CliResult, emit, print_json, warn_all};
use crate::progress::bar;
use crate::values::{
    at_least_one, at_least_one_u64, named, non_negative, number, positive, threads,
};
use clap::{Args, ValueEnum};
use graspkit::design::{BaseName, DesignPlannerSpec, DesignRequest, design};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum PlannerKind {
    /// The paper's: --poses seeded approach-and-close grasps per configuration.
    Sampled,
    /// Simulated annealing over eigengrasps and wrist pose (--sa-restarts × --sa-steps).
    Sa,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.04 -o ball.stl
  graspkit design --object ball.stl
  graspkit design --object ball.stl --object box.stl --q-desired 0.12 --out gripper/
  graspkit design --object ball.stl --planner sa --twists 0,90 --bases circular,opposable
  graspkit design --object ketchup --max-modules-per-finger 3

The paper's objects are built in by name: ketchup (its Table I; the paper's own table is
printed below ours), phone, book, flask, cup, glass, aircraft (Table II); `mesh make NAME`
writes one as a file.

Modules are the Y1 (80 mm, 50 × 50 mm, 1.5 N·m servo, 60 g) unless --module names a YAML
file. The search adds modules one at a time and tries every finger partition and base
layout (and each module's assembly orientation, --twists), in the paper's order; the
first configuration whose best grasp reaches --q-desired on every object wins. The table
on stdout lists every configuration tried: iteration (total modules m), step, fingers,
base, assembly (fF:… the turned modules' orientations), Q (epsilon, the worst object's)
and time. The result is the same with any
--threads for the same --seed. No design found is not an error (exit 0).")]
pub struct DesignArgs {
    /// Target object meshes, or built-in objects by name (the gripper must grasp each).
    #[arg(long, required = true)]
    pub object: Vec<PathBuf>,
    /// Q_desired: the Ferrari–Canny epsilon a grasp must reach.
    #[arg(long, default_value_t = 0.1, value_parser = positive)]
    pub q_desired: f64,
    /// Modules per finger M (default: M_min = ceil(R / l), within the torque bound).
    #[arg(long, value_parser = at_least_one)]
    pub max_modules_per_finger: Option<usize>,
    /// Wrist poses and pre-shapes per configuration and object (sampled planner).
    #[arg(long, default_value_t = 50, value_parser = at_least_one)]
    pub poses: usize,
    /// Also approach along the object's principal axes (72 poses more, the same for every
    /// seed; sampled planner).
    #[arg(long)]
    pub axis_rays: bool,
    /// Give up beyond this many modules in all.
    #[arg(long, default_value_t = 12, value_parser = at_least_one)]
    pub max_modules: usize,
    /// The planner run on each configuration.
    #[arg(long, value_enum, default_value = "sampled")]
    pub planner: PlannerKind,
    /// SA runs per configuration and object (--planner sa).
    #[arg(long, default_value_t = 4, value_parser = at_least_one_u64)]
    pub sa_restarts: u64,
    /// Steps per SA run (--planner sa).
    #[arg(long, default_value_t = 1500, value_parser = at_least_one_u64)]
    pub sa_steps: u64,
    /// Base layouts to try, comma-separated (thumb: one finger facing the rest, the paper's one-opposable-finger base).
    #[arg(
        long,
        value_parser = named(&BaseName::ALL),
        value_delimiter = ',',
        default_value = "linear,circular,opposable,thumb"
    )]
    pub bases: Vec<BaseName>,
    /// Orientations a module may be mounted at, degrees, comma-separated: every module
    /// after a finger's first is tried at each, about the finger's axis relative to the
    /// first (0: parallel; 90: a yaw joint on a pitch finger), fewest turned first.
    #[arg(long, value_delimiter = ',', default_value = "0", value_parser = number)]
    pub twists: Vec<f64>,
    #[arg(long, default_value_t = 0.5, value_parser = non_negative)]
    pub mu: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores); the result does not depend on it.
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// The module (YAML: length, width, torque_limit, mass, range; SI units); default Y1.
    #[arg(long, value_name = "module.yaml")]
    pub module: Option<PathBuf>,
    /// Multiply every object's coordinates by S first.
    #[arg(long, default_value_t = 1.0, value_parser = positive)]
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

impl DesignArgs {
    fn request(&self) -> DesignRequest {
        DesignRequest {
            scale: self.scale,
            q_desired: self.q_desired,
            max_modules_per_finger: self.max_modules_per_finger,
            poses: self.poses,
            axis_rays: self.axis_rays,
            max_modules: self.max_modules,
            planner: match self.planner {
                PlannerKind::Sampled => DesignPlannerSpec::Sampled,
                PlannerKind::Sa => DesignPlannerSpec::Sa {
                    restarts: self.sa_restarts,
                    steps: self.sa_steps,
                },
            },
            bases: self.bases.clone(),
            twists: self.twists.clone(),
            mu: self.mu,
            seed: self.seed,
            module: self.module.clone(),
            out: self.out.clone(),
            ..DesignRequest::new(self.object.clone())
        }
    }
}

pub fn run(a: DesignArgs) -> CliResult {
    let bar = bar(None, a.quiet, "{spinner} [{elapsed_precise}] {msg}");
    let r = design(&a.request(), &|p| {
        bar.set_message(format!(
            "iteration {} (m = {} modules), {} configurations evaluated, best Q {:.4}",
            p.modules, p.modules, p.evaluated, p.best
        ));
        bar.tick();
    });
    bar.finish_and_clear();
    let r = r?;
    warn_all(&r.warnings);
    for p in &r.written {
        eprintln!("wrote {p}");
    }
    if a.json {
        return print_json(&r);
    }
    emit(&r.table())?;
    eprintln!("{}", r.conclusion());
    Ok(())
}
