//! Torsional friction of a contact patch.
//!
//! rapier's friction model resists a patch's spin about its normal with μ Σ λᵢ dᵢ: the
//! contact points' normal impulses times their distances from the points' mean. A flat
//! face contact comes as its polygon's corners, so with equal impulses the lever arm is
//! the corners' distance (11 × 19 mm pad: 21.9 mm), where a patch under uniform pressure
//! resists with its mean distance r̄ = (1/A) ∫ |r − c| dA (12.0 mm) — 1.8 times less
//! (measured in `tests/quasi_static.rs`: the pads held an off-centre box down to 0.55 of
//! the squeeze the limit surface needs). [`spin_scale`] is the factor that moves the
//! points toward their mean so that their mean distance is the patch's r̄; the contact
//! hook applies it to every hand–object contact. Hand-written: neither parry nor rapier
//! computes moments of a polygon.

/// A point in the patch's tangent plane, metres.
pub type P2 = [f64; 2];

/// The factor (in (0, 1]) by which to scale the points' offsets from their mean `c` so
/// that their mean distance from `c` equals the mean distance r̄ from `c` of the convex
/// patch they span under uniform pressure: a polygon for three or more points not in a
/// line, a segment otherwise. 1 for fewer than two distinct points.
pub fn spin_scale(points: &[P2]) -> f64 {
    if points.len() < 2 {
        return 1.0;
    }
    let n = points.len() as f64;
    let c = [
        points.iter().map(|p| p[0]).sum::<f64>() / n,
        points.iter().map(|p| p[1]).sum::<f64>() / n,
    ];
    let rel: Vec<P2> = points.iter().map(|p| [p[0] - c[0], p[1] - c[1]]).collect();
    let mean_arm = rel.iter().map(|r| r[0].hypot(r[1])).sum::<f64>() / n;
    if mean_arm.is_nan() || mean_arm <= 1e-9 {
        return 1.0;
    }
    let hull = convex_hull(&rel);
    let r_bar = match polygon_mean_distance(&hull) {
        Some(r) => r,
        None => segment_mean_distance(&rel),
    };
    (r_bar / mean_arm).clamp(0.0, 1.0)
}

/// Counter-clockwise convex hull (Andrew's monotone chain); collinear points dropped.
fn convex_hull(points: &[P2]) -> Vec<P2> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: P2, a: P2, b: P2| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut hull: Vec<P2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &P2>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// (1/A) ∫ |r| dA over a counter-clockwise convex polygon (r from the origin, which may
/// lie anywhere); None for a polygon of no area. Each edge's triangle with the origin
/// contributes its signed ∫ |r| dA in closed form: in polar coordinates about the origin,
/// ∫ dθ ∫₀^ρ(θ) r² dr = (h³/3) ∫ sec³ φ dφ with h the edge line's distance.
fn polygon_mean_distance(poly: &[P2]) -> Option<f64> {
    if poly.len() < 3 {
        return None;
    }
    let mut area = 0.0;
    let mut moment = 0.0;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let cross = a[0] * b[1] - a[1] * b[0];
        area += 0.5 * cross;
        moment += triangle_distance_integral(a, b);
    }
    (area > 1e-14 * perimeter_sq(poly)).then(|| moment / area)
}

fn perimeter_sq(poly: &[P2]) -> f64 {
    let p: f64 = (0..poly.len())
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            (b[0] - a[0]).hypot(b[1] - a[1])
        })
        .sum();
    p * p
}

/// Signed ∫ |r| dA over the triangle (origin, a, b): positive when a → b turns
/// counter-clockwise about the origin.
fn triangle_distance_integral(a: P2, b: P2) -> f64 {
    let e = [b[0] - a[0], b[1] - a[1]];
    let len = e[0].hypot(e[1]);
    let cross = a[0] * b[1] - a[1] * b[0];
    if len < 1e-15 || cross.abs() < 1e-18 {
        return 0.0;
    }
    // h: the origin's distance to the edge's line; the foot of the perpendicular splits
    // the edge at signed tangential positions ta, tb; φ = atan(t / h).
    let h = cross.abs() / len;
    let ta = (a[0] * e[0] + a[1] * e[1]) / len;
    let tb = (b[0] * e[0] + b[1] * e[1]) / len;
    // ∫ sec³ φ dφ = ½ (sec φ tan φ + ln(sec φ + tan φ)); with tan φ = t / h.
    let f = |t: f64| {
        let tan = t / h;
        let sec = tan.hypot(1.0);
        0.5 * (sec * tan + (sec + tan).ln())
    };
    cross.signum() * h * h * h / 3.0 * (f(tb) - f(ta))
}

