//! `graspkit.design`: the modular gripper design search.

use crate::convert::{Report, detached, merged_request, released};
use crate::errors::input;
use crate::mesh::PyMesh;
use graspkit::design::{DesignRequest, design_objects};
use graspkit::object::{PlanObject, prepare_object};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Mutex;

/// An object of the design: a `Mesh` (already at the request's `scale`), a path or a
/// built-in name (loaded at it); with what names it in the report and files.
fn design_object(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    scale: f64,
) -> PyResult<(PathBuf, PlanObject)> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        let m = m.get();
        if m.scale != scale {
            return Err(input(format!(
                "design: a Mesh at scale {} in a design at scale {scale} (the grasp files \
                 record one scale: give Meshes of one scale, or scale=)",
                m.scale
            )));
        }
        let path = m.recorded_path();
        // Named by its path, as the CLI names it, so the grasp files match.
        let o = PlanObject::new(&path.display().to_string(), (*m.mesh).clone());
        return Ok((path, o));
    }
    let path: PathBuf = obj
        .extract()
        .map_err(|_| input("design: objects: expected Meshes, paths or built-in names"))?;
    let o = released(py, || {
        prepare_object(&path, scale, &path.display().to_string())
    })?;
    Ok((path, o))
}

/// Grows a modular gripper module by module until a grasp of every object reaches
/// `q_desired` (the modular-grasping paper's Algorithm 1), as `graspkit design` does.
/// Keyword arguments are the request's fields with the CLI's defaults: `q_desired` 0.1,
/// `max_modules_per_finger` None, `poses` 50, `axis_rays` False, `max_modules` 12, `planner`
/// `{"name": "sampled"}` or `{"name": "sa", "restarts": 4, "steps": 1500}`, `bases`
/// `["linear", "circular", "opposable", "thumb"]`, `twists` `[0.0]` (degrees), `mu` 0.5,
/// `seed` 1, `module` (a module YAML), `scale` 1.0, `out` (a folder for the URDF, sidecar
/// and grasps). Returns `graspkit design --json`'s report (its `table` and `found`).
/// `progress` raising, or Ctrl-C, stops the search after the batch under way.
#[pyfunction]
#[pyo3(signature = (objects, *, threads = None, progress = None, **options))]
pub fn design(
    py: Python<'_>,
    objects: Vec<Bound<'_, PyAny>>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    // Meshes come scaled: the request takes their scale unless `scale` says otherwise.
    let mut defaults = DesignRequest::new(Vec::new());
    if let Some(m) = objects.iter().find_map(|o| o.cast::<PyMesh>().ok()) {
        defaults.scale = m.get().scale;
    }
    let mut req: DesignRequest = merged_request(py, "design", &defaults, options)?;
    let (paths, prepared): (Vec<_>, Vec<_>) = objects
        .iter()
        .map(|o| design_object(py, o, req.scale))
        .collect::<PyResult<Vec<_>>>()?
        .into_iter()
        .unzip();
    req.objects = paths;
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
    // A failed callback or Ctrl-C stops the search after the batch under way.
    let stop = || failure.lock().expect("progress lock").is_some();
    let r = detached(py, threads, || {
        design_objects(&req, &prepared, &on_progress, &stop)
    });
    if let Some(e) = failure.lock().expect("progress lock").take() {
        return Err(e);
    }
    Report::of(py, "DesignReport", &r?)
}
