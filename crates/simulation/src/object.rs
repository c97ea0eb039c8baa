//! The object as the physics engine sees it: a convex collision shape and mass properties.

use crate::SimError;
use graspkit_geometry::{Mesh, mass, validate};
use graspkit_spatial::Vec3;
use parry3d_f64::shape::SharedShape;

/// Directions whose support points make the simplified hull: a physics step costs about
/// linearly in hull vertices, and a 16k-triangle scan's hull has thousands.
pub const DEFAULT_HULL_DIRECTIONS: usize = 400;

/// The object's collision shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CollisionModel {
    /// One convex hull (fast; fills concave parts such as a mug's inside).
    Hull,
    /// V-HACD convex decomposition (parry's), each part simplified like the hull.
    Decomposition,
}

/// Parameters of the decomposition (part of the cache key).
const VHACD_RESOLUTION: u32 = 64;
const VHACD_CONCAVITY: f64 = 0.005;

/// A dynamic object for the simulator, in its mesh frame O.
#[derive(Clone)]
pub struct SimObject {
    /// Collision shape in O: a convex hull or a compound of convex parts.
    pub shape: SharedShape,
    /// Hull vertices kept (over all parts).
    pub hull_vertices: usize,
    /// Convex parts (1 for the hull).
    pub parts: usize,
    /// Largest distance from a mesh vertex (the full hull's, for [`CollisionModel::Hull`])
    /// outside the collision shape to its surface (metres): how far inside the true extent
    /// the collision shape can be.
    pub hull_error: f64,
    /// Kilograms.
    pub mass: f64,
    /// Centre of mass in O, metres.
    pub center_of_mass: Vec3,
    /// Inertia about the centre of mass, axes of O, kg·m².
    pub inertia: graspkit_spatial::Mat3,
    /// A finer collision shape (a convex decomposition, same mass properties) for the
    /// grasps whose open hand overlaps this one: the hull fills concavities (a mug's
    /// inside, a bottle's shoulder) that the planner, checking the mesh, reaches into.
    pub fallback: Option<std::sync::Arc<SimObject>>,
}

/// Heaviest object simulated, kg.
pub const MAX_MASS: f64 = 1e4;

impl SimObject {
    /// The object for `mesh`: collision from the convex hull simplified to the support
    /// points of `hull_directions` directions, mass properties from the mesh at uniform
    /// density (the hull's for open meshes), scaled to `mass` kg when given, else at
    /// `density` kg/m³.
    pub fn new(
        mesh: &Mesh,
        mass_kg: Option<f64>,
        density: f64,
        hull_directions: usize,
    ) -> Result<SimObject, SimError> {
        Self::with_collision(
            mesh,
            mass_kg,
            density,
            hull_directions,
            CollisionModel::Hull,
            None,
        )
    }

