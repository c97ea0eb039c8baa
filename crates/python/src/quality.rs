//! `graspkit.quality` and `graspkit.quality_batch`: Ferrari–Canny epsilon of contacts.

use crate::convert::{Report, detached, points_arg, released, vector};
use crate::errors::input;
use graspkit::Xyz;
use graspkit::quality::{ContactEntry, ContactsFile, contacts_quality, contacts_quality_batch};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray3};
use pyo3::prelude::*;

fn entries(points: &[graspkit::Vec3], normals: &[graspkit::Vec3]) -> Vec<ContactEntry> {
    points
        .iter()
        .zip(normals)
        .map(|(p, n)| ContactEntry {
            point: (*p).into(),
            normal: (*n).into(),
        })
        .collect()
}

fn xyz(v: &[f64]) -> Xyz {
    Xyz {
        x: v[0],
        y: v[1],
        z: v[2],
    }
}

/// The quality of one grasp: contacts at `points` (an (N, 3) array in O, metres) with
/// `normals` pointing into the object, Coulomb friction `mu` approximated by `edges`-sided
/// cones, torques about `center_of_mass` multiplied by `torque_scale` (1/rho, 1/m). Returns
/// a report with `epsilon` (Ferrari–Canny L1, unitless), `volume` (of the grasp wrench
/// space), `force_closure`, `wrenches` and `rank` — what `graspkit quality --json` prints.
#[pyfunction]
#[pyo3(signature = (points, normals, *, torque_scale, mu = 0.5, edges = 8, center_of_mass = None))]
pub fn quality(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    torque_scale: f64,
    mu: f64,
    edges: usize,
    center_of_mass: Option<&Bound<'_, PyAny>>,
) -> PyResult<Report> {
    let p = points_arg(points, "points")?;
    let n = points_arg(normals, "normals")?;
    if p.len() != n.len() {
        return Err(input(format!(
            "points and normals: {} points but {} normals",
            p.len(),
            n.len()
        )));
    }
    let com = match center_of_mass {
        Some(c) => xyz(&vector(c, 3, "center_of_mass")?),
        None => Xyz {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
    };
    let file = ContactsFile {
        center_of_mass: com,
        torque_scale,
        mu: Some(mu),
        edges: Some(edges),
        contacts: entries(&p, &n),
    };
    let q = released(py, || contacts_quality("contacts", &file, None, None))?;
    Report::of(py, "QualityReport", &q)
}

/// Epsilon, volume and force closure of many grasps at once.
#[pyclass(module = "graspkit", frozen, name = "QualityBatch")]
pub struct QualityBatch {
    epsilon: Py<PyArray1<f64>>,
    volume: Py<PyArray1<f64>>,
    force_closure: Py<PyArray1<bool>>,
    len: usize,
}

#[pymethods]
impl QualityBatch {
    /// Ferrari–Canny L1 epsilon per grasp, a (B,) float64 array.
    #[getter]
    fn epsilon(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.epsilon.clone_ref(py)
    }

    /// Grasp wrench space volume per grasp, (B,) float64.
    #[getter]
    fn volume(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.volume.clone_ref(py)
    }

    /// Force closure per grasp, (B,) bool.
    #[getter]
    fn force_closure(&self, py: Python<'_>) -> Py<PyArray1<bool>> {
        self.force_closure.clone_ref(py)
    }

    fn __len__(&self) -> usize {
        self.len
    }
}

/// [`quality`] for B grasps of K contacts each: `points` and `normals` are (B, K, 3)
/// arrays; `torque_scale` a number or a (B,) array; `center_of_mass` None (the origin), a
/// 3-vector, or a (B, 3) array. Runs in parallel without the GIL on `threads` workers
/// (default: one per core); the results do not depend on the count.
#[pyfunction]
#[pyo3(signature = (points, normals, *, torque_scale, mu = 0.5, edges = 8, center_of_mass = None, threads = None))]
#[allow(clippy::too_many_arguments)] // Python keyword arguments, one per model parameter.
pub fn quality_batch(
    py: Python<'_>,
    points: PyReadonlyArray3<'_, f64>,
    normals: PyReadonlyArray3<'_, f64>,
    torque_scale: &Bound<'_, PyAny>,
    mu: f64,
    edges: usize,
    center_of_mass: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
) -> PyResult<QualityBatch> {
    let (p, n) = (points.as_array(), normals.as_array());
    if p.shape() != n.shape() || p.shape()[2] != 3 {
        return Err(input(format!(
            "points and normals: expected two (B, K, 3) arrays, got {:?} and {:?}",
            p.shape(),
            n.shape()
        )));
    }
    let b = p.shape()[0];
    let scales = per_grasp(torque_scale, b, "torque_scale")?;
    let coms = centres(center_of_mass, b)?;
    let v3 = |a: numpy::ndarray::ArrayView1<'_, f64>| Xyz {
        x: a[0],
        y: a[1],
        z: a[2],
    };
    let files: Vec<ContactsFile> = (0..b)
        .map(|i| ContactsFile {
            center_of_mass: coms[i],
            torque_scale: scales[i],
            mu: None,
            edges: None,
            contacts: (0..p.shape()[1])
                .map(|k| ContactEntry {
                    point: v3(p.slice(numpy::ndarray::s![i, k, ..])),
                    normal: v3(n.slice(numpy::ndarray::s![i, k, ..])),
                })
                .collect(),
        })
        .collect();
    let reports = detached(py, threads, || {
        contacts_quality_batch(&files, Some(mu), Some(edges))
    })?;
    let eps: Vec<f64> = reports.iter().map(|r| r.epsilon).collect();
    let vol: Vec<f64> = reports.iter().map(|r| r.volume).collect();
    let fc: Vec<bool> = reports.iter().map(|r| r.force_closure).collect();
    Ok(QualityBatch {
        epsilon: eps.into_pyarray(py).unbind(),
        volume: vol.into_pyarray(py).unbind(),
        force_closure: fc.into_pyarray(py).unbind(),
        len: b,
    })
}

/// A number for every grasp, or one per grasp from a (B,) array.
fn per_grasp(obj: &Bound<'_, PyAny>, b: usize, what: &str) -> PyResult<Vec<f64>> {
    if let Ok(x) = obj.extract::<f64>() {
        return Ok(vec![x; b]);
    }
    let a: PyReadonlyArray1<'_, f64> = obj
        .extract()
        .map_err(|_| input(format!("{what}: expected a number or a (B,) float64 array")))?;
    let v = a.as_array().to_vec();
    if v.len() != b {
        return Err(input(format!(
            "{what}: expected {b} values, got {}",
            v.len()
        )));
    }
    Ok(v)
}

fn centres(obj: Option<&Bound<'_, PyAny>>, b: usize) -> PyResult<Vec<Xyz>> {
    let Some(obj) = obj else {
        return Ok(vec![xyz(&[0.0; 3]); b]);
    };
    if let Ok(c) = vector(obj, 3, "center_of_mass") {
        return Ok(vec![xyz(&c); b]);
    }
    let rows = points_arg(obj, "center_of_mass")?;
    if rows.len() != b {
        return Err(input(format!(
            "center_of_mass: expected a 3-vector or {b} rows, got {}",
            rows.len()
        )));
    }
    Ok(rows.into_iter().map(Xyz::from).collect())
}
