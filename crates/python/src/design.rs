//! `graspkit.design`: the modular gripper design search.

use crate::convert::{Report, detached, merged_request};
use crate::errors::input;
use crate::mesh::PyMesh;
use graspkit::design::{DesignRequest, design as run_design};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Mutex;

/// An object of the design: a `Mesh` read from a file, a path, or a built-in name.
fn object_path(obj: &Bound<'_, PyAny>) -> PyResult<PathBuf> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        return m.get().source.clone().ok_or_else(|| {
            input("design: objects must be files or built-in names (a Mesh made from arrays has no file)")
        });
    }
    obj.extract().map_err(|_| {
        input("design: objects: expected paths, built-in names or Meshes read from files")
    })
}

/// Grows a modular gripper module by module until a grasp of every object reaches
/// `q_desired` (the modular-grasping paper's Algorithm 1), as `graspkit design` does.
/// Keyword arguments are the request's fields with the CLI's defaults: `q_desired` 0.1,
/// `max_modules_per_finger` None, `poses` 50, `max_modules` 12, `planner`
/// `{"name": "sampled"}` or `{"name": "sa", "restarts": 4, "steps": 1500}`, `bases`
/// `["linear", "circular", "opposable", "thumb"]`, `twists` `[0.0]` (degrees), `mu` 0.5,
/// `seed` 1, `module` (a module YAML), `scale` 1.0, `out` (a folder for the URDF, sidecar
/// and grasps). Returns `graspkit design --json`'s report (its `table` and `found`).
#[pyfunction]
#[pyo3(signature = (objects, *, threads = None, progress = None, **options))]
pub fn design(
    py: Python<'_>,
    objects: Vec<Bound<'_, PyAny>>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let paths = objects
        .iter()
        .map(object_path)
        .collect::<PyResult<Vec<_>>>()?;
    let req = merged_request(py, "design", &DesignRequest::new(paths), options)?;
    let failure: Mutex<Option<PyErr>> = Mutex::new(None);
    let on_progress = |p: graspkit::design::DesignProgress| {
        Python::attach(|py| {
            let outcome = (|| -> PyResult<()> {
                if let Some(cb) = &progress {
                    let d = PyDict::new(py);
                    d.set_item("modules", p.modules)?;
                    d.set_item("evaluated", p.evaluated)?;
                    d.set_item("best", p.best)?;
                    cb.call1(py, (d,))?;
                }
                py.check_signals()
            })();
            if let Err(e) = outcome {
                failure.lock().expect("progress lock").get_or_insert(e);
            }
        })
    };
    let r = detached(py, threads, || run_design(&req, &on_progress));
    if let Some(e) = failure.lock().expect("progress lock").take() {
        return Err(e);
    }
    Report::of(py, "DesignReport", &r?)
}
