//! The planners by name: which one a gripper gets by default, with what budget.

use crate::error::{Error, ErrorKind, Result};
use crate::plan_request::PlannerSpec;
use graspkit_gripper::Gripper;
use graspkit_planner::Planner;
use graspkit_planner::annealing::Annealing;
use graspkit_planner::antipodal::Antipodal;
use graspkit_planner::normal_constrained::NormalConstrained;
use serde::{Deserialize, Serialize};

/// A grasp planner, by the name grasp files record.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlannerName {
    /// Simulated annealing over eigengrasps and wrist pose (GraspIt!-style).
    Sa,
    /// Surface-normal-constrained search (Velvet Fingers, Algorithm 1).
    Normal,
    /// Antipodal point pairs (parallel jaws only).
    Antipodal,
}

impl PlannerName {
    pub const ALL: [PlannerName; 3] =
        [PlannerName::Sa, PlannerName::Normal, PlannerName::Antipodal];

    pub fn as_str(self) -> &'static str {
        match self {
            PlannerName::Sa => "sa",
            PlannerName::Normal => "normal",
            PlannerName::Antipodal => "antipodal",
        }
    }

    /// The planner called `name`, or an error listing the planners.
    pub fn parse(name: &str) -> Result<PlannerName> {
        PlannerName::ALL
            .into_iter()
            .find(|p| p.as_str() == name)
            .ok_or_else(|| {
                let all: Vec<_> = PlannerName::ALL.iter().map(|p| p.as_str()).collect();
                Error::bad_input(format!(
                    "unknown planner '{name}' (planners: {})",
                    all.join(", ")
                ))
            })
    }

    /// The planner a gripper gets when the request names none: the one its metadata names
    /// (the sidecar's `planner`), else antipodal for a parallel jaw, else SA.
    pub fn default_for(g: &Gripper) -> Result<PlannerName> {
        match &g.planner() {
            Some(name) => PlannerName::parse(name).map_err(|e| e.context(g.name())),
            None if g.max_jaw_opening().is_some() => Ok(PlannerName::Antipodal),
            None => Ok(PlannerName::Sa),
        }
    }

    /// The most restarts run when the request gives none.
    pub fn default_restarts(self) -> u64 {
        // A cap far above what an easy object needs: runs end when they have `--grasps`,
        // at the time limit, or when the grasp set is exhausted (no new distinct grasp in
        // 128 restarts). The caps were 64, 256 and 128, which stopped `--grasps 5000` on
        // the mustard bottle at 97 grasps although 4,742 existed.
        match self {
            PlannerName::Sa => 6_400,
            PlannerName::Normal => 25_600,
            PlannerName::Antipodal => 12_800,
        }
    }

    /// Whether this planner needs a parallel jaw.
    pub fn needs_jaw(self) -> bool {
        self == PlannerName::Antipodal
    }

    /// Whether its search is driven by the virtual contacts' energy.
    pub fn uses_energy(self) -> bool {
        self != PlannerName::Antipodal
    }

    /// The planner with the options of `spec` (its section for this planner).
    pub fn build(self, spec: &PlannerSpec) -> Box<dyn Planner> {
        match self {
            PlannerName::Sa => Box::new(Annealing {
                options: spec.annealing,
            }),
            PlannerName::Normal => Box::new(NormalConstrained {
                options: spec.normal,
            }),
            PlannerName::Antipodal => Box::new(Antipodal {
                options: spec.antipodal,
            }),
        }
    }

    /// Checks this planner's section of `spec`; the error names the field.
    pub fn check_options(self, spec: &PlannerSpec) -> Result<()> {
        let (section, checked) = match self {
            PlannerName::Sa => ("annealing", spec.annealing.check()),
            PlannerName::Normal => ("normal", spec.normal.check()),
            PlannerName::Antipodal => ("antipodal", spec.antipodal.check()),
        };
        checked.map_err(|e| {
            Error::from_source(
                ErrorKind::BadInput,
                e.in_section(&format!("planner.{section}")),
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspkit_gripper::builtin::builtin;

    #[test]
    fn defaults_come_from_the_gripper_not_its_name() {
        let pick = |n: &str| PlannerName::default_for(&builtin(n).unwrap()).unwrap();
        assert_eq!(pick("robotiq-2f85"), PlannerName::Antipodal);
        assert_eq!(pick("panda-hand"), PlannerName::Antipodal);
        assert_eq!(pick("velvet"), PlannerName::Normal);
        assert_eq!(pick("barrett"), PlannerName::Sa);
        // The same hand under another name keeps its planner.
        let renamed = builtin("velvet").unwrap().with_name("my-velvet");
        assert_eq!(
            PlannerName::default_for(&renamed).unwrap(),
            PlannerName::Normal
        );
        let unknown = renamed.with_planner("warp-drive");
        let e = PlannerName::default_for(&unknown).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("my-velvet: unknown planner 'warp-drive'"),
            "{e}"
        );
    }

    #[test]
    fn names_round_trip() {
        for p in PlannerName::ALL {
            assert_eq!(PlannerName::parse(p.as_str()).unwrap(), p);
            assert_eq!(p.build(&PlannerSpec::default()).name(), p.as_str());
        }
    }
}
