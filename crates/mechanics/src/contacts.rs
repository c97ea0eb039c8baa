//! Contacts between a posed gripper and the object, in the object frame.
//!
//! For each touching link: the exact closest contact of each of its shapes with the object
//! (parry3d `contact`; the normal is the object's inward surface normal there), then the
//! link's virtual contacts that lie on the surface (within `face_tolerance`) and face it.
//! A candidate within `cluster_radius` of an accepted contact of the same link is dropped
//! (two links touching one spot are two contacts), so a flat pad on a face gives a spread
//! of contacts (resisting torsion) while a pad touching a curved surface, or a finely
//! triangulated scan, gives one contact per touch instead of a cloud of near-duplicates.
//! Box links also contribute the ends of their line and area contacts (box corners on an
//! object face, object edges on a box face). Finally, of the contacts of one link sharing
//! one normal (an area contact; within 3°) only the corners of their convex hull are kept:
//! with equal normals the wrench of a point inside is a convex combination of the
//! corners' wrenches, so dropping it leaves the grasp wrench space, and every quality
//! computed from it, unchanged.

use graspkit_geometry::{MeshQuery, OrientedBox};
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::model::Gripper;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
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
    let mut accepted = touch_points(gripper, &poses, links, known, object, options);
    let mut candidates = box_extents(gripper, &poses, links, &accepted, object, options);
    candidates.extend(virtual_contacts(gripper, &poses, links, object, options));
    for (mut c, settle_normal) in candidates {
        if accepted
            .iter()
            .all(|a| a.link != c.link || a.point.distance(c.point) > options.cluster_radius)
        {
            if settle_normal && let Some(n) = smooth_inward_normal(object, c.point) {
                c.normal = n;
            }
            accepted.push(c);
        }
    }
    hull_of_area_contacts(accepted)
}

/// The exact touch points: `known`, and for the other `links` the points where parry's
/// shape–mesh contact query finds them touching, one per cluster; each with its pushing
/// normal.
fn touch_points(
    gripper: &Gripper,
    poses: &[Pose],
    links: &[usize],
    known: &[GraspContact],
    object: &MeshQuery,
    options: &ContactOptions,
) -> Vec<GraspContact> {
    let mut accepted: Vec<GraspContact> = known.to_vec();
    for &l in links
        .iter()
        .filter(|&&l| !known.iter().any(|k| k.link == l))
    {
        for col in &gripper.links()[l].collision {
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
        } else if let Some(n) = smooth_inward_normal(object, c.point) {
            n
        } else {
            link_face_normal(gripper, c.link, &poses[c.link], c.point)
                .or_else(|| edge_normal(gripper, c.link, &poses[c.link], c.point, object))
                .unwrap_or(-cp.normal)
        };
    }
    accepted
}

/// Candidate contacts at the extent of line and area contacts of touching boxes (true:
/// the normal is settled after clustering).
fn box_extents(
    gripper: &Gripper,
    poses: &[Pose],
    links: &[usize],
    accepted: &[GraspContact],
    object: &MeshQuery,
    options: &ContactOptions,
) -> Vec<(GraspContact, bool)> {
    // The extent of line and area contacts of touching boxes, which a single touch point
    // leaves out and which decide whether the grasp resists twisting: box corners resting
    // on an object face (a tilted pad's edge on a face), and object edges lying on a box
    // face, clipped to it (an object's edge or a cylinder's side along a pad).
    let mut candidates = Vec::new();
    for &l in links {
        for col in &gripper.links()[l].collision {
            let Some(cuboid) = col.shape.as_cuboid() else {
                continue;
            };
            let X_OS = poses[l] * col.X_LS;
            let h = cuboid.half_extents;
            // Only the box faces that carry one of the link's touches (not a finger's body
            // behind its pad): the face search walks the mesh near the face.
            let mut faces: Vec<(usize, f64)> = Vec::new();
            for a in accepted.iter().filter(|a| a.link == l) {
                let p = X_OS.inverse_transform_point(a.point);
                if (p.abs() - h).max(Vec3::ZERO).length() > options.touch_tolerance + 1e-6 {
                    continue;
                }
                // The face it lies on: the axis where it is nearest the box's boundary.
                let axis = (0..3)
                    .min_by(|&i, &j| (h[i] - p[i].abs()).total_cmp(&(h[j] - p[j].abs())))
                    .unwrap_or(0);
                let face = (axis, p[axis].signum());
                if !faces.contains(&face) {
                    faces.push(face);
                }
            }
            let pad = OrientedBox {
                X_OB: X_OS,
                half: h,
            };
            let mut face_contacts = Vec::new();
            for &(axis, sign) in &faces {
                let (points, n) =
                    object.box_face_contacts(&pad, axis, sign, options.touch_tolerance);
                face_contacts.extend(points.into_iter().map(|p| (p, n)));
            }
            for (point, pad_normal) in face_contacts {
                // The normal is settled once the point survives clustering (below): on a
                // smooth surface it is the surface's, at an object edge the pad's.
                candidates.push((
                    GraspContact {
                        link: l,
                        point,
                        normal: pad_normal,
                    },
                    true,
                ));
            }
            for k in 0..8 {
                let corner = Vec3::new(
                    if k & 1 == 0 { -h.x } else { h.x },
                    if k & 2 == 0 { -h.y } else { h.y },
                    if k & 4 == 0 { -h.z } else { h.z },
                );
                let p = X_OS * corner;
                if object
                    .closest_point_within(p, options.touch_tolerance)
                    .is_none()
                {
                    continue;
                }
                let (cp, on_face) = object.closest_point_on_face(p);
                if on_face {
                    candidates.push((
                        GraspContact {
                            link: l,
                            point: cp.point,
                            normal: -cp.normal,
                        },
                        false,
                    ));
                }
            }
        }
    }
    candidates
}

