//! The arm as collision bodies: every link's shapes on the chain frame it rides on, the
//! gripper at given joint values on the last joint's frame, and a held object. Metres;
//! each body's pose is `X_FS`, its shape frame S in its chain frame F.

use crate::MotionError;
use graspkit_geometry::{Mesh, MeshError, MeshFormat};
use graspkit_gripper::Gripper;
use graspkit_gripper::kinematics::link_poses;
use graspkit_robot::ur::UrDh;
use graspkit_robot::{LinkFrame, LinkGeometry, SerialChain};
use graspkit_spatial::{Pose, Vec3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::SharedShape;

/// What a body belongs to (the pair rules differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyGroup {
    Arm,
    Gripper,
    /// The grasped object, carried by the hand.
    Held,
}

/// One convex collision shape riding on a chain frame.
#[derive(Clone)]
pub struct Body {
    /// The link's name (`panda_link4`, the gripper's link, or the held object's).
    pub name: String,
    pub group: BodyGroup,
    /// 0: the base B; i + 1: joint i's moving frame.
    pub frame: usize,
    pub X_FS: Pose,
    pub shape: SharedShape,
    /// The shape's box in S (its world box is this one transformed: cheaper than
    /// recomputing it from the vertices at every check).
    pub(crate) local_aabb: Aabb,
    /// Largest distance of the shape's box corners from the origin of F (metres): the
    /// swept-motion bound of [`crate::edge`].
    pub(crate) reach: f64,
    /// The shape's centroid in S: a point inside it (convex), for containment tests.
    pub(crate) local_center: Vec3,
    /// The shape grown by [`PADDING`] all round, and its box: what planning checks (see
    /// [`crate::edge`]).
    pub(crate) padded: SharedShape,
    pub(crate) padded_aabb: Aabb,
}

/// How far planning grows every body (metres): half the planning resolution's step, so a
/// segment checked at that step with grown bodies is free for the true ones (whatever a
/// body sweeps through comes within half a step of a checked pose).
pub const PADDING: f64 = 2.5e-3;

/// `shape` grown by `r` all round (exactly for balls, capsules, boxes, cylinders and convex
/// polyhedra; other shapes by their grown box, which contains them).
pub fn padded_shape(shape: &SharedShape, r: f64) -> SharedShape {
    use parry3d_f64::shape::{RoundShape, TypedShape};
    match shape.as_typed_shape() {
        TypedShape::Ball(b) => SharedShape::ball(b.radius + r),
        TypedShape::Capsule(c) => SharedShape::capsule(c.segment.a, c.segment.b, c.radius + r),
        TypedShape::Cuboid(c) => {
            let h = c.half_extents;
            SharedShape::round_cuboid(h.x, h.y, h.z, r)
        }
        TypedShape::Cylinder(c) => SharedShape::round_cylinder(c.half_height, c.radius, r),
        TypedShape::ConvexPolyhedron(p) => SharedShape::new(RoundShape {
            inner_shape: p.clone(),
            border_radius: r,
        }),
        TypedShape::RoundConvexPolyhedron(p) => SharedShape::new(RoundShape {
            inner_shape: p.inner_shape.clone(),
            border_radius: p.border_radius + r,
        }),
        _ => {
            let corners = shape.compute_local_aabb().vertices();
            SharedShape::round_convex_hull(&corners, r).unwrap_or_else(|| {
                SharedShape::ball(shape.compute_local_bounding_sphere().radius + r)
            })
        }
    }
}

impl Body {
    /// Largest distance of the shape's box corners from its frame's origin (metres).
    pub fn reach_m(&self) -> f64 {
        self.reach
    }

    pub fn new(name: &str, group: BodyGroup, frame: usize, X_FS: Pose, shape: SharedShape) -> Body {
        let local_aabb = shape.compute_local_aabb();
        let reach = local_aabb
            .vertices()
            .iter()
            .map(|&c| (X_FS * c).length())
            .fold(0.0, f64::max);
        let local_center = shape.mass_properties(1.0).local_com;
        let padded = padded_shape(&shape, PADDING);
        let padded_aabb = padded.compute_local_aabb();
        Body {
            local_center,
            padded,
            padded_aabb,
            name: name.to_string(),
            group,
            frame,
            X_FS,
            shape,
            local_aabb,
            reach,
        }
    }
}

