//! The setup objects (`Deformer`, `Interpolator`, `ShapeSpace`) and `planarize`, each a
//! mirror of the library's, with the CLI's defaults and report JSON. Heavy work (analysis,
//! factorization, solves) runs with the GIL released.

use crate::convert::{self, mesh, named, positions, positions_array, to_py, vertex_array};
use numpy::{PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use polyaffine::deform::{self, DeformOptions};
use polyaffine::interp::{self, InterpOptions};
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::{HandleSpec, ResolvedSetup, RoiSpec, Selection, Setup};
use polyaffine::shape_space::{self, EnergyMix, ShapeSpaceOptions, TrivialFilter};
use polyaffine::{Error, PolyMesh, Topology, Vec3};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use std::path::{Path, PathBuf};

/// A setup from JSON text or from a file, resolved against `mesh`. Problems found while
/// resolving name the setup file, as in the CLI.
fn resolve_setup(
    mesh: &PolyMesh,
    topo: &Topology,
    text: Option<&str>,
    path: Option<&Path>,
) -> polyaffine::Result<ResolvedSetup> {
    let setup = match (text, path) {
        (Some(t), _) => Setup::from_json(t)?,
        (None, Some(p)) => Setup::load(p)?,
        (None, None) => Setup::default(),
    };
    setup
        .resolve(mesh, topo)
        .map_err(|e| in_file(path.unwrap_or(Path::new("<setup>")), e))
}

fn in_file(path: &Path, e: Error) -> Error {
    match e {
        Error::InvalidSetup { key, message } => Error::InvalidSetup {
            key,
            message: format!("{}: {message}", path.display()),
        },
        other => other,
    }
}

#[pyclass(module = "polyaffine._polyaffine")]
pub struct Deformer {
    mesh: PolyMesh,
    topo: Topology,
    setup: ResolvedSetup,
    inner: deform::Deformer,
    /// `deform --planarize`: the planarizer, built once, with handles and outside-ROI
    /// vertices fixed.
    planarizer: Option<(Planarizer, Vec<usize>)>,
}

#[pymethods]
impl Deformer {
    #[new]
    #[pyo3(signature = (v, indices, offsets, setup_json=None, setup_path=None, energy="arap",
        lam=1.0, tol=1e-4, max_iters=50, weights="inverse-area", anderson=5, planarize=false))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        v: PyReadonlyArray2<'_, f64>,
        indices: PyReadonlyArray1<'_, i64>,
        offsets: PyReadonlyArray1<'_, i64>,
        setup_json: Option<String>,
        setup_path: Option<PathBuf>,
        energy: &str,
        lam: f64,
        tol: f64,
        max_iters: usize,
        weights: &str,
        anderson: usize,
        planarize: bool,
    ) -> PyResult<Self> {
        let mesh = mesh(&v, &indices, &offsets)?;
        let options = DeformOptions {
            energy: named("energy", energy)?,
            lambda: lam,
            weighting: named("weights", weights)?,
            tol,
            max_iters,
            anderson_depth: anderson,
        };
        py.detach(move || {
            let topo = Topology::new(mesh.faces(), mesh.num_vertices());
            let path = setup_path.as_deref();
            let setup = resolve_setup(&mesh, &topo, setup_json.as_deref(), path)?;
            let inner = deform::Deformer::new(&mesh, &setup, &options)
                .map_err(|e| in_file(path.unwrap_or(Path::new("<setup>")), e))?;
            let planarizer = if planarize {
                let fixed = setup.constrained_vertices();
                let options = PlanarizeOptions {
                    fixed: fixed.clone(),
                    ..Default::default()
                };
                Some((Planarizer::new(&mesh, &options)?, fixed))
            } else {
                None
            };
            Ok(Deformer {
                mesh,
                topo,
                setup,
                inner,
                planarizer,
            })
        })
        .map_err(to_py)
    }

    /// Solves for `targets` ((k, 3), ordered as `handle_vertices`) or, if None, the
    /// setup's current handle transforms. Returns (V, report JSON).
    #[pyo3(signature = (targets=None))]
    fn solve<'py>(
        &mut self,
        py: Python<'py>,
        targets: Option<PyReadonlyArray2<'py, f64>>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
        let targets = match targets {
            Some(t) => positions(&t, "targets")?,
            None => self.inner.targets_from_setup(&self.setup),
        };
        let (positions, report) = py
            .detach(|| -> polyaffine::Result<_> {
                let solution = self.inner.solve(&targets)?;
                let mut deform_report = solution.report;
                let mut positions = solution.positions;
                let mut planarized = None;
                if let Some((planarizer, fixed)) = &mut self.planarizer {
                    let fixed_targets: Vec<Vec3> = fixed.iter().map(|&v| positions[v]).collect();
                    let result = planarizer.solve(&positions, Some(&fixed_targets))?;
                    positions = result.positions;
                    // As in the CLI: the curve residuals describe the returned positions.
                    deform_report.set_planar_curves(polyaffine::deform::planar_curve_residuals(
                        &self.setup,
                        &self.mesh,
                        &positions,
                    ));
                    planarized = Some(result.report);
                }
                let encode = |e: serde_json::Error| {
                    Error::Numerical(format!("cannot encode the report: {e}"))
                };
                let mut report = serde_json::to_value(&deform_report).map_err(encode)?;
                if let Some(p) = planarized {
                    report["planarize"] = serde_json::to_value(&p).map_err(encode)?;
                }
                Ok((positions, report))
            })
            .map_err(to_py)?;
        Ok((positions_array(py, &positions), report.to_string()))
    }

    /// Replaces handle `i`'s motion by `spec_json`, a handle object of the setup format
    /// without a selection (`translate`, `rotate`, `scale` or `positions`). The
    /// factorization is kept: the next `solve()` only back-substitutes.
    fn set_handle(&mut self, i: usize, spec_json: &str) -> PyResult<()> {
        let n = self.setup.handles.len();
        let handle = self.setup.handles.get(i).ok_or_else(|| {
            PyIndexError::new_err(format!("handle {i} does not exist (the setup has {n})"))
        })?;
        let mut spec: HandleSpec = serde_json::from_str(spec_json)
            .map_err(|e| PyValueError::new_err(format!("handle {i}: {e}")))?;
        if spec.select != Selection::default() {
            return Err(PyValueError::new_err(format!(
                "handle {i}: a new motion cannot change the handle's vertices"
            )));
        }
        // Resolve through the setup format itself, so the transform means exactly what
        // it means in a setup file (centre defaults to the handle's rest centroid, ...).
        spec.select.vertices = Some(handle.vertices.clone());
        let one = Setup {
            roi: RoiSpec::Select(Selection {
                vertices: Some(handle.vertices.clone()),
                ..Default::default()
            }),
            handles: vec![spec],
            ..Default::default()
        };
        let resolved = one
            .resolve(&self.mesh, &self.topo)
            .map_err(|e| to_py(in_file(Path::new(&format!("handle {i}")), e)))?;
        self.setup.handles[i].motion = resolved.handles[0].motion.clone();
        Ok(())
    }

    /// The handle vertices in the order `solve` expects targets.
    #[getter]
    fn handle_vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        vertex_array(py, self.inner.handle_vertices())
    }

    /// Vertex lists of the handles, in setup order.
    #[getter]
    fn handles<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, PyArray1<i64>>> {
        self.setup
            .handles
            .iter()
            .map(|h| vertex_array(py, &h.vertices))
            .collect()
    }

    /// Handle targets from the setup's current transforms, (k, 3).
    fn setup_targets<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        positions_array(py, &self.inner.targets_from_setup(&self.setup))
    }

    /// Forgets the warm start: the next solve starts from the rest pose.
    fn reset(&mut self) {
        self.inner.reset();
    }
}

