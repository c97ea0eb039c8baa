//! The one error type of the use cases, with a [`ErrorKind`] that front ends map to an exit
//! code or an HTTP status, each in one place (`cli/src/exit.rs`, the service's responses).

use std::fmt;

/// What kind of failure an [`Error`] is; decides the exit code and the HTTP status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A request field, a flag or a file the caller named is wrong or unreadable; the
    /// message names the file, the place in it and the problem.
    BadInput,
    /// Something the request names does not exist (an object in the database, a grasp id).
    NotFound,
    /// A file or database the caller gave is damaged or not what it claims to be.
    CorruptData,
    /// Reading or writing failed for a reason outside the request (disk full, I/O error).
    Io,
    /// A failure the caller could not have prevented (a bug, the database engine failing).
    Internal,
}

/// A failed use case: a sentence for the user, its kind, and the library error behind it.
#[derive(Debug)]
pub struct Error {
    kind: ErrorKind,
    message: String,
    source: Option<Box<dyn std::error::Error + Send + Sync + 'static>>,
}

/// The result of a use case.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An error of `kind` with a complete message and no cause.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Error {
        Error {
            kind,
            message: message.into(),
            source: None,
        }
    }

    /// A bad-input error: `message` says what is wrong and where.
    pub fn bad_input(message: impl Into<String>) -> Error {
        Error::new(ErrorKind::BadInput, message)
    }

    /// An error of `kind` whose message is the cause's, kept as its source.
    pub fn from_source<E>(kind: ErrorKind, source: E) -> Error
    where
        E: std::error::Error + Send + Sync + 'static,
    {
        Error {
            kind,
            message: source.to_string(),
            source: Some(Box::new(source)),
        }
    }

    /// The same error with `context` (a file, a field) in front of its message.
    pub fn context(mut self, context: impl fmt::Display) -> Error {
        self.message = format!("{context}: {}", self.message);
        self
    }

    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for Error {
    /// The whole sentence: the message already holds the cause's text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

/// The kind of a failed read or write of a file the caller named: a missing file, a
/// directory, a permission refused or bad data are the caller's to fix; anything else is
/// the system's.
pub fn io_kind(e: &std::io::Error) -> ErrorKind {
    use std::io::ErrorKind as K;
    match e.kind() {
        K::NotFound
        | K::PermissionDenied
        | K::IsADirectory
        | K::NotADirectory
        | K::InvalidInput
        | K::InvalidData
        | K::AlreadyExists
        | K::ReadOnlyFilesystem
        | K::InvalidFilename => ErrorKind::BadInput,
        _ => ErrorKind::Io,
    }
}

/// Reads a text file the caller named; the error names it.
pub fn read_text(path: &std::path::Path) -> Result<String> {
    graspkit_files::read_to_string(path)
        .map_err(|e| Error::new(io_kind(&e), format!("{}: {e}", path.display())))
}

/// Writes `bytes` to `path` atomically (a synced temporary sibling renamed into place); the
/// error names the file.
pub fn write_file(path: &std::path::Path, bytes: &[u8]) -> Result<()> {
    graspkit_files::write_atomically(path, bytes)
        .map_err(|e| Error::new(io_kind(&e), format!("{}: {e}", path.display())))
}

impl From<graspkit_geometry::MeshError> for Error {
    fn from(e: graspkit_geometry::MeshError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_gripper::GripperError> for Error {
    fn from(e: graspkit_gripper::GripperError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_grasp_file::GraspFileError> for Error {
    fn from(e: graspkit_grasp_file::GraspFileError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_selection::ConfigError> for Error {
    fn from(e: graspkit_selection::ConfigError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_selection::SceneError> for Error {
    fn from(e: graspkit_selection::SceneError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_simulation::SimError> for Error {
    fn from(e: graspkit_simulation::SimError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}

impl From<graspkit_database::DbError> for Error {
    fn from(e: graspkit_database::DbError) -> Error {
        use graspkit_database::DbError as D;
        let kind = match &e {
            D::NoObject { .. } | D::NoGrasp { .. } => ErrorKind::NotFound,
            D::Corrupt { .. } => ErrorKind::CorruptData,
            D::CannotOpen { .. } | D::TooNew { .. } | D::NotThisGrasp { .. } => ErrorKind::BadInput,
            D::Sqlite { .. } => ErrorKind::Internal,
        };
        Error::from_source(kind, e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn context_goes_in_front_and_the_cause_is_kept() {
        let e = Error::from_source(
            ErrorKind::BadInput,
            graspkit_gripper::GripperError {
                source_name: "hand.urdf".into(),
                element: "joint j1".into(),
                message: "lower > upper".into(),
                cause: None,
            },
        )
        .context("--gripper");
        assert_eq!(
            e.to_string(),
            "--gripper: hand.urdf: joint j1: lower > upper"
        );
        assert_eq!(e.kind(), ErrorKind::BadInput);
        let cause = std::error::Error::source(&e).expect("a source");
        assert_eq!(cause.to_string(), "hand.urdf: joint j1: lower > upper");
    }

    #[test]
    fn io_failures_of_named_files_are_bad_input() {
        let missing = read_text(std::path::Path::new("/nonexistent/graspkit/x.yaml"));
        let e = missing.unwrap_err();
        assert_eq!(e.kind(), ErrorKind::BadInput);
        assert!(e.message().starts_with("/nonexistent/graspkit/x.yaml: "));
        let other = std::io::Error::other("disk on fire");
        assert_eq!(io_kind(&other), ErrorKind::Io);
    }
}