/// Candidate contacts at the virtual contacts of `links` that lie on the surface with the
/// pad facing it.
fn virtual_contacts(
    gripper: &Gripper,
    poses: &[Pose],
    links: &[usize],
    object: &MeshQuery,
    options: &ContactOptions,
) -> Vec<(GraspContact, bool)> {
    let mut candidates = Vec::new();
    for set in gripper.contact_sets() {
        for vc in set.contacts.iter().filter(|vc| links.contains(&vc.link)) {
            let X_OL = poses[vc.link];
            let p = X_OL * vc.p_L;
            let n = X_OL.rotation * vc.n_L;
            let Some(cp) = object.closest_point_within(p, options.face_tolerance) else {
                continue;
            };
            // The pad must face the surface: its outward normal against the outward surface normal.
            if n.dot(-cp.normal) > 0.5 {
                candidates.push((
                    GraspContact {
                        link: vc.link,
                        point: cp.point,
                        normal: -cp.normal,
                    },
                    false,
                ));
            }
        }
    }
    candidates
}

/// Contacts of one link with normals within this angle (radians, 3°) count as one area or
/// line contact. Exact for flat faces (equal normals); on a tessellated curve (a pad along
/// a cylinder) the facets around one line differ by a fraction of a degree, and the
/// contacts dropped inside the group's hull carry normals within this angle of the kept
/// ones, a small fraction of the friction cone's half-angle (27° at μ = 0.5).
const SAME_NORMAL: f64 = 3.0 * std::f64::consts::PI / 180.0;

/// Keeps, of each group of contacts with the same link and normal (within
/// [`SAME_NORMAL`]), the corners of their
/// convex hull in the plane normal to that normal (collinear points: the two ends). Order:
/// groups by first appearance, corners counter-clockwise from the lowest.
fn hull_of_area_contacts(contacts: Vec<GraspContact>) -> Vec<GraspContact> {
    let mut groups: Vec<Vec<GraspContact>> = Vec::new();
    for c in contacts {
        match groups
            .iter_mut()
            .find(|g| g[0].link == c.link && g[0].normal.dot(c.normal) >= SAME_NORMAL.cos())
        {
            Some(g) => g.push(c),
            None => groups.push(vec![c]),
        }
    }
    let mut out = Vec::new();
    for g in groups {
        if g.len() <= 3 {
            out.extend(g);
            continue;
        }
        let (u, v) = g[0].normal.any_orthonormal_pair();
        let mut pts: Vec<(f64, f64, usize)> = g
            .iter()
            .enumerate()
            .map(|(i, c)| (c.point.dot(u), c.point.dot(v), i))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        // Andrew's monotone chain; points closer than 1e-9 m to a hull edge are dropped.
        let cross = |o: (f64, f64, usize), a: (f64, f64, usize), b: (f64, f64, usize)| {
            (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
        };
        let mut hull: Vec<(f64, f64, usize)> = Vec::new();
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &(f64, f64, usize)>> = if pass == 0 {
                Box::new(pts.iter())
            } else {
                Box::new(pts.iter().rev())
            };
            for &p in iter {
                while hull.len() >= start + 2 && {
                    let (o, a) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                    let len = ((a.0 - o.0).powi(2) + (a.1 - o.1).powi(2)).sqrt();
                    cross(o, a, p) <= 1e-9 * len.max(1e-12)
                } {
                    hull.pop();
                }
                hull.push(p);
            }
            hull.pop();
        }
        if hull.is_empty() {
            hull.push(pts[0]);
        }
        out.extend(hull.into_iter().map(|(_, _, i)| g[i]));
    }
    out
}

/// Faces meeting at a point within this angle of each other make a smooth surface there
/// (a tessellated curve), not an edge.
const SMOOTH_ANGLE_DEG: f64 = 15.0;

/// Where the object's surface is smooth at `p_O` (its faces there within
/// [`SMOOTH_ANGLE_DEG`] of each other, as on a tessellated sphere), their mean normal,
/// pointing into the object; None at a real edge or corner.
fn smooth_inward_normal(object: &MeshQuery, p_O: Vec3) -> Option<Vec3> {
    let normals = object.face_normals_at(p_O, 1e-6);
    let first = *normals.first()?;
    let cos = SMOOTH_ANGLE_DEG.to_radians().cos();
    if normals
        .iter()
        .all(|a| normals.iter().all(|b| a.dot(*b) >= cos))
    {
        let mean: Vec3 = normals.iter().copied().sum();
        Some(-mean.try_normalize().unwrap_or(first))
    } else {
        None
    }
}

