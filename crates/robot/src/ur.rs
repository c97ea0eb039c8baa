//! Universal Robots UR5 and UR10 from their published DH parameters, with the closed-form
//! inverse kinematics (after Hawkins, "Analytic Inverse Kinematics for the Universal Robots
//! UR-5/UR-10 Arms", 2013): all eight solutions (shoulder left/right, wrist up/down,
//! elbow up/down). Base frame: DH frame 0 (z up along joint 1); tip: DH frame 6 (the tool
//! flange, z out of it). The pipeline paper's robot was a UR10.

use crate::chain::{ChainJoint, SerialChain};
use graspkit_spatial::JointKind;
use graspkit_spatial::{Mat3, Vec3};
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::{FRAC_PI_2, PI};

/// Standard DH parameters (metres, radians) of a six-joint UR arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UrDh {
    pub name: &'static str,
    pub d1: f64,
    pub a2: f64,
    pub a3: f64,
    pub d4: f64,
    pub d5: f64,
    pub d6: f64,
    /// Largest joint speeds, rad/s (the arm's datasheet).
    pub joint_speed: [f64; 6],
}

/// UR10 (Universal Robots' published DH table).
pub const UR10: UrDh = UrDh {
    name: "ur10",
    d1: 0.1273,
    a2: -0.612,
    a3: -0.5723,
    d4: 0.163941,
    d5: 0.1157,
    d6: 0.0922,
    // UR10 (CB3) datasheet: base and shoulder 120 °/s, the other joints 180 °/s.
    joint_speed: [2.0 * PI / 3.0, 2.0 * PI / 3.0, PI, PI, PI, PI],
};

/// UR5 (Universal Robots' published DH table).
pub const UR5: UrDh = UrDh {
    name: "ur5",
    d1: 0.089159,
    a2: -0.425,
    a3: -0.39225,
    d4: 0.10915,
    d5: 0.09465,
    d6: 0.0823,
    // UR5 (CB3) datasheet: every joint 180 °/s.
    joint_speed: [PI; 6],
};

const ALPHA: [f64; 6] = [FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, -FRAC_PI_2, 0.0];

impl UrDh {
    fn a(&self) -> [f64; 6] {
        [0.0, self.a2, self.a3, 0.0, 0.0, 0.0]
    }

    fn d(&self) -> [f64; 6] {
        [self.d1, 0.0, 0.0, self.d4, self.d5, self.d6]
    }

    /// The DH link transform i → i+1 at joint angle θ: Rz(θ) Tz(d) Tx(a) Rx(α).
    fn link(&self, i: usize, theta: f64) -> Pose {
        Pose::from_rotation(Rotation::from_axis_angle(Vec3::Z, theta))
            * Pose::from_translation(Vec3::new(self.a()[i], 0.0, self.d()[i]))
            * Pose::from_rotation(Rotation::from_axis_angle(Vec3::X, ALPHA[i]))
    }

    /// `X_06`, the flange in the base frame, by the DH product.
    pub fn fk(&self, q: &[f64; 6]) -> Pose {
        (0..6).fold(Pose::IDENTITY, |X, i| X * self.link(i, q[i]))
    }

    /// The arm as a [`SerialChain`] (joint limits ±2π, as on the real arm).
    pub fn chain(&self) -> SerialChain {
        // Joint i rotates about z of DH frame i; frame i+1 follows after the link transform.
        // As a chain: joint frame J_i = (fixed part of link i−1), motion Rz(θ_i).
        let fixed = |i: usize| {
            Pose::from_translation(Vec3::new(self.a()[i], 0.0, self.d()[i]))
                * Pose::from_rotation(Rotation::from_axis_angle(Vec3::X, ALPHA[i]))
        };
        let joints = (0..6)
            .map(|i| ChainJoint {
                name: format!("joint{}", i + 1),
                kind: JointKind::Revolute,
                X_PJ: if i == 0 { Pose::IDENTITY } else { fixed(i - 1) },
                axis: Vec3::Z,
                lower: -2.0 * PI,
                upper: 2.0 * PI,
                velocity: self.joint_speed[i],
            })
            .collect();
        SerialChain {
            name: self.name.to_string(),
            base_link: "base".into(),
            tip_link: "flange".into(),
            joints,
            X_LT: fixed(5),
            links: Vec::new(),
        }
    }

    /// Every solution of `X_06` = `target` (up to eight; fewer near singularities or out of
    /// reach), angles in (−π, π].
    pub fn ik(&self, target: &Pose) -> Vec<[f64; 6]> {
        let (a2, a3, d4, d6) = (self.a2, self.a3, self.d4, self.d6);
        let R = Mat3::from_quat(target.rotation);
        let p = target.translation;
        let mut out = Vec::new();
        // θ1: the wrist centre p05 seen from above.
        let p05 = p - d6 * R.z_axis;
        let r = (p05.x * p05.x + p05.y * p05.y).sqrt();
        if r < d4.abs() {
            return out;
        }
        let phi1 = p05.y.atan2(p05.x);
        let phi2 = (d4 / r).acos();
        for s1 in [1.0, -1.0] {
            let t1 = phi1 + s1 * phi2 + FRAC_PI_2;
            let (c1, sn1) = (t1.cos(), t1.sin());
            // θ5 from the flange position along joint 1's normal.
            let c5 = ((p.x * sn1 - p.y * c1 - d4) / d6).clamp(-1.0, 1.0);
            for s5 in [1.0, -1.0] {
                let t5 = s5 * c5.acos();
                let sn5 = t5.sin();
                // θ6 from the base's x and y axes seen in the flange frame (rows of R);
                // undetermined when the wrist is straight (sin θ5 = 0): take 0.
                let t6 = if sn5.abs() < 1e-12 {
                    0.0
                } else {
                    let (xx, xy) = (R.x_axis.x, R.y_axis.x); // X_60 components
                    let (yx, yy) = (R.x_axis.y, R.y_axis.y); // Y_60 components
                    ((-xy * sn1 + yy * c1) / sn5).atan2((xx * sn1 - yx * c1) / sn5)
                };
                // The planar 3-link problem for θ2, θ3, θ4.
                let X01 = self.link(0, t1);
                let X45 = self.link(4, t5);
                let X56 = self.link(5, t6);
                let X14 = X01.inverse() * *target * (X45 * X56).inverse();
                let p13 = X14 * Vec3::new(0.0, -d4, 0.0);
                let len2 = p13.x * p13.x + p13.y * p13.y;
                let c3 = (len2 - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
                if c3.abs() > 1.0 + 1e-9 {
                    continue;
                }
                for s3 in [1.0, -1.0] {
                    let t3 = s3 * c3.clamp(-1.0, 1.0).acos();
                    let t2 = -p13.y.atan2(-p13.x) + (a3 * t3.sin() / len2.sqrt()).asin();
                    let X13 = self.link(1, t2) * self.link(2, t3);
                    let X34 = X13.inverse() * X14;
                    let m = Mat3::from_quat(X34.rotation);
                    let t4 = m.x_axis.y.atan2(m.x_axis.x);
                    let wrap = |a: f64| {
                        let w = (a + PI).rem_euclid(2.0 * PI) - PI;
                        if w <= -PI { w + 2.0 * PI } else { w }
                    };
                    out.push([t1, t2, t3, t4, t5, t6].map(wrap));
                }
            }
        }
        out
    }
}
