//! Closing the hand ("auto-grasp"): drive each actuated joint (with its mimic joints) along
//! its closing velocity until one of the links it moves touches the object or the joint
//! reaches its limit.
//!
//! Couplings are rigid by default: a joint and its mimics stop together when any of their
//! links touches (a rigidly coupled parallel jaw does not keep closing its second finger;
//! the object is not pushed). A mimic joint marked `keeps_closing` (underactuated fingers:
//! the Barrett breakaway, the Velvet and FROG wrap) goes on alone after a link it does not
//! move has stopped the group. Groups whose links only translate (prismatic joints) get the
//! exact time of impact from a linear shape cast; other groups step along the motion and
//! bisect the first contact to 1e-7 of the travel.

use crate::collision::{adjacent, cast_shape, colliding_links, link_collides, links_overlap};
use crate::contacts::GraspContact;
use graspkit_geometry::MeshQuery;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::model::{Gripper, JointKind};
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;

/// The outcome of closing.
#[derive(Clone, Debug, PartialEq)]
pub struct Closing {
    /// Final joint values (one per joint).
    pub q: Vec<f64>,
    /// Links that stopped on the object.
    pub touching: Vec<usize>,
    /// Where they touch, when the closing computed it exactly (translating links): the
    /// first-contact points on the object with its inward normal, in O.
    pub touches: Vec<GraspContact>,
    /// Links already overlapping the object at the pre-shape (closing was not attempted).
    pub blocked_at_start: Vec<usize>,
}

/// Travel to the first contact, and each touching link with its contact point (if known).
type FirstContact = (f64, Vec<(usize, Option<Vec3>)>);

/// Steps used to find the first contact of a non-translating group before bisection.
const STEPS: usize = 64;

/// Closes every actuated joint from `q0` for the gripper at `X_OG` against the object.
pub fn close(gripper: &Gripper, X_OG: &Pose, q0: &[f64], object: &MeshQuery) -> Closing {
    let mut q = q0.to_vec();
    gripper.clamp(&mut q);
    let blocked = colliding_links(gripper, X_OG, &q, object);
    if !blocked.is_empty() {
        return Closing {
            q,
            touching: vec![],
            touches: vec![],
            blocked_at_start: blocked,
        };
    }
    let mut touching = Vec::new();
    let mut touches = Vec::new();
    let mut record = |links: Vec<(usize, Option<Vec3>)>, touching: &mut Vec<usize>| {
        for (l, witness) in links {
            touching.push(l);
            if let Some(point) = witness {
                let normal = -object.closest_point(point).normal;
                touches.push(GraspContact {
                    link: l,
                    point,
                    normal,
                });
            }
        }
    };
    let actuated: Vec<usize> = gripper.actuated_joints().collect();
    for a in actuated {
        let c_a = gripper.joints()[a].closing_velocity;
        if c_a == 0.0 {
            continue;
        }
        // The group: the joint and its mimics, each with its rate.
        let group: Vec<(usize, f64)> = gripper
            .joints()
            .iter()
            .enumerate()
            .filter_map(|(j, joint)| match joint.mimic {
                _ if j == a => Some((j, c_a)),
                Some(m) if m.joint == a => Some((j, m.multiplier * c_a)),
                _ => None,
            })
            .collect();
        let Some(stop) = close_group(gripper, X_OG, &mut q, &group, object) else {
            continue;
        };
        record(stop.on_object, &mut touching);
        // Underactuation: coupled joints flagged `keeps_closing` go on (together) when the
        // links that stopped the group are not ones they move (distal phalanges wrap on after
        // the proximal ones are blocked); each stops when one of its own links is stopped.
        let moves_any = |j: usize, c: f64, links: &[usize]| {
            moving_links(gripper, &[(j, c)])
                .iter()
                .any(|l| links.contains(l))
        };
        let mut continuing: Vec<(usize, f64)> = group
            .iter()
            .copied()
            .filter(|&(j, c)| {
                j != a
                    && c != 0.0
                    && gripper.joints()[j].keeps_closing
                    && !moves_any(j, c, &stop.stopped)
            })
            .collect();
        while !continuing.is_empty() {
            let Some(stop) = close_group(gripper, X_OG, &mut q, &continuing, object) else {
                break;
            };
            record(stop.on_object, &mut touching);
            let before = continuing.len();
            continuing.retain(|&(j, c)| !moves_any(j, c, &stop.stopped));
            if continuing.len() == before {
                break;
            }
        }
    }
    // The palm and other links no joint moves touch where the approach left them: they
    // hold the object as a finger does (the modular-grasping paper's single finger wraps
    // its object against the base plate).
    touching.extend(fixed_links_touching(gripper, X_OG, &q, object));
    touching.sort_unstable();
    touching.dedup();
    Closing {
        q,
        touching,
        touches,
        blocked_at_start: vec![],
    }
}

