//! BVH-backed geometric queries on a mesh (parry3d-f64): closest point, ray casts,
//! inside/outside and signed distance.

use crate::error::MeshError;
use crate::mesh::Mesh;
use crate::validate::MeshReport;
use graspkit_spatial::Vec3;
use parry3d_f64::query::{PointQuery, Ray, RayCast};
use parry3d_f64::shape::{Shape, TriMesh, TriMeshFlags};

/// Closer than this to a triangle's edge (metres) is on the edge.
const ON_EDGE: f64 = 1e-7;

/// The surface point nearest to a query point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosestPoint {
    /// Nearest surface point `p_OS` in O, metres.
    pub point: Vec3,
    /// Outward unit normal of the triangle the point lies on, in O.
    pub normal: Vec3,
    /// Index of that triangle in [`Mesh::triangles`].
    pub triangle: usize,
    /// Distance from the query point to `point`, metres (never negative).
    pub distance: f64,
}

/// Where a ray meets the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Ray parameter: the hit is at `origin + t * dir` (metres when `dir` is a unit vector).
    pub t: f64,
    /// Hit point in O, metres.
    pub point: Vec3,
    /// Outward unit normal of the hit triangle, in O.
    pub normal: Vec3,
    /// Index of the hit triangle in [`Mesh::triangles`].
    pub triangle: usize,
}

/// A mesh prepared for repeated queries. Degenerate triangles are left out of the BVH.
/// Inside/outside and signed distance need a closed, consistently oriented mesh; an
/// inward-facing closed mesh is flipped here so that "inside" means inside the solid.
pub struct MeshQuery {
    shape: TriMesh,
    /// BVH triangle id -> index in the original mesh.
    original: Vec<usize>,
    normals: Vec<Vec3>,
    closed: bool,
    name: String,
}

impl MeshQuery {
    /// Builds the BVH (and, for closed meshes, the pseudo-normals used for the
    /// inside test).
    pub fn new(mesh: &Mesh, report: &MeshReport) -> MeshQuery {
        let degenerate: std::collections::HashSet<usize> = mesh.degenerate_triangles().collect();
        let original: Vec<usize> = (0..mesh.triangles().len())
            .filter(|t| !degenerate.contains(t))
            .collect();
        let mut closed =
            report.watertight && report.orientation_consistent && degenerate.is_empty();
        let flip = closed && crate::mass::closed_mesh_integrals(mesh).0 < 0.0;
        let indices: Vec<[u32; 3]> = original
            .iter()
            .map(|&t| {
                let [a, b, c] = mesh.triangles()[t];
                if flip { [a, c, b] } else { [a, b, c] }
            })
            .collect();
        let normals: Vec<Vec3> = original
            .iter()
            .map(|&t| {
                let n = mesh.scaled_normal(t).normalize_or_zero();
                if flip { -n } else { n }
            })
            .collect();
        let flags = if closed {
            TriMeshFlags::ORIENTED
        } else {
            TriMeshFlags::empty()
        };
        let shape = match TriMesh::with_flags(mesh.vertices().to_vec(), indices.clone(), flags) {
            Ok(s) if !closed || s.pseudo_normals().is_some() => s,
            _ => {
                closed = false;
                // Mesh::new guarantees a non-degenerate triangle, so `indices` is not empty.
                TriMesh::with_flags(mesh.vertices().to_vec(), indices, TriMeshFlags::empty())
                    .expect("a mesh with at least one triangle")
            }
        };
        MeshQuery {
            shape,
            original,
            normals,
            closed,
            name: mesh.name().to_string(),
        }
    }

    /// True when inside/outside and signed distance are available.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The surface point nearest to `p_OQ` (in O, metres).
    pub fn closest_point(&self, p_OQ: Vec3) -> ClosestPoint {
        let proj = self.shape.project_local_point(p_OQ, false);
        let id = proj.subshape as usize;
        ClosestPoint {
            point: proj.point,
            normal: self.normals[id],
            triangle: self.original[id],
            distance: proj.point.distance(p_OQ),
        }
    }

