//! Bidirectional RRT-Connect (Kuffner and LaValle, 2000), generic over the problem: a
//! [`Space`] says how to sample a state, how to take one step from a state toward another,
//! and how far apart two states are. The BOP thesis (§3.1.4) plans in-hand motions with it
//! by replacing `Sample` (antipodal grasps) and `Extend` (the best primitive step); arm
//! motion planning (`graspkit-motion`) uses the same core with joint-space states.
//!
//! Written here rather than taken from a crate: the maintained Rust RRT crates plan in
//! fixed-dimension float vectors with straight-line steering, while in-hand planning
//! steers through primitives on poses.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::time::{Duration, Instant};

/// A planning problem.
pub trait Space {
    type State: Clone;
    /// A random state (None: this draw was rejected; the planner counts it and goes on).
    fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<Self::State>;
    /// One step from `from` toward `to`: the state reached, or None when no step brings it
    /// closer (blocked).
    fn extend(&mut self, from: &Self::State, to: &Self::State) -> Option<Self::State>;
    /// One step of the goal tree from `from` toward `to`: its edges are run from the
    /// new state back to `from` in the plan, so where steps cannot all be reversed this
    /// offers only those that can. The same as [`Space::extend`] unless overridden.
    fn extend_reverse(&mut self, from: &Self::State, to: &Self::State) -> Option<Self::State> {
        self.extend(from, to)
    }
    /// A distance between states (the planner's nearest-neighbour metric).
    fn distance(&self, a: &Self::State, b: &Self::State) -> f64;
}

/// Planner settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Two states closer than this are equal (the trees have met).
    pub tolerance: f64,
    /// Most samples drawn.
    pub max_iterations: usize,
    /// Most steps one connect attempt takes.
    pub max_connect_steps: usize,
    /// Wall-clock budget (None: none).
    pub time_limit: Option<Duration>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            tolerance: 1e-2,
            max_iterations: 2000,
            max_connect_steps: 50,
            time_limit: None,
        }
    }
}

/// Why a plan ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Solved,
    /// The sample budget ran out.
    Iterations,
    /// The time limit passed.
    TimeLimit,
}

/// A plan: the states from start to goal (both included) when solved.
#[derive(Clone, Debug)]
pub struct Plan<S> {
    pub path: Option<Vec<S>>,
    pub outcome: Outcome,
    /// Samples drawn and tree nodes added (both trees).
    pub iterations: usize,
    pub nodes: usize,
}

struct Tree<S> {
    states: Vec<S>,
    parent: Vec<usize>,
}

impl<S: Clone> Tree<S> {
    fn new(root: S) -> Tree<S> {
        Tree {
            states: vec![root],
            parent: vec![usize::MAX],
        }
    }

    fn add(&mut self, s: S, parent: usize) -> usize {
        self.states.push(s);
        self.parent.push(parent);
        self.states.len() - 1
    }

    fn nearest<P: Space<State = S>>(&self, space: &P, to: &S) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, s) in self.states.iter().enumerate() {
            let d = space.distance(s, to);
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    /// Root to node `i`.
    fn branch(&self, mut i: usize) -> Vec<S> {
        let mut out = Vec::new();
        while i != usize::MAX {
            out.push(self.states[i].clone());
            i = self.parent[i];
        }
        out.reverse();
        out
    }
}

enum Reach {
    Reached(usize),
    Advanced(usize),
    Trapped,
}

/// Extends `tree` from its nearest node toward `target` by one step; `forward` for the
/// start's tree, not for the goal's.
fn extend<P: Space>(
    space: &mut P,
    tree: &mut Tree<P::State>,
    target: &P::State,
    tol: f64,
    forward: bool,
) -> Reach {
    let near = tree.nearest(space, target);
    let from = tree.states[near].clone();
    let step = if forward {
        space.extend(&from, target)
    } else {
        space.extend_reverse(&from, target)
    };
    match step {
        Some(s) => {
            let close = space.distance(&s, target) < tol;
            let i = tree.add(s, near);
            if close {
                Reach::Reached(i)
            } else {
                Reach::Advanced(i)
            }
        }
        None => Reach::Trapped,
    }
}