/// Links fixed to the root within the contact tolerance of the object (0.1 mm, as
/// [`crate::contacts::ContactOptions`]' `touch_tolerance`).
fn fixed_links_touching(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
) -> Vec<usize> {
    let tolerance = crate::contacts::ContactOptions::default().touch_tolerance;
    let fixed: Vec<usize> = (0..gripper.links().len())
        .filter(|&l| gripper.is_fixed_to_root(l) && !gripper.links()[l].collision.is_empty())
        .collect();
    if fixed.is_empty() {
        return fixed;
    }
    let poses = link_poses_in_object(gripper, X_OG, q);
    fixed
        .into_iter()
        .filter(|&l| {
            gripper.links()[l].collision.iter().any(|c| {
                let X_OS = poses[l] * c.X_LS;
                crate::collision::shape_touches(c, &X_OS, object, tolerance)
            })
        })
        .collect()
}

/// Why a group stopped short of its limits.
struct GroupStop {
    /// Links that touch the object, with the contact point where the closing knows it.
    on_object: Vec<(usize, Option<Vec3>)>,
    /// Every link that stopped the group (on the object or against another link).
    stopped: Vec<usize>,
}

/// Moves the joints of `group` (joint, rate) together from `q` until one of their links
/// touches the object or another link of the hand, or a joint reaches its limit; updates
/// `q`. `None` if the group ran to its limits.
fn close_group(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &mut Vec<f64>,
    group: &[(usize, f64)],
    object: &MeshQuery,
) -> Option<GroupStop> {
    let s_max = group
        .iter()
        .filter(|(_, c)| *c != 0.0)
        .map(|&(j, c)| {
            let joint = &gripper.joints()[j];
            let room = if c > 0.0 {
                joint.upper - q[j]
            } else {
                joint.lower - q[j]
            };
            (room / c).max(0.0)
        })
        .fold(f64::INFINITY, f64::min);
    if !(s_max > 0.0 && s_max.is_finite()) {
        return None;
    }
    let moving = moving_links(gripper, group);
    let start = q.clone();
    let at = |s: f64| {
        let mut qs = start.clone();
        for &(j, c) in group {
            qs[j] = start[j] + s * c;
        }
        qs
    };
    let translating = group
        .iter()
        .all(|&(j, _)| gripper.joints()[j].kind == JointKind::Prismatic);
    let hit = if translating {
        translation_time_of_impact(gripper, X_OG, &start, group, &moving, s_max, object).map(
            |(s, links)| {
                let stopped = links.iter().map(|(l, _)| *l).collect();
                (
                    s,
                    GroupStop {
                        on_object: links,
                        stopped,
                    },
                )
            },
        )
    } else {
        stepped_time_of_impact(gripper, X_OG, &moving, s_max, object, &at).map(
            |(s, on_object, stopped)| {
                (
                    s,
                    GroupStop {
                        on_object: on_object.into_iter().map(|l| (l, None)).collect(),
                        stopped,
                    },
                )
            },
        )
    };
    match hit {
        Some((s, stop)) => {
            *q = at(s);
            Some(stop)
        }
        None => {
            *q = at(s_max);
            None
        }
    }
}

