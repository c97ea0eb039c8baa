//! graspkit's errors as Python exceptions: one class per [`graspkit::ErrorKind`], all
//! under `graspkit.GraspkitError`, with the library's message unchanged.

use graspkit::ErrorKind;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    graspkit,
    GraspkitError,
    PyException,
    "Any graspkit failure; the message names the file, the place and the problem."
);
create_exception!(
    graspkit,
    InputError,
    GraspkitError,
    "An argument or a file the caller named is wrong (the CLI's exit code 2)."
);
create_exception!(
    graspkit,
    NotFoundError,
    GraspkitError,
    "Something named does not exist: a file, a gripper, an object in the database."
);
create_exception!(
    graspkit,
    CorruptDataError,
    GraspkitError,
    "A file or database is damaged (it does not hold what its format promises)."
);
create_exception!(
    graspkit,
    GraspkitIOError,
    GraspkitError,
    "Reading or writing failed for a reason outside the input (disk full, permissions)."
);
create_exception!(
    graspkit,
    InternalError,
    GraspkitError,
    "A failure inside graspkit that the caller could not have prevented: a bug to report."
);

/// The exception of `e`'s kind, with its message and causes.
pub fn to_py(e: graspkit::Error) -> PyErr {
    let message = format!("{e}");
    match e.kind() {
        ErrorKind::BadInput => InputError::new_err(message),
        ErrorKind::NotFound => NotFoundError::new_err(message),
        ErrorKind::CorruptData => CorruptDataError::new_err(message),
        ErrorKind::Io => GraspkitIOError::new_err(message),
        ErrorKind::Internal => InternalError::new_err(message),
    }
}

/// A bad argument found while converting Python values (an array of the wrong shape).
pub fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

/// `r` with a graspkit error as its exception.
pub trait IntoPy<T> {
    fn py_err(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for graspkit::Result<T> {
    fn py_err(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("GraspkitError", py.get_type::<GraspkitError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("NotFoundError", py.get_type::<NotFoundError>())?;
    m.add("CorruptDataError", py.get_type::<CorruptDataError>())?;
    m.add("GraspkitIOError", py.get_type::<GraspkitIOError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    Ok(())
}
