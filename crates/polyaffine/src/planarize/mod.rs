//! Planarization: move the vertices of a polygon mesh so that every face becomes exactly
//! planar (to the tolerance), optionally keeping some vertices fixed, ending at a
//! first-order (KKT) point of the least-movement problem below where the optimality phase
//! converges (see its limits).
//!
//! # Problem
//!
//! With `x` the vertex positions, `x₀` the input and `d = x − x₀`:
//!
//! ```text
//!   minimise  ½ w_c Σ_v |d_v|²  +  ½ w_f Σ_v |(L d)_v|²
//!   subject to  every face of degree ≥ 4 is planar,  x_v = target_v for fixed v,
//! ```
//!
//! where `L` is the uniform (umbrella) Laplacian over interior vertices. The fairness term
//! acts on the *displacement*, so it asks for a smooth correction (neighbours move alike)
//! rather than a smoother surface: an already planar mesh is the exact optimum and comes
//! back untouched, and the result does not depend on when the iteration stops. Everything
//! is computed on a copy scaled to a unit bounding-box diagonal, so weights and tolerances
//! mean the same on every mesh.
//!
//! # Method: augmented-Lagrangian SQP with per-face planes eliminated
//!
//! Unknowns are the free vertex positions and one plane per face, n_f·x = d_f with
//! |n_f| = 1; the constraints c_{f,i} = n_f·x_i − d_f = 0 are bilinear, so their Hessian is
//! exact and cheap (an identity coupling between x_i and n_f, and the sphere curvature of
//! n_f). A plane is updated in a local chart, n ← normalize(n + a t₁ + b t₂), with its offset
//! e taken relative to the face centroid, and starts at the best-fit plane (smallest
//! eigenvector of the face's scatter matrix). Per face, q = (a, b, e) is eliminated by a 3×3
//! Schur complement, so the sparse system holds only the 3 coordinates of the free vertices
//! (69k unknowns on the 23k-quad dragon, instead of 230k for the full KKT system), and it is
//! symmetric positive definite whenever the step is.
//!
//! The constraints go through an augmented Lagrangian Φ = E + Σ λc + ½ρ Σc² (the proximal
//! method of multipliers, i.e. a regularised SQP step). One iteration solves
//! (H_E + Σ_f S_f) Δx = −∇Φ, back-substitutes the plane steps, searches a line on Φ, and
//! updates λ ← λ + ρ (c + J Δz). S_f uses the Hessian of the Lagrangian with the current
//! multipliers (SQP). Far from the solution that matrix can be indefinite: large multipliers
//! arise near flat vertex stars, and hexagon meshes show it. A step then falls back, first
//! to a proximal shift μI on the positions (μ = w_c, 10 w_c, 100 w_c), then to Gauss–Newton,
//! which is positive definite by construction. A factorization breakdown, an inaccurate
//! solve or a failed line search triggers the fallback. The next iteration starts one level
//! lower, as in Levenberg–Marquardt. None of these shifts moves the fixed point, which meets
//! the KKT conditions of the problem above.
//!
//! Once the positions settle (step below 1e-3 of the displacement), or progress turns
//! linear, a **snap** phase starts. Closeness is anchored at the current iterate, the
//! multipliers are reset to zero, and ρ grows by 1e4. Each step is then a
//! minimum-displacement Gauss–Newton projection onto the linearised constraints, which
//! reaches a planar mesh in a few steps (Gauss–Newton on a zero-residual problem), but not
//! the closest one: the switch
//! happens while faces are still far from planar, and a projection does not minimise the
//! movement from the input (on hex_mesh.obj it left half of the displacement force
//! unexplained by the constraints).
//!
//! With [`PlanarizeOptions::least_movement`], an **optimality** phase follows: SQP on the
//! constraint manifold for the original problem (closeness anchored at the input again).
//! It starts from least-squares multiplier estimates at the planar mesh. Each iteration
//! takes one SQP step with the exact Lagrangian curvature (`linearize`: with the plane
//! step's proximal term left out of this matrix, the step is the Newton step of the
//! problem, checked against an independent dense Newton step in `newton_step_check`;
//! with it, the steps were as short as 0.42 of it and converged linearly). Where that
//! matrix is indefinite (its factorization fails; the problem is not convex), the exact
//! curvature plus a proximal shift μI on the positions (Levenberg–Marquardt, μ ≤
//! `SHIFT_LIMIT` w_c, starting at a quarter of the last one), then the exact matrix with
//! the plane step's proximal term, then each face's block (with the face's share of the
//! closeness diagonal) projected onto the positive semi-definite cone by a small eigen
//! decomposition ("projected Newton") with a growing shift; after the exact matrix (or
//! the shifted one) failed it is tried again only every `EXACT_RETRY_INTERVAL`
//! iterations. The step is retracted onto
//! the planar set by the chord method (`project_chord`): solves of the step's own system with
//! the step's Jacobian and the constraint values at the current point (so the right-hand
//! side −ρJᵀc stays in the range of Jᵀ and the penalty cancels), else with the snap
//! projection's matrix factored once at the current mesh, and only if neither contracts the
//! violation the refactoring snap projection at the trial point. (The planar space of
//! `deform`, with springs, retracts each trial with one factorization at the trial point,
//! `project_one_factorization`, halving a trial it cannot retract: there the chord at the
//! iterate cost iterations. Where its exact matrix is indefinite it takes the Gauss–Newton
//! step (no multiplier curvature) instead of the per-face projection, and skips the exact
//! matrix for the next `SPRINGS_EXACT_RETRY_INTERVAL` − 1 iterations; docs/planarize.md and
//! docs/planar-space.md, "Cost".) A step is
//! kept only if the retraction reaches the tolerance and the Lagrangian E + λ⁺ᵀc decreased
//! (up to a 1e-13 relative round-off allowance; λ⁺ of the step, so the violation left under
//! the tolerance does not count at first order), or, when the change is within the merit's
//! rounding noise (`merit_noise`), if the stationarity residual decreased; it is halved
//! otherwise. None of this changes the KKT conditions the phase stops on.
//! After every accepted step the multipliers are the least-squares ones at the new mesh
//! and its best-fit planes (planes eliminated, sparse normal equations with corrections:
//! `multipliers`, one factorization of a matrix with one unknown per quad), and the phase
//! stops when their relative stationarity residual ‖∇E + Jᵀλ‖ / ‖∇E‖ is ≤ 1e-7, after 60
//! iterations, or when no step decreases E; that residual is the reported
//! `stationarity_residual`. Tested against an independent
//! dense least-squares multiplier fit with the planes eliminated (tests/planarize.rs,
//! `result_is_a_kkt_point_of_least_movement`: ≤ 1e-6 on hex_mesh.obj and
//! quadmesh_planar.obj, `mixed_mesh_result_is_a_kkt_point` on a 4/6/8 mixed mesh), which
//! also checks that the reported value agrees with the independent one within 1 %.
//! On dragon_quad.off the phase is far slower than the default (docs/planarize.md has the
//! measurements), so it stays opt-in.
//!
//! Without the optimality phase, the same fit at the result still gives a finite
//! `stationarity_residual`, which tells how far from first-order optimal the snap result
//! is.
//!
//! `POLYAFFINE_PLANARIZE_TRACE=1` prints one line per iteration to stderr, for tuning.
//!
//! The sparsity pattern (vertices sharing a face, plus the Laplacian's 2-ring when fairness
//! is on) depends only on connectivity and the fixed set, so [`Planarizer::new`] does the
//! symbolic analysis once (for the system and for the multiplier fit) and every
//! [`Planarizer::solve`] (one per drag in an editor) only refactors numerically.
//!
//! # Impossible constraints
//!
//! If fixed vertices make exact planarity impossible (e.g. four fixed non-coplanar vertices
//! of one face), the unreachable part of the residual lies outside the range of J, so the
//! multipliers grow only in directions that do not move anything and the iteration settles
//! on the least-squares compromise. It then stops for lack of progress and reports
//! `converged: false` with an explanation, never NaN.

