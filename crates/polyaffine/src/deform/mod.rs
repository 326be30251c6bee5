//! Handle-driven ARAP/ASAP deformation with per-face affine maps (paper §3).
//!
//! Shaped as precompute + solve (like libigl's `arap_precomputation` / `arap_solve`):
//! [`Deformer::new`] normalizes the mesh, builds the compatibility operators and factors
//! the global matrix once; [`Deformer::solve`] iterates local and global steps for new
//! handle positions, warm-started from the previous solution, with no refactorization.
//!
//! # Weights and the meaning of λ
//! The objective (eq. 6) is evaluated on the mesh scaled to unit bounding-box diagonal, with
//! both terms normalized so that λ means the same on every mesh, whatever its units and
//! resolution:
//! - face term: w_f / Σ_g w_g (inverse area by default, as in the paper; area or uniform
//!   on request), so it is a weighted *mean* of ‖A_f − T_f‖² and does not grow with the
//!   face count;
//! - Dirichlet term: κ (|e| / |e*|) / (total area), with e* the dual edge between the face
//!   centroids. This is the standard discretization of κ (L²/Area) ∫ ‖∇A‖² dA (L = 1, the
//!   unit diagonal), so it converges under refinement instead of vanishing (as a
//!   count-normalized sum would). κ = [`weights::DIRICHLET_STIFFNESS`] = 0.01 is a fixed
//!   reference bending stiffness (a plate a tenth of the diagonal thick).
//!
//! With these, λ = 1 is a good default (fast convergence, near-rigid faces); smaller λ is
//! more rigid and slower; see the README table.

mod anderson;
pub(crate) mod global;
mod handles;
mod iterate;
mod krylov;
pub mod local;
mod planar_energy;
pub mod planar_space;
pub mod weights;

pub use weights::{FaceWeighting, FairnessWeights};

pub use local::Energy;
pub use planar_space::{PlanarSpaceDeformer, PlanarSpaceOptions, Space, SpaceReport};

use crate::affine::CompatibilitySystem;
use crate::error::{Element, Error, Result};
use crate::mesh::{PolyMesh, Topology, Vec3};
use crate::quality::{self, PlanaritySummary};
use crate::setup::{PlanarCurve, ResolvedSetup};
use global::{GlobalSystem, NONE, Problem};
use local::Quat;
use nalgebra::{Matrix3, Rotation3, Unit};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Options of a [`Deformer`]; the defaults are the CLI's (ARAP, λ = 1, inverse-area weights,
/// tol 1e-4, 50 iterations, Anderson depth 5).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DeformOptions {
    /// The rigidity target T_f of each face: closest rotation (ARAP) or similarity (ASAP).
    pub energy: Energy,
    /// Weight of the Dirichlet (bending) regularization, eq. 6.
    pub lambda: f64,
    /// Face weights w_f of the rigidity term (eq. 4).
    pub weighting: FaceWeighting,
    /// Stop when the largest vertex move in an iteration is below `tol` × bbox diagonal.
    pub tol: f64,
    /// Largest number of local/global iterations.
    pub max_iters: usize,
    /// Anderson acceleration history depth (0 disables it).
    pub anderson_depth: usize,
}

impl Default for DeformOptions {
    fn default() -> Self {
        DeformOptions {
            energy: Energy::Arap,
            lambda: 1.0,
            weighting: FaceWeighting::InverseArea,
            tol: 1e-4,
            max_iters: 50,
            anderson_depth: 5,
        }
    }
}

/// Wall-clock times of a solve, milliseconds (`timings_ms` in the report).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Timings {
    /// [`Deformer::new`] without the factorization.
    pub setup: f64,
    /// Numeric factorization of the global matrix (in [`Deformer::new`]).
    pub factorize: f64,
    /// Mean time per local/global iteration of this solve.
    pub per_iteration: f64,
    /// The whole solve.
    pub total: f64,
}

