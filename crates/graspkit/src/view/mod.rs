//! The grasp viewer's use cases (`graspkit view`): what the page shows of a grasp
//! database (or one grasp file) and the review it writes back, the posed gripper of a
//! grasp, and recorded runs to replay. The human supervision step of the pipeline paper
//! (§4.1): a person looks at the grasps and removes the unpractical ones.
//!
//! Everything read is what the operator named at start: the database (or the grasp file
//! and its mesh), the mesh folder, URDF grippers and recordings. A client names objects,
//! grasps and recordings only by the names and ids the viewer listed.

mod parts;
mod replay;

/// A grasp's review state (`pending`, `accepted`, `rejected`).
pub use graspkit_database::Review;
pub use parts::{MAX_MESH_BYTES, MeshLookup, MeshView, PartView};
pub use replay::{ReplayListing, ReplayView};

use crate::access::{RequestLimits, ServicePolicy};
use crate::db::{ObjectListing, list, open_db};
use crate::error::{Error, ErrorKind, Result};
use crate::grasp::joint_values;
use crate::mesh::load_mesh;
use crate::object::locate_object_properties;
use graspkit_database::GraspDb;
use graspkit_geometry::Mesh;
use graspkit_grasp_file::{
    GraspFile, GraspRecord, LiftRecord, PlannerRecord, QualityModelRecord, QualityRecord,
};
use graspkit_gripper::Gripper;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_spatial::Pose;
use graspkit_spatial::PoseJson;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// What the viewer shows.
#[derive(Clone, Debug)]
pub enum ViewSource {
    /// A grasp database; reviews are written to it.
    Database(PathBuf),
    /// One grasp file and its object's mesh, read only.
    GraspFile { object: PathBuf, grasps: PathBuf },
    /// No grasps: recordings only.
    Recordings,
}

/// What `graspkit view` was started with.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    pub source: ViewSource,
    /// The folder object meshes are looked up in (see [`MeshLookup`]).
    pub mesh_dir: Option<PathBuf>,
    /// URDF grippers (sidecars beside them) for grasps of grippers not built in.
    pub gripper_urdfs: Vec<PathBuf>,
    /// Recorded runs (`--record run.json`) to replay.
    pub replays: Vec<PathBuf>,
}

/// `GET /api/info`: what the viewer holds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerInfo {
    /// The database or grasp file shown.
    pub source: String,
    /// Whether reviews are saved (a database) or not (a grasp file).
    pub writable: bool,
    pub objects: Vec<ObjectListing>,
    pub replays: Vec<ReplayListing>,
}

/// A stored grasp as the page lists it: what the arrows, the list and its filters need
/// (`id` the database id, `pose` `X_OG`); the contacts and joints come with
/// [`GraspDetail`]. A thousand full records were 2.3 MB of JSON, a third of the page's
/// first paint.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspSummary {
    pub id: i64,
    pub gripper: String,
    pub review: Review,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub review_reason: Option<String>,
    pub pose: PoseJson,
    pub quality: QualityRecord,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy: Option<f64>,
    pub planner: PlannerRecord,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lift: Option<LiftRecord>,
    /// How many contacts.
    pub contacts: usize,
}

impl From<&GraspView> for GraspSummary {
    fn from(g: &GraspView) -> GraspSummary {
        let r = &g.record;
        GraspSummary {
            id: r.id as i64,
            gripper: g.gripper.clone(),
            review: g.review,
            review_reason: g.review_reason.clone(),
            pose: r.pose,
            quality: r.quality,
            energy: r.energy,
            planner: r.planner.clone(),
            lift: r.lift.clone(),
            contacts: r.contacts.len(),
        }
    }
}

/// A stored grasp in full: the grasp file's record (its `id` the database id; pose
/// `X_OG`, contacts in O) with its gripper and review.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspView {
    pub gripper: String,
    pub review: Review,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub review_reason: Option<String>,
    #[serde(flatten)]
    pub record: GraspRecord,
}

/// `GET /api/objects/{object}/grasps`: every grasp of the object, rejected ones too, best
/// epsilon first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObjectGrasps {
    pub object: String,
    /// How many grasps the object has; `grasps` holds the best [`MAX_GRASPS_SHOWN`].
    pub total: usize,
    /// The friction model the grasps were scored with (for the friction cones drawn).
    pub quality_model: Option<QualityModelRecord>,
    pub grasps: Vec<GraspSummary>,
}

/// `GET /api/objects/{object}/mesh`: the object's triangles in O (metres, at the stored
/// scale).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObjectMesh {
    pub object: String,
    pub mesh: MeshView,
    /// The file's content differs from the one imported (SHA-256): grasps may not fit it.
    pub changed_since_import: bool,
}

