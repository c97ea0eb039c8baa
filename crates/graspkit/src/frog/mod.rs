//! The FROG gripper's use cases (thesis `003`, chapter 4): its flexures (§4.1.4,
//! [`flexure`]) and its cable-driven grasps (§4.1.2): the contact-free close that
//! calibrates f_nc(p) ([`calibrate`]), and soft and hard grasps in simulation
//! ([`grasp`]).

pub mod calibrate;
pub mod flexure;
pub mod grasp;
pub mod plot;
pub mod pull;
mod text;

use crate::error::{Error, ErrorKind};
pub use calibrate::*;
pub use flexure::*;
pub use grasp::*;
pub use graspkit_frog::{
    Branch, ChirpSpec, Fit, FitOptions, MaxwellModel, StepCheck, TorqueRecord,
};
pub use pull::*;

impl From<graspkit_frog::FrogError> for Error {
    fn from(e: graspkit_frog::FrogError) -> Error {
        Error::from_source(ErrorKind::BadInput, e)
    }
}
