//! The minimum enclosing sphere: analytic cases, a brute-force cross-check and invariants.

use graspkit_geometry::enclosing::{minimum_enclosing_sphere, minimum_enclosing_sphere_of};
use graspkit_geometry::{mass, shapes};
use graspkit_spatial::Vec3;
use proptest::prelude::*;

/// Solves the n × n system `m x = r` (n ≤ 3) by Gaussian elimination with partial
/// pivoting; None when singular.
fn solve(mut m: Vec<Vec<f64>>, mut r: Vec<f64>) -> Option<Vec<f64>> {
    let n = r.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        if m[p][c].abs() < 1e-12 {
            return None;
        }
        m.swap(c, p);
        r.swap(c, p);
        let pivot = m[c].clone();
        for i in c + 1..n {
            let f = m[i][c] / pivot[c];
            for (x, y) in m[i][c..].iter_mut().zip(&pivot[c..]) {
                *x -= f * y;
            }
            r[i] -= f * r[c];
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        x[i] = (r[i] - (i + 1..n).map(|j| m[i][j] * x[j]).sum::<f64>()) / m[i][i];
    }
    Some(x)
}

/// The sphere through every point of `s` (2–4 points) with its centre in their affine
/// hull: (c − a)·(q − a) = |q − a|² / 2 for each other point q, c = a + Σ x_k (q_k − a).
fn circumscribed(s: &[Vec3]) -> Option<(Vec3, f64)> {
    let a = s[0];
    let d: Vec<Vec3> = s[1..].iter().map(|&q| q - a).collect();
    let m = d
        .iter()
        .map(|u| d.iter().map(|v| u.dot(*v)).collect())
        .collect();
    let r = d.iter().map(|u| 0.5 * u.length_squared()).collect();
    let x = solve(m, r)?;
    let c = a + d.iter().zip(&x).map(|(u, k)| *u * *k).sum::<Vec3>();
    Some((c, c.distance(a)))
}

/// The smallest sphere circumscribed about 2, 3 or 4 of the points that holds them all:
/// the minimum enclosing sphere is one of these (it is fixed by at most four boundary
/// points), found here without Welzl's algorithm.
fn brute_force(p: &[Vec3]) -> f64 {
    let n = p.len();
    let mut best = f64::INFINITY;
    let mut consider = |subset: &[Vec3]| {
        if let Some((c, r)) = circumscribed(subset)
            && p.iter().all(|q| q.distance(c) <= r * (1.0 + 1e-9) + 1e-12)
        {
            best = best.min(r);
        }
    };
    for i in 0..n {
        for j in i + 1..n {
            consider(&[p[i], p[j]]);
            for k in j + 1..n {
                consider(&[p[i], p[j], p[k]]);
                for l in k + 1..n {
                    consider(&[p[i], p[j], p[k], p[l]]);
                }
            }
        }
    }
    best
}

fn point() -> impl Strategy<Value = Vec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn it_holds_every_point_and_no_smaller_sphere_does(p in prop::collection::vec(point(), 2..9)) {
        let s = minimum_enclosing_sphere_of(&p);
        for q in &p {
            prop_assert!(q.distance(s.center) <= s.radius * (1.0 + 1e-9) + 1e-12);
        }
        let b = brute_force(&p);
        prop_assert!((s.radius - b).abs() <= 1e-9 * b.max(1e-9), "{} vs brute force {}", s.radius, b);
    }

    #[test]
    fn it_does_not_depend_on_the_order_of_the_points(
        p in prop::collection::vec(point(), 2..60),
        turn in 0usize..60,
    ) {
        let mut q = p.clone();
        let k = turn % q.len();
        q.rotate_left(k);
        let (a, b) = (minimum_enclosing_sphere_of(&p), minimum_enclosing_sphere_of(&q));
        prop_assert!((a.radius - b.radius).abs() <= 1e-9 * a.radius.max(1e-9));
    }
}

#[test]
fn analytic_cases() {
    // A box: the centre and half the diagonal.
    let s = minimum_enclosing_sphere(&shapes::cuboid(Vec3::new(0.1, 0.2, 0.4)));
    assert!(s.center.length() < 1e-12, "{s:?}");
    let half_diagonal = 0.5 * (0.01f64 + 0.04 + 0.16).sqrt();
    assert!((s.radius - half_diagonal).abs() < 1e-12, "{s:?}");
    // A regular tetrahedron's circumsphere; an equilateral triangle's circumcircle; two
    // points; one; none.
    let t = [
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, -1.0),
        Vec3::new(-1.0, 1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
    ];
    let s = minimum_enclosing_sphere_of(&t);
    assert!(s.center.length() < 1e-12 && (s.radius - 3f64.sqrt()).abs() < 1e-12);
    let tri = [
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(-0.5, 0.75f64.sqrt(), 0.0),
        Vec3::new(-0.5, -(0.75f64.sqrt()), 0.0),
    ];
    let s = minimum_enclosing_sphere_of(&tri);
    assert!(s.center.length() < 1e-12 && (s.radius - 1.0).abs() < 1e-12);
    // Collinear points: the two ends decide.
    let line = [Vec3::ZERO, Vec3::X, 3.0 * Vec3::X, 2.0 * Vec3::X];
    let s = minimum_enclosing_sphere_of(&line);
    assert!((s.center - 1.5 * Vec3::X).length() < 1e-12 && (s.radius - 1.5).abs() < 1e-12);
    // Coplanar points on a circle, with duplicates.
    let ring: Vec<Vec3> = (0..40)
        .map(|k| {
            let a = (k % 20) as f64 * std::f64::consts::TAU / 20.0;
            Vec3::new(2.0 * a.cos(), 2.0 * a.sin(), 0.5)
        })
        .collect();
    let s = minimum_enclosing_sphere_of(&ring);
    assert!((s.center - Vec3::new(0.0, 0.0, 0.5)).length() < 1e-9 && (s.radius - 2.0).abs() < 1e-9);
    assert_eq!(minimum_enclosing_sphere_of(&[Vec3::X]).radius, 0.0);
    assert!(minimum_enclosing_sphere_of(&[]).radius < 0.0);
}

#[test]
fn it_is_never_larger_than_the_approximate_sphere() {
    for mesh in [
        shapes::bottle(shapes::BottleSize::default(), 64, 16),
        shapes::capsule(0.02, 0.06, 32, 8),
        graspkit_geometry::parts::Part::FlangedCylinder.mesh(),
        graspkit_geometry::household::Household::Aircraft.mesh(),
    ] {
        let exact = minimum_enclosing_sphere(&mesh);
        let (_, approx) = mass::bounding_sphere(&mesh);
        assert!(
            exact.radius <= approx * (1.0 + 1e-12),
            "{}: {exact:?} vs {approx}",
            mesh.name()
        );
        assert!(mass::max_distance(&mesh, exact.center) <= exact.radius * (1.0 + 1e-9));
    }
}
