//! Exact distance from the origin to the boundary of a 6-D convex set given by its support
//! mapping, without building the whole hull.
//!
//! This is the support-mapping approach of Zheng ("An efficient algorithm for a grasp
//! quality measure", IEEE T-RO 29(2), 2013), realised as an expanding polytope in the
//! manner of EPA: keep an inner polytope P ⊆ H (vertices are support points of H), take
//! P's facet with the smallest signed offset d (unit outward normal n), and ask H for its
//! support point s along n.
//! - If `n·s ≤ d + tol`, that facet's hyperplane supports H too, so H lies in
//!   `{x : n·x ≤ d}`. Since every facet of P has offset ≥ d, the ball of radius d is in P ⊆ H
//!   and the origin's distance to ∂H is exactly d (if d > 0; otherwise the origin is not
//!   strictly inside H: no force closure).
//! - If `n·s ≤ tol`, all of H lies in a half-space through the origin: no force closure.
//! - Otherwise s is added: the facets that see it are removed and the horizon is coned
//!   to s (beneath–beyond update, facets kept as 6-vertex simplices with neighbour links).
//!
//! Only the facets nearest the origin are ever refined, which is why this is one to two
//! orders of magnitude faster than a full Qhull hull for grasp wrench sets. The starting
//! simplex need not contain the origin: facets with negative offset are popped first.

use crate::support::{SupportMap, dot, norm};
use crate::wrench::Wrench;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// What [`boundary_distance`] concluded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The origin is strictly inside; this is its distance to the boundary.
    Inside(f64),
    /// The origin is outside, on the boundary, or the set is not full-dimensional.
    NotInside,
    /// Floating-point trouble broke the polytope's topology; callers fall back to Qhull.
    Numerical,
}

/// Statistics of one run, for benchmarks and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub support_queries: usize,
    pub vertices: usize,
    pub facets_created: usize,
}

/// Relative tolerance (times the set's scale) for visibility and termination.
pub const RELATIVE_TOLERANCE: f64 = 1e-12;

struct Facet {
    v: [u32; 6],
    /// `nb[k]` shares every vertex of this facet except `v[k]`.
    nb: [u32; 6],
    n: Wrench,
    d: f64,
    alive: bool,
    /// Last expansion step that tested this facet for visibility, and the answer.
    seen: u32,
    visible: bool,
}

#[derive(PartialEq)]
struct Entry(f64, u32);
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    // Reversed: BinaryHeap is a max-heap and we want the smallest offset first.
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

/// Distance from the origin to the boundary of the set, or why there is none.
pub fn boundary_distance<S: SupportMap>(set: &S) -> (Outcome, Stats) {
    let mut stats = Stats::default();
    let scale = set.scale();
    if !(scale > 0.0 && scale.is_finite()) {
        return (Outcome::NotInside, stats);
    }
    let tol = RELATIVE_TOLERANCE * scale;
    let Some(verts) = initial_simplex(set, tol, &mut stats) else {
        return (Outcome::NotInside, stats);
    };
    let Some(mut poly) = Polytope::simplex(verts, tol) else {
        return (Outcome::Numerical, stats);
    };
    stats.facets_created = 7;
    let mut heap: BinaryHeap<Entry> = poly
        .facets
        .iter()
        .enumerate()
        .map(|(i, f)| Entry(f.d, i as u32))
        .collect();
    while let Some(Entry(d, id)) = heap.pop() {
        if !poly.facets[id as usize].alive {
            continue;
        }
        let n = poly.facets[id as usize].n;
        let s = set.support(&n);
        stats.support_queries += 1;
        let h = dot(&n, &s);
        if h <= tol {
            return (Outcome::NotInside, stats);
        }
        if h <= d + tol {
            let outcome = if d > tol {
                Outcome::Inside(d)
            } else {
                Outcome::NotInside
            };
            return (outcome, stats);
        }
        if poly.verts.len() >= u32::MAX as usize / 2 {
            return (Outcome::Numerical, stats);
        }
        let Some(new) = poly.add_point(s, id) else {
            return (Outcome::Numerical, stats);
        };
        stats.vertices = poly.verts.len();
        stats.facets_created += new.len();
        heap.extend(new.map(|f| Entry(poly.facets[f as usize].d, f)));
    }
    (Outcome::Numerical, stats)
}

