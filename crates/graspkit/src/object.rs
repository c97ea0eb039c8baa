//! An object prepared for a use case: its mesh at a scale, the planners' view of it, and
//! what the database records of it (content hash, mass properties).

use crate::error::Result;
use crate::mesh::{load_mesh, rows};
use graspkit_database::ObjectProperties;
use graspkit_geometry::mass::MassProperties;
use graspkit_grasp_file::GraspFile;
pub use graspkit_planner::PlanObject;
use std::path::Path;

/// The object's name in grasp files and the database: the file's stem (`bottle.stl` →
/// `bottle`).
pub fn object_name(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "object".into())
}

/// Loads `path` at `scale` and prepares it for planning under `name`.
pub fn prepare_object(path: &Path, scale: f64, name: &str) -> Result<PlanObject> {
    Ok(PlanObject::new(name, load_mesh(path, scale)?))
}

/// The database's record of an object: `mesh_file`'s SHA-256 (when readable) and the mass
/// properties `mp`.
pub fn object_properties(mesh_file: Option<&Path>, mp: &MassProperties) -> ObjectProperties {
    ObjectProperties {
        mesh_sha256: mesh_file.and_then(|p| graspkit_database::sha256_file(p).ok()),
        volume: Some(mp.volume),
        density: Some(mp.density),
        mass: Some(mp.mass),
        inertia: Some(rows(&mp.inertia)),
        mass_source: Some(mp.source.as_str().to_string()),
    }
}

/// What can be learnt of a grasp file's object from its mesh: the path is tried as given
/// and relative to the grasp file's folder; when no mesh can be read nothing is known and
/// the import goes on without it.
pub fn locate_object_properties(grasp_file: &Path, f: &GraspFile) -> ObjectProperties {
    let m = Path::new(&f.object.mesh);
    let candidates = [
        m.to_path_buf(),
        grasp_file.parent().unwrap_or(Path::new(".")).join(m),
    ];
    let Some(path) = candidates.iter().find(|p| p.is_file()) else {
        return ObjectProperties::default();
    };
    let hash = graspkit_database::sha256_file(path).ok();
    match load_mesh(path, f.object.scale) {
        Ok(mesh) => {
            let report = graspkit_geometry::validate(&mesh);
            let mp = graspkit_geometry::mass::mass_properties(
                &mesh,
                &report,
                graspkit_geometry::mass::DEFAULT_DENSITY,
                &mut Vec::new(),
            );
            ObjectProperties {
                mesh_sha256: hash,
                ..object_properties(None, &mp)
            }
        }
        Err(_) => ObjectProperties {
            mesh_sha256: hash,
            ..Default::default()
        },
    }
}
