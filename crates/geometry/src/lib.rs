//! Object geometry for grasp planning.
//!
//! - [`Mesh`]: a validated triangle mesh in the object frame O (metres), with face and
//!   area-weighted vertex normals.
//! - [`io`]: [`load_mesh`] / [`parse_mesh`] for STL (ASCII, binary), OBJ and PLY (ASCII,
//!   binary); [`write_mesh`] for STL and OBJ, atomic.
//! - [`validate()`]: the [`MeshReport`] (open and non-manifold edges, orientation, units hint).
//! - [`mass`]: volume, centre of mass and inertia (exact for closed meshes, convex hull
//!   otherwise), `rho`, bounding sphere, principal axes.
//! - [`MeshQuery`]: BVH queries — closest point with normal, first and all ray hits,
//!   inside/outside and signed distance; [`OrientedBox`] overlap and time of impact
//!   ([`box_query`]).
//! - [`sample_surface`]: seeded area-weighted surface samples.
//! - [`Patches`]: the smooth surfaces of a mesh, split where it bends by more than a
//!   crease angle.
//! - [`shapes`]: box, sphere, cylinder, capsule, bottle and banana meshes.
//!
//! ```
//! use graspkit_geometry::{shapes, validate, mass};
//! let mesh = shapes::cuboid(graspkit_spatial::Vec3::new(0.1, 0.2, 0.3));
//! let report = validate(&mesh);
//! assert!(report.watertight);
//! let mut warnings = vec![];
//! let m = mass::mass_properties(&mesh, &report, 1000.0, &mut warnings);
//! assert!((m.volume - 0.006).abs() < 1e-15);
//! ```

pub mod box_query;
pub mod enclosing;
pub mod error;
pub mod household;
pub mod io;
pub mod mass;
pub mod mesh;
pub mod parts;
pub mod patches;
pub mod query;
pub mod sample;
pub mod shapes;
pub mod validate;
mod weld;

pub use box_query::{BoxHit, OrientedBox};
pub use error::MeshError;
pub use io::{MeshFormat, load_mesh, parse_mesh, write_mesh};
pub use mass::{MassProperties, MassSource, PrincipalAxes};
pub use mesh::Mesh;
pub use patches::Patches;
pub use query::{ClosestPoint, MeshQuery, RayHit};
pub use sample::{SurfaceSample, SurfaceSampler, sample_surface};
pub use validate::{MeshReport, validate};
pub use weld::weld_vertices;