use crate::error::{Element, Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::{FaceList, PolyMesh, Topology, Vec3};
use crate::quality::{bounding_box, polygon_planarity};
use nalgebra::{DMatrix, Matrix3, Vector3};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::time::Instant;

mod diagnose;
mod multipliers;
#[cfg(test)]
mod newton_step_check;
mod optimality;
mod pattern;
mod step;

pub use diagnose::{Diagnosis, diagnose};
pub(crate) use optimality::LocalStep;
use step::{residual_norm, tangent_basis};

/// Number of step levels: SQP with proximal shifts 0, w_c, 10 w_c, 100 w_c, then
/// Gauss–Newton.
const LEVELS: usize = 5;

/// Penalty factor of the snap phase relative to the optimize phase.
const SNAP_PENALTY_FACTOR: f64 = 1e4;

/// Relative KKT stationarity residual (see `Planarizer::stationarity`) required on top of
/// the planarity tolerance.
const STATIONARITY_TOLERANCE: f64 = 1e-7;

/// Penalty factor (the inverse regularisation 1/ρ of the multiplier block) of the
/// optimality phase relative to the optimize phase.
const OPTIMALITY_PENALTY_FACTOR: f64 = 1e2;

/// Iteration limit of one retraction onto the planar set.
const PROJECTION_MAX_ITERATIONS: usize = 8;

/// Solves of one chord-method retraction (`Planarizer::project_chord`) before it falls back
/// to the refactoring projection.
const CHORD_MAX_SOLVES: usize = 20;

/// A chord-method solve must shrink the worst face's violation at least by this factor
/// (it converges linearly; a slower rate means its matrix is too far from the current one).
const CHORD_MIN_CONTRACTION: f64 = 0.8;

/// After the exact Lagrangian curvature (or its Levenberg–Marquardt shift) failed to
/// factor, the optimality phase skips it for this many iterations minus one.
const EXACT_RETRY_INTERVAL: usize = 4;

/// Largest proximal shift (relative to the closeness weight) of the optimality phase's
/// Levenberg–Marquardt fallback, `optimality_phase_with`.
const SHIFT_LIMIT: f64 = 4.0;

/// The same for the planar space's SQP (with springs), whose fallback after a failed exact
/// matrix is the Gauss–Newton step: factorizations six lift / quadmesh bend / YasIsland
/// bend 50 / 86 / 36 without skipping, 47 / 84 / 36 at 2, 33 / 75 / 36 at 3, 33 / 85 / 36
/// at 4, 35 / 74 / 36 at 5 (docs/planar-space.md, "Cost").
const SPRINGS_EXACT_RETRY_INTERVAL: usize = 3;

/// Iteration limit of the optimality phase.
const OPTIMALITY_MAX_ITERATIONS: usize = 60;

/// Marker for "not an unknown" (fixed or unused vertex).
const NOT_FREE: usize = usize::MAX;

/// Options of a [`Planarizer`]. Weights are relative to a mesh scaled to unit bounding-box
/// diagonal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarizeOptions {
    /// Target planarity in percent (the paper's measure), for every face.
    pub tolerance: f64,
    /// Weight of ½ Σ |x_v − x₀_v|² (must be > 0).
    pub closeness: f64,
    /// Weight of ½ Σ |L(x − x₀)|² (smoothness of the correction; 0 disables it).
    pub fairness: f64,
    /// Vertices that must not move (their positions are the given ones, or the targets
    /// passed to [`Planarizer::solve`]).
    pub fixed: Vec<usize>,
    /// Maximum number of Gauss–Newton iterations.
    pub max_iterations: usize,
    /// Run the optimality phase after reaching the tolerance, so that the result is a KKT
    /// point of the least-movement problem (slower: one or two factorizations per
    /// iteration, more where the chord retraction does not converge, up to 60 iterations).
    /// Off, the result is planar but not the closest planar mesh.
    #[serde(default)]
    pub least_movement: bool,
}

