//! Contacts between a posed gripper and the object, in the object frame.
//!
//! For each touching link: the exact closest contact of each of its shapes with the object
//! (parry3d `contact`; the normal is the object's inward surface normal there), then the
//! link's virtual contacts that lie on the surface (within `face_tolerance`) and face it.
//! A candidate within `cluster_radius` of an accepted contact of the same link is dropped
//! (two links touching one spot are two contacts), so a flat pad on a face gives a spread
//! of contacts (resisting torsion) while a pad touching a curved surface, or a finely
//! triangulated scan, gives one contact per touch instead of a cloud of near-duplicates.

use crate::kinematics::link_poses_in_object;
use crate::model::Gripper;
use graspkit_geometry::MeshQuery;
use graspkit_spatial::Vec3;
use parry3d_f64::math::Pose;
use parry3d_f64::query;

/// A contact on the object: point `p_OC` (metres) and unit normal into the object, in O.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspContact {
    pub link: usize,
    pub point: Vec3,
    pub normal: Vec3,
}

/// Tolerances of contact extraction, metres.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactOptions {
    /// A shape closer than this to the object touches it.
    pub touch_tolerance: f64,
    /// A virtual contact closer than this to the surface is in contact.
    pub face_tolerance: f64,
    /// Contacts closer than this to an accepted one are merged into it.
    pub cluster_radius: f64,
}

impl Default for ContactOptions {
    fn default() -> Self {
        ContactOptions {
            touch_tolerance: 1e-4,
            face_tolerance: 1e-4,
            cluster_radius: 3e-3,
        }
    }
}

/// Contacts of `links` (normally the links that stopped on the object) with the object.
/// `known` are exact touch points already found (by [`crate::close::close`]); links without
/// one get theirs from parry's shape–mesh contact query.
pub fn extract_contacts(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    links: &[usize],
    known: &[GraspContact],
    object: &MeshQuery,
    options: &ContactOptions,
) -> Vec<GraspContact> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    let mut accepted: Vec<GraspContact> = known.to_vec();
    for &l in links
        .iter()
        .filter(|&&l| !known.iter().any(|k| k.link == l))
    {
        for col in &gripper.links[l].collision {
            let X_OS = poses[l] * col.X_LS;
            if let Ok(Some(c)) = query::contact(
                &X_OS,
                col.shape.as_ref(),
                &Pose::IDENTITY,
                object.shape(),
                options.touch_tolerance,
            ) {
                let far = accepted
                    .iter()
                    .all(|a| a.link != l || a.point.distance(c.point2) > options.cluster_radius);
                if c.dist <= options.touch_tolerance && far {
                    accepted.push(GraspContact {
                        link: l,
                        point: c.point2,
                        normal: Vec3::ZERO, // set below
                    });
                }
            }
        }
    }
    // Exact contacts: the object's inward normal where it touches with a face; where it
    // touches with an edge or vertex that lies inside a face of the link (a box edge against
    // a pad) the link's face normal is the pushing direction; edge against edge falls back
    // to the nearest triangle's normal. (parry's contact normal is not used: it flipped for
    // touches exactly at a mesh vertex.)
    for c in &mut accepted {
        let (cp, on_face) = object.closest_point_on_face(c.point);
        c.normal = if on_face {
            -cp.normal
        } else {
            link_face_normal(gripper, c.link, &poses[c.link], c.point).unwrap_or(-cp.normal)
        };
    }
    let mut candidates = Vec::new();
    for set in &gripper.contact_sets {
        for vc in set.contacts.iter().filter(|vc| links.contains(&vc.link)) {
            let X_OL = poses[vc.link];
            let p = X_OL * vc.p_L;
            let n = X_OL.rotation * vc.n_L;
            let Some(cp) = object.closest_point_within(p, options.face_tolerance) else {
                continue;
            };
            // The pad must face the surface: its outward normal against the outward surface normal.
            if n.dot(-cp.normal) > 0.5 {
                candidates.push(GraspContact {
                    link: vc.link,
                    point: cp.point,
                    normal: -cp.normal,
                });
            }
        }
    }
    for c in candidates {
        if accepted
            .iter()
            .all(|a| a.link != c.link || a.point.distance(c.point) > options.cluster_radius)
        {
            accepted.push(c);
        }
    }
    accepted
}

/// Outward normal (in O) of the box face of link `l` that `p_O` lies inside (not on one of
/// its edges or corners), if any.
fn link_face_normal(gripper: &Gripper, l: usize, X_OL: &Pose, p_O: Vec3) -> Option<Vec3> {
    const ON: f64 = 1e-6;
    for col in &gripper.links[l].collision {
        let Some(cuboid) = col.shape.as_cuboid() else {
            continue;
        };
        let X_OS = *X_OL * col.X_LS;
        let p = X_OS.inverse_transform_point(p_O);
        let h = cuboid.half_extents;
        for axis in 0..3 {
            let on_plane = (p[axis].abs() - h[axis]).abs() <= ON;
            let inside = (0..3)
                .filter(|&j| j != axis)
                .all(|j| p[j].abs() < h[j] - ON);
            if on_plane && inside {
                let mut n = Vec3::ZERO;
                n[axis] = p[axis].signum();
                return Some(X_OS.rotation * n);
            }
        }
    }
    None
}