/// Where the time of one solve went, per iteration (milliseconds, means over the
/// iterations of the solve), and the size of the factor.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct StepProfile {
    /// Local step and energy evaluation (closest rotations/similarities).
    pub local_ms: f64,
    /// Right-hand-side assembly of the global step.
    pub rhs_ms: f64,
    /// First back-substitution of the global step (with the warm-start residual).
    pub solve_ms: f64,
    /// Refinement to the result's accuracy (GMRES cycles: residual products and further
    /// back-substitutions).
    pub refine_ms: f64,
    /// Anderson extrapolation (without the energy evaluation of its candidate).
    pub anderson_ms: f64,
    /// Refinement back-substitutions per iteration.
    pub refine_steps: f64,
    /// Refinements skipped per iteration: the residual sat at the least-squares violation
    /// of inconsistent constraints, which two refinements in a row did not lower by 1 %.
    pub skipped_refinements: f64,
    /// Stored entries of the LDLᵀ factor(s).
    pub factor_nnz: usize,
    /// The fill-reducing ordering of the factor (of the largest one, if several).
    pub ordering: crate::FillOrdering,
    /// Stored entries the factor(s) would have had on AMD's order, and on METIS's (0: not
    /// analysed: not asked for by the ordering policy, or METIS below its size threshold);
    /// one of them is `factor_nnz`.
    pub factor_nnz_amd: usize,
    /// See `factor_nnz_amd`.
    pub factor_nnz_metis: usize,
}

/// The report of one solve; its JSON keys are a contract (`deform --report`).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct DeformReport {
    /// Local/global iterations run.
    pub iterations: usize,
    /// Whether the largest vertex move fell below `tol` × diagonal before `max_iters`.
    pub converged: bool,
    /// The objective (eq. 6) at the result, on the mesh scaled to unit diagonal.
    pub energy: f64,
    /// Area-weighted RMS of ‖A_f − T_f‖_F over the faces in the ROI, T_f from the energy.
    pub rigidity_error: f64,
    /// Planarity of the rest mesh.
    pub input_planarity: PlanaritySummary,
    /// Planarity of the result.
    pub output_planarity: PlanaritySummary,
    /// Largest |(p_i − p_j) A_f − (q_i − q_j)| over all halfedges / bbox diagonal.
    pub max_constraint_error: f64,
    /// Largest distance of a handle vertex from its target / bbox diagonal.
    pub max_handle_error: f64,
    /// Where the time went.
    pub timings_ms: Timings,
    /// Energy after each iteration; the last entry is the result's. Non-increasing up to
    /// round-off when the constraints are consistent (tests/deform.rs), except that with
    /// [`Deformer::set_lazy_polish`] the last entry may exceed the one before. With
    /// inconsistent constraints (an edit outside the affine space) it can rise (README,
    /// "Local step and stopping").
    pub energy_history: Vec<f64>,
    /// Iterations whose Anderson-accelerated step was accepted.
    pub accelerated_iterations: usize,
    /// Unknowns of the global step (free vertex positions and face normal images), summed
    /// over its systems.
    pub unknowns: usize,
    /// Compatibility rows of the global step, summed over its systems (without the
    /// eliminated ones).
    pub constraints: usize,
    /// Faces (non-planar quads) whose normal image m_f and compatibility row were
    /// eliminated from the global step, summed over its systems (`deform/global.rs`).
    #[serde(default)]
    pub eliminated_faces: usize,
    /// Per-iteration cost breakdown (`bench deform` prints its medians).
    pub profile: StepProfile,
    /// The largest `residual` of `planar_curves` (0 with no curves).
    #[serde(default)]
    pub planar_curve_residual: f64,
    /// How far each planar curve of the setup (paper §3.4) ended from its plane.
    #[serde(default)]
    pub planar_curves: Vec<PlanarCurveResidual>,
}

impl DeformReport {
    /// Sets `planar_curves` and their largest residual `planar_curve_residual` together
    /// (e.g. for positions that were changed after the solve, by `planarize`).
    pub fn set_planar_curves(&mut self, curves: Vec<PlanarCurveResidual>) {
        self.planar_curve_residual = curves.iter().map(|c| c.residual).fold(0.0, f64::max);
        self.planar_curves = curves;
    }
}

