//! The object as the planners see it: the mesh, its queries, mass properties and size.

use graspkit_geometry::mass::{self, PrincipalAxes};
use graspkit_geometry::{Mesh, MeshQuery, MeshReport, validate};
use graspkit_mechanics::ObjectFrame;
use graspkit_quality::QualityModel;
use graspkit_spatial::Vec3;

/// An object prepared for planning, in its own frame O (metres).
pub struct PlanObject {
    pub name: String,
    pub mesh: Mesh,
    pub report: MeshReport,
    pub query: MeshQuery,
    /// Centre of mass (uniform density; the convex hull's for open meshes), in O.
    pub center_of_mass: Vec3,
    /// Mass properties at the default density (1000 kg/m³).
    pub mass: mass::MassProperties,
    /// Largest distance from the centre of mass to a vertex: the torque scale rho, metres.
    pub rho: f64,
    /// Enclosing sphere (centre in O, radius in metres).
    pub bounding_center: Vec3,
    pub bounding_radius: f64,
    pub axes: PrincipalAxes,
    /// Area-weighted outward vertex normals (unit, or zero where undefined).
    pub vertex_normals: Vec<Vec3>,
    /// What was noticed while preparing it (open mesh, millimetre-sized, ...).
    pub warnings: Vec<String>,
}

/// Objects larger than this (enclosing radius, metres) are probably in millimetres.
const SUSPICIOUS_RADIUS: f64 = 2.0;

impl PlanObject {
    pub fn new(name: &str, mesh: Mesh) -> PlanObject {
        let report = validate(&mesh);
        let mut warnings = report.warnings.clone();
        let mp = mass::mass_properties(&mesh, &report, mass::DEFAULT_DENSITY, &mut warnings);
        let rho = mass::max_distance(&mesh, mp.center_of_mass).max(1e-9);
        let (bounding_center, bounding_radius) = mass::bounding_sphere(&mesh);
        if bounding_radius > SUSPICIOUS_RADIUS {
            warnings.push(format!(
                "the object is {:.1} m across; if its units are millimetres, scale it by 0.001",
                2.0 * bounding_radius
            ));
        }
        let axes = mass::principal_axes(&mesh);
        let query = MeshQuery::new(&mesh, &report);
        let vertex_normals = mesh.vertex_normals();
        PlanObject {
            name: name.to_string(),
            mesh,
            report,
            query,
            center_of_mass: mp.center_of_mass,
            mass: mp,
            rho,
            bounding_center,
            bounding_radius,
            axes,
            vertex_normals,
            warnings,
        }
    }

    /// The quality model for this object: torques about the centre of mass over rho.
    pub fn frame(&self, mu: f64, edges: usize) -> ObjectFrame {
        ObjectFrame {
            center: self.center_of_mass,
            model: QualityModel::with_rho(mu, edges, self.rho),
        }
    }
}
