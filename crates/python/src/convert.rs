//! Python values in and out: poses as 4×4 arrays or `(position, quaternion_xyzw)`, points
//! as `(N, 3)` arrays, reports as [`Report`]s.

use crate::errors::{IntoPy, input};
use graspkit::{Pose, PoseJson, Vec3};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, ToPyArray};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::Serialize;

/// `obj` as a float64 numpy array (no copy when it already is one).
fn as_f64_array<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let np = obj.py().import("numpy")?;
    np.call_method1("asarray", (obj, "float64"))
}

/// A pose `X_AB` from a 4×4 homogeneous matrix (array or nested lists) or a pair
/// `(position [x, y, z], quaternion [x, y, z, w])`, checked as a file's pose is
/// (finite, within 1 km, a rotation); `what` names it in errors.
pub fn pose_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Pose> {
    if let Ok(t) = obj.cast::<PyTuple>()
        && t.len() == 2
    {
        let p: Vec<f64> = vector(&t.get_item(0)?, 3, &format!("{what} position"))?;
        let q: Vec<f64> = vector(&t.get_item(1)?, 4, &format!("{what} quaternion"))?;
        let json = PoseJson::from_arrays([p[0], p[1], p[2]], [q[0], q[1], q[2], q[3]]);
        return Pose::try_from(json).map_err(|e| input(format!("{what}: {e}")));
    }
    let m = matrix4(obj, what)?;
    graspkit::pose_from_matrix(&m).map_err(|e| input(format!("{what}: {e}")))
}

/// A 4×4 matrix; the fast path takes a float64 array as it is.
fn matrix4(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<[[f64; 4]; 4]> {
    let read = |a: PyReadonlyArray2<'_, f64>| -> PyResult<[[f64; 4]; 4]> {
        let v = a.as_array();
        if v.shape() != [4, 4] {
            return Err(input(format!(
                "{what}: expected a 4x4 matrix or (position, quaternion_xyzw), got shape {:?}",
                v.shape()
            )));
        }
        Ok(std::array::from_fn(|r| std::array::from_fn(|c| v[[r, c]])))
    };
    if let Ok(a) = obj.extract::<PyReadonlyArray2<'_, f64>>() {
        return read(a);
    }
    let arr = as_f64_array(obj).map_err(|e| {
        input(format!(
            "{what}: expected a 4x4 matrix or (position, quaternion_xyzw) ({e})"
        ))
    })?;
    match arr.extract::<PyReadonlyArray2<'_, f64>>() {
        Ok(a) => read(a),
        Err(_) => Err(input(format!(
            "{what}: expected a 4x4 matrix or (position, quaternion_xyzw)"
        ))),
    }
}

/// A vector of `n` floats from any sequence or array.
pub fn vector(obj: &Bound<'_, PyAny>, n: usize, what: &str) -> PyResult<Vec<f64>> {
    let arr = as_f64_array(obj).map_err(|e| input(format!("{what}: not numbers ({e})")))?;
    let a: PyReadonlyArray1<'_, f64> = arr
        .extract()
        .map_err(|_| input(format!("{what}: expected {n} numbers")))?;
    let v = a
        .as_slice()
        .map(<[f64]>::to_vec)
        .unwrap_or_else(|_| a.as_array().to_vec());
    if v.len() != n {
        return Err(input(format!(
            "{what}: expected {n} numbers, got {}",
            v.len()
        )));
    }
    Ok(v)
}

/// Poses as an `(N, 4, 4)` float64 array.
pub fn pose_stack<'py>(py: Python<'py>, poses: &[Pose]) -> Bound<'py, PyArray3<f64>> {
    let mut data = Vec::with_capacity(poses.len() * 16);
    for X in poses {
        data.extend(graspkit::pose_to_matrix(X).iter().flatten());
    }
    numpy::ndarray::Array3::from_shape_vec((poses.len(), 4, 4), data)
        .expect("16 numbers per pose")
        .into_pyarray(py)
}

/// Points as an `(N, 3)` float64 array.
pub fn points_array<'py>(py: Python<'py>, points: &[Vec3]) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((points.len(), 3), |(i, c)| points[i][c]).into_pyarray(py)
}

/// An `(N, 3)` array of points from `obj` (any array-like of floats).
pub fn points_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vec3>> {
    let arr = as_f64_array(obj).map_err(|e| input(format!("{what}: not numbers ({e})")))?;
    let a: PyReadonlyArray2<'_, f64> = arr
        .extract()
        .map_err(|_| input(format!("{what}: expected an (N, 3) array")))?;
    let v = a.as_array();
    if v.ncols() != 3 {
        return Err(input(format!(
            "{what}: expected an (N, 3) array, got shape {:?}",
            v.shape()
        )));
    }
    Ok(v.rows()
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], r[2]))
        .collect())
}

/// A report: the library's serializable report, read as attributes (`r.epsilon`,
/// `r.contacts[0]["point"]`) or as a dict (`r.to_dict()`), the JSON the CLI prints with
/// `--json`. Held as a JSON value and turned into Python objects on first use, so a call
/// whose report is never read pays only for the JSON value. Some reports also offer
/// numpy arrays of their numbers (`contact_points`); they are not in the dict, and each
/// read returns a new array.
#[pyclass(module = "graspkit", frozen, name = "Report")]
pub struct Report {
    value: serde_json::Value,
    dict: std::sync::OnceLock<Py<PyDict>>,
    kind: &'static str,
    arrays: Vec<(&'static str, numpy::ndarray::ArrayD<f64>)>,
}

impl Report {
    /// Wraps `value` under the name `kind` (the report's type, shown by `repr`).
    pub fn of<T: Serialize>(_py: Python<'_>, kind: &'static str, value: &T) -> PyResult<Report> {
        // A JSON value, so that fixed-size arrays (serde tuples) become lists, as in the
        // JSON the CLI prints, and the dict equals `json.loads` of it.
        let value = serde_json::to_value(value)
            .map_err(|e| crate::errors::InternalError::new_err(format!("{kind}: {e}")))?;
        if !value.is_object() {
            return Err(crate::errors::InternalError::new_err(format!(
                "{kind} is not a map"
            )));
        }
        Ok(Report {
            value,
            dict: std::sync::OnceLock::new(),
            kind,
            arrays: Vec::new(),
        })
    }

