//! The kinematic tree of a URDF under the gripper's root link: its links with their
//! collision shapes and its joints, in breadth-first order (parents first).

use super::{MAX_LINKS, MeshSource, urdf_pose, y_to_z};
use crate::error::GripperError;
use crate::model::{Collision, Joint, JointKind, Link, Mimic};
use graspkit_spatial::{MAX_COORDINATE, Pose, Vec3};
use parry3d_f64::shape::SharedShape;
use std::collections::HashMap;

/// The links and joints under the root.
pub(super) struct Tree {
    pub root: String,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    /// Link name → index in `links`.
    pub index: HashMap<String, usize>,
}

/// Reads the tree under `root_link` (default: the URDF's single root); errors name the
/// URDF (`urdf`), or the sidecar (`sidecar`) for a root it names that does not exist.
pub(super) fn read_tree(
    urdf: &str,
    robot: &urdf_rs::Robot,
    root_link: Option<&str>,
    sidecar: &str,
    meshes: &MeshSource<'_>,
) -> Result<Tree, GripperError> {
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
                    urdf,
                    format!("joint '{}'", j.name),
                    format!("{role} link '{l}' does not exist"),
                ));
            }
        }
    }
    let root = match root_link {
        Some(r) => r.to_string(),
        None => find_root(urdf, robot)?,
    };
    if !link_index.contains_key(root.as_str()) {
        return Err(GripperError::new(
            sidecar,
            "root_link",
            format!("no link '{root}' in {urdf}"),
        ));
    }
    let (order, sub_joints, index) = subtree(urdf, robot, &root)?;
    let mut links = Vec::with_capacity(order.len());
    for name in &order {
        links.push(link(urdf, &robot.links[link_index[name.as_str()]], meshes)?);
    }
    let joint_names: Vec<&str> = sub_joints.iter().map(|j| j.name.as_str()).collect();
    let joints = sub_joints
        .iter()
        .map(|j| joint(urdf, j, &joint_names, &index))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Tree {
        root,
        links,
        joints,
        index,
    })
}

/// The one link that is no joint's child.
fn find_root(urdf: &str, robot: &urdf_rs::Robot) -> Result<String, GripperError> {
    let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|l| !children.contains(l))
        .collect();
    match roots.as_slice() {
        [r] => Ok(r.to_string()),
        [] => Err(GripperError::new(
            urdf,
            "links",
            "every link is a child: the joints form a cycle",
        )),
        many => Err(GripperError::new(
            urdf,
            "links",
            format!(
                "several root links ({}): name one as root_link in the sidecar",
                many.join(", ")
            ),
        )),
    }
}

