//! One grasp by hand (`graspkit grasp eval`): the grasp pose file, posing and closing the
//! hand on an object, its contacts and quality, and the scene export for a viewer.

use crate::error::{Error, Result, read_text, write_file};
use crate::gripper::{GripperRef, resolve_gripper};
use crate::mesh::{load_mesh, positive};
use crate::object::{object_name, prepare_object};
use crate::quality::check_friction;
use graspkit_geometry::{MeshQuery, validate};
use graspkit_gripper::Gripper;
use graspkit_mechanics::{GraspEvaluation, evaluate_grasp};
use graspkit_planner::PlanObject;
use graspkit_spatial::{Pose, PoseJson, QuatXyzw, Xyz};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A grasp pose file: `X_OG` (the grasp frame G in the object frame O) and joint values by
/// name (radians or metres; joints not named start at the open posture).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspPoseFile {
    pub position: Xyz,
    pub orientation: QuatXyzw,
    #[serde(default)]
    pub joints: BTreeMap<String, f64>,
}

impl GraspPoseFile {
    /// Reads the file; errors name it and the field.
    pub fn read(path: &Path) -> Result<GraspPoseFile> {
        let text = read_text(path)?;
        serde_json::from_str(&text)
            .map_err(|e| Error::bad_input(format!("{}: {e}", path.display())))
    }

    /// `X_OG` and the full joint vector of `g` (unnamed joints open, all clamped to their
    /// limits); `name` (the file) prefixes errors.
    pub fn resolve(&self, name: &str, g: &Gripper) -> Result<(Pose, Vec<f64>)> {
        let X_OG = Pose::try_from(PoseJson {
            position: self.position,
            orientation: self.orientation,
        })
        .map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
        Ok((X_OG, joint_values(name, g, &self.joints)?))
    }
}

/// Where a request's grasp comes from: a [`GraspPoseFile`] on disk (JSON: a string, the
/// path) or the pose itself (JSON: the file's object, `{position, orientation, joints}`).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum GraspPoseSource {
    File(PathBuf),
    Given(GraspPoseFile),
}

impl GraspPoseSource {
    /// `X_OG` and the full joint vector of `g`, as [`GraspPoseFile::resolve`]; `field` (the
    /// request's field) names a given pose in errors, a file names itself.
    pub fn resolve(&self, field: &str, g: &Gripper) -> Result<(Pose, Vec<f64>)> {
        match self {
            GraspPoseSource::File(path) => read_grasp_pose(path, g),
            GraspPoseSource::Given(pose) => pose.resolve(field, g),
        }
    }

    /// The file's path, or `field` for a given pose: what an error about the grasp names.
    pub fn name(&self, field: &str) -> String {
        match self {
            GraspPoseSource::File(path) => path.display().to_string(),
            GraspPoseSource::Given(_) => field.to_string(),
        }
    }
}

impl From<PathBuf> for GraspPoseSource {
    fn from(path: PathBuf) -> GraspPoseSource {
        GraspPoseSource::File(path)
    }
}

// Written by hand rather than `#[serde(untagged)]`: untagged reports only "did not match any
// variant", and a mistyped field of a given pose must be named.
impl<'de> Deserialize<'de> for GraspPoseSource {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Source;
        impl<'de> serde::de::Visitor<'de> for Source {
            type Value = GraspPoseSource;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a grasp pose file's path or {position, orientation, joints}")
            }
            fn visit_str<E: serde::de::Error>(
                self,
                v: &str,
            ) -> std::result::Result<Self::Value, E> {
                Ok(GraspPoseSource::File(PathBuf::from(v)))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> std::result::Result<Self::Value, A::Error> {
                let d = serde::de::value::MapAccessDeserializer::new(map);
                GraspPoseFile::deserialize(d).map(GraspPoseSource::Given)
            }
        }
        d.deserialize_any(Source)
    }
}

/// The full joint vector of `g` from values by joint name (radians or metres): unnamed
/// joints open, all clamped to their limits; `name` prefixes errors (an unknown joint
/// lists the known ones).
pub fn joint_values(name: &str, g: &Gripper, joints: &BTreeMap<String, f64>) -> Result<Vec<f64>> {
    let mut q = g.open_posture();
    for (joint, value) in joints {
        let j = g.joint_index(joint).ok_or_else(|| {
            let known: Vec<_> = g.joints().iter().map(|j| j.name.as_str()).collect();
            Error::bad_input(format!(
                "{name}: joints.{joint}: no such joint in {} (joints: {})",
                g.name(),
                known.join(", ")
            ))
        })?;
        if !value.is_finite() {
            return Err(Error::bad_input(format!(
                "{name}: joints.{joint}: value must be finite"
            )));
        }
        q[j] = *value;
    }
    g.clamp(&mut q);
    Ok(q)
}

/// Reads a grasp pose file for `g`.
pub fn read_grasp_pose(path: &Path, g: &Gripper) -> Result<(Pose, Vec<f64>)> {
    GraspPoseFile::read(path)?.resolve(&path.display().to_string(), g)
}

/// `graspkit grasp eval`: a gripper posed on an object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalRequest {
    pub object: PathBuf,
    pub scale: f64,
    pub gripper: GripperRef,
    /// A [`GraspPoseFile`].
    pub pose: PathBuf,
    /// Close the hand from the given joints until its links touch.
    pub close: bool,
    /// First move along +z of G until 0.5 mm from the object, at most this far (metres).
    pub approach: Option<f64>,
    /// Obstacle meshes in O (scaled like the object).
    pub obstacles: Vec<PathBuf>,
    /// Write the scene here: `.glb` or `.obj`.
    pub export: Option<PathBuf>,
    pub mu: f64,
    pub edges: usize,
}

