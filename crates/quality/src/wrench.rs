//! Primitive wrenches and the grasp map.

use crate::contact::{Contact, friction_cone_edges};
use graspkit_spatial::Vec3;

/// A wrench `[f; τ]` (force, then torque divided by the torque scale length), unitless once
/// scaled as in [`primitive_wrenches`].
pub type Wrench = [f64; 6];

/// Primitive wrenches of every cone edge of every contact:
/// `w = [f; (p − c) × f · torque_scale]`, where `center` is `c` (usually the centre of mass,
/// in O, metres) and `torque_scale` is 1/rho (1/metres), so torques are unitless like forces.
/// Ordered contact by contact, `edges` per contact.
pub fn primitive_wrenches(
    contacts: &[Contact],
    center: Vec3,
    torque_scale: f64,
    edges: usize,
) -> Vec<Wrench> {
    let mut out = Vec::with_capacity(contacts.len() * edges);
    for c in contacts {
        let r = c.point - center;
        for f in friction_cone_edges(c, edges) {
            let t = r.cross(f) * torque_scale;
            out.push([f.x, f.y, f.z, t.x, t.y, t.z]);
        }
    }
    out
}

/// The grasp map G (6 × 3k, column-major blocks per contact): maps the contact forces
/// `[f_1; …; f_k]` (in O, newtons) to the net wrench on the object, torque scaled by
/// `torque_scale` about `center`. Block i is `[I; torque_scale · [p_i − c]×]`.
pub fn grasp_map(contacts: &[Contact], center: Vec3, torque_scale: f64) -> nalgebra::DMatrix<f64> {
    let mut g = nalgebra::DMatrix::zeros(6, 3 * contacts.len());
    for (i, c) in contacts.iter().enumerate() {
        let r = (c.point - center) * torque_scale;
        for k in 0..3 {
            g[(k, 3 * i + k)] = 1.0;
        }
        // [r]× rows
        let cross = [[0.0, -r.z, r.y], [r.z, 0.0, -r.x], [-r.y, r.x, 0.0]];
        for (row, vals) in cross.iter().enumerate() {
            for (col, v) in vals.iter().enumerate() {
                g[(3 + row, 3 * i + col)] = *v;
            }
        }
    }
    g
}

/// Numerical rank of a wrench set: singular values above `1e-9 ×` the largest.
pub fn wrench_rank(wrenches: &[Wrench]) -> usize {
    if wrenches.is_empty() || wrenches.iter().flatten().any(|x| !x.is_finite()) {
        return 0;
    }
    let m = nalgebra::DMatrix::from_fn(6, wrenches.len(), |r, c| wrenches[c][r]);
    let sv = m.singular_values();
    let max = sv.iter().cloned().fold(0.0, f64::max);
    if max <= 0.0 {
        return 0;
    }
    sv.iter().filter(|&&s| s > 1e-9 * max).count()
}
