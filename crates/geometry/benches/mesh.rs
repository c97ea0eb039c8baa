//! Mesh loading (binary STL, 100k and 1M triangles) and BVH queries on a 16k-triangle mesh.
//!
//! `cargo bench -p graspkit-geometry --bench mesh`

use graspkit_geometry::*;
use graspkit_spatial::Vec3;

fn main() {
    divan::main();
}

/// Binary STL bytes of a UV sphere with about `n` triangles.
fn sphere_stl(n: usize) -> Vec<u8> {
    let rings = ((n as f64 / 4.0).sqrt()).round() as usize;
    io::write_stl_binary(&shapes::sphere(0.05, 2 * rings, rings))
}

#[divan::bench(args = [100_000, 1_000_000], sample_count = 10)]
fn load_binary_stl(bencher: divan::Bencher, n: usize) {
    let bytes = sphere_stl(n);
    let tris = (bytes.len() - 84) / 50;
    bencher
        .counter(divan::counter::ItemsCount::new(tris))
        .bench(|| {
            parse_mesh(divan::black_box(&bytes), MeshFormat::Stl, "bench")
                .map(|m| m.triangles().len())
        });
}

/// Load, validate and build the query BVH of a 1M-triangle STL: what `mesh info` does first.
#[divan::bench(sample_count = 5)]
fn load_report_and_index_1m(bencher: divan::Bencher) {
    let bytes = sphere_stl(1_000_000);
    bencher.bench(|| {
        let mesh = parse_mesh(&bytes, MeshFormat::Stl, "bench").unwrap();
        let report = validate(&mesh);
        let q = MeshQuery::new(&mesh, &report);
        q.closest_point(Vec3::new(0.1, 0.0, 0.0)).distance
    });
}

/// The 16,128-triangle UV sphere of radius 0.05 m and 1000 query points at `offset_mm`
/// millimetres outside its surface (area-uniform directions).
fn query_mesh(offset_mm: f64) -> (MeshQuery, Vec<Vec3>) {
    let mesh = shapes::sphere(0.05, 128, 64);
    let q = MeshQuery::new(&mesh, &validate(&mesh));
    let pts = sample_surface(&mesh, 1000, 3)
        .into_iter()
        .map(|s| s.point.normalize() * (0.05 + 1e-3 * offset_mm))
        .collect();
    (q, pts)
}

/// Query points at 0, 1, 10 and 50 mm from the surface: contact search works near the
/// surface; far points are the BVH's worst case on a convex round object (many triangles
/// at almost the same distance).
const OFFSETS_MM: [f64; 4] = [0.0, 1.0, 10.0, 50.0];

#[divan::bench(args = OFFSETS_MM)]
fn closest_point_16k(bencher: divan::Bencher, offset_mm: f64) {
    let (q, pts) = query_mesh(offset_mm);
    bencher
        .counter(divan::counter::ItemsCount::new(pts.len()))
        .bench(|| {
            pts.iter()
                .map(|p| q.closest_point(*p).distance)
                .sum::<f64>()
        });
}

#[divan::bench(args = OFFSETS_MM)]
fn signed_distance_16k(bencher: divan::Bencher, offset_mm: f64) {
    let (q, pts) = query_mesh(offset_mm);
    bencher
        .counter(divan::counter::ItemsCount::new(pts.len()))
        .bench(|| {
            pts.iter()
                .map(|p| q.signed_distance(*p).unwrap())
                .sum::<f64>()
        });
}

/// Rays from 50 mm outside toward the centre (first hit).
#[divan::bench]
fn ray_cast_16k(bencher: divan::Bencher) {
    let (q, pts) = query_mesh(50.0);
    bencher
        .counter(divan::counter::ItemsCount::new(pts.len()))
        .bench(|| {
            pts.iter()
                .filter_map(|p| q.ray_cast(*p, -p.normalize(), 1.0))
                .count()
        });
}

/// All hits along the same rays (entry and exit).
#[divan::bench]
fn ray_hits_16k(bencher: divan::Bencher) {
    let (q, pts) = query_mesh(50.0);
    bencher
        .counter(divan::counter::ItemsCount::new(pts.len()))
        .bench(|| {
            pts.iter()
                .map(|p| q.ray_hits(*p, -p.normalize(), 1.0).len())
                .sum::<usize>()
        });
}
