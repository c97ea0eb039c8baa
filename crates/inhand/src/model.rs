//! The fast quasi-static model of the primitives the planner steps with (thesis §3.1.4:
//! `SimulatePrimitive`): the object is a rigid convex body (its hull) between two parallel
//! belt planes that stay on its surface.
//!
//! The state is the grasp `X_GO`, the object's pose in the hand's frame G, with the
//! object centred between the jaws (the midpoint of its extreme points along ±y at
//! y = 0). A step moves the object by the primitive about the midpoint C of the two
//! contacts (translation along z; pitch about the x axis through C; roll about the y axis
//! through C), re-centres it, and checks that the grasp is still valid: both contacts on
//! the belts (within their x and z extent), the width within the jaws' opening, and the
//! object clear of the palm, and each contact's belt normal within an angle of the object's
//! surface normal there (`IsGraspValid`'s normal alignment, thesis §3.2.2): a flat face
//! cannot be turned over its edge onto the next face, which is what splits an object's
//! grasps into modes (§3.2.3, [`crate::modes`]).

use crate::primitive::Primitive;
use graspkit_geometry::patches::smooth_groups;
use graspkit_gripper::Gripper;
use graspkit_gripper::kinematics::link_poses;
use graspkit_spatial::{Pose, Rotation, Vec3};

/// Where the belts and the palm are, in G.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandBox {
    /// The belts' extent in x and z of G (the union of their rectangles), metres.
    pub x: (f64, f64),
    pub z: (f64, f64),
    /// Widest grasp, metres (the open belts' separation).
    pub max_width: f64,
    /// The palm's face: the object must stay above this z of G, metres.
    pub palm_z: f64,
}

impl HandBox {
    /// From the gripper's active surfaces at its open posture and its root link's
    /// collision; None for a gripper without belts.
    pub fn of(gripper: &Gripper) -> Option<HandBox> {
        let q = gripper.open_posture();
        let X_EL = link_poses(gripper, &q);
        let X_GE = gripper.X_EG().inverse();
        let mut x = (f64::INFINITY, f64::NEG_INFINITY);
        let mut z = x;
        let mut y = x;
        for a in gripper.active_surfaces() {
            let X_GL = X_GE * X_EL[a.link];
            let n = a.n_L.normalize_or(Vec3::Y);
            let d = a.drive_L.normalize_or(Vec3::Z);
            let w = n.cross(d);
            for (s, t) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
                let p = X_GL * (a.p_L + d * (s * a.length / 2.0) + w * (t * a.width / 2.0));
                x = (x.0.min(p.x), x.1.max(p.x));
                z = (z.0.min(p.z), z.1.max(p.z));
            }
            let c = X_GL * a.p_L;
            y = (y.0.min(c.y), y.1.max(c.y));
        }
        if !(x.0 < x.1 && y.0 < y.1) {
            return None;
        }
        let mut palm_z = f64::NEG_INFINITY;
        for c in &gripper.links()[0].collision {
            let aabb = c.shape.compute_aabb(&(X_GE * X_EL[0] * c.X_LS));
            palm_z = palm_z.max(aabb.maxs.z);
        }
        Some(HandBox {
            x,
            z,
            max_width: y.1 - y.0,
            palm_z,
        })
    }
}

/// How close to the extreme along ±y a hull vertex must be to count in the contact,
/// metres.
pub const CONTACT_BAND: f64 = 5e-4;

/// An object between the belts: its hull in O.
#[derive(Clone, Debug)]
pub struct HeldObject {
    pub hull_O: Vec<Vec3>,
    /// The hull faces around each vertex of `hull_O`.
    faces_at: Vec<Vec<u32>>,
    /// Each hull face's outward unit normal in O, and its smooth patch.
    normals_O: Vec<Vec3>,
    patch_of_face: Vec<usize>,
    patches: usize,
    pub hand: HandBox,
    /// Cosine of the largest angle between a contact's belt normal and the nearest
    /// normal of a hull face at the contact.
    cos_aligned: f64,
}

/// One pass over the hull at a grasp.
struct Scan {
    contacts: Option<Contacts>,
    /// The lowest z (toward the palm), metres in G.
    z_min: f64,
    /// Per side (−y, +y): the cosine between the belt's normal and the nearest normal of a
    /// hull face at the contact, and that face.
    aligned: [(f64, u32); 2],
}