/// RRT-Connect from `start` to `goal`, seeded by `rng`: the same seed gives the same plan.
pub fn rrt_connect<P: Space>(
    space: &mut P,
    start: P::State,
    goal: P::State,
    settings: &Settings,
    rng: &mut ChaCha8Rng,
) -> Plan<P::State> {
    let began = Instant::now();
    if space.distance(&start, &goal) < settings.tolerance {
        return Plan {
            path: Some(vec![start, goal]),
            outcome: Outcome::Solved,
            iterations: 0,
            nodes: 2,
        };
    }
    let mut a = Tree::new(start);
    let mut b = Tree::new(goal);
    // Whether `a` grows from the start (the trees swap every iteration).
    let mut a_is_start = true;
    let mut outcome = Outcome::Iterations;
    let mut path = None;
    let mut iterations = 0;
    while iterations < settings.max_iterations {
        if settings.time_limit.is_some_and(|t| began.elapsed() > t) {
            outcome = Outcome::TimeLimit;
            break;
        }
        iterations += 1;
        // Every tenth draw aims at the other tree's root, as goal bias.
        let target = if rng.random::<f64>() < 0.1 {
            Some(b.states[0].clone())
        } else {
            space.sample(rng)
        };
        if let Some(target) = target
            && let Reach::Advanced(i) | Reach::Reached(i) =
                extend(space, &mut a, &target, settings.tolerance, a_is_start)
        {
            let new = a.states[i].clone();
            // Connect: grow `b` toward the new state until it arrives or is trapped.
            for _ in 0..settings.max_connect_steps {
                match extend(space, &mut b, &new, settings.tolerance, !a_is_start) {
                    Reach::Reached(j) => {
                        let (mut from_a, from_b) = (a.branch(i), b.branch(j));
                        from_a.extend(from_b.into_iter().rev());
                        if !a_is_start {
                            from_a.reverse();
                        }
                        path = Some(from_a);
                        break;
                    }
                    Reach::Advanced(_) => continue,
                    Reach::Trapped => break,
                }
            }
            if path.is_some() {
                outcome = Outcome::Solved;
                break;
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Plan {
        nodes: a.states.len() + b.states.len(),
        path,
        outcome,
        iterations,
    }
}

/// A single tree grown from `start` toward samples and, every fifth draw, toward `goal`,
/// until a node is within the tolerance of `goal`: for steps that cannot be run backwards
/// (a path RRT-Connect's goal tree grew must be replayed from its start), every edge here
/// is a forward step.
pub fn rrt_forward<P: Space>(
    space: &mut P,
    start: P::State,
    goal: &P::State,
    settings: &Settings,
    rng: &mut ChaCha8Rng,
) -> Plan<P::State> {
    let began = Instant::now();
    let mut tree = Tree::new(start);
    let mut iterations = 0;
    let mut outcome = Outcome::Iterations;
    let mut path = None;
    if space.distance(&tree.states[0], goal) < settings.tolerance {
        path = Some(tree.branch(0));
        outcome = Outcome::Solved;
    }
    while path.is_none() && iterations < settings.max_iterations {
        if settings.time_limit.is_some_and(|t| began.elapsed() > t) {
            outcome = Outcome::TimeLimit;
            break;
        }
        iterations += 1;
        let toward_goal = rng.random::<f64>() < 0.2;
        let target = if toward_goal {
            Some(goal.clone())
        } else {
            space.sample(rng)
        };
        let Some(target) = target else { continue };
        // Toward the goal, keep stepping while it gets closer (a connect).
        let steps = if toward_goal {
            settings.max_connect_steps
        } else {
            1
        };
        for _ in 0..steps {
            match extend(space, &mut tree, &target, settings.tolerance, true) {
                Reach::Trapped => break,
                Reach::Reached(i) | Reach::Advanced(i) => {
                    if space.distance(&tree.states[i], goal) < settings.tolerance {
                        path = Some(tree.branch(i));
                        outcome = Outcome::Solved;
                        break;
                    }
                }
            }
        }
    }
    Plan {
        nodes: tree.states.len(),
        path,
        outcome,
        iterations,
    }
}

/// Shortens `path` by trying, `tries` times, to reach a later state from an earlier one
/// with at most `max_steps` extend steps; a success replaces the states between.
pub fn shortcut<P: Space>(
    space: &mut P,
    path: Vec<P::State>,
    tolerance: f64,
    max_steps: usize,
    tries: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<P::State> {
    let mut path = path;
    for _ in 0..tries {
        if path.len() < 3 {
            break;
        }
        let i = rng.random_range(0..path.len() - 2);
        let j = rng.random_range(i + 2..path.len());
        let mut chain = vec![path[i].clone()];
        let mut reached = false;
        for _ in 0..max_steps.min(j - i - 1) {
            let Some(s) = space.extend(chain.last().expect("chain"), &path[j]) else {
                break;
            };
            reached = space.distance(&s, &path[j]) < tolerance;
            chain.push(s);
            if reached {
                break;
            }
        }
        if reached {
            // The chain's last state stands in for path[j] (within the tolerance).
            chain.pop();
            let mut out = path[..i].to_vec();
            out.extend(chain);
            out.extend(path[j..].iter().cloned());
            path = out;
        }
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The unit square with a wall at x = 0.5 open only for y > 0.8; steps of 0.05.
    struct Walled;

    fn blocked(p: [f64; 2]) -> bool {
        (p[0] - 0.5).abs() < 0.02 && p[1] < 0.8
    }

    impl Space for Walled {
        type State = [f64; 2];
        fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<[f64; 2]> {
            let p = [rng.random::<f64>(), rng.random::<f64>()];
            (!blocked(p)).then_some(p)
        }
        fn extend(&mut self, from: &[f64; 2], to: &[f64; 2]) -> Option<[f64; 2]> {
            let d = self.distance(from, to);
            let k = (0.05 / d).min(1.0);
            let p = [
                from[0] + (to[0] - from[0]) * k,
                from[1] + (to[1] - from[1]) * k,
            ];
            // Check the segment at ten points.
            let free = (0..=10).all(|i| {
                let t = i as f64 / 10.0;
                !blocked([
                    from[0] + (p[0] - from[0]) * t,
                    from[1] + (p[1] - from[1]) * t,
                ])
            });
            free.then_some(p)
        }
        fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
            (a[0] - b[0]).hypot(a[1] - b[1])
        }
    }

    #[test]
    fn connects_around_a_wall_and_the_same_seed_gives_the_same_path() {
        let s = Settings::default();
        let plan = |seed| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rrt_connect(&mut Walled, [0.1, 0.1], [0.9, 0.1], &s, &mut rng)
        };
        let p = plan(3);
        assert_eq!(p.outcome, Outcome::Solved);
        let path = p.path.unwrap();
        assert_eq!(path[0], [0.1, 0.1]);
        assert_eq!(*path.last().unwrap(), [0.9, 0.1]);
        // Every step is short and free; the path goes over the wall's end.
        for w in path.windows(2) {
            assert!(Walled.distance(&w[0], &w[1]) <= 0.05 + s.tolerance);
            assert!(!blocked(w[1]));
        }
        assert!(path.iter().any(|q| q[1] > 0.8));
        assert_eq!(plan(3).path.unwrap(), path);
        // Shortcutting keeps the ends and never lengthens the path.
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let short = shortcut(&mut Walled, path.clone(), s.tolerance, 40, 50, &mut rng);
        assert_eq!(short[0], path[0]);
        assert_eq!(short.last(), path.last());
        assert!(short.len() <= path.len());
    }

    #[test]
    fn the_forward_tree_reaches_the_goal_through_the_opening() {
        let s = Settings::default();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let p = rrt_forward(&mut Walled, [0.1, 0.1], &[0.9, 0.1], &s, &mut rng);
        assert_eq!(p.outcome, Outcome::Solved);
        let path = p.path.unwrap();
        assert_eq!(path[0], [0.1, 0.1]);
        assert!(Walled.distance(path.last().unwrap(), &[0.9, 0.1]) < s.tolerance);
        assert!(path.iter().any(|q| q[1] > 0.8));
    }

    #[test]
    fn an_unreachable_goal_ends_with_the_budget() {
        struct Closed;
        impl Space for Closed {
            type State = f64;
            fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<f64> {
                Some(rng.random::<f64>())
            }
            fn extend(&mut self, from: &f64, to: &f64) -> Option<f64> {
                // Nothing crosses 0.5.
                let next = from + (to - from).clamp(-0.05, 0.05);
                ((next < 0.5) == (*from < 0.5) && next != *from).then_some(next)
            }
            fn distance(&self, a: &f64, b: &f64) -> f64 {
                (a - b).abs()
            }
        }
        let s = Settings {
            max_iterations: 200,
            ..Settings::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let p = rrt_connect(&mut Closed, 0.1, 0.9, &s, &mut rng);
        assert_eq!(p.outcome, Outcome::Iterations);
        assert!(p.path.is_none());
        assert_eq!(p.iterations, 200);
    }

    /// The walled square, recording which tree each step grew: the goal tree's states
    /// (reached backwards) and the start tree's.
    #[derive(Default)]
    struct Recorded {
        forward: Vec<[f64; 2]>,
        backward: Vec<[f64; 2]>,
        wrong_tree: usize,
    }

    impl Space for Recorded {
        type State = [f64; 2];
        fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<[f64; 2]> {
            Walled.sample(rng)
        }
        fn extend(&mut self, from: &[f64; 2], to: &[f64; 2]) -> Option<[f64; 2]> {
            self.wrong_tree += usize::from(self.backward.contains(from));
            let p = Walled.extend(from, to)?;
            self.forward.push(p);
            Some(p)
        }
        fn extend_reverse(&mut self, from: &[f64; 2], to: &[f64; 2]) -> Option<[f64; 2]> {
            self.wrong_tree += usize::from(self.forward.contains(from));
            let p = Walled.extend(from, to)?;
            self.backward.push(p);
            Some(p)
        }
        fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
            Walled.distance(a, b)
        }
    }

    #[test]
    fn the_goal_tree_grows_backwards_and_the_start_tree_forwards() {
        let mut space = Recorded::default();
        space.forward.push([0.1, 0.1]);
        space.backward.push([0.9, 0.1]);
        let settings = Settings {
            tolerance: 0.06,
            max_iterations: 5000,
            ..Settings::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let plan = rrt_connect(&mut space, [0.1, 0.1], [0.9, 0.1], &settings, &mut rng);
        assert_eq!(plan.outcome, Outcome::Solved);
        assert!(space.forward.len() > 1 && space.backward.len() > 1);
        assert_eq!(space.wrong_tree, 0);
        // The forward single tree steps forwards only.
        let backward = space.backward.len();
        rrt_forward(&mut space, [0.1, 0.1], &[0.9, 0.1], &settings, &mut rng);
        assert_eq!(space.backward.len(), backward);
    }
}
