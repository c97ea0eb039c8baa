//! Object meshes: loading at a scale, the validation and mass-properties report of
//! `graspkit mesh info`, and the parametric shapes of `graspkit mesh make`.

use crate::error::{Error, Result};
pub use graspkit_geometry::household::Household;
pub use graspkit_geometry::mass::DEFAULT_DENSITY;
pub use graspkit_geometry::parts::Part;
pub use graspkit_geometry::shapes::BottleSize;
use graspkit_geometry::{Mesh, mass, shapes, validate};
use graspkit_spatial::{Vec3, Xyz};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Checks that `value` (named `what` in the message) is a positive finite number.
pub(crate) fn positive(what: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::bad_input(format!(
            "{what} must be a positive number, got {value}"
        )))
    }
}

/// Longest length of a parametric shape, metres: beyond this its triangles' areas
/// overflow, and no graspable object is that large.
pub const MAX_LENGTH: f64 = 1e6;

/// Checks that a shape's length `value` (named `what`) is positive and at most
/// [`MAX_LENGTH`].
fn extent(what: &str, value: f64) -> Result<f64> {
    positive(what, value)?;
    if value > MAX_LENGTH {
        return Err(Error::bad_input(format!(
            "{what} must be at most {MAX_LENGTH:e} m, got {value:e}"
        )));
    }
    Ok(value)
}

/// The built-in object `path` names: one of the modular-grasping paper's objects
/// ([`Household`]: `ketchup`, `phone`, …), given as a bare name with no extension where no
/// file of that name exists (a file always wins).
pub fn builtin_object(path: &Path) -> Option<Household> {
    if path.extension().is_some() || path.components().count() != 1 || path.exists() {
        return None;
    }
    Household::from_name(path.to_str()?)
}

/// Loads a mesh file (STL, OBJ, PLY) in metres, or a built-in object by name
/// ([`builtin_object`]), and multiplies its coordinates by `scale`.
pub fn load_mesh(path: &Path, scale: f64) -> Result<Mesh> {
    positive("scale", scale)?;
    let mesh = match builtin_object(path) {
        Some(h) => h.mesh(),
        None => graspkit_geometry::load_mesh(path)?,
    };
    Ok(if scale != 1.0 {
        mesh.scaled(scale)
    } else {
        mesh
    })
}

/// `graspkit mesh info`: which mesh, at what scale and density.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshInfoRequest {
    pub file: PathBuf,
    #[serde(default = "one")]
    pub scale: f64,
    /// kg/m³.
    #[serde(default = "water")]
    pub density: f64,
}

fn one() -> f64 {
    1.0
}

fn water() -> f64 {
    mass::DEFAULT_DENSITY
}

/// Validation and mass properties of a mesh, in its frame O (SI units).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeshInfo {
    pub file: String,
    pub scale: f64,
    pub vertices: usize,
    pub triangles: usize,
    pub degenerate_triangles: usize,
    pub boundary_edges: usize,
    pub non_manifold_edges: usize,
    pub watertight: bool,
    pub orientation_consistent: bool,
    pub bbox_min: Xyz,
    pub bbox_max: Xyz,
    /// m².
    pub area: f64,
    /// m³.
    pub volume: f64,
    /// kg/m³.
    pub density: f64,
    /// kg.
    pub mass: f64,
    pub center_of_mass: Xyz,
    /// About the centre of mass, axes of O, kg·m², by rows.
    pub inertia: [[f64; 3]; 3],
    /// `mesh` or `convex_hull` (open meshes).
    pub mass_properties_from: &'static str,
    /// Largest distance from the centre of mass to a vertex, metres.
    pub rho: f64,
    /// 1 / rho (0 for a point).
    pub torque_scale: f64,
    pub bounding_sphere: BoundingSphere,
    pub principal_axes: Axes,
    pub units_hint: Option<String>,
    pub warnings: Vec<String>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BoundingSphere {
    pub center: Xyz,
    pub radius: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Axes {
    pub centroid: Xyz,
    /// Unit, by decreasing spread.
    pub axes: [Xyz; 3],
    /// m².
    pub variances: [f64; 3],
}

/// Rows of a matrix.
pub(crate) fn rows(m: &graspkit_spatial::Mat3) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [m.col(0)[r], m.col(1)[r], m.col(2)[r]])
}

/// `graspkit mesh info`.
pub fn mesh_info(req: &MeshInfoRequest) -> Result<MeshInfo> {
    positive("density", req.density)?;
    let mesh = load_mesh(&req.file, req.scale)?;
    mesh_info_of(
        &mesh,
        &req.file.display().to_string(),
        req.scale,
        req.density,
    )
}

