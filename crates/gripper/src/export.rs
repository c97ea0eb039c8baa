//! Writing a gripper out as URDF + sidecar + meshes, so a built-in or generated gripper can
//! be edited, viewed in ROS tools, or loaded back (`graspkit gripper export`).

use crate::error::GripperError;
use crate::model::{Gripper, JointKind};
use crate::urdf::{
    ActiveSurfaceSpec, BackstopSpec, ContactSpec, EigengraspSpec, FrictionSpec, RouteSpec, Sidecar,
    SpringSpec, TendonSpec,
};
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use parry3d_f64::shape::TypedShape;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A pose as URDF writes it: xyz and fixed-axis roll, pitch, yaw.
fn origin(p: &Pose) -> urdf_rs::Pose {
    let (xyz, rpy) = graspkit_spatial::xyz_rpy(p);
    urdf_rs::Pose {
        xyz: urdf_rs::Vec3(xyz),
        rpy: urdf_rs::Vec3(rpy),
    }
}

/// Rotation taking URDF's z-axis cylinders and capsules onto parry's y axis (the inverse
/// of the loader's).
fn z_to_y() -> Pose {
    Pose::from_rotation(Rotation::from_axis_angle(
        Vec3::X,
        -std::f64::consts::FRAC_PI_2,
    ))
}

/// Writes `DIR/NAME.urdf`, `DIR/NAME.yaml` and `DIR/meshes/*.obj` (convex hull links), each
/// atomically. Returns the URDF path. The URDF is written by urdf-rs, so names are
/// escaped as XML needs.
pub fn export_gripper(g: &Gripper, dir: &Path) -> Result<PathBuf, GripperError> {
    let err =
        |e: std::io::Error| GripperError::new(&dir.display().to_string(), "export", e.to_string());
    std::fs::create_dir_all(dir.join("meshes")).map_err(err)?;
    let mut meshes = Vec::new();
    let mut links = Vec::with_capacity(g.links.len());
    for link in &g.links {
        links.push(urdf_link(g, link, &mut meshes)?);
    }
    let robot = urdf_rs::Robot {
        name: g.name.clone(),
        links,
        joints: g.joints.iter().map(|j| urdf_joint(g, j)).collect(),
        version: None,
        materials: vec![],
    };
    let urdf = urdf_rs::write_to_string(&robot)
        .map_err(|e| GripperError::new(&g.name, "URDF", e.to_string()))?;
    for (file, mesh) in &meshes {
        let obj = graspkit_geometry::io::write_obj(mesh);
        graspkit_files::write_atomically(&dir.join(file), obj.as_bytes()).map_err(err)?;
    }
    let yaml = serde_saphyr::to_string(&sidecar(g))
        .map_err(|e| GripperError::new(&g.name, "sidecar", e.to_string()))?;
    let stem = g.name.replace(['/', '\\'], "_");
    let urdf_path = dir.join(format!("{stem}.urdf"));
    let urdf = format!("<?xml version=\"1.0\"?>\n<!-- written by graspkit -->\n{urdf}\n");
    graspkit_files::write_atomically(&urdf_path, urdf.as_bytes()).map_err(err)?;
    let header = format!("# graspkit gripper sidecar for {stem}.urdf (docs/gripper-format.md)\n");
    graspkit_files::write_atomically(
        &dir.join(format!("{stem}.yaml")),
        (header + &yaml).as_bytes(),
    )
    .map_err(err)?;
    Ok(urdf_path)
}

/// A link's collision shapes as URDF; convex hulls become OBJ meshes added to `meshes`
/// (file name relative to the export folder, and the mesh).
fn urdf_link(
    g: &Gripper,
    link: &crate::model::Link,
    meshes: &mut Vec<(String, graspkit_geometry::Mesh)>,
) -> Result<urdf_rs::Link, GripperError> {
    let el = || format!("link '{}'", link.name);
    let mut collision = Vec::new();
    for (k, c) in link.collision.iter().enumerate() {
        let (X_LC, geometry) = match c.shape.as_typed_shape() {
            TypedShape::Cuboid(b) => {
                let h = b.half_extents;
                let size = urdf_rs::Vec3([2.0 * h.x, 2.0 * h.y, 2.0 * h.z]);
                (c.X_LS, urdf_rs::Geometry::Box { size })
            }
            TypedShape::Ball(b) => (c.X_LS, urdf_rs::Geometry::Sphere { radius: b.radius }),
            TypedShape::Cylinder(cy) => (
                c.X_LS * z_to_y(),
                urdf_rs::Geometry::Cylinder {
                    radius: cy.radius,
                    length: 2.0 * cy.half_height,
                },
            ),
            TypedShape::Capsule(ca) => (
                c.X_LS * z_to_y(),
                urdf_rs::Geometry::Capsule {
                    radius: ca.radius,
                    length: ca.segment.length(),
                },
            ),
            TypedShape::ConvexPolyhedron(poly) => {
                let (v, t) = poly.to_trimesh();
                let file = format!("meshes/{}_{k}.obj", link.name.replace(['/', '\\'], "_"));
                let mesh = graspkit_geometry::Mesh::new(&file, v, t)
                    .map_err(|e| GripperError::new(&g.name, el(), e.to_string()))?;
                meshes.push((file.clone(), mesh));
                let geometry = urdf_rs::Geometry::Mesh {
                    filename: file,
                    scale: None,
                };
                (c.X_LS, geometry)
            }
            _ => {
                return Err(GripperError::new(
                    &g.name,
                    el(),
                    "a collision shape URDF cannot express",
                ));
            }
        };
        collision.push(urdf_rs::Collision {
            name: None,
            origin: origin(&X_LC),
            geometry,
        });
    }
    Ok(urdf_rs::Link {
        name: link.name.clone(),
        inertial: Default::default(),
        visual: vec![],
        collision,
    })
}

