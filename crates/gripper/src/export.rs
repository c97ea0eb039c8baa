//! Writing a gripper out as URDF + sidecar + meshes, so a built-in or generated gripper can
//! be edited, viewed in ROS tools, or loaded back (`graspkit gripper export`).

use crate::error::GripperError;
use crate::model::{Gripper, JointKind};
use crate::urdf::{ActiveSurfaceSpec, ContactSpec, EigengraspSpec, Sidecar, SpringSpec};
use graspkit_spatial::{EulerRot, Vec3};
use graspkit_spatial::{Pose, Rotation};
use parry3d_f64::shape::TypedShape;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn origin(p: &Pose) -> String {
    let (yaw, pitch, roll) = p.rotation.to_euler(EulerRot::ZYX);
    let t = p.translation;
    format!(
        "<origin xyz=\"{} {} {}\" rpy=\"{roll} {pitch} {yaw}\"/>",
        t.x, t.y, t.z
    )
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
/// atomically. Returns the URDF path.
pub fn export_gripper(g: &Gripper, dir: &Path) -> Result<PathBuf, GripperError> {
    let err =
        |e: std::io::Error| GripperError::new(&dir.display().to_string(), "export", e.to_string());
    std::fs::create_dir_all(dir.join("meshes")).map_err(err)?;
    let mut urdf = format!(
        "<?xml version=\"1.0\"?>\n<!-- written by graspkit: {} -->\n<robot name=\"{}\">\n",
        g.name, g.name
    );
    for link in &g.links {
        let _ = writeln!(urdf, "  <link name=\"{}\">", link.name);
        for (k, c) in link.collision.iter().enumerate() {
            let (X_LC, geometry) = match c.shape.as_typed_shape() {
                TypedShape::Cuboid(b) => {
                    let h = b.half_extents;
                    (
                        c.X_LS,
                        format!("<box size=\"{} {} {}\"/>", 2.0 * h.x, 2.0 * h.y, 2.0 * h.z),
                    )
                }
                TypedShape::Ball(b) => (c.X_LS, format!("<sphere radius=\"{}\"/>", b.radius)),
                TypedShape::Cylinder(cy) => (
                    c.X_LS * z_to_y(),
                    format!(
                        "<cylinder radius=\"{}\" length=\"{}\"/>",
                        cy.radius,
                        2.0 * cy.half_height
                    ),
                ),
                TypedShape::Capsule(ca) => (
                    c.X_LS * z_to_y(),
                    format!(
                        "<capsule radius=\"{}\" length=\"{}\"/>",
                        ca.radius,
                        ca.segment.length()
                    ),
                ),
                TypedShape::ConvexPolyhedron(poly) => {
                    let (v, t) = poly.to_trimesh();
                    let file = format!("meshes/{}_{k}.obj", link.name);
                    let mesh = graspkit_geometry::Mesh::new(&file, v, t).map_err(|e| {
                        GripperError::new(&g.name, format!("link '{}'", link.name), e.to_string())
                    })?;
                    graspkit_geometry::io::write_atomically(
                        &dir.join(&file),
                        graspkit_geometry::io::write_obj(&mesh).as_bytes(),
                    )
                    .map_err(err)?;
                    (c.X_LS, format!("<mesh filename=\"{file}\"/>"))
                }
                _ => {
                    return Err(GripperError::new(
                        &g.name,
                        format!("link '{}'", link.name),
                        "a collision shape URDF cannot express",
                    ));
                }
            };
            let _ = writeln!(
                urdf,
                "    <collision>{}<geometry>{geometry}</geometry></collision>",
                origin(&X_LC)
            );
        }
        let _ = writeln!(urdf, "  </link>");
    }
    for j in &g.joints {
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        };
        let _ = write!(
            urdf,
            "  <joint name=\"{}\" type=\"{kind}\"><parent link=\"{}\"/><child link=\"{}\"/>{}<axis xyz=\"{} {} {}\"/>",
            j.name,
            g.links[j.parent].name,
            g.links[j.child].name,
            origin(&j.X_PJ),
            j.axis.x,
            j.axis.y,
            j.axis.z
        );
        if j.kind != JointKind::Fixed {
            let _ = write!(
                urdf,
                "<limit lower=\"{}\" upper=\"{}\" effort=\"{}\" velocity=\"0\"/>",
                j.lower,
                j.upper,
                j.effort.unwrap_or(0.0)
            );
        }
        if let Some(m) = j.mimic {
            let _ = write!(
                urdf,
                "<mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
                g.joints[m.joint].name, m.multiplier, m.offset
            );
        }
        let _ = writeln!(urdf, "</joint>");
    }
    urdf.push_str("</robot>\n");
    let by_name = |v: &[f64]| -> BTreeMap<String, f64> {
        g.joints
            .iter()
            .zip(v)
            .filter(|(_, x)| **x != 0.0)
            .map(|(j, x)| (j.name.clone(), *x))
            .collect()
    };
    let side = Sidecar {
        name: g.name.clone(),
        root_link: Some(g.links[0].name.clone()),
        grasp_frame: g.X_EG.into(),
        planner: g.planner.clone(),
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
        springs: g
            .joints
            .iter()
            .filter_map(|j| {
                let sp = j.spring?;
                let spec = SpringSpec {
                    stiffness: sp.stiffness,
                    rest: sp.rest,
                };
                Some((j.name.clone(), spec))
            })
            .collect(),
    };
    let yaml = serde_saphyr::to_string(&side)
        .map_err(|e| GripperError::new(&g.name, "sidecar", e.to_string()))?;
    let stem = g.name.replace(['/', '\\'], "_");
    let urdf_path = dir.join(format!("{stem}.urdf"));
    graspkit_geometry::io::write_atomically(&urdf_path, urdf.as_bytes()).map_err(err)?;
    let header = format!("# graspkit gripper sidecar for {stem}.urdf (docs/gripper-format.md)\n");
    graspkit_geometry::io::write_atomically(
        &dir.join(format!("{stem}.yaml")),
        (header + &yaml).as_bytes(),
    )
    .map_err(err)?;
    Ok(urdf_path)
}
