//! Clipping a shape's support feature against a whole face of a convex polyhedron, for
//! [`crate::face_contacts`]: Sutherland–Hodgman with parry's feature ids carried along,
//! and the reduction to four points. Hand-written: parry's clipping takes at most four
//! vertices per feature.

use graspkit_spatial::{Pose, Vec3};
use parry3d_f64::shape::{ConvexPolyhedron, FeatureId, PackedFeatureId, PolygonalFeature, Shape};

/// Cosine of the largest angle between a face's normal and the contact normal for the face
/// to be the contact's (about 8°): beyond it the contact is on an edge or a vertex of the
/// polyhedron, which parry's features describe exactly.
const FACE_COS: f64 = 0.99;

/// A face of a polyhedron, in its frame.
pub(crate) struct Face<'a> {
    poly: &'a ConvexPolyhedron,
    index: usize,
}

impl Face<'_> {
    fn normal(&self) -> Vec3 {
        self.poly.faces()[self.index].normal
    }

    /// (vertex, vertex id, id of the edge to the next vertex), in order around the face.
    fn corners(&self) -> impl Iterator<Item = (Vec3, u32, u32)> + '_ {
        let f = &self.poly.faces()[self.index];
        let range = f.first_vertex_or_edge as usize
            ..(f.first_vertex_or_edge + f.num_vertices_or_edges) as usize;
        let vids = &self.poly.vertices_adj_to_face()[range.clone()];
        let eids = &self.poly.edges_adj_to_face()[range];
        vids.iter()
            .zip(eids)
            .map(|(&v, &e)| (self.poly.points()[v as usize], v, e))
    }
}

/// The face of `poly` that the contact normal `n` (outward, in its frame) leaves, when it
/// has more than the four vertices parry's features hold. The candidates are the faces
/// at the contact points' features (`fids`, on `poly`): a face, an edge's two faces or a
/// vertex's faces — a few, where scanning a 400-vertex hull's faces for every manifold
/// made lift tests on a sphere 41 % slower.
pub(crate) fn big_face(
    poly: &ConvexPolyhedron,
    fids: impl Iterator<Item = PackedFeatureId>,
    n: Vec3,
) -> Option<Face<'_>> {
    // The best candidate so far (index, n · normal); no allocation on this hot path.
    let mut best: Option<(usize, f64)> = None;
    let consider = |best: &mut Option<(usize, f64)>, i: u32| {
        let d = poly.faces()[i as usize].normal.dot(n);
        if best.is_none_or(|(_, b)| d >= b) {
            *best = Some((i as usize, d));
        }
    };
    for fid in fids {
        match fid.unpack() {
            FeatureId::Face(i) => consider(&mut best, i),
            FeatureId::Edge(e) => {
                for f in poly.edges()[e as usize].faces {
                    consider(&mut best, f);
                }
            }
            FeatureId::Vertex(v) => {
                let v = &poly.vertices()[v as usize];
                let first = v.first_adj_face_or_edge as usize;
                let count = v.num_adj_faces_or_edge as usize;
                for &f in &poly.faces_adj_to_vertex()[first..first + count] {
                    consider(&mut best, f);
                }
            }
            FeatureId::Unknown => {}
        }
    }
    if best.is_none() {
        // Only GJK's point, of unknown feature (parry's clipping found nothing, as on a
        // face whose first four vertices lie away from the contact): every face.
        for i in 0..poly.faces().len() as u32 {
            consider(&mut best, i);
        }
    }
    let (index, dot) = best?;
    (poly.faces()[index].num_vertices_or_edges > 4 && dot >= FACE_COS)
        .then_some(Face { poly, index })
}

/// One contact point: on the face (in the face's shape's frame), on the other shape (in its
/// frame), their feature ids and the signed distance along the normal (negative inside).
pub(crate) struct FaceContact {
    pub on_face: Vec3,
    pub on_other: Vec3,
    pub face_id: PackedFeatureId,
    pub other_id: PackedFeatureId,
    pub dist: f64,
}

/// A vertex of the clipped polygon, in the face's frame, with its feature ids.
#[derive(Clone, Copy)]
struct Corner {
    p: Vec3,
    face_id: PackedFeatureId,
    other_id: PackedFeatureId,
}

/// What the polygon's edge from a corner to the next runs along.
#[derive(Clone, Copy)]
enum Along {
    /// An edge of the other shape's feature (its id).
    Other(PackedFeatureId),
    /// A side of the face.
    Face,
}

/// The other shape's support feature toward the face (`n_other`: the contact normal in its
/// frame, toward the face), clipped against `face`. `X_OF` is the pose of the face's shape
/// F in the other shape's frame O; `n_face` is the contact normal in F. None when the other
/// shape has no polygonal feature (a ball) or a rounded one.
pub(crate) fn clip_on(
    face: Face<'_>,
    other: &dyn Shape,
    X_OF: &Pose,
    n_face: Vec3,
    n_other: Vec3,
    prediction: f64,
) -> Option<Vec<FaceContact>> {
    let X_FO = X_OF.inverse();
    let incident = incident_feature(other, n_other)?;
    let corners: Vec<(Vec3, u32, u32)> = face.corners().collect();
    let fid = PackedFeatureId::face(face.index as u32);
    let mut poly: Vec<(Corner, Along)> = incident
        .iter()
        .map(|&(p, vid, eid)| {
            let c = Corner {
                p: X_FO * p,
                face_id: fid,
                other_id: vid,
            };
            (c, Along::Other(eid))
        })
        .collect();
    let normal = face.normal();
    let centre = corners.iter().map(|c| c.0).sum::<Vec3>() / corners.len() as f64;
    for side in 0..corners.len() {
        let (a, _, eid) = corners[side];
        let b = corners[(side + 1) % corners.len()].0;
        let mut out = (b - a).cross(normal);
        if (centre - a).dot(out) > 0.0 {
            out = -out;
        }
        let vertex_id = PackedFeatureId::vertex(corners[side].1);
        poly = clip(&poly, a, out, PackedFeatureId::edge(eid), vertex_id);
        if poly.is_empty() {
            return Some(Vec::new());
        }
    }
    let origin = corners[0].0;
    let along = normal.dot(n_face);
    let points: Vec<FaceContact> = poly
        .iter()
        .filter_map(|(c, _)| {
            // The point of the face's plane under c along the contact normal.
            let height = (c.p - origin).dot(normal) / along;
            let on_face = c.p - n_face * height;
            let dist = (c.p - on_face).dot(n_face);
            (dist <= prediction).then(|| FaceContact {
                on_face,
                on_other: X_OF * c.p,
                face_id: c.face_id,
                other_id: c.other_id,
                dist,
            })
        })
        .collect();
    Some(reduce(points, n_face))
}

