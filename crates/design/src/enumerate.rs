//! The configurations the design search tries, in the paper's order: total modules
//! m = 1, 2, …; for each, finger counts from f_min = ⌈m / M⌉ (Eq. 5) up to m; for each
//! count, the unordered partitions of m into that many fingers of 1..=M modules (largest
//! finger first, partitions in decreasing lexicographic order); for each partition, every
//! base layout that applies to its finger count.

use crate::modular::BaseType;

/// One gripper to try: modules per finger (non-increasing), the base layout and the
/// assembly orientation.
#[derive(Clone, Debug, PartialEq)]
pub struct Configuration {
    pub fingers: Vec<usize>,
    pub base: BaseType,
    /// Radians every second module is turned about its finger's axis (0: all parallel).
    pub twist: f64,
}

impl Configuration {
    /// Total modules, m.
    pub fn modules(&self) -> usize {
        self.fingers.iter().sum()
    }
}

/// The base layouts that apply to `fingers` fingers. One finger has nothing to oppose;
/// with two, circular and one-opposing-one coincide, so only circular is tried; from
/// three, two facing rows and one thumb facing the rest (the paper's Fig. 3).
pub fn bases(fingers: usize) -> &'static [BaseType] {
    match fingers {
        0 => &[],
        1 => &[BaseType::Linear],
        2 => &[BaseType::Linear, BaseType::Circular],
        _ => &BaseType::ALL,
    }
}

/// Whether `base` lays out `fingers` as another base of the list already does: with three
/// equal fingers a thumb facing two is the two facing rows.
fn duplicate(base: BaseType, fingers: &[usize]) -> bool {
    base == BaseType::Thumb && fingers.len() == 3 && fingers[0] == fingers[2]
}

/// The unordered partitions of `m` into exactly `f` parts, each in 1..=`max_part`, as
/// non-increasing vectors in decreasing lexicographic order.
pub fn partitions(m: usize, f: usize, max_part: usize) -> Vec<Vec<usize>> {
    fn fill(rest: usize, left: usize, cap: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if left == 0 {
            if rest == 0 {
                out.push(cur.clone());
            }
            return;
        }
        // Each remaining part is at least 1 and at most `cap`.
        if rest < left || rest > left * cap {
            return;
        }
        let hi = cap.min(rest - (left - 1));
        for p in (1..=hi).rev() {
            cur.push(p);
            fill(rest - p, left - 1, p, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    if f > 0 && max_part > 0 {
        fill(m, f, max_part, &mut Vec::with_capacity(f), &mut out);
    }
    out
}

/// Every configuration with exactly `m` modules and at most `max_per_finger` per finger,
/// in search order (fewer fingers first), on every base layout, all modules parallel.
pub fn configurations(m: usize, max_per_finger: usize) -> impl Iterator<Item = Configuration> {
    configurations_among(m, max_per_finger, &BaseType::ALL, &[0.0])
}

/// As [`configurations`], restricted to the base layouts `allowed` and trying each
/// assembly orientation of `twists` (radians) for every partition and base, in the order
/// given. A partition of single-module fingers has nothing to turn, so it is tried with
/// the first twist only.
pub fn configurations_among(
    m: usize,
    max_per_finger: usize,
    allowed: &[BaseType],
    twists: &[f64],
) -> impl Iterator<Item = Configuration> {
    let allowed = allowed.to_vec();
    let twists = if twists.is_empty() {
        vec![0.0]
    } else {
        twists.to_vec()
    };
    let max_per_finger = max_per_finger.max(1);
    let f_min = m.div_ceil(max_per_finger).max(1);
    (f_min..=m).flat_map(move |f| {
        let allowed = allowed.clone();
        let twists = twists.clone();
        partitions(m, f, max_per_finger)
            .into_iter()
            .flat_map(move |p| {
                let turnable = p.iter().any(|&x| x > 1);
                let n_twists = if turnable { twists.len() } else { 1 };
                let mut out = Vec::new();
                for &base in bases(f)
                    .iter()
                    .filter(|&&b| allowed.contains(&b) && !duplicate(b, &p))
                {
                    for &twist in &twists[..n_twists] {
                        out.push(Configuration {
                            fingers: p.clone(),
                            base,
                            twist,
                        });
                    }
                }
                out
            })
    })
}
