//! `graspkit plan`: grasp synthesis into a grasp file (and a database).

use crate::error::{CliResult, emit, print_json, usage, warn_all};
use crate::progress::bar;
use crate::values::{
    at_least_one, at_least_one_u64, half_turn_degrees, non_negative, positive, threads,
};
use clap::{Args, ValueEnum};
use graspkit::plan::{PlanOutcome, PlanRequest, ValidateOptions, plan};
use graspkit::{GripperRef, PlannerName, Progress, Syntax};
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PlannerKind {
    /// Simulated annealing over eigengrasps and wrist pose (GraspIt!-style).
    Sa,
    /// Surface-normal-constrained search (Velvet Fingers, Algorithm 1).
    Normal,
    /// Antipodal point pairs (parallel jaws only).
    Antipodal,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatKind {
    Yaml,
    Json,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make bottle -o bottle.stl
  graspkit plan --object bottle.stl --gripper robotiq-2f85 --out bottle_grasps.yaml
  graspkit plan --object ball.stl --gripper barrett --planner sa --restarts 64 --seed 3 --out g.json
  graspkit plan --object box.stl --gripper velvet --contacts envelope --out wrap.yaml

The default planner is the one the gripper's metadata names (normal for velvet), else
antipodal for parallel jaws and sa otherwise. With the same seed and budget the output is
byte-identical whatever --threads is, unless --time-limit stops the run early. When no
grasp is found the file holds an empty list, the reason goes to stderr, and the exit code
is still 0.")]
pub struct PlanArgs {
    /// Object mesh (STL, OBJ or PLY), metres (see --scale).
    #[arg(long)]
    pub object: PathBuf,
    /// Built-in gripper name or a URDF file (with a sidecar, see --sidecar).
    #[arg(long)]
    pub gripper: String,
    /// Sidecar YAML for a URDF gripper (default: the URDF's path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    #[arg(long, value_enum)]
    pub planner: Option<PlannerKind>,
    /// How many distinct grasps to write; planning stops once it has them.
    #[arg(long, default_value_t = 300, value_parser = at_least_one)]
    pub grasps: usize,
    /// Restarts (SA runs, batches of antipodal samples, surface vertices for normal).
    #[arg(long)]
    pub restarts: Option<u64>,
    /// SA steps per restart (default 4000; GraspIt! uses 70000).
    #[arg(long, value_parser = at_least_one_u64)]
    pub steps: Option<u64>,
    /// Stop after this many seconds of wall time (makes the output machine-dependent).
    #[arg(long, value_name = "SECS", value_parser = positive)]
    pub time_limit: Option<f64>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// Friction coefficient of the quality metric.
    #[arg(long, default_value_t = 0.5, value_parser = non_negative)]
    pub mu: f64,
    /// Friction cone edges.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u16).range(3..=256))]
    pub edges: u16,
    /// Virtual contact set for the energy: a set name (pinch, envelope, ...) or mixed.
    #[arg(long)]
    pub contacts: Option<String>,
    /// Multiply the object's coordinates by S first (0.001 for millimetres).
    #[arg(long, default_value_t = 1.0, value_parser = positive)]
    pub scale: f64,
    /// Grasp file to write (default: print to stdout).
    #[arg(long, short = 'o')]
    pub out: Option<PathBuf>,
    /// Also import the grasps into this database (one transaction).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// Syntax of the grasp file (default: from --out's extension, else yaml).
    #[arg(long, value_enum)]
    pub format: Option<FormatKind>,
    /// Print the run's summary as JSON on stdout (needs --out).
    #[arg(long)]
    pub json: bool,
    /// Relevance filter: grasp frames closer than this (metres) may be the same grasp.
    #[arg(long, default_value_t = 0.01, value_name = "METRES", value_parser = non_negative)]
    pub merge_distance: f64,
    /// Relevance filter: ... and with every pair of corresponding axes within this angle.
    #[arg(long, default_value_t = 20.0, value_name = "DEGREES", value_parser = half_turn_degrees)]
    pub merge_angle: f64,
    /// Also write closed grasps without force closure (after those with it, by energy):
    /// for underactuated hands, whose hard-contact epsilon mispredicts.
    #[arg(long)]
    pub keep_all: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Write only grasps that pass the physics lift test (`graspkit simulate lift`: close,
    /// lift 10 cm, shake, hold): twice --grasps are planned and tested, the best --grasps
    /// survivors written; the failures are counted by reason on stderr.
    #[arg(long)]
    pub validate: bool,
    /// Lift test: squeeze per jaw of a parallel-jaw gripper, newtons.
    #[arg(long, default_value_t = 40.0, value_parser = positive)]
    pub validate_force: f64,
    /// Lift test: friction coefficient.
    #[arg(long, default_value_t = 0.8, value_parser = non_negative)]
    pub validate_mu: f64,
    /// Lift test: object mass, kg (default: its volume at 1000 kg/m³).
    #[arg(long, value_parser = positive)]
    pub mass: Option<f64>,
}

impl PlanArgs {
    fn request(&self) -> PlanRequest {
        PlanRequest {
            scale: self.scale,
            planner: self.planner.map(|p| match p {
                PlannerKind::Sa => PlannerName::Sa,
                PlannerKind::Normal => PlannerName::Normal,
                PlannerKind::Antipodal => PlannerName::Antipodal,
            }),
            grasps: self.grasps,
            restarts: self.restarts,
            steps: self.steps,
            time_limit: self.time_limit,
            seed: self.seed,
            mu: self.mu,
            edges: usize::from(self.edges),
            contacts: self.contacts.clone(),
            merge_distance: self.merge_distance,
            merge_angle: self.merge_angle,
            keep_all: self.keep_all,
            validate: self.validate.then_some(ValidateOptions {
                force: self.validate_force,
                mu: self.validate_mu,
                mass: self.mass,
            }),
            ..PlanRequest::new(
                &self.object,
                GripperRef {
                    name: self.gripper.clone(),
                    sidecar: self.sidecar.clone(),
                },
            )
        }
    }
}

pub fn run(a: PlanArgs) -> CliResult {
    if a.json && a.out.is_none() {
        return Err(usage(
            "--json prints the summary and needs --out for the grasps",
        ));
    }
    let syntax = match (a.format, &a.out) {
        (Some(FormatKind::Json), _) => Syntax::Json,
        (Some(FormatKind::Yaml), _) => Syntax::Yaml,
        (None, Some(p)) => Syntax::from_path(p).unwrap_or(Syntax::Yaml),
        (None, None) => Syntax::Yaml,
    };
    let bar = bar(
        None,
        a.quiet,
        "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} restarts  {msg}  ETA {eta}",
    );
    let on_progress = |p: &Progress| {
        bar.set_length(p.restarts_total);
        bar.set_position(p.restarts_done);
        bar.set_message(format!(
            "{} candidates, {} force closure, {} distinct, best ε {:.4}",
            p.candidates, p.force_closure, p.relevant, p.best_epsilon
        ));
    };
    let outcome = plan(&a.request(), &on_progress);
    bar.finish_and_clear();
    let outcome = outcome?;
    warn_all(&outcome.warnings);
    if let Some(v) = &outcome.validation {
        eprintln!("{v}");
    }
    match (&a.out, &a.db) {
        (Some(path), _) => {
            graspkit::error::write_file(path, outcome.file.to_text(syntax).as_bytes())?
        }
        (None, None) => emit(&outcome.file.to_text(syntax))?,
        (None, Some(_)) => {}
    }
    if let Some(db) = &a.db {
        let source = format!("graspkit plan ({})", outcome.summary.planner);
        let r = graspkit::db::import_grasps(
            db,
            &outcome.file,
            &source,
            &outcome.object_properties(),
            false,
        )?;
        eprintln!("imported {} grasps into {}", r.imported, db.display());
    }
    closing_line(&a, &outcome);
    if a.json {
        print_json(&outcome.summary)?;
    }
    Ok(())
}

fn closing_line(a: &PlanArgs, o: &PlanOutcome) {
    let to = a.out.as_ref().or(a.db.as_ref());
    let to = to.map(|p| format!(" to {}", p.display()));
    eprintln!("{}{}", o.summary, to.unwrap_or_default());
    if let Some(why) = &o.no_grasp {
        eprintln!("no grasp found: {why}");
    }
}
