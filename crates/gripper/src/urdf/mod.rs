//! Loading a gripper from a URDF (kinematics and collision geometry, urdf-rs) and a YAML
//! sidecar (grasp metadata, serde-saphyr). The sidecar format is documented with a complete
//! example in `docs/gripper-format.md`.
//!
//! Mesh collision geometry becomes its convex hull (parry3d): the closing and contact
//! queries need convex shapes, as in most grasp planners.

mod metadata;
mod tree;

use crate::error::GripperError;
use crate::model::*;
use graspkit_geometry::{Mesh, MeshError};
use graspkit_spatial::{Pose, Rotation};
use graspkit_spatial::{PoseJson, Vec3, Xyz};
use indexmap::IndexMap;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The grasp metadata that URDF cannot express.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    pub name: String,
    /// The link whose frame is the mount frame E (default: the URDF's root). Links outside
    /// its subtree (an arm, say) are ignored.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub root_link: Option<String>,
    /// `X_EG`: the grasp frame in the root link frame.
    pub grasp_frame: PoseJson,
    /// Closing velocity per actuated joint (joints not named do not move when closing).
    #[serde(default)]
    pub closing: BTreeMap<String, f64>,
    /// Mimic joints that close on alone after a link they do not move is blocked
    /// (underactuated fingers).
    #[serde(default)]
    pub keeps_closing: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eigengrasps: Option<EigengraspSpec>,
    #[serde(default)]
    pub contact_sets: IndexMap<String, Vec<ContactSpec>>,
    /// Driven belts on links, by name.
    #[serde(default)]
    pub active_surfaces: IndexMap<String, ActiveSurfaceSpec>,
    /// Springs on joints (flexures, passive joints), by joint name.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub springs: BTreeMap<String, SpringSpec>,
    /// The grasp planner that suits this hand by default (`sa`, `normal`, `antipodal`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<String>,
    /// How the hand closes in a pick (`free` by default, or `on_support`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closing_mode: Option<crate::model::ClosingMode>,
    /// The cable of a tendon-driven hand (FROG).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tendon: Option<TendonSpec>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TendonSpec {
    /// Metres.
    pub spool_radius: f64,
    /// N.
    pub max_tension: f64,
    /// The sliding guide's capstan friction (default: none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<FrictionSpec>,
    /// Anchor first, the exit toward the spool last.
    pub route: Vec<RouteSpec>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionSpec {
    pub mu: f64,
    /// Wrap angle, radians.
    pub wrap: f64,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RouteSpec {
    pub link: String,
    /// Link frame, metres.
    pub point: Xyz,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BackstopSpec {
    /// Below this joint value (rad) the stop engages.
    pub angle: f64,
    /// Added stiffness, N·m/rad.
    pub stiffness: f64,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SpringSpec {
    /// N·m/rad (revolute) or N/m (prismatic).
    pub stiffness: f64,
    /// Relaxed joint value, radians or metres (default 0).
    #[serde(default)]
    pub rest: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backstop: Option<BackstopSpec>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ActiveSurfaceSpec {
    pub link: String,
    /// Centre of the belt's contact side, link frame, metres.
    pub center: Xyz,
    /// Outward unit normal, link frame.
    pub normal: Xyz,
    /// Direction the contact side moves at positive speed, link frame (unit, ⟂ normal).
    pub drive: Xyz,
    pub length: f64,
    pub width: f64,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EigengraspSpec {
    /// Mean posture per joint name (joints not named: the middle of their limits).
    pub mean: BTreeMap<String, f64>,
    /// Each eigengrasp as joint name -> weight (joints not named: 0).
    pub basis: Vec<BTreeMap<String, f64>>,
    pub bounds: Vec<[f64; 2]>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    pub link: String,
    pub point: Xyz,
    pub normal: Xyz,
}

/// Most links a gripper may have: hands have tens; thousands means a wrong root link or a
/// hostile file, and every query's cost grows with the link count.
pub const MAX_LINKS: usize = 256;

/// Where mesh files come from: a URDF `filename` -> the mesh, or why not (a missing file is
/// a [`MeshError::Io`] naming the places looked in).
pub type MeshSource<'a> = dyn Fn(&str) -> Result<Mesh, MeshError> + 'a;

/// Resolves URDF mesh names against the URDF's folder and `search_paths`: a plain relative
/// path against the folder; `package://PKG/REST` as `SEARCH/PKG/REST`, then `SEARCH/REST`,
/// for each search path, then the URDF's folder.
pub fn file_mesh_source(
    urdf: &Path,
    search_paths: &[PathBuf],
) -> impl Fn(&str) -> Result<Mesh, MeshError> {
    let dir = urdf.parent().map(Path::to_path_buf).unwrap_or_default();
    let search: Vec<PathBuf> = search_paths.to_vec();
    move |name: &str| {
        let candidates: Vec<PathBuf> = if let Some(rest) = name.strip_prefix("package://") {
            let tail = rest.split_once('/').map(|(_, t)| t).unwrap_or(rest);
            search
                .iter()
                .flat_map(|s| [s.join(rest), s.join(tail)])
                .chain([dir.join(rest), dir.join(tail)])
                .collect()
        } else if let Some(abs) = name.strip_prefix("file://") {
            vec![PathBuf::from(abs)]
        } else {
            vec![dir.join(name)]
        };
        match candidates.iter().find(|p| p.exists()) {
            Some(p) => graspkit_geometry::load_mesh(p),
            None => Err(MeshError::Io {
                path: name.to_string(),
                message: format!(
                    "mesh not found (looked for {})",
                    candidates
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }),
        }
    }
}

/// Reads a URDF file and its sidecar file.
pub fn load_gripper_files(
    urdf: &Path,
    sidecar: &Path,
    search_paths: &[PathBuf],
) -> Result<Gripper, GripperError> {
    let urdf_name = urdf.display().to_string();
    let sidecar_name = sidecar.display().to_string();
    let urdf_text = graspkit_files::read_to_string(urdf)
        .map_err(|e| GripperError::new(&urdf_name, "file", e.to_string()))?;
    let sidecar_text = graspkit_files::read_to_string(sidecar)
        .map_err(|e| GripperError::new(&sidecar_name, "file", e.to_string()))?;
    let meshes = file_mesh_source(urdf, search_paths);
    gripper_from_urdf(
        &urdf_name,
        &urdf_text,
        &sidecar_name,
        &sidecar_text,
        &meshes,
    )
}

/// Parses the sidecar YAML; errors carry the YAML location.
pub fn parse_sidecar(name: &str, text: &str) -> Result<Sidecar, GripperError> {
    serde_saphyr::from_str(text).map_err(|e| GripperError::new(name, "YAML", e.to_string()))
}

/// Builds a gripper from URDF text and sidecar text. `urdf_name` and `sidecar_name` appear
/// in errors; `meshes` loads the mesh files the URDF names.
pub fn gripper_from_urdf(
    urdf_name: &str,
    urdf_text: &str,
    sidecar_name: &str,
    sidecar_text: &str,
    meshes: &MeshSource<'_>,
) -> Result<Gripper, GripperError> {
    graspkit_files::check_xml_depth(urdf_text, graspkit_files::MAX_XML_DEPTH)
        .map_err(|e| GripperError::new(urdf_name, "URDF", e.to_string()))?;
    let robot = urdf_rs::read_from_string(urdf_text)
        .map_err(|e| GripperError::new(urdf_name, "URDF", e.to_string()))?;
    let side = parse_sidecar(sidecar_name, sidecar_text)?;
    let tree = tree::read_tree(
        urdf_name,
        &robot,
        side.root_link.as_deref(),
        sidecar_name,
        meshes,
    )?;
    let names = metadata::Names {
        urdf: urdf_name,
        sidecar: sidecar_name,
        root: &tree.root,
    };
    let mut joints = tree.joints;
    metadata::joint_metadata(&side, &mut joints, &names)?;
    let eigengrasps = metadata::eigengrasps(&side, &joints, &names)?;
    let contact_sets = metadata::contact_sets(&side, &tree.index, &names)?;
    let surfaces = metadata::active_surfaces(&side, &tree.index, &names)?;
    let tendon = metadata::tendon(&side, &tree.index, &names)?;
    let X_EG = Pose::try_from(side.grasp_frame).map_err(|e| {
        GripperError::new(
            sidecar_name,
            format!("grasp_frame.{}", e.field()),
            e.problem(),
        )
    })?;
    Gripper::new(
        urdf_name,
        &side.name,
        tree.links,
        joints,
        X_EG,
        eigengrasps,
        contact_sets,
    )?
    .with_active_surfaces(surfaces)
    .map(|g| match &side.planner {
        Some(p) => g.with_planner(p),
        None => g,
    })
    .map(|g| g.with_closing_mode(side.closing_mode.unwrap_or_default()))
    .and_then(|g| match tendon {
        Some(t) => g.with_tendon(t),
        None => Ok(g),
    })
    .map_err(|e| GripperError::new(sidecar_name, e.element, e.message))
}

pub(crate) fn urdf_pose(p: &urdf_rs::Pose) -> Pose {
    graspkit_spatial::pose_from_xyz_rpy(p.xyz.0, p.rpy.0)
}

/// Rotation taking parry's y-axis shapes onto URDF's z axis.
pub(crate) fn y_to_z() -> Pose {
    Pose::from_rotation(Rotation::from_axis_angle(
        Vec3::X,
        std::f64::consts::FRAC_PI_2,
    ))
}
