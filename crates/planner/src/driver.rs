//! Running a planner: restarts in fixed-size batches over a thread pool, results merged in
//! restart order, so the output depends on the seed and the budget, never on the number of
//! threads (unless a wall-clock limit cuts the run short).

use crate::candidate::Grasp;
use crate::relevance::{Rank, RelevanceOptions, relevant_indices, sort_best_first};
use crate::{PlanContext, Planner};
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// Restarts run between two checks of the stopping rules. Fixed (not tied to the thread
/// count) so that where a run stops does not depend on the machine.
pub const BATCH: u64 = 16;

/// Restarts without a new distinct grasp after which the object's grasp set counts as
/// exhausted and the run stops, whatever budget is left (eight batches).
pub const SATURATION_WINDOW: u64 = 8 * BATCH;

/// When to stop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// Most restarts to run.
    pub restarts: u64,
    /// Stop once this many distinct (relevant) force-closure grasps are found, checked
    /// after each batch of [`BATCH`] restarts; the output keeps the best this many.
    pub grasps: Option<usize>,
    /// Stop after this wall time: no restart starts after it, and the grasps' volumes are
    /// computed as they are found, so the run ends within about one restart of the
    /// limit (it overshot by 26 % when the volumes came after the loop). Cuts the work
    /// short, so the output then depends on the machine's speed.
    pub time_limit: Option<Duration>,
    /// Also keep closed grasps without force closure (ranked after those with it). For
    /// underactuated hands, whose hard-contact epsilon says little (the Velvet paper).
    pub keep_without_force_closure: bool,
    /// Keep only force-closure grasps with epsilon at least this (the launch file's ε
    /// threshold of the pipeline paper, §4.1); 0 keeps every force-closure grasp. Grasps
    /// kept by `keep_without_force_closure` are kept whatever their epsilon.
    pub min_epsilon: f64,
    /// How grasps are ordered (and which of two twins the relevance filter keeps). Ranking
    /// by energy keeps every closed grasp, force closure or not (the Velvet paper ranks
    /// by its energy, Eq. 1, and uses no wrench metric).
    pub rank: Rank,
}

impl Budget {
    /// At most `restarts` restarts, stopping at `grasps` distinct grasps: no time limit,
    /// force-closure grasps only, any epsilon, ranked by epsilon.
    pub fn new(restarts: u64, grasps: Option<usize>) -> Budget {
        Budget {
            restarts,
            grasps,
            time_limit: None,
            keep_without_force_closure: false,
            min_epsilon: 0.0,
            rank: Rank::Epsilon,
        }
    }

    /// Whether a closed grasp is eligible for output under this budget.
    fn keeps(&self, g: &Grasp) -> bool {
        self.keep_without_force_closure
            || self.rank == Rank::Energy
            || (g.force_closure() && g.epsilon >= self.min_epsilon)
    }
}

/// Why the run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    Restarts,
    EnoughGrasps,
    TimeLimit,
    /// The planner has no restarts left (the normal planner ran out of vertices).
    Exhausted,
    /// [`SATURATION_WINDOW`] restarts in a row added no distinct grasp.
    Saturated,
    /// The caller asked to stop ([`plan_until`]: Ctrl-C in Python).
    Interrupted,
}

impl StopReason {
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::Restarts => "restart cap reached: raise --restarts for more",
            StopReason::EnoughGrasps => "enough grasps found",
            StopReason::TimeLimit => "time limit reached",
            StopReason::Exhausted => "no restarts left",
            StopReason::Saturated => {
                "the object's grasp set is exhausted: no new distinct grasp in the last 128 restarts"
            }
            StopReason::Interrupted => "interrupted",
        }
    }
}

/// Shown while planning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    pub restarts_done: u64,
    pub restarts_total: u64,
    pub candidates: u64,
    pub force_closure: usize,
    pub relevant: usize,
    pub best_epsilon: f64,
}

/// The outcome of [`plan`].
#[derive(Clone, Debug)]
pub struct PlanReport {
    /// Distinct force-closure grasps (or closed grasps, with
    /// `Budget::keep_without_force_closure`), best first, truncated to `Budget::grasps`.
    pub grasps: Vec<Grasp>,
    /// Force-closure grasps generated before the relevance filter.
    pub force_closure: usize,
    /// Distinct grasps kept after it (before truncation to `Budget::grasps`).
    pub relevant: usize,
    /// Closed grasps touching the object, force closure or not.
    pub closed: usize,
    /// Pre-grasp states closed and scored.
    pub candidates: u64,
    pub restarts: u64,
    pub stop: StopReason,
    pub elapsed: Duration,
}

/// Runs `planner` within `budget` on the current rayon pool (the caller's, installed with
/// `ThreadPool::install`, or the global one).
pub fn plan(
    planner: &dyn Planner,
    ctx: &PlanContext,
    budget: &Budget,
    seed: u64,
    relevance: &RelevanceOptions,
    progress: &(dyn Fn(&Progress) + Sync),
) -> PlanReport {
    plan_until(planner, ctx, budget, seed, relevance, progress, &|| false)
}

