//! Online grasp selection as a use case, shared by `graspkit select` and the HTTP service:
//! an object's stored grasps ranked for an arm and a scene, with the reason for every
//! rejection.

use crate::access::Access;
use crate::db::DbPool;
use crate::error::{Error, Result, read_text};
use crate::grasp_cache::{GraspCache, StoredGrasps};
use crate::gripper::{GripperRef, resolve_gripper};
use graspkit_database::GraspDb;
use graspkit_selection::{
    Request, Scene, SceneFile, SelectConfig, Selection, Selector, Verdict, parse_config,
};
use graspkit_spatial::{Pose, PoseJson};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// What to select: the body of `POST /select`, and what `graspkit select` builds from its
/// flags. Poses are in the robot's base frame B.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SelectRequest {
    pub object: String,
    /// `X_BO`: the object frame in B.
    pub object_pose: PoseJson,
    #[serde(default)]
    pub scene: Option<SceneFile>,
    /// The frame the distance scorers compare with (default: the grasp frame at the arm's
    /// current joints).
    #[serde(default)]
    pub reference_pose: Option<PoseJson>,
    /// The gripper whose grasps to use (default: the one with most grasps of the object).
    #[serde(default)]
    pub gripper: Option<String>,
    /// How many feasible grasps to report.
    #[serde(default = "five")]
    pub top: usize,
    /// The name of the scene object that is the object itself, if the scene holds it: the
    /// collision filter lets the closed hand touch it, and the motion-plan filter treats
    /// it as an obstacle on the way in and carries it on the lift.
    #[serde(default)]
    pub target: Option<String>,
}

fn five() -> usize {
    5
}

/// One ranked grasp of a [`SelectionReport`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RankedGrasp {
    pub grasp_id: u64,
    /// Total weighted cost, lower is better.
    pub cost: f64,
    /// Each scorer's weighted contribution, by name.
    pub contributions: BTreeMap<&'static str, f64>,
    /// `X_BG`.
    pub grasp_pose: PoseJson,
    /// `feasible`, `rejected` or `not_evaluated`.
    pub status: &'static str,
    pub detail: RankedDetail,
}

/// The IK solution of a feasible grasp, the filter that rejected one, or nothing.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum RankedDetail {
    Feasible {
        /// Radians (or metres), in the arm's joint order.
        arm_joints: Vec<f64>,
        /// The arm's motion, when the configuration has a motion-plan filter.
        #[serde(skip_serializing_if = "Option::is_none")]
        motion: Option<MotionReport>,
    },
    Rejected {
        filter: &'static str,
        reason: String,
    },
    NotEvaluated {},
}

/// A feasible grasp's arm motion: joint waypoints of each stage (radians, in
/// `joint_names` order; the arm at rest at each) and the whole path timed within the arm's
/// velocity limits and a 5 rad/s² acceleration limit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MotionReport {
    pub joint_names: Vec<String>,
    /// Seconds.
    pub duration: f64,
    /// Current joints → pre-grasp (RRT-Connect, shortcut).
    pub transit: Vec<Vec<f64>>,
    /// Pre-grasp → grasp, the hand on a straight line.
    pub approach: Vec<Vec<f64>>,
    /// Grasp → lifted, carrying the object.
    pub lift: Vec<Vec<f64>>,
    /// The three joined: `{t, q}` per waypoint.
    pub trajectory: Vec<graspkit_selection::TimedPoint>,
    /// Full-arm collision checks the motion took (the final 1 mm re-check included).
    pub collision_checks: u64,
}

impl MotionReport {
    fn new(m: &graspkit_selection::GraspMotion, joint_names: Vec<String>) -> MotionReport {
        MotionReport {
            joint_names,
            duration: m.timed.duration(),
            transit: m.transit.clone(),
            approach: m.approach.clone(),
            lift: m.lift.clone(),
            trajectory: m.timed.points.clone(),
            collision_checks: m.checks,
        }
    }
}

/// The answer of a selection (`POST /select`, `graspkit select --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SelectionReport {
    pub object: String,
    pub gripper: String,
    /// The best feasible grasp's id.
    pub best: Option<u64>,
    pub reference_pose: PoseJson,
    /// Stored grasps considered.
    pub candidates: usize,
    /// Time the selection itself took, microseconds.
    pub micros: f64,
    /// Best first.
    pub ranked: Vec<RankedGrasp>,
    /// What the request may have meant (a scene object at the object's pose that was not
    /// named as the target).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

