//! PLY (ASCII and binary) through ply-rs-bw.

use crate::error::MeshError;
use graspkit_spatial::Vec3;
use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{DefaultElement, Property};

pub(super) fn parse(bytes: &[u8], name: &str) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), MeshError> {
    let parser = Parser::<DefaultElement>::new();
    let mut reader = std::io::BufReader::new(bytes);
    let ply = parser.read_ply(&mut reader).map_err(|e| {
        let location = e
            .line()
            .map(|l| format!("line {l}"))
            .unwrap_or_else(|| "PLY".into());
        MeshError::parse(name, location, format!("PLY: {e}"))
    })?;
    for (elem, def) in ply.header.elements.iter() {
        let got = ply.payload.get(elem).map_or(0, |v| v.len());
        if got != def.count {
            return Err(MeshError::parse(
                name,
                format!("element '{elem}'"),
                format!(
                    "the header promises {} elements, the body holds {got}",
                    def.count
                ),
            ));
        }
    }
    let raw_vertices = ply
        .payload
        .get("vertex")
        .ok_or_else(|| MeshError::invalid(name, "PLY has no 'vertex' element"))?;
    let mut vertices = Vec::with_capacity(raw_vertices.len());
    for (i, v) in raw_vertices.iter().enumerate() {
        let coord = |key: &str| -> Result<f64, MeshError> {
            let value = match v.get(key) {
                Some(Property::Float(x)) => *x as f64,
                Some(Property::Double(x)) => *x,
                Some(other) => scalar_as_f64(other).ok_or_else(|| {
                    MeshError::parse(
                        name,
                        format!("vertex {i}"),
                        format!("property '{key}' is not a number"),
                    )
                })?,
                None => {
                    return Err(MeshError::parse(
                        name,
                        format!("vertex {i}"),
                        format!("missing property '{key}'"),
                    ));
                }
            };
            if !value.is_finite() {
                return Err(MeshError::parse(
                    name,
                    format!("vertex {i}"),
                    format!("property '{key}' is not finite ({value})"),
                ));
            }
            Ok(value)
        };
        vertices.push(Vec3::new(coord("x")?, coord("y")?, coord("z")?));
    }
    let faces = ply.payload.get("face").ok_or_else(|| {
        MeshError::invalid(
            name,
            "PLY has no 'face' element: a point cloud is not a mesh",
        )
    })?;
    let n = vertices.len();
    let mut triangles = Vec::with_capacity(faces.len());
    for (f, face) in faces.iter().enumerate() {
        let list = face
            .get("vertex_indices")
            .or_else(|| face.get("vertex_index"))
            .ok_or_else(|| {
                MeshError::parse(
                    name,
                    format!("face {f}"),
                    "missing list property 'vertex_indices'",
                )
            })?;
        let indices = list_as_indices(list).ok_or_else(|| {
            MeshError::parse(
                name,
                format!("face {f}"),
                "'vertex_indices' is not a list of integers",
            )
        })?;
        if indices.len() < 3 {
            return Err(MeshError::parse(
                name,
                format!("face {f}"),
                format!(
                    "a face needs at least 3 vertices, this one has {}",
                    indices.len()
                ),
            ));
        }
        if let Some(&bad) = indices.iter().find(|&&i| i < 0 || i as usize >= n) {
            return Err(MeshError::parse(
                name,
                format!("face {f}"),
                format!("vertex index {bad} is out of range (the file has {n} vertices)"),
            ));
        }
        // Fan triangulation, as tobj does for OBJ polygons.
        for k in 1..indices.len() - 1 {
            triangles.push([indices[0] as u32, indices[k] as u32, indices[k + 1] as u32]);
        }
    }
    Ok((vertices, triangles))
}

fn scalar_as_f64(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(x) => x as f64,
        Property::UChar(x) => x as f64,
        Property::Short(x) => x as f64,
        Property::UShort(x) => x as f64,
        Property::Int(x) => x as f64,
        Property::UInt(x) => x as f64,
        Property::Float(x) => x as f64,
        Property::Double(x) => x,
        _ => return None,
    })
}

fn list_as_indices(p: &Property) -> Option<Vec<i64>> {
    Some(match p {
        Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
        _ => return None,
    })
}
