//! `graspkit.inhand_primitive` and `graspkit.inhand_capability`: in-hand manipulation with
//! belt fingers (the BOP gripper).

use crate::convert::{Report, detached, merged_request};
use crate::errors::input;
use crate::mesh::PyMesh;
use graspkit::inhand::{
    CapabilityRequest, Primitive, PrimitiveRequest, capability, primitive as run_primitive,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// A simulated object: a `Mesh` read from a file, or a path.
fn object_file(obj: &Bound<'_, PyAny>) -> PyResult<(PathBuf, f64)> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        let m = m.get();
        let source = m.source.clone().ok_or_else(|| {
            input("the simulator reads the object from its file; this Mesh has none")
        })?;
        return Ok((source, m.scale));
    }
    let path: PathBuf = obj
        .extract()
        .map_err(|_| input("object: expected a path or a Mesh read from a file"))?;
    Ok((path, 1.0))
}

/// Runs a belt primitive on a held object in physics, as `graspkit inhand primitive`:
/// `primitive` is `translate` (along z of G, `amount` metres), `pitch` (about x) or `roll`
/// (about y, `amount` radians). Keyword arguments are the request's fields with the CLI's
/// defaults: `gripper` `{"name": "bop"}`, `pose` (an `X_OG` pose file), `closed_loop`
/// True, `grasp_force` 20 N (twice one finger's), `trials` 1, `seed` 0,
/// `perturb_position` (m) and `perturb_angle` (rad) 0, `gravity` True, `record` (a
/// `.json` or `.glb` path), `target` (`mu` 0.8, `mass`, `density`, `collision`).
#[pyfunction]
#[pyo3(signature = (object, primitive, amount, *, threads = None, **options))]
pub fn inhand_primitive(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    primitive: &str,
    amount: f64,
    threads: Option<usize>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let which: Primitive = serde_json::from_value(serde_json::Value::String(primitive.into()))
        .map_err(|_| {
            input(format!(
                "primitive: expected translate, pitch or roll, got '{primitive}'"
            ))
        })?;
    let (path, scale) = object_file(object)?;
    let mut defaults = PrimitiveRequest::new(path, which, amount);
    defaults.target.scale = scale;
    let req: PrimitiveRequest = merged_request(py, "inhand_primitive", &defaults, options)?;
    let r = detached(py, threads, || run_primitive(&req))?;
    Report::of(py, "PrimitiveReport", &r)
}

/// Which primitives can move the object at a grasp (`graspkit inhand capability`): the
/// force along z and torques about x and y the belts deliver, sliding, against the
/// object's weight. Keyword arguments as `inhand_primitive`'s (`grasp_force` 40 N).
#[pyfunction]
#[pyo3(signature = (object, **options))]
pub fn inhand_capability(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let (path, scale) = object_file(object)?;
    let mut defaults = CapabilityRequest::new(path);
    defaults.target.scale = scale;
    let req: CapabilityRequest = merged_request(py, "inhand_capability", &defaults, options)?;
    let r = crate::convert::released(py, || capability(&req))?;
    Report::of(py, "CapabilityReport", &r)
}
