//! Grasp-to-grasp planning (thesis §3.1.4): RRT-Connect over grasps `X_GO` with the
//! thesis's `Sample` (Algorithm 1: antipodal grasps from a surface point and a ray along
//! its normal) and `Extend` (Algorithm 2: every primitive ± k fixed steps from the nearest
//! grasp through the quasi-static [`crate::model`], the one nearest the target kept),
//! distances in [`grasp_distance`] (10 cm ≡ π rad).

use crate::metric::grasp_distance;
use crate::model::{HandBox, HeldObject};
use crate::modes::ModeLabel;
use crate::primitive::Primitive;
use crate::replay;
use graspkit_geometry::{Mesh, MeshQuery, Patches, SurfaceSample, SurfaceSampler, validate};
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
            max_iterations: 10_000,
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
    /// The start's and the goal's modes ([`crate::modes`]); None where a contact is off
    /// the mesh's faces.
    pub start_mode: Option<ModeLabel>,
    pub goal_mode: Option<ModeLabel>,
    /// Start and goal are in different modes: refused without searching (§3.2.3).
    pub unreachable: bool,
    pub iterations: usize,
    pub nodes: usize,
    pub seconds: f64,
}

/// The in-hand planning problem of one object in one hand.
pub struct InHandSpace {
    pub object: HeldObject,
    pub(crate) query: MeshQuery,
    /// The mesh's smooth surfaces, split at [`InHandSpace::crease`].
    pub(crate) patches: Patches,
    /// Surface points with their smooth normals, drawn once (seeded) for `Sample`.
    pool: Vec<SurfaceSample>,
    pub(crate) settings: PlanSettings,
    /// Each grasp's candidates (by its pose's bits): Extend asks the nearest node again
    /// and again, and the thesis caches the primitive simulations alike.
    cache: HashMap<[u64; 7], Vec<Candidate>>,
    /// The same with the slides, used while `focus` is set.
    slide_cache: HashMap<[u64; 7], Vec<Candidate>>,
    /// While not empty, `Sample` draws grasps near one of these instead of antipodal
    /// grasps anywhere (see [`InHandSpace::sample_near`]) and `Extend` offers the slides
    /// too.
    pub(crate) focus: Vec<Pose>,
}

/// A step from a grasp: the move, the grasp it reaches, and whether it runs back to where
/// it began (see [`REVERSIBLE`]; None until the goal tree asks).
pub(crate) type Candidate = (Move, Pose, Option<bool>);

/// What takes a tree's node to the next: one primitive step, or a short sequence of
/// them (the slides of [`InHandSpace::slides`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Move {
    steps: [(Primitive, f64); 3],
    len: usize,
}

impl Move {
    pub fn one(primitive: Primitive, amount: f64) -> Move {
        Move {
            steps: [(primitive, amount); 3],
            len: 1,
        }
    }

    fn of(steps: &[(Primitive, f64)]) -> Move {
        let mut m = Move::one(steps[0].0, steps[0].1);
        m.steps[..steps.len()].copy_from_slice(steps);
        m.len = steps.len();
        m
    }

    /// The primitive steps in order (metres or radians each).
    pub fn steps(&self) -> &[(Primitive, f64)] {
        &self.steps[..self.len]
    }

    /// The steps undone: in reverse order, each negated.
    fn reversed(&self) -> Move {
        let mut r: Vec<(Primitive, f64)> = self.steps().iter().map(|&(p, a)| (p, -a)).collect();
        r.reverse();
        Move::of(&r)
    }
}

/// Turns of the slides, radians, and their translations in steps of
/// [`PlanSettings::translation_step`].
const SLIDE_TURNS: [f64; 2] = [std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2];
const SLIDE_STEPS: [f64; 3] = [0.0, 1.0, 3.0];

/// How close a step run backwards must come back to its start, metres (10 cm ≡ π rad).
const REVERSIBLE: f64 = 5e-4;

/// Surface points drawn for `Sample`.
const POOL: usize = 4096;

