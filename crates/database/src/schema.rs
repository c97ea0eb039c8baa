//! The versioned schema. `PRAGMA user_version` holds the version; each migration takes the
//! database from version i to i + 1 inside the opening transaction, so a database is
//! always at one version or the next, never in between.

use crate::error::{DbError, sql};

/// Migration i brings the schema from version i to i + 1.
pub const MIGRATIONS: &[&str] = &[
    // 0 → 1: objects, grippers, grasps with review state.
    "
    CREATE TABLE objects (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL UNIQUE,
        mesh TEXT NOT NULL,
        mesh_sha256 TEXT,
        scale REAL NOT NULL,
        com_x REAL NOT NULL, com_y REAL NOT NULL, com_z REAL NOT NULL
    );
    CREATE TABLE grippers (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL UNIQUE
    );
    CREATE TABLE grasps (
        id INTEGER PRIMARY KEY,
        object_id INTEGER NOT NULL REFERENCES objects(id) ON DELETE CASCADE,
        gripper_id INTEGER NOT NULL REFERENCES grippers(id) ON DELETE CASCADE,
        px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL,
        qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL, qw REAL NOT NULL,
        joints TEXT NOT NULL,
        width REAL,
        pregrasp_width REAL,
        epsilon REAL NOT NULL,
        volume REAL NOT NULL,
        force_closure INTEGER NOT NULL,
        energy REAL,
        contacts TEXT NOT NULL,
        planner TEXT NOT NULL,
        seed INTEGER NOT NULL,
        restart INTEGER NOT NULL,
        mu REAL, edges INTEGER, rho REAL,
        review TEXT NOT NULL DEFAULT 'pending'
            CHECK (review IN ('pending', 'accepted', 'rejected')),
        review_reason TEXT,
        import_id INTEGER NOT NULL REFERENCES imports(id)
    );
    CREATE INDEX grasps_by_object ON grasps (object_id, gripper_id, epsilon DESC);
    CREATE TABLE imports (
        id INTEGER PRIMARY KEY,
        source TEXT NOT NULL,
        grasps INTEGER NOT NULL,
        at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
    );
    ",
    // 1 → 2: the object's mass properties (uniform density), when its mesh was at hand.
    "
    ALTER TABLE objects ADD COLUMN volume REAL;
    ALTER TABLE objects ADD COLUMN density REAL;
    ALTER TABLE objects ADD COLUMN mass REAL;
    ALTER TABLE objects ADD COLUMN inertia TEXT;
    ALTER TABLE objects ADD COLUMN mass_source TEXT;
    ",
    // 2 → 3: a hand's pre-grasp posture (JSON joint values by name), for planners that
    // record one.
    "
    ALTER TABLE grasps ADD COLUMN pregrasp_joints TEXT;
    ",
    // 3 → 4: the physics lift test's verdict (JSON: verdict, slip, force, mu), for grasps
    // that were tested.
    "
    ALTER TABLE grasps ADD COLUMN lift TEXT;
    ",
];

/// Every table, column and declared column type as the migrations leave them, read
/// once from an in-memory database built by the migrations themselves (so the check
/// cannot drift from the schema).
fn reference() -> &'static [Table] {
    static REFERENCE: std::sync::OnceLock<Vec<Table>> = std::sync::OnceLock::new();
    REFERENCE.get_or_init(|| {
        // Built from constants: a failure here is a bug in the migrations, caught by
        // every test that opens a database.
        let conn = rusqlite::Connection::open_in_memory().expect("an in-memory database");
        for m in MIGRATIONS {
            conn.execute_batch(m).expect("the migrations run");
        }
        tables(&conn).expect("the schema reads")
    })
}

/// A table's name and its columns with their declared types (upper case).
type Table = (String, Vec<(String, String)>);

