//! Loading a gripper from a URDF (kinematics and collision geometry, urdf-rs) and a YAML
//! sidecar (grasp metadata, serde-saphyr). The sidecar format is documented with a complete
//! example in `docs/gripper-format.md`.
//!
//! Mesh collision geometry becomes its convex hull (parry3d): the closing and contact
//! queries need convex shapes, as in most grasp planners.

use crate::error::GripperError;
use crate::model::*;
use graspkit_geometry::Mesh;
use graspkit_spatial::{Pose, Rotation};
use graspkit_spatial::{PoseJson, Vec3, Xyz};
use parry3d_f64::shape::SharedShape;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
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
    pub contact_sets: BTreeMap<String, Vec<ContactSpec>>,
    /// Driven belts on links, by name.
    #[serde(default)]
    pub active_surfaces: BTreeMap<String, ActiveSurfaceSpec>,
    /// Springs on joints (flexures, passive joints), by joint name.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub springs: BTreeMap<String, SpringSpec>,
    /// The grasp planner that suits this hand by default (`sa`, `normal`, `antipodal`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<String>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SpringSpec {
    /// N·m/rad (revolute) or N/m (prismatic).
    pub stiffness: f64,
    /// Relaxed joint value, radians or metres (default 0).
    #[serde(default)]
    pub rest: f64,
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

/// Where mesh files come from: a URDF `filename` -> the mesh (or a sentence why not).
pub type MeshSource<'a> = dyn Fn(&str) -> Result<Mesh, String> + 'a;

