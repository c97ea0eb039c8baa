//! Resolving a gripper (a built-in name, or a URDF with its sidecar) and describing it.

use crate::error::{Error, Result};
use graspkit_design::modular::{ModularDescription, modular};
use graspkit_gripper::{Gripper, builtin};
use graspkit_spatial::{PoseJson, Xyz};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Which gripper a request means: a built-in name (`graspkit gripper list`) or the path of
/// a `.urdf` file, with its grasp-metadata sidecar (default: the URDF's path with `.yaml`).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripperRef {
    pub name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sidecar: Option<PathBuf>,
}

impl GripperRef {
    /// A built-in gripper, or a URDF whose sidecar sits beside it.
    pub fn named(name: &str) -> GripperRef {
        GripperRef {
            name: name.to_string(),
            sidecar: None,
        }
    }
}

/// Names of the built-in grippers: the embedded assets and the generated `modular`.
pub const BUILTIN_NAMES: &[&str] = &[
    "robotiq-2f85",
    "panda-hand",
    "barrett",
    "velvet",
    "modular",
    "bop",
    "frog",
];

/// A built-in gripper by name: an embedded asset, or `modular` (two opposing fingers of
/// two Y1 modules, from the design crate's generator).
pub fn builtin_gripper(name: &str) -> Option<Gripper> {
    match name {
        "modular" => modular(&ModularDescription::default_pair()).ok(),
        _ => builtin::builtin(name),
    }
}

/// Loads the gripper `r` names; an unknown name lists the built-in ones.
pub fn resolve_gripper(r: &GripperRef) -> Result<Gripper> {
    if let Some(g) = builtin_gripper(&r.name) {
        return Ok(g);
    }
    let path = Path::new(&r.name);
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
    {
        let sidecar = r
            .sidecar
            .clone()
            .unwrap_or_else(|| path.with_extension("yaml"));
        return Ok(graspkit_gripper::urdf::load_gripper_files(
            path,
            &sidecar,
            &[],
        )?);
    }
    Err(Error::bad_input(format!(
        "unknown gripper '{}': built-in grippers are {}, or give a .urdf file (with --sidecar)",
        r.name,
        BUILTIN_NAMES.join(", ")
    )))
}

/// One line of `graspkit gripper list`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GripperSummary {
    pub name: String,
    pub links: usize,
    pub joints: usize,
    pub actuated: usize,
    pub eigengrasps: usize,
}

impl GripperSummary {
    pub fn of(g: &Gripper) -> GripperSummary {
        GripperSummary {
            name: g.name().to_string(),
            links: g.links().len(),
            joints: g.joints().len(),
            actuated: g.actuated_joints().count(),
            eigengrasps: g.eigengrasps().basis.len(),
        }
    }
}

/// The built-in grippers, in [`BUILTIN_NAMES`] order.
pub fn builtin_grippers() -> Vec<GripperSummary> {
    BUILTIN_NAMES
        .iter()
        .filter_map(|n| builtin_gripper(n))
        .map(|g| GripperSummary::of(&g))
        .collect()
}

