//! Grasp-to-grasp planning (thesis §3.1.4): RRT-Connect over grasps `X_GO` with the
//! thesis's `Sample` (Algorithm 1: antipodal grasps from a surface point and a ray along
//! its normal) and `Extend` (Algorithm 2: every primitive ± k fixed steps from the nearest
//! grasp through the quasi-static [`crate::model`], the one nearest the target kept),
//! distances in [`grasp_distance`] (10 cm ≡ π rad).

use crate::metric::grasp_distance;
use crate::model::{HandBox, HeldObject};
use crate::primitive::Primitive;
use graspkit_geometry::{Mesh, MeshQuery, SurfaceSample, SurfaceSampler, validate};
use graspkit_gripper::Gripper;
use graspkit_rrt::{Outcome, Settings, Space, rrt_connect, rrt_forward, shortcut};
use graspkit_simulation::{SimObject, object::DEFAULT_HULL_DIRECTIONS};
use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::HashMap;
use std::time::{Duration, Instant};

/// Planner settings (ours; the thesis gives its structure, not its numbers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanSettings {
    /// Extend's fixed steps: metres of translation, radians of rotation.
    pub translation_step: f64,
    pub angle_step: f64,
    /// Each primitive steps by these multiples of its step, both ways.
    pub multiples: [f64; 3],
    /// The quasi-static model checks validity at least every this many metres (0.1 m ≡ π).
    pub check_every: f64,
    /// Two grasps closer than this are equal, metres (10 cm ≡ π rad).
    pub tolerance: f64,
    /// Sampled grasps: the far contact's normal within this angle of the near one's
    /// opposite, radians.
    pub antipodal_angle: f64,
    pub max_iterations: usize,
    pub time_limit: Option<Duration>,
    /// Shortcut attempts on a found path.
    pub shortcuts: usize,
}

impl Default for PlanSettings {
    fn default() -> Self {
        PlanSettings {
            translation_step: 0.005,
            angle_step: 0.2,
            multiples: [0.25, 1.0, 3.0],
            check_every: 0.002,
            tolerance: 0.005,
            antipodal_angle: 20f64.to_radians(),
            max_iterations: 3000,
            time_limit: Some(Duration::from_secs(5)),
            shortcuts: 50,
        }
    }
}

/// One step of a plan: the primitive and its amount (metres or radians) from the previous
/// grasp, and the grasp it reaches.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanStep {
    pub primitive: Primitive,
    pub amount: f64,
    #[serde(serialize_with = "crate::control::pose_json")]
    pub X_GO: Pose,
}

/// What the planner found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InHandPlan {
    /// A step sequence ends within the tolerance of the goal.
    pub solved: bool,
    /// RRT-Connect's trees met (the replay may still fall short).
    pub connected: bool,
    /// The start grasp, centred between the jaws.
    #[serde(serialize_with = "crate::control::pose_json")]
    pub start: Pose,
    #[serde(serialize_with = "crate::control::pose_json")]
    pub goal: Pose,
    pub steps: Vec<PlanStep>,
    /// Distance of the last grasp from the goal, metres.
    pub error: f64,
    pub iterations: usize,
    pub nodes: usize,
    pub seconds: f64,
}

/// The in-hand planning problem of one object in one hand.
pub struct InHandSpace {
    pub object: HeldObject,
    query: MeshQuery,
    /// Surface points with their smooth normals, drawn once (seeded) for `Sample`.
    pool: Vec<SurfaceSample>,
    settings: PlanSettings,
    /// Each grasp's candidates (by its pose's bits): Extend asks the nearest node again
    /// and again, and the thesis caches the primitive simulations alike.
    cache: HashMap<[u64; 7], Vec<(Primitive, f64, Pose)>>,
}

/// How close a step run backwards must come back to its start, metres (10 cm ≡ π rad).
const REVERSIBLE: f64 = 5e-4;

/// Surface points drawn for `Sample`.
const POOL: usize = 4096;

fn key(X: &Pose) -> [u64; 7] {
    let (t, r) = (X.translation, X.rotation);
    [t.x, t.y, t.z, r.x, r.y, r.z, r.w].map(f64::to_bits)
}

impl InHandSpace {
    /// None when the gripper has no belts or the mesh has no hull. The object's hull is
    /// the simulator's (simplified to [`DEFAULT_HULL_DIRECTIONS`] support points), so the
    /// plan and its execution in physics see the same body.
    pub fn new(mesh: &Mesh, gripper: &Gripper, settings: PlanSettings) -> Option<InHandSpace> {
        let hand = HandBox::of(gripper)?;
        let body = SimObject::new(mesh, Some(1.0), 1000.0, DEFAULT_HULL_DIRECTIONS).ok()?;
        let hull_O = body.shape.as_convex_polyhedron()?.points().to_vec();
        let query = MeshQuery::new(mesh, &validate(mesh));
        let sampler = SurfaceSampler::smooth(mesh, 30f64.to_radians());
        let mut rng = ChaCha8Rng::seed_from_u64(0x5A3_91E);
        let pool = (0..POOL).map(|_| sampler.sample(&mut rng)).collect();
        Some(InHandSpace {
            object: HeldObject { hull_O, hand },
            query,
            pool,
            settings,
            cache: HashMap::new(),
        })
    }

