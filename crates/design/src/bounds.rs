//! How many modules a finger may have.

use crate::modular::ModuleSpec;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// M_min = ⌈R / l⌉ (the paper's Eq. 1): a finger must reach across the object's minimum
/// enclosing sphere of radius `radius` (metres) with modules `length` metres long. At
/// least 1.
pub fn modules_per_finger_min(radius: f64, length: f64) -> usize {
    if !(radius.is_finite() && length.is_finite() && radius > 0.0 && length > 0.0) {
        return 1;
    }
    ((radius / length).ceil() as usize).max(1)
}

/// M_max (the paper's Eq. 2): the most modules the module nearest the base can hold
/// outstretched and horizontal against gravity. With M identical modules of mass m and
/// length l, each with its centre of mass at its middle, module k (1 at the base) pulls
/// at a lever (k − ½) l, so the base joint carries
///
/// τ(M) = m g l Σ_{k=1..M} (k − ½) = m g l M² / 2,
///
/// and M_max is the largest M with τ(M) ≤ the servo torque (no payload, no margin: the
/// paper's static condition). At least 1, so a single module is always allowed.
pub fn modules_per_finger_max(module: &ModuleSpec) -> usize {
    let per = module.mass * GRAVITY * module.length / 2.0;
    if !(per > 0.0 && module.torque_limit.is_finite() && module.torque_limit > 0.0) {
        return 1;
    }
    ((module.torque_limit / per).sqrt().floor() as usize).max(1)
}

/// The modules per finger M used by the search: `requested` if given, else M_min, clamped
/// to [1, M_max].
pub fn modules_per_finger(min: usize, max: usize, requested: Option<usize>) -> usize {
    requested.unwrap_or(min).clamp(1, max.max(1))
}