/// The two contacts of a grasp: the extreme points along −y and +y, in G.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contacts {
    pub low: Vec3,
    pub high: Vec3,
}

impl Contacts {
    pub fn midpoint(&self) -> Vec3 {
        (self.low + self.high) * 0.5
    }

    pub fn width(&self) -> f64 {
        self.high.y - self.low.y
    }
}

impl HeldObject {
    /// The hull with its `faces` (outward unit normal in O, its vertices' indices into
    /// `hull_O` in order around it); a contact is valid while some face at it has a
    /// normal within `max_misalignment` (α) radians of the belt's. The faces are grouped
    /// into smooth patches joined across edges that bend by at most 2α: such an edge can
    /// be rolled over with the belt within α of a face on either side, a sharper one
    /// cannot, so a grasp never changes patch under a finger ([`crate::modes`]).
    pub fn new<'a>(
        hull_O: Vec<Vec3>,
        faces: impl IntoIterator<Item = (Vec3, &'a [u32])>,
        hand: HandBox,
        max_misalignment: f64,
    ) -> HeldObject {
        let mut faces_at = vec![Vec::new(); hull_O.len()];
        let (normals_O, polygons): (Vec<Vec3>, Vec<&[u32]>) = faces.into_iter().unzip();
        for (f, vertices) in polygons.iter().enumerate() {
            for &v in *vertices {
                if let Some(list) = faces_at.get_mut(v as usize) {
                    list.push(f as u32);
                }
            }
        }
        let (patch_of_face, patches) = smooth_groups(&normals_O, polygons, 2.0 * max_misalignment);
        HeldObject {
            hull_O,
            faces_at,
            normals_O,
            patch_of_face,
            patches,
            hand,
            cos_aligned: max_misalignment.cos(),
        }
    }

    /// How many smooth patches the hull has (see [`HeldObject::new`]).
    pub fn patch_count(&self) -> usize {
        self.patches
    }

    /// The hull patches under the −y and the +y finger at grasp `X_GO` (the patch of the
    /// face best aligned with each belt), or None when a side does not reach the belts.
    pub fn patches_at(&self, X_GO: &Pose) -> Option<[usize; 2]> {
        Some(self.contact_faces(X_GO)?.map(|f| f.0))
    }

    /// Per finger (−y, +y) at grasp `X_GO`: the patch of the hull face best aligned with
    /// the belt, and that face's outward normal in O; None when a side does not reach the
    /// belts.
    pub fn contact_faces(&self, X_GO: &Pose) -> Option<[(usize, Vec3); 2]> {
        let s = self.scan(X_GO);
        s.contacts?;
        Some(
            s.aligned
                .map(|(_, f)| (self.patch_of_face[f as usize], self.normals_O[f as usize])),
        )
    }

    /// The contacts at grasp `X_GO`: on each side, the hull's extreme face, edge or
    /// vertex along ±y (the vertices within [`CONTACT_BAND`] of the extreme), clipped to
    /// the belts' extent in x and z; its centre (area centroid of the clipped patch).
    /// None on a side whose extreme does not reach the belts.
    pub fn contacts(&self, X_GO: &Pose) -> Option<Contacts> {
        self.scan(X_GO).contacts
    }

    /// The contacts at grasp `X_GO` in O (`p_OC` of the low and the high contact), or
    /// None when a side does not reach the belts.
    pub fn contacts_O(&self, X_GO: &Pose) -> Option<[Vec3; 2]> {
        let c = self.contacts(X_GO)?;
        let X_OG = X_GO.inverse();
        Some([X_OG * c.low, X_OG * c.high])
    }