/// `GET /api/objects/{object}/grasps/{id}`: the grasp in full and its gripper's links at
/// the grasp's joints, posed by `X_OG`, in O (empty, with `gripper_note`, when the viewer
/// does not know the gripper).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspDetail {
    pub grasp: GraspView,
    pub links: Vec<PartView>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gripper_note: Option<String>,
}

/// `POST /api/grasps/{id}/review`: what a review changed (the previous state and reason,
/// for undo).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReviewChange {
    pub id: i64,
    pub review: Review,
    pub reason: Option<String>,
    pub previous: Review,
    pub previous_reason: Option<String>,
}

/// Longest review reason kept (characters).
pub const MAX_REASON_CHARS: usize = 200;

/// Most grasps of one object the page lists (best ε first): 20,000 grasps are 46 MB of
/// JSON and more arrows than one can look at.
pub const MAX_GRASPS_SHOWN: usize = 20_000;

/// The viewer's state: the open database and what was loaded at start.
pub struct Viewer {
    db: Mutex<GraspDb>,
    source: String,
    writable: bool,
    meshes: MeshLookup,
    /// `--object MESH` of a grasp-file viewer, for the file's object.
    given: Option<(String, Arc<Mesh>)>,
    grippers: ServicePolicy,
    replays: Vec<ReplayView>,
}

impl Viewer {
    /// Opens the source and loads the grippers and recordings (errors name the file).
    pub fn open(o: &ViewerOptions) -> Result<Viewer> {
        let grippers = ServicePolicy::new(None, &o.gripper_urdfs, RequestLimits::default())?;
        let (db, source, writable, given, beside) = match &o.source {
            ViewSource::Database(path) => {
                // The viewer shows a database; it never creates one.
                let problem = match std::fs::metadata(path) {
                    Err(_) => Some("no such database file"),
                    Ok(m) if m.is_dir() => Some("a folder, not a database file"),
                    Ok(m) if !m.is_file() => Some("not a regular file"),
                    Ok(_) => None,
                };
                if let Some(problem) = problem {
                    return Err(Error::bad_input(format!(
                        "--db {}: {problem}",
                        path.display()
                    )));
                }
                (
                    open_db(path)?,
                    path.display().to_string(),
                    true,
                    None,
                    path.as_path(),
                )
            }
            ViewSource::GraspFile { object, grasps } => {
                let file = GraspFile::read(grasps)?;
                let mesh = load_mesh(object, file.object.scale)?;
                let mut db = GraspDb::in_memory()?;
                let props = locate_object_properties(grasps, &file);
                db.import(&file, &grasps.display().to_string(), &props, false)?;
                let given = Some((file.object.name.clone(), Arc::new(mesh)));
                (
                    db,
                    grasps.display().to_string(),
                    false,
                    given,
                    grasps.as_path(),
                )
            }
            ViewSource::Recordings => {
                if o.replays.is_empty() {
                    return Err(Error::bad_input(
                        "nothing to show: give --db, --grasps with --object, or --replay",
                    ));
                }
                let db = GraspDb::in_memory()?;
                (db, "recordings".to_string(), false, None, Path::new("."))
            }
        };
        let meshes = MeshLookup::new(o.mesh_dir.as_deref(), beside)?;
        let replays = o
            .replays
            .iter()
            .enumerate()
            .map(|(index, p)| {
                let mut r = ReplayView::load(p, o.mesh_dir.as_deref(), &grippers)?;
                r.listing.index = index;
                Ok(r)
            })
            .collect::<Result<_>>()?;
        Ok(Viewer {
            db: Mutex::new(db),
            source,
            writable,
            meshes,
            given,
            grippers,
            replays,
        })
    }