impl Default for PlanarizeOptions {
    fn default() -> Self {
        PlanarizeOptions {
            tolerance: 1e-8,
            closeness: 1.0,
            fairness: 0.0,
            fixed: Vec::new(),
            max_iterations: 100,
            least_movement: false,
        }
    }
}

pub use crate::quality::PlanaritySummary;

/// What one [`Planarizer::solve`] did. The JSON key names are a contract.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarizeReport {
    /// Outer iterations run.
    pub iterations: usize,
    /// True iff every face's planarity is ≤ `tolerance`.
    pub converged: bool,
    /// Tolerance used (percent).
    pub tolerance: f64,
    /// Planarity of the input.
    pub input_planarity: PlanaritySummary,
    /// Planarity of the result.
    pub output_planarity: PlanaritySummary,
    /// Largest vertex displacement divided by the bounding-box diagonal.
    pub max_displacement: f64,
    /// Mean displacement over used vertices, divided by the bounding-box diagonal.
    pub mean_displacement: f64,
    /// Wall-clock time of the solve, milliseconds.
    pub time_ms: f64,
    /// Why the tolerance was not reached (None when converged).
    pub message: Option<String>,
    /// Relative KKT stationarity residual ‖∇E + Jᵀλ‖ / ‖∇E‖ of the result with the
    /// solver's multiplier estimate at the result (planes and positions as unknowns; it
    /// agrees with an independent least-squares fit within a factor 2 in the tests).
    /// Always computed: after the optimality phase, else by one multiplier estimate at the
    /// result (0 when the input was already planar: nothing moves). The key is omitted, never
    /// null, if it were not finite.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stationarity_residual: Option<f64>,
}