/// The tables of `conn`, by name.
fn tables(conn: &rusqlite::Connection) -> rusqlite::Result<Vec<Table>> {
    let mut names = conn.prepare(
        "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name",
    )?;
    let names: Vec<String> = names
        .query_map([], |r| r.get(0))?
        .collect::<rusqlite::Result<_>>()?;
    let mut columns = conn.prepare("SELECT name, upper(type) FROM pragma_table_info(?1)")?;
    names
        .into_iter()
        .map(|t| {
            let cols = columns
                .query_map([&t], |r| Ok((r.get(0)?, r.get(1)?)))?
                .collect::<rusqlite::Result<_>>()?;
            Ok((t, cols))
        })
        .collect()
}

/// The first table, column or column type of the current schema that `conn` lacks or
/// declares otherwise, as a sentence: checked on open, so a foreign or hand-edited file
/// fails there, naming the table, rather than inside a query. Extra tables and columns
/// are allowed.
pub(crate) fn missing_part(conn: &rusqlite::Connection) -> rusqlite::Result<Option<String>> {
    let have = tables(conn)?;
    for (table, columns) in reference() {
        let Some((_, found)) = have.iter().find(|(t, _)| t == table) else {
            return Ok(Some(format!("table '{table}' is missing")));
        };
        for (column, kind) in columns {
            match found.iter().find(|(c, _)| c == column) {
                None => return Ok(Some(format!("table '{table}' has no column '{column}'"))),
                Some((_, k)) if k != kind => {
                    return Ok(Some(format!(
                        "column '{table}.{column}' is declared {k}, not {kind}"
                    )));
                }
                Some(_) => {}
            }
        }
    }
    Ok(None)
}

/// Brings the schema of `conn` (the database at `path`) up to [`VERSION`] and checks its
/// tables.
pub(crate) fn migrate(conn: &mut rusqlite::Connection, path: &str) -> Result<(), DbError> {
    let path = path.to_string();
    // Regression: every open wrote `user_version`, so processes opening one database
    // at once (a service's pool, two `select`s) failed with "database is locked"
    // (a read transaction upgraded to a write is not retried by the busy handler).
    // An up-to-date database is now only read; a migration takes the write lock
    // first (IMMEDIATE, which does wait).
    let current: i64 = conn
        .query_row("PRAGMA user_version", [], |r| r.get(0))
        .map_err(|e| sql(&path, e))?;
    if current == VERSION {
        return check_parts(conn, &path);
    }
    let tx = conn
        .transaction_with_behavior(rusqlite::TransactionBehavior::Immediate)
        .map_err(|e| sql(&path, e))?;
    let version: i64 = tx
        .query_row("PRAGMA user_version", [], |r| r.get(0))
        .map_err(|e| sql(&path, e))?;
    if version > VERSION {
        return Err(DbError::TooNew {
            path,
            found: version,
            supported: VERSION,
        });
    }
    // Regression: a negative version (another tool's, or a damaged file) indexed the
    // migrations with a huge number and panicked.
    let Ok(from) = usize::try_from(version) else {
        return Err(DbError::Corrupt {
            path,
            message: format!("schema version {version} is not one graspkit ever wrote"),
        });
    };
    for m in &MIGRATIONS[from..] {
        tx.execute_batch(m).map_err(|e| sql(&path, e))?;
    }
    tx.pragma_update(None, "user_version", VERSION)
        .map_err(|e| sql(&path, e))?;
    check_parts(&tx, &path)?;
    tx.commit().map_err(|e| sql(&path, e))
}

/// Refuses, as corrupt, a database at `path` missing a part of the current schema.
fn check_parts(conn: &rusqlite::Connection, path: &str) -> Result<(), DbError> {
    match missing_part(conn).map_err(|e| sql(path, e))? {
        Some(problem) => Err(DbError::Corrupt {
            path: path.to_string(),
            message: format!("{problem}: not a graspkit database, or a damaged one"),
        }),
        None => Ok(()),
    }
}

/// The schema version this build writes.
pub const VERSION: i64 = MIGRATIONS.len() as i64;
