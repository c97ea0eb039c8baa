//! `graspkit.Mesh`: an object's triangle mesh, from a file or from arrays.

use crate::convert::{Report, points_arg, points_array, released};
use crate::errors::{IntoPy, input};
use graspkit::Mesh;
use graspkit::mesh::{ShapeSpec, load_mesh, mesh_from_arrays, mesh_info_of, shape_mesh};
use graspkit::object::PlanObject;
use graspkit::object::object_name;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

/// A validated, welded triangle mesh in its object frame O, metres.
#[pyclass(module = "graspkit", frozen, name = "Mesh")]
pub struct PyMesh {
    pub mesh: Arc<Mesh>,
    /// The file it was read from (recorded in grasp files), if any.
    pub source: Option<PathBuf>,
    /// The factor its coordinates were multiplied by.
    pub scale: f64,
    /// Its name in grasp files and the database (a file's stem).
    pub name: String,
    prepared: OnceLock<Arc<PlanObject>>,
}

impl PyMesh {
    fn new(mesh: Mesh, source: Option<PathBuf>, scale: f64, name: String) -> PyMesh {
        PyMesh {
            mesh: Arc::new(mesh),
            source,
            scale,
            name,
            prepared: OnceLock::new(),
        }
    }

    /// The planners' view of the mesh (centre of mass, rho, BVH), built once.
    pub fn prepared(&self) -> Arc<PlanObject> {
        self.prepared
            .get_or_init(|| Arc::new(PlanObject::new(&self.name, (*self.mesh).clone())))
            .clone()
    }

    /// What grasp files record as the mesh: the file, or the name.
    pub fn recorded_path(&self) -> PathBuf {
        self.source
            .clone()
            .unwrap_or_else(|| PathBuf::from(&self.name))
    }
}

#[pymethods]
impl PyMesh {
    /// Reads an STL (ASCII or binary), OBJ or PLY file in metres, or a built-in object by
    /// name (`ketchup`, `phone`, ...), and multiplies its coordinates by `scale`.
    #[staticmethod]
    #[pyo3(signature = (path, scale = 1.0))]
    fn load(py: Python<'_>, path: PathBuf, scale: f64) -> PyResult<PyMesh> {
        let mesh = released(py, || load_mesh(&path, scale))?;
        let name = object_name(&path);
        Ok(PyMesh::new(mesh, Some(path), scale, name))
    }

    /// A mesh from `vertices` (an (N, 3) array, metres, in O) and `faces` (an (M, 3) array
    /// of vertex indices, counter-clockwise seen from outside), checked and welded as a
    /// file's mesh is.
    #[staticmethod]
    #[pyo3(signature = (vertices, faces, name = "mesh".to_string()))]
    fn from_arrays(
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
        name: String,
    ) -> PyResult<PyMesh> {
        let v = points_arg(vertices, "vertices")?;
        let f = faces_arg(faces, v.len())?;
        let mesh = mesh_from_arrays(&name, v, f).py_err()?;
        Ok(PyMesh::new(mesh, None, 1.0, name))
    }

    /// A parametric object as `graspkit mesh make` builds it, the parameters as
    /// keywords (SI units): `Mesh.make("sphere", radius=0.03, segments=32, rings=16)`,
    /// `Mesh.make("box", size=[0.05, 0.06, 0.1])`, `Mesh.make("part", part="l-bracket")`.
    #[staticmethod]
    #[pyo3(signature = (shape, name = None, **params))]
    fn make(
        py: Python<'_>,
        shape: &str,
        name: Option<String>,
        params: Option<&Bound<'_, pyo3::types::PyDict>>,
    ) -> PyResult<PyMesh> {
        let py_spec = match params {
            Some(p) => p.copy()?,
            None => pyo3::types::PyDict::new(py),
        };
        py_spec.set_item("shape", shape)?;
        let spec: ShapeSpec = pythonize::depythonize(py_spec.as_any())
            .map_err(|e| input(format!("Mesh.make('{shape}'): {e}")))?;
        let mesh = shape_mesh(&spec).py_err()?;
        Ok(PyMesh::new(
            mesh,
            None,
            1.0,
            name.unwrap_or_else(|| shape.to_string()),
        ))
    }

    /// A mesh from a `trimesh.Trimesh` (or anything with `vertices` and `faces` arrays).
    #[staticmethod]
    #[pyo3(signature = (mesh, name = None))]
    fn from_trimesh(mesh: &Bound<'_, PyAny>, name: Option<String>) -> PyResult<PyMesh> {
        let vertices = mesh.getattr("vertices")?;
        let faces = mesh.getattr("faces")?;
        let name = match name {
            Some(n) => n,
            None => mesh
                .getattr("metadata")
                .and_then(|m| m.get_item("file_name"))
                .and_then(|n| n.extract::<String>())
                .map(|n| object_name(std::path::Path::new(&n)))
                .unwrap_or_else(|_| "mesh".to_string()),
        };
        PyMesh::from_arrays(&vertices, &faces, name)
    }

    /// Vertex positions `p_OV`, an (N, 3) float64 array, metres (a copy).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, self.mesh.vertices())
    }

    /// Triangles as an (M, 3) uint32 array of vertex indices.
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<u32>> {
        let t = self.mesh.triangles();
        Array2::from_shape_fn((t.len(), 3), |(i, c)| t[i][c]).into_pyarray(py)
    }

    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The file the mesh was read from, or None.
    #[getter]
    fn source(&self) -> Option<String> {
        self.source.as_ref().map(|p| p.display().to_string())
    }

    #[getter]
    fn scale(&self) -> f64 {
        self.scale
    }

    /// Validation and mass properties at `density` kg/m³ (what `graspkit mesh info
    /// --json` prints): volume m³, mass kg, centre of mass and inertia in O, rho m, ...
    #[pyo3(signature = (density = 1000.0))]
    fn info(&self, py: Python<'_>, density: f64) -> PyResult<Report> {
        let file = self.recorded_path().display().to_string();
        let mesh = self.mesh.clone();
        let scale = self.scale;
        let info = released(py, move || mesh_info_of(&mesh, &file, scale, density))?;
        Report::of(py, "MeshInfo", &info)
    }

    fn __len__(&self) -> usize {
        self.mesh.triangles().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Mesh(name={:?}, vertices={}, triangles={})",
            self.name,
            self.mesh.vertices().len(),
            self.mesh.triangles().len()
        )
    }
}

/// Triangles from an (M, 3) array of non-negative integers below `n`.
fn faces_arg(obj: &Bound<'_, PyAny>, n: usize) -> PyResult<Vec<[u32; 3]>> {
    let np = obj.py().import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj, "int64"))
        .map_err(|e| input(format!("faces: not integers ({e})")))?;
    let a: PyReadonlyArray2<'_, i64> = arr
        .extract()
        .map_err(|_| input("faces: expected an (M, 3) array of vertex indices"))?;
    let v = a.as_array();
    if v.ncols() != 3 {
        return Err(input(format!(
            "faces: expected an (M, 3) array, got shape {:?}",
            v.shape()
        )));
    }
    let mut out = Vec::with_capacity(v.nrows());
    for (t, row) in v.rows().into_iter().enumerate() {
        let mut tri = [0u32; 3];
        for (k, &i) in row.iter().enumerate() {
            if i < 0 || i as u64 >= n as u64 {
                return Err(input(format!(
                    "faces[{t}] refers to vertex {i}, but there are {n} vertices"
                )));
            }
            tri[k] = i as u32;
        }
        out.push(tri);
    }
    Ok(out)
}
