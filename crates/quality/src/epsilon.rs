//! The Ferrari–Canny epsilon quality (L1 and L∞ grasp wrench spaces), force closure and
//! a cheap force-closure pre-test.

use crate::expanding_polytope::{Outcome, boundary_distance};
use crate::qhull_hull::hull_summary;
use crate::support::{ConvexHullOf, MinkowskiSumOf, SupportMap, dot};
use crate::wrench::{Wrench, wrench_rank};

/// Ferrari–Canny L1 epsilon: radius of the largest origin-centred ball inside the convex
/// hull of the primitive wrenches; 0 when the origin is not strictly inside (no force
/// closure) or the input is degenerate (fewer than 7 wrenches, rank < 6, non-finite).
///
/// Exact (to ~1e-12 of the wrench scale) by the expanding-polytope support-mapping method in
/// [`crate::expanding_polytope`]; in the rare case floating-point trouble breaks that
/// polytope, the full Qhull hull answers instead.
pub fn epsilon_l1(wrenches: &[Wrench]) -> f64 {
    if wrenches.len() < 7 || wrenches.iter().flatten().any(|x| !x.is_finite()) {
        return 0.0;
    }
    match boundary_distance(&ConvexHullOf(wrenches)).0 {
        Outcome::Inside(d) => d,
        Outcome::NotInside => 0.0,
        Outcome::Numerical => hull_summary(wrenches).epsilon,
    }
}

/// The same epsilon from the full Qhull hull: the reference implementation (slower).
pub fn epsilon_l1_qhull(wrenches: &[Wrench]) -> f64 {
    hull_summary(wrenches).epsilon
}

/// 6-D volume of the convex hull of the wrenches (Qhull), 0 if not full-dimensional.
pub fn gws_volume(wrenches: &[Wrench]) -> f64 {
    crate::qhull_hull::hull_volume(wrenches)
}

/// Ferrari–Canny L∞ epsilon: the largest ball inside the Minkowski sum over contacts of
/// `conv({0} ∪ W_i)` (every contact's normal force at most 1). `groups[i]` holds contact i's
/// primitive wrenches. Evaluated through the sum's support mapping, so its (m+1)^k points
/// are never formed; practical for small contact counts.
pub fn epsilon_linf(groups: &[&[Wrench]]) -> f64 {
    let groups: Vec<&[Wrench]> = groups.iter().copied().filter(|g| !g.is_empty()).collect();
    if groups.is_empty()
        || groups
            .iter()
            .any(|g| g.iter().flatten().any(|x| !x.is_finite()))
    {
        return 0.0;
    }
    match boundary_distance(&MinkowskiSumOf {
        groups: groups.clone(),
    })
    .0
    {
        Outcome::Inside(d) => d,
        Outcome::NotInside => 0.0,
        Outcome::Numerical => hull_summary(&minkowski_points(&groups)).epsilon,
    }
}

/// Every Minkowski-sum point of `⊕ ({0} ∪ W_i)`: (m+1)^k of them. For tests and the
/// fallback path only.
pub fn minkowski_points(groups: &[&[Wrench]]) -> Vec<Wrench> {
    let mut points: Vec<Wrench> = vec![[0.0; 6]];
    for g in groups {
        let mut next = Vec::with_capacity(points.len() * (g.len() + 1));
        for p in &points {
            next.push(*p);
            for w in g.iter() {
                next.push(std::array::from_fn(|k| p[k] + w[k]));
            }
        }
        points = next;
    }
    points
}

/// A cheap necessary condition for force closure, for filtering candidates before the
/// exact epsilon: rank 6, and the hull reaches past the origin along the 12 coordinate
/// directions and opposite every wrench (a support value ≤ 0 along any direction proves
/// the origin is not strictly inside). `false` means certainly not force closure; `true`
/// means "possibly": the exact epsilon decides.
pub fn force_closure_pretest(wrenches: &[Wrench]) -> bool {
    if wrenches.len() < 7 || wrench_rank(wrenches) < 6 {
        return false;
    }
    let hull = ConvexHullOf(wrenches);
    let tol = crate::expanding_polytope::RELATIVE_TOLERANCE * hull.scale();
    let reaches = |u: &Wrench| wrenches.iter().any(|w| dot(u, w) > tol);
    for j in 0..6 {
        for sign in [1.0, -1.0] {
            let mut u = [0.0; 6];
            u[j] = sign;
            if !reaches(&u) {
                return false;
            }
        }
    }
    wrenches.iter().all(|w| reaches(&w.map(|x| -x)))
}
