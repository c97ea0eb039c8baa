//! Collision-checked straight joint-space segments. A segment is checked at points close
//! enough that no point of any body moves more than `max_displacement` between two of
//! them (and no joint more than `max_joint_step`). Whatever a body sweeps through then
//! comes within half a step of one of the checked poses, so checks with the bodies grown
//! by half a step ([`crate::model::PADDING`], [`Resolution::PLANNING`]) prove the segment
//! free for the true bodies; checks of the true bodies ([`Resolution::VERIFY`]) can miss
//! contacts at most half a step deep.

use crate::model::ArmModel;
use crate::world::{Check, Hit, Scratch, World};
use graspkit_robot::JointKind;

/// How finely segments are checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resolution {
    /// Largest motion of any body point between two checks (metres).
    pub max_displacement: f64,
    /// Largest motion of any joint between two checks (radians or metres).
    pub max_joint_step: f64,
    /// Which shapes are tested.
    pub check: Check,
}

impl Resolution {
    /// Planning: 5 mm, 0.05 rad, bodies grown by 2.5 mm: a segment that passes is free
    /// (and keeps 2.5 mm from everything at the checked poses).
    pub const PLANNING: Resolution = Resolution {
        max_displacement: 2.0 * crate::model::PADDING,
        max_joint_step: 0.05,
        check: Check::Padded,
    };
    /// Verification and short lines near contact: 1 mm, 0.01 rad, the true bodies.
    pub const VERIFY: Resolution = Resolution {
        max_displacement: 1e-3,
        max_joint_step: 0.01,
        check: Check::Exact,
    };
}

/// For each joint k, a bound R_k on how far any body point moves per unit motion of that
/// joint (metres per radian or per metre), so a segment moves every point at most
/// Σ R_k |Δq_k|. For a revolute joint, R_k bounds the distance of the downstream bodies
/// from its axis: the chain's offsets from joint k to the body's frame (plus prismatic
/// travel) and the body's reach from that frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepBound {
    pub radii: Vec<f64>,
}

impl SweepBound {
    pub fn new(model: &ArmModel) -> SweepBound {
        let joints = &model.chain.joints;
        let n = joints.len();
        // link_length[l]: the most joint l's frame origin can be from joint l−1's.
        let link_length: Vec<f64> = joints.iter().map(|j| j.X_PJ.translation.length()).collect();
        let travel = |l: usize| match joints[l].kind {
            JointKind::Prismatic => joints[l].lower.abs().max(joints[l].upper.abs()),
            _ => 0.0,
        };
        let radii = (0..n)
            .map(|k| {
                if joints[k].kind == JointKind::Prismatic {
                    return 1.0;
                }
                model
                    .bodies
                    .iter()
                    .filter(|b| b.frame > k)
                    .map(|b| {
                        let last = b.frame - 1;
                        let offsets: f64 = (k + 1..=last).map(|l| link_length[l] + travel(l)).sum();
                        offsets + b.reach
                    })
                    .fold(0.0, f64::max)
            })
            .collect();
        SweepBound { radii }
    }

    /// The most any body point moves on the straight segment a → b.
    pub fn displacement(&self, a: &[f64], b: &[f64]) -> f64 {
        self.radii
            .iter()
            .zip(a.iter().zip(b))
            .map(|(r, (x, y))| r * (y - x).abs())
            .sum()
    }

    /// Checks needed on a → b at `res` (at least 1: the end).
    pub fn steps(&self, a: &[f64], b: &[f64], res: &Resolution) -> usize {
        let joint = a
            .iter()
            .zip(b)
            .map(|(x, y)| (y - x).abs())
            .fold(0.0, f64::max);
        let by_point = self.displacement(a, b) / res.max_displacement;
        let by_joint = joint / res.max_joint_step;
        (by_point.max(by_joint).ceil() as usize).max(1)
    }
}

/// The first contact found on the segment a → b (a itself is not checked: it is where
/// the arm already is), with the fraction of the way where it was found. Points are
/// checked coarse to fine (ends and middle first), so a blocked segment usually fails
/// after a few checks.
pub fn segment_hit(
    world: &World,
    bound: &SweepBound,
    a: &[f64],
    b: &[f64],
    res: &Resolution,
    scratch: &mut Scratch,
) -> Option<(f64, Hit)> {
    let n = bound.steps(a, b, res);
    let mut q = vec![0.0; a.len()];
    let mut at = |i: usize, q: &mut Vec<f64>| {
        let t = i as f64 / n as f64;
        for (k, v) in q.iter_mut().enumerate() {
            *v = a[k] + t * (b[k] - a[k]);
        }
        world.first_hit_with(q, scratch, res.check).map(|h| (t, h))
    };
    if let Some(hit) = at(n, &mut q) {
        return Some(hit);
    }
    // Strides n/2, n/4, …, 1: each pass checks the midpoints the previous passes left.
    let mut stride = n.next_power_of_two();
    while stride > 1 {
        let half = stride / 2;
        let mut i = half;
        while i < n {
            if let Some(hit) = at(i, &mut q) {
                return Some(hit);
            }
            i += stride;
        }
        stride = half;
    }
    None
}

/// A path's first contact at `res`: the segment index, where on it, and what touched; None
/// when the whole path (its first point included) is free.
pub fn path_hit(
    world: &World,
    bound: &SweepBound,
    path: &[Vec<f64>],
    res: &Resolution,
    scratch: &mut Scratch,
) -> Option<(usize, f64, Hit)> {
    let first = path.first()?;
    if let Some(h) = world.first_hit_with(first, scratch, res.check) {
        return Some((0, 0.0, h));
    }
    path.windows(2).enumerate().find_map(|(i, w)| {
        segment_hit(world, bound, &w[0], &w[1], res, scratch).map(|(t, h)| (i, t, h))
    })
}