    /// As [`SimObject::new`] with the collision model chosen. A decomposition is costly
    /// (V-HACD voxelises the mesh), so with `cache_dir` its parts are stored there under
    /// the SHA-256 of the mesh and the parameters, and read back next time.
    pub fn with_collision(
        mesh: &Mesh,
        mass_kg: Option<f64>,
        density: f64,
        hull_directions: usize,
        collision: CollisionModel,
        cache_dir: Option<&std::path::Path>,
    ) -> Result<SimObject, SimError> {
        // Regression: 1e308 kg passed and the inertia overflowed to infinity; no object a
        // hand lifts comes near this bound.
        if let Some(m) = mass_kg
            && !(m.is_finite() && m > 0.0 && m <= MAX_MASS)
        {
            return Err(SimError::Input(format!(
                "mass must be a positive number of kilograms up to {MAX_MASS:e}, got {m:e}"
            )));
        }
        if !(density.is_finite() && density > 0.0) {
            return Err(SimError::Input(format!(
                "density must be a positive number of kg/m³, got {density}"
            )));
        }
        let report = validate(mesh);
        let mut warnings = Vec::new();
        let mp = mass::mass_properties(mesh, &report, density, &mut warnings);
        if !(mp.mass.is_finite() && mp.mass > 0.0) {
            return Err(SimError::Input(
                "the object encloses no volume, so it has no mass; give --mass".into(),
            ));
        }
        let scale = mass_kg.map_or(1.0, |m| m / mp.mass);
        let full = mass::convex_hull(mesh)
            .ok_or_else(|| SimError::Input("the object's convex hull is degenerate".into()))?;
        let (shape, hull_vertices, parts, check): (SharedShape, usize, usize, &[Vec3]) =
            match collision {
                CollisionModel::Hull => {
                    let points = support_points(full.vertices(), hull_directions.max(8));
                    let shape = SharedShape::convex_hull(&points).ok_or_else(|| {
                        SimError::Input("the object's convex hull is degenerate".into())
                    })?;
                    (shape, points.len(), 1, full.vertices())
                }
                CollisionModel::Decomposition => {
                    let parts = decomposition(mesh, cache_dir)?;
                    let mut shapes = Vec::new();
                    let mut count = 0;
                    for p in &parts {
                        let pts = support_points(p, hull_directions.max(8));
                        if let Some(c) = SharedShape::convex_hull(&pts) {
                            count += pts.len();
                            shapes.push((graspkit_spatial::Pose::IDENTITY, c));
                        }
                    }
                    if shapes.is_empty() {
                        return Err(SimError::Input(
                            "the convex decomposition produced no parts".into(),
                        ));
                    }
                    let n = shapes.len();
                    (SharedShape::compound(shapes), count, n, mesh.vertices())
                }
            };
        let hull_error = check
            .iter()
            .map(|&p| {
                let proj = shape.project_point(&graspkit_spatial::Pose::IDENTITY, p, false);
                if proj.is_inside {
                    0.0
                } else {
                    (proj.point - p).length()
                }
            })
            .fold(0.0, f64::max);
        Ok(SimObject {
            shape,
            hull_vertices,
            parts,
            hull_error,
            mass: mp.mass * scale,
            center_of_mass: mp.center_of_mass,
            inertia: mp.inertia * scale,
            fallback: None,
        })
    }
}

