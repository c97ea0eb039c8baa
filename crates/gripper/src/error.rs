//! Errors in a gripper description.

/// A gripper description is inconsistent. Names the gripper (or file), the element (link,
/// joint, contact set) and the problem.
#[derive(Debug, thiserror::Error)]
#[error("{source_name}: {element}: {message}")]
pub struct GripperError {
    pub source_name: String,
    pub element: String,
    pub message: String,
}

impl GripperError {
    pub(crate) fn new(
        source: &str,
        element: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        GripperError {
            source_name: source.to_string(),
            element: element.into(),
            message: message.into(),
        }
    }
}
