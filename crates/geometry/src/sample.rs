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
    /// Outward unit normal of the triangle, in O.
    pub normal: Vec3,
    /// Outward unit normal of the smooth surface the mesh approximates, interpolated from
    /// [`Mesh::corner_normals`] (a sampler made with [`SurfaceSampler::smooth`]); the
    /// triangle's normal otherwise.
    pub smooth_normal: Vec3,
    pub triangle: usize,
}

/// Draws points uniformly by area from a mesh's surface with a caller's random source, so
/// planners can interleave sampling with their own seeded streams.
pub struct SurfaceSampler<'a> {
    mesh: &'a Mesh,
    cumulative: Vec<f64>,
    total: f64,
    corner_normals: Option<Vec<[Vec3; 3]>>,
}

impl<'a> SurfaceSampler<'a> {
    pub fn new(mesh: &'a Mesh) -> SurfaceSampler<'a> {
        let mut cumulative = Vec::with_capacity(mesh.triangles().len());
        let mut total = 0.0;
        for t in 0..mesh.triangles().len() {
            total += 0.5 * mesh.scaled_normal(t).length();
            cumulative.push(total);
        }
        SurfaceSampler {
            mesh,
            cumulative,
            total,
            corner_normals: None,
        }
    }

    /// A sampler whose samples also carry smooth normals, with edges sharper than `crease`
    /// radians kept sharp ([`Mesh::corner_normals`]).
    pub fn smooth(mesh: &'a Mesh, crease: f64) -> SurfaceSampler<'a> {
        SurfaceSampler {
            corner_normals: Some(mesh.corner_normals(crease)),
            ..SurfaceSampler::new(mesh)
        }
    }

    /// Total surface area, m².
    pub fn area(&self) -> f64 {
        self.total
    }

    /// One point, uniform by area, with its triangle's outward normal.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> SurfaceSample {
        let target = rng.random::<f64>() * self.total;
        // First triangle whose cumulative area exceeds the target; zero-area triangles
        // have the same cumulative value as their predecessor and are never chosen.
        let t = self
            .cumulative
            .partition_point(|&c| c <= target)
            .min(self.cumulative.len() - 1);
        let [a, b, c] = self.mesh.corners(t);
        let (r1, r2): (f64, f64) = (rng.random(), rng.random());
        let s = r1.sqrt();
        let weights = [1.0 - s, s * (1.0 - r2), s * r2];
        let point = a * weights[0] + b * weights[1] + c * weights[2];
        let normal = self.mesh.scaled_normal(t).normalize_or_zero();
        let smooth_normal = match &self.corner_normals {
            Some(corners) => {
                let n = (0..3).fold(Vec3::ZERO, |n, k| n + corners[t][k] * weights[k]);
                // Opposed corner normals can cancel (a sheet folded flat): keep the face's.
                if n.length() > 1e-6 {
                    n.normalize()
                } else {
                    normal
                }
            }
            None => normal,
        };
        SurfaceSample {
            point,
            normal,
            smooth_normal,
            triangle: t,
        }
    }
}

/// `n` points distributed uniformly by area over the surface. The same `seed` gives the
/// same points on every machine (ChaCha8).
pub fn sample_surface(mesh: &Mesh, n: usize, seed: u64) -> Vec<SurfaceSample> {
    let sampler = SurfaceSampler::new(mesh);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| sampler.sample(&mut rng)).collect()
}
