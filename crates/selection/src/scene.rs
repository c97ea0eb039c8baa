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
/// centred on their frame, cylinders along its z), tagged by `type` in files.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SceneObject {
    /// Edge lengths `size`, metres.
    Box {
        #[serde(default)]
        name: Option<String>,
        pose: PoseJson,
        size: Xyz,
    },
    /// Along z of its frame; metres.
    Cylinder {
        #[serde(default)]
        name: Option<String>,
        pose: PoseJson,
        radius: f64,
        height: f64,
    },
    /// A mesh file (`path`, relative to the scene file or the service's mesh folder),
    /// scaled by `scale` (default 1).
    Mesh {
        #[serde(default)]
        name: Option<String>,
        pose: PoseJson,
        path: String,
        #[serde(default)]
        scale: Option<f64>,
    },
}

impl SceneObject {
    /// The name the file gives, if any.
    pub fn name(&self) -> Option<&str> {
        match self {
            SceneObject::Box { name, .. }
            | SceneObject::Cylinder { name, .. }
            | SceneObject::Mesh { name, .. } => name.as_deref(),
        }
    }

    /// `X_BS` as written.
    pub fn pose(&self) -> PoseJson {
        match self {
            SceneObject::Box { pose, .. }
            | SceneObject::Cylinder { pose, .. }
            | SceneObject::Mesh { pose, .. } => *pose,
        }
    }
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

/// The scene ready for collision queries: each obstacle as a mesh query in B (for the
/// gripper), and as the arm's motion planner sees it (boxes and cylinders as solids,
/// meshes as meshes).
pub struct Scene {
    pub names: Vec<String>,
    pub obstacles: Vec<MeshQuery>,
    pub motion: Vec<graspkit_motion::Obstacle>,
}

impl Scene {
    pub fn empty() -> Scene {
        Scene {
            names: vec![],
            obstacles: vec![],
            motion: vec![],
        }
    }

    /// The index of the obstacle named `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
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
        let mut motion = Vec::new();
        for (i, o) in file.objects.iter().enumerate() {
            let name = o
                .name()
                .map_or_else(|| format!("objects[{i}]"), str::to_string);
            let err = |message: String| SceneError {
                object: name.clone(),
                message,
                source: None,
            };
            let X_BS = Pose::try_from(o.pose()).map_err(|e| err(format!("pose.{e}")))?;
            let positive = |v: f64, what: &str| {
                if v.is_finite() && v > 0.0 && v <= MAX_SIZE {
                    Ok(v)
                } else {
                    Err(err(format!(
                        "{what} must be a positive number up to {MAX_SIZE}, got {v}"
                    )))
                }
            };
            let mesh: Mesh = match o {
                SceneObject::Box { size, .. } => {
                    let size = Vec3::new(
                        positive(size.x, "size.x")?,
                        positive(size.y, "size.y")?,
                        positive(size.z, "size.z")?,
                    );
                    motion.push(graspkit_motion::box_obstacle(&name, X_BS, size));
                    shapes::cuboid(size)
                }
                SceneObject::Cylinder { radius, height, .. } => {
                    let (r, h) = (positive(*radius, "radius")?, positive(*height, "height")?);
                    motion.push(graspkit_motion::cylinder_obstacle(&name, X_BS, r, h));
                    shapes::cylinder(r, h, 48)
                }
                SceneObject::Mesh { path, scale, .. } => {
                    let m = load(path).map_err(|e| SceneError {
                        object: name.clone(),
                        message: e.to_string(),
                        source: Some(e),
                    })?;
                    m.scaled(positive(scale.unwrap_or(1.0), "scale")?)
                }
            };
            let placed = mesh.transformed(&X_BS);
            let report = validate(&placed);
            if matches!(o, SceneObject::Mesh { .. }) {
                motion.push(graspkit_motion::Obstacle {
                    name: name.clone(),
                    X_BS: Pose::IDENTITY,
                    shape: graspkit_motion::ObstacleShape::Mesh(std::sync::Arc::new(
                        MeshQuery::new(&placed, &report),
                    )),
                });
            }
            obstacles.push(MeshQuery::new(&placed, &report));
            names.push(name);
        }
        Ok(Scene {
            names,
            obstacles,
            motion,
        })
    }
}
