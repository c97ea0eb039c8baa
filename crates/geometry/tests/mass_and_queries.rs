//! Analytic checks of mass properties, queries and sampling on parametric shapes.

use graspkit_geometry::*;
use graspkit_spatial::Vec3;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn props(mesh: &Mesh) -> MassProperties {
    let report = validate(mesh);
    assert!(
        report.watertight && report.orientation_consistent,
        "{report:?}"
    );
    let mut w = vec![];
    let m = mass::mass_properties(mesh, &report, 1.0, &mut w);
    assert_eq!(m.source, MassSource::Mesh);
    m
}

#[test]
fn box_mass_properties_are_exact() {
    let (a, b, c) = (0.1, 0.2, 0.3);
    let m = props(&shapes::cuboid(Vec3::new(a, b, c)));
    let v = a * b * c;
    assert!(rel(m.volume, v) < 1e-12);
    assert!(m.center_of_mass.length() < 1e-15);
    let i = m.inertia;
    assert!(rel(i.x_axis.x, v * (b * b + c * c) / 12.0) < 1e-12);
    assert!(rel(i.y_axis.y, v * (a * a + c * c) / 12.0) < 1e-12);
    assert!(rel(i.z_axis.z, v * (a * a + b * b) / 12.0) < 1e-12);
    assert!(i.x_axis.y.abs() < 1e-15 && i.x_axis.z.abs() < 1e-15 && i.y_axis.z.abs() < 1e-15);
}

#[test]
fn translated_box_keeps_its_inertia_and_moves_its_centre() {
    let t = Vec3::new(0.5, -0.25, 2.0);
    let base = shapes::cuboid(Vec3::new(0.1, 0.2, 0.3));
    let moved = Mesh::new(
        "moved",
        base.vertices().iter().map(|v| *v + t).collect(),
        base.triangles().to_vec(),
    )
    .unwrap();
    let (m0, m1) = (props(&base), props(&moved));
    assert!(m1.center_of_mass.distance(t) < 1e-12);
    assert!(
        (m1.inertia - m0.inertia)
            .abs()
            .to_cols_array()
            .iter()
            .all(|d| *d < 1e-12 * m0.inertia.x_axis.x)
    );
}

#[test]
fn cylinder_matches_the_exact_polygon_prism_and_the_circle() {
    let (r, h, n) = (0.03, 0.1, 64);
    let m = props(&shapes::cylinder(r, h, n));
    let theta = 2.0 * PI / n as f64;
    let area = 0.5 * n as f64 * r * r * theta.sin();
    // Polar second moment of the regular n-gon: n R^4 sin θ (2 + cos θ) / 12.
    let polar = n as f64 * r.powi(4) * theta.sin() * (2.0 + theta.cos()) / 12.0;
    assert!(rel(m.volume, area * h) < 1e-12);
    assert!(m.center_of_mass.length() < 1e-15);
    assert!(rel(m.inertia.z_axis.z, h * polar) < 1e-12);
    assert!(
        rel(
            m.inertia.x_axis.x,
            h * polar / 2.0 + area * h.powi(3) / 12.0
        ) < 1e-12
    );
    // Finely tessellated, it agrees with the analytic circular cylinder to < 1e-6.
    let fine = props(&shapes::cylinder(r, h, 4096));
    let v = PI * r * r * h;
    assert!(rel(fine.volume, v) < 1e-6);
    assert!(rel(fine.inertia.z_axis.z, v * r * r / 2.0) < 1e-6);
    assert!(rel(fine.inertia.x_axis.x, v * (3.0 * r * r + h * h) / 12.0) < 1e-6);
}

