//! Contact manifolds on the whole face of a convex polyhedron.
//!
//! parry 0.31 builds a contact between two convex shapes by clipping their support
//! features, and a feature holds at most four vertices: for a `ConvexPolyhedron` face of
//! more, `local_support_feature` takes the face's first four vertices (a TODO there), a
//! sliver of the face. A pad pressed on a prism's 16-gon end (a low-poly bread loaf) then
//! touched only where it overlapped that sliver — one contact point, no resistance to
//! rocking — and the pads sank through the object (27 of 58 planned bread grasps
//! slipped or dropped in the lift test; MuJoCo held 57, docs/benchmarks.md). Neither parry
//! nor rapier clips against a whole polygon, so [`FaceClipping`] does: after parry's
//! manifold, when the polyhedron's face along the contact normal has more than four
//! vertices, the other shape's support feature is clipped against the whole face
//! (Sutherland–Hodgman) and the result, reduced to four points that keep the patch's area,
//! replaces the points. Feature ids follow parry's (face, edge and vertex of each shape),
//! so rapier's warm start matches the points from one step to the next.

use crate::face_clip::{big_face, clip_on};
use graspkit_spatial::{Pose, Vec3};
use parry3d_f64::query::details::{
    NormalConstraints, contact_manifolds_composite_shape_composite_shape,
    contact_manifolds_composite_shape_shape,
};
use parry3d_f64::query::{
    ClosestPoints, Contact, ContactManifold, ContactManifoldsWorkspace, DefaultQueryDispatcher,
    NonlinearRigidMotion, PersistentQueryDispatcher, QueryDispatcher, ShapeCastHit,
    ShapeCastOptions, ShapeDistance, ShapeIntersection, TrackedContact, Unsupported,
};
use parry3d_f64::shape::{Shape, ShapeType};

/// The narrow phase's dispatcher: [`FaceClipping`] first, parry's default for the rest.
pub(crate) fn dispatcher() -> impl PersistentQueryDispatcher<
    rapier3d_f64::geometry::ContactManifoldData,
    rapier3d_f64::geometry::ContactData,
> + 'static {
    FaceClipping.chain(DefaultQueryDispatcher)
}

/// Answers contact-manifold queries that involve a convex polyhedron (or a compound of
/// them), [`Unsupported`] otherwise.
pub(crate) struct FaceClipping;

impl QueryDispatcher for FaceClipping {
    fn intersection_test(
        &self,
        _: &Pose,
        _: &dyn Shape,
        _: &dyn Shape,
    ) -> Result<ShapeIntersection, Unsupported> {
        Err(Unsupported)
    }

    fn distance(
        &self,
        _: &Pose,
        _: &dyn Shape,
        _: &dyn Shape,
    ) -> Result<ShapeDistance, Unsupported> {
        Err(Unsupported)
    }

    fn contact(
        &self,
        _: &Pose,
        _: &dyn Shape,
        _: &dyn Shape,
        _: f64,
    ) -> Result<Option<Contact>, Unsupported> {
        Err(Unsupported)
    }

    fn closest_points(
        &self,
        _: &Pose,
        _: &dyn Shape,
        _: &dyn Shape,
        _: f64,
    ) -> Result<ClosestPoints, Unsupported> {
        Err(Unsupported)
    }

    fn cast_shapes(
        &self,
        _: &Pose,
        _: Vec3,
        _: &dyn Shape,
        _: &dyn Shape,
        _: ShapeCastOptions,
    ) -> Result<Option<ShapeCastHit>, Unsupported> {
        Err(Unsupported)
    }

    fn cast_shapes_nonlinear(
        &self,
        _: &NonlinearRigidMotion,
        _: &dyn Shape,
        _: &NonlinearRigidMotion,
        _: &dyn Shape,
        _: f64,
        _: f64,
        _: bool,
    ) -> Result<Option<ShapeCastHit>, Unsupported> {
        Err(Unsupported)
    }
}

