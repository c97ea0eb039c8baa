//! What can be wrong with a planning request before it runs.

/// A planning request the planners refuse: an option out of its range, or a contact set
/// the gripper does not have. Both are the caller's input.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PlannerError {
    /// `option` lies outside `range` (both as text, e.g. "between 0 and 1000").
    #[error("{option} must be {range} (got {value})")]
    OutOfRange {
        option: String,
        range: String,
        value: String,
    },
    /// The contact set `set` is not among the gripper's (`known`, in file order).
    #[error("{gripper} has no contact set '{set}' (it has: {})", known.join(", "))]
    UnknownContactSet {
        gripper: String,
        set: String,
        known: Vec<String>,
    },
}

impl PlannerError {
    /// The out-of-range option's name, prefixed with `section.` (a launch file's key).
    pub fn in_section(self, section: &str) -> PlannerError {
        match self {
            PlannerError::OutOfRange {
                option,
                range,
                value,
            } => PlannerError::OutOfRange {
                option: format!("{section}.{option}"),
                range,
                value,
            },
            other => other,
        }
    }
}
