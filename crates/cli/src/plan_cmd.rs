//! `graspkit plan`: grasp synthesis into a grasp file (and a database).

use crate::error::{CliResult, emit, print_json, usage, warn_all};
use crate::progress::bar;
use crate::values::{
    at_least_one, at_least_one_u64, half_turn_degrees, named, non_negative, positive, threads,
};
use clap::Args;
use graspkit::plan::{OutputSpec, PlanOutcome, PlanRequest, ValidateOptions, plan};
use graspkit::{PlannerName, Progress, Rank, Syntax};
use std::path::PathBuf;

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make bottle -o bottle.stl
  graspkit plan --object bottle.stl --gripper robotiq-2f85 --out bottle_grasps.yaml
  graspkit plan --object ball.stl --gripper barrett --planner sa --restarts 64 --seed 3 --out g.json
  graspkit plan --object box.stl --gripper velvet --contacts envelope --out wrap.yaml
  graspkit plan --config examples/plan.yaml --grasps 50 --set planner.annealing.t0=1e5
  graspkit plan --config examples/plan.yaml --print-config > effective.yaml

A launch file (--config, YAML; docs/plan-config.md) holds every setting below and the
planners' parameters (SA schedule, normal-constrained bounds, antipodal sampling); --set
KEY=VALUE changes any of them by its dotted key, and flags override both. --print-config
writes the effective configuration (every default made explicit) and exits: fed back with
--config it repeats the run exactly.