/// The inner polytope P: its vertices (support points), facets with neighbour links, a
/// point inside it, and scratch space reused between expansions.
struct Polytope {
    verts: Vec<Wrench>,
    facets: Vec<Facet>,
    interior: Wrench,
    tol: f64,
    /// The expansion step, to mark facets tested in this one.
    step: u32,
    stack: Vec<u32>,
    visible: Vec<u32>,
    /// Ridges between a visible facet and one that is not: (facet, the vertex it leaves out).
    horizon: Vec<(u32, usize)>,
    /// Ridges of new facets to pair: (packed 4 vertex ids, facet, slot).
    links: Vec<(u128, u32, usize)>,
    table: Vec<(u128, u32, usize)>,
}

impl Polytope {
    /// The 7-vertex simplex with its 7 facets, each facet the neighbour of all others.
    fn simplex(verts: Vec<Wrench>, tol: f64) -> Option<Polytope> {
        let mut interior = [0.0; 6];
        for v in &verts {
            for k in 0..6 {
                interior[k] += v[k] / 7.0;
            }
        }
        let mut facets: Vec<Facet> = Vec::with_capacity(1024);
        for k in 0..7u32 {
            let others: Vec<u32> = (0..7).filter(|&j| j != k).collect();
            let v: [u32; 6] = others.clone().try_into().expect("six vertices");
            let nb: [u32; 6] = others.try_into().expect("six neighbours");
            let (n, d) = oriented_plane(&verts, &v, &interior)?;
            facets.push(Facet {
                v,
                nb,
                n,
                d,
                alive: true,
                seen: 0,
                visible: false,
            });
        }
        Some(Polytope {
            verts,
            facets,
            interior,
            tol,
            step: 0,
            stack: Vec::new(),
            visible: Vec::new(),
            horizon: Vec::new(),
            links: Vec::new(),
            table: Vec::new(),
        })
    }

    /// Adds the support point `s` that facet `id` sees: removes the facets that see it and
    /// cones the horizon to it. Returns the new facets' ids, or None when floating point
    /// broke the topology.
    fn add_point(&mut self, s: Wrench, id: u32) -> Option<std::ops::Range<u32>> {
        self.step += 1;
        let p = self.verts.len() as u32;
        self.verts.push(s);
        self.find_visible(&s, id);
        if self.horizon.is_empty() {
            return None;
        }
        let first_new = self.facets.len() as u32;
        self.cone_horizon(p)?;
        self.pair_new_facets();
        let new = first_new..self.facets.len() as u32;
        if new
            .clone()
            .any(|f| self.facets[f as usize].nb.contains(&u32::MAX))
        {
            return None;
        }
        for &g in &self.visible {
            self.facets[g as usize].alive = false;
        }
        Some(new)
    }

    /// The connected set of facets that see `s`, starting from `id`, and its horizon.
    fn find_visible(&mut self, s: &Wrench, id: u32) {
        let (step, tol) = (self.step, self.tol);
        self.visible.clear();
        self.horizon.clear();
        self.stack.clear();
        self.stack.push(id);
        self.facets[id as usize].seen = step;
        self.facets[id as usize].visible = true;
        while let Some(g) = self.stack.pop() {
            self.visible.push(g);
            for k in 0..6 {
                let nbr = self.facets[g as usize].nb[k];
                let f = &mut self.facets[nbr as usize];
                if f.seen != step {
                    f.seen = step;
                    f.visible = dot(&f.n, s) > f.d + tol;
                    if f.visible {
                        self.stack.push(nbr);
                    }
                }
                if !self.facets[nbr as usize].visible {
                    self.horizon.push((g, k));
                }
            }
        }
    }

    /// One new facet per horizon ridge, through the ridge and vertex `p`, linked to the
    /// facet outside the ridge; its other ridges are queued in `links` for pairing.
    fn cone_horizon(&mut self, p: u32) -> Option<()> {
        self.links.clear();
        for h in 0..self.horizon.len() {
            let (g, k) = self.horizon[h];
            let gf = &self.facets[g as usize];
            let outside = gf.nb[k];
            let mut v = [0u32; 6];
            let mut m = 0;
            for (j, &vj) in gf.v.iter().enumerate() {
                if j != k {
                    v[m] = vj;
                    m += 1;
                }
            }
            v[5] = p;
            let pencil = pencil_plane(
                &self.verts,
                &v,
                &gf.n,
                &self.facets[outside as usize].n,
                &self.interior,
                self.tol,
            );
            let (nrm, off) = pencil.or_else(|| oriented_plane(&self.verts, &v, &self.interior))?;
            let new_id = self.facets.len() as u32;
            let mut nb = [u32::MAX; 6];
            nb[5] = outside;
            // The outside facet pointed at g across this ridge; it now points at new_id.
            let of = &mut self.facets[outside as usize];
            let slot = of.nb.iter().position(|&x| x == g)?;
            of.nb[slot] = new_id;
            for i in 0..5 {
                let mut key = [0u32; 4];
                let mut m = 0;
                for (j, &vj) in v[..5].iter().enumerate() {
                    if j != i {
                        key[m] = vj;
                        m += 1;
                    }
                }
                // Facet vertex lists stay sorted (p is always the largest index), so the key
                // needs no sorting.
                let packed = key.iter().fold(0u128, |acc, &x| acc << 32 | x as u128);
                self.links.push((packed, new_id, i));
            }
            self.facets.push(Facet {
                v,
                nb,
                n: nrm,
                d: off,
                alive: true,
                seen: 0,
                visible: false,
            });
        }
        Some(())
    }

