//! The configurations the design search tries, in the paper's order: total modules
//! m = 1, 2, …; for each, finger counts from f_min = ⌈m / M⌉ (Eq. 5) up to m; for each
//! count, the unordered partitions of m into that many fingers of 1..=M modules (largest
//! finger first, partitions in decreasing lexicographic order); for each partition, every
//! base layout that applies to its finger count (on the thumb base, each distinct finger
//! length as the thumb); for each layout, every assembly: each
//! module after a finger's first mounted at one of the allowed orientations
//! ([`assemblies`]).

use crate::modular::BaseType;

/// One gripper to try: modules per finger (non-increasing, except that on the thumb base
/// the first finger is the thumb, any of the lengths), the base layout and the assembly.
#[derive(Clone, Debug, PartialEq)]
pub struct Configuration {
    pub fingers: Vec<usize>,
    pub base: BaseType,
    /// Per finger, the orientation of each module after the first about the finger's axis
    /// relative to the first (radians; `fingers[f] - 1` values; all 0: every joint
    /// parallel, the finger bends in one plane). The first module's orientation is the
    /// base layout's: it bends toward the opposing fingers.
    pub orientations: Vec<Vec<f64>>,
}

impl Configuration {
    /// Total modules, m.
    pub fn modules(&self) -> usize {
        self.fingers.iter().sum()
    }

    /// Every module parallel to its finger's first, for `fingers`.
    pub fn parallel(fingers: &[usize]) -> Vec<Vec<f64>> {
        fingers
            .iter()
            .map(|&n| vec![0.0; n.saturating_sub(1)])
            .collect()
    }

    /// Whether some module is turned.
    pub fn twisted(&self) -> bool {
        self.orientations.iter().flatten().any(|&o| o != 0.0)
    }
}

/// Most assemblies tried per partition and base layout: with `t` allowed orientations
/// and `j` modules after the first, there are tʲ, so long fingers are cut to those with
/// the fewest turned modules (the enumeration's order).
pub const MAX_ASSEMBLIES: usize = 256;

