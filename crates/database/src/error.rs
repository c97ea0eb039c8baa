//! What can go wrong with the database, each naming the database file.

/// A database operation that failed, with the database file named.
#[derive(Debug, thiserror::Error)]
pub enum DbError {
    /// The database engine failed (a bug, a full disk, a lock held too long).
    #[error("{path}: {message}")]
    Sqlite { path: String, message: String },
    /// The file is not a graspkit database, or its contents are damaged.
    #[error("{path}: {message}")]
    Corrupt { path: String, message: String },
    /// The file cannot be opened or created (no such folder, no permission).
    #[error("{path}: {message}")]
    CannotOpen { path: String, message: String },
    #[error("{path}: schema version {found} is newer than this graspkit's {supported}")]
    TooNew {
        path: String,
        found: i64,
        supported: i64,
    },
    #[error("{path}: no object '{name}' (objects: {known})")]
    NoObject {
        path: String,
        name: String,
        known: String,
    },
    #[error("{path}: no grasp with id {id}")]
    NoGrasp { path: String, id: i64 },
    /// A grasp named by id is another grasp than the one given (another object, gripper
    /// or pose): its file was not exported from this database.
    #[error(
        "{path}: grasp {id} is {what}; export the grasps from this database first (graspkit db export)"
    )]
    NotThisGrasp { path: String, id: i64, what: String },
}

/// The error for a failed SQLite call: damaged or foreign files and unopenable paths are
/// told apart from engine failures.
pub(crate) fn sql(path: &str, e: rusqlite::Error) -> DbError {
    use rusqlite::ErrorCode as C;
    let (path, message) = (path.to_string(), e.to_string());
    // A value of the wrong type in a column: the file was written by something else.
    if matches!(
        e,
        rusqlite::Error::InvalidColumnType(..)
            | rusqlite::Error::FromSqlConversionFailure(..)
            | rusqlite::Error::IntegralValueOutOfRange(..)
    ) {
        return DbError::Corrupt {
            path,
            message: format!("a stored value has the wrong type: {message}"),
        };
    }
    match e.sqlite_error_code() {
        Some(C::NotADatabase | C::DatabaseCorrupt) => DbError::Corrupt { path, message },
        Some(C::CannotOpen | C::PermissionDenied | C::ReadOnly) => {
            DbError::CannotOpen { path, message }
        }
        _ => DbError::Sqlite { path, message },
    }
}
