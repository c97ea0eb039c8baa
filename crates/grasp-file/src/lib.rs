//! The grasp file, `format: graspkit.grasps/1`: the planners write it, the database imports
//! it, selection and simulation read it. YAML and JSON hold the same structure. Poses are
//! `X_OG` (gripper grasp frame G in object frame O), metres and unit quaternions
//! `{x, y, z, w}`; contacts are in O with normals pointing into the object.
//!
//! Reading validates everything a consumer relies on (format version, unit quaternions,
//! finite numbers, unique ids) and names the file and the element on error. Writing is
//! atomic: a temporary sibling file is synced and renamed into place.

use graspkit_spatial::{PoseJson, Vec3, Xyz};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashSet};
use std::path::Path;

/// The format tag this crate reads and writes.
pub const FORMAT: &str = "graspkit.grasps/1";

/// A whole grasp file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspFile {
    pub format: String,
    pub object: ObjectInfo,
    pub gripper: GripperInfo,
    /// How the stored qualities were computed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality_model: Option<QualityModelRecord>,
    /// Best first (by epsilon).
    pub grasps: Vec<GraspRecord>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectInfo {
    pub name: String,
    /// The mesh as given to the planner (not resolved or read by this crate).
    pub mesh: String,
    /// Factor applied to the mesh's coordinates before planning.
    pub scale: f64,
    /// Centre of mass in O, metres (the torque reference of the qualities).
    pub center_of_mass: Xyz,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripperInfo {
    pub name: String,
}

/// The friction and wrench-space model behind every `quality` in the file: the file's form
/// of [`graspkit_quality::QualityModel`], which holds 1/ρ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QualityModelRecord {
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Friction cone edges per contact.
    pub edges: usize,
    /// Torque scale length rho (metres): torques are divided by it.
    pub rho: f64,
}

impl From<&graspkit_quality::QualityModel> for QualityModelRecord {
    fn from(m: &graspkit_quality::QualityModel) -> QualityModelRecord {
        QualityModelRecord {
            mu: m.mu,
            edges: m.edges,
            rho: m.rho(),
        }
    }
}

/// One stored grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspRecord {
    pub id: u64,
    /// `X_OG`.
    pub pose: PoseJson,
    /// Joint values at the grasp (radians or metres), by joint name.
    pub joints: BTreeMap<String, f64>,
    /// Parallel jaws: the opening at contact, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// Parallel jaws: the opening before closing, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pregrasp_width: Option<f64>,
    /// Other hands: the joint values before closing (the planner's pre-grasp posture; the
    /// Velvet paper's pre-grasp closure α), by joint name. The hand approaches in it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pregrasp_joints: Option<BTreeMap<String, f64>>,
    pub quality: QualityRecord,
    /// The planner's contact energy of the pre-grasp state (lower is better; unitless).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub energy: Option<f64>,
    pub contacts: Vec<ContactRecord>,
    pub planner: PlannerRecord,
    /// The physics lift test's verdict on this grasp, when one ran (`plan --validate`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift: Option<LiftRecord>,
}

/// A lift test's verdict on a grasp and the conditions it ran under.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftRecord {
    /// `held`, or why not (one of [`LiftRecord::VERDICTS`]).
    pub verdict: String,
    /// How far the object moved in the hand, metres.
    pub slip: f64,
    /// Squeeze per jaw, newtons.
    pub force: f64,
    /// Friction coefficient of the simulation.
    pub mu: f64,
}

impl LiftRecord {
    /// The verdicts a lift test gives.
    pub const VERDICTS: [&'static str; 6] = [
        "held",
        "slipped",
        "dropped",
        "closed on nothing",
        "penetrates at start",
        "hand in the support",
    ];
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QualityRecord {
    /// Ferrari–Canny L1 epsilon (unitless, torques over rho).
    pub epsilon: f64,
    /// Volume of the grasp wrench space.
    pub volume: f64,
    pub force_closure: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRecord {
    pub link: String,
    /// In O, metres.
    pub point: Xyz,
    /// Unit, in O, pointing into the object.
    pub normal: Xyz,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerRecord {
    pub name: String,
    pub seed: u64,
    pub restart: u64,
}

/// A grasp file that could not be read, parsed or validated.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {place}: {message}")]
pub struct GraspFileError {
    pub file: String,
    /// Where in the file: `grasps[3].pose.orientation`, `line 4 column 2`, `file`.
    pub place: String,
    pub message: String,
}

/// Serialisation syntax.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Syntax {
    Yaml,
    Json,
}

impl Syntax {
    pub const ALL: [Syntax; 2] = [Syntax::Yaml, Syntax::Json];

    /// From a file name: `.json` is JSON, `.yaml` / `.yml` YAML.
    pub fn from_path(path: &Path) -> Option<Syntax> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "json" => Some(Syntax::Json),
            "yaml" | "yml" => Some(Syntax::Yaml),
            _ => None,
        }
    }
}

impl GraspFile {
    /// Parses and validates `text`; `name` (the file) appears in errors. The syntax is JSON
    /// when the text starts with `{`, YAML otherwise (JSON is YAML, but JSON's own parser
    /// gives better positions).
    pub fn parse(name: &str, text: &str) -> Result<GraspFile, GraspFileError> {
        let err = |place: String, message: String| GraspFileError {
            file: name.to_string(),
            place,
            message,
        };
        let file: GraspFile = if text.trim_start().starts_with('{') {
            serde_json::from_str(text).map_err(|e| {
                err(
                    format!("line {} column {}", e.line(), e.column()),
                    e.to_string(),
                )
            })?
        } else {
            serde_saphyr::from_str(text).map_err(|e| err("YAML".into(), e.to_string()))?
        };
        file.validate()
            .map_err(|(place, message)| err(place, message))?;
        Ok(file)
    }

