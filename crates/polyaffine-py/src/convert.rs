//! numpy <-> library conversions and the error mapping. The Python layer
//! (`python/polyaffine/__init__.py`) has already coerced dtypes and shapes, so the checks
//! here only guard the native functions against direct misuse.

use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use numpy::{PyUntypedArrayMethods, ndarray::Array2};
use polyaffine::{Error, FaceList, PolyMesh, Vec3};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    polyaffine,
    NumericalError,
    pyo3::exceptions::PyRuntimeError,
    "A numerical method could not proceed (e.g. a factorization broke down)."
);

/// The library's located message, as the matching Python exception: numerical failures
/// raise `polyaffine.NumericalError`, file-system failures `OSError`
/// (`FileNotFoundError` for a missing file), every other problem with the input
/// `ValueError`.
pub fn to_py(e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Numerical(_) => NumericalError::new_err(message),
        Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(message)
        }
        Error::Io { .. } => PyOSError::new_err(message),
        Error::Parse { .. } | Error::InvalidMesh { .. } | Error::InvalidSetup { .. } => {
            PyValueError::new_err(message)
        }
    }
}

/// `(n, 3)` float64 array -> positions.
pub fn positions(v: &PyReadonlyArray2<'_, f64>, what: &str) -> PyResult<Vec<Vec3>> {
    let shape = v.shape();
    if shape[1] != 3 {
        return Err(PyTypeError::new_err(format!(
            "{what} must have shape (n, 3), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    let a = v.as_array();
    Ok(a.rows()
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], r[2]))
        .collect())
}

/// Positions -> a new `(n, 3)` float64 array (the buffer is handed to numpy, not copied
/// again).
pub fn positions_array<'py>(py: Python<'py>, p: &[Vec3]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = p.iter().flat_map(|q| [q.x, q.y, q.z]).collect();
    let a = Array2::from_shape_vec((p.len(), 3), flat).expect("3 values per point");
    PyArray2::from_owned_array(py, a)
}

/// CSR faces: `indices[offsets[f]..offsets[f + 1]]` is face f.
pub fn faces(
    indices: &PyReadonlyArray1<'_, i64>,
    offsets: &PyReadonlyArray1<'_, i64>,
) -> PyResult<FaceList> {
    let idx = indices
        .as_slice()
        .map_err(|e| PyTypeError::new_err(e.to_string()))?;
    let off = offsets
        .as_slice()
        .map_err(|e| PyTypeError::new_err(e.to_string()))?;
    let bad = |m: String| Err(PyValueError::new_err(format!("faces: {m}")));
    if off.first() != Some(&0) {
        return bad(format!(
            "offsets must start with 0, got {}",
            off.first()
                .map_or("an empty array".into(), |o| o.to_string())
        ));
    }
    if *off.last().expect("non-empty") != idx.len() as i64 {
        return bad(format!(
            "the last offset ({}) must equal the number of indices ({})",
            off[off.len() - 1],
            idx.len()
        ));
    }
    let mut list = FaceList::with_capacity(off.len() - 1, idx.len());
    let mut face = Vec::new();
    for (f, w) in off.windows(2).enumerate() {
        if w[1] < w[0] {
            return bad(format!(
                "offsets decrease at face {f} ({} then {})",
                w[0], w[1]
            ));
        }
        face.clear();
        for &v in &idx[w[0] as usize..w[1] as usize] {
            if v < 0 {
                return bad(format!("face {f} has a negative vertex index {v}"));
            }
            face.push(v as usize);
        }
        list.push(&face);
    }
    Ok(list)
}

/// A validated mesh from numpy arrays (the library's checks: finite coordinates, degree
/// >= 3, indices in range, each naming the element).
pub fn mesh(
    v: &PyReadonlyArray2<'_, f64>,
    indices: &PyReadonlyArray1<'_, i64>,
    offsets: &PyReadonlyArray1<'_, i64>,
) -> PyResult<PolyMesh> {
    PolyMesh::new(positions(v, "V")?, faces(indices, offsets)?).map_err(to_py)
}

/// A mesh's faces as CSR numpy arrays `(indices, offsets)`.
pub fn faces_arrays<'py>(
    py: Python<'py>,
    f: &FaceList,
) -> (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<i64>>) {
    let idx: Vec<i64> = f.indices().iter().map(|&v| v as i64).collect();
    let off: Vec<i64> = f.offsets().iter().map(|&o| o as i64).collect();
    (PyArray1::from_vec(py, idx), PyArray1::from_vec(py, off))
}

pub fn vertex_array<'py>(py: Python<'py>, v: &[usize]) -> Bound<'py, PyArray1<i64>> {
    PyArray1::from_vec(py, v.iter().map(|&i| i as i64).collect())
}

/// A value of a serde enum from its JSON name (`"asap"`, `"inverse-area"`, ...): the
/// library's own spelling and its own error text for unknown names.
pub fn named<T: serde::de::DeserializeOwned>(what: &str, name: &str) -> PyResult<T> {
    serde_json::from_value(serde_json::Value::String(name.to_owned()))
        .map_err(|e| PyValueError::new_err(format!("{what}: {e}")))
}

pub fn json<T: serde::Serialize>(value: &T) -> PyResult<String> {
    serde_json::to_string(value)
        .map_err(|e| PyValueError::new_err(format!("cannot encode the report: {e}")))
}