/// What `mesh info` reports of a mesh already loaded (at `scale`, recorded only),
/// named `file` in the report, at `density` kg/m³.
pub fn mesh_info_of(mesh: &Mesh, file: &str, scale: f64, density: f64) -> Result<MeshInfo> {
    let density = positive("density", density)?;
    let report = validate(mesh);
    let mut warnings = report.warnings.clone();
    let mp = mass::mass_properties(mesh, &report, density, &mut warnings);
    let rho = mass::max_distance(mesh, mp.center_of_mass);
    let (sphere_center, sphere_radius) = mass::bounding_sphere(mesh);
    let pca = mass::principal_axes(mesh);
    Ok(MeshInfo {
        file: file.to_string(),
        scale,
        vertices: report.vertices,
        triangles: report.triangles,
        degenerate_triangles: report.degenerate_triangles,
        boundary_edges: report.boundary_edges,
        non_manifold_edges: report.non_manifold_edges,
        watertight: report.watertight,
        orientation_consistent: report.orientation_consistent,
        bbox_min: report.bbox_min.into(),
        bbox_max: report.bbox_max.into(),
        area: mesh.area(),
        volume: mp.volume,
        density: mp.density,
        mass: mp.mass,
        center_of_mass: mp.center_of_mass.into(),
        inertia: rows(&mp.inertia),
        mass_properties_from: mp.source.as_str(),
        rho,
        torque_scale: if rho > 0.0 { 1.0 / rho } else { 0.0 },
        bounding_sphere: BoundingSphere {
            center: sphere_center.into(),
            radius: sphere_radius,
        },
        principal_axes: Axes {
            centroid: pca.centroid.into(),
            axes: pca.axes.map(Xyz::from),
            variances: pca.variances,
        },
        units_hint: report.units_hint,
        warnings,
    })
}

/// Most vertices around a ring or rings along a shape `make_mesh` builds.
pub const MAX_SEGMENTS: usize = 100_000;

/// `graspkit mesh make`'s vertices around each ring of a round shape, when not given.
pub const DEFAULT_SEGMENTS: usize = 64;
/// `graspkit mesh make`'s rings (sphere pole to pole, capsule hemisphere, bottle shoulder).
pub const DEFAULT_RINGS: usize = 32;

fn default_segments() -> usize {
    DEFAULT_SEGMENTS
}

fn default_rings() -> usize {
    DEFAULT_RINGS
}

/// A parametric object, SI units; round shapes have `segments` vertices around each ring
/// ([`DEFAULT_SEGMENTS`] and [`DEFAULT_RINGS`] when a file or a call leaves them out).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeSpec {
    /// Edge lengths along x, y, z, centred on the origin.
    Box { size: [f64; 3] },
    Sphere {
        radius: f64,
        #[serde(default = "default_segments")]
        segments: usize,
        #[serde(default = "default_rings")]
        rings: usize,
    },
    /// Along z, centred.
    Cylinder {
        radius: f64,
        height: f64,
        #[serde(default = "default_segments")]
        segments: usize,
    },
    /// Along z; `length` between the hemisphere centres, `rings` per hemisphere.
    Capsule {
        radius: f64,
        length: f64,
        #[serde(default = "default_segments")]
        segments: usize,
        #[serde(default = "default_rings")]
        rings: usize,
    },
    /// A thin curved object: a spheroid `length` long along its arc and `2 radius` thick,
    /// bent by `bend` radians (see `shapes::banana`); `rings` from tip to tip.
    Banana {
        radius: f64,
        length: f64,
        bend: f64,
        #[serde(default = "default_segments")]
        segments: usize,
        #[serde(default = "default_rings")]
        rings: usize,
    },
    /// `rings` in the shoulder.
    Bottle {
        size: shapes::BottleSize,
        #[serde(default = "default_segments")]
        segments: usize,
        #[serde(default = "default_rings")]
        rings: usize,
    },
    /// One of the industrial test parts of the synthesis table (fixed dimensions).
    Part {
        part: graspkit_geometry::parts::Part,
    },
    /// One of the modular-grasping paper's objects (fixed dimensions).
    Household { object: Household },
    /// A mug without its handle.
    Cup {
        radius: f64,
        height: f64,
        wall: f64,
        #[serde(default = "default_segments")]
        segments: usize,
    },
}

/// What `make_mesh` wrote.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MadeMesh {
    pub file: PathBuf,
    pub vertices: usize,
    pub triangles: usize,
}

