//! The plan's steps from a path of tree nodes, replayed in the quasi-static model from the
//! start, and merged (see [`crate::plan::plan`]).

use crate::metric::grasp_distance;
use crate::plan::{InHandSpace, Move, Node, PlanStep};
use graspkit_rrt::{Settings, rrt_forward};
use graspkit_spatial::Pose;
use rand_chacha::ChaCha8Rng;

/// `steps` from `start` with each run of one primitive merged into one step (and a run
/// that cancels out dropped) where the merged step lands within a tenth of the
/// tolerance of where the run did (the turning axis moves with the contacts, so a long
/// turn is not exactly two short ones): a roll +0.2 then −0.2 is no step, and every step
/// costs a controller's settling in physics. The unmerged steps when the merged ones end
/// farther than half the tolerance from where they did.
pub(crate) fn merged(space: &InHandSpace, start: Pose, steps: Vec<PlanStep>) -> Vec<PlanStep> {
    let check = space.settings.check_every;
    let near = 0.1 * space.settings.tolerance;
    let original = steps.clone();
    let mut out: Vec<PlanStep> = Vec::new();
    for s in steps {
        if let Some(last) = out.last()
            && last.primitive == s.primitive
        {
            let before = out.len().checked_sub(2).map_or(start, |i| out[i].X_GO);
            let amount = last.amount + s.amount;
            if amount.abs() < 1e-12 && grasp_distance(&before, &s.X_GO) < near {
                out.pop();
                continue;
            }
            if let Some(X) = space.object.apply(&before, s.primitive, amount, check)
                && grasp_distance(&X, &s.X_GO) < near
            {
                let last = out.last_mut().expect("a last step");
                last.amount = amount;
                last.X_GO = X;
                continue;
            }
        }
        out.push(s);
    }
    // Replayed from the start so every grasp is exactly what its step reaches.
    let mut at = start;
    for s in &mut out {
        match space.object.apply(&at, s.primitive, s.amount, check) {
            Some(X) => {
                s.X_GO = X;
                at = X;
            }
            None => return original,
        }
    }
    let end = original.last().map_or(start, |s| s.X_GO);
    if grasp_distance(&at, &end) > 0.5 * space.settings.tolerance {
        return original;
    }
    out
}

/// How near each node of a path its replay tries to come, as a fraction of the
/// tolerance, and with how many steps at most.
const TRACK_NEAR: f64 = 0.1;
const TRACK_STEPS: usize = 8;

/// The primitive steps through `path`, replayed in the model from its start so that the
/// reported grasps are the ones the steps reach. The goal tree's edges run backwards here
/// and the trees met only within the tolerance, so the replay does not follow the tree's
/// own steps blindly: toward each next node it takes, while it gets nearer, the
/// candidate step (every primitive ± k steps, which include the tree's edge and its
/// reverse) that lands nearest, and grows a small forward tree to the node when that
/// leaves it farther than the tolerance.
pub(crate) fn actions(
    space: &mut InHandSpace,
    path: &[Node],
    tolerance: f64,
    rng: &mut ChaCha8Rng,
) -> Vec<PlanStep> {
    let mut out = Vec::new();
    let mut at = path[0].X_GO;
    for next in &path[1..] {
        for _ in 0..TRACK_STEPS {
            let now = grasp_distance(&at, &next.X_GO);
            if now < TRACK_NEAR * tolerance {
                break;
            }
            let best = space
                .candidates(&at, false)
                .iter()
                .map(|c| (grasp_distance(&c.1, &next.X_GO), *c))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            match best {
                Some((d, (m, _, _))) if d < now - 1e-9 => at = emit(space, at, &m, &mut out),
                _ => break,
            }
        }
        if grasp_distance(&at, &next.X_GO) < tolerance {
            continue;
        }
        // Stuck: a small forward tree from here to the node (every edge a forward step);
        // on failure the replay goes on toward the node after.
        let local = Settings {
            tolerance,
            max_iterations: 150,
            max_connect_steps: 60,
            time_limit: None,
        };
        if let Some(p) = rrt_forward(space, Node::at(at), next, &local, rng).path {
            at = emit_path(space, &p, &mut out);
        }
    }
    out
}

/// Appends the steps of move `m` from grasp `from` to `out`, each with the grasp it
/// reaches; returns the last.
fn emit(space: &InHandSpace, from: Pose, m: &Move, out: &mut Vec<PlanStep>) -> Pose {
    let check = space.settings.check_every;
    let mut at = from;
    for &(primitive, amount) in m.steps() {
        // The move was valid when it became a candidate, and the model is deterministic.
        let Some(X) = space.object.apply(&at, primitive, amount, check) else {
            break;
        };
        out.push(PlanStep {
            primitive,
            amount,
            X_GO: X,
        });
        at = X;
    }
    at
}

/// Appends the steps along a forward tree's `path` (every node after the first carries
/// the move from its predecessor); returns the grasp reached.
pub(crate) fn emit_path(space: &InHandSpace, path: &[Node], out: &mut Vec<PlanStep>) -> Pose {
    let mut at = path[0].X_GO;
    for n in &path[1..] {
        let m = n.action.expect("forward nodes carry their move");
        at = emit(space, at, &m, out);
    }
    at
}