/// The other shape's support feature toward `dir` (its frame): (vertex, vertex id, id of
/// the edge to the next), the whole face for a polyhedron.
fn incident_feature(
    other: &dyn Shape,
    dir: Vec3,
) -> Option<Vec<(Vec3, PackedFeatureId, PackedFeatureId)>> {
    if let Some(poly) = other.as_convex_polyhedron() {
        let (index, face) = poly
            .faces()
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.normal.dot(dir).total_cmp(&b.1.normal.dot(dir)))?;
        if face.normal.dot(dir) >= FACE_COS {
            let f = Face { poly, index };
            return Some(
                f.corners()
                    .map(|(p, v, e)| (p, PackedFeatureId::vertex(v), PackedFeatureId::edge(e)))
                    .collect(),
            );
        }
    }
    let (pfm, radius) = other.as_polygonal_feature_map()?;
    if radius != 0.0 {
        return None;
    }
    let mut feature = PolygonalFeature::default();
    pfm.local_support_feature(dir, &mut feature);
    let n = feature.num_vertices;
    if n < 2 {
        return None;
    }
    Some(
        (0..n)
            .map(|i| (feature.vertices[i], feature.vids[i], feature.eids[i]))
            .collect(),
    )
}

/// One Sutherland–Hodgman step: the part of `poly` on the inner side of the plane through
/// `a` with outward normal `out` (a side of the face, with edge id `edge_id` and first
/// vertex `vertex_id`).
fn clip(
    poly: &[(Corner, Along)],
    a: Vec3,
    out: Vec3,
    edge_id: PackedFeatureId,
    vertex_id: PackedFeatureId,
) -> Vec<(Corner, Along)> {
    let s = |p: Vec3| (p - a).dot(out);
    let mut result = Vec::with_capacity(poly.len() + 2);
    for (i, &(c, along)) in poly.iter().enumerate() {
        let next = poly[(i + 1) % poly.len()].0;
        let (sc, sn) = (s(c.p), s(next.p));
        let cross = || {
            let t = sc / (sc - sn);
            let p = c.p + (next.p - c.p) * t;
            match along {
                // Where an edge of the other's feature crosses the face's side.
                Along::Other(eid) => Corner {
                    p,
                    face_id: edge_id,
                    other_id: eid,
                },
                // Where two sides of the face meet: the face's vertex, inside the other's
                // feature.
                Along::Face => Corner {
                    p,
                    face_id: vertex_id,
                    other_id: c.other_id,
                },
            }
        };
        if sc <= 0.0 {
            result.push((c, along));
            if sn > 0.0 {
                result.push((cross(), Along::Face));
            }
        } else if sn <= 0.0 {
            result.push((cross(), along));
        }
    }
    result
}

/// At most four of `points`, keeping the patch: the deepest, the farthest from it, the one
/// that spans the largest triangle with them, and the one that adds the most area.
fn reduce(mut points: Vec<FaceContact>, n: Vec3) -> Vec<FaceContact> {
    points.dedup_by(|a, b| (a.on_face - b.on_face).length_squared() < 1e-16);
    if points.len() <= 4 {
        return points;
    }
    let mut keep = Vec::with_capacity(4);
    let take = |keep: &mut Vec<usize>, score: &dyn Fn(usize) -> f64| {
        let best = (0..points.len())
            .filter(|i| !keep.contains(i))
            .max_by(|&a, &b| score(a).total_cmp(&score(b)));
        if let Some(b) = best {
            keep.push(b);
        }
    };
    let p = |i: usize| points[i].on_face;
    take(&mut keep, &|i| -points[i].dist);
    let k0 = keep[0];
    take(&mut keep, &|i| (p(i) - p(k0)).length_squared());
    let k1 = keep[1];
    take(&mut keep, &|i| {
        (p(k1) - p(k0)).cross(p(i) - p(k0)).dot(n).abs()
    });
    let k2 = keep[2];
    // The fourth corner: the largest area added on either side of the triangle's edges.
    take(&mut keep, &|i| {
        let tri = [k0, k1, k2];
        (0..3)
            .map(|e| {
                let (u, v) = (p(tri[e]), p(tri[(e + 1) % 3]));
                let w = p(tri[(e + 2) % 3]);
                let area = (v - u).cross(p(i) - u).dot(n);
                let inward = (v - u).cross(w - u).dot(n);
                if area * inward < 0.0 { area.abs() } else { 0.0 }
            })
            .fold(0.0, f64::max)
    });
    keep.sort_unstable();
    let mut out = Vec::with_capacity(4);
    for (i, c) in points.into_iter().enumerate() {
        if keep.contains(&i) {
            out.push(c);
        }
    }
    out
}
