//! Mass properties at uniform density, the torque scale `rho`, bounding sphere and
//! principal axes.

use crate::mesh::Mesh;
use crate::validate::MeshReport;
use graspkit_spatial::{Mat3, Vec3};

/// Where the mass properties were computed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassSource {
    /// The closed mesh itself (exact, divergence theorem).
    Mesh,
    /// The convex hull of the vertices, because the mesh is open, non-manifold or
    /// inconsistently oriented (an approximation that over-estimates concave objects).
    ConvexHull,
}

impl MassSource {
    pub fn as_str(self) -> &'static str {
        match self {
            MassSource::Mesh => "mesh",
            MassSource::ConvexHull => "convex_hull",
        }
    }
}

/// Volume integrals of a closed, outward-oriented triangle surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Enclosed volume, m³.
    pub volume: f64,
    /// Centre of mass `p_OCm` in O, metres (uniform density).
    pub center_of_mass: Vec3,
    /// Density used for `mass` and `inertia`, kg/m³.
    pub density: f64,
    /// `density * volume`, kg.
    pub mass: f64,
    /// Inertia tensor about the centre of mass, axes of O, kg·m².
    pub inertia: Mat3,
    pub source: MassSource,
}

/// Default density: water, kg/m³.
pub const DEFAULT_DENSITY: f64 = 1000.0;

/// Exact volume, centre of mass and inertia of the solid bounded by `mesh`, by the
/// divergence theorem: each triangle spans a signed tetrahedron with a reference point
/// (the box centre, to limit cancellation), whose moments have closed forms
/// (∫x dV = d/24·Σv, ∫xxᵀ dV = d/120·(Σ v vᵀ + s sᵀ) with d = 6·signed volume, s = Σv).
///
/// Returns the signed volume's sign unchanged: a negative volume means the triangles face
/// inward. Only meaningful for a closed surface.
pub fn closed_mesh_integrals(mesh: &Mesh) -> (f64, Vec3, Mat3) {
    let (lo, hi) = mesh.bounding_box();
    let r = 0.5 * (lo + hi);
    let mut volume6 = 0.0;
    let mut first = Vec3::ZERO;
    let mut second = Mat3::ZERO;
    for t in 0..mesh.triangles().len() {
        let [a, b, c] = mesh.corners(t);
        let (a, b, c) = (a - r, b - r, c - r);
        let d = a.dot(b.cross(c));
        let s = a + b + c;
        volume6 += d;
        first += d * s;
        second += d * (outer(a, a) + outer(b, b) + outer(c, c) + outer(s, s));
    }
    let volume = volume6 / 6.0;
    let m1 = first / 24.0;
    let m2 = second * (1.0 / 120.0);
    let com_rel = if volume != 0.0 {
        m1 / volume
    } else {
        Vec3::ZERO
    };
    // Second moment about the centre of mass, then I = tr(C)·1 − C.
    let c = m2 - outer(com_rel, com_rel) * volume;
    let inertia = Mat3::from_diagonal(Vec3::splat(c.x_axis.x + c.y_axis.y + c.z_axis.z)) - c;
    (volume, com_rel + r, inertia)
}

