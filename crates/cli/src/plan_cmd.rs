//! `graspkit plan`: grasp synthesis into a grasp file.

use crate::error::{CliResult, input, print_json};
use crate::gripper_cmd::find;
use clap::{Args, ValueEnum};
use graspkit_grasp_file::Syntax;
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::normal_constrained::{NormalConstrained, NormalOptions};
use graspkit_planner::{
    Budget, ContactChoice, PlanContext, PlanObject, Planner, Progress, RelevanceOptions, plan,
    records,
};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::json;
use std::path::PathBuf;
use std::time::Duration;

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

The default planner is antipodal for parallel jaws, normal for velvet and sa otherwise.
With the same seed and budget the output is byte-identical whatever --threads is, unless
--time-limit stops the run early. When no grasp is found the file holds an empty list, the
reason goes to stderr, and the exit code is still 0.")]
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
    #[arg(long, default_value_t = 300)]
    pub grasps: usize,
    /// Restarts (SA runs, batches of antipodal samples, surface vertices for normal).
    #[arg(long)]
    pub restarts: Option<u64>,
    /// SA steps per restart (default 4000; GraspIt! uses 70000).
    #[arg(long)]
    pub steps: Option<u64>,
    /// Stop after this many seconds of wall time (makes the output machine-dependent).
    #[arg(long, value_name = "SECS")]
    pub time_limit: Option<f64>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Friction coefficient of the quality metric.
    #[arg(long, default_value_t = 0.5)]
    pub mu: f64,
    /// Friction cone edges.
    #[arg(long, default_value_t = 8)]
    pub edges: usize,
    /// Virtual contact set for the energy: a set name (pinch, envelope, ...) or mixed.
    #[arg(long)]
    pub contacts: Option<String>,
    /// Multiply the object's coordinates by S first (0.001 for millimetres).
    #[arg(long, default_value_t = 1.0)]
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
    #[arg(long, default_value_t = 0.01, value_name = "METRES")]
    pub merge_distance: f64,
    /// Relevance filter: ... and with every pair of corresponding axes within this angle.
    #[arg(long, default_value_t = 20.0, value_name = "DEGREES")]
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
    #[arg(long, default_value_t = 40.0)]
    pub validate_force: f64,
    /// Lift test: friction coefficient.
    #[arg(long, default_value_t = 0.8)]
    pub validate_mu: f64,
    /// Lift test: object mass, kg (default: its volume at 1000 kg/m³).
    #[arg(long)]
    pub mass: Option<f64>,
}

/// Restarts run by default, per planner: each about 1–3 s of work on two cores for a
/// 16k-triangle object (see docs/benchmarks.md).
fn default_restarts(kind: PlannerKind) -> u64 {
    match kind {
        PlannerKind::Sa => 64,
        PlannerKind::Normal => 256,
        PlannerKind::Antipodal => 128,
    }
}

