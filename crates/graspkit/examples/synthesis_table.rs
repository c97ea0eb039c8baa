//! Table 1 of the pipeline paper (`001_…`, §5) on six industrial test parts:
//! `cargo run --release -p graspkit --example synthesis_table`
//!
//! For each part ([`Part`], `graspkit mesh make l-bracket` …) and the Robotiq-like jaw:
//! - the paper's protocol: simulated annealing, 30 iterations (restarts; 80 for the
//!   multi-side bracket) of 100,000 poses each, every force-closure grasp kept, the
//!   relevance filter at 1 cm / 20°;
//! - the same with three virtual contacts per pad instead of fifteen (the paper's Fig. 8
//!   ICR models; the `pinch-line` contact set);
//! - the same with graspkit's default 4,000 steps per restart;
//! - graspkit's default run (`graspkit plan --object PART --gripper robotiq-2f85`:
//!   antipodal sampler, 300 distinct grasps wanted);
//!
//! and for each grasp set, the online decision time: the grasps imported into a database,
//! then `select` for a UR5 with the paper's cascade (joint-space filter, Euclidean distance,
//! roll, pitch and yaw distances) for the part lying on a table at 20 yaws; the mean time
//! of the selection (`SelectionReport::micros`) and of the whole call. Prints a Markdown
//! table beside the paper's figures (docs/synthesis-table.md).

use graspkit::mesh::{Part, ShapeSpec, make_mesh};
use graspkit::plan::{PlanOutcome, PlanRequest, plan};
use graspkit::select::{SelectRequest, SelectionService};
use graspkit::{GripperRef, PlannerName, PoseJson, QuatXyzw, Xyz};
use std::path::Path;
use std::time::Instant;

/// The paper's Table 1, per part: iterations, synthesis time (s), force-closure grasps,
/// relevant grasps, grasps after human supervision, mean decision time (s).
const PAPER: [(u64, f64, u64, u64, u64, f64); 6] = [
    (30, 1353.0, 433, 48, 38, 0.70),
    (30, 2536.0, 278, 83, 83, 1.77),
    (30, 2884.0, 294, 42, 38, 0.66),
    (30, 1968.0, 385, 44, 44, 0.74),
    (80, 9534.0, 1239, 150, 147, 2.54),
    (30, 2364.0, 272, 37, 34, 0.57),
];

/// The paper's cascade for the picking cell (§5: joint-space filter, Euclidean distance and
/// the roll, pitch and yaw distances).
const SELECT_YAML: &str = "robot: {builtin: ur5}
heuristics:
  - {type: joint_space_filter, margin: 0.05}
  - {type: euclidean_distance, weight: 1.0}
  - {type: roll_distance, weight: 0.2}
  - {type: pitch_distance, weight: 0.2}
  - {type: yaw_distance, weight: 0.2}
mode: best
";

/// Yaws at which the part is seen.
const POSES: usize = 20;

struct Row {
    part: Part,
    protocol: &'static str,
    outcome: PlanOutcome,
    selection_ms: f64,
    call_ms: f64,
    found: usize,
}

/// Poses tested per SA iteration in the paper (§5).
const PAPER_POSES: u64 = 100_000;

fn requests(part: Part, mesh: &Path) -> [(&'static str, PlanRequest); 4] {
    let base = PlanRequest::new(mesh, GripperRef::named("robotiq-2f85"));
    let mut short = base.clone();
    short.planner.name = Some(PlannerName::Sa);
    short.budget.max_restarts = Some(PAPER[part as usize].0);
    short.budget.grasps = 1_000_000;
    let mut paper = short.clone();
    // One iteration is one annealing run over the whole schedule, 100,000 poses long.
    paper.planner.annealing.steps = PAPER_POSES;
    paper.planner.annealing.schedule.schedule_span = PAPER_POSES;
    // The paper's Fig. 8: fewer ICR points per finger, cheaper energy.
    let mut line = paper.clone();
    line.planner.contacts = Some("pinch-line".into());
    [
        ("SA, Table 1 iterations × 100,000 steps", paper),
        ("the same, 3-point ICR per pad (pinch-line)", line),
        ("SA, Table 1 iterations × 4,000 steps", short),
        ("antipodal, 300 wanted (default)", base),
    ]
}

/// Mean selection and call time (ms) over [`POSES`] yaws, and how many found a grasp.
fn decision(outcome: &PlanOutcome, dir: &Path) -> (f64, f64, usize) {
    let db = dir.join("grasps.db");
    graspkit::db::import_grasps(
        &db,
        &outcome.file,
        "table",
        &outcome.object_properties(),
        true,
    )
    .expect("import");
    let config = dir.join("select.yaml");
    std::fs::write(&config, SELECT_YAML).expect("write the configuration");
    let service = SelectionService::open(&db, &config).expect("open the database");
    let (mut selection, mut call, mut found) = (0.0, 0.0, 0);
    for k in 0..POSES {
        let yaw = std::f64::consts::TAU * k as f64 / POSES as f64;
        let req = SelectRequest {
            object: outcome.summary.object.clone(),
            object_pose: PoseJson {
                position: Xyz {
                    x: 0.45,
                    y: 0.1,
                    z: 0.0,
                },
                orientation: QuatXyzw {
                    x: 0.0,
                    y: 0.0,
                    z: (yaw / 2.0).sin(),
                    w: (yaw / 2.0).cos(),
                },
            },
            scene: None,
            reference_pose: None,
            gripper: None,
            top: 1,
            target: None,
        };
        let t = Instant::now();
        let report = service.select(&req, None).expect("select");
        call += t.elapsed().as_secs_f64() * 1e3;
        selection += report.micros / 1e3;
        found += usize::from(report.best.is_some());
    }
    (selection / POSES as f64, call / POSES as f64, found)
}

fn main() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let mut rows = Vec::new();
    for part in Part::ALL {
        let mesh = dir.path().join(format!("{}.stl", part.name()));
        make_mesh(&ShapeSpec::Part { part }, &mesh).expect("write the part");
        for (protocol, req) in requests(part, &mesh) {
            let outcome = plan(&req, &|_| {}).expect("plan");
            let (selection_ms, call_ms, found) = decision(&outcome, dir.path());
            rows.push(Row {
                part,
                protocol,
                outcome,
                selection_ms,
                call_ms,
                found,
            });
        }
    }
    println!(
        "| part (paper's) | run | restarts | synthesis s | force-closure | relevant | written | decision ms (selection / call) | grasp found |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (part, p) in Part::ALL.into_iter().zip(PAPER) {
        println!(
            "| {} ({}) | **paper** | {} iterations | {:.0} | {} | {} | {} after supervision | {:.0} | |",
            part.name(),
            part.paper_name(),
            p.0,
            p.1,
            p.2,
            p.3,
            p.4,
            p.5 * 1e3
        );
        for r in rows.iter().filter(|r| r.part == part) {
            let s = &r.outcome.summary;
            println!(
                "| | {} | {} | {:.2} | {} | {} | {} | {:.2} / {:.2} | {}/{POSES} |",
                r.protocol,
                s.restarts,
                s.seconds,
                s.force_closure,
                s.relevant,
                s.written,
                r.selection_ms,
                r.call_ms,
                r.found
            );
        }
    }
}
