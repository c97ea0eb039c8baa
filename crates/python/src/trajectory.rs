//! `graspkit.Trajectory`: a recorded run (`record="run.json"` of the simulating calls) read
//! back as numpy arrays.

use crate::convert::released;
use graspkit::trajectory::TrajectoryFile;
use graspkit::{Pose, PoseJson};
use numpy::ndarray::{Array1, Array3, Array4};
use numpy::{IntoPyArray, PyArray1, PyArray3, PyArray4};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A recorded run: the object's and every link's pose in the world frame W over time.
#[pyclass(module = "graspkit", frozen, name = "Trajectory")]
pub struct PyTrajectory {
    file: TrajectoryFile,
}

/// A checked pose as a row-major 4×4 matrix (the file's poses were checked on reading).
fn matrix(p: &PoseJson) -> [[f64; 4]; 4] {
    let X = Pose::try_from(*p).unwrap_or(Pose::IDENTITY);
    graspkit::pose_to_matrix(&X)
}

impl PyTrajectory {
    fn frames(&self) -> &[graspkit::trajectory::Frame] {
        self.file
            .trajectory
            .as_ref()
            .map_or(&[], |t| t.frames.as_slice())
    }
}

#[pymethods]
impl PyTrajectory {
    /// Reads a `.json` recording (format `graspkit.trajectory/1`); errors name the file
    /// and the field.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyTrajectory> {
        let file = released(py, || TrajectoryFile::read(&path))?;
        Ok(PyTrajectory { file })
    }

    /// The object's file or name, as recorded.
    #[getter]
    fn object(&self) -> &str {
        &self.file.object
    }

    #[getter]
    fn gripper(&self) -> &str {
        &self.file.gripper
    }

    /// A lift test's grasp id, else None.
    #[getter]
    fn grasp_id(&self) -> Option<u64> {
        self.file.grasp_id
    }

    /// A lift test's verdict (`held` or the failure), else None.
    #[getter]
    fn verdict(&self) -> Option<&str> {
        self.file.verdict.as_deref()
    }

    /// Link names, in the order of `X_WL`'s second axis.
    #[getter]
    fn links(&self) -> Vec<String> {
        self.file
            .trajectory
            .as_ref()
            .map_or_else(Vec::new, |t| t.links.clone())
    }

    /// Seconds since the start, (T,) float64.
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from_iter(self.frames().iter().map(|f| f.t)).into_pyarray(py)
    }

    /// The object's pose `X_WO` per frame, (T, 4, 4) float64.
    #[getter]
    #[allow(non_snake_case)] // The monogram name of the pose.
    fn X_WO<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        let frames = self.frames();
        let m: Vec<_> = frames.iter().map(|f| matrix(&f.object)).collect();
        Array3::from_shape_fn((m.len(), 4, 4), |(k, r, c)| m[k][r][c]).into_pyarray(py)
    }

    /// Every link's pose `X_WL` per frame, (T, L, 4, 4) float64, links as `links`.
    #[getter]
    #[allow(non_snake_case)] // The monogram name of the pose.
    fn X_WL<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray4<f64>> {
        let frames = self.frames();
        let links = self.links().len();
        let m: Vec<Vec<_>> = frames
            .iter()
            .map(|f| f.links.iter().map(matrix).collect())
            .collect();
        Array4::from_shape_fn((m.len(), links, 4, 4), |(k, l, r, c)| m[k][l][r][c]).into_pyarray(py)
    }

    /// The number of frames.
    fn __len__(&self) -> usize {
        self.frames().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Trajectory(object={:?}, gripper={:?}, frames={}, links={})",
            self.file.object,
            self.file.gripper,
            self.frames().len(),
            self.links().len()
        )
    }
}