pub fn run(a: PlanArgs) -> CliResult {
    let g = find(&a.gripper, a.sidecar.as_ref())?;
    if !(a.scale.is_finite() && a.scale > 0.0) {
        return Err(input("--scale must be a positive number"));
    }
    if !(a.mu.is_finite() && a.mu >= 0.0 && (3..=256).contains(&a.edges)) {
        return Err(input("--mu must be >= 0 and --edges between 3 and 256"));
    }
    if a.time_limit.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
        return Err(input("--time-limit must be a positive number of seconds"));
    }
    let merge_ok = a.merge_distance.is_finite()
        && a.merge_distance >= 0.0
        && (0.0..=180.0).contains(&a.merge_angle);
    if !merge_ok {
        return Err(input(
            "--merge-distance must be >= 0 metres and --merge-angle between 0 and 180 degrees",
        ));
    }
    if a.threads == Some(0) {
        return Err(input("--threads must be at least 1"));
    }
    if a.json && a.out.is_none() {
        return Err(input(
            "--json prints the summary and needs --out for the grasps",
        ));
    }
    let syntax = match (a.format, &a.out) {
        (Some(FormatKind::Json), _) => Syntax::Json,
        (Some(FormatKind::Yaml), _) => Syntax::Yaml,
        (None, Some(p)) => Syntax::from_path(p).unwrap_or(Syntax::Yaml),
        (None, None) => Syntax::Yaml,
    };
    let is_jaw = g.max_jaw_opening().is_some();
    let kind = a.planner.unwrap_or(if is_jaw {
        PlannerKind::Antipodal
    } else if g.name == "velvet" {
        PlannerKind::Normal
    } else {
        PlannerKind::Sa
    });
    if kind == PlannerKind::Antipodal && !is_jaw {
        return Err(input(format!(
            "--planner antipodal needs a parallel jaw; {} is not one (use sa or normal)",
            g.name
        )));
    }
    let choice = match a.contacts.as_deref() {
        Some("mixed") => ContactChoice::Mixed,
        Some(name) => ContactChoice::Set(name.to_string()),
        None => match g.contact_sets.first() {
            Some(s) => ContactChoice::Set(s.name.clone()),
            None => ContactChoice::Mixed,
        },
    };
    let mut mesh = graspkit_geometry::load_mesh(&a.object)?;
    if a.scale != 1.0 {
        mesh = mesh.scaled(a.scale);
    }
    let name = a
        .object
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "object".into());
    let object = PlanObject::new(&name, mesh);
    for w in &object.warnings {
        eprintln!("warning: {}: {w}", a.object.display());
    }
    let frame = object.frame(a.mu, a.edges);
    let ctx = PlanContext::new(&object, &g, frame, &choice).map_err(input)?;
    if ctx.contacts.is_empty() && kind != PlannerKind::Antipodal {
        return Err(input(format!(
            "{} has no virtual contacts, which the {kind:?} planner's energy needs",
            g.name
        )));
    }
    let planner: Box<dyn Planner> = match kind {
        PlannerKind::Sa => Box::new(Annealing {
            options: AnnealingOptions {
                steps: a.steps.unwrap_or(AnnealingOptions::default().steps).max(1),
                ..AnnealingOptions::default()
            },
        }),
        PlannerKind::Normal => Box::new(NormalConstrained {
            options: NormalOptions::default(),
        }),
        PlannerKind::Antipodal => Box::new(Antipodal {
            options: AntipodalOptions::default(),
        }),
    };
    let budget = Budget {
        restarts: a.restarts.unwrap_or(default_restarts(kind)),
        // With --validate, plan twice as many so that up to --grasps survive the lift test.
        grasps: Some(if a.validate {
            a.grasps.saturating_mul(2)
        } else {
            a.grasps
        }),
        time_limit: a.time_limit.map(Duration::from_secs_f64),
        keep_without_force_closure: a.keep_all,
    };
    let relevance = RelevanceOptions {
        distance: a.merge_distance,
        angle: a.merge_angle.to_radians(),
        half_turn_symmetric: is_jaw,
    };
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(Some(budget.restarts), ProgressDrawTarget::stderr())
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} restarts  {msg}  ETA {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let on_progress = |p: &Progress| {
        bar.set_length(p.restarts_total);
        bar.set_position(p.restarts_done);
        bar.set_message(format!(
            "{} candidates, {} force closure, {} distinct, best ε {:.4}",
            p.candidates, p.force_closure, p.relevant, p.best_epsilon
        ));
    };
    let report = plan(
        planner.as_ref(),
        &ctx,
        &budget,
        a.seed,
        a.threads,
        &relevance,
        &on_progress,
    );
    bar.finish_and_clear();
    let mut grasps = report.grasps.clone();
    if a.validate {
        grasps = validate(&a, &object, &g, grasps)?;
        grasps.truncate(a.grasps);
    }
    let mesh_name = a.object.display().to_string();
    let file = records::grasp_file(&object, &mesh_name, a.scale, &g, &frame, &grasps);
    match (&a.out, &a.db) {
        (Some(path), _) => file
            .write(path, syntax)
            .map_err(|e| input(format!("{}: {e}", path.display())))?,
        (None, None) => crate::error::emit(&file.to_text(syntax))?,
        (None, Some(_)) => {}
    }
    if let Some(db) = &a.db {
        let mut d = crate::db_cmd::open(db)?;
        let props = graspkit_database::ObjectProperties {
            mesh_sha256: graspkit_database::sha256_file(&a.object).ok(),
            ..Default::default()
        };
        let props = crate::db_cmd::with_mass(props, &object.mesh);
        let r = d
            .import(
                &file,
                &format!("graspkit plan ({})", planner.name()),
                &props,
                false,
            )
            .map_err(|e| crate::error::CliError::Internal(e.into()))?;
        eprintln!("imported {} grasps into {}", r.imported, db.display());
    }
    let secs = report.elapsed.as_secs_f64();
    eprintln!(
        "{} on {} with {}: {:.2} s, {} restarts ({}), {} candidates closed, {} force-closure grasps, {} distinct after the relevance filter, {} written{}",
        planner.name(),
        name,
        g.name,
        secs,
        report.restarts,
        report.stop.as_str(),
        report.candidates,
        report.force_closure,
        report.relevant,
        grasps.len(),
        a.out
            .as_ref()
            .or(a.db.as_ref())
            .map(|p| format!(" to {}", p.display()))
            .unwrap_or_default()
    );
    if report.grasps.is_empty() {
        eprintln!(
            "no grasp found: {}",
            no_grasp_reason(&object, &g, &report, a.mu)
        );
    }
    if a.json {
        print_json(&json!({
            "planner": planner.name(),
            "object": name,
            "gripper": g.name,
            "seconds": secs,
            "restarts": report.restarts,
            "stop": report.stop.as_str(),
            "candidates": report.candidates,
            "closed": report.closed,
            "force_closure": report.force_closure,
            "relevant": report.relevant,
            "written": grasps.len(),
            "best_epsilon": grasps.first().map(|g| g.epsilon),
        }))?;
    }
    Ok(())
}