/// Edge against edge (an object edge leaving a pad across the pad's border): of the box
/// faces of link `l` through `p_O` and the object faces through it, the most nearly opposed
/// pair is the one in contact, and its link face pushes. None if no box face passes through.
fn edge_normal(
    gripper: &Gripper,
    l: usize,
    X_OL: &Pose,
    p_O: Vec3,
    object: &MeshQuery,
) -> Option<Vec3> {
    const ON: f64 = 1e-6;
    let object_normals = object.face_normals_at(p_O, ON);
    let mut best: Option<(f64, Vec3)> = None;
    for col in &gripper.links()[l].collision {
        let Some(cuboid) = col.shape.as_cuboid() else {
            continue;
        };
        let X_OS = *X_OL * col.X_LS;
        let p = X_OS.inverse_transform_point(p_O);
        let h = cuboid.half_extents;
        for axis in 0..3 {
            let on_plane = (p[axis].abs() - h[axis]).abs() <= ON;
            let within = (0..3).all(|j| p[j].abs() <= h[j] + ON);
            if !(on_plane && within) {
                continue;
            }
            let mut n = Vec3::ZERO;
            n[axis] = p[axis].signum();
            let n_O = X_OS.rotation * n;
            for m in &object_normals {
                let opposed = -n_O.dot(*m);
                if best.is_none_or(|(b, _)| opposed > b) {
                    best = Some((opposed, n_O));
                }
            }
        }
    }
    best.map(|(_, n)| n)
}

/// Outward normal (in O) of the box face of link `l` that `p_O` lies inside (not on one of
/// its edges or corners), if any.
fn link_face_normal(gripper: &Gripper, l: usize, X_OL: &Pose, p_O: Vec3) -> Option<Vec3> {
    const ON: f64 = 1e-6;
    for col in &gripper.links()[l].collision {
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

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_quality::Contact;
    use proptest::prelude::*;

    fn wrenches(cs: &[GraspContact]) -> Vec<graspkit_quality::Wrench> {
        let q: Vec<Contact> = cs
            .iter()
            .map(|c| Contact::new(c.point, c.normal, 0.5))
            .collect();
        graspkit_quality::primitive_wrenches(&q, Vec3::ZERO, 1.0 / 0.05, 8)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(40))]
        #[test]
        fn the_hull_of_an_area_contact_keeps_the_wrench_space(
            left in prop::collection::vec((-0.01..0.01f64, -0.02..0.02f64), 4..14),
            right in prop::collection::vec((-0.01..0.01f64, -0.02..0.02f64), 1..6),
            dirs in prop::collection::vec(prop::array::uniform6(-1.0..1.0f64), 200),
        ) {
            // Two pads on the faces y = ±0.025 of a box, pushing inward.
            let mut cs: Vec<GraspContact> = left
                .iter()
                .map(|&(x, z)| GraspContact { link: 1, point: Vec3::new(x, -0.025, z), normal: Vec3::Y })
                .collect();
            cs.extend(right.iter().map(|&(x, z)| GraspContact {
                link: 2,
                point: Vec3::new(x, 0.025, z),
                normal: Vec3::NEG_Y,
            }));
            let reduced = hull_of_area_contacts(cs.clone());
            prop_assert!(reduced.len() <= cs.len());
            prop_assert!(reduced.iter().all(|r| cs.contains(r)));
            // Equal convex hulls have equal support functions in every direction.
            let (full, kept) = (wrenches(&cs), wrenches(&reduced));
            for d in &dirs {
                let support = |ws: &[graspkit_quality::Wrench]| {
                    ws.iter()
                        .map(|w| (0..6).map(|k| w[k] * d[k]).sum::<f64>())
                        .fold(f64::NEG_INFINITY, f64::max)
                };
                let (a, b) = (support(&full), support(&kept));
                prop_assert!((a - b).abs() <= 1e-12, "support {a} vs {b}");
            }
            let e = |ws: &[graspkit_quality::Wrench]| graspkit_quality::epsilon_l1(ws);
            prop_assert!((e(&full) - e(&kept)).abs() <= 1e-9);
        }
    }

    #[test]
    fn a_grid_on_a_pad_reduces_to_its_corners() {
        let mut cs = Vec::new();
        for i in 0..5 {
            for j in 0..4 {
                cs.push(GraspContact {
                    link: 3,
                    point: Vec3::new(0.005 * i as f64, 0.01, 0.004 * j as f64),
                    normal: Vec3::NEG_Y,
                });
            }
        }
        let reduced = hull_of_area_contacts(cs);
        assert_eq!(reduced.len(), 4, "{reduced:?}");
        for c in &reduced {
            assert!(c.point.x == 0.0 || (c.point.x - 0.02).abs() < 1e-15);
            assert!(c.point.z == 0.0 || (c.point.z - 0.012).abs() < 1e-15);
        }
    }
}