/// How far one planar curve of a setup is from its plane (the prescribed one, or its
/// vertices' least-squares plane: [`quality::distance_from_plane`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarCurveResidual {
    /// The curve's index in the setup.
    pub index: usize,
    /// Largest distance of its vertices from the plane / bbox diagonal of the rest mesh.
    pub residual: f64,
    /// Its vertices the setup holds (handle vertices and vertices outside the ROI): when
    /// they are off the plane, the curve cannot reach it.
    pub held_vertices: usize,
    /// Its vertex count.
    pub vertices: usize,
}

/// The residual of every planar curve of `setup` at `positions` (one per vertex of `mesh`,
/// the rest mesh the setup was resolved on), over the rest mesh's bbox diagonal.
pub fn planar_curve_residuals(
    setup: &ResolvedSetup,
    mesh: &PolyMesh,
    positions: &[Vec3],
) -> Vec<PlanarCurveResidual> {
    curve_residuals(&setup.planar_curves, &held_flags(setup), mesh, positions)
}

fn held_flags(setup: &ResolvedSetup) -> Vec<bool> {
    let mut held = vec![false; setup.in_roi.len()];
    for v in setup.constrained_vertices() {
        held[v] = true;
    }
    held
}

fn curve_residuals(
    curves: &[PlanarCurve],
    held: &[bool],
    mesh: &PolyMesh,
    positions: &[Vec3],
) -> Vec<PlanarCurveResidual> {
    let diag = quality::bounding_box_diagonal(&mesh.positions).max(f64::MIN_POSITIVE);
    curves
        .iter()
        .enumerate()
        .map(|(index, c)| {
            let pts: Vec<Vec3> = c.vertices.iter().map(|&v| positions[v]).collect();
            PlanarCurveResidual {
                index,
                residual: quality::distance_from_plane(&pts, c.plane) / diag,
                held_vertices: c.vertices.iter().filter(|&&v| held[v]).count(),
                vertices: c.vertices.len(),
            }
        })
        .collect()
}

/// The result of [`Deformer::solve`].
#[derive(Debug, Clone)]
pub struct Solution {
    /// Deformed positions, one per mesh vertex, in the mesh's own units.
    pub positions: Vec<Vec3>,
    /// Per-face affine maps (row convention, q = p A_f + t_f), in the mesh's own units.
    pub maps: Vec<Matrix3<f64>>,
    /// Iterations, errors, planarity and timings of the solve.
    pub report: DeformReport,
}

/// Precomputed handle-driven deformation of one mesh with one setup.
pub struct Deformer {
    rest: PolyMesh,
    options: DeformOptions,
    /// Normalization: internal = frame · (p − centre) / scale.
    centre: Vec3,
    scale: f64,
    frame: Rotation3<f64>,
    /// Rest positions in internal units.
    rest_n: Vec<Vec3>,
    compat: CompatibilitySystem,
    polygon_vertices: Vec<Vec<usize>>,
    num_faces: usize,
    active: Vec<bool>,
    weights: Vec<f64>,
    dirichlet: Vec<(usize, usize, f64)>,
    systems: Vec<GlobalSystem>,
    handle_vertices: Vec<usize>,
    /// Per handle: its range in `handle_vertices`, and the current targets of all handle
    /// vertices (mesh units) for [`Deformer::set_handle_transform`] (see `handles.rs`).
    handle_ranges: Vec<std::ops::Range<usize>>,
    handle_targets: Vec<Vec3>,
    /// Held coordinates from prescribed curve planes: (vertex, internal z).
    plane_held: Vec<(usize, f64)>,
    input_planarity: PlanaritySummary,
    /// The setup's planar curves, and per vertex whether the setup holds it (for the
    /// report's curve residuals).
    planar_curves: Vec<PlanarCurve>,
    held: Vec<bool>,
    /// Warm start: last solution's internal positions and normal images.
    warm: Option<(Vec<Vec3>, Vec<Vec3>)>,
    /// The local step's rotations at the warm start's positions (its next warm start:
    /// `local::closest_rotation_from`), or empty.
    rotations: Vec<Quat>,
    setup_ms: f64,
    factorize_ms: f64,
    /// Skip the final exact step unless the iterations converged (interactive editing).
    lazy_polish: bool,
}