/// Links moved by any joint of the group (the group joints' children and their descendants).
fn moving_links(gripper: &Gripper, group: &[(usize, f64)]) -> Vec<usize> {
    (0..gripper.links().len())
        .filter(|&l| {
            let mut cur = l;
            while let Some(j) = gripper.parent_joint(cur) {
                if group.iter().any(|&(g, _)| g == j) {
                    return true;
                }
                cur = gripper.joints()[j].parent;
            }
            false
        })
        .collect()
}

/// Exact first contact for links that translate: each link's velocity per unit travel is
/// the sum over group joints in its chain of `axis_O * rate`. Returns the travel and, per
/// touching link, the contact point on the object (the cast's witness, in O).
fn translation_time_of_impact(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    group: &[(usize, f64)],
    moving: &[usize],
    s_max: f64,
    object: &MeshQuery,
) -> Option<FirstContact> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    let mut best: Option<FirstContact> = None;
    for &l in moving {
        let mut v = Vec3::ZERO;
        let mut cur = l;
        while let Some(j) = gripper.parent_joint(cur) {
            let joint = &gripper.joints()[j];
            if let Some(&(_, c)) = group.iter().find(|&&(g, _)| g == j) {
                let X_OJ = poses[joint.parent] * joint.X_PJ;
                v += X_OJ.rotation * joint.axis * c;
            }
            cur = joint.parent;
        }
        for col in &gripper.links()[l].collision {
            let X_OS = poses[l] * col.X_LS;
            // Later shapes only matter if they touch no later than the best so far.
            let limit = best.as_ref().map_or(s_max, |(b, _)| (b + 1e-9).min(s_max));
            let hit = cast_shape(col, &X_OS, v, limit, object);
            let Some((s, witness)) = hit else { continue };
            // The object does not move, so its witness is already in O.
            let touch = (l, Some(witness));
            match &mut best {
                Some((b, links)) if (s - *b).abs() <= 1e-9 => {
                    if !links.iter().any(|(k, _)| *k == l) {
                        links.push(touch);
                    }
                }
                Some((b, _)) if s > *b => {}
                _ => best = Some((s, vec![touch])),
            }
        }
    }
    best
}

/// First contact by stepping and bisection, for groups that rotate.
fn stepped_time_of_impact(
    gripper: &Gripper,
    X_OG: &Pose,
    moving: &[usize],
    s_max: f64,
    object: &MeshQuery,
    at: &dyn Fn(f64) -> Vec<f64>,
) -> Option<(f64, Vec<usize>, Vec<usize>)> {
    // A moving link is stopped by the object or by another, non-adjacent link of the hand
    // (fingers meeting or crossing).
    // Pairs already overlapping at the start (a finger resting on the palm) are left alone.
    let start = link_poses_in_object(gripper, X_OG, &at(0.0));
    let checked = |l: usize, o: usize| {
        o != l && !adjacent(gripper, l, o) && !links_overlap(gripper, l, &start[l], o, &start[o])
    };
    let blocked_by_hand = |poses: &[Pose], l: usize| {
        (0..gripper.links().len())
            .any(|o| checked(l, o) && links_overlap(gripper, l, &poses[l], o, &poses[o]))
    };
    let hits = |s: f64| -> Vec<usize> {
        let poses = link_poses_in_object(gripper, X_OG, &at(s));
        moving
            .iter()
            .copied()
            .filter(|&l| link_collides(gripper, l, &poses[l], object) || blocked_by_hand(&poses, l))
            .collect()
    };
    let mut free = 0.0;
    for k in 1..=STEPS {
        let s = s_max * k as f64 / STEPS as f64;
        if hits(s).is_empty() {
            free = s;
            continue;
        }
        let mut blocked = s;
        while blocked - free > 1e-7 * s_max {
            let mid = 0.5 * (free + blocked);
            if hits(mid).is_empty() {
                free = mid
            } else {
                blocked = mid
            }
        }
        // Report only the links that met the object; links stopped by the hand itself
        // stop the joints but make no contact with the object.
        let poses = link_poses_in_object(gripper, X_OG, &at(blocked));
        let stopped = hits(blocked);
        let on_object = stopped
            .iter()
            .copied()
            .filter(|&l| link_collides(gripper, l, &poses[l], object))
            .collect();
        return Some((free, on_object, stopped));
    }
    None
}

