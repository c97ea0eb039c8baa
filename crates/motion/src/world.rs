//! The arm among obstacles: which body pairs are checked, and the full-arm collision test
//! (broad phase on boxes, narrow phase with parry). Obstacles are in the base frame B.

use crate::model::{ArmModel, BodyGroup};
use graspkit_geometry::MeshQuery;
use graspkit_spatial::{Pose, Vec3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::query;
use parry3d_f64::shape::SharedShape;
use rand::{Rng, SeedableRng};
use std::sync::Arc;

/// An obstacle's geometry: a convex shape (boxes, cylinders, hulls: solid), or a mesh
/// (parry tests its surface; a closed mesh also catches a body entirely inside it).
#[derive(Clone)]
pub enum ObstacleShape {
    Convex(SharedShape),
    Mesh(Arc<MeshQuery>),
}

/// A named obstacle at `X_BS`.
#[derive(Clone)]
pub struct Obstacle {
    pub name: String,
    pub X_BS: Pose,
    pub shape: ObstacleShape,
}

impl Obstacle {
    fn aabb(&self) -> Aabb {
        match &self.shape {
            ObstacleShape::Convex(s) => s.compute_aabb(&self.X_BS),
            ObstacleShape::Mesh(m) => m.shape().local_aabb().transform_by(&self.X_BS),
        }
    }
}

/// Two things in contact: body or obstacle names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hit {
    pub first: String,
    pub second: String,
}

impl std::fmt::Display for Hit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} hits {}", self.first, self.second)
    }
}

/// Random configurations drawn to find body pairs in contact by construction.
const STRUCTURAL_SAMPLES: usize = 200;

/// The arm, its obstacles and the pairs to test.
#[derive(Clone)]
pub struct World {
    pub model: ArmModel,
    pub obstacles: Vec<Obstacle>,
    obstacle_aabbs: Vec<Aabb>,
    /// Body pairs (i < j) tested for self-collision.
    self_pairs: Vec<(usize, usize)>,
    /// `exempt[b * obstacles + o]`: body b may touch obstacle o (fingers on the object).
    exempt: Vec<bool>,
}

/// Whether bodies a and b are tested against each other before the structural pass.
fn may_collide(a: &crate::model::Body, b: &crate::model::Body) -> bool {
    use BodyGroup::{Arm, Gripper, Held};
    if a.frame == b.frame {
        return false; // rigidly joined: their overlap never changes
    }
    match (a.group, b.group) {
        (Gripper, Gripper) | (Gripper, Held) | (Held, Gripper) => false,
        // The adjacent-link rule: links joined by one joint overlap at the joint. The
        // gripper counts as part of the last link.
        (Arm | Gripper, Arm | Gripper) => a.frame.abs_diff(b.frame) > 1,
        (Held, _) | (_, Held) => true,
    }
}

/// Arm body pairs (i < j) in contact in all of 200 seeded random configurations:
/// overlapping by construction (MoveIt's setup assistant calls them "always in
/// collision"), so never tested. Computed once per arm.
pub(crate) fn always_touching(model: &ArmModel) -> Vec<(usize, usize)> {
    let arm: Vec<usize> = (0..model.bodies.len())
        .filter(|&b| model.bodies[b].group == BodyGroup::Arm)
        .collect();
    let mut candidates = Vec::new();
    for (k, &i) in arm.iter().enumerate() {
        for &j in &arm[k + 1..] {
            if may_collide(&model.bodies[i], &model.bodies[j]) {
                candidates.push((i, j));
            }
        }
    }
    let mut always = vec![true; candidates.len()];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x5e1f);
    let mut scratch = Scratch::default();
    for _ in 0..STRUCTURAL_SAMPLES {
        let q: Vec<f64> = model
            .chain
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        place(model, &q, &mut scratch, Check::Exact);
        for (k, &(i, j)) in candidates.iter().enumerate() {
            always[k] &= bodies_touch(model, i, j, &scratch);
        }
    }
    candidates
        .into_iter()
        .zip(always)
        .filter(|(_, a)| *a)
        .map(|(p, _)| p)
        .collect()
}

/// Which shapes a check tests: the bodies as they are, or grown by
/// [`crate::model::PADDING`] (planning's edges).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Check {
    #[default]
    Exact,
    Padded,
}

