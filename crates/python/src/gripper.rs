//! `graspkit.Gripper`: a hand model, built in or from a URDF with its sidecar.

use crate::convert::Report;
use crate::errors::{IntoPy, input};
use graspkit::GripperRef;
use graspkit::gripper::{BUILTIN_NAMES, GripperDescription, export_gripper, resolve_gripper};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;

/// A gripper: links, joints (radians or metres), the grasp frame G, eigengrasps and
/// contact sets. Immutable.
#[pyclass(module = "graspkit", frozen, name = "Gripper")]
pub struct PyGripper {
    pub gripper: Arc<graspkit::Gripper>,
    /// How the use cases name it (they resolve it again: built-ins cost nothing).
    pub reference: GripperRef,
}

impl PyGripper {
    fn resolve(reference: GripperRef) -> PyResult<PyGripper> {
        let gripper = Arc::new(resolve_gripper(&reference).py_err()?);
        Ok(PyGripper { gripper, reference })
    }
}

/// A gripper argument: a `Gripper`, or a name / URDF path resolved as `Gripper.load` does.
pub fn gripper_arg(obj: &Bound<'_, PyAny>) -> PyResult<PyGripper> {
    if let Ok(g) = obj.cast::<PyGripper>() {
        let g = g.get();
        return Ok(PyGripper {
            gripper: g.gripper.clone(),
            reference: g.reference.clone(),
        });
    }
    match obj.extract::<String>() {
        Ok(name) => PyGripper::resolve(GripperRef::named(&name)),
        Err(_) => Err(input("gripper: expected a graspkit.Gripper or a name")),
    }
}

#[pymethods]
impl PyGripper {
    /// A built-in gripper by name (`Gripper.builtin_names()`).
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<PyGripper> {
        if !BUILTIN_NAMES.contains(&name) {
            return Err(input(format!(
                "unknown gripper '{name}': built-in grippers are {}",
                BUILTIN_NAMES.join(", ")
            )));
        }
        PyGripper::resolve(GripperRef::named(name))
    }

    /// A gripper from a URDF file and its grasp-metadata sidecar (YAML; default: the
    /// URDF's path with `.yaml`).
    #[staticmethod]
    #[pyo3(signature = (path, sidecar = None))]
    fn from_urdf(path: PathBuf, sidecar: Option<PathBuf>) -> PyResult<PyGripper> {
        PyGripper::resolve(GripperRef {
            name: path.display().to_string(),
            sidecar,
        })
    }

    /// A built-in name or a `.urdf` path, as the CLI's `--gripper` takes it.
    #[staticmethod]
    fn load(name: &str) -> PyResult<PyGripper> {
        PyGripper::resolve(GripperRef::named(name))
    }

    /// The built-in grippers' names.
    #[staticmethod]
    fn builtin_names() -> Vec<&'static str> {
        BUILTIN_NAMES.to_vec()
    }

    #[getter]
    fn name(&self) -> &str {
        self.gripper.name()
    }

    /// Joint names, in the order joint arrays use.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.gripper
            .joints()
            .iter()
            .map(|j| j.name.clone())
            .collect()
    }

    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.gripper
            .links()
            .iter()
            .map(|l| l.name.clone())
            .collect()
    }

    /// The open posture: joint values (radians or metres), a float64 array.
    #[getter]
    fn open_joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.gripper.open_posture().into_pyarray(py)
    }

    /// Parallel jaws: the widest opening, metres; None for other hands.
    #[getter]
    fn max_opening(&self) -> Option<f64> {
        self.gripper.max_jaw_opening()
    }

    /// The model as `graspkit gripper show` prints it.
    fn describe(&self, py: Python<'_>) -> PyResult<Report> {
        Report::of(
            py,
            "GripperDescription",
            &GripperDescription::of(&self.gripper),
        )
    }

    /// Writes the gripper as URDF + sidecar + meshes into `folder`; returns the URDF's
    /// path.
    fn export(&self, folder: PathBuf) -> PyResult<String> {
        let written = export_gripper(&self.reference, &folder).py_err()?;
        Ok(written.urdf.display().to_string())
    }

    fn __repr__(&self) -> String {
        format!(
            "Gripper(name={:?}, links={}, joints={})",
            self.gripper.name(),
            self.gripper.links().len(),
            self.gripper.joints().len()
        )
    }
}
