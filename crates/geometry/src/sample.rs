//! Seeded, area-weighted sampling of points on the surface.

use crate::mesh::Mesh;
use graspkit_spatial::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A point on the surface with the outward normal of its triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceSample {
    /// `p_OS` in O, metres.
    pub point: Vec3,
    /// Outward unit normal in O.
    pub normal: Vec3,
    pub triangle: usize,
}

/// `n` points distributed uniformly by area over the surface. The same `seed` gives the
/// same points on every machine (ChaCha8).
pub fn sample_surface(mesh: &Mesh, n: usize, seed: u64) -> Vec<SurfaceSample> {
    let mut cumulative = Vec::with_capacity(mesh.triangles().len());
    let mut total = 0.0;
    for t in 0..mesh.triangles().len() {
        total += 0.5 * mesh.scaled_normal(t).length();
        cumulative.push(total);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let target = rng.random::<f64>() * total;
            // First triangle whose cumulative area exceeds the target; zero-area triangles
            // have the same cumulative value as their predecessor and are never chosen.
            let t = cumulative
                .partition_point(|&c| c <= target)
                .min(cumulative.len() - 1);
            let [a, b, c] = mesh.corners(t);
            let (r1, r2): (f64, f64) = (rng.random(), rng.random());
            let s = r1.sqrt();
            let point = a * (1.0 - s) + b * (s * (1.0 - r2)) + c * (s * r2);
            SurfaceSample {
                point,
                normal: mesh.scaled_normal(t).normalize_or_zero(),
                triangle: t,
            }
        })
        .collect()
}