/// Poses and boxes of every body at `q`.
fn place(model: &ArmModel, q: &[f64], s: &mut Scratch, check: Check) {
    model.chain.frames_into(q, &mut s.joint_frames);
    s.poses.clear();
    s.aabbs.clear();
    for b in &model.bodies {
        let X_BF = if b.frame == 0 {
            Pose::IDENTITY
        } else {
            s.joint_frames[b.frame - 1]
        };
        let X_BS = X_BF * b.X_FS;
        let local = match check {
            Check::Exact => &b.local_aabb,
            Check::Padded => &b.padded_aabb,
        };
        s.aabbs.push(local.transform_by(&X_BS));
        s.poses.push(X_BS);
    }
    s.check = check;
}

/// The shape a check tests.
fn shape_of(b: &crate::model::Body, check: Check) -> &SharedShape {
    match check {
        Check::Exact => &b.shape,
        Check::Padded => &b.padded,
    }
}

fn bodies_touch(model: &ArmModel, i: usize, j: usize, s: &Scratch) -> bool {
    if !s.aabbs[i].intersects(&s.aabbs[j]) {
        return false;
    }
    let (a, b) = (&model.bodies[i], &model.bodies[j]);
    let (sa, sb) = (shape_of(a, s.check), shape_of(b, s.check));
    query::intersection_test(&s.poses[i], sa.as_ref(), &s.poses[j], sb.as_ref())
        .is_ok_and(|r| r.intersecting)
}

