//! Recorded runs for the viewer's replay: a lift test or an in-hand run (`--record
//! run.json`), with the gripper's links and the object's mesh to move along the frames.

use super::parts::{MeshLookup, MeshView, PartView};
use crate::access::ServicePolicy;
use crate::error::{Error, Result};
use crate::trajectory::{Trajectory, TrajectoryFile};
use serde::Serialize;
use std::path::Path;

/// A recording as the page lists it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplayListing {
    /// Position in the viewer's list (`GET /api/replays/{index}`).
    pub index: usize,
    /// The recording's file name.
    pub name: String,
    pub object: String,
    pub gripper: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub verdict: Option<String>,
    pub frames: usize,
    /// Seconds from the first frame to the last.
    pub duration: f64,
}

/// `GET /api/replays/{index}`: the recording with what moves in it. Frame poses are in W
/// (`X_WO`, `X_WL`); the object's mesh is in O and each link's in its frame L.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplayView {
    #[serde(flatten)]
    pub listing: ReplayListing,
    /// None when the object's mesh was not found (`mesh_note` says why).
    pub object_mesh: Option<MeshView>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh_note: Option<String>,
    /// In [`Trajectory::links`] order.
    pub links: Vec<PartView>,
    pub trajectory: Trajectory,
}

impl ReplayView {
    /// Reads the recording `path` and its gripper (a built-in or one of `grippers`); the
    /// object's mesh is looked up in `mesh_dir` or beside the recording.
    pub fn load(
        path: &Path,
        mesh_dir: Option<&Path>,
        grippers: &ServicePolicy,
    ) -> Result<ReplayView> {
        let file = TrajectoryFile::read(path)?;
        let bad = |m: &str| Error::bad_input(format!("{}: {m}", path.display()));
        let Some(trajectory) = file.trajectory else {
            return Err(bad(
                "nothing was recorded (the run stopped at its start); there is nothing to replay",
            ));
        };
        let g = grippers
            .gripper(&file.gripper)
            .map_err(|e| bad(&format!("{e} (give it with --gripper-urdf)")))?;
        let links = trajectory
            .links
            .iter()
            .map(|name| {
                let l = g
                    .links()
                    .iter()
                    .position(|l| l.name == *name)
                    .ok_or_else(|| {
                        bad(&format!(
                            "link '{name}' is not a link of gripper {}",
                            g.name()
                        ))
                    })?;
                Ok(PartView::from(&graspkit_scene::link_part(&g, l)))
            })
            .collect::<Result<Vec<_>>>()?;
        let (object_mesh, mesh_note) =
            match MeshLookup::new(mesh_dir, path).and_then(|m| m.load(&file.object, file.scale)) {
                Ok((mesh, _)) => (Some(MeshView::of(&mesh)), None),
                Err(e) => (None, Some(e.to_string())),
            };
        let frames = trajectory.frames.len();
        let duration = match (trajectory.frames.first(), trajectory.frames.last()) {
            (Some(a), Some(b)) => b.t - a.t,
            _ => 0.0,
        };
        Ok(ReplayView {
            listing: ReplayListing {
                index: 0,
                name: path.file_name().map_or_else(
                    || path.display().to_string(),
                    |n| n.to_string_lossy().into(),
                ),
                object: file.object,
                gripper: file.gripper,
                verdict: file.verdict,
                frames,
                duration,
            },
            object_mesh,
            mesh_note,
            links,
            trajectory,
        })
    }

    pub fn listing(&self) -> ReplayListing {
        self.listing.clone()
    }
}
