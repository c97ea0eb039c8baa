//! Errors in a gripper description.

/// A gripper description is inconsistent. Names the gripper (or file), the element (link,
/// joint, contact set) and the problem; a link mesh that could not be read is kept as the
/// cause.
#[derive(Debug, thiserror::Error)]
#[error("{source_name}: {element}: {message}")]
pub struct GripperError {
    pub source_name: String,
    pub element: String,
    pub message: String,
    #[source]
    pub cause: Option<Box<graspkit_geometry::MeshError>>,
}

impl GripperError {
    /// `source`'s `element` is wrong: `message` says how (for generators of descriptions,
    /// such as the design crate's modular grippers, as for files).
    pub fn new(source: &str, element: impl Into<String>, message: impl Into<String>) -> Self {
        GripperError {
            source_name: source.to_string(),
            element: element.into(),
            message: message.into(),
            cause: None,
        }
    }

    /// A link's mesh could not be had: the message is the mesh error's, kept as the cause.
    pub(crate) fn mesh(
        source: &str,
        element: impl Into<String>,
        cause: graspkit_geometry::MeshError,
    ) -> Self {
        GripperError {
            message: cause.to_string(),
            cause: Some(Box::new(cause)),
            ..GripperError::new(source, element, "")
        }
    }
}