    /// Reads and validates a grasp file.
    pub fn read(path: &Path) -> Result<GraspFile, GraspFileError> {
        let name = path.display().to_string();
        let text = graspkit_files::read_to_string(path).map_err(|e| GraspFileError {
            file: name.clone(),
            place: "file".into(),
            message: e.to_string(),
        })?;
        GraspFile::parse(&name, &text)
    }

    /// The file as text in `syntax`.
    pub fn to_text(&self, syntax: Syntax) -> String {
        match syntax {
            // Our own plain data structures always serialise.
            Syntax::Json => {
                let mut s = serde_json::to_string_pretty(self).expect("grasp file serialises");
                s.push('\n');
                s
            }
            Syntax::Yaml => serde_saphyr::to_string(self).expect("grasp file serialises"),
        }
    }

    /// Writes the file atomically (temporary sibling, fsync, rename, fsync of the folder).
    pub fn write(&self, path: &Path, syntax: Syntax) -> std::io::Result<()> {
        graspkit_files::write_atomically(path, self.to_text(syntax).as_bytes())
    }

    /// Checks what consumers rely on; the error is (place, message).
    pub fn validate(&self) -> Result<(), (String, String)> {
        if self.format != FORMAT {
            return Err((
                "format".into(),
                format!(
                    "unknown format version '{}' (this graspkit reads '{FORMAT}')",
                    self.format
                ),
            ));
        }
        let o = &self.object;
        if !(o.scale.is_finite() && o.scale > 0.0) {
            return Err(("object.scale".into(), "must be a positive number".into()));
        }
        let com = o.center_of_mass;
        if !com.is_finite()
            || [com.x, com.y, com.z]
                .iter()
                .any(|c| c.abs() > graspkit_spatial::MAX_COORDINATE)
        {
            return Err((
                "object.center_of_mass".into(),
                format!(
                    "must be finite and within {} m of the origin",
                    graspkit_spatial::MAX_COORDINATE
                ),
            ));
        }
        if let Some(m) = &self.quality_model
            && !(m.mu.is_finite()
                && m.mu >= 0.0
                && m.edges >= 3
                && m.rho.is_finite()
                && m.rho > 0.0)
        {
            return Err((
                "quality_model".into(),
                "mu must be >= 0, edges >= 3 and rho > 0".into(),
            ));
        }
        let mut ids = HashSet::new();
        for (i, g) in self.grasps.iter().enumerate() {
            let at = |field: &str| format!("grasps[{i}]{field}");
            if !ids.insert(g.id) {
                return Err((at(".id"), format!("id {} appears twice", g.id)));
            }
            graspkit_spatial::Pose::try_from(g.pose)
                .map_err(|e| (at(&format!(".pose.{}", e.field())), e.problem()))?;
            if let Some((joint, _)) = g.joints.iter().find(|(_, v)| !v.is_finite()) {
                return Err((at(&format!(".joints.{joint}")), "must be finite".into()));
            }
            if let Some((joint, _)) = g
                .pregrasp_joints
                .iter()
                .flatten()
                .find(|(_, v)| !v.is_finite())
            {
                return Err((
                    at(&format!(".pregrasp_joints.{joint}")),
                    "must be finite".into(),
                ));
            }
            for (field, v) in [("width", g.width), ("pregrasp_width", g.pregrasp_width)] {
                if let Some(v) = v
                    && !(v.is_finite() && v >= 0.0)
                {
                    return Err((at(&format!(".{field}")), "must be a number >= 0".into()));
                }
            }
            if let Some(l) = &g.lift {
                if !LiftRecord::VERDICTS.contains(&l.verdict.as_str()) {
                    return Err((
                        at(".lift.verdict"),
                        format!("must be one of {}", LiftRecord::VERDICTS.join(", ")),
                    ));
                }
                let ok = l.slip.is_finite()
                    && l.slip >= 0.0
                    && l.force.is_finite()
                    && l.force > 0.0
                    && l.mu.is_finite()
                    && l.mu >= 0.0;
                if !ok {
                    return Err((
                        at(".lift"),
                        "slip must be >= 0 m, force > 0 N and mu >= 0".into(),
                    ));
                }
            }
            let q = &g.quality;
            if !(q.epsilon.is_finite()
                && q.epsilon >= 0.0
                && q.volume.is_finite()
                && q.volume >= 0.0)
            {
                return Err((
                    at(".quality"),
                    "epsilon and volume must be finite and >= 0".into(),
                ));
            }
            if g.energy.is_some_and(|e| !e.is_finite()) {
                return Err((at(".energy"), "must be finite".into()));
            }
            for (k, c) in g.contacts.iter().enumerate() {
                let n = Vec3::from(c.normal).length();
                if !c.point.is_finite() || (n - 1.0).abs().is_nan() || (n - 1.0).abs() >= 1e-3 {
                    return Err((
                        at(&format!(".contacts[{k}]")),
                        "point must be finite and normal a unit vector".into(),
                    ));
                }
            }
        }
        Ok(())
    }
}
