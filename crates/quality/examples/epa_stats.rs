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
        let (o, s) = boundary_distance(&ConvexHullOf(&w));
        println!(
            "{k}: {o:?} {s:?} qhull facets {}",
            qhull_hull::hull_summary(&w).facets
        );
        if k == 4 && std::env::var("LOOP").is_ok() {
            let mut acc = 0.0;
            for _ in 0..2000 {
                acc += epsilon_l1(&w);
            }
            println!("{acc}");
        }
    }
}
#[allow(dead_code)]
fn unused() {}
