//! The distance between two grasps `X_GO` (thesis §3.1.4): the weighted L2 norm of the
//! position and rotation differences, weighted so that 10 cm counts as much as π rad.

use graspkit_spatial::Pose;

/// Metres per radian in [`grasp_distance`]: 0.1 m ≡ π rad.
pub const METRES_PER_RADIAN: f64 = 0.1 / std::f64::consts::PI;

/// `sqrt(|p_a − p_b|² + (METRES_PER_RADIAN · θ)²)`, metres, where θ is the angle of the
/// rotation taking `a`'s orientation to `b`'s (0..π).
pub fn grasp_distance(a: &Pose, b: &Pose) -> f64 {
    let dp = (a.translation - b.translation).length();
    let theta = a.rotation.angle_between(b.rotation);
    (dp * dp + (METRES_PER_RADIAN * theta).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_spatial::{Rotation, Vec3};

    #[test]
    fn ten_centimetres_weigh_as_much_as_half_a_turn() {
        let a = Pose::IDENTITY;
        let shifted = Pose::from_translation(Vec3::new(0.0, 0.1, 0.0));
        let turned = Pose::from_rotation(Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI));
        assert!((grasp_distance(&a, &shifted) - 0.1).abs() < 1e-12);
        assert!((grasp_distance(&a, &turned) - 0.1).abs() < 1e-9);
        let both = Pose::from_parts(Vec3::new(0.03, 0.0, 0.04), Rotation::IDENTITY);
        assert!((grasp_distance(&a, &both) - 0.05).abs() < 1e-12);
        assert_eq!(grasp_distance(&both, &both), 0.0);
    }
}
