//! Joint-space motion planning: RRT-Connect (`graspkit-rrt`, the core the in-hand planner
//! uses) over the arm's joint box with collision-checked straight edges, then random
//! shortcutting. Seeded: the same seed, world and query give the same path.

use crate::edge::{Resolution, SweepBound, path_hit, segment_hit};
use crate::world::{Check, Hit, Scratch, World};
use graspkit_rrt::{Outcome, Settings, Space, rrt_connect};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// Planner settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlanSettings {
    /// Longest tree edge, joint-space Euclidean (radians).
    pub step: f64,
    /// Most tree extensions.
    pub max_iterations: usize,
    /// Wall-clock budget per query (seconds).
    pub time_limit: f64,
    /// Random shortcut attempts on the found path.
    pub shortcut_tries: usize,
    pub seed: u64,
}

impl Default for PlanSettings {
    fn default() -> Self {
        PlanSettings {
            step: 0.4,
            max_iterations: 20_000,
            time_limit: 1.0,
            shortcut_tries: 60,
            seed: 0,
        }
    }
}

/// Why a query has no path.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanFailure {
    #[error("the start configuration is in collision: {0}")]
    StartInCollision(Hit),
    #[error("the goal configuration is in collision: {0}")]
    GoalInCollision(Hit),
    #[error("the {which} configuration has {joint} at {value} outside [{lower}, {upper}]")]
    OutOfLimits {
        which: &'static str,
        joint: String,
        value: f64,
        lower: f64,
        upper: f64,
    },
    #[error("the {which} configuration has {got} values; the arm has {want} joints")]
    WrongLength {
        which: &'static str,
        got: usize,
        want: usize,
    },
    #[error("no path found in {iterations} extensions ({why})")]
    NotFound {
        iterations: usize,
        why: &'static str,
    },
}

/// A collision-free joint path.
#[derive(Clone, Debug, PartialEq)]
pub struct JointPath {
    /// From start to goal, straight segments between them.
    pub waypoints: Vec<Vec<f64>>,
    /// RRT extensions drawn, tree nodes and full-arm collision checks made.
    pub iterations: usize,
    pub nodes: usize,
    pub checks: u64,
}

/// RRT's view of the joint box.
struct JointSpace<'a> {
    world: &'a World,
    bound: &'a SweepBound,
    lower: Vec<f64>,
    upper: Vec<f64>,
    step: f64,
    resolution: Resolution,
    scratch: Scratch,
}

impl Space for JointSpace<'_> {
    type State = Vec<f64>;

    fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<Vec<f64>> {
        Some(
            self.lower
                .iter()
                .zip(&self.upper)
                .map(|(&l, &u)| rng.random_range(l..=u))
                .collect(),
        )
    }

    fn extend(&mut self, from: &Vec<f64>, to: &Vec<f64>) -> Option<Vec<f64>> {
        let d = self.distance(from, to);
        let t = if d > self.step { self.step / d } else { 1.0 };
        let new: Vec<f64> = from.iter().zip(to).map(|(a, b)| a + t * (b - a)).collect();
        let hit = segment_hit(
            self.world,
            self.bound,
            from,
            &new,
            &self.resolution,
            &mut self.scratch,
        );
        hit.is_none().then_some(new)
    }

    fn distance(&self, a: &Vec<f64>, b: &Vec<f64>) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y) * (x - y))
            .sum::<f64>()
            .sqrt()
    }
}

/// Checks a configuration's length and limits.
pub fn check_limits(world: &World, which: &'static str, q: &[f64]) -> Result<(), PlanFailure> {
    let joints = &world.model.chain.joints;
    if q.len() != joints.len() {
        return Err(PlanFailure::WrongLength {
            which,
            got: q.len(),
            want: joints.len(),
        });
    }
    for (j, &v) in joints.iter().zip(q) {
        if !(v >= j.lower && v <= j.upper) {
            return Err(PlanFailure::OutOfLimits {
                which,
                joint: j.name.clone(),
                value: v,
                lower: j.lower,
                upper: j.upper,
            });
        }
    }
    Ok(())
}