/// Resolves URDF mesh names against the URDF's folder and `search_paths`: a plain relative
/// path against the folder; `package://PKG/REST` as `SEARCH/PKG/REST`, then `SEARCH/REST`,
/// for each search path, then the URDF's folder.
pub fn file_mesh_source(
    urdf: &Path,
    search_paths: &[PathBuf],
) -> impl Fn(&str) -> Result<Mesh, String> {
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
        match candidates.iter().find(|p| p.is_file()) {
            Some(p) => graspkit_geometry::load_mesh(p).map_err(|e| e.to_string()),
            None => Err(format!(
                "mesh '{name}' not found (looked for {})",
                candidates
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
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
    let urdf_text = std::fs::read_to_string(urdf)
        .map_err(|e| GripperError::new(&urdf_name, "file", e.to_string()))?;
    let sidecar_text = std::fs::read_to_string(sidecar)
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
    let robot = urdf_rs::read_from_string(urdf_text)
        .map_err(|e| GripperError::new(urdf_name, "URDF", e.to_string()))?;
    let side = parse_sidecar(sidecar_name, sidecar_text)?;
    let link_index: HashMap<&str, usize> = robot
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.as_str(), i))
        .collect();
    for j in &robot.joints {
        for (role, l) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if !link_index.contains_key(l.as_str()) {
                return Err(GripperError::new(
                    urdf_name,
                    format!("joint '{}'", j.name),
                    format!("{role} link '{l}' does not exist"),
                ));
            }
        }
    }
    let root = match &side.root_link {
        Some(r) => r.clone(),
        None => {
            let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
            let roots: Vec<&str> = robot
                .links
                .iter()
                .map(|l| l.name.as_str())
                .filter(|l| !children.contains(l))
                .collect();
            match roots.as_slice() {
                [r] => r.to_string(),
                [] => {
                    return Err(GripperError::new(
                        urdf_name,
                        "links",
                        "every link is a child: the joints form a cycle",
                    ));
                }
                many => {
                    return Err(GripperError::new(
                        urdf_name,
                        "links",
                        format!(
                            "several root links ({}): name one as root_link in the sidecar",
                            many.join(", ")
                        ),
                    ));
                }
            }
        }
    };
    if !link_index.contains_key(root.as_str()) {
        return Err(GripperError::new(
            sidecar_name,
            "root_link",
            format!("no link '{root}' in {urdf_name}"),
        ));
    }
    // The subtree under the root, breadth first (iterative: a 1000-link chain is fine).
    let mut order: Vec<String> = vec![root.clone()];
    let mut sub_joints = Vec::new();
    let mut seen: HashMap<String, usize> = HashMap::from([(root.clone(), 0)]);
    let mut head = 0;
    while head < order.len() {
        let parent = order[head].clone();
        head += 1;
        for j in robot.joints.iter().filter(|j| j.parent.link == parent) {
            let child = &j.child.link;
            if seen.contains_key(child) {
                return Err(GripperError::new(
                    urdf_name,
                    format!("joint '{}'", j.name),
                    format!(
                        "link '{child}' is reached twice: the joints form a cycle or give it two parents"
                    ),
                ));
            }
            seen.insert(child.clone(), order.len());
            order.push(child.clone());
            sub_joints.push(j);
        }
    }
    if order.len() > MAX_LINKS {
        return Err(GripperError::new(
            urdf_name,
            format!("link '{root}'"),
            format!(
                "{} links hang from it; a gripper is limited to {MAX_LINKS}",
                order.len()
            ),
        ));
    }
    let mut links = Vec::with_capacity(order.len());
    for name in &order {
        let l = &robot.links[link_index[name.as_str()]];
        let mut collision = Vec::new();
        for (k, c) in l.collision.iter().enumerate() {
            let el = || format!("link '{}', collision {k}", l.name);
            let X_LC = urdf_pose(&c.origin);
            let (X_CS, shape) = match &c.geometry {
                urdf_rs::Geometry::Box { size } => (
                    Pose::IDENTITY,
                    SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
                ),
                urdf_rs::Geometry::Sphere { radius } => {
                    (Pose::IDENTITY, SharedShape::ball(*radius))
                }
                // URDF cylinders and capsules lie along z; parry's along y.
                urdf_rs::Geometry::Cylinder { radius, length } => {
                    (y_to_z(), SharedShape::cylinder(length / 2.0, *radius))
                }
                urdf_rs::Geometry::Capsule { radius, length } => {
                    (y_to_z(), SharedShape::capsule_y(length / 2.0, *radius))
                }
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    let mesh =
                        meshes(filename).map_err(|m| GripperError::new(urdf_name, el(), m))?;
                    let s = scale
                        .as_ref()
                        .map_or(Vec3::ONE, |s| Vec3::new(s[0], s[1], s[2]));
                    let points: Vec<Vec3> = mesh.vertices().iter().map(|v| *v * s).collect();
                    let hull = SharedShape::convex_hull(&points).ok_or_else(|| {
                        GripperError::new(
                            urdf_name,
                            el(),
                            format!("mesh '{filename}' is flat: no convex hull"),
                        )
                    })?;
                    (Pose::IDENTITY, hull)
                }
            };
            let dims_ok = match &c.geometry {
                urdf_rs::Geometry::Box { size } => size.iter().all(|x| x.is_finite() && *x > 0.0),
                urdf_rs::Geometry::Sphere { radius } => radius.is_finite() && *radius > 0.0,
                urdf_rs::Geometry::Cylinder { radius, length }
                | urdf_rs::Geometry::Capsule { radius, length } => {
                    radius.is_finite() && *radius > 0.0 && length.is_finite() && *length >= 0.0
                }
                urdf_rs::Geometry::Mesh { .. } => true,
            };
            if !dims_ok || !X_LC.is_finite() {
                return Err(GripperError::new(
                    urdf_name,
                    el(),
                    "dimensions must be positive finite numbers and the origin finite",
                ));
            }
            collision.push(Collision {
                X_LS: X_LC * X_CS,
                shape,
            });
        }
        links.push(Link {
            name: l.name.clone(),
            collision,
        });
    }
    let joint_names: Vec<&str> = sub_joints.iter().map(|j| j.name.as_str()).collect();
    let mut joints = Vec::with_capacity(sub_joints.len());
    for j in &sub_joints {
        let el = || format!("joint '{}'", j.name);
        let kind = match &j.joint_type {
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            urdf_rs::JointType::Fixed => JointKind::Fixed,
            other => {
                return Err(GripperError::new(
                    urdf_name,
                    el(),
                    format!(
                        "unsupported joint type {other:?}: grippers use revolute, continuous, prismatic or fixed joints"
                    ),
                ));
            }
        };
        let (lower, upper) = match j.joint_type {
            urdf_rs::JointType::Continuous => (-std::f64::consts::PI, std::f64::consts::PI),
            urdf_rs::JointType::Fixed => (0.0, 0.0),
            _ => (j.limit.lower, j.limit.upper),
        };
        let a = Vec3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
        let axis = if kind == JointKind::Fixed {
            Vec3::Z
        } else if a.length() > 1e-9 && a.is_finite() {
            a.normalize()
        } else {
            return Err(GripperError::new(
                urdf_name,
                el(),
                "the axis must be a non-zero finite vector",
            ));
        };
        let mimic = match &j.mimic {
            None => None,
            Some(m) => {
                let master = joint_names
                    .iter()
                    .position(|n| *n == m.joint)
                    .ok_or_else(|| {
                        GripperError::new(
                            urdf_name,
                            el(),
                            format!("mimic refers to joint '{}', which does not exist", m.joint),
                        )
                    })?;
                Some(Mimic {
                    joint: master,
                    multiplier: m.multiplier.unwrap_or(1.0),
                    offset: m.offset.unwrap_or(0.0),
                })
            }
        };
        // URDF writes effort="0" for "not given"; a NaN is a typo worth reporting.
        let effort = match j.limit.effort {
            e if e.is_nan() || e < 0.0 => {
                return Err(GripperError::new(
                    urdf_name,
                    el(),
                    format!("limit effort must be a number >= 0, got {e}"),
                ));
            }
            e if e > 0.0 && kind != JointKind::Fixed => Some(e),
            _ => None,
        };
        joints.push(Joint {
            name: j.name.clone(),
            kind,
            parent: seen[&j.parent.link],
            child: seen[&j.child.link],
            X_PJ: urdf_pose(&j.origin),
            axis,
            lower,
            upper,
            mimic,
            closing_velocity: 0.0,
            keeps_closing: false,
            effort,
            spring: None,
        });
    }
    let names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
    let joint_index = |name: &str, at: &str| -> Result<usize, GripperError> {
        names.iter().position(|j| j == name).ok_or_else(|| {
            GripperError::new(
                sidecar_name,
                at.to_string(),
                format!("no joint '{name}' under '{root}' in {urdf_name}"),
            )
        })
    };
    for (name, v) in &side.closing {
        let j = joint_index(name, &format!("closing.{name}"))?;
        if !v.is_finite() {
            return Err(GripperError::new(
                sidecar_name,
                format!("closing.{name}"),
                "must be a finite number",
            ));
        }
        joints[j].closing_velocity = *v;
    }
    for name in &side.keeps_closing {
        let j = joint_index(name, &format!("keeps_closing.{name}"))?;
        if joints[j].mimic.is_none() {
            return Err(GripperError::new(
                sidecar_name,
                format!("keeps_closing.{name}"),
                "only a mimic joint can keep closing on its own",
            ));
        }
        joints[j].keeps_closing = true;
    }
    for (name, sp) in &side.springs {
        let j = joint_index(name, &format!("springs.{name}"))?;
        joints[j].spring = Some(JointSpring {
            stiffness: sp.stiffness,
            rest: sp.rest,
        });
    }
    let dof = joints.len();
    let eigengrasps = match &side.eigengrasps {
        None => Eigengrasps {
            mean: joints.iter().map(|j| 0.5 * (j.lower + j.upper)).collect(),
            basis: vec![],
            bounds: vec![],
        },
        Some(spec) => {
            let mut mean: Vec<f64> = joints.iter().map(|j| 0.5 * (j.lower + j.upper)).collect();
            for (name, v) in &spec.mean {
                mean[joint_index(name, &format!("eigengrasps.mean.{name}"))?] = *v;
            }
            let mut basis = Vec::new();
            for (i, e) in spec.basis.iter().enumerate() {
                let mut row = vec![0.0; dof];
                for (name, v) in e {
                    row[joint_index(name, &format!("eigengrasps.basis[{i}].{name}"))?] = *v;
                }
                basis.push(row);
            }
            let bounds = spec.bounds.iter().map(|b| (b[0], b[1])).collect();
            Eigengrasps {
                mean,
                basis,
                bounds,
            }
        }
    };
    let mut contact_sets = Vec::new();
    for (set, specs) in &side.contact_sets {
        let mut contacts = Vec::new();
        for (i, c) in specs.iter().enumerate() {
            let at = format!("contact_sets.{set}[{i}]");
            let link = *seen.get(&c.link).ok_or_else(|| {
                GripperError::new(
                    sidecar_name,
                    format!("{at}.link"),
                    format!("no link '{}' under '{root}' in {urdf_name}", c.link),
                )
            })?;
            let n = Vec3::from(c.normal);
            if !(c.point.is_finite() && n.is_finite() && n.length() > 1e-9) {
                return Err(GripperError::new(
                    sidecar_name,
                    at,
                    "point must be finite and normal non-zero",
                ));
            }
            contacts.push(VirtualContact {
                link,
                p_L: c.point.into(),
                n_L: n.normalize(),
            });
        }
        contact_sets.push(ContactSet {
            name: set.clone(),
            contacts,
        });
    }
    let X_EG = Pose::try_from(side.grasp_frame).map_err(|e| {
        GripperError::new(
            sidecar_name,
            format!("grasp_frame.{}", e.field()),
            e.problem(),
        )
    })?;
    let mut surfaces = Vec::new();
    for (name, a) in &side.active_surfaces {
        let at = format!("active_surfaces.{name}");
        let link = *seen.get(&a.link).ok_or_else(|| {
            GripperError::new(
                sidecar_name,
                format!("{at}.link"),
                format!("no link '{}' under '{root}' in {urdf_name}", a.link),
            )
        })?;
        let (n, d) = (Vec3::from(a.normal), Vec3::from(a.drive));
        if !(n.length() > 1e-9 && d.length() > 1e-9 && n.is_finite() && d.is_finite()) {
            return Err(GripperError::new(
                sidecar_name,
                at,
                "normal and drive must be non-zero",
            ));
        }
        surfaces.push(ActiveSurface {
            name: name.clone(),
            link,
            p_L: a.center.into(),
            n_L: n.normalize(),
            drive_L: d.normalize(),
            length: a.length,
            width: a.width,
        });
    }
    Gripper::new(
        urdf_name,
        &side.name,
        links,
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
    .map_err(|e| GripperError::new(sidecar_name, e.element, e.message))
}

fn urdf_pose(p: &urdf_rs::Pose) -> Pose {
    let [r, pi, y] = p.rpy.0;
    // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z: R = Rz Ry Rx.
    let rot = Rotation::from_euler(glam_euler(), y, pi, r);
    Pose::from_parts(Vec3::new(p.xyz[0], p.xyz[1], p.xyz[2]), rot)
}

fn glam_euler() -> graspkit_spatial::EulerRot {
    graspkit_spatial::EulerRot::ZYX
}

/// Rotation taking parry's y-axis shapes onto URDF's z axis.
fn y_to_z() -> Pose {
    Pose::from_rotation(Rotation::from_axis_angle(
        Vec3::X,
        std::f64::consts::FRAC_PI_2,
    ))
}