impl World {
    /// The arm among `obstacles`. Self-collision pairs: every pair of bodies on different
    /// frames, except those of adjacent links (the gripper counts as part of the last
    /// link), the gripper's own, the gripper with the held object, and the arm's pairs in
    /// contact by construction ([`ArmModel::always_touching`]).
    pub fn new(model: ArmModel, obstacles: Vec<Obstacle>) -> World {
        let n = model.bodies.len();
        let mut self_pairs = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                if may_collide(&model.bodies[i], &model.bodies[j])
                    && !model.always_touching.contains(&(i, j))
                {
                    self_pairs.push((i, j));
                }
            }
        }
        World {
            obstacle_aabbs: obstacles.iter().map(Obstacle::aabb).collect(),
            exempt: vec![false; n * obstacles.len()],
            model,
            obstacles,
            self_pairs,
        }
    }

    /// The self-collision pairs tested, by body name.
    pub fn self_pairs(&self) -> impl Iterator<Item = (&str, &str)> {
        self.self_pairs.iter().map(|&(i, j)| {
            (
                self.model.bodies[i].name.as_str(),
                self.model.bodies[j].name.as_str(),
            )
        })
    }

    /// Lets body `b` touch obstacle `o` (or forbids it again).
    pub fn set_exempt(&mut self, b: usize, o: usize, exempt: bool) {
        let m = self.obstacles.len();
        self.exempt[b * m + o] = exempt;
    }

    /// Removes every exemption.
    pub fn clear_exemptions(&mut self) {
        self.exempt.fill(false);
    }

    /// The index of the obstacle named `name`.
    pub fn obstacle(&self, name: &str) -> Option<usize> {
        self.obstacles.iter().position(|o| o.name == name)
    }

    fn touches_obstacle(&self, b: usize, o: usize, s: &Scratch) -> bool {
        if !s.aabbs[b].intersects(&self.obstacle_aabbs[o]) {
            return false;
        }
        let body = &self.model.bodies[b];
        let body_shape = shape_of(body, s.check);
        let obstacle = &self.obstacles[o];
        match &obstacle.shape {
            ObstacleShape::Convex(shape) => query::intersection_test(
                &s.poses[b],
                body_shape.as_ref(),
                &obstacle.X_BS,
                shape.as_ref(),
            )
            .is_ok_and(|r| r.intersecting),
            ObstacleShape::Mesh(mesh) => {
                let surface = query::intersection_test(
                    &s.poses[b],
                    body_shape.as_ref(),
                    &obstacle.X_BS,
                    mesh.shape(),
                )
                .is_ok_and(|r| r.intersecting);
                // No surface crossing: outside, or wholly inside a closed mesh (then its
                // centre is inside too).
                surface
                    || (mesh.is_closed()
                        && self.obstacle_aabbs[o].contains(&s.aabbs[b])
                        && mesh
                            .contains(obstacle.X_BS.inverse() * (s.poses[b] * body.local_center))
                            .unwrap_or(false))
            }
        }
    }

    /// The first contact at joint values `q` (obstacles first: in clutter they are the
    /// usual cause), or None when the arm is free. Bodies on the base are not tested
    /// against obstacles: the base cannot move, and it stands on the table.
    pub fn first_hit(&self, q: &[f64], s: &mut Scratch) -> Option<Hit> {
        self.first_hit_with(q, s, Check::Exact)
    }

    /// [`Self::first_hit`] with the bodies as `check` says.
    pub fn first_hit_with(&self, q: &[f64], s: &mut Scratch, check: Check) -> Option<Hit> {
        place(&self.model, q, s, check);
        s.checks += 1;
        let m = self.obstacles.len();
        for (b, body) in self.model.bodies.iter().enumerate() {
            if body.frame == 0 {
                continue;
            }
            for o in 0..m {
                if !self.exempt[b * m + o] && self.touches_obstacle(b, o, s) {
                    return Some(Hit {
                        first: body.name.clone(),
                        second: self.obstacles[o].name.clone(),
                    });
                }
            }
        }
        self.self_pairs
            .iter()
            .find(|&&(i, j)| bodies_touch(&self.model, i, j, s))
            .map(|&(i, j)| Hit {
                first: self.model.bodies[i].name.clone(),
                second: self.model.bodies[j].name.clone(),
            })
    }

    /// Whether the arm at `q` touches anything.
    pub fn collides(&self, q: &[f64], s: &mut Scratch) -> bool {
        self.first_hit(q, s).is_some()
    }

    /// Indices of the bodies of `group` that touch obstacle `o` (or come within
    /// `distance` of it) at `q`: the gripper links in contact with the object at a grasp.
    pub fn bodies_near(&self, q: &[f64], group: BodyGroup, o: usize, distance: f64) -> Vec<usize> {
        let mut s = Scratch::default();
        place(&self.model, q, &mut s, Check::Exact);
        let obstacle = &self.obstacles[o];
        let shape: &dyn parry3d_f64::shape::Shape = match &obstacle.shape {
            ObstacleShape::Convex(c) => c.as_ref(),
            ObstacleShape::Mesh(m) => m.shape(),
        };
        (0..self.model.bodies.len())
            .filter(|&b| self.model.bodies[b].group == group)
            .filter(|&b| {
                self.touches_obstacle(b, o, &s)
                    || query::distance(
                        &s.poses[b],
                        self.model.bodies[b].shape.as_ref(),
                        &obstacle.X_BS,
                        shape,
                    )
                    .is_ok_and(|d| d.distance <= distance)
            })
            .collect()
    }
}

/// Buffers one thread's checks reuse, and a count of checks made.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    joint_frames: Vec<Pose>,
    poses: Vec<Pose>,
    aabbs: Vec<Aabb>,
    /// What the boxes were computed for.
    check: Check,
    /// Full-arm collision checks made with this scratch.
    pub checks: u64,
}

/// A box obstacle (edge lengths `size`) centred at `X_BS`.
pub fn box_obstacle(name: &str, X_BS: Pose, size: Vec3) -> Obstacle {
    Obstacle {
        name: name.into(),
        X_BS,
        shape: ObstacleShape::Convex(SharedShape::cuboid(
            size.x / 2.0,
            size.y / 2.0,
            size.z / 2.0,
        )),
    }
}

/// A cylinder obstacle along z of `X_BS`, centred on it.
pub fn cylinder_obstacle(name: &str, X_BS: Pose, radius: f64, height: f64) -> Obstacle {
    let z_up = Pose::from_rotation(graspkit_spatial::Rotation::from_axis_angle(
        Vec3::X,
        std::f64::consts::FRAC_PI_2,
    ));
    Obstacle {
        name: name.into(),
        X_BS: X_BS * z_up,
        shape: ObstacleShape::Convex(SharedShape::cylinder(height / 2.0, radius)),
    }
}
