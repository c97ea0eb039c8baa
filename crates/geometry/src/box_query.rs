//! Oriented boxes against the mesh: overlap and linear time of impact.
//!
//! Written here rather than taken from parry3d's composite-shape queries: for a gripper
//! pad (a box a few centimetres long) near a finely tessellated object, parry's
//! `intersection_test` and `cast_shapes` ran 100–500 µs per call (measured on a
//! 16k-triangle sphere) because they cull BVH nodes by the box's axis-aligned bounds and
//! order the cast by ray hits. Here nodes are culled by separating axes of the oriented box
//! and the cast is a best-first search on a lower bound of each node's time of impact;
//! the exact per-triangle tests are still parry's.

use crate::query::MeshQuery;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::query::{self, ShapeCastOptions};
use parry3d_f64::shape::Cuboid;

/// A box with centre and axes `X_OB` (in O) and half extents `half` (metres, along B's axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientedBox {
    pub X_OB: Pose,
    pub half: Vec3,
}

/// Where a moving box first touches the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxHit {
    /// Travel parameter: the box has moved by `t * v`.
    pub t: f64,
    /// First contact point on the mesh, in O.
    pub point: Vec3,
    /// Outward normal of the touched triangle, in O.
    pub normal: Vec3,
    /// Index of that triangle in the original mesh.
    pub triangle: usize,
}

impl OrientedBox {
    fn axes(&self) -> [Vec3; 3] {
        let r = self.X_OB.rotation;
        [r * Vec3::X, r * Vec3::Y, r * Vec3::Z]
    }

    /// Half extent of the box's projection on unit direction `d`.
    fn radius_along(&self, d: Vec3) -> f64 {
        let a = self.axes();
        self.half.x * a[0].dot(d).abs()
            + self.half.y * a[1].dot(d).abs()
            + self.half.z * a[2].dot(d).abs()
    }

    /// The box's axes and projection radii, computed once for many [`Culler::may_overlap`]
    /// tests against BVH nodes.
    fn culler(&self) -> Culler {
        let a = self.axes();
        let r = Vec3::new(
            self.half.x * a[0].x.abs() + self.half.y * a[1].x.abs() + self.half.z * a[2].x.abs(),
            self.half.x * a[0].y.abs() + self.half.y * a[1].y.abs() + self.half.z * a[2].y.abs(),
            self.half.x * a[0].z.abs() + self.half.y * a[1].z.abs() + self.half.z * a[2].z.abs(),
        );
        Culler {
            o: self.X_OB.translation,
            a,
            r,
            half: self.half,
        }
    }
}

/// An oriented box prepared for culling BVH nodes.
struct Culler {
    o: Vec3,
    a: [Vec3; 3],
    /// Half extents of the box's own axis-aligned bounds.
    r: Vec3,
    half: Vec3,
}

impl Culler {
    /// False only if an axis of the AABB or of the box separates them (the cross-product
    /// axes are not tried, so "true" may be a false positive: fine for culling).
    fn may_overlap(&self, aabb: &Aabb) -> bool {
        let c = aabb.center();
        let e = aabb.half_extents();
        let d = c - self.o;
        if (d.abs() - e - self.r).max_element() > 0.0 {
            return false;
        }
        for (i, ai) in self.a.iter().enumerate() {
            let r = e.x * ai.x.abs() + e.y * ai.y.abs() + e.z * ai.z.abs();
            if d.dot(*ai).abs() > self.half[i] + r {
                return false;
            }
        }
        true
    }
}

/// False if one of the box's face axes or the triangle's normal separates them: the
/// cheap part of the 13-axis box–triangle test, run before parry's exact one.
fn may_touch_triangle(b: &OrientedBox, axes: &[Vec3; 3], tri: &[Vec3; 3]) -> bool {
    let o = b.X_OB.translation;
    let rel = [tri[0] - o, tri[1] - o, tri[2] - o];
    for (i, a) in axes.iter().enumerate() {
        let p = [rel[0].dot(*a), rel[1].dot(*a), rel[2].dot(*a)];
        let h = b.half[i];
        if (p[0] > h && p[1] > h && p[2] > h) || (p[0] < -h && p[1] < -h && p[2] < -h) {
            return false;
        }
    }
    let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    let len = n.length();
    if len > 0.0 {
        let n = n / len;
        let r = b.half.x * axes[0].dot(n).abs()
            + b.half.y * axes[1].dot(n).abs()
            + b.half.z * axes[2].dot(n).abs();
        if rel[0].dot(n).abs() > r {
            return false;
        }
    }
    true
}