/// Rounds of re-centring in [`close_centred`].
const CENTRING_ROUNDS: usize = 4;

/// Links moved by joint `j` (its child and everything below it).
fn moved_by(gripper: &Gripper, j: usize) -> Vec<usize> {
    (0..gripper.links().len())
        .filter(|&l| {
            let mut link = l;
            while let Some(pj) = gripper.parent_joint(link) {
                if pj == j {
                    return true;
                }
                link = gripper.joints()[pj].parent;
            }
            false
        })
        .collect()
}

/// Closes a parallel jaw the way a self-centring jaw (or a compliant wrist) does on an
/// object that is not pushed: [`close`], and when only one jaw reaches the object, move
/// the whole gripper along the free jaw's closing direction by half that jaw's remaining
/// gap and close again, up to a few rounds, so both jaws end on the object with the
/// coupling intact. Returns the final `X_OG` with its closing.
/// Grippers other than two-jaw prismatic ones get plain [`close`] at `X_OG`.
pub fn close_centred(
    gripper: &Gripper,
    X_OG: &Pose,
    q0: &[f64],
    object: &MeshQuery,
) -> (Pose, Closing) {
    let jaws: Vec<usize> = (0..gripper.joints().len())
        .filter(|&j| gripper.joints()[j].kind == JointKind::Prismatic)
        .collect();
    let mut pose = *X_OG;
    let mut closing = close(gripper, &pose, q0, object);
    if jaws.len() != 2 || gripper.jaw_opening(q0).is_none() {
        return (pose, closing);
    }
    let links: Vec<Vec<usize>> = jaws.iter().map(|&j| moved_by(gripper, j)).collect();
    for _ in 0..CENTRING_ROUNDS {
        if !closing.blocked_at_start.is_empty() {
            break;
        }
        let touched: Vec<bool> = links
            .iter()
            .map(|ls| ls.iter().any(|l| closing.touching.contains(l)))
            .collect();
        if touched[0] == touched[1] {
            break;
        }
        let free = if touched[0] { 1 } else { 0 };
        let k = jaws[free];
        // The free jaw's closing direction in O, from a small step of the whole closing.
        let q = &closing.q;
        let mut ahead = q.clone();
        for a in gripper.actuated_joints() {
            ahead[a] += 1e-4 * gripper.joints()[a].closing_velocity.signum();
        }
        gripper.apply_mimic(&mut ahead);
        let travel = (ahead[k] - q[k]).abs();
        if travel == 0.0 {
            break;
        }
        let before = link_poses_in_object(gripper, &pose, q);
        let after = link_poses_in_object(gripper, &pose, &ahead);
        let child = gripper.joints()[k].child;
        let v = (after[child].translation - before[child].translation) / travel;
        if v.length() < 0.5 {
            break;
        }
        let v = v.normalize();
        let joint = &gripper.joints()[k];
        let remaining = if ahead[k] < q[k] {
            q[k] - joint.lower
        } else {
            joint.upper - q[k]
        };
        let gap = links[free]
            .iter()
            .flat_map(|&l| gripper.links()[l].collision.iter().map(move |c| (l, c)))
            .filter_map(|(l, c)| cast_shape(c, &(before[l] * c.X_LS), v, remaining, object))
            .map(|(t, _)| t)
            .fold(f64::INFINITY, f64::min);
        if !gap.is_finite() || gap <= 0.0 {
            break;
        }
        let mut moved = pose;
        moved.translation += 0.5 * gap * v;
        let next = close(gripper, &moved, q0, object);
        if !next.blocked_at_start.is_empty() {
            break;
        }
        pose = moved;
        closing = next;
    }
    (pose, closing)
}
