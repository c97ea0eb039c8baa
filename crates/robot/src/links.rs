//! The links a chain carries and their collision geometry as the URDF describes it (shapes
//! and mesh file names; reading meshes and building collision shapes is `graspkit-motion`'s
//! job). Metres, link frames.

use graspkit_spatial::{Pose, Vec3};

/// Where a link rides: on the base B (before the first joint) or on joint i's moving frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkFrame {
    Base,
    Joint(usize),
}

/// A collision shape of a URDF `<collision>` element, in its link frame L.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkGeometry {
    /// Edge lengths.
    Box {
        size: Vec3,
    },
    /// Along z, centred.
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// Along z, centred; `length` between the cap centres.
    Capsule {
        radius: f64,
        length: f64,
    },
    /// A mesh file as the URDF names it (`package://…` or a path), scaled per axis.
    Mesh {
        filename: String,
        scale: Vec3,
    },
}

/// One `<collision>` element: `X_LS`, the shape's frame in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkCollision {
    pub X_LS: Pose,
    pub geometry: LinkGeometry,
}

/// A link of the chain: the frame it rides on and `X_FL`, its frame in that frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainLink {
    pub name: String,
    pub frame: LinkFrame,
    pub X_FL: Pose,
    pub collision: Vec<LinkCollision>,
}

/// The collision elements of a URDF link, checked (finite, positive sizes); `at` names
/// the link in errors.
pub(crate) fn link_collisions(
    link: &urdf_rs::Link,
    at: &str,
) -> Result<Vec<LinkCollision>, String> {
    let positive = |v: f64, what: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(format!(
                "{at}: collision {what} must be a positive number, got {v}"
            ))
        }
    };
    let mut out = Vec::new();
    for c in &link.collision {
        let X_LS = graspkit_spatial::pose_from_xyz_rpy(c.origin.xyz.0, c.origin.rpy.0);
        if !(X_LS.translation.is_finite() && X_LS.rotation.is_finite()) {
            return Err(format!("{at}: a collision origin is not finite"));
        }
        let geometry = match &c.geometry {
            urdf_rs::Geometry::Box { size } => LinkGeometry::Box {
                size: Vec3::new(
                    positive(size[0], "box size")?,
                    positive(size[1], "box size")?,
                    positive(size[2], "box size")?,
                ),
            },
            urdf_rs::Geometry::Cylinder { radius, length } => LinkGeometry::Cylinder {
                radius: positive(*radius, "cylinder radius")?,
                length: positive(*length, "cylinder length")?,
            },
            urdf_rs::Geometry::Capsule { radius, length } => LinkGeometry::Capsule {
                radius: positive(*radius, "capsule radius")?,
                length: positive(*length, "capsule length")?,
            },
            urdf_rs::Geometry::Sphere { radius } => LinkGeometry::Sphere {
                radius: positive(*radius, "sphere radius")?,
            },
            urdf_rs::Geometry::Mesh { filename, scale } => {
                let s = scale.map_or([1.0; 3], |s| s.0);
                LinkGeometry::Mesh {
                    filename: filename.clone(),
                    scale: Vec3::new(
                        positive(s[0], "mesh scale")?,
                        positive(s[1], "mesh scale")?,
                        positive(s[2], "mesh scale")?,
                    ),
                }
            }
        };
        out.push(LinkCollision { X_LS, geometry });
    }
    Ok(out)
}
