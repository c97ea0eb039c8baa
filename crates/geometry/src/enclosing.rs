//! The minimum enclosing sphere of a point set: Welzl's randomised algorithm in its
//! move-to-front form (Gärtner, "Fast and robust smallest enclosing balls", 1999), expected
//! linear time. Written here because the maintained crate (`miniball` 0.5) builds on
//! nalgebra 0.32, a second copy beside the workspace's; the algorithm is forty lines.

use crate::mesh::Mesh;
use graspkit_spatial::Vec3;
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

/// A sphere: centre (frame of the points) and radius, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub center: Vec3,
    pub radius: f64,
}

impl Sphere {
    /// No points: contains nothing.
    const EMPTY: Sphere = Sphere {
        center: Vec3::ZERO,
        radius: -1.0,
    };

    /// Whether `p` is inside, with a relative slack for rounding.
    fn contains(&self, p: Vec3) -> bool {
        self.radius >= 0.0 && p.distance(self.center) <= self.radius * (1.0 + 1e-12) + 1e-15
    }
}

/// The smallest sphere enclosing the mesh's vertices (Welzl). The vertices are visited in a
/// fixed pseudo-random order, so the result is the same on every run.
pub fn minimum_enclosing_sphere(mesh: &Mesh) -> Sphere {
    minimum_enclosing_sphere_of(mesh.vertices())
}

/// The smallest sphere enclosing `points` (a radius of -1 for none; exact up to rounding,
/// unlike [`crate::mass::bounding_sphere`]'s few-percent approximation).
pub fn minimum_enclosing_sphere_of(points: &[Vec3]) -> Sphere {
    let mut p = points.to_vec();
    // Random order gives the expected linear time; a fixed seed keeps it deterministic.
    p.shuffle(&mut ChaCha8Rng::seed_from_u64(0x5eed));
    let mut support = [Vec3::ZERO; 4];
    let n = p.len();
    move_to_front(&mut p, n, &mut support, 0)
}

/// The smallest sphere enclosing `p[..end]` with `support[..fixed]` on its boundary.
/// Recursion goes at most four deep (one level per boundary point).
fn move_to_front(p: &mut [Vec3], end: usize, support: &mut [Vec3; 4], fixed: usize) -> Sphere {
    let mut ball = circumsphere(&support[..fixed]);
    if fixed == 4 {
        return ball;
    }
    for i in 0..end {
        if !ball.contains(p[i]) {
            support[fixed] = p[i];
            ball = move_to_front(p, i, support, fixed + 1);
            // Points that defined a ball once are likely to again: try them first.
            p[..=i].rotate_right(1);
        }
    }
    ball
}

/// The smallest sphere with all of `s` (at most four points) on its boundary; for a
/// degenerate set (three collinear, four coplanar points) the smallest sphere through a
/// subset that encloses the rest.
fn circumsphere(s: &[Vec3]) -> Sphere {
    match *s {
        [] => Sphere::EMPTY,
        [a] => Sphere {
            center: a,
            radius: 0.0,
        },
        [a, b] => Sphere {
            center: 0.5 * (a + b),
            radius: 0.5 * a.distance(b),
        },
        [a, b, c] => {
            let (u, v) = (b - a, c - a);
            let w = u.cross(v);
            let d = 2.0 * w.length_squared();
            if d <= 1e-30 * (u.length_squared() * v.length_squared()).max(f64::MIN_POSITIVE) {
                return smallest_through_subset(s);
            }
            let center =
                a + (u.length_squared() * v.cross(w) + v.length_squared() * w.cross(u)) / d;
            Sphere {
                center,
                radius: center.distance(a),
            }
        }
        [a, b, c, e] => {
            let (u, v, t) = (b - a, c - a, e - a);
            let d = 2.0 * u.dot(v.cross(t));
            let scale = u.length() * v.length() * t.length();
            if d.abs() <= 1e-12 * scale {
                return smallest_through_subset(s);
            }
            let center = a
                + (u.length_squared() * v.cross(t)
                    + v.length_squared() * t.cross(u)
                    + t.length_squared() * u.cross(v))
                    / d;
            Sphere {
                center,
                radius: center.distance(a),
            }
        }
        _ => unreachable!("a sphere is fixed by at most four boundary points"),
    }
}

/// Of the spheres through all but one point of a degenerate `s`, the smallest that holds
/// every point of `s`.
fn smallest_through_subset(s: &[Vec3]) -> Sphere {
    (0..s.len())
        .map(|skip| {
            let rest: Vec<Vec3> = (0..s.len()).filter(|&k| k != skip).map(|k| s[k]).collect();
            circumsphere(&rest)
        })
        .filter(|b| s.iter().all(|&q| b.contains(q)))
        .min_by(|x, y| x.radius.total_cmp(&y.radius))
        .unwrap_or_else(|| {
            // Rounding left no subset sphere holding all: the one about their centroid
            // reaching every point.
            let c = s.iter().copied().sum::<Vec3>() / s.len() as f64;
            Sphere {
                center: c,
                radius: s.iter().map(|q| q.distance(c)).fold(0.0, f64::max),
            }
        })
}