    /// New facets meet pairwise along ridges made of 4 horizon vertices and p: pairs them
    /// through a small open-addressing table keyed by the 4 vertex ids.
    fn pair_new_facets(&mut self) {
        let size = (2 * self.links.len()).next_power_of_two();
        self.table.clear();
        self.table.resize(size, (u128::MAX, 0, 0));
        for &(key, f, slot) in &self.links {
            let mut h = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15_F39C_C060_5CED_C835) >> 64)
                as usize
                & (size - 1);
            loop {
                let entry = self.table[h];
                if entry.0 == u128::MAX {
                    self.table[h] = (key, f, slot);
                    break;
                }
                if entry.0 == key {
                    self.facets[f as usize].nb[slot] = entry.1;
                    self.facets[entry.1 as usize].nb[entry.2] = f;
                    self.table[h].0 = u128::MAX - 1; // consumed: a ridge joins exactly two facets
                    break;
                }
                h = (h + 1) & (size - 1);
            }
        }
    }
}

/// Seven affinely independent support points. Each new point is the support along a
/// direction orthogonal to the points so far; if the set has no extent along such a
/// direction (both supports within `tol`), it lies in a hyperplane: not full-dimensional.
fn initial_simplex<S: SupportMap>(set: &S, tol: f64, stats: &mut Stats) -> Option<Vec<Wrench>> {
    let mut verts: Vec<Wrench> = Vec::with_capacity(64);
    let mut basis: Vec<Wrench> = Vec::with_capacity(6);
    let mut e0 = [0.0; 6];
    e0[0] = 1.0;
    verts.push(set.support(&e0));
    stats.support_queries += 1;
    while verts.len() < 7 {
        // The coordinate axis with the largest component outside span(basis).
        let mut dir = [0.0; 6];
        let mut best = -1.0;
        for j in 0..6 {
            let mut e = [0.0; 6];
            e[j] = 1.0;
            let r = reject(&e, &basis);
            let l = norm(&r);
            if l > best {
                best = l;
                dir = r;
            }
        }
        let l = norm(&dir);
        dir.iter_mut().for_each(|x| *x /= l);
        let v0 = verts[0];
        let plus = set.support(&dir);
        let minus = set.support(&dir.map(|x| -x));
        stats.support_queries += 2;
        let hp = dot(&dir, &sub(&plus, &v0));
        let hm = -dot(&dir, &sub(&minus, &v0));
        let chosen = if hp >= hm { plus } else { minus };
        if hp.max(hm) <= tol {
            return None;
        }
        let mut r = reject(&sub(&chosen, &v0), &basis);
        r = reject(&r, &basis);
        let l = norm(&r);
        if l <= tol {
            return None;
        }
        basis.push(r.map(|x| x / l));
        verts.push(chosen);
    }
    Some(verts)
}

fn sub(a: &Wrench, b: &Wrench) -> Wrench {
    std::array::from_fn(|k| a[k] - b[k])
}

/// `v` minus its projection on the orthonormal `basis`.
fn reject(v: &Wrench, basis: &[Wrench]) -> Wrench {
    let mut r = *v;
    for b in basis {
        let c = dot(&r, b);
        for k in 0..6 {
            r[k] -= c * b[k];
        }
    }
    r
}