impl MeshQuery {
    /// Whether the box overlaps the mesh surface (not whether it is inside a closed mesh:
    /// combine with [`MeshQuery::contains`] for that).
    /// Where the mesh lies on one face of box `b` (the face normal to box axis `axis`, on
    /// its `sign` side): the ends of every mesh edge that runs within `tol` (metres) of the
    /// face, clipped to it. These bound the line and area contacts between a flat pad and
    /// the object (an object edge along a pad, a cylinder's side along a pad). Points are
    /// in O; the face's outward unit normal in O comes with the result.
    pub fn box_face_contacts(
        &self,
        b: &OrientedBox,
        axis: usize,
        sign: f64,
        tol: f64,
    ) -> (Vec<Vec3>, Vec3) {
        let mesh = self.shape();
        let h = b.half;
        let plane = sign.signum() * h[axis];
        let mut n = Vec3::ZERO;
        n[axis] = sign.signum();
        let n_O = b.X_OB.rotation * n;
        // Only the slab within `tol` of the face can hold such edges.
        let mut centre = Vec3::ZERO;
        centre[axis] = plane;
        let mut half = h + Vec3::splat(tol);
        half[axis] = tol;
        let slab = OrientedBox {
            X_OB: b.X_OB * Pose::from_translation(centre),
            half,
        };
        let mut out = Vec::new();
        let cull = slab.culler();
        for leaf in mesh.bvh().leaves(|node| cull.may_overlap(&node.aabb())) {
            let tri = mesh.triangle(leaf);
            let v = [tri.a, tri.b, tri.c].map(|p| b.X_OB.inverse_transform_point(p));
            for (a, c) in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])] {
                if (a[axis] - plane).abs() > tol || (c[axis] - plane).abs() > tol {
                    continue;
                }
                // Liang–Barsky clip of a→c to the face rectangle.
                let (mut t0, mut t1) = (0.0f64, 1.0f64);
                let d = c - a;
                for j in (0..3).filter(|&j| j != axis) {
                    for (p, q) in [(-d[j], a[j] + h[j]), (d[j], h[j] - a[j])] {
                        if p == 0.0 {
                            if q < 0.0 {
                                t0 = 1.0;
                                t1 = 0.0;
                            }
                        } else if p < 0.0 {
                            t0 = t0.max(q / p);
                        } else {
                            t1 = t1.min(q / p);
                        }
                    }
                }
                if t0 > t1 {
                    continue;
                }
                for t in [t0, t1] {
                    let mut p = a + t * d;
                    p[axis] = plane;
                    out.push(b.X_OB * p);
                }
            }
        }
        (out, n_O)
    }

    pub fn box_touches_surface(&self, b: &OrientedBox) -> bool {
        let mesh = self.shape();
        let cuboid = Cuboid::new(b.half);
        let axes = b.axes();
        let cull = b.culler();
        mesh.bvh()
            .leaves(|node| cull.may_overlap(&node.aabb()))
            .any(|leaf| {
                let tri = mesh.triangle(leaf);
                may_touch_triangle(b, &axes, &[tri.a, tri.b, tri.c])
                    && query::intersection_test(&b.X_OB, &cuboid, &Pose::IDENTITY, &tri)
                        .is_ok_and(|i| i.intersecting)
            })
    }

    /// First contact of the box moving by `t * v`, `0 <= t <= max_t`, with the mesh.
    /// Best-first over BVH nodes ordered by a lower bound on their time of impact: the box's
    /// leading extent along `v` must reach the node's nearest extent.
    pub fn cast_box(&self, b: &OrientedBox, v: Vec3, max_t: f64) -> Option<BoxHit> {
        let speed = v.length();
        if !(speed > 0.0 && speed.is_finite() && max_t >= 0.0) {
            return None;
        }
        let dir = v / speed;
        let mesh = self.shape();
        let cuboid = Cuboid::new(b.half);
        let front = dir.dot(b.X_OB.translation) + b.radius_along(dir);
        // The swept volume is inside the box grown along `dir` by the travel, as a box
        // whose centre moves by half the travel and whose half extents grow by it along
        // each axis's share of `dir` (conservative).
        let travel = speed * max_t;
        let a = b.axes();
        let swept = OrientedBox {
            X_OB: Pose::from_parts(b.X_OB.translation + 0.5 * travel * dir, b.X_OB.rotation),
            half: b.half
                + 0.5
                    * travel
                    * Vec3::new(
                        a[0].dot(dir).abs(),
                        a[1].dot(dir).abs(),
                        a[2].dot(dir).abs(),
                    ),
        };
        let swept_axes = swept.axes();
        let swept_cull = swept.culler();
        let lower_bound = |aabb: &Aabb| {
            if !swept_cull.may_overlap(aabb) {
                return f64::MAX;
            }
            let c = aabb.center();
            let e = aabb.half_extents();
            let near = dir.dot(c) - (e.x * dir.x.abs() + e.y * dir.y.abs() + e.z * dir.z.abs());
            ((near - front) / speed).max(0.0)
        };
        let (id, (t, point)) = mesh.bvh().find_best(
            max_t,
            |node, _| lower_bound(&node.aabb()),
            |leaf, best| {
                let tri = mesh.triangle(leaf);
                // Cheap rejections before the exact cast: the triangle's nearest vertex along
                // `dir` is reached no sooner than the best hit so far, or the triangle lies
                // outside the swept volume.
                let near = dir.dot(tri.a).min(dir.dot(tri.b)).min(dir.dot(tri.c));
                if (near - front) / speed >= best
                    || !may_touch_triangle(&swept, &swept_axes, &[tri.a, tri.b, tri.c])
                {
                    return None;
                }
                let options = ShapeCastOptions {
                    max_time_of_impact: best,
                    stop_at_penetration: true,
                    ..ShapeCastOptions::default()
                };
                let hit = query::cast_shapes(
                    &b.X_OB,
                    v,
                    &cuboid,
                    &Pose::IDENTITY,
                    Vec3::ZERO,
                    &tri,
                    options,
                )
                .ok()??;
                Some((hit.time_of_impact, hit.witness2))
            },
        )?;
        let (normal, triangle) = self.shape_triangle(id);
        Some(BoxHit {
            t,
            point,
            normal,
            triangle,
        })
    }
}