/// An arm ready for collision checks: its chain and bodies.
#[derive(Clone)]
pub struct ArmModel {
    pub chain: SerialChain,
    /// The arm's bodies first, then the gripper's and the held object's.
    pub bodies: Vec<Body>,
    /// Arm body pairs in contact by construction, never tested (see
    /// [`crate::world::always_touching`]).
    pub always_touching: Vec<(usize, usize)>,
}

/// The convex hull of `points` as a shape (None: they span no volume). (Tried: reducing
/// the Panda's 100–260-vertex hulls to their extreme points in 64 directions, rounded to
/// stay conservative: 10 % faster planning for 5–13 mm of padding; not kept.)
pub fn hull_shape(points: &[Vec3]) -> Option<SharedShape> {
    SharedShape::convex_hull(points)
}

impl ArmModel {
    /// The bodies of a URDF chain: each link's collision elements on the frame the link
    /// rides on, meshes read by `load` (given the URDF's file name) and replaced by their
    /// convex hulls (the usual arm model: each Panda collision mesh is nearly convex, and
    /// hull-vs-hull tests are what make 100,000 checks a second possible). The tip link's
    /// own geometry is left out: it is where the gripper mounts, and the gripper brings
    /// its own shapes ([`Self::with_gripper`]).
    pub fn from_chain(
        chain: SerialChain,
        load: &dyn Fn(&str) -> Result<Mesh, MeshError>,
    ) -> Result<ArmModel, MotionError> {
        let mut bodies = Vec::new();
        for link in chain.links.iter().filter(|l| l.name != chain.tip_link) {
            let frame = match link.frame {
                LinkFrame::Base => 0,
                LinkFrame::Joint(i) => i + 1,
            };
            for c in &link.collision {
                let X_FS = link.X_FL * c.X_LS;
                let bad = |message: String| MotionError::Geometry {
                    link: link.name.clone(),
                    message,
                };
                let shape = match &c.geometry {
                    LinkGeometry::Box { size } => {
                        SharedShape::cuboid(size.x / 2.0, size.y / 2.0, size.z / 2.0)
                    }
                    LinkGeometry::Cylinder { radius, length } => {
                        // parry's cylinders run along y, URDF's along z.
                        let s = SharedShape::cylinder(length / 2.0, *radius);
                        bodies.push(Body::new(
                            &link.name,
                            BodyGroup::Arm,
                            frame,
                            X_FS * z_up(),
                            s,
                        ));
                        continue;
                    }
                    LinkGeometry::Sphere { radius } => SharedShape::ball(*radius),
                    LinkGeometry::Capsule { radius, length } => {
                        SharedShape::capsule_z(length / 2.0, *radius)
                    }
                    LinkGeometry::Mesh { filename, scale } => {
                        let mesh = load(filename).map_err(|e| bad(format!("{filename}: {e}")))?;
                        let points: Vec<Vec3> =
                            mesh.vertices().iter().map(|v| *v * *scale).collect();
                        hull_shape(&points)
                            .ok_or_else(|| bad(format!("{filename}: the mesh spans no volume")))?
                    }
                };
                bodies.push(Body::new(&link.name, BodyGroup::Arm, frame, X_FS, shape));
            }
        }
        Ok(ArmModel::of_arm(chain, bodies))
    }

    /// The Franka Panda from its URDF collision meshes (built in; Apache-2.0, see
    /// `graspkit-robot`'s assets), `panda_link0` to `panda_hand`.
    pub fn panda() -> ArmModel {
        let load = |name: &str| {
            let bytes = graspkit_robot::panda_collision_mesh(name)
                .ok_or_else(|| MeshError::invalid(name, "not a built-in Panda mesh"))?;
            graspkit_geometry::parse_mesh(bytes, MeshFormat::Obj, name)
        };
        // The embedded URDF and meshes are checked by this crate's tests.
        ArmModel::from_chain(graspkit_robot::panda(), &load).expect("the built-in Panda is valid")
    }

