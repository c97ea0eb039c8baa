//! Spatial vocabulary shared by all graspkit crates.
//!
//! - [`Vec3`], [`Mat3`], [`Quat`]: f64 glam types (the same glam that parry3d-f64 uses, so
//!   no conversion is needed at the geometry boundary).
//! - [`Xyz`]: the serde form of a vector or point, `{x, y, z}` (see CONVENTIONS.md).
//! - [`QuatXyzw`]: the serde form of a unit quaternion, `{x, y, z, w}` (ROS order);
//!   readers normalise it and reject a norm far from 1.
//! - [`Pose`] and [`Rotation`]: the one rigid-pose type of graspkit (glamx's `DPose3`, the
//!   type parry3d-f64 and rapier3d-f64 take, so shapes are placed without conversion), and
//!   [`PoseJson`], its file form. `Pose::try_from(PoseJson)` checks a pose once, at the
//!   edge (finite position, unit quaternion); code after that trusts it.
//! - [`JointKind`]: how a revolute, prismatic or fixed joint moves its child (grippers
//!   and arms).
//! - [`SpatialError`]: what is wrong with a vector, quaternion or pose read from a file.
//!
//! Frames follow monogram notation: `p_OC` is point C measured in frame O, `X_OG` the pose
//! of frame G measured in O. All lengths are metres, angles radians.

mod joint;
mod matrix;
pub use joint::JointKind;
pub use matrix::{ROTATION_TOLERANCE, pose_from_matrix, pose_to_matrix};

pub use glam::{DMat3 as Mat3, DQuat as Quat, DVec3 as Vec3, EulerRot};
pub use glamx::{DPose3 as Pose, DRot3 as Rotation};
use serde::{Deserialize, Serialize};

/// The largest coordinate (metres) a pose read from a file may have: a robot cell, even a
/// warehouse, is far smaller, and 1e308 m passes every finite check yet overflows the
/// first product (a contact 10^308 m away, a "penetrating" simulation).
pub const MAX_COORDINATE: f64 = 1e3;

/// A vector, quaternion or pose from a file that cannot be used. The message names the
/// field (`position`, `orientation`); callers prefix the file and the element.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("{}: {}", self.field(), self.problem())]
pub enum SpatialError {
    NonFinitePosition,
    /// A coordinate farther than [`MAX_COORDINATE`] from the origin.
    FarPosition {
        value: f64,
    },
    NonFiniteQuaternion,
    NotUnitQuaternion {
        norm: f64,
    },
    /// A 4×4 matrix with a non-finite entry.
    NonFiniteMatrix,
    /// A 4×4 matrix whose rotation block is not a rotation (or whose last row is not
    /// `0 0 0 1`) by `deviation`, the largest error of `RᵀR = I`, `det R = 1`.
    NotRigid {
        deviation: f64,
    },
}

impl SpatialError {
    /// The field of a pose the problem is in: `position` or `orientation`.
    pub fn field(&self) -> &'static str {
        match self {
            SpatialError::NonFinitePosition | SpatialError::FarPosition { .. } => "position",
            SpatialError::NonFiniteMatrix | SpatialError::NotRigid { .. } => "matrix",
            _ => "orientation",
        }
    }

    /// The problem, without the field.
    pub fn problem(&self) -> String {
        match self {
            SpatialError::NonFinitePosition => "has a non-finite component".into(),
            SpatialError::FarPosition { value } => format!(
                "has a component of {value:e} m; positions must lie within {MAX_COORDINATE} m of the origin"
            ),
            SpatialError::NonFiniteQuaternion => "quaternion has a non-finite component".into(),
            SpatialError::NotUnitQuaternion { norm } => {
                format!("quaternion norm is {norm:.6}, expected a unit quaternion (norm 1)")
            }
            SpatialError::NonFiniteMatrix => "has a non-finite entry".into(),
            SpatialError::NotRigid { deviation } => format!(
                "is not a rigid transform [R p; 0 0 0 1] (R orthonormal with det 1 to {:e}; off by {deviation:.3e})",
                crate::ROTATION_TOLERANCE
            ),
        }
    }
}

