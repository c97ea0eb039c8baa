//! What the Velvet-paper examples share: the five study objects.

use graspkit_geometry::{Mesh, MeshFormat, shapes};
use graspkit_spatial::Vec3;

/// The five objects of the clutter study, in metres, each in its own frame: a 70 mm ball,
/// a 50 × 50 × 100 mm box, a 60 × 120 mm cylinder, the built-in ketchup bottle and the
/// bundled irregular mesh (scaled to about 0.16 m across).
pub fn study_meshes() -> Vec<(&'static str, Mesh)> {
    let irregular = graspkit_geometry::parse_mesh(
        include_bytes!("../data/irregular.obj"),
        MeshFormat::Obj,
        "irregular.obj",
    )
    .expect("the bundled mesh")
    .scaled(0.02);
    vec![
        ("ball", shapes::sphere(0.035, 48, 24)),
        ("box", shapes::cuboid(Vec3::new(0.05, 0.05, 0.1))),
        ("cylinder", shapes::cylinder(0.03, 0.12, 48)),
        (
            "bottle",
            graspkit_geometry::household::Household::Ketchup.mesh(),
        ),
        ("irregular", irregular),
    ]
}