/// `planarize`: (V, report JSON). `fixed` are vertex indices that stay where they are;
/// a setup (JSON or file) holds its handles (moved to their targets) and everything
/// outside its ROI, as `planarize --fixed`.
#[pyfunction]
#[pyo3(signature = (v, indices, offsets, fixed=None, setup_json=None, setup_path=None,
    tol=1e-8, closeness=1.0, fairness=0.0, max_iters=100))]
#[allow(clippy::too_many_arguments)]
pub fn planarize<'py>(
    py: Python<'py>,
    v: PyReadonlyArray2<'py, f64>,
    indices: PyReadonlyArray1<'py, i64>,
    offsets: PyReadonlyArray1<'py, i64>,
    fixed: Option<PyReadonlyArray1<'py, i64>>,
    setup_json: Option<String>,
    setup_path: Option<PathBuf>,
    tol: f64,
    closeness: f64,
    fairness: f64,
    max_iters: usize,
) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
    let mesh = mesh(&v, &indices, &offsets)?;
    let nv = mesh.num_vertices();
    let fixed: Option<Vec<usize>> = match fixed {
        None => None,
        Some(f) => Some(
            f.as_array()
                .iter()
                .map(|&i| {
                    if i < 0 || i as usize >= nv {
                        Err(PyValueError::new_err(format!(
                            "fixed: vertex {i} does not exist (the mesh has {nv} vertices)"
                        )))
                    } else {
                        Ok(i as usize)
                    }
                })
                .collect::<PyResult<_>>()?,
        ),
    };
    let result = py
        .detach(move || {
            let (fixed, targets) = if setup_json.is_some() || setup_path.is_some() {
                let topo = Topology::new(mesh.faces(), mesh.num_vertices());
                let setup =
                    resolve_setup(&mesh, &topo, setup_json.as_deref(), setup_path.as_deref())?;
                let (f, t) = setup.fixed_targets(&mesh.positions);
                (f, Some(t))
            } else {
                (fixed.unwrap_or_default(), None)
            };
            let options = PlanarizeOptions {
                tolerance: tol,
                closeness,
                fairness,
                fixed,
                max_iterations: max_iters,
                ..PlanarizeOptions::default()
            };
            Planarizer::new(&mesh, &options)?.solve(&mesh.positions, targets.as_deref())
        })
        .map_err(to_py)?;
    Ok((
        positions_array(py, &result.positions),
        convert::json(&result.report)?,
    ))
}

