//! Contacts and their linearised Coulomb friction cones (CONVENTIONS.md).

use graspkit_spatial::Vec3;

/// Default friction coefficient.
pub const DEFAULT_MU: f64 = 0.5;
/// Default number of friction-cone edges.
pub const DEFAULT_EDGES: usize = 8;

/// A hard-finger point contact with Coulomb friction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Contact point `p_OC` in the object frame O, metres.
    pub point: Vec3,
    /// Unit normal pointing **into** the object (the direction the finger pushes), in O.
    pub normal: Vec3,
    /// Coulomb friction coefficient (unitless, >= 0).
    pub mu: f64,
}

impl Contact {
    /// A contact with `normal` normalised (it must be non-zero and finite).
    pub fn new(point: Vec3, normal: Vec3, mu: f64) -> Contact {
        Contact {
            point,
            normal: normal.normalize(),
            mu,
        }
    }
}

/// The fixed tangent basis of CONVENTIONS.md for a unit normal `n`:
/// `a = x̂` if `|n_x| < 0.9` else `ŷ`; `t1 = normalize(n × a)`; `t2 = n × t1`.
pub fn tangent_basis(n: Vec3) -> (Vec3, Vec3) {
    let a = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let t1 = n.cross(a).normalize();
    (t1, n.cross(t1))
}

/// The `m` edge forces of the linearised friction cone:
/// `f_j = n + mu (cos(2πj/m) t1 + sin(2πj/m) t2)`, j = 0..m. Not normalised: each has
/// normal component 1 (as in GraspIt! and Dex-Net).
pub fn friction_cone_edges(contact: &Contact, m: usize) -> Vec<Vec3> {
    let (t1, t2) = tangent_basis(contact.normal);
    (0..m)
        .map(|j| {
            let a = std::f64::consts::TAU * j as f64 / m as f64;
            contact.normal + contact.mu * (a.cos() * t1 + a.sin() * t2)
        })
        .collect()
}