    /// Like [`Self::closest_point`], and whether that point lies inside a triangle (`true`,
    /// more than 1e-7 m from its edges)
    /// rather than on an edge or a vertex, where the surface normal is not defined.
    pub fn closest_point_on_face(&self, p_OQ: Vec3) -> (ClosestPoint, bool) {
        let (proj, feature) = self.shape.project_local_point_and_get_feature(p_OQ);
        let id = proj.subshape as usize;
        let cp = ClosestPoint {
            point: proj.point,
            normal: self.normals[id],
            triangle: self.original[id],
            distance: proj.point.distance(p_OQ),
        };
        // parry reports a face for points a rounding error inside an edge; a face point
        // must keep clear of the triangle's edges for its normal to be the surface's.
        let on_face = matches!(feature, parry3d_f64::shape::FeatureId::Face(_)) && {
            let tri = self.shape.triangle(proj.subshape);
            let clear = |a: Vec3, b: Vec3| {
                let ab = b - a;
                let t = ((cp.point - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                (a + t * ab).distance(cp.point) > ON_EDGE
            };
            clear(tri.a, tri.b) && clear(tri.b, tri.c) && clear(tri.c, tri.a)
        };
        (cp, on_face)
    }

    /// The surface point nearest to `p_OQ` if it is within `max_distance` (metres). Much
    /// cheaper than [`Self::closest_point`] when the answer is "no": the BVH prunes every
    /// node farther than `max_distance`.
    pub fn closest_point_within(&self, p_OQ: Vec3, max_distance: f64) -> Option<ClosestPoint> {
        let proj = self
            .shape
            .project_local_point_with_max_dist(p_OQ, false, max_distance)?;
        let id = proj.subshape as usize;
        let distance = proj.point.distance(p_OQ);
        (distance <= max_distance).then(|| ClosestPoint {
            point: proj.point,
            normal: self.normals[id],
            triangle: self.original[id],
            distance,
        })
    }

    /// Outward unit normals of every triangle within `tol` (metres) of `p_O`: one at a face
    /// point, the faces meeting at an edge or a vertex.
    pub fn face_normals_at(&self, p_O: Vec3, tol: f64) -> Vec<Vec3> {
        self.faces_at(p_O, tol).into_iter().map(|f| f.1).collect()
    }

    /// Every triangle within `tol` (metres) of `p_O`: its index in [`Mesh::triangles`] and
    /// its outward unit normal in O.
    pub fn faces_at(&self, p_O: Vec3, tol: f64) -> Vec<(usize, Vec3)> {
        use parry3d_f64::bounding_volume::BoundingVolume;
        let probe =
            parry3d_f64::bounding_volume::Aabb::new(p_O - Vec3::splat(tol), p_O + Vec3::splat(tol));
        self.shape
            .bvh()
            .leaves(|node| node.aabb().intersects(&probe))
            .filter(|&leaf| {
                let tri = self.shape.triangle(leaf);
                tri.distance_to_local_point(p_O, true) <= tol
            })
            .map(|leaf| (self.original[leaf as usize], self.normals[leaf as usize]))
            .collect()
    }

    /// Whether `p_OQ` lies inside the closed surface.
    pub fn contains(&self, p_OQ: Vec3) -> Result<bool, MeshError> {
        self.require_closed()?;
        Ok(self.shape.contains_local_point(p_OQ))
    }

    /// Distance to the surface, negative inside the solid (metres).
    pub fn signed_distance(&self, p_OQ: Vec3) -> Result<f64, MeshError> {
        self.require_closed()?;
        let (proj, _) = self.shape.project_local_point_and_get_feature(p_OQ);
        let d = proj.point.distance(p_OQ);
        Ok(if proj.is_inside { -d } else { d })
    }

    /// The first surface hit along `origin + t * dir` for `0 <= t <= max_t`, from either
    /// side of the surface.
    pub fn ray_cast(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Option<RayHit> {
        let ray = Ray::new(origin, dir);
        let hit = self
            .shape
            .cast_local_ray_and_get_normal(&ray, max_t, false)?;
        Some(self.hit(origin, dir, hit.time_of_impact, hit.subshape as usize))
    }

    /// Every surface crossing along the ray for `0 <= t <= max_t`, nearest first.
    pub fn ray_hits(&self, origin: Vec3, dir: Vec3, max_t: f64) -> Vec<RayHit> {
        let ray = Ray::new(origin, dir);
        let mut hits: Vec<RayHit> = self
            .shape
            .bvh()
            .leaves(|node| node.cast_ray(&ray, max_t) <= max_t)
            .filter_map(|leaf| {
                let tri = self.shape.triangle(leaf);
                let toi = tri.cast_local_ray(&ray, max_t, false)?;
                Some(self.hit(origin, dir, toi, leaf as usize))
            })
            .collect();
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        hits
    }

    fn hit(&self, origin: Vec3, dir: Vec3, t: f64, id: usize) -> RayHit {
        RayHit {
            t,
            point: origin + t * dir,
            normal: self.normals[id],
            triangle: self.original[id],
        }
    }

    fn require_closed(&self) -> Result<(), MeshError> {
        if self.closed {
            Ok(())
        } else {
            Err(MeshError::NotClosed {
                path: self.name.clone(),
                message: "inside/outside needs a closed, consistently oriented mesh without degenerate triangles".into(),
            })
        }
    }

    /// Outward unit normal of triangle `id` of [`Self::shape`] (parry's numbering, which
    /// skips degenerate triangles), and its index in the original mesh.
    pub fn shape_triangle(&self, id: u32) -> (Vec3, usize) {
        (self.normals[id as usize], self.original[id as usize])
    }

    /// The underlying parry3d mesh, for queries this type does not wrap.
    pub fn shape(&self) -> &TriMesh {
        &self.shape
    }

    /// Axis-aligned bounding box of the queried surface.
    pub fn aabb(&self) -> (Vec3, Vec3) {
        let a = self.shape.compute_local_aabb();
        (a.mins, a.maxs)
    }
}