/// A contact in O: the point, the normal into the object, the link.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactReport {
    pub link: String,
    pub point: Xyz,
    pub normal: Xyz,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct QualitySummary {
    pub epsilon: f64,
    pub volume: f64,
    pub force_closure: bool,
}

/// What the hand did at the pose.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EvalReport {
    pub contacts: Vec<ContactReport>,
    pub quality: QualitySummary,
    /// Final joint values by name.
    pub joints: BTreeMap<String, f64>,
    /// Links penetrating the object.
    pub collision: Vec<String>,
    pub self_collision: Vec<[String; 2]>,
    pub obstacle_collision: Vec<String>,
    /// The final `X_OG` (after the approach).
    pub pose: PoseJson,
    /// How far the approach moved the hand, metres.
    pub approach_distance: Option<f64>,
    #[serde(skip)]
    pub warnings: Vec<String>,
    /// The scene file written, if any.
    #[serde(skip)]
    pub exported: Option<PathBuf>,
    /// Whether obstacles were given (the table then lists those hit).
    #[serde(skip)]
    pub obstacles_checked: bool,
}

/// The scene file format `path` asks for (by extension).
fn scene_bytes(path: &Path, scene: &graspkit_scene::GraspScene) -> Result<Vec<u8>> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("glb") => Ok(scene.to_glb()),
        Some("obj") => Ok(scene.to_obj().into_bytes()),
        _ => Err(Error::bad_input(format!(
            "{}: --export needs a .glb or .obj file name",
            path.display()
        ))),
    }
}

/// `graspkit grasp eval`.
pub fn evaluate_pose(req: &EvalRequest) -> Result<EvalReport> {
    let g = resolve_gripper(&req.gripper)?;
    positive("scale", req.scale)?;
    check_friction(req.mu, req.edges)?;
    let (X_OG, q) = read_grasp_pose(&req.pose, &g)?;
    let object = prepare_object(&req.object, req.scale, &object_name(&req.object))?;
    if let Some(d) = req.approach
        && !(d.is_finite() && d >= 0.0)
    {
        return Err(Error::bad_input(
            "approach distance must be a non-negative number of metres",
        ));
    }
    let (X_OG, approached) = match req.approach {
        Some(d) => {
            let ap = graspkit_mechanics::approach::approach(&g, &X_OG, &q, &object.query, d);
            (ap.X_OG, Some(ap.distance))
        }
        None => (X_OG, None),
    };
    let frame = object.frame(req.mu, req.edges);
    let r = evaluate_grasp(&g, &object.query, &frame, &X_OG, &q, req.close);
    let mut obstacles = Vec::new();
    for path in &req.obstacles {
        let m = load_mesh(path, req.scale)?;
        obstacles.push(MeshQuery::new(&m, &validate(&m)));
    }
    let hits = graspkit_mechanics::collision::links_hitting_obstacles(&g, &X_OG, &r.q, &obstacles);
    if let Some(path) = &req.export {
        let scene = graspkit_scene::GraspScene::new(&object.mesh, &g, &X_OG, &r.q, &r.contacts);
        write_file(path, &scene_bytes(path, &scene)?)?;
    }
    Ok(EvalReport {
        obstacle_collision: hits.iter().map(|&l| g.links()[l].name.clone()).collect(),
        approach_distance: approached,
        warnings: object.warnings.clone(),
        exported: req.export.clone(),
        obstacles_checked: !req.obstacles.is_empty(),
        ..eval_report(&g, &r, &X_OG)
    })
}

/// The hand `g` at `X_OG` (joints `q`, closed first when `close`) on a prepared object,
/// scored with friction `mu` and `edges` cone edges: what `grasp eval` reports without an
/// approach, obstacles or a scene file. For callers that evaluate many poses on one
/// object (the Python bindings); checks the friction model and the joint count.
pub fn evaluate_prepared(
    object: &PlanObject,
    g: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    close: bool,
    (mu, edges): (f64, usize),
) -> Result<EvalReport> {
    check_friction(mu, edges)?;
    if q.len() != g.joints().len() || q.iter().any(|v| !v.is_finite()) {
        return Err(Error::bad_input(format!(
            "{} takes {} finite joint values, got {}",
            g.name(),
            g.joints().len(),
            q.len()
        )));
    }
    let r = evaluate_grasp(g, &object.query, &object.frame(mu, edges), X_OG, q, close);
    Ok(eval_report(g, &r, X_OG))
}

/// The report of an evaluation, without approach, obstacles or warnings.
fn eval_report(g: &Gripper, r: &GraspEvaluation, X_OG: &Pose) -> EvalReport {
    let link = |l: usize| g.links()[l].name.clone();
    EvalReport {
        contacts: r
            .contacts
            .iter()
            .map(|c| ContactReport {
                link: link(c.link),
                point: c.point.into(),
                normal: c.normal.into(),
            })
            .collect(),
        quality: QualitySummary {
            epsilon: r.quality.epsilon,
            volume: r.quality.volume,
            force_closure: r.quality.force_closure,
        },
        joints: g
            .joints()
            .iter()
            .zip(&r.q)
            .map(|(j, v)| (j.name.clone(), *v))
            .collect(),
        collision: r.collision.iter().map(|&l| link(l)).collect(),
        self_collision: r
            .self_collision
            .iter()
            .map(|&(a, b)| [link(a), link(b)])
            .collect(),
        obstacle_collision: Vec::new(),
        pose: (*X_OG).into(),
        approach_distance: None,
        warnings: Vec::new(),
        exported: None,
        obstacles_checked: false,
    }
}
