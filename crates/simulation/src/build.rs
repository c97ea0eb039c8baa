//! Building the rapier world of a grasp: integration settings, the object body, the
//! links as bodies with their colliders (belts marked for the contact hook), the joints.

use crate::belts::{Belt, belt_of_collider, belts_of};
use crate::drive::{JointDrive, joint_axis, set_drive};
use crate::object::SimObject;
use crate::world::{HAND, JointHandle, OBJECT, SUPPORT, SimSettings};
use graspkit_gripper::kinematics::link_poses;
use graspkit_gripper::{Gripper, JointKind};
use graspkit_spatial::{Pose, Rotation, Vec3};
use rapier3d_f64::prelude::*;

/// An empty world with graspkit's integration settings.
pub(crate) fn physics_world(gripper: &Gripper, settings: &SimSettings) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.narrow_phase = NarrowPhase::with_query_dispatcher(crate::face_contacts::dispatcher());
    world.gravity = Vec3::ZERO;
    world.integration_parameters.dt = settings.dt;
    world.integration_parameters.num_solver_iterations = settings.solver_iterations.max(1);
    // rapier's simplified model solves one Coulomb cone per manifold plus a twist
    // constraint: with per-point Coulomb friction a box held through its centre of
    // mass turned 38° about the jaw axis during the shake (4 of 30 planned box grasps
    // slipped; none with this model), and the friction-limit check came out at 1.024
    // instead of 1.001 of m (g + a) / (2 μ).
    world.integration_parameters.friction_model = FrictionModel::Simplified;
    world.integration_parameters.length_unit = settings.length_unit;
    let chained = gripper.joints().iter().any(|j| {
        j.kind != JointKind::Fixed
            && gripper
                .joints()
                .iter()
                .any(|p| p.child == j.parent && p.kind != JointKind::Fixed)
    });
    world.integration_parameters.num_internal_pgs_iterations = if chained {
        settings.chain_pgs_iterations.max(settings.pgs_iterations)
    } else {
        settings.pgs_iterations
    };
    world
        .integration_parameters
        .contact_softness
        .natural_frequency = settings.contact_hz;
    world
        .integration_parameters
        .static_contact_softness
        .natural_frequency = 2.0 * settings.contact_hz;
    world
}

/// The object as a dynamic body at the origin of W (its collider touches the hand and the
/// support, if there is one).
pub(crate) fn add_object(
    world: &mut PhysicsWorld,
    object: &SimObject,
    settings: &SimSettings,
) -> (RigidBodyHandle, ColliderHandle) {
    let body = RigidBodyBuilder::dynamic()
        .additional_mass_properties(MassProperties::with_inertia_matrix(
            object.center_of_mass,
            object.mass,
            object.inertia,
        ))
        .can_sleep(false)
        .build();
    let object_body = world.bodies.insert(body);
    let collider = ColliderBuilder::new(object.shape.clone())
        .density(0.0)
        .friction(settings.mu)
        .friction_combine_rule(CoefficientCombineRule::Min)
        .collision_groups(InteractionGroups::new(
            OBJECT,
            HAND | SUPPORT,
            InteractionTestMode::And,
        ))
        .build();
    let object_collider =
        world
            .colliders
            .insert_with_parent(collider, object_body, &mut world.bodies);
    (object_body, object_collider)
}

/// The links as bodies at `X_OE` and joints `q0` (the `rigid` ones, [`rigid_to_root`],
/// kinematic, the others dynamic), their colliders, and the gripper's belts with the colliders carrying each.
pub(crate) fn add_links(
    world: &mut PhysicsWorld,
    gripper: &Gripper,
    X_OE: &Pose,
    q0: &[f64],
    rigid: &[bool],
    settings: &SimSettings,
) -> (Vec<RigidBodyHandle>, Vec<Belt>) {
    let poses = link_poses(gripper, q0);
    let mut links = Vec::with_capacity(gripper.links().len());
    let mut carried = Vec::new();
    for (l, link) in gripper.links().iter().enumerate() {
        let builder = if rigid[l] {
            RigidBodyBuilder::kinematic_position_based()
        } else {
            RigidBodyBuilder::dynamic()
        };
        let mut builder = builder.pose(*X_OE * poses[l]).can_sleep(false);
        if link.collision.is_empty() {
            // A massless dynamic body would not integrate: give it a token 10 g.
            builder = builder.additional_mass(0.01);
        }
        let h = world.bodies.insert(builder.build());
        for c in &link.collision {
            let belt = belt_of_collider(gripper, l, c.X_LS.translation);
            let shape = match belt {
                Some(_) => belt_shape(&c.shape),
                None => c.shape.clone(),
            };
            let collider = ColliderBuilder::new(shape)
                .position(c.X_LS)
                .density(settings.link_density)
                .friction(settings.mu)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .collision_groups(InteractionGroups::new(
                    HAND,
                    OBJECT | SUPPORT,
                    InteractionTestMode::And,
                ))
                .user_data(l as u128)
                .active_hooks(if belt.is_some() {
                    ActiveHooks::MODIFY_SOLVER_CONTACTS
                } else {
                    ActiveHooks::empty()
                })
                .build();
            let ch = world
                .colliders
                .insert_with_parent(collider, h, &mut world.bodies);
            if let Some(b) = belt {
                carried.push((b, ch));
            }
        }
        links.push(h);
    }
    let mut belts = belts_of(gripper, &links);
    for (b, ch) in carried {
        belts[b].colliders.push(ch);
    }
    (links, belts)
}