/// A collision-free path from `start` to `goal` (both within the limits), shortcut. Edges
/// are checked at [`Resolution::PLANNING`] (grown bodies: free by construction for the
/// true ones); when an end is itself within the growth of something (a configuration
/// 2.5 mm from the table), at [`Resolution::VERIFY`] instead, which cannot prove it but
/// misses only contacts under 0.5 mm deep.
pub fn plan_path(
    world: &World,
    bound: &SweepBound,
    start: &[f64],
    goal: &[f64],
    settings: &PlanSettings,
) -> Result<JointPath, PlanFailure> {
    check_limits(world, "start", start)?;
    check_limits(world, "goal", goal)?;
    let mut scratch = Scratch::default();
    if let Some(h) = world.first_hit(start, &mut scratch) {
        return Err(PlanFailure::StartInCollision(h));
    }
    if let Some(h) = world.first_hit(goal, &mut scratch) {
        return Err(PlanFailure::GoalInCollision(h));
    }
    let close = [start, goal].iter().any(|q| {
        world
            .first_hit_with(q, &mut scratch, Check::Padded)
            .is_some()
    });
    let resolution = if close {
        Resolution::VERIFY
    } else {
        Resolution::PLANNING
    };
    let mut path = plan_at(world, bound, start, goal, settings, resolution)?;
    path.checks += scratch.checks;
    Ok(path)
}

/// RRT-Connect and shortcutting with edges checked at `resolution` (the ends are free).
fn plan_at(
    world: &World,
    bound: &SweepBound,
    start: &[f64],
    goal: &[f64],
    settings: &PlanSettings,
    resolution: Resolution,
) -> Result<JointPath, PlanFailure> {
    let began = Instant::now();
    let mut scratch = Scratch::default();
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    // The straight segment first: in an open workspace it is the answer.
    if segment_hit(world, bound, start, goal, &resolution, &mut scratch).is_none() {
        return Ok(JointPath {
            waypoints: vec![start.to_vec(), goal.to_vec()],
            iterations: 0,
            nodes: 2,
            checks: scratch.checks,
        });
    }
    let joints = &world.model.chain.joints;
    let mut space = JointSpace {
        world,
        bound,
        lower: joints.iter().map(|j| j.lower).collect(),
        upper: joints.iter().map(|j| j.upper).collect(),
        step: settings.step,
        resolution,
        scratch,
    };
    let rrt = Settings {
        tolerance: 1e-9,
        max_iterations: settings.max_iterations,
        max_connect_steps: usize::MAX,
        time_limit: Some(Duration::from_secs_f64(settings.time_limit.max(0.0))),
    };
    let plan = rrt_connect(&mut space, start.to_vec(), goal.to_vec(), &rrt, &mut rng);
    let Some(path) = plan.path else {
        return Err(PlanFailure::NotFound {
            iterations: plan.iterations,
            why: match plan.outcome {
                Outcome::TimeLimit => "the time limit passed",
                _ => "the extension budget ran out",
            },
        });
    };
    let left =
        Duration::from_secs_f64(settings.time_limit.max(0.0)).saturating_sub(began.elapsed());
    let waypoints = shortcut(&mut space, path, settings.shortcut_tries, left, &mut rng);
    Ok(JointPath {
        waypoints,
        iterations: plan.iterations,
        nodes: plan.nodes,
        checks: space.scratch.checks,
    })
}

/// Random shortcutting: joins two random waypoints straight when the segment is free,
/// then drops waypoints whose neighbours see each other.
fn shortcut(
    space: &mut JointSpace,
    mut path: Vec<Vec<f64>>,
    tries: usize,
    budget: Duration,
    rng: &mut ChaCha8Rng,
) -> Vec<Vec<f64>> {
    let began = Instant::now();
    let free = |space: &mut JointSpace, a: &[f64], b: &[f64]| {
        segment_hit(
            space.world,
            space.bound,
            a,
            b,
            &Resolution::PLANNING,
            &mut space.scratch,
        )
        .is_none()
    };
    for _ in 0..tries {
        if path.len() < 3 || began.elapsed() > budget {
            break;
        }
        let i = rng.random_range(0..path.len() - 2);
        let j = rng.random_range(i + 2..path.len());
        if free(space, &path[i], &path[j]) {
            path.drain(i + 1..j);
        }
    }
    let mut i = 0;
    while i + 2 < path.len() {
        if free(space, &path[i], &path[i + 2]) {
            path.remove(i + 1);
        } else {
            i += 1;
        }
    }
    path
}

/// Re-checks a path at [`Resolution::VERIFY`]: the first contact, or None.
pub fn verify(world: &World, path: &[Vec<f64>]) -> Option<(usize, f64, Hit)> {
    let bound = SweepBound::new(&world.model);
    path_hit(
        world,
        &bound,
        path,
        &Resolution::VERIFY,
        &mut Scratch::default(),
    )
}
