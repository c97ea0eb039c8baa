//! The FROG soft gripper's models (BOP/FROG thesis, `003`, chapter 4). So far: its flexure
//! joints as linear viscoelastic springs (`flexure`: the Generalized Maxwell model of
//! §4.1.4), torsion-test records (`signal`: the exponential chirp, steps, noise, CSV) and
//! the model's identification from a record (`fit`).

pub mod check;
pub mod fit;
pub mod flexure;
pub mod signal;

pub use check::{StepCheck, relaxation, relaxation_curve, step_check};
pub use fit::{Fit, FitOptions, fit};
pub use flexure::{Branch, MaxwellModel};
pub use signal::{ChirpSpec, TorqueRecord};

/// Why a FROG model or record was refused.
#[derive(Debug, thiserror::Error)]
pub enum FrogError {
    /// A CSV record's line could not be read (1-based line number).
    #[error("{file}:{line}: {message}")]
    Csv {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{file}: only {samples} samples (at least 16 samples needed)")]
    TooShort { file: String, samples: usize },
    /// An option out of range.
    #[error("{0}")]
    Option(String),
}
