use graspkit_simulation::SimObject;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::shape::Cuboid;
fn main() {
    let mesh =
        graspkit_geometry::io::load_mesh("/work/shared/data/objects/robosuite/bread.stl").unwrap();
    let o = SimObject::new(&mesh, None, 1000.0, 400).unwrap();
    println!(
        "hull vertices {} hull_error {}",
        o.hull_vertices, o.hull_error
    );
    if let Some(p) = o.shape.as_convex_polyhedron() {
        println!("faces {} points {}", p.faces().len(), p.points().len());
        for f in p.faces() {
            println!(
                "face normal {:?} nverts {}",
                f.normal, f.num_vertices_or_edges
            );
        }
    }
    let pad = Cuboid::new(Vector::new(0.011, 0.003, 0.019));
    for depth in [0.0005, 0.002, 0.005, 0.01] {
        let pos = Pose::translation(0.0, 0.025 + 0.003 - depth, 0.0);
        let c = parry3d_f64::query::contact(&Pose::IDENTITY, &*o.shape, &pos, &pad, 0.01).unwrap();
        println!("depth {depth}: {:?}", c.map(|c| (c.normal1, c.dist)));
        let mut manifolds = vec![];
        let d = parry3d_f64::query::DefaultQueryDispatcher;
        use parry3d_f64::query::PersistentQueryDispatcher;
        d.contact_manifolds(
            &(Pose::IDENTITY.inverse() * pos),
            &*o.shape,
            &pad,
            0.002,
            &mut manifolds,
            &mut None,
        )
        .unwrap();
        for m in &manifolds {
            let m: &parry3d_f64::query::ContactManifold<(), ()> = m;
            println!(
                "  manifold normal {:?} points {:?}",
                m.local_n1,
                m.points.iter().map(|p| p.dist).collect::<Vec<_>>()
            );
        }
    }
}
