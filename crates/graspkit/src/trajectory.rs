//! Recorded runs (`--record`): the trajectory file the simulator's use cases write, as
//! JSON (`graspkit.trajectory/1`) or an animated binary glTF, and read back.

use crate::error::{Error, Result, read_text, write_file};
use crate::simulate::SimObjectSpec;
use graspkit_geometry::Mesh;
use graspkit_gripper::Gripper;
pub use graspkit_simulation::record::{Frame, Trajectory};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Refuses a record path that is neither `.json` nor `.glb`.
pub(crate) fn check_record(record: Option<&Path>) -> Result<()> {
    if let Some(p) = record
        && !(is_glb(p)
            || p.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("json")))
    {
        return Err(Error::bad_input(format!(
            "--record {}: trajectories are written as .json or .glb",
            p.display()
        )));
    }
    Ok(())
}

fn is_glb(p: &Path) -> bool {
    p.extension().is_some_and(|e| e.eq_ignore_ascii_case("glb"))
}

/// The format tag of recorded runs.
pub const TRAJECTORY_FORMAT: &str = "graspkit.trajectory/1";

/// A recorded run as written to `.json`: object and link poses over time, in W.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryFile {
    /// [`TRAJECTORY_FORMAT`].
    pub format: String,
    /// The object's file (or name).
    pub object: String,
    /// The factor the file's coordinates were multiplied by (1 when absent).
    #[serde(default = "unit_scale", skip_serializing_if = "is_unit")]
    pub scale: f64,
    pub gripper: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasp_id: Option<u64>,
    /// A lift test's: `held` or how it failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub verdict: Option<String>,
    /// None: the run stopped before anything was recorded (it started penetrating).
    pub trajectory: Option<Trajectory>,
}

impl TrajectoryFile {
    /// A run of `gripper` on `target` with no grasp id or verdict (pull-in, in-hand).
    pub fn run(
        target: &SimObjectSpec,
        gripper: &Gripper,
        trajectory: Option<Trajectory>,
    ) -> TrajectoryFile {
        TrajectoryFile {
            format: TRAJECTORY_FORMAT.to_string(),
            object: target.object.display().to_string(),
            scale: target.scale,
            gripper: gripper.name().to_string(),
            grasp_id: None,
            verdict: None,
            trajectory,
        }
    }

    /// Reads a `.json` recording (`--record run.json`); errors name the file and the
    /// field, a file of another format says what it is.
    pub fn read(path: &Path) -> Result<TrajectoryFile> {
        let text = read_text(path)?;
        let bad = |e: &dyn std::fmt::Display| Error::bad_input(format!("{}: {e}", path.display()));
        let file: TrajectoryFile = serde_json::from_str(&text).map_err(|e| bad(&e))?;
        if file.format != TRAJECTORY_FORMAT {
            return Err(bad(&format_args!(
                "format '{}' is not {TRAJECTORY_FORMAT}",
                file.format
            )));
        }
        if !(file.scale.is_finite() && file.scale > 0.0) {
            return Err(bad(&"scale must be a positive number"));
        }
        if let Some(t) = &file.trajectory {
            check_trajectory(t).map_err(|e| bad(&e))?;
        }
        Ok(file)
    }

    /// Writes the run atomically: an animated binary glTF for `.glb` (the gripper's links
    /// and the object's mesh moving), else this JSON.
    pub fn write(&self, path: &Path, gripper: &Gripper, mesh: &Mesh) -> Result<()> {
        let bytes = if is_glb(path) {
            self.trajectory
                .as_ref()
                .map(|t| t.to_glb(gripper, mesh))
                .unwrap_or_default()
        } else {
            serde_json::to_vec(self)
                .map_err(|e| Error::from_source(crate::ErrorKind::Internal, e))?
        };
        write_file(path, &bytes)
    }
}

fn unit_scale() -> f64 {
    1.0
}

fn is_unit(s: &f64) -> bool {
    *s == 1.0
}

/// A read trajectory's frames: finite, increasing times, one pose per link each.
fn check_trajectory(t: &Trajectory) -> std::result::Result<(), String> {
    let mut last = f64::NEG_INFINITY;
    for (k, f) in t.frames.iter().enumerate() {
        if !(f.t.is_finite() && f.t >= last) {
            return Err(format!(
                "frames[{k}].t: times must be finite and increasing"
            ));
        }
        last = f.t;
        if f.links.len() != t.links.len() {
            return Err(format!(
                "frames[{k}].links: {} poses for {} links",
                f.links.len(),
                t.links.len()
            ));
        }
        let poses = std::iter::once(&f.object).chain(&f.links);
        if let Some(e) = poses
            .filter_map(|p| graspkit_spatial::Pose::try_from(*p).err())
            .next()
        {
            return Err(format!("frames[{k}]: {e}"));
        }
    }
    Ok(())
}