/// A vector or point written as `{x, y, z}` (metres for points, unitless for directions).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Xyz {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl From<Vec3> for Xyz {
    fn from(v: Vec3) -> Self {
        Xyz {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<Xyz> for Vec3 {
    fn from(v: Xyz) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl Xyz {
    /// True when all three components are finite numbers.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
}

/// A unit quaternion written as `{x, y, z, w}` (ROS order, named fields).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuatXyzw {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

/// How far from 1 a quaternion's norm may be before a reader rejects it.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

impl QuatXyzw {
    /// Normalises the quaternion; fails when it is not finite or its norm is further than
    /// [`QUATERNION_NORM_TOLERANCE`] from 1.
    pub fn to_unit(&self) -> Result<Quat, SpatialError> {
        let q = Quat::from_xyzw(self.x, self.y, self.z, self.w);
        let norm = q.length();
        if !norm.is_finite() {
            return Err(SpatialError::NonFiniteQuaternion);
        }
        if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
            return Err(SpatialError::NotUnitQuaternion { norm });
        }
        Ok(q / norm)
    }
}

impl From<Quat> for QuatXyzw {
    fn from(q: Quat) -> Self {
        QuatXyzw {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        }
    }
}

/// A rigid pose `X_AB` (frame B measured in frame A) as written in files:
/// `{position: {x, y, z}, orientation: {x, y, z, w}}`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseJson {
    pub position: Xyz,
    pub orientation: QuatXyzw,
}

impl PoseJson {
    /// The file form of a position `[x, y, z]` (metres) and a quaternion `[x, y, z, w]`,
    /// unchecked (check it with `Pose::try_from`).
    pub fn from_arrays(p: [f64; 3], q: [f64; 4]) -> PoseJson {
        PoseJson {
            position: Xyz {
                x: p[0],
                y: p[1],
                z: p[2],
            },
            orientation: QuatXyzw {
                x: q[0],
                y: q[1],
                z: q[2],
                w: q[3],
            },
        }
    }
}

/// URDF's `<origin xyz="…" rpy="…"/>` as a pose: fixed-axis roll about x, then pitch
/// about y, then yaw about z (R = Rz · Ry · Rx); metres and radians. The one reader of URDF
/// poses, for grippers and arms alike.
pub fn pose_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Pose {
    let [roll, pitch, yaw] = rpy;
    let rotation = Rotation::from_euler(EulerRot::ZYX, yaw, pitch, roll);
    Pose::from_parts(Vec3::from(xyz), rotation)
}

/// The reverse of [`pose_from_xyz_rpy`]: `(xyz, rpy)` of a pose.
pub fn xyz_rpy(X: &Pose) -> ([f64; 3], [f64; 3]) {
    let (yaw, pitch, roll) = X.rotation.to_euler(EulerRot::ZYX);
    (X.translation.to_array(), [roll, pitch, yaw])
}

impl TryFrom<PoseJson> for Pose {
    type Error = SpatialError;

    /// The pose, once its position is finite and its quaternion of unit norm (normalised).
    fn try_from(p: PoseJson) -> Result<Pose, SpatialError> {
        if !p.position.is_finite() {
            return Err(SpatialError::NonFinitePosition);
        }
        let p_max = [p.position.x, p.position.y, p.position.z]
            .into_iter()
            .fold(0.0f64, |m, c| if c.abs() > m.abs() { c } else { m });
        if p_max.abs() > MAX_COORDINATE {
            return Err(SpatialError::FarPosition { value: p_max });
        }
        Ok(Pose::from_parts(
            p.position.into(),
            p.orientation.to_unit()?,
        ))
    }
}

impl TryFrom<&PoseJson> for Pose {
    type Error = SpatialError;

    fn try_from(p: &PoseJson) -> Result<Pose, SpatialError> {
        Pose::try_from(*p)
    }
}

impl From<Pose> for PoseJson {
    fn from(X: Pose) -> PoseJson {
        PoseJson {
            position: X.translation.into(),
            orientation: X.rotation.into(),
        }
    }
}

impl From<&Pose> for PoseJson {
    fn from(X: &Pose) -> PoseJson {
        PoseJson::from(*X)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xyz_round_trips_through_json() {
        let v = Xyz::from(Vec3::new(0.1, -2.0, 3.5));
        let s = serde_json::to_string(&v).unwrap();
        assert_eq!(s, r#"{"x":0.1,"y":-2.0,"z":3.5}"#);
        let back: Xyz = serde_json::from_str(&s).unwrap();
        assert_eq!(Vec3::from(back), Vec3::new(0.1, -2.0, 3.5));
    }

    #[test]
    fn quaternion_is_normalised_and_bad_norms_rejected() {
        let q = QuatXyzw {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0005,
        }
        .to_unit()
        .unwrap();
        assert!((q.length() - 1.0).abs() < 1e-15);
        assert!(
            QuatXyzw {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 2.0
            }
            .to_unit()
            .is_err()
        );
        assert!(
            QuatXyzw {
                x: f64::NAN,
                y: 0.0,
                z: 0.0,
                w: 1.0
            }
            .to_unit()
            .is_err()
        );
    }

    #[test]
    fn pose_json_is_checked_once_and_round_trips() {
        let X = Pose::from_parts(
            Vec3::new(0.1, -0.2, 0.3),
            Quat::from_rotation_y(0.7) * Quat::from_rotation_x(-0.3),
        );
        let back = Pose::try_from(PoseJson::from(X)).unwrap();
        assert!((back.translation - X.translation).length() < 1e-15);
        assert!(back.rotation.dot(X.rotation).abs() > 1.0 - 1e-15);
        let mut bad = PoseJson::from(X);
        bad.position.y = f64::INFINITY;
        assert_eq!(Pose::try_from(bad), Err(SpatialError::NonFinitePosition));
        // Regression: 1e308 passed the finite check and overflowed every later product.
        let mut bad = PoseJson::from(X);
        bad.position.z = -1e308;
        let e = Pose::try_from(bad).unwrap_err();
        assert_eq!(e, SpatialError::FarPosition { value: -1e308 });
        assert!(e.to_string().contains("within 1000 m"), "{e}");
        let mut edge = PoseJson::from(X);
        edge.position.x = MAX_COORDINATE;
        assert!(Pose::try_from(edge).is_ok());
        let mut bad = PoseJson::from(X);
        bad.orientation.w = f64::NAN;
        assert_eq!(Pose::try_from(bad), Err(SpatialError::NonFiniteQuaternion));
        let mut bad = PoseJson::from(X);
        bad.orientation = QuatXyzw {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 0.5,
        };
        let e = Pose::try_from(&bad).unwrap_err();
        assert_eq!(e, SpatialError::NotUnitQuaternion { norm: 0.5 });
        assert!(
            e.to_string()
                .starts_with("orientation: quaternion norm is 0.500000")
        );
    }

    #[test]
    fn urdf_rpy_is_fixed_axis_roll_pitch_yaw_and_round_trips() {
        // Roll π/2 about x takes y to z.
        let X = pose_from_xyz_rpy([0.1, 0.2, 0.3], [std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
        assert!((X.rotation * Vec3::Y - Vec3::Z).length() < 1e-15);
        assert_eq!(X.translation, Vec3::new(0.1, 0.2, 0.3));
        // Yaw applied last: roll then yaw π/2 takes x to y (x is untouched by the roll).
        let X = pose_from_xyz_rpy([0.0; 3], [0.3, 0.0, std::f64::consts::FRAC_PI_2]);
        assert!((X.rotation * Vec3::X - Vec3::Y).length() < 1e-15);
        let rpy = [0.3, -0.4, 1.1];
        let (xyz, back) = xyz_rpy(&pose_from_xyz_rpy([1.0, 2.0, 3.0], rpy));
        assert_eq!(xyz, [1.0, 2.0, 3.0]);
        for (a, b) in rpy.iter().zip(back) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn pose_uses_ros_order_named_fields() {
        let s = r#"{"position":{"x":1,"y":2,"z":3},"orientation":{"x":0,"y":0,"z":0,"w":1}}"#;
        let p: PoseJson = serde_json::from_str(s).unwrap();
        assert_eq!(p.orientation.w, 1.0);
        assert_eq!(p.position.z, 3.0);
    }
}
