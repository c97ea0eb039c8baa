//! Work done by the expanding-polytope epsilon on the benchmark grasps (support queries,
//! vertices added, facets created) next to the size of the full Qhull hull. With `LOOP=1`
//! it also evaluates the 4-contact grasp 2000 times, for profiling:
//!
//! `LOOP=1 valgrind --tool=callgrind target/release/examples/epa_stats`

use graspkit_quality::expanding_polytope::boundary_distance;
use graspkit_quality::support::ConvexHullOf;
use graspkit_quality::*;
use graspkit_spatial::Vec3;

fn main() {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    for k in [3usize, 4, 6] {
        let contacts: Vec<Contact> = (0..k)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / k as f64;
                let r = (1.0 - z * z).sqrt();
                let a = golden * i as f64;
                let d = Vec3::new(r * a.cos(), r * a.sin(), z);
                let n = (-d + 0.1 * Vec3::new(a.sin(), 0.0, a.cos())).normalize();
                Contact::new(d * 0.05, n, 0.5)
            })
            .collect();
        let w = primitive_wrenches(&contacts, Vec3::ZERO, 20.0, 8);
        let (outcome, stats) = boundary_distance(&ConvexHullOf(&w));
        let facets = qhull_hull::hull_summary(&w).facets;
        println!("{k} contacts: {outcome:?} {stats:?}; full Qhull hull: {facets} facets");
        if k == 4 && std::env::var("LOOP").is_ok() {
            let total: f64 = (0..2000).map(|_| epsilon_l1(&w)).sum();
            println!("{total}");
        }
    }
}