/// Most primitive steps of a walk in [`InHandSpace::sample_near`].
const NEAR_WALK: u32 = 4;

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
        let hull = body.shape.as_convex_polyhedron()?;
        let adjacent = hull.vertices_adj_to_face();
        let faces = hull.faces().iter().map(|f| {
            let first = f.first_vertex_or_edge as usize;
            (
                f.normal,
                &adjacent[first..first + f.num_vertices_or_edges as usize],
            )
        });
        let object = HeldObject::new(
            hull.points().to_vec(),
            faces,
            hand,
            settings.antipodal_angle,
        );
        let query = MeshQuery::new(mesh, &validate(mesh));
        let sampler = SurfaceSampler::smooth(mesh, 30f64.to_radians());
        let mut rng = ChaCha8Rng::seed_from_u64(0x5A3_91E);
        let pool = (0..POOL).map(|_| sampler.sample(&mut rng)).collect();
        Some(InHandSpace {
            object,
            query,
            patches: Patches::of(mesh, 2.0 * settings.antipodal_angle),
            pool,
            settings,
            cache: HashMap::new(),
            slide_cache: HashMap::new(),
            focus: Vec::new(),
        })
    }

    /// The crease angle between surface patches, radians: twice the normal-alignment
    /// angle (see [`crate::modes`]).
    pub fn crease(&self) -> f64 {
        2.0 * self.settings.antipodal_angle
    }

    /// Every primitive ± k steps from `X` that stays valid; around a focus (the repair
    /// near the goal) also the [`InHandSpace::slides`]. With `reversibility`, each says
    /// whether it runs back to where it began (twice the work, so only the goal tree asks).
    pub(crate) fn candidates(&mut self, X: &Pose, reversibility: bool) -> &[Candidate] {
        let s = self.settings;
        let slides = !self.focus.is_empty();
        let object = &self.object;
        let cache = if slides {
            &mut self.slide_cache
        } else {
            &mut self.cache
        };
        let list = cache.entry(key(X)).or_insert_with(|| {
            let mut moves = Vec::new();
            for p in Primitive::ALL {
                let step = if p == Primitive::Translate {
                    s.translation_step
                } else {
                    s.angle_step
                };
                for k in s.multiples {
                    for sign in [1.0, -1.0] {
                        moves.push(Move::one(p, sign * k * step));
                    }
                }
            }
            if slides {
                moves.extend(Self::slides(&s));
            }
            moves
                .into_iter()
                .filter_map(|m| Some((m, object.run(X, &m, s.check_every)?, None)))
                .collect()
        });
        if reversibility {
            // The goal tree's edges are replayed backwards, so it grows by these alone.
            for (m, Y, back) in list.iter_mut().filter(|c| c.2.is_none()) {
                *back = Some(
                    object
                        .run(Y, &m.reversed(), s.check_every)
                        .is_some_and(|Z| grasp_distance(&Z, X) < REVERSIBLE),
                );
            }
        }
        list
    }

    /// Moves that shift the object along the belts' width (x of G), which no primitive
    /// does alone: a roll about the contacts' midpoint, a translation, a roll back about
    /// the midpoint it has moved to. Rolling about a point off the object's centre turns
    /// its offset from that point, so even with no translation the pair changes the
    /// offset (a cube's by the cosine of the turn); irreversible by nature.
    fn slides(s: &PlanSettings) -> Vec<Move> {
        let mut out = Vec::new();
        for turn in SLIDE_TURNS {
            for sign in [1.0, -1.0] {
                for k in SLIDE_STEPS {
                    for dir in [1.0, -1.0] {
                        if k == 0.0 && dir < 0.0 {
                            continue;
                        }
                        let d = dir * k * s.translation_step;
                        out.push(if k == 0.0 {
                            Move::of(&[
                                (Primitive::Roll, sign * turn),
                                (Primitive::Roll, -sign * turn),
                            ])
                        } else {
                            Move::of(&[
                                (Primitive::Roll, sign * turn),
                                (Primitive::Translate, d),
                                (Primitive::Roll, -sign * turn),
                            ])
                        });
                    }
                }
            }
        }
        out
    }

    /// A grasp a few random primitive steps from `X` (each up to three steps of
    /// [`PlanSettings`] either way), so in the part of the grasp set the primitives reach
    /// from it; None when the first step is not valid.
    pub fn sample_near(&self, X: &Pose, rng: &mut ChaCha8Rng) -> Option<Pose> {
        let s = self.settings;
        let mut at = None;
        let mut from = *X;
        for _ in 0..rng.random_range(1..=NEAR_WALK) {
            let p = Primitive::ALL[rng.random_range(0..Primitive::ALL.len())];
            let step = if p == Primitive::Translate {
                s.translation_step
            } else {
                s.angle_step
            };
            let amount = step * 3.0 * (2.0 * rng.random::<f64>() - 1.0);
            match self.object.apply(&from, p, amount, s.check_every) {
                Some(Y) => {
                    from = Y;
                    at = Some(Y);
                }
                None => break,
            }
        }
        at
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

impl HeldObject {
    /// The grasp after move `m` from `X_GO` (see [`HeldObject::apply`]).
    pub(crate) fn run(&self, X_GO: &Pose, m: &Move, check_every: f64) -> Option<Pose> {
        m.steps().iter().try_fold(*X_GO, |X, &(p, amount)| {
            self.apply(&X, p, amount, check_every)
        })
    }
}

impl InHandSpace {
    /// `Extend` (Algorithm 2): the candidate step from `from` that lands nearest `to`, if
    /// nearer than `from` is; only reversible ones for the goal tree.
    fn step_toward(&mut self, from: &Node, to: &Node, reversible: bool) -> Option<Node> {
        let now = grasp_distance(&from.X_GO, &to.X_GO);
        let (d, &(m, X_GO, _)) = self
            .candidates(&from.X_GO, reversible)
            .iter()
            .filter(|c| c.2 == Some(true) || !reversible)
            .map(|c| (grasp_distance(&c.1, &to.X_GO), c))
            .min_by(|a, b| a.0.total_cmp(&b.0))?;
        (d < now - 1e-9).then_some(Node {
            X_GO,
            action: Some(m),
        })
    }
}

/// A grasp in a planning tree, with the primitive step that reached it from its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    pub X_GO: Pose,
    pub action: Option<Move>,
}