    fn with_db<T>(&self, f: impl FnOnce(&mut GraspDb) -> Result<T>) -> Result<T> {
        // A panic while holding the lock leaves SQLite consistent (transactions roll
        // back), so the poison flag is ignored.
        let mut db = self.db.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut db)
    }

    pub fn info(&self) -> Result<ViewerInfo> {
        Ok(ViewerInfo {
            source: self.source.clone(),
            writable: self.writable,
            objects: self.with_db(|db| list(db))?,
            replays: self.replays.iter().map(ReplayView::listing).collect(),
        })
    }

    pub fn grasps(&self, object: &str) -> Result<ObjectGrasps> {
        self.with_db(|db| {
            let (stored, total) = db.best_grasps(object, MAX_GRASPS_SHOWN)?;
            let grasps = stored
                .into_iter()
                .map(|s| GraspSummary::from(&GraspView::from(s)))
                .collect();
            Ok(ObjectGrasps {
                object: object.to_string(),
                total,
                quality_model: db.gripper_and_quality_model(object, None)?.1,
                grasps,
            })
        })
    }

    /// The object's mesh at its stored scale (not found: the page draws the grasps alone).
    pub fn mesh(&self, object: &str) -> Result<ObjectMesh> {
        let (mesh, changed) = self.object_mesh(object)?;
        Ok(ObjectMesh {
            object: object.to_string(),
            mesh: MeshView::of(&mesh),
            changed_since_import: changed,
        })
    }

    fn object_mesh(&self, object: &str) -> Result<(Arc<Mesh>, bool)> {
        let (info, hash) = self.with_db(|db| {
            Ok((
                db.object_info(object)?,
                db.object_properties(object)?.mesh_sha256,
            ))
        })?;
        if let Some((name, mesh)) = &self.given
            && *name == object
        {
            return Ok((mesh.clone(), false));
        }
        let (mesh, file) = self.meshes.load(&info.mesh, info.scale)?;
        let changed = match (file, hash) {
            (Some(f), Some(h)) => graspkit_database::sha256_file(&f).is_ok_and(|now| now != h),
            _ => false,
        };
        Ok((Arc::new(mesh), changed))
    }

    /// Grasp `id` of `object` in full, with its gripper posed in O.
    pub fn grasp(&self, object: &str, id: i64) -> Result<GraspDetail> {
        let stored = self.with_db(|db| Ok(db.grasp(object, id)?))?;
        let (links, gripper_note) = match self.grippers.gripper(&stored.gripper) {
            Ok(g) => (posed_links(&g, &stored.record)?, None),
            Err(e) => (
                Vec::new(),
                Some(format!(
                    "{e} (start the viewer with --gripper-urdf to show it)"
                )),
            ),
        };
        Ok(GraspDetail {
            grasp: GraspView::from(stored),
            links,
            gripper_note,
        })
    }

    /// Sets grasp `id`'s review and reason (a database viewer only); returns the state and
    /// reason before, so the page can undo exactly.
    pub fn review(&self, id: i64, review: Review, reason: Option<&str>) -> Result<ReviewChange> {
        let reason = reason.map(str::trim).filter(|r| !r.is_empty());
        if let Some(r) = reason
            && (r.chars().count() > MAX_REASON_CHARS || r.chars().any(char::is_control))
        {
            return Err(Error::bad_input(format!(
                "reason: at most {MAX_REASON_CHARS} characters on one line"
            )));
        }
        if !self.writable {
            return Err(Error::bad_input(format!(
                "{} is a grasp file: reviews are saved in a database (import it with graspkit db import and view the database)",
                self.source
            )));
        }
        self.with_db(|db| {
            let (previous, previous_reason) = db.review_of(id)?;
            db.review(&[id], review, reason)?;
            Ok(ReviewChange {
                id,
                review,
                reason: reason.map(str::to_string),
                previous,
                previous_reason,
            })
        })
    }

    /// Recording `index` (in [`ViewerInfo::replays`] order).
    pub fn replay(&self, index: usize) -> Result<&ReplayView> {
        self.replays.get(index).ok_or_else(|| {
            Error::new(
                ErrorKind::NotFound,
                format!(
                    "no recording {index}: the viewer holds {}",
                    self.replays.len()
                ),
            )
        })
    }
}

/// The links of `g` at `record`'s joints, posed by its `X_OG`, in O.
fn posed_links(g: &Gripper, record: &GraspRecord) -> Result<Vec<PartView>> {
    let what = format!("grasp {}", record.id);
    let X_OG = Pose::try_from(record.pose)
        .map_err(|e| Error::new(ErrorKind::CorruptData, format!("{what}: pose: {e}")))?;
    let q = joint_values(&what, g, &record.joints)?;
    Ok(link_poses_in_object(g, &X_OG, &q)
        .iter()
        .enumerate()
        .filter_map(|(l, X_OL)| {
            let mut part = graspkit_scene::link_part(g, l);
            part.vertices.iter_mut().for_each(|v| *v = *X_OL * *v);
            (!part.triangles.is_empty()).then(|| PartView::from(&part))
        })
        .collect())
}

impl From<graspkit_database::StoredGrasp> for GraspView {
    fn from(s: graspkit_database::StoredGrasp) -> GraspView {
        GraspView {
            gripper: s.gripper,
            review: s.review,
            review_reason: s.review_reason,
            record: s.record,
        }
    }
}