impl Deformer {
    /// The regularization δ of the multiplier block of the global KKT system that
    /// [`Deformer::new`] uses. Every iterate is refined to the result's accuracy (see
    /// `solve_with_progress`); δ trades the accuracy of the first back-substitution against
    /// the contraction of the refinement on nearly dependent rows (δ / (δ + σ²) per step).
    /// docs/performance.md gives the refinement steps per iteration at other δ
    /// (`bench deform --kkt-delta`).
    pub const KKT_DELTA: f64 = 1e-9;

    /// Validates the setup, builds the compatibility operators and factors the global
    /// matrix (once).
    pub fn new(mesh: &PolyMesh, setup: &ResolvedSetup, options: &DeformOptions) -> Result<Self> {
        Self::with_kkt_delta(mesh, setup, options, Self::KKT_DELTA)
    }

    /// The smallest |c_f| / ‖row‖ (the m_f coefficient of a quad's compatibility row,
    /// proportional to its rest non-planarity) at which [`Deformer::new`] eliminates the
    /// quad's normal image and row from the global step: an exact reformulation that, on
    /// a mesh of non-planar quads, makes the global matrix SPD (no multipliers, no δ;
    /// refinement only when the residual check asks). Its rounding error grows like
    /// ε/c_f², which is why near-planar quads below the threshold keep their rows.
    /// docs/performance.md measures it (`bench deform --elimination`).
    pub const ELIMINATION_THRESHOLD: f64 = GlobalSystem::ELIMINATION_THRESHOLD;

    /// [`Deformer::new`] with another multiplier-block regularization δ > 0 (for
    /// `bench deform --kkt-delta`, which measures its effect on the refinement).
    pub fn with_kkt_delta(
        mesh: &PolyMesh,
        setup: &ResolvedSetup,
        options: &DeformOptions,
        delta: f64,
    ) -> Result<Self> {
        Self::with_global_options(mesh, setup, options, delta, Self::ELIMINATION_THRESHOLD)
    }

