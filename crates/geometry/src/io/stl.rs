//! STL: binary decoded directly, ASCII through stl_io.

use crate::error::MeshError;
use graspkit_spatial::Vec3;

const HEADER: usize = 84;
const RECORD: usize = 50;

/// True when the size matches the binary rule `84 + 50 * count` for the header's count.
pub(super) fn looks_like_binary_stl(bytes: &[u8]) -> bool {
    bytes.len() >= HEADER && binary_size(declared_count(bytes)) == bytes.len() as u64
}

fn declared_count(bytes: &[u8]) -> u32 {
    u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]])
}

fn binary_size(count: u32) -> u64 {
    HEADER as u64 + RECORD as u64 * count as u64
}

pub(super) fn parse(bytes: &[u8], name: &str) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), MeshError> {
    if looks_like_binary_stl(bytes) {
        return parse_binary(bytes, name);
    }
    if bytes.trim_ascii_start().starts_with(b"solid") {
        return parse_ascii(bytes, name);
    }
    if bytes.len() < HEADER {
        return Err(MeshError::parse(
            name,
            format!("byte {}", bytes.len()),
            format!(
                "truncated binary STL: a binary STL needs at least {HEADER} header bytes, the file has {}",
                bytes.len()
            ),
        ));
    }
    let count = declared_count(bytes);
    let expected = binary_size(count);
    let actual = bytes.len() as u64;
    let problem = if actual < expected {
        "the file is truncated or the count is too large"
    } else {
        "the count is too small or there is trailing data"
    };
    Err(MeshError::parse(
        name,
        "byte 80 (triangle count)",
        format!(
            "binary STL header says {count} triangles, which needs {expected} bytes, but the file has {actual} bytes: {problem}"
        ),
    ))
}

fn parse_binary(bytes: &[u8], name: &str) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), MeshError> {
    let count = declared_count(bytes) as usize;
    let mut vertices = Vec::with_capacity(3 * count);
    let mut triangles = Vec::with_capacity(count);
    for (t, rec) in bytes[HEADER..].chunks_exact(RECORD).enumerate() {
        let f = |k: usize| {
            let o = 12 + 4 * k;
            f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]) as f64
        };
        for c in 0..3 {
            let v = Vec3::new(f(3 * c), f(3 * c + 1), f(3 * c + 2));
            if !v.is_finite() {
                return Err(MeshError::parse(
                    name,
                    format!("triangle {t} (byte {})", HEADER + t * RECORD + 12 + 12 * c),
                    format!("vertex {c} has a non-finite coordinate {:?}", v.to_array()),
                ));
            }
            vertices.push(v);
        }
        let base = 3 * t as u32;
        triangles.push([base, base + 1, base + 2]);
    }
    Ok((vertices, triangles))
}

/// ASCII STL is parsed here rather than by stl_io: its reader rejects a bare `solid` line
/// (common in exporters), allocates a String per token and reports no line numbers. The
/// grammar is fixed: `facet normal n n n`, `outer loop`, three `vertex x y z`, `endloop`,
/// `endfacet`, repeated, then `endsolid`.
fn parse_ascii(bytes: &[u8], name: &str) -> Result<(Vec<Vec3>, Vec<[u32; 3]>), MeshError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        MeshError::parse(
            name,
            format!("byte {}", e.valid_up_to()),
            "ASCII STL is not valid UTF-8 text",
        )
    })?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut corners = 0usize;
    let mut in_facet = false;
    let mut ended = false;
    for (n, line) in text.lines().enumerate() {
        let at = || format!("line {}", n + 1);
        let mut tok = line.split_whitespace();
        let Some(word) = tok.next() else { continue };
        if ended {
            // Some files hold several solids one after another.
            if word == "solid" {
                ended = false;
                continue;
            }
            return Err(MeshError::parse(
                name,
                at(),
                format!("unexpected '{word}' after endsolid"),
            ));
        }
        match word {
            "solid" if n == 0 || vertices.is_empty() && !in_facet => {}
            "facet" if !in_facet => {
                in_facet = true;
                corners = 0;
            }
            "outer" | "endloop" if in_facet => {}
            "vertex" if in_facet && corners < 3 => {
                let mut c = [0.0f64; 3];
                for (k, slot) in c.iter_mut().enumerate() {
                    let t = tok.next().ok_or_else(|| {
                        MeshError::parse(
                            name,
                            at(),
                            format!("vertex needs 3 coordinates, found {k}"),
                        )
                    })?;
                    *slot = t.parse::<f64>().map_err(|_| {
                        MeshError::parse(name, at(), format!("'{t}' is not a number"))
                    })?;
                }
                let v = Vec3::from_array(c);
                if !v.is_finite() {
                    return Err(MeshError::parse(
                        name,
                        at(),
                        format!("non-finite vertex coordinate {c:?}"),
                    ));
                }
                vertices.push(v);
                corners += 1;
            }
            "endfacet" if in_facet => {
                if corners != 3 {
                    return Err(MeshError::parse(
                        name,
                        at(),
                        format!("a facet needs 3 vertices, found {corners}"),
                    ));
                }
                let base = vertices.len() as u32 - 3;
                triangles.push([base, base + 1, base + 2]);
                in_facet = false;
            }
            "endsolid" if !in_facet => ended = true,
            other => {
                return Err(MeshError::parse(
                    name,
                    at(),
                    format!("unexpected '{other}' in ASCII STL"),
                ));
            }
        }
    }
    if in_facet || !ended {
        let lines = text.lines().count();
        return Err(MeshError::parse(
            name,
            format!("line {lines}"),
            "truncated ASCII STL: the file ends before 'endsolid'",
        ));
    }
    Ok((vertices, triangles))
}
