//! Epsilon for 2, 3, 4 and 6 contacts × 8 edges: the fast expanding-polytope method, the
//! full Qhull hull (reference) and the cheap force-closure pre-test, side by side.
//!
//! `cargo bench -p graspkit-quality --bench epsilon`

use graspkit_quality::*;
use graspkit_spatial::Vec3;

fn main() {
    divan::main();
}

/// `k` contacts spread over a sphere of radius 0.05 m (golden-angle spiral), normals toward
/// the centre tilted a little so the grasp is not perfectly symmetric; rho = 0.05 m.
fn wrenches(k: usize) -> Vec<Wrench> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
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
    primitive_wrenches(&contacts, Vec3::ZERO, 1.0 / 0.05, 8)
}

const CONTACTS: [usize; 4] = [2, 3, 4, 6];

#[divan::bench(args = CONTACTS)]
fn fast_epsilon(bencher: divan::Bencher, k: usize) {
    let w = wrenches(k);
    bencher.bench(|| epsilon_l1(divan::black_box(&w)));
}

#[divan::bench(args = CONTACTS, sample_count = 30)]
fn qhull_epsilon(bencher: divan::Bencher, k: usize) {
    let w = wrenches(k);
    bencher.bench(|| epsilon_l1_qhull(divan::black_box(&w)));
}

#[divan::bench(args = CONTACTS)]
fn force_closure_pretest(bencher: divan::Bencher, k: usize) {
    let w = wrenches(k);
    bencher.bench(|| graspkit_quality::force_closure_pretest(divan::black_box(&w)));
}

#[divan::bench(args = CONTACTS)]
fn force_closure_lp(bencher: divan::Bencher, k: usize) {
    let w = wrenches(k);
    bencher.bench(|| graspkit_quality::force_closure_lp(divan::black_box(&w)));
}

#[divan::bench(args = [2, 3, 4])]
fn linf_epsilon(bencher: divan::Bencher, k: usize) {
    let w = wrenches(k);
    let groups: Vec<&[Wrench]> = w.chunks(8).collect();
    bencher.bench(|| epsilon_linf(divan::black_box(&groups)));
}

/// Throughput on all cores: 1000 four-contact grasps per iteration through rayon.
#[divan::bench(sample_count = 20)]
fn fast_epsilon_4_contacts_x1000_parallel(bencher: divan::Bencher) {
    use rayon::prelude::*;
    let w = wrenches(4);
    bencher.bench(|| {
        (0..1000)
            .into_par_iter()
            .map(|_| epsilon_l1(&w))
            .sum::<f64>()
    });
}