#[pyclass(module = "polyaffine._polyaffine")]
pub struct Interpolator {
    inner: interp::Interpolator,
}

/// A frame's report, as one entry of `interpolate`'s report.json (without `file`).
#[derive(serde::Serialize)]
struct FrameReport {
    output_planarity: polyaffine::quality::PlanaritySummary,
    max_constraint_error: f64,
    solve_ms: f64,
}

fn frame_result<'py>(
    py: Python<'py>,
    frame: interp::Frame,
) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
    let report = FrameReport {
        output_planarity: frame.output_planarity,
        max_constraint_error: frame.max_constraint_error,
        solve_ms: frame.solve_ms,
    };
    Ok((
        positions_array(py, &frame.positions),
        convert::json(&report)?,
    ))
}

#[pymethods]
impl Interpolator {
    #[new]
    #[pyo3(signature = (v, indices, offsets, targets, lam=1.0, weights="inverse-area"))]
    fn new(
        py: Python<'_>,
        v: PyReadonlyArray2<'_, f64>,
        indices: PyReadonlyArray1<'_, i64>,
        offsets: PyReadonlyArray1<'_, i64>,
        targets: Vec<PyReadonlyArray2<'_, f64>>,
        lam: f64,
        weights: &str,
    ) -> PyResult<Self> {
        let source = mesh(&v, &indices, &offsets)?;
        let targets = targets
            .iter()
            .enumerate()
            .map(|(k, t)| {
                let p = positions(t, &format!("targets[{k}]"))?;
                if p.len() != source.num_vertices() {
                    return Err(PyValueError::new_err(format!(
                        "targets[{k}] has {} vertices, the source has {}",
                        p.len(),
                        source.num_vertices()
                    )));
                }
                source.with_positions(p).map_err(to_py)
            })
            .collect::<PyResult<Vec<_>>>()?;
        let options = InterpOptions {
            lambda: lam,
            weighting: named("weights", weights)?,
            ..InterpOptions::default()
        };
        let inner = py
            .detach(|| interp::Interpolator::new(&source, &targets, &options))
            .map_err(to_py)?;
        Ok(Interpolator { inner })
    }

    /// The frame at t (one target): (V, frame report JSON).
    fn frame<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
        let frame = py.detach(|| self.inner.frame(t)).map_err(to_py)?;
        frame_result(py, frame)
    }

    /// A blend with one weight per target: (V, frame report JSON).
    fn blend<'py>(
        &mut self,
        py: Python<'py>,
        weights: Vec<f64>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
        let frame = py.detach(|| self.inner.blend(&weights)).map_err(to_py)?;
        frame_result(py, frame)
    }

    #[getter]
    fn num_targets(&self) -> usize {
        self.inner.num_targets()
    }
}

