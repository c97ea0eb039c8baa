//! The grasp database: an embedded SQLite store (rusqlite, bundled SQLite) of objects,
//! grippers and grasps, with the human review state the pipeline paper's supervisor
//! sets. Versioned schema with migrations ([`schema`]), write-ahead logging, foreign keys.
//! Every import is one transaction: a run killed mid-import leaves the database exactly
//! as it was. Poses are `X_OG` (grasp frame G in object frame O), metres, unit quaternions.

mod error;
mod read;
mod records;
mod rows;
pub mod schema;
#[doc(hidden)]
pub mod testing;

pub use error::DbError;
use error::sql;
pub use records::{
    GripperSummary, ImportReport, ObjectProperties, ObjectSummary, Review, StoredGrasp,
};

use graspkit_grasp_file::{FORMAT, GraspFile, LiftRecord};
use graspkit_spatial::PoseJson;
use rusqlite::{Connection, OptionalExtension, params};
use std::path::Path;

/// An open grasp database.
pub struct GraspDb {
    conn: Connection,
    path: String,
}

impl GraspDb {
    /// Opens (creating if needed) the database at `path` and brings its schema up to date.
    pub fn open(path: &Path) -> Result<GraspDb, DbError> {
        let name = path.display().to_string();
        // A device or FIFO given as the database would block or be read forever.
        if path.exists() {
            graspkit_files::check_regular(path).map_err(|e| DbError::CannotOpen {
                path: name.clone(),
                message: e.to_string(),
            })?;
        }
        let conn = Connection::open(path).map_err(|e| sql(&name, e))?;
        let mut db = GraspDb { conn, path: name };
        db.configure()?;
        db.migrate()?;
        Ok(db)
    }

    /// An in-memory database (tests, benchmarks).
    pub fn in_memory() -> Result<GraspDb, DbError> {
        let conn = Connection::open_in_memory().map_err(|e| sql(":memory:", e))?;
        let mut db = GraspDb {
            conn,
            path: ":memory:".into(),
        };
        db.configure()?;
        db.migrate()?;
        Ok(db)
    }

