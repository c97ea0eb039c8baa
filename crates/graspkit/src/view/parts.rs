//! Triangle meshes as the viewer page draws them, and where an object's mesh is found.

use crate::access::{confined, mesh_folder};
use crate::error::{Error, ErrorKind, Result};
use crate::mesh::builtin_object;
use graspkit_geometry::Mesh;
use graspkit_scene::ScenePart;
use graspkit_spatial::Vec3;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Largest object mesh file the viewer reads (bytes): a 64 MiB STL holds 1.3 M triangles,
/// more than a browser draws smoothly.
pub const MAX_MESH_BYTES: u64 = 64 << 20;

/// A triangle mesh as flat arrays (three.js `BufferGeometry` attributes): `positions` are
/// x, y, z per vertex in metres (single precision: the page draws in `f32`), `indices`
/// three per triangle, counter-clockwise seen from outside.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeshView {
    pub positions: Vec<f32>,
    pub indices: Vec<u32>,
}

impl MeshView {
    pub fn new(vertices: &[Vec3], triangles: &[[u32; 3]]) -> MeshView {
        MeshView {
            positions: vertices
                .iter()
                .flat_map(|v| [v.x as f32, v.y as f32, v.z as f32])
                .collect(),
            indices: triangles.iter().flatten().copied().collect(),
        }
    }

    pub fn of(mesh: &Mesh) -> MeshView {
        MeshView::new(mesh.vertices(), mesh.triangles())
    }
}

/// One named, coloured part (a gripper link) with its triangles in the frame the
/// context names.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PartView {
    pub name: String,
    /// Red, green, blue, alpha in [0, 1].
    pub rgba: [f32; 4],
    pub mesh: MeshView,
}

impl From<&ScenePart> for PartView {
    fn from(p: &ScenePart) -> PartView {
        PartView {
            name: p.name.clone(),
            rgba: p.rgba,
            mesh: MeshView::new(&p.vertices, &p.triangles),
        }
    }
}

/// Where the viewer looks for the mesh files grasp files and recordings name: the
/// operator's mesh folder only (paths inside it, then the bare file name), or, without
/// one, the path as written and then beside `beside` (the database or recording).
#[derive(Clone, Debug)]
pub enum MeshLookup {
    /// Canonical folder.
    Folder(PathBuf),
    Beside(PathBuf),
}

impl MeshLookup {
    /// `--mesh-dir` checked to be a folder, or the folder of `beside`.
    pub fn new(mesh_dir: Option<&Path>, beside: &Path) -> Result<MeshLookup> {
        let Some(d) = mesh_dir else {
            let folder = beside.parent().unwrap_or(Path::new("."));
            return Ok(MeshLookup::Beside(folder.to_path_buf()));
        };
        Ok(MeshLookup::Folder(mesh_folder(d)?))
    }

    /// The file `written` names, if one is found (see [`MeshLookup`]).
    fn locate(&self, written: &str) -> Option<PathBuf> {
        match self {
            MeshLookup::Folder(root) => confined(root, written).or_else(|| {
                let name = Path::new(written).file_name()?.to_str()?;
                confined(root, name)
            }),
            MeshLookup::Beside(folder) => [PathBuf::from(written), folder.join(written)]
                .into_iter()
                .find(|p| p.is_file()),
        }
    }

    /// The mesh `written` names at `scale` (a built-in object's name, or a file found as
    /// [`MeshLookup`] says), with the file it came from; `Err` says why none could be
    /// shown, naming `written`.
    pub fn load(&self, written: &str, scale: f64) -> Result<(Mesh, Option<PathBuf>)> {
        if let Some(h) = builtin_object(Path::new(written)) {
            return Ok((h.mesh().scaled(scale), None));
        }
        let Some(file) = self.locate(written) else {
            let place = match self {
                MeshLookup::Folder(_) => "in the viewer's --mesh-dir",
                MeshLookup::Beside(_) => "as written or beside the database (give --mesh-dir)",
            };
            return Err(Error::new(
                ErrorKind::NotFound,
                format!("{written}: no mesh file of this name {place}"),
            ));
        };
        let mesh = graspkit_geometry::io::load_mesh_named(&file, written, MAX_MESH_BYTES)?;
        let mesh = if scale != 1.0 {
            mesh.scaled(scale)
        } else {
            mesh
        };
        Ok((mesh, Some(file)))
    }
}