/// A gripper's model as `graspkit gripper show` prints it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GripperDescription {
    pub name: String,
    /// The grasp frame G in the mount frame E.
    pub X_EG: PoseJson,
    pub links: Vec<LinkDescription>,
    pub joints: Vec<JointDescription>,
    pub eigengrasps: EigengraspDescription,
    pub contact_sets: Vec<ContactSetDescription>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LinkDescription {
    pub name: String,
    pub collision_shapes: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointDescription {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub parent: String,
    pub child: String,
    /// In the joint frame.
    pub axis: Xyz,
    /// Radians or metres.
    pub lower: f64,
    pub upper: f64,
    pub mimic: Option<MimicDescription>,
    pub closing_velocity: f64,
    /// N or N·m.
    pub effort: Option<f64>,
    pub spring: Option<SpringDescription>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MimicDescription {
    pub joint: String,
    pub multiplier: f64,
    pub offset: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpringDescription {
    /// N·m/rad or N/m.
    pub stiffness: f64,
    pub rest: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EigengraspDescription {
    pub mean: Vec<f64>,
    pub basis: Vec<Vec<f64>>,
    pub bounds: Vec<(f64, f64)>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactSetDescription {
    pub name: String,
    pub contacts: usize,
}

impl GripperDescription {
    pub fn of(g: &Gripper) -> GripperDescription {
        GripperDescription {
            name: g.name().to_string(),
            X_EG: g.X_EG().into(),
            links: g
                .links()
                .iter()
                .map(|l| LinkDescription {
                    name: l.name.clone(),
                    collision_shapes: l.collision.len(),
                })
                .collect(),
            joints: g
                .joints()
                .iter()
                .map(|j| JointDescription {
                    name: j.name.clone(),
                    kind: j.kind.as_str(),
                    parent: g.links()[j.parent].name.clone(),
                    child: g.links()[j.child].name.clone(),
                    axis: j.axis.into(),
                    lower: j.lower,
                    upper: j.upper,
                    mimic: j.mimic.map(|m| MimicDescription {
                        joint: g.joints()[m.joint].name.clone(),
                        multiplier: m.multiplier,
                        offset: m.offset,
                    }),
                    closing_velocity: j.closing_velocity,
                    effort: j.effort,
                    spring: j.spring.map(|s| SpringDescription {
                        stiffness: s.stiffness,
                        rest: s.rest,
                    }),
                })
                .collect(),
            eigengrasps: EigengraspDescription {
                mean: g.eigengrasps().mean.clone(),
                basis: g.eigengrasps().basis.clone(),
                bounds: g.eigengrasps().bounds.clone(),
            },
            contact_sets: g
                .contact_sets()
                .iter()
                .map(|s| ContactSetDescription {
                    name: s.name.clone(),
                    contacts: s.contacts.len(),
                })
                .collect(),
        }
    }
}

/// The files `export_gripper` wrote.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExportedGripper {
    pub urdf: PathBuf,
    pub sidecar: PathBuf,
}

/// Writes the gripper `r` names as URDF + sidecar + meshes into `dir` (created if missing).
pub fn export_gripper(r: &GripperRef, dir: &Path) -> Result<ExportedGripper> {
    let g = resolve_gripper(r)?;
    write_gripper(&g, dir)
}

/// Writes `g` as URDF + sidecar + meshes into `dir`.
pub fn write_gripper(g: &Gripper, dir: &Path) -> Result<ExportedGripper> {
    let urdf = graspkit_gripper::export::export_gripper(g, dir)?;
    Ok(ExportedGripper {
        sidecar: urdf.with_extension("yaml"),
        urdf,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;

    #[test]
    fn built_in_names_resolve_and_unknown_ones_list_them() {
        let assets: Vec<&str> = BUILTIN_NAMES
            .iter()
            .copied()
            .filter(|n| *n != "modular")
            .collect();
        assert_eq!(assets, builtin::NAMES, "every asset is offered, in order");
        assert_eq!(builtin_grippers().len(), BUILTIN_NAMES.len());
        for (name, s) in BUILTIN_NAMES.iter().zip(builtin_grippers()) {
            let Ok(g) = resolve_gripper(&GripperRef::named(name)) else {
                panic!("{name} did not resolve")
            };
            assert_eq!(GripperSummary::of(&g), s);
        }
        let Err(e) = resolve_gripper(&GripperRef::named("hand-of-god")) else {
            panic!("an unknown name resolved")
        };
        assert_eq!(e.kind(), ErrorKind::BadInput);
        assert!(e.to_string().contains("robotiq-2f85, panda-hand"), "{e}");
    }

    #[test]
    fn a_missing_urdf_is_bad_input_naming_the_file() {
        let Err(e) = resolve_gripper(&GripperRef::named("/nonexistent/hand.urdf")) else {
            panic!("a missing URDF resolved")
        };
        assert_eq!(e.kind(), ErrorKind::BadInput);
        assert!(e.to_string().contains("/nonexistent/hand.urdf"), "{e}");
    }
}