#[test]
fn sphere_volume_matches_its_tessellation_and_converges() {
    let r = 0.05;
    let mesh = shapes::sphere(r, 128, 64);
    let m = props(&mesh);
    // Independent tessellated volume: a fan of tetrahedra from the centre.
    let fan: f64 = (0..mesh.triangles().len())
        .map(|t| {
            let [a, b, c] = mesh.corners(t);
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    assert!(rel(m.volume, fan) < 1e-12);
    let exact = 4.0 / 3.0 * PI * r.powi(3);
    let coarse = props(&shapes::sphere(r, 32, 16)).volume;
    let fine = props(&shapes::sphere(r, 1024, 512)).volume;
    assert!(
        fine < exact && coarse < fine,
        "inscribed tessellations grow toward the sphere"
    );
    assert!(rel(fine, exact) < 1e-4);
    let i = props(&shapes::sphere(r, 1024, 512)).inertia;
    assert!(rel(i.x_axis.x, 0.4 * exact * r * r) < 1e-4);
    assert!(rel(i.x_axis.x, i.z_axis.z) < 1e-4);
}

#[test]
fn inward_facing_mesh_is_reported_and_corrected() {
    let flipped = shapes::cuboid(Vec3::splat(0.1)).flipped();
    let report = validate(&flipped);
    let mut w = vec![];
    let m = mass::mass_properties(&flipped, &report, 1000.0, &mut w);
    assert!(rel(m.volume, 1e-3) < 1e-12);
    assert!(m.inertia.x_axis.x > 0.0);
    assert!(w.iter().any(|s| s.contains("inward")));
    let q = MeshQuery::new(&flipped, &report);
    assert!(q.contains(Vec3::ZERO).unwrap());
}

#[test]
fn open_mesh_falls_back_to_its_convex_hull() {
    let closed = shapes::cuboid(Vec3::new(0.1, 0.2, 0.3));
    let open = Mesh::new(
        "open",
        closed.vertices().to_vec(),
        closed.triangles()[2..].to_vec(),
    )
    .unwrap();
    let report = validate(&open);
    assert!(!report.watertight);
    assert_eq!(report.boundary_edges, 4);
    let mut w = vec![];
    let m = mass::mass_properties(&open, &report, 1.0, &mut w);
    assert_eq!(m.source, MassSource::ConvexHull);
    assert!(rel(m.volume, 0.006) < 1e-9);
    assert!(w.iter().any(|s| s.contains("convex hull")));
    assert!(MeshQuery::new(&open, &report).contains(Vec3::ZERO).is_err());
}

#[test]
fn validation_counts_non_manifold_and_misoriented_edges() {
    let b = shapes::cuboid(Vec3::splat(1.0));
    let mut t = b.triangles().to_vec();
    t[0].swap(1, 2);
    let r = validate(&Mesh::new("bad winding", b.vertices().to_vec(), t).unwrap());
    assert!(r.watertight && !r.orientation_consistent);
    // A fin: a third triangle on an existing edge.
    let mut v = b.vertices().to_vec();
    v.push(Vec3::new(0.0, 0.0, 5.0));
    let mut t = b.triangles().to_vec();
    let [a, c, _] = t[0];
    t.push([a, c, 8]);
    let r = validate(&Mesh::new("fin", v, t).unwrap());
    assert_eq!(r.non_manifold_edges, 1);
    assert!(!r.watertight);
}

#[test]
fn units_hint_flags_millimetre_files_and_scale_fixes_it() {
    let mm = shapes::cuboid(Vec3::new(50.0, 80.0, 120.0));
    let r = validate(&mm);
    assert!(r.units_hint.as_deref().unwrap().contains("--scale 0.001"));
    assert!(validate(&mm.scaled(0.001)).units_hint.is_none());
}

#[test]
fn rho_pca_and_bounding_sphere_of_a_box() {
    let b = shapes::cuboid(Vec3::new(0.1, 0.2, 0.4));
    let rho = mass::max_distance(&b, Vec3::ZERO);
    assert!(rel(rho, 0.5 * (0.01f64 + 0.04 + 0.16).sqrt()) < 1e-12);
    let (c, r) = mass::bounding_sphere(&b);
    assert!(b.vertices().iter().all(|v| v.distance(c) <= r + 1e-12));
    assert!(r <= 1.05 * rho);
    let pca = mass::principal_axes(&b);
    assert!(pca.axes[0].z.abs() > 1.0 - 1e-9);
    assert!(pca.axes[1].y.abs() > 1.0 - 1e-9);
    assert!((pca.axes[0].cross(pca.axes[1]) - pca.axes[2]).length() < 1e-12);
    assert!(pca.variances[0] > pca.variances[1] && pca.variances[1] > pca.variances[2]);
}

#[test]
fn closest_point_and_signed_distance_on_a_sphere() {
    let r = 0.05;
    let mesh = shapes::sphere(r, 256, 128);
    let q = MeshQuery::new(&mesh, &validate(&mesh));
    assert!(q.is_closed());
    let p = Vec3::new(0.1, 0.02, -0.03);
    let cp = q.closest_point(p);
    // Facets are ~1.2 mm across; the tessellation sits inside the sphere by at most
    // r(1 - cos(π/128)) ≈ 1.5e-5 m.
    assert!(
        cp.point.distance(p.normalize() * r) < 1.5e-3,
        "{cp:?} vs {:?}",
        p.normalize() * r
    );
    assert!(cp.normal.dot(p.normalize()) > 0.999);
    assert!((cp.distance - (p.length() - r)).abs() < 2e-5);
    assert!(q.signed_distance(p).unwrap() > 0.0);
    assert!(q.closest_point_within(p, 0.01).is_none());
    let near = q
        .closest_point_within(p.normalize() * (r + 1e-4), 1e-3)
        .unwrap();
    assert!((near.distance - q.closest_point(p.normalize() * (r + 1e-4)).distance).abs() < 1e-15);
    assert!((q.signed_distance(Vec3::new(0.0, 0.0, 0.01)).unwrap() + 0.04).abs() < 2e-5);
    assert!(q.contains(Vec3::new(0.01, 0.01, 0.01)).unwrap());
    assert!(!q.contains(Vec3::new(0.06, 0.0, 0.0)).unwrap());
}

#[test]
fn ray_casts_against_a_box() {
    let mesh = shapes::cuboid(Vec3::new(0.2, 0.4, 0.6));
    let q = MeshQuery::new(&mesh, &validate(&mesh));
    let hit = q
        .ray_cast(Vec3::new(-1.0, 0.05, 0.1), Vec3::X, 10.0)
        .unwrap();
    assert!((hit.t - 0.9).abs() < 1e-12);
    assert!((hit.normal - Vec3::NEG_X).length() < 1e-12);
    let hits = q.ray_hits(Vec3::new(-1.0, 0.05, 0.1), Vec3::X, 10.0);
    assert_eq!(hits.len(), 2);
    assert!((hits[1].t - 1.1).abs() < 1e-12);
    assert!((hits[1].normal - Vec3::X).length() < 1e-12);
    assert!(
        q.ray_cast(Vec3::new(-1.0, 5.0, 0.0), Vec3::X, 10.0)
            .is_none()
    );
    assert!(
        q.ray_cast(Vec3::new(-1.0, 0.0, 0.0), Vec3::X, 0.5)
            .is_none()
    );
}

#[test]
fn sampling_is_seeded_on_the_surface_and_area_weighted() {
    let mesh = shapes::cuboid(Vec3::new(0.1, 0.1, 0.4));
    let a = sample_surface(&mesh, 4000, 7);
    assert_eq!(a, sample_surface(&mesh, 4000, 7));
    assert_ne!(a, sample_surface(&mesh, 4000, 8));
    let q = MeshQuery::new(&mesh, &validate(&mesh));
    assert!(a.iter().all(|s| q.closest_point(s.point).distance < 1e-12));
    // Side faces hold 0.16 of 0.18 m² of area.
    let sides = a.iter().filter(|s| s.normal.z.abs() < 0.5).count() as f64 / a.len() as f64;
    assert!((sides - 0.16 / 0.18).abs() < 0.03, "{sides}");
}

/// How far the line through `s.point` along `n` passes from the origin, metres.
fn miss(point: Vec3, n: Vec3) -> f64 {
    point.cross(n).length()
}

#[test]
fn smooth_normals_follow_the_surface_a_mesh_approximates_and_keep_sharp_edges() {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    // A ball of 48 × 24 facets (7.5° apart): the lines along facet normals miss its
    // centre by up to a centimetre, along the interpolated ones by a fraction of a mm.
    let ball = shapes::sphere(0.15, 48, 24);
    let sampler = SurfaceSampler::smooth(&ball, PI / 6.0);
    let (mut flat, mut smooth) = (0.0f64, 0.0f64);
    let (mut flat_sum, mut smooth_sum) = (0.0, 0.0);
    for _ in 0..2000 {
        let s = sampler.sample(&mut rng);
        assert!((s.smooth_normal.length() - 1.0).abs() < 1e-12);
        assert!(s.smooth_normal.dot(s.normal) > 0.99);
        flat = flat.max(miss(s.point, s.normal));
        smooth = smooth.max(miss(s.point, s.smooth_normal));
        flat_sum += miss(s.point, s.normal);
        smooth_sum += miss(s.point, s.smooth_normal);
    }
    // Measured: facets at most 13.6 mm off (6.8 mm on average), smooth 0.40 mm (0.20).
    assert!(flat > 0.01 && flat_sum / 2000.0 > 0.005, "{flat}");
    assert!(smooth < 0.0006 && smooth_sum / 2000.0 < 0.0003, "{smooth}");
    // A box's 90° edges are sharper than the 30° crease: every normal stays its face's.
    let cube = shapes::cuboid(Vec3::new(0.1, 0.2, 0.3));
    let faces = cube.face_normals();
    for (t, corners) in cube.corner_normals(PI / 6.0).iter().enumerate() {
        for n in corners {
            assert!(n.distance(faces[t]) < 1e-12, "{t}: {n:?} vs {:?}", faces[t]);
        }
    }
    // The plain sampler leaves the smooth normal at the face's, on the same points.
    let plain = SurfaceSampler::new(&ball).sample(&mut rand_chacha::ChaCha8Rng::seed_from_u64(4));
    let smoothed = sampler.sample(&mut rand_chacha::ChaCha8Rng::seed_from_u64(4));
    assert_eq!(plain.smooth_normal, plain.normal);
    assert_eq!(
        (plain.point, plain.normal),
        (smoothed.point, smoothed.normal)
    );
}

#[test]
fn every_shape_is_closed_and_round_trips_through_stl_and_obj() {
    let dir = std::env::temp_dir().join(format!("graspkit-shapes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for mesh in [
        shapes::cuboid(Vec3::new(0.05, 0.06, 0.07)),
        shapes::sphere(0.03, 32, 16),
        shapes::cylinder(0.03, 0.1, 48),
        shapes::capsule(0.02, 0.06, 32, 8),
        shapes::bottle(shapes::BottleSize::default(), 48, 8),
    ] {
        let r = validate(&mesh);
        assert!(
            r.watertight && r.orientation_consistent && r.degenerate_triangles == 0,
            "{}",
            mesh.name()
        );
        let v = mass::closed_mesh_integrals(&mesh).0;
        assert!(v > 0.0, "{} faces outward", mesh.name());
        for ext in ["stl", "obj"] {
            let path = dir.join(format!("{}.{ext}", mesh.name()));
            write_mesh(&mesh, &path).unwrap();
            let back = load_mesh(&path).unwrap();
            assert_eq!(back.triangles().len(), mesh.triangles().len());
            assert_eq!(back.vertices().len(), mesh.vertices().len());
            let vb = mass::closed_mesh_integrals(&back).0;
            assert!(rel(vb, v) < 1e-6, "{} {ext}: {vb} vs {v}", mesh.name());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_papers_household_objects_are_closed_solids_of_their_stated_size() {
    use graspkit_geometry::household::Household;
    // (largest extent, smallest extent) in metres, from each variant's documentation.
    let sizes = [
        (0.2, 0.06),
        (0.146, 0.0078),
        (0.22, 0.03),
        (0.14, 0.08),
        (0.1, 0.08),
        (0.12, 0.072),
        (0.3, 0.03),
    ];
    for (h, (big, small)) in Household::ALL.into_iter().zip(sizes) {
        let mesh = h.mesh();
        assert_eq!(Household::from_name(h.name()), Some(h));
        let r = validate(&mesh);
        assert!(
            r.watertight && r.orientation_consistent && r.degenerate_triangles == 0,
            "{}: {r:?}",
            h.name()
        );
        assert!(
            mass::closed_mesh_integrals(&mesh).0 > 0.0,
            "{} faces outward",
            h.name()
        );
        let (lo, hi) = mesh.bounding_box();
        let e = hi - lo;
        assert!(lo.z.abs() < 1e-12, "{} rests on z = 0", h.name());
        assert!((0.5 * (lo.x + hi.x)).abs() < 1e-3 && (0.5 * (lo.y + hi.y)).abs() < 1e-3);
        assert!((e.max_element() - big).abs() < 1e-3, "{}: {e:?}", h.name());
        assert!(
            (e.min_element() - small).abs() < 1e-3,
            "{}: {e:?}",
            h.name()
        );
    }
    assert_eq!(Household::from_name("teapot"), None);
}

#[test]
fn capsule_volume_converges_to_the_analytic_value() {
    let (r, l) = (0.02, 0.06);
    let v = props(&shapes::capsule(r, l, 2048, 512)).volume;
    let exact = PI * r * r * l + 4.0 / 3.0 * PI * r.powi(3);
    assert!(rel(v, exact) < 1e-5);
}

#[test]
fn bottle_bounding_sphere_is_the_minimal_one() {
    let b = shapes::bottle(shapes::BottleSize::default(), 64, 16);
    let (c, r) = mass::bounding_sphere(&b);
    // The minimal sphere passes through the bottom rim and the shoulder-free top is inside.
    let minimal = (0.035f64.powi(2) + 0.115f64.powi(2)).sqrt();
    assert!((r - minimal).abs() < 1e-12, "{r} vs {minimal}");
    assert!(c.distance(Vec3::new(0.0, 0.0, 0.115)) < 1e-12);
}

#[test]
fn a_bent_banana_keeps_its_straight_volume_and_curves_up() {
    let (r, l, bend) = (0.018, 0.18, 1.2);
    let straight = props(&shapes::banana(r, l, 1e-9, 512, 256)).volume;
    let bent_mesh = shapes::banana(r, l, bend, 512, 256);
    // Watertight and outward (props checks), positive volume, the straight spheroid's.
    let bent = props(&bent_mesh);
    let spheroid = 4.0 / 3.0 * PI * r * r * (l / 2.0);
    assert!(rel(straight, spheroid) < 1e-3, "{straight} vs {spheroid}");
    assert!(
        rel(bent.volume, straight) < 1e-4,
        "{} vs {straight}",
        bent.volume
    );
    // The tips lie on the arc: (±R sin(bend/2), 0, R (1 − cos(bend/2))) with R = l / bend.
    let radius = l / bend;
    let tip = Vec3::new(
        radius * (bend / 2.0).sin(),
        0.0,
        radius * (1.0 - (bend / 2.0).cos()),
    );
    let far = |p: Vec3| bent_mesh.vertices().iter().any(|v| v.distance(p) < 1e-9);
    assert!(
        far(tip) && far(Vec3::new(-tip.x, 0.0, tip.z)),
        "tips not on the arc"
    );
    // The centre of mass sits above the midpoint, inside the bend.
    assert!(bent.center_of_mass.z > 0.0 && bent.center_of_mass.x.abs() < 1e-9);
}
