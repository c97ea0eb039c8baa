//! `graspkit inhand modes`: an object's grasp modes for belt fingers (BOP thesis §3.2.3):
//! which smooth surface each finger touches; no primitive sequence leads between modes.

use super::belted_gripper;
use crate::error::{Error, Result};
use crate::gripper::GripperRef;
use crate::mesh::load_mesh;
use graspkit_geometry::Mesh;
use graspkit_inhand::modes::{ModeOptions, ModeReport, grasp_modes};
use graspkit_inhand::plan::{InHandSpace, PlanSettings};
use serde::{Deserialize, Serialize};
use std::fmt::{self, Display};
use std::path::PathBuf;
use std::time::Duration;

/// Most grasps one request samples.
pub const MAX_MODE_GRASPS: usize = 100_000;
/// Most plans per mode.
pub const MAX_MODE_PLANS: usize = 100;

/// `graspkit inhand modes`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InHandModesRequest {
    /// The object mesh and its scale.
    pub object: PathBuf,
    pub scale: f64,
    pub gripper: GripperRef,
    /// Valid grasps to sample (draws stop at 100 per grasp asked).
    pub grasps: usize,
    /// Plans per mode, from its first grasp to its next ones, to check they connect.
    pub connect: usize,
    /// Budget of each plan, seconds.
    pub plan_time: f64,
    pub seed: u64,
}

impl InHandModesRequest {
    /// `graspkit inhand modes`' defaults: `bop`, 200 grasps, 3 plans per mode of at most
    /// 2 s, seed 0.
    pub fn new(object: impl Into<PathBuf>) -> InHandModesRequest {
        let o = ModeOptions::default();
        InHandModesRequest {
            object: object.into(),
            scale: 1.0,
            gripper: GripperRef::named("bop"),
            grasps: o.grasps,
            connect: o.connect,
            plan_time: o.plan_time.as_secs_f64(),
            seed: o.seed,
        }
    }
}

/// The modes, with the object they are of.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InHandModesReport {
    pub object: PathBuf,
    #[serde(flatten)]
    pub modes: ModeReport,
}

/// `graspkit inhand modes`.
pub fn modes(req: &InHandModesRequest) -> Result<InHandModesReport> {
    check(req)?;
    modes_on(req, &load_mesh(&req.object, req.scale)?)
}

fn check(req: &InHandModesRequest) -> Result<()> {
    if !(1..=MAX_MODE_GRASPS).contains(&req.grasps) {
        return Err(Error::bad_input(format!(
            "grasps must be 1 to {MAX_MODE_GRASPS}, got {}",
            req.grasps
        )));
    }
    if req.connect > MAX_MODE_PLANS {
        return Err(Error::bad_input(format!(
            "connect must be at most {MAX_MODE_PLANS} plans per mode, got {}",
            req.connect
        )));
    }
    if !(req.plan_time.is_finite() && req.plan_time > 0.0 && req.plan_time <= 60.0) {
        return Err(Error::bad_input(format!(
            "plan time must be in (0, 60] seconds, got {:e}",
            req.plan_time
        )));
    }
    Ok(())
}

/// [`modes`] on `mesh` (already at `req.scale`; `req.object` names it).
pub fn modes_on(req: &InHandModesRequest, mesh: &Mesh) -> Result<InHandModesReport> {
    check(req)?;
    let g = belted_gripper(&req.gripper)?;
    let mut space = InHandSpace::new(mesh, &g, PlanSettings::default()).ok_or_else(|| {
        Error::bad_input(format!(
            "{}: no convex hull to find grasps on",
            req.object.display()
        ))
    })?;
    let options = ModeOptions {
        grasps: req.grasps,
        max_draws: req.grasps * 100,
        connect: req.connect,
        plan_time: Duration::from_secs_f64(req.plan_time),
        seed: req.seed,
    };
    Ok(InHandModesReport {
        object: req.object.clone(),
        modes: grasp_modes(&mut space, &options),
    })
}

impl Display for InHandModesReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = &self.modes;
        writeln!(
            f,
            "{}: {} mode{} among {} valid grasps of {} draws ({} hull patches, {} mesh surfaces; edges sharper than {:.0}° split them) in {:.2} s",
            self.object.display(),
            r.modes.len(),
            if r.modes.len() == 1 { "" } else { "s" },
            r.grasps,
            r.draws,
            r.patches,
            r.surfaces,
            r.crease_deg,
            r.seconds
        )?;
        if r.modes.is_empty() {
            writeln!(
                f,
                "no valid grasp: no antipodal pair (normals within 20° of opposite) fits the jaws' opening with both contacts on the belts"
            )?;
        } else {
            writeln!(
                f,
                "  mode   grasps  share  mesh surfaces  plans solved  sides held (normals in O)"
            )?;
        }
        for m in &r.modes {
            writeln!(
                f,
                "{:>6}  {:>7}  {:>4.0}%  {:>13}  {:>10}/{:<2} {} | {}",
                m.label.to_string(),
                m.grasps,
                100.0 * m.share,
                m.surfaces,
                m.plans_solved,
                m.plans_tried,
                side(&m.normals_O[0]),
                side(&m.normals_O[1])
            )?;
        }
        if let Some(c) = r.cross_mode {
            writeln!(
                f,
                "a plan between the two largest modes: {} in {:.3} ms",
                if c.refused {
                    "refused as unreachable"
                } else {
                    "searched"
                },
                c.seconds * 1e3
            )?;
        }
        Ok(())
    }
}

/// A normal as `(x, y, z)` to two decimals, or the axis it is (`+x`, `-z`).
fn side(n: &graspkit_spatial::Xyz) -> String {
    let v = [n.x, n.y, n.z];
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        if (v[k].abs() - 1.0).abs() < 1e-6 {
            return format!("{}{name}", if v[k] > 0.0 { '+' } else { '-' });
        }
    }
    format!("({:.2}, {:.2}, {:.2})", n.x, n.y, n.z)
}
