//! `plan --validate`: plan, lift-test what was planned, and plan more until enough grasps
//! survive or the planner's budget ends.

use crate::error::Result;
use crate::simulate::LiftSummary;
use graspkit_gripper::Gripper;
use graspkit_planner::{Grasp, PlanReport, StopReason};
use graspkit_simulation::LiftOutcome;
use graspkit_spatial::Pose;
use std::collections::{BTreeMap, HashMap};
use std::time::{Duration, Instant};

/// Most grasps a validated plan asks the planner for, as a multiple of those wanted:
/// beyond it, an object whose grasps mostly fail the lift test is reported as such rather
/// than planned without end.
pub const MAX_OVERSAMPLING: usize = 16;

/// Lift tests of grasps started as `(X_OG, open posture)`, one outcome each.
pub(crate) type LiftTests<'a> = dyn Fn(&[(Pose, Vec<f64>)]) -> Result<Vec<LiftOutcome>> + 'a;

/// What [`plan_validated`] found.
pub(crate) struct Validated {
    /// The last plan's report.
    pub report: PlanReport,
    /// Its grasps that held, best first, at most those wanted.
    pub held: Vec<Grasp>,
    /// Each held grasp's slip in the hand, metres.
    pub slips: Vec<f64>,
    pub summary: LiftSummary,
}

/// A grasp's identity across rounds: its pose's bits (the planner is deterministic, so a
/// grasp found again is the same pose exactly).
fn key(X_OG: &Pose) -> [u64; 7] {
    let (t, r) = (X_OG.translation, X_OG.rotation);
    [t.x, t.y, t.z, r.x, r.y, r.z, r.w].map(f64::to_bits)
}