/// Per link: whether it is a root or held to one by fixed joints only. Such links are
/// kinematic bodies moved with the palm rather than bodies held by fixed joints. Why:
/// FROG's five glued finger bases were a third of the joint constraints, and rapier's
/// joint solver is 70 % of a cable close (perf); a kinematic link is exactly rigid.
pub(crate) fn rigid_to_root(gripper: &Gripper) -> Vec<bool> {
    let n = gripper.links().len();
    let mut parent = vec![None; n];
    for j in gripper.joints() {
        parent[j.child] = Some((j.parent, j.kind));
    }
    let mut rigid = vec![false; n];
    // Parents come before their children in a gripper's link order? Not assumed: walk up.
    for (l, r) in rigid.iter_mut().enumerate() {
        let mut at = l;
        *r = loop {
            match parent[at] {
                None => break true,
                Some((p, JointKind::Fixed)) => at = p,
                Some(_) => break false,
            }
        };
    }
    rigid
}

/// Round of a belt's edges, metres: belts run over pulleys and bend around their edges.
pub(crate) const BELT_EDGE_RADIUS: f64 = 0.002;

/// A belt strip's collision shape: a box keeps its size but gets edges rounded by
/// [`BELT_EDGE_RADIUS`]. Why: against a sharp box edge rapier reports the face's normal,
/// so a sphere pressed into the gap between two belts had no force centring it and came
/// to rest on one belt (15 N on one, 0 on the other), which then drove it alone.
fn belt_shape(shape: &SharedShape) -> SharedShape {
    match shape.as_cuboid() {
        Some(c) => {
            let r = BELT_EDGE_RADIUS.min(c.half_extents.min_element() * 0.5);
            SharedShape::round_cuboid(
                c.half_extents.x - r,
                c.half_extents.y - r,
                c.half_extents.z - r,
                r,
            )
        }
        None => shape.clone(),
    }
}

/// The joints at the URDF frames, with limits and drives; multibody joints where the
/// settings ask for them and the tree allows.
pub(crate) fn add_joints(
    world: &mut PhysicsWorld,
    gripper: &Gripper,
    links: &[RigidBodyHandle],
    q0: &[f64],
    drives: &[JointDrive],
    rigid: &[bool],
    settings: &SimSettings,
) -> Vec<JointHandle> {
    let mut joints = Vec::with_capacity(gripper.joints().len());
    for (j, joint) in gripper.joints().iter().enumerate() {
        if rigid[joint.child] {
            joints.push(JointHandle::Rigid);
            continue;
        }
        let align = Pose::from_rotation(Rotation::from_rotation_arc(
            Vec3::X,
            joint.axis.normalize_or(Vec3::X),
        ));
        let locked = match joint.kind {
            JointKind::Revolute => JointAxesMask::LOCKED_REVOLUTE_AXES,
            JointKind::Prismatic => JointAxesMask::LOCKED_PRISMATIC_AXES,
            JointKind::Fixed => JointAxesMask::LOCKED_FIXED_AXES,
        };
        let mut data = GenericJointBuilder::new(locked)
            .local_frame1(joint.X_PJ * align)
            .local_frame2(align)
            .contacts_enabled(false)
            .softness(SpringCoefficients {
                natural_frequency: settings.joint_hz,
                damping_ratio: 1.0,
            })
            .build();
        if joint.kind != JointKind::Fixed {
            data.set_limits(joint_axis(joint.kind), [joint.lower, joint.upper]);
            set_drive(&mut data, joint.kind, &drives[j], q0[j]);
        }
        let (p, c) = (links[joint.parent], links[joint.child]);
        let h = if settings.multibody {
            world.multibody_joints.insert(p, c, data, true)
        } else {
            None
        };
        joints.push(match h {
            Some(h) => JointHandle::Multibody(h),
            None => JointHandle::Impulse(world.impulse_joints.insert(p, c, data, true)),
        });
    }
    joints
}
