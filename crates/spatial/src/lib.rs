//! Spatial vocabulary shared by all graspkit crates.
//!
//! - [`Vec3`], [`Mat3`], [`Quat`]: f64 glam types (the same glam that parry3d-f64 uses, so
//!   no conversion is needed at the geometry boundary).
//! - [`Xyz`]: the serde form of a vector or point, `{x, y, z}` (see CONVENTIONS.md).
//! - [`QuatXyzw`]: the serde form of a unit quaternion, `{x, y, z, w}` (ROS order);
//!   readers normalise it and reject a norm far from 1.
//!
//! Frames follow monogram notation: `p_OC` is point C measured in frame O, `X_OG` the pose
//! of frame G measured in O. All lengths are metres, angles radians.

pub use glam::{DMat3 as Mat3, DQuat as Quat, DVec3 as Vec3, EulerRot};
use serde::{Deserialize, Serialize};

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
    /// Normalises the quaternion; fails with a sentence when it is not finite or its norm is
    /// further than [`QUATERNION_NORM_TOLERANCE`] from 1.
    pub fn to_unit(&self) -> Result<Quat, String> {
        let q = Quat::from_xyzw(self.x, self.y, self.z, self.w);
        let norm = q.length();
        if !norm.is_finite() {
            return Err("quaternion has a non-finite component".into());
        }
        if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
            return Err(format!(
                "quaternion norm is {norm:.6}, expected a unit quaternion (norm 1)"
            ));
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
    fn pose_uses_ros_order_named_fields() {
        let s = r#"{"position":{"x":1,"y":2,"z":3},"orientation":{"x":0,"y":0,"z":0,"w":1}}"#;
        let p: PoseJson = serde_json::from_str(s).unwrap();
        assert_eq!(p.orientation.w, 1.0);
        assert_eq!(p.position.z, 3.0);
    }
}
