//! The grasp database as use cases (`graspkit db import|export|list|review`, `plan --db`):
//! opening it with clear refusals, importing with the object's properties, listing.

use crate::error::{Error, ErrorKind, Result};
use crate::object::locate_object_properties;
use graspkit_database::{
    GraspDb, GripperSummary, ImportReport, ObjectProperties, ObjectSummary, Review,
};
use graspkit_grasp_file::GraspFile;
use serde::Serialize;
use std::path::Path;

/// Opens (or creates) the database at `path`, refusing a directory by name.
pub fn open_db(path: &Path) -> Result<GraspDb> {
    if path.is_dir() {
        return Err(Error::bad_input(format!(
            "{}: is a directory, not a database file",
            path.display()
        )));
    }
    Ok(GraspDb::open(path)?)
}

/// A pool of connections to one database (r2d2): a service's concurrent requests each
/// read on their own connection instead of queueing for one.
pub struct DbPool {
    pool: r2d2::Pool<DbManager>,
    path: String,
}

struct DbManager {
    path: std::path::PathBuf,
}

impl r2d2::ManageConnection for DbManager {
    type Connection = GraspDb;
    type Error = graspkit_database::DbError;

    fn connect(&self) -> std::result::Result<GraspDb, Self::Error> {
        GraspDb::open(&self.path)
    }

    fn is_valid(&self, db: &mut GraspDb) -> std::result::Result<(), Self::Error> {
        db.version().map(|_| ())
    }

    fn has_broken(&self, _: &mut GraspDb) -> bool {
        false
    }
}

impl DbPool {
    /// Opens the database at `path` once (so a bad file fails here, with its own message)
    /// and a pool of up to `connections` (at least 1) more, opened as needed.
    pub fn open(path: &Path, connections: u32) -> Result<DbPool> {
        drop(open_db(path)?);
        let pool = r2d2::Pool::builder()
            .max_size(connections.max(1))
            .min_idle(Some(1))
            .connection_timeout(std::time::Duration::from_secs(10))
            .error_handler(Box::new(r2d2::NopErrorHandler))
            .build(DbManager {
                path: path.to_path_buf(),
            })
            .map_err(|e| Error::new(ErrorKind::Io, format!("{}: {e}", path.display())))?;
        Ok(DbPool {
            pool,
            path: path.display().to_string(),
        })
    }

    /// Runs `f` on a connection of the pool, waiting up to 10 s for a free one.
    pub fn with<T>(&self, f: impl FnOnce(&GraspDb) -> Result<T>) -> Result<T> {
        let db = self.pool.get().map_err(|e| {
            Error::new(
                ErrorKind::Io,
                format!("{}: no database connection: {e}", self.path),
            )
        })?;
        f(&db)
    }
}

/// What an import did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Imported {
    pub object: String,
    pub gripper: String,
    pub imported: u64,
    /// Grasps of the same object and gripper removed first.
    pub replaced: u64,
}

impl From<ImportReport> for Imported {
    fn from(r: ImportReport) -> Imported {
        Imported {
            object: r.object,
            gripper: r.gripper,
            imported: r.imported,
            replaced: r.replaced,
        }
    }
}

/// Imports `file` (recorded as coming from `source`) in one transaction, with what is
/// known of its object.
pub fn import_grasps(
    db: &Path,
    file: &GraspFile,
    source: &str,
    object: &ObjectProperties,
    replace: bool,
) -> Result<Imported> {
    let mut d = open_db(db)?;
    Ok(d.import(file, source, object, replace)?.into())
}

/// `graspkit db import FILE`: reads the grasp file and looks for its mesh (as written,
/// then beside the file) to record the object's hash and mass properties.
pub fn import_file(db: &Path, file: &Path, replace: bool) -> Result<Imported> {
    let f = GraspFile::read(file)?;
    let props = locate_object_properties(file, &f);
    import_grasps(db, &f, &file.display().to_string(), &props, replace)
}

/// An object's grasps (rejected ones left out), for `gripper` or the gripper with most.
pub fn export_grasps(db: &Path, object: &str, gripper: Option<&str>) -> Result<GraspFile> {
    Ok(open_db(db)?.export(object, gripper)?)
}

/// One object of the database (`graspkit db list --json`, `GET /objects`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObjectListing {
    pub name: String,
    pub mesh: String,
    pub mesh_sha256: Option<String>,
    /// kg.
    pub mass: Option<f64>,
    pub grippers: Vec<GripperSummary>,
}

impl From<ObjectSummary> for ObjectListing {
    fn from(o: ObjectSummary) -> ObjectListing {
        ObjectListing {
            name: o.name,
            mesh: o.mesh,
            mesh_sha256: o.mesh_sha256,
            mass: o.mass,
            grippers: o.grippers,
        }
    }
}

/// The objects of an open database with their grasp counts.
pub fn list(db: &GraspDb) -> Result<Vec<ObjectListing>> {
    Ok(db.objects()?.into_iter().map(ObjectListing::from).collect())
}

/// What `graspkit db check` found: a sound file whose every stored grasp reads back.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DbCheck {
    pub objects: usize,
    pub grasps: usize,
}

/// `graspkit db check`: SQLite's structural check (`PRAGMA quick_check`), then every
/// stored grasp read and validated as selection would. The first problem is a
/// corrupt-data error naming it.
pub fn check_db(path: &Path) -> Result<DbCheck> {
    let db = open_db(path)?;
    let problems = db.quick_check()?;
    if !problems.is_empty() {
        let shown: Vec<&str> = problems.iter().take(5).map(String::as_str).collect();
        return Err(Error::new(
            ErrorKind::CorruptData,
            format!(
                "{}: the integrity check found {} problem(s): {}",
                path.display(),
                problems.len(),
                shown.join("; ")
            ),
        ));
    }
    let objects = db.objects()?;
    let mut grasps = 0;
    for o in &objects {
        grasps += db.grasps(&o.name, None, true)?.len();
    }
    Ok(DbCheck {
        objects: objects.len(),
        grasps,
    })
}

/// `graspkit db list`.
pub fn list_objects(db: &Path) -> Result<Vec<ObjectListing>> {
    list(&open_db(db)?)
}

/// `graspkit db review`: sets the review of `ids` (one transaction); returns how many.
pub fn review_grasps(
    db: &Path,
    ids: &[i64],
    review: Review,
    reason: Option<&str>,
) -> Result<usize> {
    Ok(open_db(db)?.review(ids, review, reason)?)
}
