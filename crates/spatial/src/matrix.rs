//! Poses as 4×4 homogeneous matrices, the form numpy, trimesh and Drake users hold them in.

use crate::{MAX_COORDINATE, Mat3, Pose, Quat, SpatialError, Vec3};

/// How far a matrix's rotation block may be from orthonormal (largest entry of
/// `RᵀR − I`, and of `det R − 1`) before it is refused: a rotation read from a file or an
/// array written with 9 significant digits is within 1e-8; 1e-6 also lets through a float32
/// matrix, which is off by ~1e-7.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// `X_AB` as a row-major 4×4 homogeneous matrix `[R p; 0 0 0 1]`: R's columns are B's axes
/// in A, p is B's origin in A (metres).
pub fn pose_to_matrix(X: &Pose) -> [[f64; 4]; 4] {
    let r = Mat3::from_quat(X.rotation);
    let p = X.translation;
    let row = |i: usize| {
        let v = r.row(i);
        [v.x, v.y, v.z, p[i]]
    };
    [row(0), row(1), row(2), [0.0, 0.0, 0.0, 1.0]]
}

/// The pose of a row-major 4×4 homogeneous matrix, checked as a pose read from a file is:
/// finite, the position within [`MAX_COORDINATE`], the rotation block orthonormal with
/// determinant +1 within [`ROTATION_TOLERANCE`] (then re-orthonormalised through its
/// quaternion), the last row `0 0 0 1`.
pub fn pose_from_matrix(m: &[[f64; 4]; 4]) -> Result<Pose, SpatialError> {
    if m.iter().flatten().any(|v| !v.is_finite()) {
        return Err(SpatialError::NonFiniteMatrix);
    }
    let p = Vec3::new(m[0][3], m[1][3], m[2][3]);
    let p_max = p.abs().max_element();
    if p_max > MAX_COORDINATE {
        return Err(SpatialError::FarPosition { value: p_max });
    }
    let bottom = (m[3][0].abs())
        .max(m[3][1].abs())
        .max(m[3][2].abs())
        .max((m[3][3] - 1.0).abs());
    let r = Mat3::from_cols(
        Vec3::new(m[0][0], m[1][0], m[2][0]),
        Vec3::new(m[0][1], m[1][1], m[2][1]),
        Vec3::new(m[0][2], m[1][2], m[2][2]),
    );
    let gram = r.transpose() * r - Mat3::IDENTITY;
    let off = gram
        .to_cols_array()
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let deviation = off.max((r.determinant() - 1.0).abs()).max(bottom);
    if deviation > ROTATION_TOLERANCE {
        return Err(SpatialError::NotRigid { deviation });
    }
    Ok(Pose::from_parts(p, Quat::from_mat3(&r).normalize()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn matrices_round_trip(
            ax in -1.0..1.0f64, ay in -1.0..1.0f64, az in -1.0..1.0f64, angle in -3.1..3.1f64,
            x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
        ) {
            let axis = Vec3::new(ax, ay, az);
            prop_assume!(axis.length() > 1e-3);
            let X = Pose::from_parts(Vec3::new(x, y, z), Quat::from_axis_angle(axis.normalize(), angle));
            let back = pose_from_matrix(&pose_to_matrix(&X)).unwrap();
            prop_assert!((back.translation - X.translation).length() < 1e-12);
            prop_assert!(back.rotation.dot(X.rotation).abs() > 1.0 - 1e-12);
            // The matrix maps B's points into A as the pose does.
            let p_B = Vec3::new(0.3, -0.2, 0.1);
            let m = pose_to_matrix(&X);
            let p_A = Vec3::new(
                m[0][0] * p_B.x + m[0][1] * p_B.y + m[0][2] * p_B.z + m[0][3],
                m[1][0] * p_B.x + m[1][1] * p_B.y + m[1][2] * p_B.z + m[1][3],
                m[2][0] * p_B.x + m[2][1] * p_B.y + m[2][2] * p_B.z + m[2][3],
            );
            prop_assert!((p_A - X.transform_point(p_B)).length() < 1e-12);
        }
    }

    #[test]
    fn non_rigid_matrices_are_refused() {
        let mut m = pose_to_matrix(&Pose::IDENTITY);
        m[0][0] = 2.0;
        assert!(matches!(
            pose_from_matrix(&m),
            Err(SpatialError::NotRigid { .. })
        ));
        let mut mirror = pose_to_matrix(&Pose::IDENTITY);
        mirror[2][2] = -1.0;
        assert!(matches!(
            pose_from_matrix(&mirror),
            Err(SpatialError::NotRigid { .. })
        ));
        let mut bottom = pose_to_matrix(&Pose::IDENTITY);
        bottom[3][0] = 0.5;
        assert!(pose_from_matrix(&bottom).is_err());
        let mut nan = pose_to_matrix(&Pose::IDENTITY);
        nan[1][3] = f64::NAN;
        assert_eq!(pose_from_matrix(&nan), Err(SpatialError::NonFiniteMatrix));
        let mut far = pose_to_matrix(&Pose::IDENTITY);
        far[0][3] = 1e308;
        assert!(matches!(
            pose_from_matrix(&far),
            Err(SpatialError::FarPosition { .. })
        ));
    }
}
