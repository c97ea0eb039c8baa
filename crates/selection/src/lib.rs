//! Online grasp selection (the pipeline paper §4.2; the Velvet paper §III-B): stored grasps
//! of an object seen at `X_BO` (object frame O in the robot's base frame B) go through a
//! configurable cascade. Scorers add weighted costs; candidates are ranked by total cost;
//! filters (IK within limits, gripper collision with the scene) are then tried in rank
//! order, so only as many grasps as needed pay for IK and collision checks. Every grasp in
//! the answer carries each scorer's contribution, its IK solution, or why it was rejected.

pub mod config;
mod motion;
pub mod scene;

pub use config::{
    Filter, Heuristic, Mode, MotionPlan, RobotSpec, ScoreInputs, Scorer, SelectConfig, Step,
};
pub use graspkit_motion::{GraspMotion, Stage, TimedPoint};
pub use scene::{Scene, SceneError, SceneFile, SceneObject};

use graspkit_grasp_file::GraspRecord;
use graspkit_gripper::Gripper;
use graspkit_mechanics::collision::links_hitting_obstacles;
use graspkit_robot::{IkOptions, SerialChain, rotation_vector};
use graspkit_spatial::Pose;
use graspkit_spatial::{EulerRot, Vec3};
use std::f64::consts::PI;

/// A configuration that could not be used.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {place}: {message}")]
pub struct ConfigError {
    pub file: String,
    pub place: String,
    pub message: String,
}

/// Everything selection needs, prepared once (a service keeps it between requests).
pub struct Selector {
    pub arm: SerialChain,
    pub gripper: Gripper,
    /// `X_TE`: gripper mount in the arm's tip frame.
    pub X_TE: Pose,
    /// The arm's current joints (IK starts here).
    pub current: Vec<f64>,
    /// The scorers with their weights, and the filters, in the configuration's order.
    pub scorers: Vec<(Scorer, f64)>,
    pub filters: Vec<Filter>,
    pub mode: Mode,
    /// The arm's collision model, when a motion-plan filter needs it.
    pub arm_model: Option<graspkit_motion::ArmModel>,
}

/// What happened to one grasp.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Passed every filter; the arm's joints that reach it, and its motion when the
    /// motion-plan filter ran.
    Feasible {
        arm_joints: Vec<f64>,
        motion: Option<Box<GraspMotion>>,
    },
    /// Failed a filter: its name and why.
    Rejected {
        filter: &'static str,
        reason: String,
    },
    /// Ranked below the answer: not checked.
    NotEvaluated,
}

/// One ranked grasp.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranked {
    pub grasp_id: u64,
    /// `X_BG`: the grasp frame in the base frame.
    pub X_BG: Pose,
    /// Total weighted cost (lower is better) and each scorer's weighted contribution.
    pub cost: f64,
    pub contributions: Vec<(&'static str, f64)>,
    pub verdict: Verdict,
}

/// A request: the object's stored grasps, where it is, and the scene.
pub struct Request<'a> {
    pub grasps: &'a [GraspRecord],
    pub X_BO: Pose,
    /// The reference frame the distance scorers compare with (default: the gripper's grasp
    /// frame at the current joints).
    pub reference: Option<Pose>,
    pub scene: &'a Scene,
    /// The scene obstacle that is the object itself (its index), if the scene holds it:
    /// the collision filter lets the hand touch it, the motion plan carries it.
    pub target: Option<usize>,
    /// How many feasible grasps to return (`first_feasible` stops at one).
    pub top: usize,
}

/// The answer: ranked grasps, best first; feasible ones carry IK solutions.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    pub ranked: Vec<Ranked>,
    pub reference: Pose,
}

impl Selection {
    /// The best feasible grasp.
    pub fn best(&self) -> Option<&Ranked> {
        self.ranked
            .iter()
            .find(|r| matches!(r.verdict, Verdict::Feasible { .. }))
    }
}

