//! Reading and writing mesh files.
//!
//! - [`load_mesh`]: a file by path; the format comes from the extension, or from the content
//!   when the extension is unknown.
//! - [`parse_mesh`]: the same from bytes already in memory (used by tests and fuzzing).
//! - [`write_mesh`]: binary STL or OBJ, written atomically (temporary file, then rename).
//!
//! Parsing uses maintained crates (stl_io for ASCII STL, tobj for OBJ, ply-rs-bw for PLY);
//! binary STL is decoded here because its layout is a fixed 50-byte record and the size
//! check against the header's triangle count must happen before anything is allocated.

mod obj;
mod ply;
mod stl;
mod write;

pub use write::{write_mesh, write_obj, write_stl_binary};

use crate::error::MeshError;
use crate::mesh::Mesh;
use std::path::Path;

/// Mesh file formats graspkit reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    /// STL, ASCII or binary (told apart by the binary size rule, then by `solid`).
    Stl,
    /// Wavefront OBJ (positions and faces; polygons are fan-triangulated).
    Obj,
    /// PLY, ASCII or binary little/big endian (`vertex` x/y/z and `face` index lists).
    Ply,
}

impl MeshFormat {
    /// The format named by a file extension (case-insensitive), if graspkit knows it.
    pub fn from_extension(path: &Path) -> Option<MeshFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "stl" => Some(MeshFormat::Stl),
            "obj" => Some(MeshFormat::Obj),
            "ply" => Some(MeshFormat::Ply),
            _ => None,
        }
    }

    /// A best guess from the first bytes: `ply` magic, `solid`/binary size rule for STL,
    /// otherwise OBJ-looking text.
    pub fn sniff(bytes: &[u8]) -> Option<MeshFormat> {
        if bytes.starts_with(b"ply") {
            return Some(MeshFormat::Ply);
        }
        if stl::looks_like_binary_stl(bytes) || bytes.trim_ascii_start().starts_with(b"solid") {
            return Some(MeshFormat::Stl);
        }
        let head = &bytes[..bytes.len().min(4096)];
        let text = std::str::from_utf8(head).ok()?;
        text.lines()
            .any(|l| l.starts_with("v ") || l.starts_with("f "))
            .then_some(MeshFormat::Obj)
    }
}

/// Reads a mesh file (metres assumed; see [`crate::validate`] for the units hint). Only
/// regular files of at most [`graspkit_files::max_bytes`] bytes are read.
pub fn load_mesh(path: impl AsRef<Path>) -> Result<Mesh, MeshError> {
    let path = path.as_ref();
    load_mesh_named(
        path,
        &path.display().to_string(),
        graspkit_files::max_bytes(),
    )
}

/// Reads the mesh file at `path`, at most `limit` bytes, calling it `name` in errors (a
/// service names a client's relative path, never the server's own folders).
pub fn load_mesh_named(path: &Path, name: &str, limit: u64) -> Result<Mesh, MeshError> {
    let name = name.to_string();
    let bytes = graspkit_files::read_limited(path, limit).map_err(|e| MeshError::io(&name, &e))?;
    let format = match MeshFormat::from_extension(path).or_else(|| MeshFormat::sniff(&bytes)) {
        Some(f) => f,
        None => {
            return Err(MeshError::invalid(
                &name,
                "unknown mesh format: use a .stl, .obj or .ply file",
            ));
        }
    };
    parse_mesh(&bytes, format, &name)
}

/// Parses mesh bytes of a known format. `name` is used in error messages.
pub fn parse_mesh(bytes: &[u8], format: MeshFormat, name: &str) -> Result<Mesh, MeshError> {
    if bytes.is_empty() {
        return Err(MeshError::invalid(name, "the file is empty (0 bytes)"));
    }
    let (vertices, triangles) = match format {
        MeshFormat::Stl => stl::parse(bytes, name)?,
        MeshFormat::Obj => obj::parse(bytes, name)?,
        MeshFormat::Ply => ply::parse(bytes, name)?,
    };
    Mesh::new(name, vertices, triangles)
}
