//! The scene around the object, in the robot's base frame B: a table, bin walls, the
//! neighbours in clutter, as boxes, cylinders and meshes at poses.

use graspkit_geometry::{Mesh, MeshError, MeshQuery, shapes, validate};
use graspkit_spatial::Pose;
use graspkit_spatial::{PoseJson, Vec3, Xyz};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Largest obstacle dimension or mesh scale accepted (metres, or a factor): a robot cell
/// is far smaller, and 1e308 overflows the first product.
pub const MAX_SIZE: f64 = 1e3;

/// A scene file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    #[serde(default)]
    pub objects: Vec<SceneObject>,
}

/// One obstacle: a named shape at `pose` (`X_BS`, its frame in B; boxes and cylinders are
/// centred on their frame, cylinders along its z). `type` is `box` (with `size`),
/// `cylinder` (with `radius` and `height`) or `mesh` (with `path` and optional `scale`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneObject {
    #[serde(default)]
    pub name: Option<String>,
    #[serde(rename = "type")]
    pub kind: String,
    pub pose: PoseJson,
    #[serde(default)]
    pub size: Option<Xyz>,
    #[serde(default)]
    pub radius: Option<f64>,
    #[serde(default)]
    pub height: Option<f64>,
    #[serde(default)]
    pub path: Option<String>,
    #[serde(default)]
    pub scale: Option<f64>,
}

/// An obstacle of a scene file that cannot be built: the object (its name or
/// `objects[i]`) and the problem, with the mesh error behind it.
#[derive(Debug, thiserror::Error)]
#[error("{object}: {message}")]
pub struct SceneError {
    pub object: String,
    pub message: String,
    #[source]
    pub source: Option<graspkit_geometry::MeshError>,
}

/// The scene ready for collision queries: each obstacle as a mesh query in B.
pub struct Scene {
    pub names: Vec<String>,
    pub obstacles: Vec<MeshQuery>,
}

impl Scene {
    pub fn empty() -> Scene {
        Scene {
            names: vec![],
            obstacles: vec![],
        }
    }

    /// Builds the obstacles; mesh paths are relative to `dir`, read by
    /// [`graspkit_geometry::load_mesh`]. Errors name the object.
    pub fn build(file: &SceneFile, dir: &Path) -> Result<Scene, SceneError> {
        Scene::build_with(file, &|path| graspkit_geometry::load_mesh(dir.join(path)))
    }

    /// Builds the obstacles, reading each mesh's `path` with `load` (a service confines
    /// it to a folder). Errors name the object.
    pub fn build_with(
        file: &SceneFile,
        load: &dyn Fn(&str) -> Result<Mesh, MeshError>,
    ) -> Result<Scene, SceneError> {
        let mut names = Vec::new();
        let mut obstacles = Vec::new();
        for (i, o) in file.objects.iter().enumerate() {
            let name = o.name.clone().unwrap_or_else(|| format!("objects[{i}]"));
            let err = |message: String| SceneError {
                object: name.clone(),
                message,
                source: None,
            };
            let X_BS = Pose::try_from(o.pose).map_err(|e| err(format!("pose.{e}")))?;
            let positive = |v: f64, what: &str| {
                if v.is_finite() && v > 0.0 && v <= MAX_SIZE {
                    Ok(v)
                } else {
                    Err(err(format!(
                        "{what} must be a positive number up to {MAX_SIZE}, got {v}"
                    )))
                }
            };
            let need = |v: Option<f64>, what: &str| {
                v.ok_or_else(|| err(format!("a {} needs '{what}'", o.kind)))
                    .and_then(|v| positive(v, what))
            };
            let mesh: Mesh = match o.kind.as_str() {
                "box" => {
                    let size = o.size.ok_or_else(|| err("a box needs 'size'".into()))?;
                    shapes::cuboid(Vec3::new(
                        positive(size.x, "size.x")?,
                        positive(size.y, "size.y")?,
                        positive(size.z, "size.z")?,
                    ))
                }
                "cylinder" => {
                    shapes::cylinder(need(o.radius, "radius")?, need(o.height, "height")?, 48)
                }
                "mesh" => {
                    let path = o
                        .path
                        .as_ref()
                        .ok_or_else(|| err("a mesh needs 'path'".into()))?;
                    let m = load(path).map_err(|e| SceneError {
                        object: name.clone(),
                        message: e.to_string(),
                        source: Some(e),
                    })?;
                    m.scaled(positive(o.scale.unwrap_or(1.0), "scale")?)
                }
                other => {
                    return Err(err(format!(
                        "unknown type '{other}' (box, cylinder or mesh)"
                    )));
                }
            };
            let placed = mesh.transformed(&X_BS);
            obstacles.push(MeshQuery::new(&placed, &validate(&placed)));
            names.push(name);
        }
        Ok(Scene { names, obstacles })
    }
}
