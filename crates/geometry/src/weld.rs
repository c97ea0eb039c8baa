//! Merging of duplicate vertices.

use graspkit_spatial::Vec3;
use std::collections::HashMap;

/// Merges vertices with bit-identical coordinates (after mapping -0.0 to 0.0) and drops
/// vertices no triangle uses. STL stores each triangle's corners separately and OBJ/PLY
/// exporters often duplicate seams; merging restores the connectivity that edge checks,
/// normals and queries need. Exact equality, not a tolerance: a tolerance would silently
/// change geometry, and exporters write shared corners with identical bits.
pub fn weld_vertices(vertices: &[Vec3], triangles: &[[u32; 3]]) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let key = |v: Vec3| {
        let canon = |x: f64| if x == 0.0 { 0u64 } else { x.to_bits() };
        [canon(v.x), canon(v.y), canon(v.z)]
    };
    let mut map: HashMap<[u64; 3], u32, foldhash::fast::FixedState> =
        HashMap::with_capacity_and_hasher(vertices.len().min(1 << 24), Default::default());
    let mut remap = vec![u32::MAX; vertices.len()];
    let mut out_vertices = Vec::with_capacity(vertices.len());
    let mut out_triangles = Vec::with_capacity(triangles.len());
    for tri in triangles {
        let mut new = [0u32; 3];
        for (k, &i) in tri.iter().enumerate() {
            let i = i as usize;
            if remap[i] == u32::MAX {
                let v = vertices[i];
                remap[i] = *map.entry(key(v)).or_insert_with(|| {
                    out_vertices.push(v);
                    (out_vertices.len() - 1) as u32
                });
            }
            new[k] = remap[i];
        }
        out_triangles.push(new);
    }
    (out_vertices, out_triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicated_corners_are_merged_and_signed_zero_is_one_vertex() {
        let v = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(-0.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(9.0, 9.0, 9.0), // unused
        ];
        let (wv, wt) = weld_vertices(&v, &[[0, 1, 2], [3, 4, 5]]);
        assert_eq!(wv.len(), 4);
        assert_eq!(wt, vec![[0, 1, 2], [0, 2, 3]]);
    }
}
