//! `graspkit select`: rank an object's stored grasps for a robot and a scene.

use crate::error::{CliResult, emit, input, print_json};
use crate::gripper_cmd::find;
use clap::Args;
use graspkit_selection::{Request, Scene, SceneFile, Selector, Verdict, parse_config};
use graspkit_spatial::PoseJson;
use parry3d_f64::math::Pose;
use std::path::{Path, PathBuf};

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit select --db grasps.db --object bottle --object-pose seen.json --config select.yaml
  graspkit select --db grasps.db --object bottle --object-pose seen.json --config select.yaml \\
      --scene table.yaml --top 5 --json

POSE.json is {\"position\": {x, y, z}, \"orientation\": {x, y, z, w}} in the robot's base frame
(X_BO for --object-pose; a grasp frame for --reference-pose). See docs/selection.md for the
configuration and scene formats.")]
pub struct SelectArgs {
    #[arg(long)]
    pub db: PathBuf,
    #[arg(long)]
    pub object: String,
    /// `X_BO`: the object frame in the robot's base frame.
    #[arg(long, value_name = "POSE.json")]
    pub object_pose: PathBuf,
    /// Robot, heuristics and mode (YAML).
    #[arg(long, value_name = "select.yaml")]
    pub config: PathBuf,
    /// Obstacles in the base frame (YAML).
    #[arg(long, value_name = "scene.yaml")]
    pub scene: Option<PathBuf>,
    /// The frame the distance scorers compare with (default: the grasp frame at the arm's
    /// current joints).
    #[arg(long, value_name = "POSE.json")]
    pub reference_pose: Option<PathBuf>,
    /// Gripper whose grasps to use (default: the database's gripper with most grasps of
    /// the object); a built-in name or a URDF.
    #[arg(long)]
    pub gripper: Option<String>,
    /// How many feasible grasps to report (mode best).
    #[arg(long, default_value_t = 5)]
    pub top: usize,
    #[arg(long)]
    pub json: bool,
}

fn read_pose(path: &Path) -> CliResult<Pose> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| input(format!("{name}: {e}")))?;
    let p: PoseJson = serde_json::from_str(&text).map_err(|e| input(format!("{name}: {e}")))?;
    if !p.position.is_finite() {
        return Err(input(format!("{name}: position must be finite")));
    }
    let q = p
        .orientation
        .to_unit()
        .map_err(|m| input(format!("{name}: orientation: {m}")))?;
    Ok(Pose::from_parts(p.position.into(), q))
}

pub fn run(a: SelectArgs) -> CliResult {
    let cfg_name = a.config.display().to_string();
    let text = std::fs::read_to_string(&a.config).map_err(|e| input(format!("{cfg_name}: {e}")))?;
    let config = parse_config(&cfg_name, &text).map_err(input)?;
    let X_BO = read_pose(&a.object_pose)?;
    let reference = a.reference_pose.as_deref().map(read_pose).transpose()?;
    let scene = match &a.scene {
        None => Scene::empty(),
        Some(p) => {
            let name = p.display().to_string();
            let text = std::fs::read_to_string(p).map_err(|e| input(format!("{name}: {e}")))?;
            let f: SceneFile =
                serde_saphyr::from_str(&text).map_err(|e| input(format!("{name}: {e}")))?;
            let dir = p.parent().unwrap_or(Path::new("."));
            Scene::build(&f, dir).map_err(|e| input(format!("{name}: {e}")))?
        }
    };
    let db = crate::db_cmd::open(&a.db)?;
    let gripper_name = match &a.gripper {
        Some(g) => g.clone(),
        None => db.export(&a.object, None).map_err(input)?.gripper.name,
    };
    let stored = db
        .grasps(&a.object, Some(&gripper_name), false)
        .map_err(input)?;
    let grasps: Vec<_> = stored.into_iter().map(|s| s.record).collect();
    let gripper = find(&gripper_name, None)?;
    let dir = a.config.parent().unwrap_or(Path::new("."));
    let selector = Selector::new(&cfg_name, &config, gripper, dir).map_err(input)?;
    let start = std::time::Instant::now();
    let sel = selector.select(&Request {
        grasps: &grasps,
        X_BO,
        reference,
        scene: &scene,
        top: a.top,
    });
    let micros = start.elapsed().as_secs_f64() * 1e6;
    let best = sel.best().map(|r| r.grasp_id);
    if a.json {
        return print_json(&graspkit_service::selection_json(
            &a.object,
            &gripper_name,
            grasps.len(),
            micros,
            &sel,
        ));
    }
    let mut s = String::new();
    for r in &sel.ranked {
        let line = match &r.verdict {
            Verdict::Feasible { arm_joints } => format!(
                "grasp {:>6}  cost {:.4}  FEASIBLE  arm joints [{}]",
                r.grasp_id,
                r.cost,
                arm_joints
                    .iter()
                    .map(|q| format!("{q:.4}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Verdict::Rejected { filter, reason } => {
                format!(
                    "grasp {:>6}  cost {:.4}  rejected by {filter}: {reason}",
                    r.grasp_id, r.cost
                )
            }
            Verdict::NotEvaluated => continue,
        };
        s.push_str(&line);
        s.push('\n');
    }
    emit(&s)?;
    match best {
        Some(id) => eprintln!(
            "best grasp: {id} of {} candidates ({:.2} ms)",
            grasps.len(),
            micros / 1000.0
        ),
        None => eprintln!(
            "no feasible grasp among {} candidates ({:.2} ms)",
            grasps.len(),
            micros / 1000.0
        ),
    }
    Ok(())
}
