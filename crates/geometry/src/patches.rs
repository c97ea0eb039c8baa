//! Smooth patches of a surface: the triangles joined across edges that bend by at most a
//! crease angle. A tessellated sphere is one patch, a cylinder three (side and caps), a
//! box six; a rounded rim joins a cylinder's side and caps into one. The in-hand planner's
//! grasp modes (BOP thesis §3.2.3) are pairs of these.

use crate::mesh::Mesh;
use crate::weld::weld_vertices;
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
        let mut edges: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
        for (t, tri) in triangles.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                edges.entry((a.min(b), a.max(b))).or_default().push(t);
            }
        }
        let mut parent: Vec<usize> = (0..triangles.len()).collect();
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let cos_crease = crease.cos();
        // Sorted so that the union order, and so the patch numbering, is the mesh's own.
        let mut shared: Vec<[usize; 2]> = edges
            .into_values()
            .filter_map(|t| (t.len() == 2).then(|| [t[0].min(t[1]), t[0].max(t[1])]))
            .collect();
        shared.sort_unstable();
        for [a, b] in shared {
            let (na, nb) = (normals[a], normals[b]);
            if na != graspkit_spatial::Vec3::ZERO && na.dot(nb) >= cos_crease {
                let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
        let mut index = vec![usize::MAX; triangles.len()];
        let mut of_triangle = Vec::with_capacity(triangles.len());
        let mut areas = Vec::new();
        for t in 0..triangles.len() {
            let r = root(&mut parent, t);
            if index[r] == usize::MAX {
                index[r] = areas.len();
                areas.push(0.0);
            }
            of_triangle.push(index[r]);
            areas[index[r]] += 0.5 * mesh.scaled_normal(t).length();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;
    use graspkit_spatial::Vec3;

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