    /// A UR arm as capsules along its DH links. Universal Robots publish no collision
    /// meshes with the DH table, so each link is one capsule from joint i's frame to joint
    /// i + 1's (the DH offset `(a_i, 0, d_i)`), with radii read off the datasheet drawings
    /// (the housings' diameters: UR5 base/shoulder/elbow 0.075/0.065/0.055 m … wrists
    /// 0.045 m; UR10 about 1.25 times larger). An approximation: the real elbow's lateral
    /// offset is folded into the DH frames, so clearances near it are within ~3 cm.
    pub fn ur(dh: &UrDh) -> ArmModel {
        let chain = dh.chain();
        let big = dh.a2.abs() > 0.5;
        let scale = if big { 1.25 } else { 1.0 };
        let radii = [0.075, 0.065, 0.055, 0.045, 0.045, 0.045].map(|r| r * scale);
        let mut bodies = Vec::new();
        let offsets: Vec<Vec3> = chain
            .joints
            .iter()
            .skip(1)
            .map(|j| j.X_PJ.translation)
            .chain(std::iter::once(chain.X_LT.translation))
            .collect();
        for (i, (d, r)) in offsets.iter().zip(radii).enumerate() {
            let shape = SharedShape::capsule(Vec3::ZERO, *d, r);
            bodies.push(Body::new(
                &format!("{}_link{}", dh.name, i + 1),
                BodyGroup::Arm,
                i + 1,
                Pose::IDENTITY,
                shape,
            ));
        }
        ArmModel::of_arm(chain, bodies)
    }

    /// The arm's bodies, with the pairs in contact by construction found.
    fn of_arm(chain: SerialChain, bodies: Vec<Body>) -> ArmModel {
        let mut model = ArmModel {
            chain,
            bodies,
            always_touching: Vec::new(),
        };
        model.always_touching = crate::world::always_touching(&model);
        model
    }

    /// The frame bodies on the last joint use (the gripper's and the held object's).
    pub fn tip_frame(&self) -> usize {
        self.chain.dof()
    }

    /// Removes every gripper body and mounts `gripper` at `X_TE` (its mount E in the arm's
    /// tip frame T) with joint values `q` (one per [`Gripper::joints`], fixed ones too).
    pub fn with_gripper(
        mut self,
        gripper: &Gripper,
        X_TE: &Pose,
        q: &[f64],
    ) -> Result<ArmModel, MotionError> {
        self.set_gripper(gripper, X_TE, q)?;
        Ok(self)
    }

    /// [`Self::with_gripper`] in place (a new posture for the same hand).
    pub fn set_gripper(
        &mut self,
        gripper: &Gripper,
        X_TE: &Pose,
        q: &[f64],
    ) -> Result<(), MotionError> {
        if q.len() != gripper.joints().len() || q.iter().any(|v| !v.is_finite()) {
            return Err(MotionError::Posture {
                gripper: gripper.name().to_string(),
                want: gripper.joints().len(),
                got: q.len(),
            });
        }
        self.bodies.retain(|b| b.group != BodyGroup::Gripper);
        let X_FE = self.chain.X_LT * *X_TE;
        let frame = self.tip_frame();
        for (link, X_EL) in gripper.links().iter().zip(link_poses(gripper, q)) {
            for c in &link.collision {
                self.bodies.push(Body::new(
                    &link.name,
                    BodyGroup::Gripper,
                    frame,
                    X_FE * X_EL * c.X_LS,
                    c.shape.clone(),
                ));
            }
        }
        Ok(())
    }

    /// Attaches a held object: `shape` at `X_TS` in the tip frame T.
    pub fn attach(&mut self, name: &str, shape: SharedShape, X_TS: &Pose) {
        let X_FS = self.chain.X_LT * *X_TS;
        let frame = self.tip_frame();
        self.bodies
            .push(Body::new(name, BodyGroup::Held, frame, X_FS, shape));
    }

    /// Drops the held object.
    pub fn detach(&mut self) {
        self.bodies.retain(|b| b.group != BodyGroup::Held);
    }
}

/// Turns parry's y-axis cylinder to run along z.
fn z_up() -> Pose {
    Pose::from_rotation(graspkit_spatial::Rotation::from_axis_angle(
        Vec3::X,
        std::f64::consts::FRAC_PI_2,
    ))
}
