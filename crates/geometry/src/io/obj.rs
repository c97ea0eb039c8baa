//! Wavefront OBJ through tobj.

use crate::error::MeshError;
use graspkit_spatial::Vec3;

pub(super) fn parse(bytes: &[u8], name: &str) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), MeshError> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = std::io::BufReader::new(bytes);
    // Materials do not matter for geometry; a missing .mtl must not fail the load.
    let loaded = tobj::load_obj_buf(&mut reader, &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    });
    let models = match loaded {
        Ok((models, _materials)) => models,
        Err(e) => {
            let location = locate_problem(bytes)
                .map(|(line, what)| (format!("line {line}"), format!("{e}: {what}")))
                .unwrap_or_else(|| ("OBJ".to_string(), e.to_string()));
            return Err(MeshError::parse(name, location.0, location.1));
        }
    };
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let base = vertices.len() as u32;
        vertices.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Vec3::new(p[0], p[1], p[2])),
        );
        let count = (vertices.len() as u32) - base;
        for (f, tri) in m.indices.chunks_exact(3).enumerate() {
            if tri.iter().any(|&i| i >= count) {
                return Err(MeshError::invalid(
                    name,
                    format!(
                        "object '{}', face {f}: vertex index out of range",
                        model.name
                    ),
                ));
            }
            triangles.push([base + tri[0], base + tri[1], base + tri[2]]);
        }
    }
    if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
        let location = locate_problem(bytes).map(|(l, _)| format!("line {l}"));
        return Err(MeshError::parse(
            name,
            location.unwrap_or_else(|| format!("vertex {i}")),
            format!(
                "vertex {i} has a non-finite coordinate {:?}",
                vertices[i].to_array()
            ),
        ));
    }
    Ok((vertices, triangles))
}

/// tobj reports what went wrong but not where; this second pass over the text finds the
/// first line with a malformed or non-finite position or an out-of-range face index, so
/// the user gets a line number. It only runs after a failure.
fn locate_problem(bytes: &[u8]) -> Option<(usize, String)> {
    let text = String::from_utf8_lossy(bytes);
    let mut positions: i64 = 0;
    for (n, line) in text.lines().enumerate() {
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("v") => {
                let coords: Vec<_> = tokens.take(3).map(str::parse::<f64>).collect();
                if coords.len() < 3 || coords.iter().any(|c| !matches!(c, Ok(x) if x.is_finite())) {
                    return Some((n + 1, format!("bad vertex position '{}'", line.trim())));
                }
                positions += 1;
            }
            Some("f") => {
                let refs: Vec<_> = tokens.collect();
                if refs.len() < 3 {
                    return Some((n + 1, "a face needs at least 3 vertices".into()));
                }
                for r in refs {
                    let idx = r.split('/').next().unwrap_or("");
                    match idx.parse::<i64>() {
                        Ok(i) if i > 0 && i <= positions => {}
                        Ok(i) if i < 0 && -i <= positions => {}
                        Ok(i) => {
                            return Some((
                                n + 1,
                                format!(
                                    "face refers to vertex {i}, but only {positions} are defined so far"
                                ),
                            ));
                        }
                        Err(_) => return Some((n + 1, format!("bad face index '{r}'"))),
                    }
                }
            }
            _ => {}
        }
    }
    None
}