/// Plans with `run(grasps, time_limit)` asking first for twice the `wanted` grasps, lift
/// tests (with `lift`) each grasp not tested before, and while fewer than `wanted` held
/// and the planner stopped only because it had as many as asked, asks for twice as many
/// again (up to [`MAX_OVERSAMPLING`] × `wanted`, within `time_limit` over all rounds).
/// Returns the last plan's report, its grasps that held (best first, at most `wanted`)
/// with their slips, and the lift tests' summary over every grasp tested; a lift-test
/// error ends it.
pub(crate) fn plan_validated(
    run: &dyn Fn(usize, Option<Duration>) -> PlanReport,
    lift: &LiftTests<'_>,
    g: &Gripper,
    wanted: usize,
    time_limit: Option<Duration>,
    mass: f64,
) -> Result<Validated> {
    let start = Instant::now();
    let mut verdicts: HashMap<[u64; 7], Option<&'static str>> = HashMap::new();
    let mut slips: HashMap<[u64; 7], f64> = HashMap::new();
    let mut failures: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut lift_seconds = 0.0;
    let mut target = wanted.saturating_mul(2);
    let mut rounds = 0;
    loop {
        let remaining = time_limit.map(|t| t.saturating_sub(start.elapsed()));
        let report = run(target, remaining);
        let untested: Vec<(Pose, Vec<f64>)> = report
            .grasps
            .iter()
            .filter(|x| !verdicts.contains_key(&key(&x.X_OG)))
            .map(|x| (x.X_OG, g.open_posture()))
            .collect();
        let t = Instant::now();
        let outcomes = lift(&untested)?;
        lift_seconds += t.elapsed().as_secs_f64();
        for ((X_OG, _), o) in untested.iter().zip(&outcomes) {
            let failure = o.failure.map(|f| f.as_str());
            if let Some(f) = failure {
                *failures.entry(f).or_default() += 1;
            }
            verdicts.insert(key(X_OG), failure);
            slips.insert(key(X_OG), o.slip);
        }
        rounds += 1;
        let held: Vec<Grasp> = report
            .grasps
            .iter()
            .filter(|x| verdicts.get(&key(&x.X_OG)) == Some(&None))
            .take(wanted)
            .cloned()
            .collect();
        let more = report.stop == StopReason::EnoughGrasps
            && target < wanted.saturating_mul(MAX_OVERSAMPLING)
            && remaining.is_none_or(|r| !r.is_zero());
        if held.len() >= wanted || !more {
            let summary = LiftSummary {
                held: verdicts.values().filter(|v| v.is_none()).count(),
                tested: verdicts.len(),
                mass,
                seconds: lift_seconds,
                failures,
                rounds,
                planned: report.grasps.len(),
            };
            let held_slips = held.iter().map(|x| slips[&key(&x.X_OG)]).collect();
            return Ok(Validated {
                report,
                held,
                slips: held_slips,
                summary,
            });
        }
        target = target.saturating_mul(2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_simulation::Failure;
    use graspkit_spatial::Vec3;
    use std::cell::RefCell;

    /// A planner whose i-th grasp sits at x = i mm, finding at most `available`.
    fn fake_plan(grasps: usize, available: usize) -> PlanReport {
        let n = grasps.min(available);
        PlanReport {
            grasps: (0..n)
                .map(|i| Grasp {
                    X_OG: Pose::from_translation(Vec3::new(i as f64 * 1e-3, 0.0, 0.0)),
                    q: vec![],
                    pregrasp_q: vec![],
                    contacts: vec![],
                    epsilon: 1.0 / (1.0 + i as f64),
                    volume: None,
                    energy: None,
                    planner: "fake",
                    seed: 1,
                    restart: i as u64,
                })
                .collect(),
            force_closure: n,
            relevant: n,
            closed: n,
            candidates: n as u64,
            restarts: n as u64,
            stop: if n == grasps {
                StopReason::EnoughGrasps
            } else {
                StopReason::Saturated
            },
            elapsed: Duration::ZERO,
        }
    }

    /// Grasp i holds iff i is a multiple of `every`; every pose tested is logged.
    fn run_validated(
        wanted: usize,
        available: usize,
        every: usize,
    ) -> (Vec<usize>, LiftSummary, Vec<Vec<usize>>) {
        let g = graspkit_gripper::builtin::builtin("robotiq-2f85").unwrap();
        let log = RefCell::new(Vec::new());
        let index = |X: &Pose| (X.translation.x * 1e3).round() as usize;
        let lift = |starts: &[(Pose, Vec<f64>)]| {
            log.borrow_mut()
                .push(starts.iter().map(|(X, _)| index(X)).collect::<Vec<_>>());
            Ok(starts
                .iter()
                .map(|(X, _)| {
                    let held = index(X).is_multiple_of(every);
                    LiftOutcome {
                        success: held,
                        failure: (!held).then_some(Failure::Dropped),
                        slip: 0.0,
                        contacts_closed: vec![],
                        contacts_end: vec![],
                        q_closed: vec![],
                        simulated: 0.0,
                        wall: 0.0,
                        trajectory: None,
                        closing_shift: 0.0,
                        collision_parts: 1,
                    }
                })
                .collect())
        };
        let run = |n: usize, _: Option<Duration>| fake_plan(n, available);
        let v = plan_validated(&run, &lift, &g, wanted, None, 1.0).unwrap();
        assert_eq!(v.slips.len(), v.held.len());
        let kept = v.held.iter().map(|x| index(&x.X_OG)).collect();
        (kept, v.summary, log.into_inner())
    }

    #[test]
    fn too_few_survivors_make_it_plan_more_and_test_only_the_new_grasps() {
        // 10 wanted: 20 planned give 7 survivors, 40 give 14.
        let (kept, summary, log) = run_validated(10, 1000, 3);
        assert_eq!(kept, (0..10).map(|i| 3 * i).collect::<Vec<_>>());
        assert_eq!(summary.rounds, 2);
        assert_eq!(summary.planned, 40);
        assert_eq!((summary.tested, summary.held), (40, 14));
        assert_eq!(summary.failures.get("dropped"), Some(&26));
        assert_eq!(log, vec![(0..20).collect::<Vec<_>>(), (20..40).collect()]);
    }

    #[test]
    fn it_stops_when_the_planner_runs_dry_or_at_the_oversampling_cap() {
        // The object has 25 grasps: 9 hold, and the second round finds no more.
        let (kept, summary, _) = run_validated(10, 25, 3);
        assert_eq!((kept.len(), summary.rounds, summary.tested), (9, 2, 25));
        // One grasp in a thousand holds: 20, 40, 80 and 160 = 16 × 10 planned, then stop.
        let (kept, summary, _) = run_validated(10, 10_000, 1000);
        assert_eq!(kept, vec![0]);
        assert_eq!(summary.planned, 10 * MAX_OVERSAMPLING);
        assert_eq!((summary.rounds, summary.tested), (4, 160));
    }
}