/// Planarized positions and the report.
#[derive(Debug, Clone)]
pub struct PlanarizeResult {
    /// Planarized positions, one per mesh vertex.
    pub positions: Vec<Vec3>,
    /// What the solve did.
    pub report: PlanarizeReport,
}

/// Work buffers of [`Planarizer::al_iteration`].
pub(super) struct AlWork {
    rhs: Vec<f64>,
    sol: Vec<f64>,
    /// The last full step (positions).
    pub(super) step: Vec<Vec3>,
    trial: Vec<Vec3>,
    trial_planes: Vec<Plane>,
}

impl AlWork {
    pub(super) fn new(p: &Planarizer, x: &[Vec3]) -> Self {
        let n = 3 * p.free_vertices.len();
        AlWork {
            rhs: vec![0.0; n],
            sol: vec![0.0; n],
            step: vec![Vec3::zeros(); p.num_vertices],
            trial: x.to_vec(),
            trial_planes: p.planes.clone(),
        }
    }
}

/// A face's plane n·x = d (|n| = 1).
#[derive(Debug, Clone, Copy, Default)]
struct Plane {
    n: Vec3,
    d: f64,
}

/// Per-face quantities of the current linearization, kept for the back-substitution.
#[derive(Debug, Clone, Copy, Default)]
struct FaceLocal {
    t1: Vec3,
    t2: Vec3,
    /// Reference point (face centroid) and offset e = d − n·m.
    m: Vec3,
    e: f64,
    /// Inverse of the 3×3 plane block and the plane gradient.
    hinv: Matrix3<f64>,
    gq: Vector3<f64>,
    /// Plane step (a, b, de).
    dq: Vector3<f64>,
}

impl FaceLocal {
    /// The plane at chart coordinates q = (a, b, de) around the plane with normal `n` this
    /// linearization was taken at: n ← normalize(n + a t₁ + b t₂), offset n·m + e + de.
    fn plane_at(&self, n: Vec3, q: Vector3<f64>) -> Plane {
        let n = (n + self.t1 * q[0] + self.t2 * q[1]).normalize();
        Plane {
            n,
            d: n.dot(&self.m) + self.e + q[2],
        }
    }
}