impl Node {
    pub(crate) fn at(X_GO: Pose) -> Node {
        Node { X_GO, action: None }
    }
}

impl Space for InHandSpace {
    type State = Node;

    fn sample(&mut self, rng: &mut ChaCha8Rng) -> Option<Node> {
        if self.focus.is_empty() {
            self.sample_grasp(rng)
        } else {
            let X = self.focus[rng.random_range(0..self.focus.len())];
            self.sample_near(&X, rng)
        }
        .map(Node::at)
    }

    fn extend(&mut self, from: &Node, to: &Node) -> Option<Node> {
        self.step_toward(from, to, false)
    }

    fn extend_reverse(&mut self, from: &Node, to: &Node) -> Option<Node> {
        self.step_toward(from, to, true)
    }

    fn distance(&self, a: &Node, b: &Node) -> f64 {
        grasp_distance(&a.X_GO, &b.X_GO)
    }
}

/// Plans from grasp `start` to `goal` (both `X_GO`, centred between the jaws on the way
/// in); `Err` names which is not a valid grasp. A goal in another mode than the start is
/// answered at once as unreachable.
pub fn plan(
    space: &mut InHandSpace,
    start: &Pose,
    goal: &Pose,
    seed: u64,
) -> Result<InHandPlan, &'static str> {
    let began = Instant::now();
    let start = space.object.settle(start).ok_or("start")?;
    let goal = space.object.settle(goal).ok_or("goal")?;
    let (start_mode, goal_mode) = (space.mode_of(&start), space.mode_of(&goal));
    let unreachable = start_mode.zip(goal_mode).is_some_and(|(a, b)| a != b);
    let unsolved = InHandPlan {
        solved: false,
        connected: false,
        start,
        goal,
        steps: Vec::new(),
        error: grasp_distance(&start, &goal),
        start_mode,
        goal_mode,
        unreachable,
        iterations: 0,
        nodes: 0,
        seconds: 0.0,
    };
    if unreachable {
        return Ok(InHandPlan {
            seconds: began.elapsed().as_secs_f64(),
            ..unsolved
        });
    }
    let s = space.settings;
    let deadline = s.time_limit.map(|t| began + t);
    let mut best = unsolved;
    // Restarts with new seeds while the budget lasts: a search whose replay fell short
    // often succeeds from a different tree. A fixed number, so the answer does not depend
    // on the machine's speed unless the time limit cuts it.
    for attempt in 0..ATTEMPTS {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ attempt.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let tried = search(space, &start, &goal, deadline, &mut rng);
        let (iterations, nodes) = (best.iterations + tried.iterations, best.nodes + tried.nodes);
        if tried.solved || (tried.connected && (!best.connected || tried.error < best.error)) {
            best = InHandPlan {
                start_mode,
                goal_mode,
                ..tried
            };
        }
        best.iterations = iterations;
        best.nodes = nodes;
        if best.solved || deadline.is_some_and(|d| Instant::now() >= d) {
            break;
        }
    }
    best.seconds = began.elapsed().as_secs_f64();
    Ok(best)
}

