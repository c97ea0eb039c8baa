//! The Velvet paper's planner as `graspkit plan` runs it: ranking by energy, `mixed` as an
//! equal union of the pinch and envelope plans, both minimisers, α kept with each grasp.

use graspkit::plan::plan_prepared;
use graspkit::plan_request::PlanRequest;
use graspkit::{ErrorKind, GraspRecord, GripperRef, PlannerName, Rank};
use graspkit_geometry::shapes;
use graspkit_planner::PlanObject;
use graspkit_planner::normal_constrained::Optimizer;
use graspkit_spatial::Vec3;
use std::sync::LazyLock;

static BOX: LazyLock<PlanObject> =
    LazyLock::new(|| PlanObject::new("box", shapes::cuboid(Vec3::new(0.05, 0.05, 0.1))));

fn request(contacts: &str, grasps: usize) -> PlanRequest {
    let mut req = PlanRequest::new("box.stl", GripperRef::named("velvet"));
    req.planner.contacts = Some(contacts.to_string());
    req.quality.rank = Rank::Energy;
    req.budget.grasps = grasps;
    req.budget.max_restarts = Some(64);
    req
}

fn planned(req: &PlanRequest) -> Vec<GraspRecord> {
    plan_prepared(req, &BOX, &|_| {}).expect("plan").file.grasps
}

/// What identifies a grasp across runs: its pose and pre-shape, to the bit.
fn key(g: &GraspRecord) -> String {
    format!("{:?} {:?}", g.pose, g.pregrasp_joints)
}

#[test]
fn ranking_by_energy_keeps_grasps_without_force_closure_lowest_energy_first() {
    let by_energy = planned(&request("pinch", 200));
    let energies: Vec<f64> = by_energy.iter().map(|g| g.energy.unwrap()).collect();
    assert!(energies.windows(2).all(|w| w[0] <= w[1]), "{energies:?}");
    assert!(energies.iter().all(|&e| e <= 20.0), "E_max is 20");
    let without = by_energy
        .iter()
        .filter(|g| !g.quality.force_closure)
        .count();
    assert!(
        without > by_energy.len() / 2,
        "pinch grasps on a box are mostly not force closure: {without} of {}",
        by_energy.len()
    );
    let mut by_epsilon = request("pinch", 200);
    by_epsilon.quality.rank = Rank::Epsilon;
    let fc = planned(&by_epsilon);
    assert!(fc.iter().all(|g| g.quality.force_closure));
    assert!(
        fc.windows(2)
            .all(|w| w[0].quality.epsilon >= w[1].quality.epsilon)
    );
    assert!(fc.len() < by_energy.len());
}

#[test]
fn mixed_is_the_union_of_equal_pinch_and_envelope_plans() {
    let mixed = planned(&request("mixed", 30));
    let pinch = planned(&request("pinch", 15));
    let envelope = planned(&request("envelope", 15));
    assert_eq!(pinch.len(), 15);
    assert_eq!(envelope.len(), 15);
    let mut want: Vec<String> = pinch.iter().chain(&envelope).map(key).collect();
    let mut got: Vec<String> = mixed.iter().map(key).collect();
    want.sort();
    got.sort();
    assert_eq!(got, want);
    let energies: Vec<f64> = mixed.iter().map(|g| g.energy.unwrap()).collect();
    assert!(
        energies.windows(2).all(|w| w[0] <= w[1]),
        "ranked as one set"
    );
}

#[test]
fn both_minimisers_keep_alpha_and_repeat_with_the_seed() {
    for optimizer in [Optimizer::Annealing, Optimizer::NelderMead] {
        let mut req = request("envelope", 10);
        req.planner.normal.optimizer = optimizer;
        let a = planned(&req);
        assert!(!a.is_empty(), "{optimizer:?}");
        assert_eq!(
            a.iter().map(key).collect::<Vec<_>>(),
            planned(&req).iter().map(key).collect::<Vec<_>>()
        );
        for g in &a {
            let pre = g.pregrasp_joints.as_ref().expect("alpha is stored");
            let alpha = pre["left_proximal_joint"];
            assert!((-0.3..=1.6).contains(&alpha), "{alpha}");
            // Closing starts from the coupled posture at α (the distal joints at α/2) and
            // only closes: every joint ends at or past its pre-shape.
            assert!((pre["left_distal_joint"] - 0.5 * alpha).abs() < 1e-9);
            assert!(g.joints["left_proximal_joint"] >= alpha - 1e-9);
        }
        req.planner.seed = 2;
        assert_ne!(
            a.iter().map(key).collect::<Vec<_>>(),
            planned(&req).iter().map(key).collect::<Vec<_>>(),
            "another seed visits other vertices"
        );
    }
}

#[test]
fn ranking_by_energy_is_refused_where_it_cannot_apply() {
    let mut req = request("pinch", 10);
    req.planner.name = Some(PlannerName::Antipodal);
    req.gripper = GripperRef::named("robotiq-2f85");
    let e = plan_prepared(&req, &BOX, &|_| {}).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadInput);
    assert!(e.message().contains("rank energy needs"), "{}", e.message());
    let mut req = request("pinch", 10);
    req.quality.min_epsilon = 0.01;
    let e = plan_prepared(&req, &BOX, &|_| {}).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadInput);
    assert!(e.message().contains("min_epsilon"), "{}", e.message());
}