/// The grasps of `grasps` that pass the lift test, in their order; prints what failed.
fn validate(
    a: &PlanArgs,
    object: &PlanObject,
    g: &graspkit_gripper::Gripper,
    grasps: Vec<graspkit_planner::Grasp>,
) -> CliResult<Vec<graspkit_planner::Grasp>> {
    use graspkit_simulation::{LiftOptions, SimObject, SimSettings, lift_tests};
    let ok = a.validate_force.is_finite()
        && a.validate_force > 0.0
        && a.validate_mu.is_finite()
        && a.validate_mu >= 0.0;
    if !ok {
        return Err(input("--validate-force must be > 0 and --validate-mu >= 0"));
    }
    let sim = SimObject::new(
        &object.mesh,
        a.mass,
        1000.0,
        graspkit_simulation::object::DEFAULT_HULL_DIRECTIONS,
    )
    .map_err(|e| input(format!("{}: {e}", a.object.display())))?;
    let starts: Vec<_> = grasps.iter().map(|x| (x.X_OG, g.open_posture())).collect();
    let options = LiftOptions {
        jaw_force: a.validate_force,
        settings: SimSettings {
            mu: a.validate_mu,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    };
    let t = std::time::Instant::now();
    let outcomes = lift_tests(g, &sim, &starts, &options, a.threads);
    let mut failures: std::collections::BTreeMap<&str, usize> = Default::default();
    for o in &outcomes {
        if let Some(f) = o.failure {
            *failures.entry(f.as_str()).or_default() += 1;
        }
    }
    let kept: Vec<_> = grasps
        .into_iter()
        .zip(&outcomes)
        .filter(|(_, o)| o.success)
        .map(|(x, _)| x)
        .collect();
    let why: Vec<String> = failures.iter().map(|(k, n)| format!("{n} {k}")).collect();
    eprintln!(
        "lift test: {} of {} held ({:.2} kg, {:.2} s){}",
        kept.len(),
        outcomes.len(),
        sim.mass,
        t.elapsed().as_secs_f64(),
        if why.is_empty() {
            String::new()
        } else {
            format!("; {}", why.join(", "))
        }
    );
    Ok(kept)
}

/// A best guess at why nothing was found, for the user.
fn no_grasp_reason(
    object: &PlanObject,
    g: &graspkit_gripper::Gripper,
    report: &graspkit_planner::PlanReport,
    mu: f64,
) -> String {
    if let Some(open) = g.max_jaw_opening() {
        let (lo, hi) = object.mesh.bounding_box();
        let smallest = (hi - lo).min_element();
        if smallest > open {
            return format!(
                "the object's smallest extent ({smallest:.3} m) is wider than the jaws open ({open:.3} m)"
            );
        }
    }
    if report.closed == 0 {
        format!(
            "no closing touched the object without collision in {} candidates; check the scale (the object is {:.3} m across) and the contact set",
            report.candidates,
            2.0 * object.bounding_radius
        )
    } else {
        format!(
            "{} closed grasps touched the object but none reached force closure at mu {mu}",
            report.closed
        )
    }
}
