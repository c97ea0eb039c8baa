//! What the selection tests share: planned Panda-hand grasps of a box.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin;
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::*;
use graspkit_spatial::Vec3;
use std::sync::LazyLock;

/// Forty planned Panda-hand grasps on a 60 × 50 × 120 mm box.
pub static GRASPS: LazyLock<Vec<graspkit_grasp_file::GraspRecord>> = LazyLock::new(|| {
    let g = builtin::builtin("panda-hand").unwrap();
    let object = PlanObject::new("box", shapes::cuboid(Vec3::new(0.05, 0.06, 0.12)));
    let frame = object.frame(0.5, 8);
    let ctx = PlanContext::new(&object, &g, frame, &ContactChoice::All).unwrap();
    let report = plan(
        &Antipodal {
            options: AntipodalOptions::default(),
        },
        &ctx,
        &Budget::new(32, Some(40)),
        1,
        &RelevanceOptions {
            half_turn_symmetric: true,
            ..Default::default()
        },
        &|_| {},
    );
    assert!(report.grasps.len() >= 20, "{}", report.grasps.len());
    records::grasp_file(&object, "box.stl", 1.0, &g, &frame, &report.grasps).grasps
});