/// The links under `root` breadth first (iterative: a 1000-link chain is fine), the joints
/// in the same order, and each link's index.
#[allow(clippy::type_complexity)]
fn subtree<'r>(
    urdf: &str,
    robot: &'r urdf_rs::Robot,
    root: &str,
) -> Result<(Vec<String>, Vec<&'r urdf_rs::Joint>, HashMap<String, usize>), GripperError> {
    let mut order: Vec<String> = vec![root.to_string()];
    let mut sub_joints = Vec::new();
    let mut seen: HashMap<String, usize> = HashMap::from([(root.to_string(), 0)]);
    let mut head = 0;
    while head < order.len() {
        let parent = order[head].clone();
        head += 1;
        for j in robot.joints.iter().filter(|j| j.parent.link == parent) {
            let child = &j.child.link;
            if seen.contains_key(child) {
                return Err(GripperError::new(
                    urdf,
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
            urdf,
            format!("link '{root}'"),
            format!(
                "{} links hang from it; a gripper is limited to {MAX_LINKS}",
                order.len()
            ),
        ));
    }
    Ok(
        file_order(robot, root, order, sub_joints).unwrap_or_else(|(order, joints)| {
            let index = order
                .iter()
                .enumerate()
                .map(|(i, l)| (l.clone(), i))
                .collect();
            (order, joints, index)
        }),
    )
}

/// The subtree's links (root first) and joints in the URDF file's order, when every joint's
/// parent is the root or an earlier joint's child — so that a description keeps the order
/// its author (or `gripper export`) wrote; otherwise `Err` with the breadth-first order.
#[allow(clippy::type_complexity)]
fn file_order<'r>(
    robot: &'r urdf_rs::Robot,
    root: &str,
    bfs: Vec<String>,
    bfs_joints: Vec<&'r urdf_rs::Joint>,
) -> Result<
    (Vec<String>, Vec<&'r urdf_rs::Joint>, HashMap<String, usize>),
    (Vec<String>, Vec<&'r urdf_rs::Joint>),
> {
    let in_tree: std::collections::HashSet<&str> = bfs.iter().map(String::as_str).collect();
    let joints: Vec<&urdf_rs::Joint> = robot
        .joints
        .iter()
        .filter(|j| {
            in_tree.contains(j.child.link.as_str()) && in_tree.contains(j.parent.link.as_str())
        })
        .collect();
    let mut placed: std::collections::HashSet<&str> = [root].into();
    for j in &joints {
        if !placed.contains(j.parent.link.as_str()) {
            return Err((bfs, bfs_joints));
        }
        placed.insert(j.child.link.as_str());
    }
    let mut order = vec![root.to_string()];
    order.extend(
        robot
            .links
            .iter()
            .map(|l| l.name.clone())
            .filter(|l| l != root && in_tree.contains(l.as_str())),
    );
    let index = order
        .iter()
        .enumerate()
        .map(|(i, l)| (l.clone(), i))
        .collect();
    Ok((order, joints, index))
}

/// A link with its collision shapes (meshes as their convex hulls).
fn link(urdf: &str, l: &urdf_rs::Link, meshes: &MeshSource<'_>) -> Result<Link, GripperError> {
    let mut collision = Vec::new();
    for (k, c) in l.collision.iter().enumerate() {
        let el = || format!("link '{}', collision {k}", l.name);
        let X_LC = urdf_pose(&c.origin);
        if !dimensions_ok(&c.geometry) || !bounded(&X_LC) {
            return Err(GripperError::new(
                urdf,
                el(),
                format!(
                    "dimensions must be positive numbers up to {MAX_COORDINATE} m and the origin within {MAX_COORDINATE} m"
                ),
            ));
        }
        let (X_CS, shape) = shape(&c.geometry, meshes).map_err(|e| match e {
            ShapeError::Mesh(m) => GripperError::mesh(urdf, el(), m),
            ShapeError::Flat(m) => GripperError::new(urdf, el(), m),
        })?;
        collision.push(Collision {
            X_LS: X_LC * X_CS,
            shape,
        });
    }
    Ok(Link {
        name: l.name.clone(),
        collision,
    })
}

/// A finite origin within [`MAX_COORDINATE`] of its parent frame: 1e308 passed the
/// finite check and overflowed every later product.
fn bounded(X: &Pose) -> bool {
    X.is_finite() && X.translation.abs().max_element() <= MAX_COORDINATE
}

/// Positive sizes up to [`MAX_COORDINATE`] (a mesh's are checked when its hull is built).
fn dimensions_ok(g: &urdf_rs::Geometry) -> bool {
    let size = |x: f64| x.is_finite() && x > 0.0 && x <= MAX_COORDINATE;
    match g {
        urdf_rs::Geometry::Box { size: s } => s.iter().all(|&x| size(x)),
        urdf_rs::Geometry::Sphere { radius } => size(*radius),
        urdf_rs::Geometry::Cylinder { radius, length }
        | urdf_rs::Geometry::Capsule { radius, length } => {
            size(*radius) && (*length == 0.0 || size(*length))
        }
        urdf_rs::Geometry::Mesh { .. } => true,
    }
}

/// Why a URDF geometry has no shape: its mesh could not be had, or it is flat.
enum ShapeError {
    Mesh(graspkit_geometry::MeshError),
    Flat(String),
}

/// The parry shape of a URDF geometry and its pose in the collision frame.
fn shape(
    g: &urdf_rs::Geometry,
    meshes: &MeshSource<'_>,
) -> Result<(Pose, SharedShape), ShapeError> {
    Ok(match g {
        urdf_rs::Geometry::Box { size } => (
            Pose::IDENTITY,
            SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
        ),
        urdf_rs::Geometry::Sphere { radius } => (Pose::IDENTITY, SharedShape::ball(*radius)),
        // URDF cylinders and capsules lie along z; parry's along y.
        urdf_rs::Geometry::Cylinder { radius, length } => {
            (y_to_z(), SharedShape::cylinder(length / 2.0, *radius))
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            (y_to_z(), SharedShape::capsule_y(length / 2.0, *radius))
        }
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let mesh = meshes(filename).map_err(ShapeError::Mesh)?;
            let s = scale
                .as_ref()
                .map_or(Vec3::ONE, |s| Vec3::new(s[0], s[1], s[2]));
            let points: Vec<Vec3> = mesh.vertices().iter().map(|v| *v * s).collect();
            let hull = SharedShape::convex_hull(&points).ok_or_else(|| {
                ShapeError::Flat(format!("mesh '{filename}' is flat: no convex hull"))
            })?;
            (Pose::IDENTITY, hull)
        }
    })
}

/// A joint: its kind, limits, axis, mimic coupling (by index among `joint_names`) and
/// effort; the parent and child by their index in `index`.
fn joint(
    urdf: &str,
    j: &urdf_rs::Joint,
    joint_names: &[&str],
    index: &HashMap<String, usize>,
) -> Result<Joint, GripperError> {
    let el = || format!("joint '{}'", j.name);
    let kind = match &j.joint_type {
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        other => {
            return Err(GripperError::new(
                urdf,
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
            urdf,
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
                        urdf,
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
    let X_PJ = urdf_pose(&j.origin);
    if !bounded(&X_PJ) {
        return Err(GripperError::new(
            urdf,
            el(),
            format!("origin must be finite and within {MAX_COORDINATE} m"),
        ));
    }
    // URDF writes effort="0" for "not given"; a NaN is a typo worth reporting.
    let effort = match j.limit.effort {
        e if e.is_nan() || e < 0.0 => {
            return Err(GripperError::new(
                urdf,
                el(),
                format!("limit effort must be a number >= 0, got {e}"),
            ));
        }
        e if e > 0.0 && kind != JointKind::Fixed => Some(e),
        _ => None,
    };
    Ok(Joint {
        name: j.name.clone(),
        kind,
        parent: index[&j.parent.link],
        child: index[&j.child.link],
        X_PJ,
        axis,
        lower,
        upper,
        mimic,
        closing_velocity: 0.0,
        keeps_closing: false,
        effort,
        spring: None,
    })
}
