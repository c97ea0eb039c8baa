//! The object as the physics engine sees it: a convex collision shape and mass properties.

use crate::SimError;
use graspkit_geometry::{Mesh, mass, validate};
use graspkit_spatial::Vec3;
use parry3d_f64::shape::SharedShape;

/// Directions whose support points make the simplified hull: a physics step costs about
/// linearly in hull vertices, and a 16k-triangle scan's hull has thousands.
pub const DEFAULT_HULL_DIRECTIONS: usize = 400;

/// A dynamic object for the simulator, in its mesh frame O.
#[derive(Clone)]
pub struct SimObject {
    /// Convex collision shape in O.
    pub shape: SharedShape,
    /// Hull vertices kept.
    pub hull_vertices: usize,
    /// Largest distance from a vertex of the mesh's full convex hull to the simplified hull's
    /// surface (metres): how far inside the true extent the collision shape can be.
    pub hull_error: f64,
    /// Kilograms.
    pub mass: f64,
    /// Centre of mass in O, metres.
    pub center_of_mass: Vec3,
    /// Inertia about the centre of mass, axes of O, kg·m².
    pub inertia: graspkit_spatial::Mat3,
}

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
        if let Some(m) = mass_kg
            && !(m.is_finite() && m > 0.0)
        {
            return Err(SimError::Input(format!(
                "mass must be a positive number of kilograms, got {m}"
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
        let points = support_points(full.vertices(), hull_directions.max(8));
        let shape = SharedShape::convex_hull(&points)
            .ok_or_else(|| SimError::Input("the object's convex hull is degenerate".into()))?;
        let hull_error = full
            .vertices()
            .iter()
            .map(|&p| {
                let proj = shape.project_point(&parry3d_f64::math::Pose::IDENTITY, p, false);
                if proj.is_inside {
                    0.0
                } else {
                    (proj.point - p).length()
                }
            })
            .fold(0.0, f64::max);
        Ok(SimObject {
            shape,
            hull_vertices: points.len(),
            hull_error,
            mass: mp.mass * scale,
            center_of_mass: mp.center_of_mass,
            inertia: mp.inertia * scale,
        })
    }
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
    fn bad_mass_is_an_error() {
        let m = shapes::cuboid(Vec3::splat(0.1));
        for bad in [0.0, -1.0, f64::NAN] {
            assert!(SimObject::new(&m, Some(bad), 1000.0, 64).is_err());
        }
        assert!(SimObject::new(&m, None, 0.0, 64).is_err());
    }
}
