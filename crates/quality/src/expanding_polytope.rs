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
    let Some(mut verts) = initial_simplex(set, tol, &mut stats) else {
        return (Outcome::NotInside, stats);
    };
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
        let Some((n, d)) = oriented_plane(&verts, &v, &interior) else {
            return (Outcome::Numerical, stats);
        };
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
    stats.facets_created = 7;
    let mut heap: BinaryHeap<Entry> = facets
        .iter()
        .enumerate()
        .map(|(i, f)| Entry(f.d, i as u32))
        .collect();
    let mut step = 0u32;
    let mut stack = Vec::new();
    let mut visible = Vec::new();
    let mut horizon: Vec<(u32, usize)> = Vec::new();
    let mut links: Vec<(u128, u32, usize)> = Vec::new();
    let mut table: Vec<(u128, u32, usize)> = Vec::new();
    while let Some(Entry(d, id)) = heap.pop() {
        if !facets[id as usize].alive {
            continue;
        }
        let n = facets[id as usize].n;
        let s = set.support(&n);
        stats.support_queries += 1;
        let h = dot(&n, &s);
        if h <= tol {
            return (Outcome::NotInside, stats);
        }
        if h <= d + tol {
            return (
                if d > tol {
                    Outcome::Inside(d)
                } else {
                    Outcome::NotInside
                },
                stats,
            );
        }
        if verts.len() >= u32::MAX as usize / 2 {
            return (Outcome::Numerical, stats);
        }
        // Add s: find the connected set of facets that see it, starting from `id`.
        step += 1;
        let p = verts.len() as u32;
        verts.push(s);
        stats.vertices = verts.len();
        visible.clear();
        horizon.clear();
        stack.clear();
        stack.push(id);
        facets[id as usize].seen = step;
        facets[id as usize].visible = true;
        while let Some(g) = stack.pop() {
            visible.push(g);
            for k in 0..6 {
                let nbr = facets[g as usize].nb[k];
                let f = &mut facets[nbr as usize];
                if f.seen != step {
                    f.seen = step;
                    f.visible = dot(&f.n, &s) > f.d + tol;
                    if f.visible {
                        stack.push(nbr);
                    }
                }
                if !facets[nbr as usize].visible {
                    horizon.push((g, k));
                }
            }
        }
        if horizon.is_empty() {
            return (Outcome::Numerical, stats);
        }
        // Cone every horizon ridge to p.
        links.clear();
        let first_new = facets.len() as u32;
        for &(g, k) in &horizon {
            let gf = &facets[g as usize];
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
                &verts,
                &v,
                &gf.n,
                &facets[outside as usize].n,
                &interior,
                tol,
            );
            let Some((nrm, off)) = pencil.or_else(|| oriented_plane(&verts, &v, &interior)) else {
                return (Outcome::Numerical, stats);
            };
            let new_id = facets.len() as u32;
            let mut nb = [u32::MAX; 6];
            nb[5] = outside;
            // The outside facet pointed at g across this ridge; it now points at new_id.
            let of = &mut facets[outside as usize];
            match of.nb.iter().position(|&x| x == g) {
                Some(slot) => of.nb[slot] = new_id,
                None => return (Outcome::Numerical, stats),
            }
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
                links.push((packed, new_id, i));
            }
            facets.push(Facet {
                v,
                nb,
                n: nrm,
                d: off,
                alive: true,
                seen: 0,
                visible: false,
            });
        }
        stats.facets_created += horizon.len();
        // New facets meet pairwise along ridges made of 4 horizon vertices and p: pair them
        // through a small open-addressing table keyed by the 4 vertex ids.
        let size = (2 * links.len()).next_power_of_two();
        table.clear();
        table.resize(size, (u128::MAX, 0, 0));
        for &(key, f, slot) in &links {
            let mut h = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15_F39C_C060_5CED_C835) >> 64)
                as usize
                & (size - 1);
            loop {
                let entry = table[h];
                if entry.0 == u128::MAX {
                    table[h] = (key, f, slot);
                    break;
                }
                if entry.0 == key {
                    facets[f as usize].nb[slot] = entry.1;
                    facets[entry.1 as usize].nb[entry.2] = f;
                    table[h].0 = u128::MAX - 1; // consumed: a ridge joins exactly two facets
                    break;
                }
                h = (h + 1) & (size - 1);
            }
        }
        for f in first_new..facets.len() as u32 {
            if facets[f as usize].nb.contains(&u32::MAX) {
                return (Outcome::Numerical, stats);
            }
        }
        for &g in &visible {
            facets[g as usize].alive = false;
        }
        for f in first_new..facets.len() as u32 {
            heap.push(Entry(facets[f as usize].d, f));
        }
    }
    (Outcome::Numerical, stats)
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