/// The home configuration of the built-in arms (Panda's "ready" pose; UR arms upright
/// with the flange pointing down), used when the configuration gives no current joints.
pub fn home(arm: &SerialChain) -> Vec<f64> {
    match arm.dof() {
        7 => vec![0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
        6 => vec![0.0, -PI / 2.0, PI / 2.0, -PI / 2.0, -PI / 2.0, 0.0],
        n => arm
            .joints
            .iter()
            .take(n)
            .map(|j| 0.0f64.clamp(j.lower, j.upper))
            .collect(),
    }
}

/// `X_OG` of a stored grasp. Grasp files and the database check every pose when they
/// are read (finite, unit quaternion), so here it is trusted: normalised, never replaced.
fn pose_of(r: &GraspRecord) -> Pose {
    let (p, q) = (r.pose.position, r.pose.orientation);
    let q = graspkit_spatial::Quat::from_xyzw(q.x, q.y, q.z, q.w);
    Pose::from_parts(p.into(), q / q.length())
}

impl Selector {
    /// `X_BG` → the arm tip target `X_BT` = `X_BG` · `X_EG`⁻¹ · `X_TE`⁻¹.
    pub fn tip_target(&self, X_BG: &Pose) -> Pose {
        *X_BG * self.gripper.X_EG().inverse() * self.X_TE.inverse()
    }

    /// The grasp frame at the current joints: `X_BT(q) · X_TE · X_EG`.
    pub fn current_grasp_frame(&self) -> Pose {
        self.arm.fk(&self.current) * self.X_TE * self.gripper.X_EG()
    }

    /// Ranks the request's grasps and checks them in order.
    pub fn select(&self, req: &Request) -> Selection {
        let reference = req.reference.unwrap_or_else(|| self.current_grasp_frame());
        let max_energy = req
            .grasps
            .iter()
            .filter_map(|g| g.energy)
            .fold(0.0f64, f64::max);
        let best_epsilon = req
            .grasps
            .iter()
            .map(|g| g.quality.epsilon)
            .fold(0.0f64, f64::max);
        let X_RB = reference.inverse();
        let mut ranked: Vec<Ranked> = req
            .grasps
            .iter()
            .map(|g| {
                let X_BG = req.X_BO * pose_of(g);
                let X_RG = X_RB * X_BG;
                let (yaw, pitch, roll) = X_RG.rotation.to_euler(EulerRot::ZYX);
                let angle = rotation_vector(X_RG.rotation).length();
                let inputs = ScoreInputs {
                    translation: X_RG.translation,
                    roll,
                    pitch,
                    yaw,
                    angle,
                    energy_ratio: match (g.energy, max_energy > 0.0) {
                        (Some(e), true) => e / max_energy,
                        _ => 0.0,
                    },
                    quality_ratio: if best_epsilon > 0.0 {
                        g.quality.epsilon / best_epsilon
                    } else {
                        1.0
                    },
                };
                let contributions: Vec<(&'static str, f64)> = self
                    .scorers
                    .iter()
                    .map(|&(scorer, weight)| (scorer.name(), weight * scorer.cost(&inputs)))
                    .collect();
                Ranked {
                    grasp_id: g.id,
                    X_BG,
                    cost: contributions.iter().map(|c| c.1).sum(),
                    contributions,
                    verdict: Verdict::NotEvaluated,
                }
            })
            .collect();
        ranked.sort_by(|a, b| a.cost.total_cmp(&b.cost).then(a.grasp_id.cmp(&b.grasp_id)));
        let wanted = match self.mode {
            Mode::FirstFeasible => 1,
            Mode::Best => req.top.max(1),
        };
        let mut feasible = 0;
        let mut motion_seconds = 0.0;
        for (r, g) in ranked.iter_mut().map(|r| {
            let g = req.grasps.iter().find(|g| g.id == r.grasp_id);
            (r, g)
        }) {
            if feasible >= wanted {
                break;
            }
            let Some(g) = g else { continue };
            r.verdict = self.check(r, g, req, &mut motion_seconds);
            if matches!(r.verdict, Verdict::Feasible { .. }) {
                feasible += 1;
            }
        }
        Selection { ranked, reference }
    }

    /// Runs the filters in their configured order.
    /// `motion_seconds`: motion planning this selection has spent so far.
    fn check(
        &self,
        r: &Ranked,
        g: &GraspRecord,
        req: &Request,
        motion_seconds: &mut f64,
    ) -> Verdict {
        let mut arm_joints: Option<Vec<f64>> = None;
        let mut motion = None;
        for &filter in &self.filters {
            match filter {
                Filter::JointSpace { margin } => match self.ik(r, margin) {
                    Some(q) => arm_joints = Some(q),
                    None => {
                        return Verdict::Rejected {
                            filter: filter.name(),
                            reason: format!(
                                "no IK solution within the joint limits minus {margin} rad"
                            ),
                        };
                    }
                },
                Filter::Collision { pregrasp_offset } => {
                    if let Some(v) = self.collision_verdict(r, g, req, pregrasp_offset) {
                        return v;
                    }
                }
                Filter::MotionPlan(settings) => {
                    let reject = |reason: String| Verdict::Rejected {
                        filter: filter.name(),
                        reason,
                    };
                    let Some(arm) = &self.arm_model else {
                        return reject("the selector has no arm collision model".into());
                    };
                    if arm_joints.is_none() {
                        arm_joints = self.ik(r, 0.0);
                    }
                    let Some(q) = &arm_joints else {
                        return reject("no IK solution within the joint limits".into());
                    };
                    let left = settings.total_time_limit - *motion_seconds;
                    if left <= 0.0 {
                        return reject(format!(
                            "the selection's motion-planning budget ({} s, total_time_limit) is spent",
                            settings.total_time_limit
                        ));
                    }
                    let settings = MotionPlan {
                        time_limit: settings.time_limit.min(left),
                        ..settings
                    };
                    let began = std::time::Instant::now();
                    let inputs = motion::MotionInputs {
                        arm,
                        gripper: &self.gripper,
                        X_TE: self.X_TE,
                        scene: req.scene,
                        target: req.target,
                        start: &self.current,
                    };
                    let hand = [&self.pregrasp_of(g)[..], &self.joints_of(g)[..]];
                    let planned = motion::plan_motion(&inputs, &settings, q, hand);
                    *motion_seconds += began.elapsed().as_secs_f64();
                    match planned {
                        Ok(m) => motion = Some(Box::new(m)),
                        Err(e) => return reject(e.to_string()),
                    }
                }
            }
        }
        Verdict::Feasible {
            arm_joints: arm_joints.unwrap_or_default(),
            motion,
        }
    }

    /// The arm's joints at grasp `r` within the limits minus `margin`, from the current
    /// joints first.
    fn ik(&self, r: &Ranked, margin: f64) -> Option<Vec<f64>> {
        let options = IkOptions {
            margin,
            attempts: 8,
            ..IkOptions::default()
        };
        graspkit_robot::solve(
            &self.arm,
            &self.tip_target(&r.X_BG),
            Some(&self.current),
            &options,
        )
        .map(|s| s.q)
    }

    /// The collision filter's rejection, if the hand before closing at the pre-grasp or
    /// the closed hand at the grasp touches the scene.
    fn collision_verdict(
        &self,
        r: &Ranked,
        g: &GraspRecord,
        req: &Request,
        pregrasp_offset: f64,
    ) -> Option<Verdict> {
        let scene = req.scene;
        let q_grasp = self.joints_of(g);
        let q_open = self.pregrasp_of(g);
        let back = r.X_BG.rotation * Vec3::new(0.0, 0.0, -pregrasp_offset);
        let pre = Pose::from_parts(r.X_BG.translation + back, r.X_BG.rotation);
        for (what, X, q) in [("pre-grasp", &pre, &q_open), ("grasp", &r.X_BG, &q_grasp)] {
            // The object itself, when the scene holds it, is what the closed hand touches.
            let hits: Vec<(&str, Vec<usize>)> = scene
                .obstacles
                .iter()
                .zip(&scene.names)
                .enumerate()
                .filter(|&(i, _)| !(what == "grasp" && req.target == Some(i)))
                .filter_map(|(_, (o, n))| {
                    let links =
                        links_hitting_obstacles(&self.gripper, X, q, std::slice::from_ref(o));
                    (!links.is_empty()).then_some((n.as_str(), links))
                })
                .collect();
            if !hits.is_empty() {
                let hit_obstacles: Vec<&str> = hits.iter().map(|(n, _)| *n).collect();
                let mut link_ids: Vec<usize> = hits.iter().flat_map(|(_, l)| l.clone()).collect();
                link_ids.sort_unstable();
                link_ids.dedup();
                let links: Vec<&str> = link_ids
                    .iter()
                    .map(|&l| self.gripper.links()[l].name.as_str())
                    .collect();
                return Some(Verdict::Rejected {
                    filter: Filter::Collision { pregrasp_offset }.name(),
                    reason: format!(
                        "at the {what} the gripper's {} hits {}",
                        links.join(", "),
                        hit_obstacles.join(", ")
                    ),
                });
            }
        }
        None
    }

    /// The grasp's joint values in the gripper's joint order (joints not in the record:
    /// open).
    fn joints_of(&self, g: &GraspRecord) -> Vec<f64> {
        self.posture(&g.joints)
    }

    /// The hand before closing: the record's pre-grasp posture (the Velvet paper's α) when
    /// it has one, else open.
    fn pregrasp_of(&self, g: &GraspRecord) -> Vec<f64> {
        match &g.pregrasp_joints {
            Some(joints) => self.posture(joints),
            None => self.gripper.open_posture(),
        }
    }

    /// Joint values by name in the gripper's joint order (those not named: open).
    fn posture(&self, named: &std::collections::BTreeMap<String, f64>) -> Vec<f64> {
        let mut q = self.gripper.open_posture();
        for (j, v) in self.gripper.joints().iter().zip(q.iter_mut()) {
            if let Some(x) = named.get(&j.name) {
                *v = *x;
            }
        }
        q
    }
}

/// The longest transit planning time a configuration may ask for, seconds: a selection
/// tries many grasps, and a service must answer.
pub const MAX_MOTION_TIME_LIMIT: f64 = 10.0;

/// The most motion planning one selection may be allowed over all its grasps, seconds.
pub const MAX_MOTION_TOTAL_TIME_LIMIT: f64 = 60.0;

/// Reads a `select.yaml`; `name` appears in errors. The robot is resolved by
/// [`Selector::new`].
pub fn parse_config(name: &str, text: &str) -> Result<SelectConfig, ConfigError> {
    let c: SelectConfig = serde_saphyr::from_str(text).map_err(|e| ConfigError {
        file: name.into(),
        place: "YAML".into(),
        message: e.to_string(),
    })?;
    for (i, h) in c.heuristics.iter().enumerate() {
        let bad = match *h {
            Heuristic::JointSpaceFilter { margin } => !(margin.is_finite() && margin >= 0.0),
            Heuristic::CollisionFilter { pregrasp_offset } => {
                !(pregrasp_offset.is_finite() && pregrasp_offset >= 0.0)
            }
            Heuristic::MotionPlanFilter {
                pregrasp_offset,
                lift,
                time_limit,
                total_time_limit,
                ..
            } => {
                let seconds = |t: f64, max: f64| t.is_finite() && t > 0.0 && t <= max;
                !(pregrasp_offset.is_finite()
                    && pregrasp_offset >= 0.0
                    && lift.x.is_finite()
                    && lift.y.is_finite()
                    && lift.z.is_finite()
                    && seconds(time_limit, MAX_MOTION_TIME_LIMIT)
                    && seconds(total_time_limit, MAX_MOTION_TOTAL_TIME_LIMIT))
            }
            Heuristic::EuclideanDistance { weight }
            | Heuristic::DepthDistance { weight }
            | Heuristic::RollDistance { weight }
            | Heuristic::PitchDistance { weight }
            | Heuristic::YawDistance { weight }
            | Heuristic::GraspEnergy { weight }
            | Heuristic::OrientationChange { weight }
            | Heuristic::Quality { weight } => !weight.is_finite(),
        };
        if bad {
            return Err(ConfigError {
                file: name.into(),
                place: format!("heuristics[{i}] ({})", h.name()),
                message: format!(
                    "margins, offsets, lifts and weights must be finite (margins and offsets \
                     not negative, time_limit in (0, {MAX_MOTION_TIME_LIMIT}] s, \
                     total_time_limit in (0, {MAX_MOTION_TOTAL_TIME_LIMIT}] s)"
                ),
            });
        }
    }
    Ok(c)
}

impl Selector {
    /// Builds the selector for `gripper`; `dir` resolves a URDF path in the configuration.
    pub fn new(
        name: &str,
        config: &SelectConfig,
        gripper: Gripper,
        dir: &std::path::Path,
    ) -> Result<Selector, ConfigError> {
        let err = |place: &str, message: String| ConfigError {
            file: name.into(),
            place: place.into(),
            message,
        };
        let arm = match &config.robot {
            RobotSpec::Builtin { builtin } => match builtin.as_str() {
                "panda" => graspkit_robot::panda(),
                "ur10" => graspkit_robot::ur::UR10.chain(),
                "ur5" => graspkit_robot::ur::UR5.chain(),
                other => {
                    return Err(err(
                        "robot.builtin",
                        format!("unknown arm '{other}' (built-in: panda, ur5, ur10)"),
                    ));
                }
            },
            RobotSpec::Urdf {
                urdf,
                base_link,
                tip_link,
            } => {
                let path = dir.join(urdf);
                let text = graspkit_files::read_to_string(&path)
                    .map_err(|e| err("robot.urdf", format!("{}: {e}", path.display())))?;
                SerialChain::from_urdf(&path.display().to_string(), &text, base_link, tip_link)
                    .map_err(|e| err("robot", e.to_string()))?
            }
        };
        let X_TE = match &config.tool {
            None => Pose::IDENTITY,
            Some(t) => Pose::try_from(t).map_err(|e| err("tool", e.to_string()))?,
        };
        let needs_motion = config
            .heuristics
            .iter()
            .any(|h| matches!(h.step(), Step::Filter(Filter::MotionPlan(_))));
        let arm_model = if needs_motion {
            Some(
                motion::arm_model(&config.robot, &arm, dir).map_err(|e| ConfigError {
                    file: name.into(),
                    ..e
                })?,
            )
        } else {
            None
        };
        let current = match &config.current_joints {
            Some(q) if q.len() == arm.dof() && q.iter().all(|v| v.is_finite()) => q.clone(),
            Some(q) => {
                return Err(err(
                    "current_joints",
                    format!("needs {} finite values, got {}", arm.dof(), q.len()),
                ));
            }
            None => home(&arm),
        };
        Ok(Selector {
            arm,
            gripper,
            X_TE,
            current,
            scorers: config
                .heuristics
                .iter()
                .filter_map(|h| match h.step() {
                    Step::Score { scorer, weight } => Some((scorer, weight)),
                    Step::Filter(_) => None,
                })
                .collect(),
            filters: config
                .heuristics
                .iter()
                .filter_map(|h| match h.step() {
                    Step::Filter(f) => Some(f),
                    Step::Score { .. } => None,
                })
                .collect(),
            mode: config.mode,
            arm_model,
        })
    }
}