/// Builds the shape; errors name the parameter.
pub fn shape_mesh(spec: &ShapeSpec) -> Result<Mesh> {
    let (segments, rings) = match *spec {
        ShapeSpec::Box { .. } | ShapeSpec::Part { .. } | ShapeSpec::Household { .. } => (3, 1),
        ShapeSpec::Sphere {
            segments, rings, ..
        }
        | ShapeSpec::Capsule {
            segments, rings, ..
        }
        | ShapeSpec::Bottle {
            segments, rings, ..
        }
        | ShapeSpec::Banana {
            segments, rings, ..
        } => (segments, rings),
        ShapeSpec::Cylinder { segments, .. } | ShapeSpec::Cup { segments, .. } => (segments, 1),
    };
    if segments < 3 {
        return Err(Error::bad_input(format!(
            "segments must be at least 3, got {segments}"
        )));
    }
    if segments > MAX_SEGMENTS || rings > MAX_SEGMENTS {
        return Err(Error::bad_input(format!(
            "segments and rings are limited to {MAX_SEGMENTS}"
        )));
    }
    let rings = rings.max(1);
    Ok(match *spec {
        ShapeSpec::Part { part } => part.mesh(),
        ShapeSpec::Household { object } => object.mesh(),
        ShapeSpec::Box { size } => {
            for (axis, v) in ["x", "y", "z"].iter().zip(size) {
                extent(&format!("size ({axis})"), v)?;
            }
            shapes::cuboid(Vec3::from(size))
        }
        ShapeSpec::Sphere { radius, .. } => {
            if rings < 2 {
                return Err(Error::bad_input("rings must be at least 2 for a sphere"));
            }
            shapes::sphere(extent("radius", radius)?, segments, rings)
        }
        ShapeSpec::Cylinder { radius, height, .. } => shapes::cylinder(
            extent("radius", radius)?,
            extent("height", height)?,
            segments,
        ),
        ShapeSpec::Capsule { radius, length, .. } => shapes::capsule(
            extent("radius", radius)?,
            extent("length", length)?,
            segments,
            rings,
        ),
        ShapeSpec::Banana {
            radius,
            length,
            bend,
            ..
        } => {
            let (radius, length) = (extent("radius", radius)?, extent("length", length)?);
            if !(bend > 0.0 && bend < std::f64::consts::TAU) {
                return Err(Error::bad_input(format!(
                    "bend must be between 0 and 2π radians, got {bend}"
                )));
            }
            if radius >= length / bend {
                return Err(Error::bad_input(format!(
                    "radius {radius} m must be below the arc's radius length / bend = {} m",
                    length / bend
                )));
            }
            shapes::banana(radius, length, bend, segments, rings)
        }
        ShapeSpec::Bottle { size, .. } => {
            for (what, v) in [
                ("body-radius", size.body_radius),
                ("body-height", size.body_height),
                ("shoulder-height", size.shoulder_height),
                ("neck-radius", size.neck_radius),
                ("neck-height", size.neck_height),
            ] {
                extent(what, v)?;
            }
            if size.neck_radius > size.body_radius {
                return Err(Error::bad_input("neck-radius must not exceed body-radius"));
            }
            shapes::bottle(size, segments, rings)
        }
        ShapeSpec::Cup {
            radius,
            height,
            wall,
            ..
        } => {
            let (r, h, wall) = (
                extent("radius", radius)?,
                extent("height", height)?,
                extent("wall", wall)?,
            );
            if wall >= r || wall >= h {
                return Err(Error::bad_input(
                    "wall must be thinner than the radius and the height",
                ));
            }
            shapes::cup(r, h, wall, segments)
        }
    })
}

/// `graspkit mesh make`: builds the shape and writes it (STL or OBJ by extension).
pub fn make_mesh(spec: &ShapeSpec, file: &Path) -> Result<MadeMesh> {
    let mesh = shape_mesh(spec)?;
    graspkit_geometry::write_mesh(&mesh, file)?;
    Ok(MadeMesh {
        file: file.to_path_buf(),
        vertices: mesh.vertices().len(),
        triangles: mesh.triangles().len(),
    })
}

/// A mesh from vertex positions (metres, in O) and triangles (vertex indices,
/// counter-clockwise seen from outside), checked and welded as a file's mesh is; `name`
/// names it in errors and reports. Vertices beyond [`graspkit_spatial::MAX_COORDINATE`]
/// are refused (1e308 passes a finiteness check but overflows the first mass integral).
pub fn mesh_from_arrays(name: &str, vertices: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Result<Mesh> {
    use graspkit_spatial::MAX_COORDINATE;
    if let Some(i) = vertices
        .iter()
        .position(|v| v.is_finite() && v.abs().max_element() > MAX_COORDINATE)
    {
        return Err(Error::bad_input(format!(
            "{name}: vertex {i} lies more than {MAX_COORDINATE} m from the origin ({:?})",
            vertices[i].to_array()
        )));
    }
    Ok(Mesh::new(name, vertices, triangles)?)
}
