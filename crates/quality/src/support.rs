//! Support mappings of 6-D wrench sets: the only access the epsilon algorithm needs.

use crate::wrench::Wrench;

/// A compact convex set in R⁶ known through its support mapping.
pub trait SupportMap {
    /// A point `s` of the set maximising `u · s`.
    fn support(&self, u: &Wrench) -> Wrench;
    /// A length scale of the set (largest point norm), for relative tolerances.
    fn scale(&self) -> f64;
}

#[inline]
pub(crate) fn dot(a: &Wrench, b: &Wrench) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

#[inline]
pub(crate) fn norm(a: &Wrench) -> f64 {
    dot(a, a).sqrt()
}

/// The convex hull of a finite point set (the L1 grasp wrench space of the primitive
/// wrenches).
pub struct ConvexHullOf<'a>(pub &'a [Wrench]);

impl SupportMap for ConvexHullOf<'_> {
    fn support(&self, u: &Wrench) -> Wrench {
        let mut best = self.0[0];
        let mut best_h = dot(u, &best);
        for w in &self.0[1..] {
            let h = dot(u, w);
            if h > best_h {
                best_h = h;
                best = *w;
            }
        }
        best
    }

    fn scale(&self) -> f64 {
        self.0.iter().map(norm).fold(0.0, f64::max)
    }
}

/// The Minkowski sum `⊕_i conv({0} ∪ W_i)` of per-contact wrench sets: every wrench the
/// contacts can exert when each contact's normal force is at most 1 (the L∞ grasp wrench
/// space of Ferrari and Canny). Its support is the sum of the per-contact supports, so
/// the (m+1)^k Minkowski points are never enumerated.
pub struct MinkowskiSumOf<'a> {
    pub groups: Vec<&'a [Wrench]>,
}

impl SupportMap for MinkowskiSumOf<'_> {
    fn support(&self, u: &Wrench) -> Wrench {
        let mut s = [0.0; 6];
        for g in &self.groups {
            let mut best: Option<&Wrench> = None;
            let mut best_h = 0.0;
            for w in g.iter() {
                let h = dot(u, w);
                if h > best_h {
                    best_h = h;
                    best = Some(w);
                }
            }
            if let Some(w) = best {
                for k in 0..6 {
                    s[k] += w[k];
                }
            }
        }
        s
    }

    fn scale(&self) -> f64 {
        self.groups
            .iter()
            .map(|g| g.iter().map(norm).fold(0.0, f64::max))
            .sum()
    }
}
