//! Writing meshes: binary STL (through stl_io) and OBJ, atomically.

use crate::error::MeshError;
use crate::mesh::Mesh;
use std::path::Path;

/// Writes `mesh` to `path` as binary STL (`.stl`) or OBJ (`.obj`), chosen by extension.
/// The file appears complete or not at all: bytes go to a temporary file in the same
/// folder, which is synced and then renamed over `path`.
pub fn write_mesh(mesh: &Mesh, path: impl AsRef<Path>) -> Result<(), MeshError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let bytes = match ext.as_deref() {
        Some("stl") => write_stl_binary(mesh),
        Some("obj") => write_obj(mesh).into_bytes(),
        _ => {
            return Err(MeshError::invalid(
                &name,
                "cannot tell the output format: give the file a .stl or .obj extension",
            ));
        }
    };
    graspkit_files::write_atomically(path, &bytes).map_err(|e| MeshError::io(&name, &e))
}

/// Binary STL bytes (f32 coordinates, face normals from the winding).
pub fn write_stl_binary(mesh: &Mesh) -> Vec<u8> {
    let normals = mesh.face_normals();
    let triangles = (0..mesh.triangles().len()).map(|t| {
        let c = mesh.corners(t);
        let v =
            |p: graspkit_spatial::Vec3| stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32]);
        let n = normals[t];
        stl_io::Triangle {
            normal: stl_io::Normal::new([n.x as f32, n.y as f32, n.z as f32]),
            vertices: [v(c[0]), v(c[1]), v(c[2])],
        }
    });
    let mut out = Vec::with_capacity(84 + 50 * mesh.triangles().len());
    stl_io::write_stl(&mut out, triangles).expect("writing to a Vec cannot fail");
    out
}

/// OBJ text: one `v` line per vertex (full f64 precision) and one `f` line per triangle.
pub fn write_obj(mesh: &Mesh) -> String {
    use std::fmt::Write as _;
    let mut s = String::with_capacity(40 * (mesh.vertices().len() + mesh.triangles().len()));
    let _ = writeln!(s, "# written by graspkit; units: metres");
    for v in mesh.vertices() {
        let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
    }
    for [a, b, c] in mesh.triangles() {
        let _ = writeln!(s, "f {} {} {}", a + 1, b + 1, c + 1);
    }
    s
}
