//! The triangle mesh every other module works on.

use crate::error::MeshError;
use crate::weld::weld_vertices;
use graspkit_spatial::Vec3;

/// A triangle mesh in the object frame O, in metres, exactly as the file gave it (never
/// re-centred or rescaled unless the caller asks with [`Mesh::scaled`]).
///
/// Invariants established by [`Mesh::new`]: at least one triangle, every coordinate finite,
/// every index in range, bit-identical vertices merged, at least one triangle with non-zero
/// area. Degenerate triangles are kept (the validation report counts them) but queries skip
/// them.
#[derive(Clone, Debug)]
pub struct Mesh {
    name: String,
    vertices: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
}

/// Triangles with an area below `DEGENERATE_AREA_RATIO * diagonal²` count as degenerate.
pub const DEGENERATE_AREA_RATIO: f64 = 1e-14;

impl Mesh {
    /// Builds a mesh from raw vertices and triangles, checking the invariants above and
    /// merging duplicate vertices. `name` (usually the file path) appears in errors.
    pub fn new(
        name: &str,
        vertices: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
    ) -> Result<Mesh, MeshError> {
        if triangles.is_empty() {
            return Err(MeshError::invalid(name, "the mesh has no triangles"));
        }
        if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(MeshError::invalid(
                name,
                format!(
                    "vertex {i} has a non-finite coordinate ({:?})",
                    vertices[i].to_array()
                ),
            ));
        }
        let n = vertices.len();
        if let Some((t, tri)) = triangles
            .iter()
            .enumerate()
            .find(|(_, tri)| tri.iter().any(|&i| i as usize >= n))
        {
            return Err(MeshError::invalid(
                name,
                format!("triangle {t} refers to vertex {tri:?}, but there are only {n} vertices"),
            ));
        }
        let (vertices, triangles) = weld_vertices(&vertices, &triangles);
        let mesh = Mesh {
            name: name.to_string(),
            vertices,
            triangles,
        };
        if mesh.degenerate_triangles().count() == mesh.triangles.len() {
            return Err(MeshError::invalid(
                name,
                format!(
                    "all {} triangles are degenerate (zero area): there is no surface",
                    mesh.triangles.len()
                ),
            ));
        }
        Ok(mesh)
    }

    /// The name given at construction (normally the file path).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Vertex positions `p_OV`, metres.
    pub fn vertices(&self) -> &[Vec3] {
        &self.vertices
    }

    /// Triangles as vertex indices, counter-clockwise seen from outside for a well-oriented
    /// mesh.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The three corners of triangle `t`.
    #[inline]
    pub fn corners(&self, t: usize) -> [Vec3; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.vertices[a as usize],
            self.vertices[b as usize],
            self.vertices[c as usize],
        ]
    }

    /// Cross product of two edges of triangle `t`: along the face normal, twice its area long.
    #[inline]
    pub fn scaled_normal(&self, t: usize) -> Vec3 {
        let [a, b, c] = self.corners(t);
        (b - a).cross(c - a)
    }

    /// Outward unit normal of every triangle (zero for a degenerate one).
    pub fn face_normals(&self) -> Vec<Vec3> {
        (0..self.triangles.len())
            .map(|t| self.scaled_normal(t).normalize_or_zero())
            .collect()
    }

    /// Area-weighted vertex normals: the normalised sum of the scaled normals of the faces
    /// around each vertex (zero for a vertex with no non-degenerate face).
    pub fn vertex_normals(&self) -> Vec<Vec3> {
        let mut acc = vec![Vec3::ZERO; self.vertices.len()];
        for (t, tri) in self.triangles.iter().enumerate() {
            let n = self.scaled_normal(t);
            for &i in tri {
                acc[i as usize] += n;
            }
        }
        acc.into_iter().map(|n| n.normalize_or_zero()).collect()
    }

    /// Normals at each triangle's three corners for smooth shading of a faceted surface:
    /// at a corner, the angle-weighted mean normal (Thürmer and Wüthrich's weighting, which
    /// does not depend on how the faces around the vertex are split) of the triangles around its vertex whose
    /// normals are within `crease` radians of this triangle's, so a tessellated sphere or
    /// cylinder side gets the normal of the smooth surface it approximates while a box's
    /// edges stay sharp (a face's own normal always counts). Unit vectors, frame O; zero
    /// for a degenerate triangle.
    pub fn corner_normals(&self, crease: f64) -> Vec<[Vec3; 3]> {
        let unit = self.face_normals();
        // Triangles around each vertex, in compressed rows: start[v]..start[v + 1].
        let mut start = vec![0usize; self.vertices.len() + 1];
        for tri in &self.triangles {
            for &i in tri {
                start[i as usize + 1] += 1;
            }
        }
        for v in 0..self.vertices.len() {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut around = vec![0usize; start[self.vertices.len()]];
        for (t, tri) in self.triangles.iter().enumerate() {
            for &i in tri {
                around[fill[i as usize]] = t;
                fill[i as usize] += 1;
            }
        }
        let cos_crease = crease.cos();
        (0..self.triangles.len())
            .map(|t| {
                self.triangles[t].map(|i| {
                    let ring = &around[start[i as usize]..start[i as usize + 1]];
                    ring.iter()
                        .filter(|&&u| unit[u].dot(unit[t]) >= cos_crease)
                        .fold(Vec3::ZERO, |n, &u| n + unit[u] * self.corner_angle(u, i))
                        .normalize_or_zero()
                })
            })
            .collect()
    }

    /// The interior angle (radians) of triangle `t` at its vertex `v`.
    fn corner_angle(&self, t: usize, v: u32) -> f64 {
        let tri = self.triangles[t];
        let k = tri.iter().position(|&i| i == v).unwrap_or(0);
        let p = self.vertices[tri[k] as usize];
        let a = self.vertices[tri[(k + 1) % 3] as usize] - p;
        let b = self.vertices[tri[(k + 2) % 3] as usize] - p;
        a.angle_between(b)
    }

    /// Axis-aligned bounding box of the vertices, `(min, max)` in O, metres.
    pub fn bounding_box(&self) -> (Vec3, Vec3) {
        self.vertices.iter().fold(
            (Vec3::splat(f64::INFINITY), Vec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), &v| (lo.min(v), hi.max(v)),
        )
    }

    /// Total surface area, m².
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| 0.5 * self.scaled_normal(t).length())
            .sum()
    }

    /// Indices of triangles whose area is negligible relative to the mesh size (including
    /// those with a repeated vertex index after merging).
    pub fn degenerate_triangles(&self) -> impl Iterator<Item = usize> + '_ {
        let (lo, hi) = self.bounding_box();
        let threshold = DEGENERATE_AREA_RATIO * (hi - lo).length_squared();
        (0..self.triangles.len()).filter(move |&t| {
            let [a, b, c] = self.triangles[t];
            a == b || b == c || a == c || 0.5 * self.scaled_normal(t).length() <= threshold
        })
    }

    /// The same mesh with every coordinate multiplied by `s` (e.g. 0.001 for millimetres).
    pub fn scaled(mut self, s: f64) -> Mesh {
        for v in &mut self.vertices {
            *v *= s;
        }
        self
    }

    /// The same mesh moved rigidly by `X_AM` (its frame M placed in frame A): vertices
    /// become `X_AM * v`; winding and units are unchanged.
    pub fn transformed(mut self, X_AM: &graspkit_spatial::Pose) -> Mesh {
        for v in &mut self.vertices {
            *v = *X_AM * *v;
        }
        self
    }

    /// The same mesh with every triangle's winding reversed (normals flipped).
    pub fn flipped(mut self) -> Mesh {
        for tri in &mut self.triangles {
            tri.swap(1, 2);
        }
        self
    }
}
