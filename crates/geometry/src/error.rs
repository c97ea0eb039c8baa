//! Errors raised while reading, validating or writing meshes.

/// A mesh could not be read, validated or written. Every variant names the file (or the
/// name given to an in-memory buffer) and says what is wrong in a sentence.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be opened, read or written.
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    /// The bytes do not follow the format; `location` is a line, byte offset or element.
    #[error("{path}: {location}: {message}")]
    Parse {
        path: String,
        location: String,
        message: String,
    },
    /// The file parsed but does not describe a usable mesh (empty, non-finite, bad index).
    #[error("{path}: {message}")]
    Invalid { path: String, message: String },
    /// A query needs a closed (watertight, consistently oriented) mesh.
    #[error("{path}: {message}")]
    NotClosed { path: String, message: String },
}

impl MeshError {
    pub(crate) fn parse(
        path: &str,
        location: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        MeshError::Parse {
            path: path.to_string(),
            location: location.into(),
            message: message.into(),
        }
    }

    /// A mesh that cannot be used, for `path`: what is wrong, in a sentence.
    pub fn invalid(path: &str, message: impl Into<String>) -> Self {
        MeshError::Invalid {
            path: path.to_string(),
            message: message.into(),
        }
    }

    pub(crate) fn io(path: &str, err: &std::io::Error) -> Self {
        MeshError::Io {
            path: path.to_string(),
            message: err.to_string(),
        }
    }
}