    /// One pass over the hull at `X_GO`.
    fn scan(&self, X_GO: &Pose) -> Scan {
        // The hot loop of planning: rows of the rotation matrix rather than the
        // quaternion, and the y and z of every vertex first, x only for the contacts.
        let R = graspkit_spatial::Mat3::from_quat(X_GO.rotation).transpose();
        let t = X_GO.translation;
        let y_of = |v: Vec3| R.y_axis.dot(v) + t.y;
        let (mut lo, mut hi, mut z_min) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
        for &v in &self.hull_O {
            let y = y_of(v);
            lo = lo.min(y);
            hi = hi.max(y);
            z_min = z_min.min(R.z_axis.dot(v) + t.z);
        }
        // The belts' outward normals seen from the object (−y on the low side), in O.
        let R_OG = X_GO.rotation.inverse();
        let (out_low, out_high) = (R_OG * -Vec3::Y, R_OG * Vec3::Y);
        let (mut low, mut high) = (Vec::new(), Vec::new());
        let mut aligned = [(f64::NEG_INFINITY, 0u32); 2];
        let mut best = |side: usize, i: usize, out: Vec3| {
            for &f in &self.faces_at[i] {
                let c = self.normals_O[f as usize].dot(out);
                if c > aligned[side].0 {
                    aligned[side] = (c, f);
                }
            }
        };
        let xz = |v: Vec3| [R.x_axis.dot(v) + t.x, R.z_axis.dot(v) + t.z];
        for (i, &v) in self.hull_O.iter().enumerate() {
            let y = y_of(v);
            if y <= lo + CONTACT_BAND {
                low.push(xz(v));
                best(0, i, out_low);
            }
            if y >= hi - CONTACT_BAND {
                high.push(xz(v));
                best(1, i, out_high);
            }
        }
        let h = &self.hand;
        let at = |pts: &[[f64; 2]], y: f64| {
            patch_centre(pts, [h.x.0, h.z.0], [h.x.1, h.z.1]).map(|c| Vec3::new(c[0], y, c[1]))
        };
        let contacts = at(&low, lo)
            .zip(at(&high, hi))
            .map(|(low, high)| Contacts { low, high });
        Scan {
            contacts,
            z_min,
            aligned,
        }
    }

    /// `X_GO` moved along y so that the contacts' midpoint is at y = 0 (the jaws centre
    /// on the object), with its contacts; None when the grasp is not valid.
    fn settled(&self, X_GO: &Pose) -> Option<(Pose, Contacts)> {
        let s = self.scan(X_GO);
        let c = s.contacts?;
        let shift = Vec3::new(0.0, -c.midpoint().y, 0.0);
        let aligned = s.aligned.iter().all(|a| a.0 >= self.cos_aligned);
        let valid = aligned && c.width() <= self.hand.max_width && s.z_min > self.hand.palm_z;
        let moved = Contacts {
            low: c.low + shift,
            high: c.high + shift,
        };
        valid.then(|| (Pose::from_translation(shift) * *X_GO, moved))
    }

    /// `X_GO` moved along y so that the contacts' midpoint is at y = 0 (the jaws centre
    /// on the object), or None when the grasp is not valid.
    pub fn settle(&self, X_GO: &Pose) -> Option<Pose> {
        self.settled(X_GO).map(|s| s.0)
    }

    /// The grasp after `amount` of `primitive` (metres or radians) from the valid grasp
    /// `X_GO`, in steps of at most `max_step` (metres; radians count 0.1 m per π),
    /// checking validity after each; None when a step leaves the valid grasps.
    pub fn apply(
        &self,
        X_GO: &Pose,
        primitive: Primitive,
        amount: f64,
        max_step: f64,
    ) -> Option<Pose> {
        let scale = if primitive == Primitive::Translate {
            1.0
        } else {
            crate::metric::METRES_PER_RADIAN
        };
        let n = ((amount.abs() * scale) / max_step).ceil().max(1.0) as usize;
        let step = amount / n as f64;
        let (mut X, mut c) = self.settled(X_GO)?;
        for _ in 0..n {
            let motion = match primitive {
                Primitive::Translate => Pose::from_translation(Vec3::Z * step),
                Primitive::Pitch | Primitive::Roll => {
                    let axis = if primitive == Primitive::Pitch {
                        Vec3::X
                    } else {
                        Vec3::Y
                    };
                    let m = c.midpoint();
                    Pose::from_translation(m)
                        * Pose::from_rotation(Rotation::from_axis_angle(axis, step))
                        * Pose::from_translation(-m)
                }
            };
            (X, c) = self.settled(&(motion * X))?;
        }
        Some(X)
    }
}