/// [`plan`] that also stops after the batch of restarts that is running once
/// `interrupted` says so (checked after every batch, with the progress); the report then
/// says [`StopReason::Interrupted`] and holds the grasps of the batches finished.
pub fn plan_until(
    planner: &dyn Planner,
    ctx: &PlanContext,
    budget: &Budget,
    seed: u64,
    relevance: &RelevanceOptions,
    progress: &(dyn Fn(&Progress) + Sync),
    interrupted: &(dyn Fn() -> bool + Sync),
) -> PlanReport {
    let start = Instant::now();
    let limit = planner
        .restart_limit(ctx)
        .map_or(budget.restarts, |l| l.min(budget.restarts));
    // The grasps eligible for output: force closure ones (or all closed ones).
    let mut force_closure: Vec<Grasp> = Vec::new();
    let mut kept: Vec<Grasp> = Vec::new();
    let (mut closed, mut candidates, mut done, mut n_fc) = (0usize, 0u64, 0u64, 0usize);
    let mut n_relevant = 0;
    let mut stop = if limit < budget.restarts {
        StopReason::Exhausted
    } else {
        StopReason::Restarts
    };
    let deadline = budget.time_limit.map(|t| start + t);
    // The distinct-grasp count after each batch, by restarts done: the saturation test.
    let mut history: Vec<(u64, usize)> = vec![(0, 0)];
    let past_deadline = || deadline.is_some_and(|d| Instant::now() >= d);
    while done < limit {
        let end = (done + BATCH).min(limit);
        let outcomes: Vec<_> = (done..end)
            .into_par_iter()
            .map(|r| (!past_deadline()).then(|| planner.restart(ctx, seed, r)))
            .collect();
        // Only the restarts before the first one skipped count, so the output is that of
        // the first `done` restarts.
        let ran = outcomes.iter().take_while(|o| o.is_some()).count();
        let cut = ran < outcomes.len();
        for o in outcomes.into_iter().map_while(|o| o) {
            candidates += o.candidates;
            closed += o.grasps.len();
            n_fc += o.grasps.iter().filter(|g| g.force_closure()).count();
            force_closure.extend(o.grasps.into_iter().filter(|g| budget.keeps(g)));
        }
        done += ran as u64;
        sort_best_first(&mut force_closure, budget.rank);
        let mut keep = relevant_indices(&force_closure, relevance);
        n_relevant = keep.len();
        if let Some(n) = budget.grasps {
            keep.truncate(n);
        }
        // Under a time limit the kept grasps get their volumes batch by batch, so that the
        // run ends within about one restart of the limit; otherwise once, at the end: a
        // volume (a full 6-D hull) costs 50-100 times an epsilon on area contacts, and the
        // kept set churns as better grasps arrive (1,400 volumes for 496 grasps kept).
        if deadline.is_some() {
            add_volumes(&mut force_closure, &keep, ctx, &past_deadline);
        }
        kept = keep.iter().map(|&i| force_closure[i].clone()).collect();
        progress(&Progress {
            restarts_done: done,
            restarts_total: limit,
            candidates,
            force_closure: n_fc,
            relevant: kept.len(),
            best_epsilon: force_closure.first().map_or(0.0, |g| g.epsilon),
        });
        if budget.grasps.is_some_and(|n| kept.len() >= n) {
            stop = StopReason::EnoughGrasps;
            break;
        }
        if interrupted() {
            stop = StopReason::Interrupted;
            break;
        }
        if cut || (done < limit && past_deadline()) {
            stop = StopReason::TimeLimit;
            break;
        }
        history.push((done, n_relevant));
        let window_start = history
            .iter()
            .rev()
            .find(|(d, _)| done - d >= SATURATION_WINDOW);
        if done < limit && window_start.is_some_and(|&(_, n)| n == n_relevant) {
            stop = StopReason::Saturated;
            break;
        }
    }
    if deadline.is_none() {
        let all: Vec<usize> = (0..kept.len()).collect();
        add_volumes(&mut kept, &all, ctx, &|| false);
    }
    // Past the deadline the rest stay without a volume and are not returned: the output is
    // the best grasps finished in time.
    kept.retain(|g| g.volume.is_some());
    PlanReport {
        grasps: kept,
        force_closure: n_fc,
        relevant: n_relevant,
        closed,
        candidates,
        restarts: done,
        stop,
        elapsed: start.elapsed(),
    }
}

/// Computes, in parallel, the volume of each grasp at the (ascending) indices `wanted` that
/// has none yet, unless `stop` says the time is up.
fn add_volumes(
    grasps: &mut [Grasp],
    wanted: &[usize],
    ctx: &PlanContext,
    stop: &(dyn Fn() -> bool + Sync),
) {
    let mut fresh: Vec<&mut Grasp> = Vec::new();
    let mut wanted = wanted.iter().copied().peekable();
    for (i, g) in grasps.iter_mut().enumerate() {
        if wanted.next_if_eq(&i).is_some() && g.volume.is_none() {
            fresh.push(g);
        }
    }
    fresh.into_par_iter().for_each(|g| {
        if !stop() {
            g.compute_volume(&ctx.frame);
        }
    });
}