/// Reusable planarization of one mesh connectivity and fixed set.
pub struct Planarizer {
    faces: FaceList,
    num_vertices: usize,
    options: PlanarizeOptions,
    /// Unknown index of each vertex, or NOT_FREE.
    free_index: Vec<usize>,
    free_vertices: Vec<usize>,
    used: Vec<bool>,
    /// Faces of degree ≥ 4 (the others are planar by definition).
    active_faces: Vec<usize>,
    /// Faces whose vertices are all fixed (nothing can change their planarity).
    frozen_faces: Vec<usize>,
    /// Per active face: offset of its block values in `values` (the constant closeness and
    /// fairness values follow the face blocks and are written once, in `new`).
    face_value_offset: Vec<usize>,
    /// Start of the closeness diagonal in `values` (3 per free vertex).
    closeness_offset: usize,
    values: Vec<f64>,
    pattern: SymmetricPattern,
    ldlt: SparseLdlt,
    /// Uniform Laplacian rows (centre, neighbours) over interior vertices (fairness only).
    laplacian: Vec<(usize, Vec<usize>)>,
    /// Penalty ρ of the optimize phase, and the current one (raised for the snap phase).
    base_penalty: f64,
    penalty: f64,
    factorizations: usize,
    /// Project each face's block of the SQP matrix onto the positive semi-definite cone
    /// (optimality phase only; see `linearize`).
    convexify: bool,
    /// Keep the plane step's proximal term in the Newton matrix too (an optimality-phase
    /// fallback; see `linearize`).
    plane_proximal: bool,
    /// Per vertex: number of active faces it belongs to (shares the closeness diagonal
    /// among them for the per-face projection).
    active_valence: Vec<u32>,
    // State and work buffers (per face / corner / vertex), allocated once.
    planes: Vec<Plane>,
    face_local: Vec<FaceLocal>,
    /// Per corner: multiplier λ, y = λ + ρ c, ∂c/∂q, M = ∂²Φ/∂x∂q, linearized c.
    lambda: Vec<f64>,
    corner_y: Vec<f64>,
    corner_g: Vec<Vector3<f64>>,
    corner_m: Vec<Matrix3<f64>>,
    lin_residual: Vec<f64>,
    grad: Vec<Vec3>,
    /// Edge springs (i, j, w) of the objective, ½ w |x_i − x_j − r|², and their targets r
    /// (empty for the plain planarizer; see [`Planarizer::with_springs`]).
    springs: Vec<(usize, usize, f64)>,
    spring_targets: Vec<Vec3>,
    /// Start of the springs' constant matrix values in `values`, and those values.
    spring_offset: usize,
    spring_values: Vec<f64>,
    /// Weight of the closeness term in the objective (`options.closeness`).
    closeness_weight: f64,
    /// Scale of the objective's Hessian: w_c, or the mean spring stiffness when the
    /// closeness weight is 0. Sets the proximal shifts, the penalty and the retraction's
    /// closeness weight. Equal to w_c for the plain planarizer.
    scale: f64,
    /// While retracting onto the planar set (`project`), the objective is closeness
    /// (weight `scale`) anchored at the current iterate plus fairness, without springs.
    projecting: bool,
    /// Penalty of the system whose factorization `project_chord` reuses.
    chord_penalty: f64,
    /// Per face: a correction of the objective's Hessian, dense over the face's vertices
    /// (set by a [`optimality::LocalStep`]; empty otherwise).
    face_hessian: Vec<Option<DMatrix<f64>>>,
    /// The reported stationarity's multiplier fit (planes eliminated, `multipliers`).
    multiplier_fit: multipliers::MultiplierFit,
}

impl Planarizer {
    /// The options the planarizer was built with.
    pub fn options(&self) -> &PlanarizeOptions {
        &self.options
    }

    /// Number of numeric factorizations done so far (the symbolic analysis is done once,
    /// in [`Planarizer::new`]).
    pub fn numeric_factorizations(&self) -> usize {
        self.factorizations
    }

    /// Number of scalar unknowns of the linear system (3 per free vertex).
    pub fn num_unknowns(&self) -> usize {
        self.pattern.dim()
    }