    /// Every primitive ± k steps from `X` that stays valid.
    fn candidates(&mut self, X: &Pose) -> &[(Primitive, f64, Pose)] {
        let s = self.settings;
        let object = &self.object;
        self.cache.entry(key(X)).or_insert_with(|| {
            let mut out = Vec::new();
            for p in Primitive::ALL {
                let step = if p == Primitive::Translate {
                    s.translation_step
                } else {
                    s.angle_step
                };
                for k in s.multiples {
                    for sign in [1.0, -1.0] {
                        let amount = sign * k * step;
                        // Only steps that run back to where they began: the goal tree's edges
                        // are replayed backwards.
                        if let Some(Y) = object.apply(X, p, amount, s.check_every)
                            && object
                                .apply(&Y, p, -amount, s.check_every)
                                .is_some_and(|Z| grasp_distance(&Z, X) < REVERSIBLE)
                        {
                            out.push((p, amount, Y));
                        }
                    }
                }
            }
            out
        })
    }

    /// An antipodal grasp (Algorithm 1), its frame turned at random about the closing
    /// axis and placed at a random height on the belts; None when rejected.
    pub fn sample_grasp(&self, rng: &mut ChaCha8Rng) -> Option<Pose> {
        let a = &self.pool[rng.random_range(0..self.pool.len())];
        let n1 = a.smooth_normal;
        let hit = self.query.ray_cast(a.point - n1 * 1e-6, -n1, 10.0)?;
        if hit.normal.dot(-n1) < self.settings.antipodal_angle.cos() {
            return None;
        }
        let mid = (a.point + hit.point) * 0.5;
        // y of G along n1, x and z turned about it by a random angle.
        let y = n1;
        let x0 = y.any_orthonormal_vector();
        let psi = rng.random::<f64>() * std::f64::consts::TAU;
        let x = Rotation::from_axis_angle(y, psi) * x0;
        let z = x.cross(y);
        let R_OG = Rotation::from_mat3(&graspkit_spatial::Mat3::from_cols(x, y, z));
        let X_GO = Pose::from_parts(mid, R_OG).inverse();
        let h = self.object.hand;
        let height = h.z.0 + (h.z.1 - h.z.0) * rng.random::<f64>();
        self.object
            .settle(&(Pose::from_translation(Vec3::Z * height) * X_GO))
    }
}

/// A grasp in a planning tree, with the primitive step that reached it from its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    pub X_GO: Pose,
    pub action: Option<(Primitive, f64)>,
}

impl Node {
    fn at(X_GO: Pose) -> Node {
        Node { X_GO, action: None }
    }
}

impl Space for InHandSpace {
    type State = Node;

    fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<Node> {
        self.sample_grasp(rng).map(Node::at)
    }

    fn extend(&mut self, from: &Node, to: &Node) -> Option<Node> {
        let now = grasp_distance(&from.X_GO, &to.X_GO);
        let (d, &(p, amount, X_GO)) = self
            .candidates(&from.X_GO)
            .iter()
            .map(|c| (grasp_distance(&c.2, &to.X_GO), c))
            .min_by(|a, b| a.0.total_cmp(&b.0))?;
        (d < now - 1e-9).then_some(Node {
            X_GO,
            action: Some((p, amount)),
        })
    }

    fn distance(&self, a: &Node, b: &Node) -> f64 {
        grasp_distance(&a.X_GO, &b.X_GO)
    }
}

/// Plans from grasp `start` to `goal` (both `X_GO`, centred between the jaws on the way
/// in); `Err` names which is not a valid grasp.
pub fn plan(
    space: &mut InHandSpace,
    start: &Pose,
    goal: &Pose,
    seed: u64,
) -> Result<InHandPlan, &'static str> {
    let began = Instant::now();
    let start = space.object.settle(start).ok_or("start")?;
    let goal = space.object.settle(goal).ok_or("goal")?;
    let s = space.settings;
    let settings = Settings {
        tolerance: s.tolerance,
        max_iterations: s.max_iterations,
        max_connect_steps: 200,
        time_limit: s.time_limit,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let found = rrt_connect(space, Node::at(start), Node::at(goal), &settings, &mut rng);
    let mut steps = Vec::new();
    let mut error = grasp_distance(&start, &goal);
    if let (Outcome::Solved, Some(path)) = (found.outcome, found.path.clone()) {
        let path = shortcut(space, path, s.tolerance, 200, s.shortcuts, &mut rng);
        steps = actions(space, &path, s.tolerance, &mut rng);
        let end = steps.last().map_or(start, |last| last.X_GO);
        if grasp_distance(&end, &goal) >= s.tolerance {
            // The greedy replay of the goal tree's part fell short: finish with a forward
            // tree from where it ended.
            let repair = rrt_forward(space, Node::at(end), &Node::at(goal), &settings, &mut rng);
            if let Some(p) = repair.path {
                steps.extend(p[1..].iter().map(|n| {
                    let (primitive, amount) = n.action.expect("forward nodes carry their step");
                    PlanStep {
                        primitive,
                        amount,
                        X_GO: n.X_GO,
                    }
                }));
            }
        }
        steps = merged(space, start, steps);
        error = steps
            .last()
            .map_or(error, |last| grasp_distance(&last.X_GO, &goal));
    }
    Ok(InHandPlan {
        solved: found.outcome == Outcome::Solved && error < s.tolerance,
        connected: found.outcome == Outcome::Solved,
        start,
        goal,
        steps,
        error,
        iterations: found.iterations,
        nodes: found.nodes,
        seconds: began.elapsed().as_secs_f64(),
    })
}