/// A joint as URDF (effort 0 when none is given, as URDF writes "not given").
fn urdf_joint(g: &Gripper, j: &crate::model::Joint) -> urdf_rs::Joint {
    let joint_type = match j.kind {
        JointKind::Revolute => urdf_rs::JointType::Revolute,
        JointKind::Prismatic => urdf_rs::JointType::Prismatic,
        JointKind::Fixed => urdf_rs::JointType::Fixed,
    };
    urdf_rs::Joint {
        name: j.name.clone(),
        joint_type,
        origin: origin(&j.X_PJ),
        parent: urdf_rs::LinkName {
            link: g.links[j.parent].name.clone(),
        },
        child: urdf_rs::LinkName {
            link: g.links[j.child].name.clone(),
        },
        axis: urdf_rs::Axis {
            xyz: urdf_rs::Vec3([j.axis.x, j.axis.y, j.axis.z]),
        },
        limit: urdf_rs::JointLimit {
            lower: j.lower,
            upper: j.upper,
            effort: j.effort.unwrap_or(0.0),
            ..Default::default()
        },
        mimic: j.mimic.map(|m| urdf_rs::Mimic {
            joint: g.joints[m.joint].name.clone(),
            multiplier: Some(m.multiplier),
            offset: Some(m.offset),
        }),
        calibration: None,
        dynamics: None,
        safety_controller: None,
    }
}

/// The grasp metadata as a sidecar.
fn sidecar(g: &Gripper) -> Sidecar {
    let by_name = |v: &[f64]| -> BTreeMap<String, f64> {
        g.joints
            .iter()
            .zip(v)
            .filter(|(_, x)| **x != 0.0)
            .map(|(j, x)| (j.name.clone(), *x))
            .collect()
    };
    Sidecar {
        name: g.name.clone(),
        root_link: Some(g.links[0].name.clone()),
        grasp_frame: g.X_EG.into(),
        planner: g.planner.clone(),
        closing_mode: (g.closing_mode != crate::model::ClosingMode::Free).then_some(g.closing_mode),
        closing: g
            .joints
            .iter()
            .filter(|j| j.mimic.is_none() && j.closing_velocity != 0.0)
            .map(|j| (j.name.clone(), j.closing_velocity))
            .collect(),
        keeps_closing: g
            .joints
            .iter()
            .filter(|j| j.keeps_closing)
            .map(|j| j.name.clone())
            .collect(),
        eigengrasps: Some(EigengraspSpec {
            mean: g
                .joints
                .iter()
                .zip(&g.eigengrasps.mean)
                .map(|(j, x)| (j.name.clone(), *x))
                .collect(),
            basis: g.eigengrasps.basis.iter().map(|e| by_name(e)).collect(),
            bounds: g.eigengrasps.bounds.iter().map(|&(a, b)| [a, b]).collect(),
        }),
        contact_sets: g
            .contact_sets
            .iter()
            .map(|s| {
                let contacts = s
                    .contacts
                    .iter()
                    .map(|c| ContactSpec {
                        link: g.links[c.link].name.clone(),
                        point: c.p_L.into(),
                        normal: c.n_L.into(),
                    })
                    .collect();
                (s.name.clone(), contacts)
            })
            .collect(),
        active_surfaces: g
            .active_surfaces
            .iter()
            .map(|a| {
                let spec = ActiveSurfaceSpec {
                    link: g.links[a.link].name.clone(),
                    center: a.p_L.into(),
                    normal: a.n_L.into(),
                    drive: a.drive_L.into(),
                    length: a.length,
                    width: a.width,
                };
                (a.name.clone(), spec)
            })
            .collect(),
        tendon: g.tendon.as_ref().map(|t| TendonSpec {
            spool_radius: t.spool_radius,
            max_tension: t.max_tension,
            friction: (t.friction_mu != 0.0 || t.friction_wrap != 0.0).then_some(FrictionSpec {
                mu: t.friction_mu,
                wrap: t.friction_wrap,
            }),
            route: t
                .route
                .iter()
                .map(|r| RouteSpec {
                    link: g.links[r.link].name.clone(),
                    point: r.p_L.into(),
                })
                .collect(),
        }),
        springs: g
            .joints
            .iter()
            .filter_map(|j| {
                let sp = j.spring?;
                let spec = SpringSpec {
                    stiffness: sp.stiffness,
                    rest: sp.rest,
                    backstop: sp.backstop.map(|b| BackstopSpec {
                        angle: b.angle,
                        stiffness: b.stiffness,
                    }),
                };
                Some((j.name.clone(), spec))
            })
            .collect(),
    }
}