impl SelectionReport {
    fn new(
        object: &str,
        gripper: &str,
        candidates: usize,
        micros: f64,
        sel: &Selection,
        joint_names: &[String],
    ) -> Self {
        SelectionReport {
            object: object.to_string(),
            gripper: gripper.to_string(),
            best: sel.best().map(|r| r.grasp_id),
            reference_pose: sel.reference.into(),
            candidates,
            micros,
            notes: Vec::new(),
            ranked: sel
                .ranked
                .iter()
                .map(|r| {
                    let (status, detail) = match &r.verdict {
                        Verdict::Feasible { arm_joints, motion } => (
                            "feasible",
                            RankedDetail::Feasible {
                                arm_joints: arm_joints.clone(),
                                motion: motion
                                    .as_ref()
                                    .map(|m| MotionReport::new(m, joint_names.to_vec())),
                            },
                        ),
                        Verdict::Rejected { filter, reason } => (
                            "rejected",
                            RankedDetail::Rejected {
                                filter,
                                reason: reason.clone(),
                            },
                        ),
                        Verdict::NotEvaluated => ("not_evaluated", RankedDetail::NotEvaluated {}),
                    };
                    RankedGrasp {
                        grasp_id: r.grasp_id,
                        cost: r.cost,
                        contributions: r.contributions.iter().copied().collect(),
                        grasp_pose: r.X_BG.into(),
                        status,
                        detail,
                    }
                })
                .collect(),
        }
    }
}

/// A pose of a request, checked; `what` (the field) prefixes the error.
fn checked_pose(p: &PoseJson, what: &str) -> Result<Pose> {
    Pose::try_from(p).map_err(|e| Error::bad_input(format!("{what}.{e}")))
}

/// A selection set up once: the grasp database (a pool of connections), the
/// configuration (robot, tool, heuristics, mode), what requests may read ([`Access`]) and
/// a selector per gripper, built on first use. Safe to share between threads; concurrent
/// requests read the database on their own connections.
pub struct SelectionService {
    db: DbPool,
    grasps: GraspCache,
    config: SelectConfig,
    config_name: String,
    config_dir: PathBuf,
    access: Access,
    selectors: Mutex<HashMap<String, Arc<Selector>>>,
}

impl SelectionService {
    /// Opens the database and reads the configuration `select.yaml` for the local user
    /// ([`Access::Local`]); checks the configuration's robot and tool now rather than on
    /// the first request.
    pub fn open(db: &Path, config: &Path) -> Result<SelectionService> {
        SelectionService::open_with(db, config, Access::Local, 1)
    }

    /// As [`SelectionService::open`], for `access`, with up to `connections` database
    /// connections open at once (a service: one per concurrent request).
    pub fn open_with(
        db: &Path,
        config: &Path,
        access: Access,
        connections: u32,
    ) -> Result<SelectionService> {
        let config_name = config.display().to_string();
        let parsed = parse_config(&config_name, &read_text(config)?)?;
        let service = SelectionService {
            db: DbPool::open(db, connections)?,
            grasps: GraspCache::open(db)?,
            config: parsed,
            config_name,
            config_dir: config.parent().unwrap_or(Path::new(".")).to_path_buf(),
            access,
            selectors: Mutex::new(HashMap::new()),
        };
        let probe = resolve_gripper(&GripperRef::named("robotiq-2f85"))?;
        Selector::new(
            &service.config_name,
            &service.config,
            probe,
            &service.config_dir,
        )?;
        Ok(service)
    }

    /// The folder relative mesh paths of the configuration resolve against.
    pub fn config_dir(&self) -> &Path {
        &self.config_dir
    }

    /// Runs `f` on a database connection of the pool.
    pub fn with_db<T>(&self, f: impl FnOnce(&GraspDb) -> Result<T>) -> Result<T> {
        self.db.with(f)
    }

    /// What requests may read.
    pub fn access(&self) -> &Access {
        &self.access
    }

    fn selector(&self, gripper: &str) -> Result<Arc<Selector>> {
        let mut cache = self.selectors.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(s) = cache.get(gripper) {
            return Ok(s.clone());
        }
        let g = self.access.gripper(gripper)?;
        let s = Arc::new(Selector::new(
            &self.config_name,
            &self.config,
            g,
            &self.config_dir,
        )?);
        cache.insert(gripper.to_string(), s.clone());
        Ok(s)
    }