    /// The report with the array attribute `name` (float64, `shape`, row-major `data`).
    pub fn with_array(mut self, name: &'static str, shape: &[usize], data: Vec<f64>) -> Report {
        let a = numpy::ndarray::ArrayD::from_shape_vec(shape, data)
            .expect("the caller's data fills the shape");
        self.arrays.push((name, a));
        self
    }

    /// The dict's keys, then the array attributes.
    fn fields(&self) -> Vec<String> {
        let mut k = self.keys();
        k.extend(self.arrays.iter().map(|(n, _)| n.to_string()));
        k
    }

    fn dict<'py>(&self, py: Python<'py>) -> PyResult<&Bound<'py, PyDict>> {
        if self.dict.get().is_none() {
            let obj = pythonize::pythonize(py, &self.value).map_err(|e| {
                crate::errors::InternalError::new_err(format!("{}: {e}", self.kind))
            })?;
            let d = obj.cast_into::<PyDict>().map_err(|_| {
                crate::errors::InternalError::new_err(format!("{} is not a map", self.kind))
            })?;
            // Another thread may have set it meanwhile; either dict is the same.
            let _ = self.dict.set(d.unbind());
        }
        Ok(self.dict.get().expect("set above").bind(py))
    }
}

#[pymethods]
impl Report {
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        if let Some((_, a)) = self.arrays.iter().find(|(n, _)| *n == name) {
            return Ok(a.to_pyarray(py).into_any());
        }
        match self.dict(py)?.get_item(name)? {
            Some(v) => Ok(v),
            None => Err(pyo3::exceptions::PyAttributeError::new_err(format!(
                "{} has no field '{name}' (fields: {})",
                self.kind,
                self.fields().join(", ")
            ))),
        }
    }

    /// The report as a dict (a deep copy: changing it leaves the report as it was).
    pub fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        pythonize::pythonize(py, &self.value)
            .map_err(|e| crate::errors::InternalError::new_err(format!("{}: {e}", self.kind)))
    }

    /// The field names.
    fn keys(&self) -> Vec<String> {
        self.value
            .as_object()
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default()
    }

    /// The fields, the array attributes, then the methods.
    fn __dir__(&self) -> Vec<String> {
        let mut k = self.fields();
        k.extend(["to_dict".to_string(), "keys".to_string()]);
        k
    }

    fn __repr__(&self) -> String {
        format!("{}({})", self.kind, self.value)
    }
}

/// `value` as a report, or `None` for `None`.
pub fn report_opt<T: Serialize>(
    py: Python<'_>,
    kind: &'static str,
    value: Option<&T>,
) -> PyResult<Option<Report>> {
    value.map(|v| Report::of(py, kind, v)).transpose()
}

/// Runs the serial call `f` without the GIL (other Python threads run meanwhile).
pub fn released<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> graspkit::Result<T> + Send,
) -> PyResult<T> {
    py.detach(f).py_err()
}

/// Runs `f` without the GIL on a rayon pool of `threads` workers (None: the global pool,
/// one per core). Results do not depend on the count.
pub fn detached<T: Send>(
    py: Python<'_>,
    threads: Option<usize>,
    f: impl FnOnce() -> graspkit::Result<T> + Send,
) -> PyResult<T> {
    let run = || match threads {
        None => f(),
        Some(0) => Err(graspkit::Error::bad_input("threads must be at least 1")),
        Some(n) => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
            Ok(pool) => pool.install(f),
            Err(e) => Err(graspkit::Error::new(
                graspkit::ErrorKind::Internal,
                format!("cannot start {n} worker threads: {e}"),
            )),
        },
    };
    py.detach(run).py_err()
}

/// A request: `defaults` (the library's, as the CLI has them) with the fields of
/// `options` put over them, read back through the request's own deserializer, so an
/// unknown or mistyped field is refused with its name. Nested sections merge key by key
/// (`target={"mu": 0.5}` keeps the target's other fields).
pub fn merged_request<T>(
    py: Python<'_>,
    what: &str,
    defaults: &T,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<T>
where
    T: Serialize + serde::de::DeserializeOwned,
{
    let bad = |e: &dyn std::fmt::Display| crate::errors::input(format!("{what}: {e}"));
    let mut value = serde_json::to_value(defaults).map_err(|e| bad(&e))?;
    if let Some(o) = options {
        let given: serde_json::Value = pythonize::depythonize(o.as_any()).map_err(|e| bad(&e))?;
        merge(&mut value, given);
    }
    let _ = py;
    serde_json::from_value(value).map_err(|e| {
        // JSON has no NaN or infinity: pythonize turns them into null, as it does None.
        let text = e.to_string();
        if text.contains("invalid type: null") {
            bad(&format_args!(
                "{text} (None, NaN or infinity where a value is needed)"
            ))
        } else {
            bad(&text)
        }
    })
}

/// `over`'s fields put into `base`, objects merged recursively.
fn merge(base: &mut serde_json::Value, over: serde_json::Value) {
    match (base, over) {
        (serde_json::Value::Object(b), serde_json::Value::Object(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(slot) if slot.is_object() && v.is_object() => merge(slot, v),
                    _ => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, o) => *b = o,
    }
}
