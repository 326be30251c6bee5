//! The native module `polyaffine._polyaffine`. It is a thin layer over the library: every
//! computation is a `polyaffine` call, run with the GIL released (`Python::detach`), and
//! every error is the library's located message (see `convert::to_py`). Reports cross as
//! the same JSON the CLI writes (`deform --report`, `planarize --report`, `info --json`,
//! ...), decoded into dicts by the Python layer, so the key names have one definition.
//! The user-facing API, with docstrings and input coercion, is `python/polyaffine/`.

mod convert;
mod solvers;

use convert::{faces_arrays, mesh, positions_array, to_py};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use polyaffine::info::MeshInfo;
use polyaffine::io;
use pyo3::prelude::*;
use std::path::PathBuf;

type MeshArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<i64>>,
    bool,
);

/// (V, indices, offsets, one_based) of a mesh file.
#[pyfunction]
fn read_mesh(py: Python<'_>, path: PathBuf) -> PyResult<MeshArrays<'_>> {
    let loaded = py.detach(|| io::read_mesh(&path)).map_err(to_py)?;
    let (idx, off) = faces_arrays(py, loaded.mesh.faces());
    Ok((
        positions_array(py, &loaded.mesh.positions),
        idx,
        off,
        loaded.one_based,
    ))
}

/// Writes a mesh atomically (format from the extension).
#[pyfunction]
fn write_mesh(
    py: Python<'_>,
    path: PathBuf,
    v: PyReadonlyArray2<'_, f64>,
    indices: PyReadonlyArray1<'_, i64>,
    offsets: PyReadonlyArray1<'_, i64>,
) -> PyResult<()> {
    let m = mesh(&v, &indices, &offsets)?;
    py.detach(|| io::write_mesh(&path, &m)).map_err(to_py)
}

/// `info --json` of arrays (one_based is false: arrays are 0-based).
#[pyfunction]
fn info_json(
    py: Python<'_>,
    v: PyReadonlyArray2<'_, f64>,
    indices: PyReadonlyArray1<'_, i64>,
    offsets: PyReadonlyArray1<'_, i64>,
) -> PyResult<String> {
    let m = mesh(&v, &indices, &offsets)?;
    let info = py.detach(|| MeshInfo::compute(&m, false));
    convert::json(&info)
}

/// `info --json` of a mesh file.
#[pyfunction]
fn info_file_json(py: Python<'_>, path: PathBuf) -> PyResult<String> {
    let info = py
        .detach(|| io::read_mesh(&path).map(|l| MeshInfo::compute(&l.mesh, l.one_based)))
        .map_err(to_py)?;
    convert::json(&info)
}

/// Per-face planarity in percent (the paper's measure; 0 for triangles).
#[pyfunction]
fn planarity<'py>(
    py: Python<'py>,
    v: PyReadonlyArray2<'py, f64>,
    indices: PyReadonlyArray1<'py, i64>,
    offsets: PyReadonlyArray1<'py, i64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let m = mesh(&v, &indices, &offsets)?;
    let p = py.detach(|| polyaffine::quality::face_planarity(&m));
    Ok(PyArray1::from_vec(py, p))
}

/// The README's benchmark setup (`Setup::slab_bend`) as setup JSON.
#[pyfunction]
fn slab_bend_setup(
    v: PyReadonlyArray2<'_, f64>,
    indices: PyReadonlyArray1<'_, i64>,
    offsets: PyReadonlyArray1<'_, i64>,
    degrees: f64,
) -> PyResult<String> {
    let m = mesh(&v, &indices, &offsets)?;
    convert::json(&polyaffine::setup::Setup::slab_bend(&m, degrees))
}

#[pymodule]
fn _polyaffine(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add(
        "NumericalError",
        m.py().get_type::<convert::NumericalError>(),
    )?;
    m.add_function(wrap_pyfunction!(read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(write_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(info_json, m)?)?;
    m.add_function(wrap_pyfunction!(info_file_json, m)?)?;
    m.add_function(wrap_pyfunction!(planarity, m)?)?;
    m.add_function(wrap_pyfunction!(slab_bend_setup, m)?)?;
    m.add_function(wrap_pyfunction!(solvers::planarize, m)?)?;
    m.add_class::<solvers::Deformer>()?;
    m.add_class::<solvers::Interpolator>()?;
    m.add_class::<solvers::ShapeSpace>()?;
    Ok(())
}
