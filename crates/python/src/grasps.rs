//! `graspkit.GraspFile`: planned grasps (the `graspkit.grasps/1` file) with their poses,
//! joints and qualities as arrays.

use crate::convert::{Report, pose_stack};
use crate::errors::{IntoPy, input};
use graspkit::{GraspFile, Pose, Syntax};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A grasp file: an object, a gripper, the quality model and the grasps, best first.
#[pyclass(module = "graspkit", frozen, name = "GraspFile")]
pub struct PyGraspFile {
    pub file: GraspFile,
}

fn syntax(name: &str) -> PyResult<Syntax> {
    match name {
        "yaml" => Ok(Syntax::Yaml),
        "json" => Ok(Syntax::Json),
        _ => Err(input(format!(
            "syntax: expected 'yaml' or 'json', got '{name}'"
        ))),
    }
}

/// A grasp-file argument: a `GraspFile`, or the path of one (read and validated).
pub fn grasps_arg(obj: &Bound<'_, PyAny>) -> PyResult<(GraspFile, PathBuf)> {
    if let Ok(f) = obj.cast::<PyGraspFile>() {
        let f = f.get();
        return Ok((
            f.file.clone(),
            PathBuf::from(format!("{} grasps", f.file.object.name)),
        ));
    }
    let path: PathBuf = obj
        .extract()
        .map_err(|_| input("grasps: expected a graspkit.GraspFile or a path"))?;
    let file = GraspFile::read(&path)
        .map_err(graspkit::Error::from)
        .py_err()?;
    Ok((file, path))
}

#[pymethods]
impl PyGraspFile {
    /// Reads and validates a grasp file (YAML or JSON).
    #[staticmethod]
    fn read(path: PathBuf) -> PyResult<PyGraspFile> {
        let file = GraspFile::read(&path)
            .map_err(graspkit::Error::from)
            .py_err()?;
        Ok(PyGraspFile { file })
    }

    /// Parses a grasp file's text; `name` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, name = "grasps"))]
    fn parse(text: &str, name: &str) -> PyResult<PyGraspFile> {
        let file = GraspFile::parse(name, text)
            .map_err(graspkit::Error::from)
            .py_err()?;
        Ok(PyGraspFile { file })
    }

    /// The file's text, `yaml` or `json` (byte-identical to what the CLI writes).
    #[pyo3(signature = (syntax = "yaml"))]
    fn to_text(&self, syntax: &str) -> PyResult<String> {
        Ok(self.file.to_text(self::syntax(syntax)?))
    }

    /// Writes the file atomically; the syntax follows the extension (`.json`, else YAML).
    fn write(&self, path: PathBuf) -> PyResult<()> {
        let s = Syntax::from_path(&path).unwrap_or(Syntax::Yaml);
        graspkit::error::write_file(&path, self.file.to_text(s).as_bytes()).py_err()
    }

    fn __len__(&self) -> usize {
        self.file.grasps.len()
    }

    /// The i-th grasp as a report (id, pose, joints, quality, contacts, planner).
    fn __getitem__(&self, py: Python<'_>, i: isize) -> PyResult<Report> {
        let n = self.file.grasps.len() as isize;
        let k = if i < 0 { i + n } else { i };
        if !(0..n).contains(&k) {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "grasp {i} of {n}"
            )));
        }
        Report::of(py, "GraspRecord", &self.file.grasps[k as usize])
    }

    #[getter]
    fn object_name(&self) -> &str {
        &self.file.object.name
    }

    #[getter]
    fn gripper_name(&self) -> &str {
        &self.file.gripper.name
    }

    /// Grasp ids, (N,) uint64.
    #[getter]
    fn ids<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        let v: Vec<u64> = self.file.grasps.iter().map(|g| g.id).collect();
        v.into_pyarray(py)
    }

    /// `X_OG` of every grasp: the grasp frame G in the object frame O, an (N, 4, 4)
    /// float64 array of homogeneous matrices (metres).
    #[getter]
    fn poses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let mut poses = Vec::with_capacity(self.file.grasps.len());
        for g in &self.file.grasps {
            poses.push(
                Pose::try_from(g.pose).map_err(|e| input(format!("grasp {}: pose.{e}", g.id)))?,
            );
        }
        Ok(pose_stack(py, &poses))
    }

    /// Ferrari–Canny epsilon per grasp, (N,) float64.
    #[getter]
    fn epsilon<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v: Vec<f64> = self.file.grasps.iter().map(|g| g.quality.epsilon).collect();
        v.into_pyarray(py)
    }

    /// Grasp wrench space volume per grasp, (N,) float64.
    #[getter]
    fn volume<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v: Vec<f64> = self.file.grasps.iter().map(|g| g.quality.volume).collect();
        v.into_pyarray(py)
    }

    /// Force closure per grasp, (N,) bool.
    #[getter]
    fn force_closure<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        let v: Vec<bool> = self
            .file
            .grasps
            .iter()
            .map(|g| g.quality.force_closure)
            .collect();
        v.into_pyarray(py)
    }

    /// The joint names of [`joints`](Self::joints)' columns: every name any grasp holds,
    /// sorted.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        let mut names: Vec<String> = self
            .file
            .grasps
            .iter()
            .flat_map(|g| g.joints.keys().cloned())
            .collect();
        names.sort();
        names.dedup();
        names
    }

    /// Joint values at each grasp, (N, J) float64 in `joint_names` order (NaN where a
    /// grasp does not name a joint).
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let names = self.joint_names();
        let g = &self.file.grasps;
        Array2::from_shape_fn((g.len(), names.len()), |(i, j)| {
            g[i].joints.get(&names[j]).copied().unwrap_or(f64::NAN)
        })
        .into_pyarray(py)
    }

    /// The whole file as a dict (the JSON form).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Report::of(py, "GraspFile", &self.file)?.to_dict(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "GraspFile(object={:?}, gripper={:?}, grasps={})",
            self.file.object.name,
            self.file.gripper.name,
            self.file.grasps.len()
        )
    }
}