    pub(crate) fn err(&self) -> impl Fn(rusqlite::Error) -> DbError + '_ {
        |e| sql(&self.path, e)
    }

    fn configure(&mut self) -> Result<(), DbError> {
        // WAL: readers (a selection service) never block the writer, and a crash loses at
        // most the transaction in flight. NORMAL sync is durable in WAL mode except for
        // the last transactions on power loss, never corrupting.
        self.conn
            .execute_batch(
                "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON; PRAGMA busy_timeout = 5000;",
            )
            .map_err(self.err())
    }

    fn migrate(&mut self) -> Result<(), DbError> {
        schema::migrate(&mut self.conn, &self.path)
    }

    /// The schema version of the open database.
    pub fn version(&self) -> Result<i64, DbError> {
        self.conn
            .query_row("PRAGMA user_version", [], |r| r.get(0))
            .map_err(self.err())
    }

    /// SQLite's `PRAGMA quick_check`: the problems it finds in the file's structure
    /// (pages, indices, NOT NULL and CHECK constraints); empty when the file is sound.
    pub fn quick_check(&self) -> Result<Vec<String>, DbError> {
        let mut stmt = self
            .conn
            .prepare("PRAGMA quick_check")
            .map_err(self.err())?;
        let rows: Vec<String> = stmt
            .query_map([], |r| r.get(0))
            .map_err(self.err())?
            .collect::<rusqlite::Result<_>>()
            .map_err(self.err())?;
        Ok(rows.into_iter().filter(|r| r != "ok").collect())
    }

    /// A number that changes when another connection commits to the database (SQLite's
    /// `PRAGMA data_version`): a reader's cache is valid while it stays the same.
    pub fn data_version(&self) -> Result<i64, DbError> {
        self.conn
            .query_row("PRAGMA data_version", [], |r| r.get(0))
            .map_err(self.err())
    }

    /// Imports a grasp file in one transaction (all of it or nothing). The object is
    /// created or updated (mesh, scale, centre of mass; `mesh_sha256` if given); with
    /// `replace`, the object's grasps for this gripper are removed first. `source` (the
    /// file) is recorded. Grasps keep their order; their file ids are not kept (the
    /// database numbers every grasp itself).
    pub fn import(
        &mut self,
        file: &GraspFile,
        source: &str,
        props: &ObjectProperties,
        replace: bool,
    ) -> Result<ImportReport, DbError> {
        let path = self.path.clone();
        let e = |err| sql(&path, err);
        let tx = self.conn.transaction().map_err(e)?;
        let o = &file.object;
        let object_id = upsert_object(&tx, o, props).map_err(e)?;
        let gripper_id = upsert_gripper(&tx, &file.gripper.name).map_err(e)?;
        let replaced = if replace {
            tx.execute(
                "DELETE FROM grasps WHERE object_id = ?1 AND gripper_id = ?2",
                params![object_id, gripper_id],
            )
            .map_err(e)? as u64
        } else {
            0
        };
        tx.execute(
            "INSERT INTO imports (source, grasps) VALUES (?1, ?2)",
            params![source, file.grasps.len() as i64],
        )
        .map_err(e)?;
        let import_id = tx.last_insert_rowid();
        insert_grasps(&tx, file, [object_id, gripper_id, import_id]).map_err(e)?;
        tx.commit().map_err(e)?;
        Ok(ImportReport {
            object: o.name.clone(),
            gripper: file.gripper.name.clone(),
            imported: file.grasps.len() as u64,
            replaced,
        })
    }

    /// The review of grasp `id` and its reason.
    pub fn review_of(&self, id: i64) -> Result<(Review, Option<String>), DbError> {
        let state: Option<(String, Option<String>)> = self
            .conn
            .query_row(
                "SELECT review, review_reason FROM grasps WHERE id = ?1",
                [id],
                |r| Ok((r.get(0)?, r.get(1)?)),
            )
            .optional()
            .map_err(self.err())?;
        state
            .map(|(s, reason)| (Review::parse(&s), reason))
            .ok_or_else(|| DbError::NoGrasp {
                path: self.path.clone(),
                id,
            })
    }

    /// Sets the review of the grasps `ids` (one transaction; every id must exist).
    pub fn review(
        &mut self,
        ids: &[i64],
        review: Review,
        reason: Option<&str>,
    ) -> Result<usize, DbError> {
        let path = self.path.clone();
        let tx = self.conn.transaction().map_err(|e| sql(&path, e))?;
        for &id in ids {
            let n = tx
                .execute(
                    "UPDATE grasps SET review = ?1, review_reason = ?2 WHERE id = ?3",
                    params![review.as_str(), reason, id],
                )
                .map_err(|e| sql(&path, e))?;
            if n == 0 {
                return Err(DbError::NoGrasp { path, id });
            }
        }
        tx.commit().map_err(|e| sql(&path, e))?;
        Ok(ids.len())
    }

    /// Stores lift-test verdicts on grasps of `object` held by `gripper`, one transaction:
    /// each `(id, pose, lift)` must name a stored grasp of that object and gripper at that
    /// pose (within 1e-9), else nothing is written and the error names the grasp.
    pub fn record_lifts(
        &mut self,
        object: &str,
        gripper: &str,
        lifts: &[(i64, PoseJson, LiftRecord)],
    ) -> Result<usize, DbError> {
        self.object_id(object)?;
        let path = self.path.clone();
        let tx = self.conn.transaction().map_err(|e| sql(&path, e))?;
        for (id, pose, lift) in lifts {
            let stored: Option<(String, String, [f64; 7])> = tx
                .query_row(
                    "SELECT o.name, g.name, s.px, s.py, s.pz, s.qx, s.qy, s.qz, s.qw
                     FROM grasps s JOIN objects o ON o.id = s.object_id
                     JOIN grippers g ON g.id = s.gripper_id WHERE s.id = ?1",
                    [id],
                    |r| {
                        let v = |i| r.get::<_, f64>(i);
                        Ok((
                            r.get(0)?,
                            r.get(1)?,
                            [v(2)?, v(3)?, v(4)?, v(5)?, v(6)?, v(7)?, v(8)?],
                        ))
                    },
                )
                .optional()
                .map_err(|e| sql(&path, e))?;
            let Some((o, g, at)) = stored else {
                return Err(DbError::NoGrasp { path, id: *id });
            };
            let (p, q) = (&pose.position, &pose.orientation);
            let given = [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
            let same_pose = at.iter().zip(given).all(|(a, b)| (a - b).abs() <= 1e-9);
            let what = if o != object || g != gripper {
                Some(format!(
                    "a grasp of '{o}' by '{g}', not of '{object}' by '{gripper}'"
                ))
            } else {
                (!same_pose).then(|| "at another pose".to_string())
            };
            if let Some(what) = what {
                return Err(DbError::NotThisGrasp {
                    path,
                    id: *id,
                    what,
                });
            }
            let json = serde_json::to_string(lift).expect("a lift record serialises");
            tx.execute(
                "UPDATE grasps SET lift = ?1 WHERE id = ?2",
                params![json, id],
            )
            .map_err(|e| sql(&path, e))?;
        }
        tx.commit().map_err(|e| sql(&path, e))?;
        Ok(lifts.len())
    }

    /// The stored properties of `object`.
    pub fn object_properties(&self, object: &str) -> Result<ObjectProperties, DbError> {
        let id = self.object_id(object)?;
        self.conn
            .query_row(
                "SELECT mesh_sha256, volume, density, mass, inertia, mass_source FROM objects WHERE id = ?1",
                [id],
                |r| {
                    let inertia: Option<String> = r.get(4)?;
                    Ok(ObjectProperties {
                        mesh_sha256: r.get(0)?,
                        volume: r.get(1)?,
                        density: r.get(2)?,
                        mass: r.get(3)?,
                        inertia: inertia.and_then(|t| serde_json::from_str(&t).ok()),
                        mass_source: r.get(5)?,
                    })
                },
            )
            .map_err(self.err())
    }

    /// SQLite's own consistency check ("ok" when sound).
    pub fn integrity_check(&self) -> Result<String, DbError> {
        self.conn
            .query_row("PRAGMA integrity_check", [], |r| r.get(0))
            .map_err(self.err())
    }
}