fn outer(a: Vec3, b: Vec3) -> Mat3 {
    Mat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// Mass properties at uniform `density` (kg/m³), exact for closed meshes and from the
/// convex hull otherwise (or when the closed mesh encloses no volume). Appends what it
/// decided to `warnings`.
pub fn mass_properties(
    mesh: &Mesh,
    report: &MeshReport,
    density: f64,
    warnings: &mut Vec<String>,
) -> MassProperties {
    if report.watertight && report.orientation_consistent {
        let (volume, com, inertia) = closed_mesh_integrals(mesh);
        let (lo, hi) = (report.bbox_min, report.bbox_max);
        let box_volume = (hi - lo).x * (hi - lo).y * (hi - lo).z;
        if volume.abs() > 1e-9 * box_volume {
            let (volume, inertia) = if volume < 0.0 {
                warnings.push(
                    "the triangles face inward (negative volume); mass properties use the reversed orientation"
                        .into(),
                );
                (-volume, inertia * -1.0)
            } else {
                (volume, inertia)
            };
            return MassProperties {
                volume,
                center_of_mass: com,
                density,
                mass: density * volume,
                inertia: inertia * density,
                source: MassSource::Mesh,
            };
        }
    }
    warnings.push(
        "the mesh is not a closed, consistently oriented surface: mass properties are those of its convex hull"
            .into(),
    );
    let hull = convex_hull(mesh);
    let (volume, com, inertia) = match &hull {
        Some(h) => closed_mesh_integrals(h),
        None => (
            0.0,
            mesh.vertices().iter().sum::<Vec3>() / mesh.vertices().len() as f64,
            Mat3::ZERO,
        ),
    };
    if hull.is_none() {
        warnings.push("the vertices are coplanar: the object has no volume".into());
    }
    MassProperties {
        volume,
        center_of_mass: com,
        density,
        mass: density * volume,
        inertia: inertia * density,
        source: MassSource::ConvexHull,
    }
}

/// The convex hull of the mesh vertices as a closed mesh (parry3d), or `None` when the
/// vertices are coplanar or the hull fails.
pub fn convex_hull(mesh: &Mesh) -> Option<Mesh> {
    let (v, t) = parry3d_f64::transformation::try_convex_hull(mesh.vertices()).ok()?;
    if t.len() < 4 {
        return None;
    }
    Mesh::new(&format!("{} (convex hull)", mesh.name()), v, t).ok()
}

/// Largest distance from `center` to any vertex (metres). With the centre of mass this is
/// the default torque scale length `rho` of CONVENTIONS.md (torques are divided by it).
pub fn max_distance(mesh: &Mesh, center: Vec3) -> f64 {
    mesh.vertices()
        .iter()
        .map(|v| v.distance(center))
        .fold(0.0, f64::max)
}

/// A sphere enclosing all vertices: the smaller of Ritter's sphere and the sphere about the
/// bounding-box centre (which wins on symmetric objects). Within a few percent of the
/// minimal radius, O(n). Centre in O, radius in metres.
pub fn bounding_sphere(mesh: &Mesh) -> (Vec3, f64) {
    let v = mesh.vertices();
    let far = |from: Vec3| {
        v.iter()
            .copied()
            .max_by(|a, b| {
                a.distance_squared(from)
                    .total_cmp(&b.distance_squared(from))
            })
            .unwrap_or(from)
    };
    let a = far(v[0]);
    let b = far(a);
    let mut center = 0.5 * (a + b);
    let mut radius = 0.5 * a.distance(b);
    for &p in v {
        let d = p.distance(center);
        if d > radius {
            let new_radius = 0.5 * (radius + d);
            center += (d - new_radius) / d * (p - center);
            radius = new_radius;
        }
    }
    // Guard against rounding leaving a vertex a hair outside.
    radius = radius.max(max_distance(mesh, center));
    let (lo, hi) = mesh.bounding_box();
    let box_center = 0.5 * (lo + hi);
    let box_radius = max_distance(mesh, box_center);
    if box_radius < radius {
        (box_center, box_radius)
    } else {
        (center, radius)
    }
}

/// Principal axes of the surface (area-weighted PCA, independent of tessellation density).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrincipalAxes {
    /// Area centroid of the surface in O, metres.
    pub centroid: Vec3,
    /// Unit axes in O, by decreasing spread; right-handed (`axes[2] = axes[0] × axes[1]`).
    pub axes: [Vec3; 3],
    /// Area-weighted variance along each axis, m².
    pub variances: [f64; 3],
}

/// Area-weighted principal component analysis of the surface: exact surface integrals
/// (∫x dA = A·s/3, ∫xxᵀ dA = A/12·(Σ v vᵀ + s sᵀ)) rather than vertex statistics, so a
/// finely meshed patch does not dominate.
pub fn principal_axes(mesh: &Mesh) -> PrincipalAxes {
    let (lo, hi) = mesh.bounding_box();
    let r = 0.5 * (lo + hi);
    let mut area = 0.0;
    let mut first = Vec3::ZERO;
    let mut second = Mat3::ZERO;
    for t in 0..mesh.triangles().len() {
        let [a, b, c] = mesh.corners(t);
        let (a, b, c) = (a - r, b - r, c - r);
        let ar = 0.5 * (b - a).cross(c - a).length();
        let s = a + b + c;
        area += ar;
        first += ar / 3.0 * s;
        second += (outer(a, a) + outer(b, b) + outer(c, c) + outer(s, s)) * (ar / 12.0);
    }
    let mean = first / area;
    let cov = (second - outer(mean, mean) * area) * (1.0 / area);
    let m = nalgebra::Matrix3::from_fn(|i, j| cov.col(j)[i]);
    let eig = nalgebra::SymmetricEigen::new(m);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| eig.eigenvalues[j].total_cmp(&eig.eigenvalues[i]));
    let col = |k: usize| {
        let c = eig.eigenvectors.column(order[k]);
        Vec3::new(c[0], c[1], c[2]).normalize()
    };
    let (e0, e1) = (col(0), col(1));
    PrincipalAxes {
        centroid: mean + r,
        axes: [e0, e1, e0.cross(e1)],
        variances: [
            eig.eigenvalues[order[0]].max(0.0),
            eig.eigenvalues[order[1]].max(0.0),
            eig.eigenvalues[order[2]].max(0.0),
        ],
    }
}