    /// Ranks the stored grasps of `req.object`. The scene's mesh paths resolve against
    /// `scene.dir` and its errors are prefixed by `scene.name` (default: the
    /// configuration's folder, and `scene`).
    pub fn select(
        &self,
        req: &SelectRequest,
        scene: Option<SceneOrigin>,
    ) -> Result<SelectionReport> {
        if req.top == 0 {
            return Err(Error::bad_input("top must be at least 1"));
        }
        if let Access::Service(policy) = &self.access {
            let limits = &policy.limits;
            if req.top > limits.max_top {
                return Err(Error::bad_input(format!(
                    "top must be at most {} (this service's limit), got {}",
                    limits.max_top, req.top
                )));
            }
            let objects = req.scene.as_ref().map_or(0, |s| s.objects.len());
            if objects > limits.max_scene_objects {
                return Err(Error::bad_input(format!(
                    "scene.objects: {objects} objects, this service allows at most {}",
                    limits.max_scene_objects
                )));
            }
        }
        let X_BO = checked_pose(&req.object_pose, "object_pose")?;
        let reference = req
            .reference_pose
            .as_ref()
            .map(|p| checked_pose(p, "reference_pose"))
            .transpose()?;
        let stored = self.grasps.get(&req.object, req.gripper.as_deref(), || {
            self.with_db(|db| {
                let gripper = match &req.gripper {
                    Some(g) => g.clone(),
                    None => db.export(&req.object, None)?.gripper.name,
                };
                let grasps: Vec<_> = db
                    .grasps(&req.object, Some(&gripper), false)?
                    .into_iter()
                    .map(|s| s.record)
                    .collect();
                Ok(StoredGrasps { gripper, grasps })
            })
        })?;
        let (gripper, grasps) = (&stored.gripper, &stored.grasps);
        let selector = self.selector(gripper)?;
        let built = match (&req.scene, &self.access) {
            (Some(f), Access::Local) => {
                let origin = scene.unwrap_or(SceneOrigin {
                    dir: &self.config_dir,
                    name: "scene",
                });
                Scene::build(f, origin.dir).map_err(|e| Error::from(e).context(origin.name))?
            }
            (Some(f), Access::Service(policy)) => {
                let budget = std::cell::Cell::new(policy.limits.max_scene_mesh_bytes);
                Scene::build_with(f, &|p| policy.mesh(p, &budget))
                    .map_err(|e| Error::from(e).context("scene"))?
            }
            (None, _) => Scene::empty(),
        };
        let target = match &req.target {
            None => None,
            Some(name) => Some(built.index_of(name).ok_or_else(|| {
                Error::bad_input(format!(
                    "target: the scene has no object named '{name}' (it has: {})",
                    if built.names.is_empty() {
                        "none".to_string()
                    } else {
                        built.names.join(", ")
                    }
                ))
            })?),
        };
        let start = std::time::Instant::now();
        let sel = selector.select(&Request {
            grasps,
            X_BO,
            reference,
            scene: &built,
            target,
            top: req.top,
        });
        let micros = start.elapsed().as_secs_f64() * 1e6;
        let joint_names: Vec<String> = selector.arm.joints.iter().map(|j| j.name.clone()).collect();
        let mut report = SelectionReport::new(
            &req.object,
            gripper,
            grasps.len(),
            micros,
            &sel,
            &joint_names,
        );
        if target.is_none() {
            report.notes = unnamed_targets(&built, &X_BO);
        }
        Ok(report)
    }
}

/// Notes for scene objects that hold the object frame's origin: most likely the object
/// itself, which the hand must be allowed to touch.
fn unnamed_targets(scene: &Scene, X_BO: &Pose) -> Vec<String> {
    scene
        .obstacles
        .iter()
        .zip(&scene.names)
        .filter(|(o, _)| o.contains(X_BO.translation).unwrap_or(false))
        .map(|(_, name)| {
            format!(
                "the scene object '{name}' holds the object's origin: if it is the object, \
                 name it as the target (--target {name}, or \"target\": \"{name}\")"
            )
        })
        .collect()
}

/// Where a request's scene came from: the folder its mesh paths are relative to, and the
/// name its errors carry.
#[derive(Clone, Copy, Debug)]
pub struct SceneOrigin<'a> {
    pub dir: &'a Path,
    pub name: &'a str,
}

/// Reads a scene file (YAML, obstacles in B).
pub fn read_scene(path: &Path) -> Result<SceneFile> {
    serde_saphyr::from_str(&read_text(path)?)
        .map_err(|e| Error::bad_input(format!("{}: {e}", path.display())))
}

/// Reads a pose file (JSON `{position, orientation}`).
pub fn read_pose_file(path: &Path) -> Result<PoseJson> {
    let name = path.display().to_string();
    let p: PoseJson = serde_json::from_str(&read_text(path)?)
        .map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
    Pose::try_from(p).map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
    Ok(p)
}