/// The vertex sets of the V-HACD parts of `mesh`, from `cache_dir` when computed before.
fn decomposition(
    mesh: &Mesh,
    cache_dir: Option<&std::path::Path>,
) -> Result<Vec<Vec<Vec3>>, SimError> {
    use sha2::{Digest, Sha256};
    let mut h = Sha256::new();
    h.update(format!("vhacd/1 {VHACD_RESOLUTION} {VHACD_CONCAVITY}").as_bytes());
    for v in mesh.vertices() {
        for c in [v.x, v.y, v.z] {
            h.update(c.to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        for i in t {
            h.update(i.to_le_bytes());
        }
    }
    let key: String = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
    let path = cache_dir.map(|d| d.join(format!("{key}.json")));
    if let Some(p) = &path
        && let Ok(text) = graspkit_files::read_to_string(p)
        && let Ok(parts) = serde_json::from_str::<Vec<Vec<[f64; 3]>>>(&text)
    {
        return Ok(parts
            .into_iter()
            .map(|p| p.into_iter().map(Vec3::from_array).collect())
            .collect());
    }
    let params = parry3d_f64::transformation::vhacd::VHACDParameters {
        resolution: VHACD_RESOLUTION,
        concavity: VHACD_CONCAVITY,
        ..Default::default()
    };
    let vhacd = parry3d_f64::transformation::vhacd::VHACD::decompose(
        &params,
        mesh.vertices(),
        mesh.triangles(),
        true,
    );
    let parts: Vec<Vec<Vec3>> = vhacd
        .compute_exact_convex_hulls(mesh.vertices(), mesh.triangles())
        .into_iter()
        .map(|(v, _)| v)
        .filter(|v| v.len() >= 4)
        .collect();
    if let Some(p) = &path {
        // A cache: failing to write it only costs time next run.
        let arrays: Vec<Vec<[f64; 3]>> = parts
            .iter()
            .map(|p| p.iter().map(|v| v.to_array()).collect())
            .collect();
        if let Ok(text) = serde_json::to_string(&arrays) {
            let _ = std::fs::create_dir_all(p.parent().unwrap_or(p))
                .and_then(|_| graspkit_files::write_atomically(p, text.as_bytes()));
        }
    }
    Ok(parts)
}

/// The distinct support points of `points` in `n` directions spread evenly over the sphere
/// (a Fibonacci lattice).
fn support_points(points: &[Vec3], n: usize) -> Vec<Vec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut chosen: Vec<usize> = (0..n)
        .filter_map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let phi = golden * i as f64;
            let d = Vec3::new(r * phi.cos(), r * phi.sin(), z);
            points
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.dot(d).total_cmp(&b.1.dot(d)))
                .map(|(k, _)| k)
        })
        .collect();
    chosen.sort_unstable();
    chosen.dedup();
    chosen.into_iter().map(|k| points[k]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_geometry::shapes;

    #[test]
    fn a_box_keeps_its_corners_and_its_mass() {
        let m = shapes::cuboid(Vec3::new(0.1, 0.2, 0.3));
        let o = SimObject::new(&m, Some(2.0), 1000.0, 64).unwrap();
        assert_eq!(o.hull_vertices, 8);
        assert!(o.hull_error < 1e-12);
        assert!((o.mass - 2.0).abs() < 1e-12);
        // Box inertia: m (b² + c²) / 12 about x.
        let ixx = 2.0 * (0.2f64.powi(2) + 0.3f64.powi(2)) / 12.0;
        assert!(
            (o.inertia.x_axis.x - ixx).abs() < 1e-9,
            "{}",
            o.inertia.x_axis.x
        );
        let dense = SimObject::new(&m, None, 500.0, 64).unwrap();
        assert!((dense.mass - 500.0 * 0.006).abs() < 1e-9);
    }

    #[test]
    fn a_fine_sphere_is_simplified_within_a_fraction_of_a_millimetre() {
        let m = shapes::sphere(0.04, 128, 64);
        let o = SimObject::new(&m, None, 1000.0, DEFAULT_HULL_DIRECTIONS).unwrap();
        assert!(o.hull_vertices <= DEFAULT_HULL_DIRECTIONS);
        assert!(o.hull_vertices > 100);
        assert!(o.hull_error < 5e-4, "{}", o.hull_error);
    }

    #[test]
    fn a_mug_decomposes_into_parts_that_leave_its_inside_open() {
        let m = shapes::cup(0.04, 0.1, 0.005, 32);
        let dir = std::env::temp_dir().join(format!("graspkit-vhacd-{}", std::process::id()));
        let decompose = || {
            SimObject::with_collision(
                &m,
                Some(0.25),
                1000.0,
                64,
                CollisionModel::Decomposition,
                Some(&dir),
            )
            .unwrap()
        };
        let t = std::time::Instant::now();
        let o = decompose();
        let first = t.elapsed();
        assert!(o.parts > 3, "{} parts", o.parts);
        // A point inside the cup, on its axis, is outside the collision shape (the hull
        // contains it).
        let inside = Vec3::new(0.0, 0.0, 0.06);
        let id = graspkit_spatial::Pose::IDENTITY;
        assert!(!o.shape.contains_point(&id, inside));
        let hull = SimObject::new(&m, Some(0.25), 1000.0, 64).unwrap();
        assert!(hull.shape.contains_point(&id, inside));
        // The second time comes from the cache, and is the same.
        let t = std::time::Instant::now();
        let again = decompose();
        assert!(t.elapsed() < first, "{:?} vs {first:?}", t.elapsed());
        assert_eq!(again.parts, o.parts);
        assert_eq!(again.hull_vertices, o.hull_vertices);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn bad_mass_is_an_error() {
        let m = shapes::cuboid(Vec3::splat(0.1));
        for bad in [0.0, -1.0, f64::NAN] {
            assert!(SimObject::new(&m, Some(bad), 1000.0, 64).is_err());
        }
        assert!(SimObject::new(&m, None, 0.0, 64).is_err());
    }
}
