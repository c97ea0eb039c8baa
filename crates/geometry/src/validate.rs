//! The mesh validation report: counts, open and non-manifold edges, orientation, units.

use crate::mesh::Mesh;
use graspkit_spatial::Vec3;
use std::collections::HashMap;

/// A bounding box edge longer than this (metres) suggests the file is in millimetres.
pub const MILLIMETRE_HINT_EXTENT: f64 = 2.0;

/// What [`validate`] found. Counts are after merging duplicate vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshReport {
    pub vertices: usize,
    pub triangles: usize,
    /// Triangles of negligible area (see [`crate::mesh::DEGENERATE_AREA_RATIO`]).
    pub degenerate_triangles: usize,
    /// Edges used by exactly one triangle: the mesh is open there.
    pub boundary_edges: usize,
    /// Edges shared by more than two triangles.
    pub non_manifold_edges: usize,
    /// No boundary and no non-manifold edge: the surface encloses a volume.
    pub watertight: bool,
    /// Every edge shared by two triangles is traversed once in each direction.
    pub orientation_consistent: bool,
    /// Axis-aligned bounding box in O, metres.
    pub bbox_min: Vec3,
    pub bbox_max: Vec3,
    /// Set when the size suggests the file is not in metres.
    pub units_hint: Option<String>,
    /// Human-readable findings a user should act on.
    pub warnings: Vec<String>,
}

/// Checks topology and plausibility of `mesh`; never fails.
pub fn validate(mesh: &Mesh) -> MeshReport {
    let degenerate = mesh.degenerate_triangles().count();
    // Per undirected edge: how many triangles use it, and the sum of +1 (a<b) / -1 (a>b)
    // over its directed uses; a consistently oriented manifold edge sums to zero.
    let mut edges: HashMap<(u32, u32), (u32, i32), foldhash::fast::FixedState> =
        HashMap::with_capacity_and_hasher(mesh.triangles().len() * 3 / 2, Default::default());
    for &[a, b, c] in mesh.triangles() {
        for (u, v) in [(a, b), (b, c), (c, a)] {
            if u == v {
                continue;
            }
            let key = (u.min(v), u.max(v));
            let e = edges.entry(key).or_insert((0, 0));
            e.0 += 1;
            e.1 += if u < v { 1 } else { -1 };
        }
    }
    let mut boundary = 0;
    let mut non_manifold = 0;
    let mut misoriented = 0;
    for &(count, dir) in edges.values() {
        match count {
            1 => boundary += 1,
            2 if dir != 0 => misoriented += 1,
            2 => {}
            _ => non_manifold += 1,
        }
    }
    let (lo, hi) = mesh.bounding_box();
    let extent = hi - lo;
    let mut warnings = Vec::new();
    let units_hint = (extent.max_element() > MILLIMETRE_HINT_EXTENT).then(|| {
        format!(
            "the bounding box is {:.3} x {:.3} x {:.3} m: the file is probably in millimetres; pass --scale 0.001",
            extent.x, extent.y, extent.z
        )
    });
    if let Some(h) = &units_hint {
        warnings.push(h.clone());
    }
    if degenerate > 0 {
        warnings.push(format!(
            "{degenerate} degenerate (zero-area) triangles are ignored by queries"
        ));
    }
    if boundary > 0 {
        warnings.push(format!("the mesh is open: {boundary} boundary edges"));
    }
    if non_manifold > 0 {
        warnings.push(format!(
            "{non_manifold} non-manifold edges (shared by more than two triangles)"
        ));
    }
    if misoriented > 0 {
        warnings.push(format!(
            "inconsistent orientation: {misoriented} edges are traversed twice in the same direction"
        ));
    }
    MeshReport {
        vertices: mesh.vertices().len(),
        triangles: mesh.triangles().len(),
        degenerate_triangles: degenerate,
        boundary_edges: boundary,
        non_manifold_edges: non_manifold,
        watertight: boundary == 0 && non_manifold == 0,
        orientation_consistent: misoriented == 0,
        bbox_min: lo,
        bbox_max: hi,
        units_hint,
        warnings,
    }
}
