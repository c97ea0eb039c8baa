//! Grasp synthesis: from an object mesh and a gripper to good, distinct grasps.
//!
//! - [`annealing`]: simulated annealing over eigengrasp amplitudes and the wrist pose
//!   (Ciocarlie and Allen's EigenGrasp planner as in GraspIt!; the pipeline paper §3.2);
//! - [`normal_constrained`]: the Velvet Fingers paper's Algorithm 1, approaching along
//!   surface normals;
//! - [`antipodal`]: antipodal point pairs for parallel jaws (the BOP chapter's Algorithm 1,
//!   Dex-Net's sampler);
//! - [`relevance`]: merging near-identical grasps (the pipeline paper §4.1);
//! - [`driver`]: runs any [`Planner`]'s restarts in parallel, deterministically.
//!
//! Frames: O is the object's, G the gripper's grasp frame; poses are `X_OG`.

pub mod annealing;
pub mod antipodal;
mod bounds;
pub mod candidate;
pub mod driver;
pub mod energy;
pub mod error;
pub mod normal_constrained;
pub mod object;
pub mod optimize;
pub mod records;
pub mod relevance;

pub use candidate::Grasp;
pub use driver::{Budget, PlanReport, Progress, SATURATION_WINDOW, StopReason, plan, plan_until};
pub use error::PlannerError;
pub use object::PlanObject;
pub use relevance::{Rank, RelevanceOptions};

use graspkit_gripper::{Gripper, VirtualContact};
use graspkit_mechanics::ObjectFrame;

/// What a planner plans for: the object, the gripper, the quality model and the virtual
/// contacts its energy uses.
pub struct PlanContext<'a> {
    pub object: &'a PlanObject,
    pub gripper: &'a Gripper,
    pub frame: ObjectFrame,
    pub contacts: Vec<VirtualContact>,
}

/// Which of the gripper's virtual contact sets the energy uses.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactChoice {
    /// One named set (`pinch`, `envelope`, ...).
    Set(String),
    /// Every set's contacts in one energy (the Velvet paper's mixed grasps are instead a
    /// union of plans with each set: `graspkit::plan` with `contacts: mixed`).
    All,
}

impl<'a> PlanContext<'a> {
    /// The context, or an error naming the sets the gripper has when `choice` is unknown.
    pub fn new(
        object: &'a PlanObject,
        gripper: &'a Gripper,
        frame: ObjectFrame,
        choice: &ContactChoice,
    ) -> Result<PlanContext<'a>, PlannerError> {
        let contacts: Vec<VirtualContact> = match choice {
            ContactChoice::All => gripper
                .contact_sets()
                .iter()
                .flat_map(|s| s.contacts.iter().copied())
                .collect(),
            ContactChoice::Set(name) => gripper
                .contact_set(name)
                .ok_or_else(|| PlannerError::UnknownContactSet {
                    gripper: gripper.name().to_string(),
                    set: name.clone(),
                    known: gripper
                        .contact_sets()
                        .iter()
                        .map(|s| s.name.clone())
                        .collect(),
                })?
                .contacts
                .clone(),
        };
        Ok(PlanContext {
            object,
            gripper,
            frame,
            contacts,
        })
    }
}

impl PlanContext<'_> {
    /// The chosen virtual contacts in the grasp frame G with the hand fully open (metres):
    /// how far and how deep the hand reaches, for placing starts and sizing searches.
    pub fn open_contacts_in_G(&self) -> Vec<graspkit_spatial::Vec3> {
        let q = self.gripper.open_posture();
        let poses = graspkit_gripper::kinematics::link_poses(self.gripper, &q);
        let X_GE = self.gripper.X_EG().inverse();
        self.contacts
            .iter()
            .map(|c| X_GE * poses[c.link] * c.p_L)
            .collect()
    }
}

/// A grasp planner: independent, seeded restarts, each turning out candidate grasps.
pub trait Planner: Sync {
    /// Short name written into grasp files (`sa`, `normal`, `antipodal`).
    fn name(&self) -> &'static str;
    /// How many distinct restarts exist (the normal planner runs out of surface vertices);
    /// None when unbounded.
    fn restart_limit(&self, ctx: &PlanContext) -> Option<u64> {
        let _ = ctx;
        None
    }
    /// Runs restart `restart` of a plan seeded with `seed`. Must depend only on its
    /// arguments, so that any scheduling of restarts over threads gives the same result.
    fn restart(&self, ctx: &PlanContext, seed: u64, restart: u64) -> RestartOutcome;
}

/// What one restart produced.
#[derive(Clone, Debug, Default)]
pub struct RestartOutcome {
    /// Closed, collision-free grasps touching the object (force closure or not).
    pub grasps: Vec<Grasp>,
    /// Pre-grasp states closed and scored.
    pub candidates: u64,
}

/// The random stream of one restart: ChaCha8 seeded with the plan's seed, on the restart's
/// own stream, so restarts are independent and reproducible in any order.
pub fn restart_rng(seed: u64, restart: u64) -> rand_chacha::ChaCha8Rng {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(restart);
    rng
}