/// Mean distance from the origin of a uniform segment through the points (collinear):
/// from the extreme points a < b along the line, ∫ₐᵇ |t| dt / (b − a) (the line is taken
/// through the origin's foot, which for the points' mean lies on it).
fn segment_mean_distance(points: &[P2]) -> f64 {
    let (far, _) = points.iter().fold(([0.0, 0.0], 0.0), |(best, d), p| {
        let l = p[0].hypot(p[1]);
        if l > d { (*p, l) } else { (best, d) }
    });
    let len = far[0].hypot(far[1]);
    let dir = [far[0] / len, far[1] / len];
    let t: Vec<f64> = points
        .iter()
        .map(|p| p[0] * dir[0] + p[1] * dir[1])
        .collect();
    let (a, b) = t
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    if b - a < 1e-15 {
        return 0.0;
    }
    let integral = |x: f64| 0.5 * x * x.abs();
    (integral(b) - integral(a)) / (b - a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The scale is a property of the patch's shape: the same after turning, moving or
        /// resizing the points, and always in (0, 1].
        #[test]
        fn the_scale_ignores_pose_and_size(
            pts in prop::collection::vec((-0.03f64..0.03, -0.03f64..0.03), 3..8),
            angle in 0.0f64..6.3,
            shift in (-1.0f64..1.0, -1.0f64..1.0),
            k in 0.1f64..10.0,
        ) {
            let p: Vec<P2> = pts.iter().map(|&(x, y)| [x, y]).collect();
            let (s, c) = angle.sin_cos();
            let q: Vec<P2> = p
                .iter()
                .map(|a| [k * (c * a[0] - s * a[1]) + shift.0, k * (s * a[0] + c * a[1]) + shift.1])
                .collect();
            let (a, b) = (spin_scale(&p), spin_scale(&q));
            prop_assert!(a > 0.0 && a <= 1.0, "{}", a);
            prop_assert!((a - b).abs() < 1e-6, "{} vs {}", a, b);
        }
    }

    /// (1/A) ∫ |r − c| dA by a fine grid over the rectangle, for the oracle.
    fn grid_mean_distance(w: f64, h: f64, c: P2) -> f64 {
        let n = 400;
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                let x = -w / 2.0 + w * (i as f64 + 0.5) / n as f64 - c[0];
                let y = -h / 2.0 + h * (j as f64 + 0.5) / n as f64 - c[1];
                s += x.hypot(y);
            }
        }
        s / (n * n) as f64
    }

    #[test]
    fn a_square_s_mean_distance_is_the_closed_form() {
        let a = 0.02;
        let sq = [
            [-a / 2.0, -a / 2.0],
            [a / 2.0, -a / 2.0],
            [a / 2.0, a / 2.0],
            [-a / 2.0, a / 2.0],
        ];
        let exact = a * (2f64.sqrt() + 1f64.asinh()) / 6.0;
        let r = polygon_mean_distance(&sq).unwrap();
        assert!((r - exact).abs() < 1e-12, "{r} vs {exact}");
        // The corners sit at a/√2: the scale is r̄ / (a/√2) ≈ 0.541.
        let s = spin_scale(&sq);
        assert!((s - exact / (a / 2f64.sqrt())).abs() < 1e-12, "{s}");
    }

    #[test]
    fn a_rectangle_about_an_off_centre_point_matches_a_grid() {
        // The origin outside the polygon exercises the signed triangles.
        for c in [[0.0, 0.0], [0.004, -0.007], [0.03, 0.01]] {
            let (w, h) = (0.022, 0.038);
            let poly: Vec<P2> = [
                [-w / 2.0, -h / 2.0],
                [w / 2.0, -h / 2.0],
                [w / 2.0, h / 2.0],
                [-w / 2.0, h / 2.0],
            ]
            .iter()
            .map(|p| [p[0] - c[0], p[1] - c[1]])
            .collect();
            let r = polygon_mean_distance(&poly).unwrap();
            let g = grid_mean_distance(w, h, c);
            assert!((r - g).abs() < 1e-5 * g, "c {c:?}: {r} vs grid {g}");
        }
    }

    #[test]
    fn points_in_any_order_give_the_same_scale_and_a_line_uses_the_segment() {
        let pts = [
            [0.01, 0.02],
            [-0.01, -0.02],
            [0.01, -0.02],
            [-0.01, 0.02],
            [0.0, 0.0],
        ];
        let mut rev = pts;
        rev.reverse();
        assert!((spin_scale(&pts) - spin_scale(&rev)).abs() < 1e-12);
        // Two ends of a line contact of length L: r̄ = L / 4 about its middle, the ends
        // at L / 2.
        assert!((spin_scale(&[[0.0, 0.0], [0.03, 0.04]]) - 0.5).abs() < 1e-12);
        // Three collinear points, unevenly spread: the mean is off the middle.
        let s = spin_scale(&[[0.0, 0.0], [0.01, 0.0], [0.05, 0.0]]);
        let c = 0.02;
        let r_bar = (c * c + (0.05 - c) * (0.05 - c)) / (2.0 * 0.05);
        let arm = (0.02 + 0.01 + 0.03) / 3.0;
        assert!((s - r_bar / arm).abs() < 1e-12, "{s}");
        assert_eq!(spin_scale(&[[0.1, 0.2]]), 1.0);
        assert_eq!(spin_scale(&[[0.1, 0.2], [0.1, 0.2]]), 1.0);
    }
}