/// `steps` from `start` with each run of one primitive merged into one step (and a run
/// that cancels out dropped) where the merged step lands within a tenth of the
/// tolerance of where the run did (the turning axis moves with the contacts, so a long
/// turn is not exactly two short ones): a roll +0.2 then −0.2 is no step, and every step
/// costs a controller's settling in physics. The unmerged steps when the merged ones end
/// farther than half the tolerance from where they did.
fn merged(space: &InHandSpace, start: Pose, steps: Vec<PlanStep>) -> Vec<PlanStep> {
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

/// The primitive steps through `path`, replayed in the model from its start so that the
/// reported grasps are the ones the steps reach. The start tree's nodes carry the step
/// from their predecessor; the goal tree's carry the step from their successor, which
/// runs here reversed (candidates are kept only when they reverse, see
/// [`REVERSIBLE`]). Toward each next node the replay takes whichever of the two lands
/// nearer, and grows a small forward tree to the node when neither gets closer.
fn actions(
    space: &mut InHandSpace,
    path: &[Node],
    tolerance: f64,
    rng: &mut ChaCha8Rng,
) -> Vec<PlanStep> {
    let mut out = Vec::new();
    let mut at = Node::at(path[0].X_GO);
    let check = space.settings.check_every;
    for w in path.windows(2) {
        let (here, next) = (&w[0], &w[1]);
        // The next node's own step (start tree), or this node's step reversed (goal tree).
        let tries = [next.action, here.action.map(|(p, amount)| (p, -amount))];
        let best = tries
            .iter()
            .flatten()
            .filter_map(|&(p, amount)| {
                let X = space.object.apply(&at.X_GO, p, amount, check)?;
                Some((grasp_distance(&X, &next.X_GO), p, amount, X))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        // The right one of the two lands where the tree's edge did, up to the drift the
        // replay has gathered; take it unless it lands farther than the node is now.
        if let Some((d, primitive, amount, X)) = best
            && d <= grasp_distance(&at.X_GO, &next.X_GO).max(tolerance)
        {
            out.push(PlanStep {
                primitive,
                amount,
                X_GO: X,
            });
            at = Node::at(X);
            continue;
        }
        if grasp_distance(&at.X_GO, &next.X_GO) < tolerance {
            continue;
        }
        // Neither lands nearer: a small forward tree from here to the node (every edge a
        // forward step); on failure the replay goes on toward the node after.
        let local = Settings {
            tolerance,
            max_iterations: 150,
            max_connect_steps: 60,
            time_limit: None,
        };
        if let Some(p) = rrt_forward(space, Node::at(at.X_GO), next, &local, rng).path {
            for n in &p[1..] {
                let (primitive, amount) = n.action.expect("forward nodes carry their step");
                out.push(PlanStep {
                    primitive,
                    amount,
                    X_GO: n.X_GO,
                });
            }
            at = Node::at(p.last().expect("a path").X_GO);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_geometry::shapes;
    use graspkit_gripper::builtin::builtin;

    #[test]
    fn runs_of_one_primitive_merge_and_cancelling_runs_vanish() {
        let g = builtin("bop").unwrap();
        let space =
            InHandSpace::new(&shapes::sphere(0.025, 48, 24), &g, PlanSettings::default()).unwrap();
        let start = space.object.settle(&Pose::IDENTITY).unwrap();
        let mut at = start;
        let mut steps = Vec::new();
        for (primitive, amount) in [
            (Primitive::Roll, 0.2),
            (Primitive::Roll, -0.2),
            (Primitive::Pitch, 0.2),
            (Primitive::Pitch, 0.6),
            (Primitive::Translate, 0.005),
        ] {
            at = space.object.apply(&at, primitive, amount, 0.002).unwrap();
            steps.push(PlanStep {
                primitive,
                amount,
                X_GO: at,
            });
        }
        let m = merged(&space, start, steps);
        let kinds: Vec<_> = m.iter().map(|s| (s.primitive, s.amount)).collect();
        assert_eq!(kinds.len(), 2, "{kinds:?}");
        assert_eq!(kinds[0].0, Primitive::Pitch);
        assert!((kinds[0].1 - 0.8).abs() < 1e-12);
        assert_eq!(kinds[1], (Primitive::Translate, 0.005));
        assert!(grasp_distance(&m[1].X_GO, &at) < 0.5 * PlanSettings::default().tolerance);
    }
}