type P2 = [f64; 2];

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Convex hull of planar points, counter-clockwise (Andrew's monotone chain); collinear
/// points dropped.
fn hull_2d(points: &[P2]) -> Vec<P2> {
    let mut p = points.to_vec();
    p.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    if p.len() < 3 {
        return p;
    }
    let mut h: Vec<P2> = Vec::with_capacity(2 * p.len());
    let n = p.len();
    for pass in 0..2 {
        let start = h.len();
        for k in 0..n {
            let q = if pass == 0 { p[k] } else { p[n - 1 - k] };
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 1e-18 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// Clips a convex polygon (or segment, or point) to the rectangle [lo, hi] and returns
/// the centre of what is left: the area centroid, the clipped segment's middle, or the
/// point; None when nothing is left.
fn patch_centre(points: &[P2], lo: P2, hi: P2) -> Option<P2> {
    let inside = |p: &P2| p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1];
    // The common contacts of a round object, a vertex or one edge, without the hull.
    match points {
        [p] => return inside(p).then_some(*p),
        [a, b] if inside(a) && inside(b) => {
            return Some([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
        }
        _ => {}
    }
    let mut poly = hull_2d(points);
    // Sutherland–Hodgman against the four sides (a segment or point clips the same way).
    for (axis, bound, keep_above) in [
        (0, lo[0], true),
        (0, hi[0], false),
        (1, lo[1], true),
        (1, hi[1], false),
    ] {
        let inside = |p: &P2| {
            if keep_above {
                p[axis] >= bound
            } else {
                p[axis] <= bound
            }
        };
        if poly.iter().all(inside) {
            continue;
        }
        let n = poly.len();
        let mut out = Vec::with_capacity(n + 2);
        for i in 0..n {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            if inside(&a) {
                out.push(a);
            }
            if n > 1 && inside(&a) != inside(&b) {
                let t = (bound - a[axis]) / (b[axis] - a[axis]);
                out.push([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]);
            }
        }
        if n == 2 {
            out.dedup();
        }
        poly = out;
        if poly.is_empty() {
            return None;
        }
    }
    let n = poly.len();
    let mean = poly.iter().fold([0.0, 0.0], |m, p| {
        [m[0] + p[0] / n as f64, m[1] + p[1] / n as f64]
    });
    if n < 3 {
        return Some(mean);
    }
    let (mut a, mut cx, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        let w = p[0] * q[1] - q[0] * p[1];
        a += w;
        cx += (p[0] + q[0]) * w;
        cz += (p[1] + q[1]) * w;
    }
    if a.abs() < 1e-14 {
        return Some(mean);
    }
    Some([cx / (3.0 * a), cz / (3.0 * a)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patches_are_clipped_to_the_belts() {
        let (lo, hi) = ([-0.019, -0.043], [0.019, 0.043]);
        // A 50 mm square face centred on the belts: clipped to 38 × 50 mm, centred.
        let square = [
            [-0.025, -0.025],
            [0.025, -0.025],
            [0.025, 0.025],
            [-0.025, 0.025],
        ];
        let c = patch_centre(&square, lo, hi).unwrap();
        assert!(c[0].abs() < 1e-12 && c[1].abs() < 1e-12);
        // The same face 40 mm up: the part on the belts is z in [0.015, 0.043].
        let up: Vec<P2> = square.iter().map(|p| [p[0], p[1] + 0.04]).collect();
        let c = patch_centre(&up, lo, hi).unwrap();
        assert!((c[1] - 0.029).abs() < 1e-9, "{c:?}");
        // A line along x through the belts (a lying cylinder), longer than they are wide.
        let line = [[-0.1, 0.01], [0.1, 0.01], [0.0, 0.01]];
        let c = patch_centre(&line, lo, hi).unwrap();
        assert!(c[0].abs() < 1e-12 && (c[1] - 0.01).abs() < 1e-12, "{c:?}");
        // A vertex off the belts touches nothing.
        assert!(patch_centre(&[[0.03, 0.0]], lo, hi).is_none());
        assert_eq!(patch_centre(&[[0.01, 0.02]], lo, hi), Some([0.01, 0.02]));
    }
}
