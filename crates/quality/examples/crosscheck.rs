//! Cross-check on 20,000 random grasps (2-7 contacts, 4-12 edges): fast epsilon vs the full
//! Qhull hull, and the LP force-closure verdict vs epsilon > 0.
//!
//! `cargo run --release -p graspkit-quality --example crosscheck`

use graspkit_quality::*;
use graspkit_spatial::Vec3;
fn main() {
    // xorshift for a quick deterministic sweep
    let mut s = 0x9E3779B97F4A7C15u64;
    let mut r = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut worst, mut fc, mut n) = (0.0f64, 0, 0);
    let (mut lp_disagree, mut lp_failed) = (0, 0);
    for _ in 0..20000 {
        let k = 2 + (r() * 6.0) as usize;
        let edges = 4 + (r() * 9.0) as usize;
        let contacts: Vec<Contact> = (0..k)
            .map(|_| {
                let d = Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5).normalize();
                let n = (-d + 0.8 * Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5)).normalize();
                Contact::new(d * 0.05, n, 0.1 + r())
            })
            .collect();
        let w = primitive_wrenches(&contacts, Vec3::ZERO, 5.0 + 40.0 * r(), edges);
        let a = epsilon_l1(&w);
        let b = epsilon_l1_qhull(&w);
        worst = worst.max((a - b).abs());
        if b > 0.0 {
            fc += 1;
        }
        n += 1;
        if (a - b).abs() > 1e-9 {
            println!("MISMATCH k={k} edges={edges} fast={a} qhull={b}");
        }
        match force_closure_lp(&w) {
            Some(lp) => {
                let lp_fc = lp.is_force_closure(1e-7);
                // Near the boundary (epsilon or margin tiny) either verdict is within tolerance.
                if (a > 1e-6 && !lp_fc) || (lp_fc && a == 0.0) {
                    println!("LP DISAGREES: epsilon {a}, {lp:?}");
                    lp_disagree += 1;
                }
            }
            None => lp_failed += 1,
        }
    }
    println!("{n} grasps, {fc} force closure, worst |fast - qhull| = {worst:e}");
    println!(
        "LP (Clarabel) force-closure verdict: {lp_disagree} disagreements, {lp_failed} solver failures"
    );
}
