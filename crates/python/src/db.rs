//! `graspkit.GraspDb` and `graspkit.Selector`: the SQLite grasp database and selection of
//! a stored grasp for an object seen at a pose.

use crate::convert::{Report, pose_arg, released};
use crate::errors::{IntoPy, input};
use crate::grasps::{PyGraspFile, grasps_arg};
use crate::mesh::PyMesh;
use graspkit::db::{
    check_db, export_grasps, import_file, import_grasps, list_objects, review_grasps,
};
use graspkit::object::object_properties;
use graspkit::select::{SceneOrigin, SelectRequest, SelectionService, read_scene};
use graspkit::{ObjectProperties, PoseJson, Review};
use pyo3::prelude::*;
use std::path::{Path, PathBuf};

/// A grasp database file (created on first import). Every call opens it, so other
/// processes (`graspkit db ...`, a running `graspkit serve`) see changes at once.
#[pyclass(module = "graspkit", frozen, name = "GraspDb")]
pub struct PyGraspDb {
    path: PathBuf,
}

fn review(name: &str) -> PyResult<Review> {
    match name {
        "accepted" | "accept" => Ok(Review::Accepted),
        "rejected" | "reject" => Ok(Review::Rejected),
        "pending" | "reset" => Ok(Review::Pending),
        _ => Err(input(format!(
            "review: expected 'accepted', 'rejected' or 'pending', got '{name}'"
        ))),
    }
}

#[pymethods]
impl PyGraspDb {
    #[new]
    fn new(path: PathBuf) -> PyGraspDb {
        PyGraspDb { path }
    }

    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// Imports a grasp file (a path, as `graspkit db import`, or a `GraspFile`) in one
    /// transaction; `object` (the planned `Mesh`) records its hash and mass properties.
    /// `replace` first removes the object's grasps for this gripper.
    #[pyo3(signature = (grasps, *, object = None, replace = false, source = "python"))]
    fn import_grasps(
        &self,
        py: Python<'_>,
        grasps: &Bound<'_, PyAny>,
        object: Option<&PyMesh>,
        replace: bool,
        source: &str,
    ) -> PyResult<Report> {
        let r = if grasps.cast::<PyGraspFile>().is_err() && object.is_none() {
            let path: PathBuf = grasps.extract()?;
            import_file(&self.path, &path, replace).py_err()?
        } else {
            let (file, _) = grasps_arg(grasps)?;
            let props = match object {
                Some(m) => object_properties(m.source.as_deref(), &m.prepared().mass),
                None => ObjectProperties::default(),
            };
            import_grasps(&self.path, &file, source, &props, replace).py_err()?
        };
        Report::of(py, "Imported", &r)
    }

    /// The object's grasps (rejected ones left out) for `gripper`, or the gripper with
    /// most.
    #[pyo3(signature = (object, gripper = None))]
    fn export(&self, object: &str, gripper: Option<&str>) -> PyResult<PyGraspFile> {
        Ok(PyGraspFile {
            file: export_grasps(&self.path, object, gripper).py_err()?,
        })
    }

    /// Objects with their grasp counts per gripper (`graspkit db list --json`).
    fn objects(&self, py: Python<'_>) -> PyResult<Vec<Report>> {
        list_objects(&self.path)
            .py_err()?
            .iter()
            .map(|o| Report::of(py, "ObjectListing", o))
            .collect()
    }

    /// Sets the human review of grasps `ids` (`accepted`, `rejected`, `pending`) in one
    /// transaction; returns how many changed. Selection skips rejected grasps.
    #[pyo3(signature = (ids, verdict, reason = None))]
    fn review(&self, ids: Vec<i64>, verdict: &str, reason: Option<&str>) -> PyResult<usize> {
        review_grasps(&self.path, &ids, review(verdict)?, reason).py_err()
    }

    /// SQLite's integrity check, then every stored grasp read back.
    fn check(&self, py: Python<'_>) -> PyResult<Report> {
        let c = check_db(&self.path).py_err()?;
        Report::of(py, "DbCheck", &c)
    }

    /// A selector over this database with the selection configuration `config`
    /// (select.yaml: robot, tool, heuristics, mode; docs/selection.md).
    fn selector(&self, config: PathBuf) -> PyResult<Selector> {
        Ok(Selector {
            service: SelectionService::open(&self.path, &config).py_err()?,
        })
    }

    fn __repr__(&self) -> String {
        format!("GraspDb({:?})", self.path.display().to_string())
    }
}

/// Ranks an object's stored grasps for the configured robot (IK, collision, distance,
/// roll/pitch/yaw, clutter) and reports the first feasible ones. Keeps its arm model and
/// the stored grasps cached between calls.
#[pyclass(module = "graspkit", frozen, name = "Selector")]
pub struct Selector {
    service: SelectionService,
}

#[pymethods]
impl Selector {
    /// Selects for `object` (its name in the database) seen at `object_pose` (`X_BO`, the
    /// object frame in the robot's base frame B: a 4×4 matrix or `(position,
    /// quaternion_xyzw)`); `scene` a scene file (obstacles in B), `reference_pose` the
    /// frame the distance scorers compare with, `target` the scene object that is the
    /// object itself. Returns `graspkit select --json`'s report.
    #[pyo3(signature = (object, object_pose, *, scene = None, reference_pose = None, gripper = None, top = 5, target = None))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments, one per request field.
    fn select(
        &self,
        py: Python<'_>,
        object: String,
        object_pose: &Bound<'_, PyAny>,
        scene: Option<PathBuf>,
        reference_pose: Option<&Bound<'_, PyAny>>,
        gripper: Option<String>,
        top: usize,
        target: Option<String>,
    ) -> PyResult<Report> {
        let X_BO = pose_arg(object_pose, "object_pose")?;
        let X_ref = reference_pose
            .map(|p| pose_arg(p, "reference_pose"))
            .transpose()?;
        let req = SelectRequest {
            object,
            object_pose: PoseJson::from(X_BO),
            scene: scene.as_deref().map(read_scene).transpose().py_err()?,
            reference_pose: X_ref.map(PoseJson::from),
            gripper,
            top,
            target,
        };
        let name = scene.as_ref().map(|p| p.display().to_string());
        let r = released(py, || {
            let origin = scene
                .as_deref()
                .zip(name.as_deref())
                .map(|(p, name)| SceneOrigin {
                    dir: p.parent().unwrap_or(Path::new(".")),
                    name,
                });
            self.service.select(&req, origin)
        })?;
        Report::of(py, "SelectionReport", &r)
    }
}