/// Unit normal and offset of the hyperplane through six vertices, oriented away from
/// `interior`. `None` when the vertices are (numerically) affinely dependent.
/// The hyperplane through a horizon ridge and the new vertex `v[5]`, from the pencil of
/// hyperplanes through the ridge: every normal orthogonal to the ridge is a combination of
/// the normals `n_g` (visible facet) and `n_o` (facet across the ridge), and
/// `n = (n_o·dp) n_g − (n_g·dp) n_o` with `dp = p − r0` also contains p. O(6) work instead of
/// a Gram–Schmidt; accepted only if all six vertices lie on it within `tol`, otherwise the
/// caller recomputes from scratch (nearly parallel normals, accumulated rounding).
fn pencil_plane(
    verts: &[Wrench],
    v: &[u32; 6],
    n_g: &Wrench,
    n_o: &Wrench,
    interior: &Wrench,
    tol: f64,
) -> Option<(Wrench, f64)> {
    let r0 = verts[v[0] as usize];
    let dp = sub(&verts[v[5] as usize], &r0);
    let (a, b) = (dot(n_o, &dp), dot(n_g, &dp));
    let mut n: Wrench = std::array::from_fn(|k| a * n_g[k] - b * n_o[k]);
    let l = norm(&n);
    if l.is_nan() || l <= 1e-6 * norm(&dp) {
        return None;
    }
    n.iter_mut().for_each(|x| *x /= l);
    let mut d = dot(&n, &r0);
    for &i in &v[1..] {
        if (dot(&n, &verts[i as usize]) - d).abs() > 1e-3 * tol {
            return None;
        }
    }
    if dot(&n, interior) > d {
        n.iter_mut().for_each(|x| *x = -*x);
        d = -d;
    }
    Some((n, d))
}

fn oriented_plane(verts: &[Wrench], v: &[u32; 6], interior: &Wrench) -> Option<(Wrench, f64)> {
    let p0 = verts[v[0] as usize];
    let mut a = [[0.0f64; 6]; 5];
    for i in 0..5 {
        a[i] = sub(&verts[v[i + 1] as usize], &p0);
    }
    let mut n = null_vector(a)?;
    let mut d = dot(&n, &p0);
    if dot(&n, interior) > d {
        n.iter_mut().for_each(|x| *x = -*x);
        d = -d;
    }
    Some((n, d))
}

/// A unit vector orthogonal to the five rows, or `None` if they are (numerically) linearly
/// dependent. Modified Gram–Schmidt turns the rows into an orthonormal basis; the normal is the
/// coordinate axis with the largest component outside that span minus its projection,
/// orthogonalised twice ("twice is enough") so it is orthogonal to working precision.
/// Written out because it runs for many facets: a 5×6 system on the stack is far cheaper
/// than a general decomposition.
fn null_vector(a: [[f64; 6]; 5]) -> Option<Wrench> {
    let mut q = [[0.0f64; 6]; 5];
    for i in 0..5 {
        let mut r = a[i];
        let l0 = norm(&r);
        for qj in &q[..i] {
            let c = dot(&r, qj);
            for k in 0..6 {
                r[k] -= c * qj[k];
            }
        }
        let l = norm(&r);
        // Also rejects NaN lengths.
        if l.is_nan() || l <= 1e-10 * l0 {
            return None;
        }
        q[i] = r.map(|x| x / l);
    }
    // Residual of axis e_j outside span(q) has squared norm 1 - Σ_i q_i[j]²; at least one
    // axis keeps 1/6 of its length.
    let mut best = 0;
    let mut best_res = f64::NEG_INFINITY;
    for j in 0..6 {
        let res = 1.0 - q.iter().map(|qi| qi[j] * qi[j]).sum::<f64>();
        if res > best_res {
            best_res = res;
            best = j;
        }
    }
    let mut n = [0.0; 6];
    n[best] = 1.0;
    for _pass in 0..2 {
        for qi in &q {
            let c = dot(&n, qi);
            for k in 0..6 {
                n[k] -= c * qi[k];
            }
        }
    }
    let l = norm(&n);
    Some(n.map(|x| x / l))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_vector_is_orthogonal_to_rows() {
        let a = [
            [1.0, 2.0, 0.0, 0.0, 1.0, 3.0],
            [0.0, 1.0, 5.0, 0.0, 0.0, 1.0],
            [2.0, 0.0, 1.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 4.0, 1.0],
            [1.0, 1.0, 1.0, 1.0, 1.0, 0.0],
        ];
        let n = null_vector(a).unwrap();
        for row in &a {
            assert!(dot(row, &n).abs() < 1e-12 * norm(&n));
        }
        let mut dependent = a;
        dependent[4] = std::array::from_fn(|k| a[0][k] + a[1][k]);
        assert!(null_vector(dependent).is_none());
    }
}