/// Shapes whose manifolds parry builds its own way (meshes, height fields, voxels).
fn special(s: &dyn Shape) -> bool {
    matches!(
        s.shape_type(),
        ShapeType::TriMesh | ShapeType::HeightField | ShapeType::Voxels
    )
}

impl<M, C> PersistentQueryDispatcher<M, C> for FaceClipping
where
    M: Default + Clone + Send + Sync,
    C: Default + Copy + Send + Sync,
{
    fn contact_manifolds(
        &self,
        pos12: &Pose,
        g1: &dyn Shape,
        g2: &dyn Shape,
        prediction: f64,
        manifolds: &mut Vec<ContactManifold<M, C>>,
        workspace: &mut Option<ContactManifoldsWorkspace>,
    ) -> Result<(), Unsupported> {
        if special(g1) || special(g2) {
            return Err(Unsupported);
        }
        // The compound's parts must come back through this dispatcher, not parry's default.
        let chain = FaceClipping.chain(DefaultQueryDispatcher);
        let compound = |s: &dyn Shape| s.shape_type() == ShapeType::Compound;
        match (compound(g1), compound(g2)) {
            (true, true) => contact_manifolds_composite_shape_composite_shape(
                &chain,
                pos12,
                g1.as_composite_shape().ok_or(Unsupported)?,
                g2.as_composite_shape().ok_or(Unsupported)?,
                prediction,
                manifolds,
                workspace,
            ),
            (true, false) => contact_manifolds_composite_shape_shape(
                &chain,
                pos12,
                g1.as_composite_shape().ok_or(Unsupported)?,
                g2,
                prediction,
                manifolds,
                workspace,
                false,
            ),
            (false, true) => contact_manifolds_composite_shape_shape(
                &chain,
                &pos12.inverse(),
                g2.as_composite_shape().ok_or(Unsupported)?,
                g1,
                prediction,
                manifolds,
                workspace,
                true,
            ),
            (false, false) => {
                if g1.as_convex_polyhedron().is_none() && g2.as_convex_polyhedron().is_none() {
                    return Err(Unsupported);
                }
                if manifolds.is_empty() {
                    manifolds.push(ContactManifold::new());
                }
                return self.contact_manifold_convex_convex(
                    pos12,
                    g1,
                    g2,
                    None,
                    None,
                    prediction,
                    &mut manifolds[0],
                );
            }
        }
        Ok(())
    }

    fn contact_manifold_convex_convex(
        &self,
        pos12: &Pose,
        g1: &dyn Shape,
        g2: &dyn Shape,
        normal_constraints1: Option<&dyn NormalConstraints>,
        normal_constraints2: Option<&dyn NormalConstraints>,
        prediction: f64,
        manifold: &mut ContactManifold<M, C>,
    ) -> Result<(), Unsupported> {
        let (p1, p2) = (g1.as_convex_polyhedron(), g2.as_convex_polyhedron());
        if p1.is_none() && p2.is_none() {
            return Err(Unsupported);
        }
        let old = manifold.points.clone();
        DefaultQueryDispatcher.contact_manifold_convex_convex(
            pos12,
            g1,
            g2,
            normal_constraints1,
            normal_constraints2,
            prediction,
            manifold,
        )?;
        if manifold.points.is_empty()
            || normal_constraints1.is_some()
            || normal_constraints2.is_some()
        {
            return Ok(());
        }
        let (n1, n2) = (manifold.local_n1, manifold.local_n2);
        let face1 = p1.and_then(|p| big_face(p, manifold.points.iter().map(|c| c.fid1), n1));
        let face2 = p2.and_then(|p| big_face(p, manifold.points.iter().map(|c| c.fid2), n2));
        // The points of the face's shape come first unless the face is on shape 2.
        let (clipped, flipped) = match (face1, face2) {
            (Some(face), _) => (
                clip_on(face, g2, &pos12.inverse(), n1, n2, prediction),
                false,
            ),
            (None, Some(face)) => (clip_on(face, g1, pos12, n2, n1, prediction), true),
            (None, None) => (None, false),
        };
        if let Some(points) = clipped.filter(|p| !p.is_empty()) {
            manifold.points.clear();
            for c in points {
                manifold.points.push(TrackedContact::flipped(
                    c.on_face, c.on_other, c.face_id, c.other_id, c.dist, flipped,
                ));
            }
            manifold.match_contacts(&old);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_spatial::Rotation;
    use parry3d_f64::shape::{ConvexPolyhedron, Cuboid};
    use proptest::prelude::*;

    /// A prism along y with regular `n`-gon ends of circumradius `r` at y = ±h/2: its
    /// ends are faces of `n` vertices.
    fn prism(n: usize, r: f64, h: f64) -> ConvexPolyhedron {
        let points: Vec<Vec3> = (0..n)
            .flat_map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                [-h / 2.0, h / 2.0].map(|y| Vec3::new(r * a.cos(), y, r * a.sin()))
            })
            .collect();
        ConvexPolyhedron::from_convex_hull(&points).unwrap()
    }

    /// Contact points on the prism (its frame) with their signed distances.
    type Points = Vec<(Vec3, f64)>;

    /// The robotiq-2f85's pad (22 × 6 × 38 mm).
    fn pad() -> Cuboid {
        Cuboid::new(Vec3::new(0.011, 0.003, 0.019))
    }

    /// The contact points on the prism (its frame) of the pad pressed `depth` into its
    /// +y end, centred at (x, z) of the end and turned `turn` about y.
    fn points_on_end(x: f64, z: f64, turn: f64, depth: f64) -> Points {
        let body = prism(16, 0.03, 0.05);
        let pos12 = Pose::from_parts(
            Vec3::new(x, 0.025 + 0.003 - depth, z),
            Rotation::from_axis_angle(Vec3::Y, turn),
        );
        let mut manifolds: Vec<ContactManifold<(), ()>> = Vec::new();
        dispatcher_for_tests()
            .contact_manifolds(&pos12, &body, &pad(), 0.002, &mut manifolds, &mut None)
            .unwrap();
        manifolds
            .iter()
            .flat_map(|m| m.points.iter().map(|p| (p.local_p1, p.dist)))
            .collect()
    }

    fn dispatcher_for_tests() -> impl PersistentQueryDispatcher<(), ()> {
        FaceClipping.chain(DefaultQueryDispatcher)
    }

    #[test]
    fn a_pad_inside_a_sixteen_gon_face_touches_with_its_four_corners() {
        // Regression: parry alone gives one point here (the face's first four vertices
        // only), so the pad could rock and sink through a prism's end.
        let body = prism(16, 0.03, 0.05);
        let pos12 = Pose::translation(0.0, 0.025 + 0.003 - 0.001, 0.0);
        let mut alone: Vec<ContactManifold<(), ()>> = Vec::new();
        DefaultQueryDispatcher
            .contact_manifolds(&pos12, &body, &pad(), 0.002, &mut alone, &mut None)
            .unwrap();
        assert_eq!(alone[0].points.len(), 1, "parry's own manifold changed");

        let points = points_on_end(0.0, 0.0, 0.0, 0.001);
        assert_eq!(points.len(), 4, "{points:?}");
        for (p, dist) in &points {
            assert!((dist + 0.001).abs() < 1e-9, "depth {dist}");
            assert!((p.y - 0.025).abs() < 1e-9, "not on the face: {p:?}");
            assert!((p.x.abs() - 0.011).abs() < 1e-9 && (p.z.abs() - 0.019).abs() < 1e-9);
        }
    }

    #[test]
    fn a_pad_over_the_rim_touches_only_the_face() {
        // Half the pad beyond the end's edge along +x: the points stay on the face, and
        // span the overlap's width along x.
        let points = points_on_end(0.03, 0.0, 0.0, 0.001);
        assert!(points.len() >= 3, "{points:?}");
        let xs: Vec<f64> = points.iter().map(|(p, _)| p.x).collect();
        let max_x = xs.iter().cloned().fold(f64::MIN, f64::max);
        assert!(max_x <= 0.03 + 1e-9, "a point beyond the face: {max_x}");
        assert!(xs.iter().any(|&x| (x - 0.019).abs() < 1e-9), "{xs:?}");
    }

    /// The pad's contact points on the prism pressed 1 mm into its +y end, computed with
    /// the prism as the second shape, and as a part of a compound: in the prism's frame,
    /// with their depths.
    fn points_flipped_and_compound() -> (Points, Points) {
        let body = prism(16, 0.03, 0.05);
        let X_BP = Pose::translation(0.0, 0.025 + 0.003 - 0.001, 0.0);
        let mut flipped: Vec<ContactManifold<(), ()>> = Vec::new();
        dispatcher_for_tests()
            .contact_manifolds(
                &X_BP.inverse(),
                &pad(),
                &body,
                0.002,
                &mut flipped,
                &mut None,
            )
            .unwrap();
        let flipped = flipped
            .iter()
            .flat_map(|m| m.points.iter().map(|p| (p.local_p2, p.dist)))
            .collect();
        // The prism and a second one far away, as a V-HACD decomposition is built.
        let far = Pose::translation(1.0, 0.0, 0.0);
        let compound = parry3d_f64::shape::Compound::new(vec![
            (
                Pose::IDENTITY,
                parry3d_f64::shape::SharedShape::new(body.clone()),
            ),
            (far, parry3d_f64::shape::SharedShape::new(body)),
        ]);
        let mut parts: Vec<ContactManifold<(), ()>> = Vec::new();
        let mut workspace = None;
        dispatcher_for_tests()
            .contact_manifolds(&X_BP, &compound, &pad(), 0.002, &mut parts, &mut workspace)
            .unwrap();
        let parts = parts
            .iter()
            .flat_map(|m| m.points.iter().map(|p| (p.local_p1, p.dist)))
            .collect();
        (flipped, parts)
    }

    #[test]
    fn the_face_is_clipped_whole_when_it_is_the_second_shape_or_in_a_compound() {
        let (flipped, parts) = points_flipped_and_compound();
        for (name, points) in [("second shape", flipped), ("compound part", parts)] {
            assert_eq!(points.len(), 4, "{name}: {points:?}");
            for (p, dist) in &points {
                assert!((dist + 0.001).abs() < 1e-9, "{name}: depth {dist}");
                assert!((p.y - 0.025).abs() < 1e-9, "{name}: off the face: {p:?}");
                assert!((p.x.abs() - 0.011).abs() < 1e-9 && (p.z.abs() - 0.019).abs() < 1e-9);
            }
        }
    }

    proptest! {
        /// Flat on the end, centred anywhere within 1 mm of its inscribed circle (so that
        /// the end, not a side, is the shallowest way out) and turned any way, the pad's
        /// points lie on the face, inside the pad, at the pressed depth; all four corners
        /// when the pad lies within the face.
        #[test]
        fn the_points_lie_in_both_the_face_and_the_pad(
            x in -0.02f64..0.02, z in -0.02f64..0.02, turn in 0.0f64..std::f64::consts::PI,
        ) {
            let points = points_on_end(x, z, turn, 0.001);
            let (s, c) = turn.sin_cos();
            for (p, dist) in &points {
                prop_assert!((dist + 0.001).abs() < 1e-9);
                // Inside the 16-gon (its apothem bounds every direction from inside).
                prop_assert!(p.x.hypot(p.z) <= 0.03 + 1e-9);
                // Inside the pad: its frame is turned by `turn` about y.
                let (dx, dz) = (p.x - x, p.z - z);
                let (u, w) = (c * dx - s * dz, s * dx + c * dz);
                prop_assert!(u.abs() <= 0.011 + 1e-9 && w.abs() <= 0.019 + 1e-9, "{u} {w}");
            }
            if x.hypot(z) + 0.0219 < 0.03 * (std::f64::consts::PI / 16.0).cos() {
                prop_assert_eq!(points.len(), 4);
            }
        }
    }
}