The default planner is the one the gripper's metadata names (normal for velvet), else
antipodal for parallel jaws and sa otherwise. A run stops when it has --grasps distinct
grasps, at --time-limit, at the restart cap, or when 128 restarts in a row add no distinct
grasp (the object's grasp set is exhausted); the closing line says which. With the same
seed and budget the output is byte-identical whatever --threads is, unless --time-limit
stops the run early. When no grasp is found the file holds an empty list, the reason goes
to stderr, and the exit code is still 0.")]
pub struct PlanArgs {
    /// Launch file (YAML) with the run's settings; flags override it.
    #[arg(long, value_name = "plan.yaml")]
    pub config: Option<PathBuf>,
    /// Set one setting by its dotted key, e.g. planner.annealing.t0=1e5 (after --config,
    /// before the other flags); repeatable.
    #[arg(long, value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Print the effective configuration as YAML and exit without planning.
    #[arg(long)]
    pub print_config: bool,
    /// Object mesh (STL, OBJ or PLY), metres (see --scale).
    #[arg(long)]
    pub object: Option<PathBuf>,
    /// Built-in gripper name or a URDF file (with a sidecar, see --sidecar).
    #[arg(long)]
    pub gripper: Option<String>,
    /// Sidecar YAML for a URDF gripper (default: the URDF's path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    /// sa: simulated annealing over eigengrasps and wrist pose (GraspIt!-style); normal:
    /// surface-normal-constrained search (Velvet Fingers, Algorithm 1); antipodal: point
    /// pairs (parallel jaws only).
    #[arg(long, value_parser = named(&PlannerName::ALL))]
    pub planner: Option<PlannerName>,
    /// How many distinct grasps to write; planning stops once it has them [default: 300].
    #[arg(long, value_parser = at_least_one)]
    pub grasps: Option<usize>,
    /// Most restarts (SA runs, batches of antipodal samples, surface vertices for normal)
    /// [default: 6400 sa, 25600 normal, 12800 antipodal].
    #[arg(long, value_parser = at_least_one_u64)]
    pub restarts: Option<u64>,
    /// SA steps per restart [default: 4000; GraspIt! uses 70000].
    #[arg(long, value_parser = at_least_one_u64)]
    pub steps: Option<u64>,
    /// Stop planning after this many seconds of wall time (makes the output
    /// machine-dependent); with --validate the grasps planned by then are still tested.
    #[arg(long, value_name = "SECS", value_parser = positive)]
    pub time_limit: Option<f64>,
    /// [default: 1]
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// Friction coefficient of the quality metric [default: 0.5].
    #[arg(long, value_parser = non_negative)]
    pub mu: Option<f64>,
    /// Friction cone edges [default: 8].
    #[arg(long, value_parser = clap::value_parser!(u16).range(3..=256))]
    pub edges: Option<u16>,
    /// Keep only force-closure grasps with Ferrari–Canny epsilon at least this [default: 0].
    #[arg(long, value_name = "EPSILON", value_parser = non_negative)]
    pub min_epsilon: Option<f64>,
    /// How grasps are ranked: epsilon (force-closure grasps, highest ε first) or energy
    /// (every closed grasp, lowest contact energy first, as the Velvet paper) [default:
    /// epsilon].
    #[arg(long, value_parser = named(&Rank::ALL))]
    pub rank: Option<Rank>,
    /// Virtual contact set for the energy: a set name (pinch, envelope, ...) or mixed (one
    /// plan per set, an equal share of --grasps each, merged).
    #[arg(long)]
    pub contacts: Option<String>,
    /// Multiply the object's coordinates by S first (0.001 for millimetres) [default: 1].
    #[arg(long, value_parser = positive)]
    pub scale: Option<f64>,
    /// Grasp file to write (default: print to stdout).
    #[arg(long, short = 'o')]
    pub out: Option<PathBuf>,
    /// Also import the grasps into this database (one transaction).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// Syntax of the grasp file (default: from --out's extension, else yaml).
    #[arg(long, value_parser = named(&Syntax::ALL))]
    pub format: Option<Syntax>,
    /// Print the run's summary as JSON on stdout (needs --out).
    #[arg(long)]
    pub json: bool,
    /// Relevance filter: grasp frames closer than this (metres) may be the same grasp
    /// [default: 0.01].
    #[arg(long, value_name = "METRES", value_parser = non_negative)]
    pub merge_distance: Option<f64>,
    /// Relevance filter: ... and with every pair of corresponding axes within this angle
    /// [default: 20].
    #[arg(long, value_name = "DEGREES", value_parser = half_turn_degrees)]
    pub merge_angle: Option<f64>,
    /// Also write closed grasps without force closure (after those with it, by energy):
    /// for underactuated hands, whose hard-contact epsilon mispredicts.
    #[arg(long)]
    pub keep_all: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Write only grasps that pass the physics lift test (`graspkit simulate lift`: close,
    /// lift 10 cm, shake, hold): twice --grasps are planned and tested, twice as many again
    /// while fewer than --grasps held (up to 16 × --grasps, or until the planner's budget
    /// ends), the best --grasps survivors written; the failures are counted by reason.
    #[arg(long)]
    pub validate: bool,
    /// Lift test: squeeze per jaw of a parallel-jaw gripper, newtons [default: 40]; implies
    /// --validate.
    #[arg(long, value_parser = positive)]
    pub validate_force: Option<f64>,
    /// Lift test: friction coefficient [default: 0.8]; implies --validate.
    #[arg(long, value_parser = non_negative)]
    pub validate_mu: Option<f64>,
    /// Object mass, kg, for the lift test (default: its volume at 1000 kg/m³).
    #[arg(long, value_parser = positive)]
    pub mass: Option<f64>,
}

/// `slot = value` when the flag was given.
fn put<T>(slot: &mut T, value: Option<T>) {
    if let Some(v) = value {
        *slot = v;
    }
}

impl PlanArgs {
    /// The launch file, then the --set assignments, then the flags.
    fn request(&self) -> CliResult<PlanRequest> {
        let mut r = match &self.config {
            Some(path) => PlanRequest::load(path)?,
            None => PlanRequest::default(),
        };
        for s in &self.set {
            let (key, value) = s
                .split_once('=')
                .ok_or_else(|| usage(format!("--set {s}: expected KEY=VALUE")))?;
            r.set(key.trim(), value)?;
        }
        put(&mut r.object.mesh, self.object.clone());
        put(&mut r.object.scale, self.scale);
        put(&mut r.object.mass, self.mass.map(Some));
        put(&mut r.gripper.name, self.gripper.clone());
        put(&mut r.gripper.sidecar, self.sidecar.clone().map(Some));
        put(&mut r.planner.name, self.planner.map(Some));
        put(&mut r.planner.seed, self.seed);
        put(&mut r.planner.contacts, self.contacts.clone().map(Some));
        put(&mut r.planner.annealing.steps, self.steps);
        put(&mut r.quality.mu, self.mu);
        put(&mut r.quality.edges, self.edges.map(usize::from));
        put(&mut r.quality.min_epsilon, self.min_epsilon);
        put(&mut r.quality.rank, self.rank);
        put(&mut r.budget.grasps, self.grasps);
        put(&mut r.budget.max_restarts, self.restarts.map(Some));
        put(&mut r.budget.time_limit, self.time_limit.map(Some));
        r.budget.keep_all |= self.keep_all;
        put(&mut r.relevance.distance, self.merge_distance);
        put(&mut r.relevance.angle_degrees, self.merge_angle);
        let validating =
            self.validate || self.validate_force.is_some() || self.validate_mu.is_some();
        if validating {
            let v = r.validate.get_or_insert_with(ValidateOptions::default);
            put(&mut v.force, self.validate_force);
            put(&mut v.mu, self.validate_mu);
        }
        put(&mut r.output.file, self.out.clone().map(Some));
        put(&mut r.output.db, self.db.clone().map(Some));
        put(&mut r.output.format, self.format.map(Some));
        Ok(r)
    }
}

pub fn run(a: PlanArgs) -> CliResult {
    let req = a.request()?;
    if a.print_config {
        let (effective, _) = req.effective()?;
        return emit(&effective.to_yaml());
    }
    let out = &req.output;
    if a.json && out.file.is_none() {
        return Err(usage(
            "--json prints the summary and needs --out for the grasps",
        ));
    }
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
    let outcome = plan(&req, &on_progress);
    bar.finish_and_clear();
    let outcome = outcome?;
    warn_all(&outcome.warnings);
    if let Some(v) = &outcome.validation {
        eprintln!("{v}");
    }
    let text = || outcome.file.to_text(out.syntax());
    match (&out.file, &out.db) {
        (Some(path), _) => graspkit::error::write_file(path, text().as_bytes())?,
        (None, None) => emit(&text())?,
        (None, Some(_)) => {}
    }
    if let Some(db) = &out.db {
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
    closing_line(out, &outcome);
    if a.json {
        print_json(&outcome.summary)?;
    }
    Ok(())
}

fn closing_line(out: &OutputSpec, o: &PlanOutcome) {
    let to = out.file.as_ref().or(out.db.as_ref());
    let to = to.map(|p| format!(" to {}", p.display()));
    eprintln!("{}{}", o.summary, to.unwrap_or_default());
    if let Some(why) = &o.no_grasp {
        eprintln!("no grasp found: {why}");
    }
}