    /// [`Deformer::with_kkt_delta`] with another elimination threshold (≥ 0;
    /// `f64::INFINITY` keeps every row and m_f: the plain KKT system). For `bench deform
    /// --elimination` and for tests that compare both forms of the global step.
    pub fn with_global_options(
        mesh: &PolyMesh,
        setup: &ResolvedSetup,
        options: &DeformOptions,
        delta: f64,
        elimination_threshold: f64,
    ) -> Result<Self> {
        let t0 = Instant::now();
        check_options(options)?;
        if !(delta.is_finite() && delta > 0.0) {
            return Err(Error::invalid_setup(format!(
                "kkt-delta must be a positive number, got {delta}"
            )));
        }
        if !(elimination_threshold >= 0.0) {
            return Err(Error::invalid_setup(format!(
                "elimination must be a non-negative number (inf: none), got \
                 {elimination_threshold}"
            )));
        }
        let nv = mesh.num_vertices();
        if setup.in_roi.len() != nv {
            return Err(Error::invalid_setup(format!(
                "setup was resolved for {} vertices, the mesh has {nv}",
                setup.in_roi.len()
            )));
        }
        let topo = Topology::new(mesh.faces(), nv);
        if let Some(&e) = topo.non_manifold_edges.first() {
            let [a, b] = topo.edges[e].vertices;
            return Err(Error::invalid_mesh(
                Element::Edge(a, b),
                format!("edge {a}-{b} is shared by more than two faces (non-manifold)"),
            ));
        }

        // Prescribed curve planes must share one normal: we rotate the problem so that it
        // is the z axis, which keeps x, y and z separable (z then holds extra values).
        let plane_normal = {
            let mut n: Option<Vec3> = None;
            for (k, c) in setup.planar_curves.iter().enumerate() {
                if let Some((pn, _)) = c.plane {
                    match n {
                        None => n = Some(pn),
                        Some(n0) if n0.cross(&pn).norm() < 1e-9 => {}
                        Some(_) => {
                            return Err(Error::invalid_setup(format!(
                                "planar curve {k}: all prescribed planes must be parallel \
                                 (omit \"plane\" to keep a curve planar in a free plane)"
                            )));
                        }
                    }
                }
            }
            n
        };
        let frame = match plane_normal {
            Some(n) => Rotation3::rotation_between(&n, &Vec3::z()).unwrap_or_else(|| {
                Rotation3::from_axis_angle(&Unit::new_normalize(Vec3::x()), std::f64::consts::PI)
            }),
            None => Rotation3::identity(),
        };
        let (lo, hi) = quality::bounding_box(&mesh.positions);
        let centre = (lo + hi) * 0.5;
        let diag = (hi - lo).norm();
        if !(diag > 0.0) {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                "the mesh has zero extent",
            ));
        }
        let scale = diag;
        let to_internal = |p: Vec3| frame * ((p - centre) / scale);
        let rest_n: Vec<Vec3> = mesh.positions.iter().map(|&p| to_internal(p)).collect();
        let rest_internal = mesh.with_positions(rest_n.clone())?;

        // Active faces: those touching the ROI. Their rest geometry must define a frame.
        let nf = mesh.num_faces();
        let mut active: Vec<bool> = (0..nf)
            .map(|f| mesh.face(f).iter().any(|&v| setup.in_roi[v]))
            .collect();
        if !active.iter().any(|&a| a) {
            return Err(Error::invalid_setup(
                "the region of interest touches no face",
            ));
        }
        let mut compat =
            CompatibilitySystem::build(&rest_internal, Some(&active)).map_err(|(f, why)| {
                // Faces outside the ROI keep the identity map and may be degenerate.
                Error::invalid_setup(format!(
                    "face {f} inside the region of interest is degenerate: {why}"
                ))
            })?;
        let mut polygon_vertices: Vec<Vec<usize>> =
            mesh.faces().iter().map(|f| f.to_vec()).collect();

        // Free-plane curves become pseudo-faces with their own map (§3.4).
        let mut plane_held = Vec::new();
        for (k, c) in setup.planar_curves.iter().enumerate() {
            match c.plane {
                Some((_, point)) => {
                    let z = (frame * ((point - centre) / scale)).z;
                    // Vertices outside the ROI stay where they are, on the plane or not.
                    for &v in c.vertices.iter().filter(|&&v| setup.in_roi[v]) {
                        plane_held.push((v, z));
                    }
                }
                None => {
                    let pts: Vec<Vec3> = c.vertices.iter().map(|&v| rest_n[v]).collect();
                    let mut va = Vec3::zeros();
                    if c.closed {
                        for i in 0..pts.len() {
                            va += pts[i].cross(&pts[(i + 1) % pts.len()]) * 0.5;
                        }
                    }
                    compat
                        .push_polygon(&pts, va, c.closed)
                        .map_err(|why| Error::invalid_setup(format!("planar curve {k}: {why}")))?;
                    polygon_vertices.push(c.vertices.clone());
                    active.push(c.vertices.iter().any(|&v| setup.in_roi[v]));
                }
            }
        }

        let FairnessWeights {
            mut faces,
            dirichlet,
        } = FairnessWeights::new(&topo, &compat, &rest_n, &active[..nf], options.weighting);
        let mean_w = faces.iter().sum::<f64>() / nf as f64;
        // Curve maps only need a little energy to fix their normal fibre.
        for p in nf..polygon_vertices.len() {
            faces.push(if active[p] { 1e-3 * mean_w } else { 0.0 });
        }
        let weights = faces;

        // Held vertices: handles and everything outside the ROI; z also holds prescribed
        // plane values.
        let mut held = vec![false; nv];
        let mut handle_vertices = Vec::new();
        let mut handle_ranges = Vec::with_capacity(setup.handles.len());
        for h in &setup.handles {
            let start = handle_vertices.len();
            for &v in &h.vertices {
                held[v] = true;
                handle_vertices.push(v);
            }
            handle_ranges.push(start..handle_vertices.len());
        }
        let handle_targets = handles::setup_targets(setup, &mesh.positions)?;
        for v in 0..nv {
            if !setup.in_roi[v] {
                held[v] = true;
            }
        }
        // Every component with active faces needs a held vertex, or the translation (and
        // more) is free and the problem has no unique answer.
        let mut comp_held = vec![false; topo.num_components];
        let mut comp_active = vec![false; topo.num_components];
        for f in 0..nf {
            let c = topo.face_component[f];
            comp_active[c] |= active[f];
            comp_held[c] |= mesh.face(f).iter().any(|&v| held[v]);
        }
        if let Some(c) = (0..topo.num_components).find(|&c| comp_active[c] && !comp_held[c]) {
            return Err(Error::invalid_setup(format!(
                "connected component {c} has no handle and no vertex outside the region of \
                 interest, so its position is undetermined"
            )));
        }
        let problem = Problem {
            compat: &compat,
            polygon_vertices: &polygon_vertices,
            active: &active,
            weights: &weights,
            dirichlet: &dirichlet,
            lambda: options.lambda,
            deviation_dirichlet: false,
            vertex_rows: &[],
        };
        // δ: see `Deformer::KKT_DELTA`.
        let mut systems = Vec::new();
        if plane_held.is_empty() {
            systems.push(GlobalSystem::with_options(
                &problem,
                vec![0, 1, 2],
                &held,
                delta,
                elimination_threshold,
            )?);
        } else {
            systems.push(GlobalSystem::with_options(
                &problem,
                vec![0, 1],
                &held,
                delta,
                elimination_threshold,
            )?);
            let mut held_z = held.clone();
            for &(v, _) in &plane_held {
                held_z[v] = true;
            }
            systems.push(GlobalSystem::with_options(
                &problem,
                vec![2],
                &held_z,
                delta,
                elimination_threshold,
            )?);
        }
        for s in &mut systems {
            s.set_warm_start(true);
        }
        let factorize_ms = systems.iter().map(|s| s.factorize_ms).sum();
        let setup_ms = t0.elapsed().as_secs_f64() * 1e3 - factorize_ms;
        Ok(Deformer {
            input_planarity: PlanaritySummary::of_mesh(mesh),
            rest: mesh.clone(),
            options: options.clone(),
            centre,
            scale,
            frame,
            rest_n,
            compat,
            polygon_vertices,
            num_faces: nf,
            active,
            weights,
            dirichlet,
            systems,
            handle_vertices,
            handle_ranges,
            handle_targets,
            plane_held,
            planar_curves: setup.planar_curves.clone(),
            held: held_flags(setup),
            warm: None,
            rotations: Vec::new(),
            setup_ms,
            factorize_ms,
            lazy_polish: false,
        })
    }

    /// The handle vertices, in the order `solve` expects their targets (handle by handle,
    /// each handle's vertices in setup order).
    pub fn handle_vertices(&self) -> &[usize] {
        &self.handle_vertices
    }

    /// Targets for `handle_vertices` from the setup's transforms or explicit positions.
    pub fn targets_from_setup(&self, setup: &ResolvedSetup) -> Vec<Vec3> {
        setup
            .handles
            .iter()
            .flat_map(|h| h.targets(&self.rest.positions))
            .collect()
    }

    /// The options the deformer was built with.
    pub fn options(&self) -> &DeformOptions {
        &self.options
    }

    /// Numeric factorizations of the global systems so far: one per system (one for x, y,
    /// z together, or two when a prescribed curve plane holds z apart), all in
    /// [`Deformer::new`]; solves and handle moves only back-substitute.
    pub fn numeric_factorizations(&self) -> usize {
        self.systems
            .iter()
            .map(|s| s.numeric_factorizations())
            .sum()
    }

    /// With `lazy`, each iterate's global step takes a single refinement step instead of
    /// refining to the result's accuracy, so a [`Deformer::solve`] that stops at
    /// `max_iters` before converging returns a cheap iterate whose constraints hold to
    /// that step's accuracy (residual ~1e-10); a converged solve ends with one exact global
    /// step (its energy is the history's last entry, which may then exceed the one before
    /// by the iterates' infeasibility). For editors that call `solve` in short warm-started
    /// slices. Off by default: then every iterate is feasible and the history monotone.
    pub fn set_lazy_polish(&mut self, lazy: bool) {
        self.lazy_polish = lazy;
    }

    /// Forgets the warm start: the next solve starts from the rest pose.
    pub fn reset(&mut self) {
        self.warm = None;
        // The local step's start rotations change its results by round-off only, but a
        // reset Deformer must solve bit for bit as a fresh one.
        self.rotations.clear();
        // The global systems also start their refinement from their last solution: forget
        // it too, so a reset Deformer solves exactly (bit for bit) as a fresh one.
        for s in &mut self.systems {
            s.forget_previous();
        }
    }

    /// Starts the next solve from these positions (e.g. a known solution), mesh units.
    pub fn set_initial_positions(&mut self, positions: &[Vec3]) -> Result<()> {
        if positions.len() != self.rest.num_vertices() {
            return Err(Error::invalid_setup(format!(
                "initial positions: expected {}, got {}",
                self.rest.num_vertices(),
                positions.len()
            )));
        }
        let q: Vec<Vec3> = positions.iter().map(|&p| self.to_internal(p)).collect();
        let m = (0..self.polygon_vertices.len())
            .map(|p| {
                let pts: Vec<Vec3> = self.polygon_vertices[p].iter().map(|&v| q[v]).collect();
                self.compat.normal_image_for(p, &pts)
            })
            .collect();
        self.warm = Some((q, m));
        self.rotations.clear();
        Ok(())
    }

    fn to_internal(&self, p: Vec3) -> Vec3 {
        self.frame * ((p - self.centre) / self.scale)
    }
    fn to_mesh_units(&self, p: Vec3) -> Vec3 {
        self.frame.inverse() * p * self.scale + self.centre
    }

    /// Runs local/global iterations for the given handle targets (mesh units, ordered as
    /// [`Deformer::handle_vertices`]).
    pub fn solve(&mut self, targets: &[Vec3]) -> Result<Solution> {
        self.solve_with_progress(targets, &mut |_, _| {})
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        q: &[Vec3],
        m: &[Vec3],
        t_maps: &[Matrix3<f64>],
        targets: &[Vec3],
        energy: f64,
        iterations: usize,
        converged: bool,
    ) -> Result<Solution> {
        let positions: Vec<Vec3> = q.iter().map(|&p| self.to_mesh_units(p)).collect();
        if positions.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(Error::Numerical(
                "the solve produced non-finite positions".into(),
            ));
        }
        let rot = *self.frame.matrix();
        let maps: Vec<Matrix3<f64>> = (0..self.num_faces)
            .map(|f| {
                let a = self.polygon_map(f, q, m);
                // Internal A' relates to mesh units by A = Qᵀ A' Q (row convention).
                rot.transpose() * a * rot
            })
            .collect();
        let out_mesh = self.rest.with_positions(positions.clone())?;
        let max_constraint_error =
            quality::max_constraint_error(&self.rest, &positions, &maps) / self.scale;
        let max_handle_error = self
            .handle_vertices
            .iter()
            .zip(targets)
            .map(|(&v, t)| (positions[v] - t).norm())
            .fold(0.0, f64::max)
            / self.scale;
        let (mut num, mut den) = (0.0, 0.0);
        for f in 0..self.num_faces {
            if self.active[f] {
                let a = self.polygon_map(f, q, m);
                // Rest areas: the rigidity error is area-weighted by contract.
                num += self.compat.areas[f] * (a - t_maps[f]).norm_squared();
                den += self.compat.areas[f];
            }
        }
        let mut report = DeformReport {
            iterations,
            converged,
            energy,
            rigidity_error: if den > 0.0 { (num / den).sqrt() } else { 0.0 },
            input_planarity: self.input_planarity,
            output_planarity: PlanaritySummary::of_mesh(&out_mesh),
            max_constraint_error,
            max_handle_error,
            unknowns: self.systems.iter().map(|s| s.num_unknowns()).sum(),
            constraints: self.systems.iter().map(|s| s.num_constraints()).sum(),
            eliminated_faces: self.systems.iter().map(|s| s.num_eliminated()).sum(),
            ..Default::default()
        };
        report.set_planar_curves(curve_residuals(
            &self.planar_curves,
            &self.held,
            &self.rest,
            &positions,
        ));
        Ok(Solution {
            positions,
            maps,
            report,
        })
    }

    fn polygon_map(&self, p: usize, q: &[Vec3], m: &[Vec3]) -> Matrix3<f64> {
        if !self.active[p] {
            return Matrix3::identity();
        }
        self.compat
            .map_from(p, self.polygon_vertices[p].iter().map(|&v| q[v]), m[p])
    }

    fn apply_held(&self, q: &mut [Vec3], held: &[Vec3]) {
        for s in &self.systems {
            for (v, &i) in s.free.iter().enumerate() {
                if i == NONE {
                    for &c in &s.coords {
                        q[v][c] = held[v][c];
                    }
                }
            }
        }
    }

    fn pack(&self, q: &[Vec3], m: &[Vec3]) -> Vec<f64> {
        let mut x = Vec::with_capacity(3 * (q.len() + m.len()));
        for p in q.iter().chain(m) {
            x.extend_from_slice(p.as_slice());
        }
        x
    }

    /// [`Deformer::unpack`] into `q` and `m` (their storage reused).
    fn unpack_into(&self, x: &[f64], held: &[Vec3], q: &mut Vec<Vec3>, m: &mut Vec<Vec3>) {
        let nv = self.rest_n.len();
        let v3 = |i: usize| Vec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        q.clear();
        q.extend((0..nv).map(v3));
        m.clear();
        m.extend((0..self.polygon_vertices.len()).map(|p| v3(nv + p)));
        self.apply_held(q, held);
    }

    fn unpack(&self, x: &[f64], held: &[Vec3]) -> (Vec<Vec3>, Vec<Vec3>) {
        let nv = self.rest_n.len();
        let v3 = |i: usize| Vec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        let mut q: Vec<Vec3> = (0..nv).map(v3).collect();
        let m = (0..self.polygon_vertices.len())
            .map(|p| v3(nv + p))
            .collect();
        self.apply_held(&mut q, held);
        (q, m)
    }

    fn max_vertex_move(&self, a: &[f64], b: &[f64]) -> f64 {
        let nv = self.rest_n.len();
        (0..nv)
            .map(|v| {
                let d = (0..3)
                    .map(|c| (a[3 * v + c] - b[3 * v + c]).powi(2))
                    .sum::<f64>();
                d.sqrt()
            })
            .fold(0.0, f64::max)
    }
}

/// The checks [`Deformer::new`] makes on the options (before any setup check), public so a
/// caller can report option errors as such.
pub fn check_options(o: &DeformOptions) -> Result<()> {
    if !(o.lambda.is_finite() && o.lambda >= 0.0) {
        return Err(Error::invalid_setup(format!(
            "lambda must be a non-negative number, got {}",
            o.lambda
        )));
    }
    if !(o.tol.is_finite() && o.tol > 0.0) {
        return Err(Error::invalid_setup(format!(
            "tol must be positive, got {}",
            o.tol
        )));
    }
    if o.max_iters == 0 {
        return Err(Error::invalid_setup("max-iters must be at least 1"));
    }
    Ok(())
}
