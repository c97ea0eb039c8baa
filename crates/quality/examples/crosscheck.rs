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
    }
    println!("{n} grasps, {fc} force closure, worst |fast - qhull| = {worst:e}");
}