/// Restarts of [`plan`]'s search.
const ATTEMPTS: u64 = 3;

/// One RRT-Connect search from `start` to `goal` (settled, in one mode) until `deadline`:
/// the trees, the path shortcut and replayed, the gap to the goal closed by a forward
/// tree.
fn search(
    space: &mut InHandSpace,
    start: &Pose,
    goal: &Pose,
    deadline: Option<Instant>,
    rng: &mut ChaCha8Rng,
) -> InHandPlan {
    let s = space.settings;
    let left = || deadline.map(|d| d.saturating_duration_since(Instant::now()));
    let settings = Settings {
        tolerance: s.tolerance,
        max_iterations: s.max_iterations,
        max_connect_steps: 200,
        time_limit: left(),
    };
    let (start, goal) = (*start, *goal);
    let found = rrt_connect(space, Node::at(start), Node::at(goal), &settings, rng);
    let mut steps = Vec::new();
    let mut error = grasp_distance(&start, &goal);
    if let (Outcome::Solved, Some(path)) = (found.outcome, found.path.clone()) {
        let path = shortcut(space, path, s.tolerance, 200, s.shortcuts, rng);
        steps = replay::actions(space, &path, s.tolerance, rng);
        let end = steps.last().map_or(start, |last| last.X_GO);
        if grasp_distance(&end, &goal) >= s.tolerance {
            // The trees met within the tolerance and the goal tree's steps run backwards,
            // so the replay ends off the goal: a forward tree from there, sampled by short
            // primitive walks around the path the trees found (the corridor to the goal)
            // and, half the samples, around the goal, stepping with the slides too.
            space.focus = path.iter().map(|n| n.X_GO).collect();
            space.focus.extend(std::iter::repeat_n(goal, path.len()));
            let repair_settings = Settings {
                time_limit: left(),
                ..settings
            };
            let repair = rrt_forward(space, Node::at(end), &Node::at(goal), &repair_settings, rng);
            space.focus.clear();
            if let Some(p) = repair.path {
                replay::emit_path(space, &p, &mut steps);
            }
        }
        steps = replay::merged(space, start, steps);
        error = steps
            .last()
            .map_or(error, |last| grasp_distance(&last.X_GO, &goal));
    }
    InHandPlan {
        solved: found.outcome == Outcome::Solved && error < s.tolerance,
        connected: found.outcome == Outcome::Solved,
        start,
        goal,
        steps,
        error,
        start_mode: None,
        goal_mode: None,
        unreachable: false,
        iterations: found.iterations,
        nodes: found.nodes,
        seconds: 0.0,
    }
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
        let m = replay::merged(&space, start, steps);
        let kinds: Vec<_> = m.iter().map(|s| (s.primitive, s.amount)).collect();
        assert_eq!(kinds.len(), 2, "{kinds:?}");
        assert_eq!(kinds[0].0, Primitive::Pitch);
        assert!((kinds[0].1 - 0.8).abs() < 1e-12);
        assert_eq!(kinds[1], (Primitive::Translate, 0.005));
        assert!(grasp_distance(&m[1].X_GO, &at) < 0.5 * PlanSettings::default().tolerance);
    }
}