    /// Planarizes `positions` (same connectivity as the mesh given to `new`). Fixed vertices
    /// go to `fixed_targets` (aligned with `options.fixed`) if given, else stay where they
    /// are, and are returned bit-for-bit.
    pub fn solve(
        &mut self,
        positions: &[Vec3],
        fixed_targets: Option<&[Vec3]>,
    ) -> Result<PlanarizeResult> {
        let start = Instant::now();
        let nv = self.num_vertices;
        if positions.len() != nv {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                format!(
                    "planarize: expected {nv} positions, got {}",
                    positions.len()
                ),
            ));
        }
        if let Some(v) = positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(Error::invalid_mesh(
                Element::Vertex(v),
                format!("planarize: vertex {v} has a non-finite coordinate"),
            ));
        }
        let mut x0 = positions.to_vec();
        if let Some(t) = fixed_targets {
            if t.len() != self.options.fixed.len() {
                return Err(Error::invalid_setup(format!(
                    "planarize: {} fixed targets for {} fixed vertices",
                    t.len(),
                    self.options.fixed.len()
                )));
            }
            if t.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
                return Err(Error::invalid_setup(
                    "planarize: a fixed target has a non-finite coordinate",
                ));
            }
            for (&v, &p) in self.options.fixed.iter().zip(t) {
                x0[v] = p;
            }
        }
        let input_planarity = PlanaritySummary::of_positions(&self.faces, positions);
        let tol = self.options.tolerance;
        let start_stats = PlanaritySummary::of_positions(&self.faces, &x0);
        if start_stats.max <= tol {
            // Nothing moves, so ∇E = 0: a KKT point with zero multipliers.
            let mut result = self.finish(positions, x0, 0, input_planarity, None, start);
            result.report.stationarity_residual = Some(0.0);
            return Ok(result);
        }

        // Normalized copy: unit bounding-box diagonal, centred at the origin.
        let (centre, scale) = normalization(&x0);
        let xn0: Vec<Vec3> = x0.iter().map(|p| (p - centre) / scale).collect();
        let mut x = xn0.clone();
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        // Start from the best-fit planes.
        self.fit_planes(&x)?;
        let mut work = AlWork::new(self, &xn0);
        let mut iterations = 0;
        let mut stalled = 0;
        let mut last_level: usize = 0;
        let movable_start = self.movable_planarity(&x0).max;
        let mut best_max = movable_start;
        let mut prev_max = movable_start;
        // Phase 1 ("optimize") anchors closeness at the input and carries multipliers.
        // Phase 2 ("snap") starts once the positions have settled or progress has become
        // linear: it anchors closeness at the current iterate with zero multipliers, i.e.
        // minimum-displacement Gauss–Newton steps onto the constraint set, which converge
        // quadratically to a planar, but not the closest planar, mesh. Phase 3
        // ("optimality", after this loop) then moves along the planar set to a KKT point.
        let mut snap = false;
        self.penalty = self.base_penalty;
        let mut anchor = xn0.clone();
        let trace = std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some();
        while iterations < self.options.max_iterations {
            iterations += 1;
            if snap {
                anchor.copy_from_slice(&x);
                self.lambda.iter_mut().for_each(|l| *l = 0.0);
            }
            let xn0 = &anchor;
            // (For the trace only: `al_iteration` evaluates its own.)
            let merit = if trace {
                self.merit(&x, xn0, &self.planes)
            } else {
                f64::NAN
            };
            let Some(alpha) = self.al_iteration(&mut x, xn0, &mut last_level, &mut work, trace)?
            else {
                break;
            };
            let step = &work.step;
            // Progress is judged on the faces that can change: a face whose vertices are
            // all fixed keeps its planarity, and must not stall the others.
            let stats = self.movable_planarity(&x);
            let step_max = alpha * step.iter().fold(0.0f64, |a, p| a.max(p.norm()));
            let disp_max = x
                .iter()
                .zip(&anchor)
                .fold(0.0f64, |a, (p, q)| a.max((p - q).norm()));
            if trace {
                eprintln!(
                    "planarize iter {iterations}: snap {snap} level {last_level} alpha {alpha} max {:.3e} % mean {:.3e} % merit {merit:.6e} step {step_max:.2e} disp {disp_max:.2e}",
                    stats.max, stats.mean,
                );
            }
            if stats.max <= tol {
                break;
            }
            if !snap
                && (step_max <= 1e-3 * disp_max || (iterations >= 3 && stats.max > 0.25 * prev_max))
            {
                snap = true;
                // Without multipliers, a constraint direction with singular value σ is
                // reduced by w_c / (w_c + ρσ²) per step: a larger ρ keeps weakly
                // constrained directions (nearly flat vertex stars, collinear sides)
                // converging fast. The SPD system tolerates it (cond ~ ρ / w_c ≈ 1e10).
                self.penalty = self.base_penalty * SNAP_PENALTY_FACTOR;
            }
            prev_max = stats.max;
            // Stop when the worst face has not improved by 1 % in 5 iterations.
            if stats.max < 0.99 * best_max {
                best_max = stats.max;
                stalled = 0;
            } else {
                stalled += 1;
                if stalled >= 5 {
                    break;
                }
            }
        }
        // Phase 3 ("optimality", opt-in): the snap phase ends on a feasible mesh near, but
        // not at, the closest one; `optimality_phase` moves along the planar set to a KKT
        // point of the original problem (closeness anchored at the input again).
        let stationarity = if self.options.least_movement && self.movable_planarity(&x).max <= tol {
            let polish = self.optimality_phase(&mut x, &xn0, tol, trace)?;
            iterations += polish.0;
            polish.1
        } else {
            // Without the optimality phase, one multiplier estimate (a single
            // factorization) still tells how far the result is from first-order optimal.
            self.reported_stationarity(&x, &xn0)?
        };
        let out: Vec<Vec3> = (0..nv)
            .map(|v| {
                if self.free_index[v] == NOT_FREE {
                    x0[v]
                } else {
                    x[v] * scale + centre
                }
            })
            .collect();
        let stats = PlanaritySummary::of_positions(&self.faces, &out);
        let message = (stats.max > tol).then(|| self.explain_failure(&out, iterations));
        let mut result = self.finish(positions, out, iterations, input_planarity, message, start);
        result.report.stationarity_residual = stationarity.is_finite().then_some(stationarity);
        Ok(result)
    }

    /// One iteration of the augmented-Lagrangian SQP (the optimize and snap phases of
    /// `solve`, and the planar-space deformer): the regularised Newton system at (x, planes,
    /// λ) with the level fallback below, a backtracking line search on the merit Φ
    /// (closeness anchored at `xn0`), and the proximal multiplier update. On success x and
    /// the planes hold the new iterate, `work.step` the full step, and the step length α is
    /// returned; None if no level gave a decrease.
    pub(super) fn al_iteration(
        &mut self,
        x: &mut Vec<Vec3>,
        xn0: &[Vec3],
        last_level: &mut usize,
        work: &mut AlWork,
        trace: bool,
    ) -> Result<Option<f64>> {
        let merit = self.merit(x, xn0, &self.planes);
        // Levels 0..LEVELS-1: the SQP (Lagrangian-curvature) matrix plus a proximal shift
        // μ I on the positions (0, then growing); the last level is Gauss–Newton, whose
        // matrix is positive definite by construction. A level fails if the factorization
        // breaks down (an indefinite matrix), the solve is inaccurate, the direction is
        // not a descent direction, or the line search finds no decrease; the next
        // iteration starts one level below the last successful one, as in
        // Levenberg–Marquardt. Shifts change the path, never the fixed point.
        let mut accepted = None;
        let mut level = last_level.saturating_sub(1);
        let AlWork {
            rhs,
            sol,
            step,
            trial,
            trial_planes,
        } = work;
        let nf = self.free_vertices.len();
        while level < LEVELS {
            let newton = level + 1 < LEVELS;
            let shift = if newton && level > 0 {
                self.scale * 10f64.powi(level as i32 - 1)
            } else {
                0.0
            };
            self.linearize(x, xn0, newton, rhs)?;
            let w = self.current_closeness();
            for v in &mut self.values[self.closeness_offset..self.closeness_offset + 3 * nf] {
                *v = w + shift;
            }
            let matrix = self.pattern.matrix(&self.values)?;
            let factored = self.ldlt.factorize(&matrix);
            self.factorizations += 1;
            if let Err(e) = factored {
                if newton {
                    level += 1;
                    continue;
                }
                return Err(e);
            }
            sol.copy_from_slice(rhs);
            self.ldlt
                .solve_in_place(faer::MatMut::from_column_major_slice_mut(sol, 3 * nf, 1));
            // A silently regularized (indefinite) factorization shows up as a large
            // residual; a non-descent direction means the same.
            let res = residual_norm(&matrix, sol, rhs);
            let descent: f64 = sol.iter().zip(rhs.iter()).map(|(a, b)| a * b).sum();
            let rhs_norm = rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
            let finite = sol.iter().all(|v| v.is_finite());
            let ok = finite && res <= 1e-6 * rhs_norm && descent > 0.0;
            if !ok {
                if trace {
                    eprintln!(
                        "  level {level} rejected: residual {res:.2e}, rhs {rhs_norm:.2e}, descent {descent:.2e}"
                    );
                }
                if newton {
                    level += 1;
                    continue;
                }
                if rhs_norm == 0.0 || !finite {
                    break;
                }
            }
            for (k, &v) in self.free_vertices.iter().enumerate() {
                step[v] = Vec3::new(sol[3 * k], sol[3 * k + 1], sol[3 * k + 2]);
            }
            self.back_substitute(step);
            // Backtracking on the augmented-Lagrangian merit (multipliers held fixed).
            let mut alpha = 1.0;
            for _ in 0..40 {
                for &v in &self.free_vertices {
                    trial[v] = x[v] + step[v] * alpha;
                }
                self.trial_planes(alpha, trial_planes);
                let m = self.merit(trial, xn0, trial_planes);
                if m.is_finite() && m < merit {
                    accepted = Some(alpha);
                    break;
                }
                alpha *= 0.5;
            }
            if accepted.is_some() {
                break;
            }
            if trace {
                eprintln!("  level {level}: line search failed");
            }
            level += 1;
        }
        *last_level = level;
        let Some(alpha) = accepted else {
            // No decrease even for a tiny step: round-off level or an impossible set.
            return Ok(None);
        };
        std::mem::swap(x, trial);
        std::mem::swap(&mut self.planes, trial_planes);
        // Proximal multiplier update with the linearized constraint r + J Δz.
        let rho = self.penalty;
        for h in 0..self.lambda.len() {
            self.lambda[h] += alpha * rho * self.lin_residual[h];
        }
        Ok(Some(alpha))
    }

    /// Planarity statistics over the faces that have at least one free vertex.
    fn movable_planarity(&self, x: &[Vec3]) -> PlanaritySummary {
        let movable = self
            .active_faces
            .iter()
            .map(|&f| self.faces.face(f))
            .filter(|face| face.iter().any(|&v| self.free_index[v] != NOT_FREE));
        PlanaritySummary::of_faces(movable, x)
    }

    fn finish(
        &self,
        input: &[Vec3],
        positions: Vec<Vec3>,
        iterations: usize,
        input_planarity: PlanaritySummary,
        message: Option<String>,
        start: Instant,
    ) -> PlanarizeResult {
        let output_planarity = PlanaritySummary::of_positions(&self.faces, &positions);
        let diag = {
            let (lo, hi) = bounding_box(input);
            let d = (hi - lo).norm();
            if d > 0.0 { d } else { 1.0 }
        };
        let (mut max_d, mut sum_d, mut count) = (0.0f64, 0.0, 0usize);
        for v in 0..self.num_vertices {
            if self.used[v] {
                let d = (positions[v] - input[v]).norm() / diag;
                max_d = max_d.max(d);
                sum_d += d;
                count += 1;
            }
        }
        let report = PlanarizeReport {
            iterations,
            converged: output_planarity.max <= self.options.tolerance,
            tolerance: self.options.tolerance,
            input_planarity,
            output_planarity,
            max_displacement: max_d,
            mean_displacement: if count > 0 { sum_d / count as f64 } else { 0.0 },
            time_ms: start.elapsed().as_secs_f64() * 1e3,
            message,
            stationarity_residual: None,
        };
        PlanarizeResult { positions, report }
    }

    fn explain_failure(&self, out: &[Vec3], iterations: usize) -> String {
        let tol = self.options.tolerance;
        let mut buf = Vec::new();
        let mut planarity = |f: usize| {
            buf.clear();
            buf.extend(self.faces.face(f).iter().map(|&v| out[v]));
            polygon_planarity(&buf)
        };
        let frozen: Vec<(usize, f64)> = self
            .frozen_faces
            .iter()
            .map(|&f| (f, planarity(f)))
            .filter(|&(_, p)| p > tol)
            .collect();
        let over = self
            .active_faces
            .iter()
            .filter(|&&f| planarity(f) > tol)
            .count();
        if let Some(&(f, p)) = frozen.first() {
            format!(
                "exact planarity is impossible with this fixed set: {} face(s) have all their \
                 vertices fixed and are not planar (e.g. face {f} at {p:.3e} %); returned the \
                 best least-squares result, {over} face(s) above {tol:e} %",
                frozen.len()
            )
        } else if iterations >= self.options.max_iterations {
            format!(
                "did not reach {tol:e} % within {iterations} iterations ({over} face(s) above \
                 it); raise --max-iters"
            )
        } else if !self.options.fixed.is_empty() {
            format!(
                "stopped after {iterations} iterations without further progress ({over} face(s) \
                 above {tol:e} %); the {} fixed vertices may make exact planarity impossible, \
                 so this is the best least-squares result found",
                self.options.fixed.len()
            )
        } else {
            format!(
                "stopped after {iterations} iterations without further progress ({over} face(s) \
                 above {tol:e} %): no step reduced the merit function (no vertex is fixed, so \
                 this is a solver limitation, e.g. round-off on nearly degenerate faces)"
            )
        }
    }
}

/// Centre and scale mapping `positions` to a unit bounding-box diagonal (scale 1 for a
/// single point).
fn normalization(positions: &[Vec3]) -> (Vec3, f64) {
    let (lo, hi) = bounding_box(positions);
    let d = (hi - lo).norm();
    ((lo + hi) * 0.5, if d > 0.0 { d } else { 1.0 })
}