/// (eigenvalues (k,), displacements (k, n, 3)).
type Modes<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray3<f64>>);

#[pyclass(module = "polyaffine._polyaffine")]
pub struct ShapeSpace {
    mesh: PolyMesh,
    options: ShapeSpaceOptions,
    inner: shape_space::ShapeSpace,
}

fn trivial_filter(name: &str) -> PyResult<TrivialFilter> {
    match name {
        "affine" => Ok(TrivialFilter::AFFINE),
        "similarity" => Ok(TrivialFilter::SIMILARITY),
        "none" => Ok(TrivialFilter::NONE),
        other => Err(PyValueError::new_err(format!(
            "trivial: unknown filter '{other}' (use affine, similarity or none)"
        ))),
    }
}

#[pymethods]
impl ShapeSpace {
    #[new]
    #[pyo3(signature = (v, indices, offsets, similarity=1.0, dirichlet=1.0, modes=8, tol=None,
        trivial="affine", solver="auto"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        v: PyReadonlyArray2<'_, f64>,
        indices: PyReadonlyArray1<'_, i64>,
        offsets: PyReadonlyArray1<'_, i64>,
        similarity: f64,
        dirichlet: f64,
        modes: usize,
        tol: Option<f64>,
        trivial: &str,
        solver: &str,
    ) -> PyResult<Self> {
        let mesh = mesh(&v, &indices, &offsets)?;
        let options = ShapeSpaceOptions {
            energy: EnergyMix {
                similarity,
                dirichlet,
            },
            modes,
            tol,
            trivial: trivial_filter(trivial)?,
            solver: named("solver", solver)?,
        };
        let inner = py
            .detach(|| shape_space::ShapeSpace::new(&mesh, &options))
            .map_err(to_py)?;
        Ok(ShapeSpace {
            mesh,
            options,
            inner,
        })
    }

    /// The first k modes: (eigenvalues (k,), displacements (k, n, 3) in mesh units, the
    /// motion at amplitude 1, i.e. `at(i, ·, 1, 0) - origin()`). Asking for more modes than
    /// were computed recomputes the space with k modes.
    fn modes<'py>(&mut self, py: Python<'py>, k: usize) -> PyResult<Modes<'py>> {
        if k > self.inner.modes().len() && k > self.options.modes {
            let mut options = self.options.clone();
            options.modes = k;
            let mesh = &self.mesh;
            self.inner = py
                .detach(|| shape_space::ShapeSpace::new(mesh, &options))
                .map_err(to_py)?;
            self.options = options;
        }
        let have = self.inner.modes().len();
        if k > have {
            return Err(PyValueError::new_err(format!(
                "{k} modes asked for, the shape space has {have} non-trivial modes"
            )));
        }
        let nv = self.mesh.num_vertices();
        let origin = self.inner.origin();
        let mut disp = Vec::with_capacity(k * nv * 3);
        for i in 0..k {
            let x = self.inner.along_modes(&[(i, 1.0)]).map_err(to_py)?;
            for (p, o) in x.iter().zip(&origin) {
                disp.extend_from_slice(&[p.x - o.x, p.y - o.y, p.z - o.z]);
            }
        }
        let eig: Vec<f64> = self.inner.modes()[..k]
            .iter()
            .map(|m| m.eigenvalue)
            .collect();
        let d = numpy::ndarray::Array3::from_shape_vec((k, nv, 3), disp).expect("k·n·3 values");
        Ok((
            PyArray1::from_vec(py, eig),
            PyArray3::from_owned_array(py, d),
        ))
    }

    /// origin + u·mode_i + v·mode_j (amplitudes in bbox diagonals), mesh units.
    fn at<'py>(
        &self,
        py: Python<'py>,
        i: usize,
        j: usize,
        u: f64,
        v: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let x = self.inner.at((i, j), u, v).map_err(to_py)?;
        Ok(positions_array(py, &x))
    }

    /// The expansion point (the input mesh, relaxed), mesh units.
    fn origin<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        positions_array(py, &self.inner.origin())
    }

    /// The report (explore's modes.json keys), as JSON.
    fn report_json(&self) -> PyResult<String> {
        convert::json(self.inner.report())
    }
}
