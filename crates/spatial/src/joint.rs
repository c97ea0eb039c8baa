//! How a 1-DoF joint moves its child: the one joint vocabulary of grippers (kinematic
//! trees) and arms (serial chains), both read from URDF.

use crate::{Pose, Rotation, Vec3};

/// A joint's kind (URDF's `revolute`/`continuous`, `prismatic`, `fixed`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis by the joint value (radians).
    Revolute,
    /// Translation along the axis by the joint value (metres).
    Prismatic,
    /// No motion.
    Fixed,
}

impl JointKind {
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        }
    }

    /// The child's motion relative to the joint frame at value `q` about or along the unit
    /// `axis` (in the joint frame).
    pub fn motion(self, axis: Vec3, q: f64) -> Pose {
        match self {
            JointKind::Revolute => Pose::from_rotation(Rotation::from_axis_angle(axis, q)),
            JointKind::Prismatic => Pose::from_translation(axis * q),
            JointKind::Fixed => Pose::IDENTITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_rotate_translate_or_stay() {
        let p = Vec3::new(1.0, 0.0, 0.0);
        let r = JointKind::Revolute.motion(Vec3::Z, std::f64::consts::FRAC_PI_2) * p;
        assert!((r - Vec3::Y).length() < 1e-12);
        let t = JointKind::Prismatic.motion(Vec3::Z, 0.25) * p;
        assert!((t - Vec3::new(1.0, 0.0, 0.25)).length() < 1e-12);
        assert_eq!(JointKind::Fixed.motion(Vec3::Z, 3.0) * p, p);
    }
}