/// Inserts or updates the object's row (known properties are kept when the new ones are
/// unknown); returns its id.
fn upsert_object(
    tx: &rusqlite::Transaction,
    o: &graspkit_grasp_file::ObjectInfo,
    props: &ObjectProperties,
) -> rusqlite::Result<i64> {
    let inertia = props
        .inertia
        .map(|m| serde_json::to_string(&m).expect("an array serialises"));
    tx.execute(
        "INSERT INTO objects (name, mesh, mesh_sha256, scale, com_x, com_y, com_z,
             volume, density, mass, inertia, mass_source)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)
         ON CONFLICT (name) DO UPDATE SET mesh = ?2, mesh_sha256 = COALESCE(?3, mesh_sha256),
             scale = ?4, com_x = ?5, com_y = ?6, com_z = ?7,
             volume = COALESCE(?8, volume), density = COALESCE(?9, density),
             mass = COALESCE(?10, mass), inertia = COALESCE(?11, inertia),
             mass_source = COALESCE(?12, mass_source)",
        params![
            o.name,
            o.mesh,
            props.mesh_sha256,
            o.scale,
            o.center_of_mass.x,
            o.center_of_mass.y,
            o.center_of_mass.z,
            props.volume,
            props.density,
            props.mass,
            inertia,
            props.mass_source
        ],
    )?;
    tx.query_row("SELECT id FROM objects WHERE name = ?1", [&o.name], |r| {
        r.get(0)
    })
}

/// The gripper's id, inserting it when new.
fn upsert_gripper(tx: &rusqlite::Transaction, name: &str) -> rusqlite::Result<i64> {
    tx.execute(
        "INSERT INTO grippers (name) VALUES (?1) ON CONFLICT (name) DO NOTHING",
        [name],
    )?;
    tx.query_row("SELECT id FROM grippers WHERE name = ?1", [name], |r| {
        r.get(0)
    })
}

/// Inserts every grasp of `file` under `[object id, gripper id, import id]`, in order.
fn insert_grasps(
    tx: &rusqlite::Transaction,
    file: &GraspFile,
    [object_id, gripper_id, import_id]: [i64; 3],
) -> rusqlite::Result<()> {
    let qm = file.quality_model.as_ref();
    let mut insert = tx.prepare_cached(
        "INSERT INTO grasps (object_id, gripper_id, px, py, pz, qx, qy, qz, qw, joints,
            width, pregrasp_width, epsilon, volume, force_closure, energy, contacts,
            planner, seed, restart, mu, edges, rho, import_id, pregrasp_joints, lift)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16,
            ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26)",
    )?;
    for g in &file.grasps {
        let p = &g.pose.position;
        let q = &g.pose.orientation;
        // Our own plain maps and vectors always serialise.
        let joints = serde_json::to_string(&g.joints).expect("joints serialise");
        let contacts = serde_json::to_string(&g.contacts).expect("contacts serialise");
        let pregrasp = g
            .pregrasp_joints
            .as_ref()
            .map(|j| serde_json::to_string(j).expect("joints serialise"));
        let lift = g
            .lift
            .as_ref()
            .map(|l| serde_json::to_string(l).expect("a lift record serialises"));
        insert.execute(params![
            object_id,
            gripper_id,
            p.x,
            p.y,
            p.z,
            q.x,
            q.y,
            q.z,
            q.w,
            joints,
            g.width,
            g.pregrasp_width,
            g.quality.epsilon,
            g.quality.volume,
            g.quality.force_closure,
            g.energy,
            contacts,
            g.planner.name,
            // SQLite integers are signed 64-bit: store the bits.
            g.planner.seed as i64,
            g.planner.restart as i64,
            qm.map(|m| m.mu),
            qm.map(|m| m.edges as i64),
            qm.map(|m| m.rho),
            import_id,
            pregrasp,
            lift
        ])?;
    }
    Ok(())
}

/// SHA-256 of a file's bytes, hex: the mesh's content identity.
pub fn sha256_file(path: &Path) -> std::io::Result<String> {
    use sha2::Digest;
    let bytes = graspkit_files::read(path)?;
    let digest = sha2::Sha256::digest(&bytes);
    Ok(digest.iter().map(|b| format!("{b:02x}")).collect())
}
