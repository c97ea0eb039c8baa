//! Smooth patches of a surface: the triangles joined across edges that bend by at most a
//! crease angle. A tessellated sphere is one patch, a cylinder three (side and caps), a
//! box six; a rounded rim joins a cylinder's side and caps into one. The in-hand planner's
//! grasp modes (BOP thesis §3.2.3) are pairs of these.

use crate::mesh::Mesh;
use crate::weld::weld_vertices;
use graspkit_spatial::Vec3;
use std::collections::HashMap;

/// Each triangle's patch, and each patch's area.
#[derive(Clone, Debug, PartialEq)]
pub struct Patches {
    /// Patch index of each triangle of the mesh (degenerate triangles get their own).
    pub of_triangle: Vec<usize>,
    /// Area of each patch, m², in patch order (patch 0 holds triangle 0).
    pub areas: Vec<f64>,
}

impl Patches {
    /// Splits `mesh` along every edge whose two triangles' normals differ by more than
    /// `crease` radians, and along open and non-manifold edges. Corners are compared by
    /// position, so an STL's unshared corners join as the welded mesh's would.
    pub fn of(mesh: &Mesh, crease: f64) -> Patches {
        let (_, triangles) = weld_vertices(mesh.vertices(), mesh.triangles());
        let normals = mesh.face_normals();
        let (of_triangle, count) =
            smooth_groups(&normals, triangles.iter().map(|t| &t[..]), crease);
        let mut areas = vec![0.0; count];
        for (t, &p) in of_triangle.iter().enumerate() {
            areas[p] += 0.5 * mesh.scaled_normal(t).length();
        }
        Patches { of_triangle, areas }
    }

    /// How many patches.
    pub fn len(&self) -> usize {
        self.areas.len()
    }

    pub fn is_empty(&self) -> bool {
        self.areas.is_empty()
    }
}

/// Groups polygons (each its outward unit normal and its vertex indices in order around
/// it) joined across shared edges whose two polygons' normals differ by at most `crease`
/// radians; an edge of one polygon or of more than two is a boundary, and so is one of a
/// polygon with a zero normal (degenerate). Returns each polygon's group, numbered in
/// the order of the groups' first polygons, and how many groups. Used for a mesh's
/// triangles ([`Patches::of`]) and a convex hull's faces (the in-hand planner's model).
pub fn smooth_groups<'a>(
    normals: &[Vec3],
    polygons: impl IntoIterator<Item = &'a [u32]>,
    crease: f64,
) -> (Vec<usize>, usize) {
    let mut edges: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for (f, vertices) in polygons.into_iter().enumerate() {
        for (k, &v) in vertices.iter().enumerate() {
            let w = vertices[(k + 1) % vertices.len()];
            edges.entry((v.min(w), v.max(w))).or_default().push(f);
        }
    }
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut parent: Vec<usize> = (0..normals.len()).collect();
    // Sorted so that the union order, and so the numbering, does not depend on the map's.
    let mut shared: Vec<[usize; 2]> = edges
        .into_values()
        .filter_map(|f| (f.len() == 2).then(|| [f[0].min(f[1]), f[0].max(f[1])]))
        .collect();
    shared.sort_unstable();
    let cos_crease = crease.cos();
    for [a, b] in shared {
        let (na, nb) = (normals[a], normals[b]);
        if na != Vec3::ZERO && na.dot(nb) >= cos_crease {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let mut index = vec![usize::MAX; normals.len()];
    let mut group = Vec::with_capacity(normals.len());
    let mut count = 0;
    for f in 0..normals.len() {
        let r = root(&mut parent, f);
        if index[r] == usize::MAX {
            index[r] = count;
            count += 1;
        }
        group.push(index[r]);
    }
    (group, count)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    #[test]
    fn boxes_cylinders_and_spheres_split_at_their_edges_only() {
        let crease = 40f64.to_radians();
        let cube = Patches::of(&shapes::cuboid(Vec3::splat(0.05)), crease);
        assert_eq!(cube.len(), 6);
        assert!(cube.areas.iter().all(|a| (a - 0.0025).abs() < 1e-12));
        let cyl = Patches::of(&shapes::cylinder(0.025, 0.05, 48), crease);
        assert_eq!(cyl.len(), 3, "{:?}", cyl.areas);
        let side = 2.0 * std::f64::consts::PI * 0.025 * 0.05;
        let largest = cyl.areas.iter().cloned().fold(0.0, f64::max);
        // The 48-gon's side is a little smaller than the circle's.
        assert!((largest - side).abs() < 0.01 * side, "{largest} vs {side}");
        assert_eq!(Patches::of(&shapes::sphere(0.025, 48, 24), crease).len(), 1);
        // A crease sharper than the 48-gon's 7.5° facets splits the side at every facet.
        assert!(Patches::of(&shapes::cylinder(0.025, 0.05, 48), 5f64.to_radians()).len() > 48);
    }

    #[test]
    fn a_rounded_rim_joins_side_and_caps() {
        // Side and caps joined by a quarter circle of 4 steps (22.5° each).
        let mesh = shapes::rounded_cylinder(0.025, 0.05, 0.006, 4, 48);
        assert_eq!(Patches::of(&mesh, 40f64.to_radians()).len(), 1);
        // At 15° the rim's 22.5° steps split it into bands.
        assert_eq!(Patches::of(&mesh, 15f64.to_radians()).len(), 7);
    }
}