/// The assemblies of `fingers` with module orientations from `allowed` (its first entry
/// the plain one; duplicates ignored), in a documented, finite order: by the number of
/// modules not at `allowed[0]` (none first), then lexicographically over (finger, module)
/// by the index in `allowed`; at most [`MAX_ASSEMBLIES`].
pub fn assemblies(fingers: &[usize], allowed: &[f64]) -> Vec<Vec<Vec<f64>>> {
    let mut values: Vec<f64> = Vec::new();
    for &a in allowed {
        if !values.contains(&a) {
            values.push(a);
        }
    }
    if values.is_empty() {
        values.push(0.0);
    }
    let slots: usize = fingers.iter().map(|&n| n.saturating_sub(1)).sum();
    /// Appends to `out`, in lexicographic order, the patterns extending `prefix` with
    /// exactly `turned` more slots away from index 0 (a depth-first walk that only enters
    /// prefixes that can still be completed, so the cost is that of the output).
    fn walk(
        prefix: &mut Vec<usize>,
        slots: usize,
        turned: usize,
        t: usize,
        out: &mut Vec<Vec<usize>>,
    ) {
        if out.len() == MAX_ASSEMBLIES {
            return;
        }
        let left = slots - prefix.len();
        if left == 0 {
            out.push(prefix.clone());
            return;
        }
        for i in 0..t {
            let rest = match (i, turned) {
                (0, r) => r,
                (_, 0) => continue,
                (_, r) => r - 1,
            };
            if rest < left {
                prefix.push(i);
                walk(prefix, slots, rest, t, out);
                prefix.pop();
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let t = values.len();
    let most = if t > 1 { slots } else { 0 };
    for turned in 0..=most {
        walk(&mut Vec::with_capacity(slots), slots, turned, t, &mut out);
    }
    out.into_iter()
        .map(|pattern| {
            let mut it = pattern.into_iter().map(|i| values[i]);
            fingers
                .iter()
                .map(|&n| it.by_ref().take(n.saturating_sub(1)).collect())
                .collect()
        })
        .collect()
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

/// The finger orders a base tries for partition `p`: on the thumb base the first finger
/// is the thumb, so each distinct finger length takes that place in turn (longest first,
/// the others after it in `p`'s order); other bases take `p` as it is. With three
/// fingers, the shortest as the thumb facing the other two is the two-row layout
/// (`Opposable`: the first two facing the third) mirrored, so it is left out.
fn thumbs(base: BaseType, p: &[usize]) -> Vec<Vec<usize>> {
    if base != BaseType::Thumb {
        return vec![p.to_vec()];
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    for (i, &n) in p.iter().enumerate() {
        if p[..i].contains(&n) {
            continue;
        }
        let mut order = vec![n];
        order.extend(
            p.iter()
                .enumerate()
                .filter(|&(k, _)| k != i)
                .map(|(_, &x)| x),
        );
        let mirrored_rows = p.len() == 3 && order == [p[2], p[0], p[1]];
        if !mirrored_rows {
            out.push(order);
        }
    }
    out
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

/// As [`configurations`], restricted to the base layouts `allowed` and trying, for every
/// partition and base, each assembly with module orientations from `orientations`
/// (radians; [`assemblies`], in its order).
pub fn configurations_among(
    m: usize,
    max_per_finger: usize,
    allowed: &[BaseType],
    orientations: &[f64],
) -> impl Iterator<Item = Configuration> {
    let allowed = allowed.to_vec();
    let orientations = orientations.to_vec();
    let max_per_finger = max_per_finger.max(1);
    let f_min = m.div_ceil(max_per_finger).max(1);
    (f_min..=m).flat_map(move |f| {
        let allowed = allowed.clone();
        let orientations = orientations.clone();
        partitions(m, f, max_per_finger)
            .into_iter()
            .flat_map(move |p| {
                let mut out = Vec::new();
                for &base in bases(f).iter().filter(|&&b| allowed.contains(&b)) {
                    for fingers in thumbs(base, &p) {
                        for o in assemblies(&fingers, &orientations) {
                            out.push(Configuration {
                                fingers: fingers.clone(),
                                base,
                                orientations: o,
                            });
                        }
                    }
                }
                out
            })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assemblies_come_fewest_turned_first_and_cover_every_pattern() {
        let q = std::f64::consts::FRAC_PI_2;
        let a = assemblies(&[3, 1, 2], &[0.0, q]);
        // Three modules after a first: 2³ patterns.
        assert_eq!(a.len(), 8);
        assert_eq!(a[0], vec![vec![0.0, 0.0], vec![], vec![0.0]]);
        assert_eq!(a[1], vec![vec![0.0, 0.0], vec![], vec![q]]);
        assert_eq!(a[3], vec![vec![q, 0.0], vec![], vec![0.0]]);
        assert_eq!(a[7], vec![vec![q, q], vec![], vec![q]]);
        let turned = |x: &Vec<Vec<f64>>| x.iter().flatten().filter(|&&o| o != 0.0).count();
        assert!(a.windows(2).all(|w| turned(&w[0]) <= turned(&w[1])));
        let mut unique = a.clone();
        unique.dedup();
        assert_eq!(unique.len(), 8);
        // Nothing to turn on single-module fingers; repeated or missing values.
        assert_eq!(
            assemblies(&[1, 1], &[0.0, q]),
            vec![vec![Vec::<f64>::new(), vec![]]]
        );
        assert_eq!(assemblies(&[2], &[0.0, 0.0]).len(), 1);
        assert_eq!(assemblies(&[2], &[]), vec![vec![vec![0.0]]]);
    }

    #[test]
    fn every_distinct_finger_is_tried_as_the_thumb_without_mirrored_duplicates() {
        let t = |p: &[usize]| thumbs(BaseType::Thumb, p);
        assert_eq!(t(&[3, 2, 1]), vec![vec![3, 2, 1], vec![2, 3, 1]]);
        assert_eq!(t(&[2, 1, 1]), vec![vec![2, 1, 1]]);
        assert_eq!(t(&[1, 1, 1]), Vec::<Vec<usize>>::new());
        assert_eq!(t(&[2, 1, 1, 1]), vec![vec![2, 1, 1, 1], vec![1, 2, 1, 1]]);
        assert_eq!(thumbs(BaseType::Circular, &[1, 1, 1]), vec![vec![1, 1, 1]]);
        let c: Vec<Configuration> = configurations(6, 3)
            .filter(|c| c.base == BaseType::Thumb && c.fingers.len() == 3)
            .collect();
        let orders: Vec<Vec<usize>> = c.iter().map(|c| c.fingers.clone()).collect();
        // Six modules on three fingers of at most three: [3, 2, 1] and [2, 2, 2]; the
        // equal fingers' thumb layout is the two rows.
        assert_eq!(orders, vec![vec![3, 2, 1], vec![2, 3, 1]]);
    }

    #[test]
    fn long_fingers_are_cut_to_the_fewest_turned() {
        let a = assemblies(&[5, 5, 5], &[0.0, 1.0]);
        assert_eq!(a.len(), MAX_ASSEMBLIES);
        let turned = |x: &Vec<Vec<f64>>| x.iter().flatten().filter(|&&o| o != 0.0).count();
        // 1 + 12 + 66 + 220 = 299 patterns have at most 3 turned modules.
        assert!(a.iter().all(|x| turned(x) <= 3));
        assert_eq!(a.iter().filter(|x| turned(x) <= 2).count(), 79);
    }
}
