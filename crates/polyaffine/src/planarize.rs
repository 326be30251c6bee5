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
//! converges quadratically to a planar mesh, but not to the closest one: the switch
//! happens while faces are still far from planar, and a projection does not minimise the
//! movement from the input (on hex_mesh.obj it left half of the displacement force
//! unexplained by the constraints).
//!
//! With [`PlanarizeOptions::least_movement`], an **optimality** phase follows: SQP on the
//! constraint manifold for the original problem (closeness anchored at the input again).
//! It starts from least-squares multiplier estimates at the planar mesh. Each iteration
//! takes one SQP step with the Lagrangian curvature; where that matrix is indefinite (its
//! factorization fails), each face's block of it (with the face's share of the closeness
//! diagonal) is projected onto the positive semi-definite cone by a small eigen
//! decomposition ("projected Newton", so no global shift slows every direction; a proximal
//! shift μI is only the last resort). The step is retracted onto the planar set by the snap
//! projection; it is kept only if the retraction reaches the tolerance and E decreased
//! (up to a 1e-13 relative round-off allowance), and halved otherwise.
//! The multipliers are updated by the step (λ⁺), with no refit per iteration. It stops
//! when the relative stationarity residual ‖∇E + Jᵀλ⁺‖ / ‖∇E‖ is ≤ 1e-7, after 60
//! iterations, or when no step decreases E. The reported `stationarity_residual` is then
//! recomputed with multipliers re-estimated at the final mesh and its best-fit planes
//! (one factorization and two refining solves, `refine_multipliers`). Tested by an
//! independent least-squares multiplier fit with the planes eliminated (tests/planarize.rs,
//! `result_is_a_kkt_point_of_least_movement`: ≤ 1e-6 on hex_mesh.obj and
//! quadmesh_planar.obj, `mixed_mesh_result_is_a_kkt_point` on a 4/6/8 mixed mesh), which
//! also checks that the reported value agrees with the independent one within a factor 2.
//! On dragon_quad.off the exact SQP matrix is indefinite at every iteration and the
//! projected steps converge only linearly (60 iterations without reaching 1e-7), so the
//! phase stays opt-in (docs/planarize.md has the measurements).
//!
//! Without the optimality phase, one multiplier estimate (one factorization) at the result
//! still gives a finite `stationarity_residual`, which tells how far from first-order
//! optimal the snap result is.
//!
//! `POLYAFFINE_PLANARIZE_TRACE=1` prints one line per iteration to stderr, for tuning.
//!
//! The sparsity pattern (vertices sharing a face, plus the Laplacian's 2-ring when fairness
//! is on) depends only on connectivity and the fixed set, so [`Planarizer::new`] does the
//! symbolic analysis once and every [`Planarizer::solve`] (one per drag in an editor) only
//! refactors numerically.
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

/// Proximal refinements of the final multiplier estimate (solves with one factorization).
const MULTIPLIER_REFINEMENTS: usize = 2;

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
    /// point of the least-movement problem (slower: two or more factorizations per
    /// iteration, up to 60 iterations). Off, the result is planar but not the closest
    /// planar mesh.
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

pub use crate::quality::PlanarityStats;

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
    pub input_planarity: PlanarityStats,
    /// Planarity of the result.
    pub output_planarity: PlanarityStats,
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
}

impl Planarizer {
    /// Precomputes everything that depends only on connectivity and the fixed set: checks,
    /// the sparsity pattern, and the symbolic factorization.
    ///
    /// Errors: non-manifold edges, faces that repeat a vertex, degenerate (zero-area or
    /// collinear) faces in `mesh`'s current positions, invalid options or fixed indices.
    pub fn new(mesh: &PolyMesh, options: &PlanarizeOptions) -> Result<Planarizer> {
        let o = options;
        if !(o.tolerance.is_finite() && o.tolerance > 0.0) {
            return Err(Error::invalid_setup(format!(
                "planarize: tolerance must be a positive number of percent, got {}",
                o.tolerance
            )));
        }
        if !(o.closeness.is_finite() && o.closeness > 0.0) {
            return Err(Error::invalid_setup(format!(
                "planarize: closeness weight must be positive and finite, got {}",
                o.closeness
            )));
        }
        if !(o.fairness.is_finite() && o.fairness >= 0.0) {
            return Err(Error::invalid_setup(format!(
                "planarize: fairness weight must be non-negative and finite, got {}",
                o.fairness
            )));
        }
        let nv = mesh.num_vertices();
        let faces = mesh.faces().clone();
        let topo = Topology::new(&faces, nv);
        if let Some(&e) = topo.non_manifold_edges.first() {
            let [a, b] = topo.edges[e].vertices;
            return Err(Error::invalid_mesh(
                Element::Edge(a, b),
                format!(
                    "planarize needs a manifold mesh: edge ({a}, {b}) and {} more edges have more \
                 than two faces",
                    topo.non_manifold_edges.len() - 1
                ),
            ));
        }
        for (f, face) in faces.iter().enumerate() {
            if face
                .iter()
                .enumerate()
                .any(|(i, v)| face[i + 1..].contains(v))
            {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!(
                        "face {f} repeats a vertex ({face:?}); planarize needs simple polygons"
                    ),
                ));
            }
        }
        let used = mesh.used_vertices();
        let mut is_fixed = vec![false; nv];
        for &v in &o.fixed {
            if v >= nv {
                return Err(Error::invalid_setup(format!(
                    "planarize: fixed vertex {v} does not exist (the mesh has {nv} vertices)"
                )));
            }
            is_fixed[v] = true;
        }
        let mut free_index = vec![NOT_FREE; nv];
        let mut free_vertices = Vec::new();
        for v in 0..nv {
            if used[v] && !is_fixed[v] {
                free_index[v] = free_vertices.len();
                free_vertices.push(v);
            }
        }
        let active_faces: Vec<usize> = (0..faces.len()).filter(|&f| faces.degree(f) >= 4).collect();
        let frozen_faces: Vec<usize> = active_faces
            .iter()
            .copied()
            .filter(|&f| faces.face(f).iter().all(|&v| free_index[v] == NOT_FREE))
            .collect();

        // Sparsity pattern. The value order produced here is mirrored exactly by `assemble`.
        let n = 3 * free_vertices.len();
        let mut entries: Vec<(usize, usize)> = Vec::new();
        let mut face_value_offset = Vec::with_capacity(active_faces.len());
        for &f in &active_faces {
            face_value_offset.push(entries.len());
            let face = faces.face(f);
            for i in 0..face.len() {
                let a = free_index[face[i]];
                if a == NOT_FREE {
                    continue;
                }
                for &vj in &face[..=i] {
                    let b = free_index[vj];
                    if b == NOT_FREE {
                        continue;
                    }
                    push_block(&mut entries, a, b);
                }
            }
        }
        let closeness_offset = entries.len();
        let mut constant_values = Vec::new();
        for k in 0..free_vertices.len() {
            for r in 0..3 {
                entries.push((3 * k + r, 3 * k + r));
                constant_values.push(o.closeness);
            }
        }
        let mut laplacian = Vec::new();
        if o.fairness > 0.0 {
            let mut on_boundary = vec![false; nv];
            let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); nv];
            for e in &topo.edges {
                let [a, b] = e.vertices;
                if e.is_boundary() {
                    on_boundary[a] = true;
                    on_boundary[b] = true;
                }
                neighbours[a].push(b);
                neighbours[b].push(a);
            }
            // LᵀL restricted to the free unknowns, accumulated per vertex pair.
            let mut ltl: HashMap<(usize, usize), f64> = HashMap::new();
            for v in 0..nv {
                if !used[v] || on_boundary[v] || neighbours[v].is_empty() {
                    continue;
                }
                let w = 1.0 / neighbours[v].len() as f64;
                let row: Vec<(usize, f64)> = std::iter::once((v, 1.0))
                    .chain(neighbours[v].iter().map(|&u| (u, -w)))
                    .collect();
                for &(x, cx) in &row {
                    for &(y, cy) in &row {
                        let (a, b) = (free_index[x], free_index[y]);
                        if a != NOT_FREE && b != NOT_FREE && a >= b {
                            *ltl.entry((a, b)).or_insert(0.0) += cx * cy;
                        }
                    }
                }
                // Each row reads only its own centre's list, so it can be moved out.
                laplacian.push((v, std::mem::take(&mut neighbours[v])));
            }
            let mut pairs: Vec<_> = ltl.into_iter().collect();
            pairs.sort_by_key(|&(k, _)| k);
            for ((a, b), c) in pairs {
                for r in 0..3 {
                    entries.push((3 * a + r, 3 * b + r));
                    constant_values.push(o.fairness * c);
                }
            }
        }
        let pattern = SymmetricPattern::new(n, &entries)?;
        let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n])?;
        // The matrix is ⪰ w_c I, so a pivot below this can only come from round-off.
        ldlt.set_regularization(1e-9 * o.closeness, o.closeness);
        let penalty = 1e6 * (o.closeness + 16.0 * o.fairness);
        let nc = faces.num_corners();
        let mut active_valence = vec![0u32; nv];
        for &f in &active_faces {
            for &v in faces.face(f) {
                active_valence[v] += 1;
            }
        }
        let mut values = vec![0.0; entries.len()];
        values[closeness_offset..].copy_from_slice(&constant_values);
        let planarizer = Planarizer {
            num_vertices: nv,
            options: o.clone(),
            free_index,
            free_vertices,
            used,
            planes: vec![Plane::default(); faces.len()],
            face_local: vec![FaceLocal::default(); faces.len()],
            lambda: vec![0.0; nc],
            corner_y: vec![0.0; nc],
            corner_g: vec![Vector3::zeros(); nc],
            corner_m: vec![Matrix3::zeros(); nc],
            lin_residual: vec![0.0; nc],
            grad: vec![Vec3::zeros(); nv],
            faces,
            active_faces,
            frozen_faces,
            face_value_offset,
            closeness_offset,
            values,
            pattern,
            ldlt,
            laplacian,
            base_penalty: penalty,
            penalty,
            factorizations: 0,
            convexify: false,
            active_valence,
        };
        // Degenerate faces are rejected up front, in the mesh's own positions.
        let (centre, scale) = normalization(&mesh.positions);
        let x: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|p| (p - centre) / scale)
            .collect();
        let mut probe = planarizer;
        probe.fit_planes(&x)?;
        Ok(probe)
    }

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
        let input_planarity = PlanarityStats::of_positions(&self.faces, positions);
        let tol = self.options.tolerance;
        let start_stats = PlanarityStats::of_positions(&self.faces, &x0);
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
        let mut trial = xn0.clone();
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        // Start from the best-fit planes.
        self.fit_planes(&x)?;
        let nf = self.free_vertices.len();
        let mut rhs = vec![0.0; 3 * nf];
        let mut sol = vec![0.0; 3 * nf];
        let mut step = vec![Vec3::zeros(); nv];
        let mut trial_planes = self.planes.clone();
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
            let merit = self.merit(&x, xn0, &self.planes);
            // Levels 0..LEVELS-1: the SQP (Lagrangian-curvature) matrix plus a proximal shift
            // μ I on the positions (0, then growing); the last level is Gauss–Newton, whose
            // matrix is positive definite by construction. A level fails if the factorization
            // breaks down (an indefinite matrix), the solve is inaccurate, the direction is
            // not a descent direction, or the line search finds no decrease; the next
            // iteration starts one level below the last successful one, as in
            // Levenberg–Marquardt. Shifts change the path, never the fixed point.
            let mut accepted = None;
            let mut level = last_level.saturating_sub(1);
            while level < LEVELS {
                let newton = level + 1 < LEVELS;
                let shift = if newton && level > 0 {
                    self.options.closeness * 10f64.powi(level as i32 - 1)
                } else {
                    0.0
                };
                self.linearize(&x, xn0, newton, &mut rhs)?;
                for v in &mut self.values[self.closeness_offset..self.closeness_offset + 3 * nf] {
                    *v = self.options.closeness + shift;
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
                sol.copy_from_slice(&rhs);
                self.ldlt
                    .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                        &mut sol,
                        3 * nf,
                        1,
                    ));
                // A silently regularized (indefinite) factorization shows up as a large
                // residual; a non-descent direction means the same.
                let res = residual_norm(&matrix, &sol, &rhs);
                let descent: f64 = sol.iter().zip(&rhs).map(|(a, b)| a * b).sum();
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
                self.back_substitute(&step);
                // Backtracking on the augmented-Lagrangian merit (multipliers held fixed).
                let mut alpha = 1.0;
                for _ in 0..40 {
                    for &v in &self.free_vertices {
                        trial[v] = x[v] + step[v] * alpha;
                    }
                    self.trial_planes(alpha, &mut trial_planes);
                    let m = self.merit(&trial, xn0, &trial_planes);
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
            last_level = level;
            let Some(alpha) = accepted else {
                // No decrease even for a tiny step: round-off level or an impossible set.
                break;
            };
            std::mem::swap(&mut x, &mut trial);
            std::mem::swap(&mut self.planes, &mut trial_planes);
            // Proximal multiplier update with the linearized constraint r + J Δz.
            let rho = self.penalty;
            for h in 0..self.lambda.len() {
                self.lambda[h] += alpha * rho * self.lin_residual[h];
            }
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
            self.penalty = self.base_penalty * OPTIMALITY_PENALTY_FACTOR;
            let mut step = vec![Vec3::zeros(); nv];
            self.least_squares_multipliers(&x, &xn0, &[0.0], &mut step)?;
            self.refine_multipliers(&x, &xn0, MULTIPLIER_REFINEMENTS)?;
            self.stationarity(&x, &xn0)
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
        let stats = PlanarityStats::of_positions(&self.faces, &out);
        let message = (stats.max > tol).then(|| self.explain_failure(&out, iterations));
        let mut result = self.finish(positions, out, iterations, input_planarity, message, start);
        result.report.stationarity_residual = stationarity.is_finite().then_some(stationarity);
        Ok(result)
    }

    /// One regularised Newton step at `x` (closeness anchored at `anchor`) with a proximal
    /// shift μ on the positions (matrix H + μI + ρJᵀJ, Lagrangian curvature iff `newton`):
    /// linearize, factor, solve, check the solve, and back-substitute the plane steps.
    /// Returns false if the matrix is not positive definite or the solve is inaccurate.
    fn shifted_step(
        &mut self,
        x: &[Vec3],
        anchor: &[Vec3],
        newton: bool,
        shift: f64,
        step: &mut [Vec3],
    ) -> Result<bool> {
        let nf = self.free_vertices.len();
        let mut rhs = vec![0.0; 3 * nf];
        self.linearize(x, anchor, newton, &mut rhs)?;
        for v in &mut self.values[self.closeness_offset..self.closeness_offset + 3 * nf] {
            *v = self.options.closeness + shift;
        }
        let matrix = self.pattern.matrix(&self.values)?;
        self.factorizations += 1;
        if let Err(e) = self.ldlt.factorize(&matrix) {
            if std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some() {
                eprintln!("    factorization failed (newton {newton}, shift {shift})");
            }
            return if newton { Ok(false) } else { Err(e) };
        }
        let mut sol = rhs.clone();
        self.ldlt
            .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                &mut sol,
                3 * nf,
                1,
            ));
        let res = residual_norm(&matrix, &sol, &rhs);
        let rhs_norm = rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(sol.iter().all(|v| v.is_finite()) && res <= 1e-6 * rhs_norm) {
            if std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some() {
                eprintln!("    step rejected: residual {res:.2e}, rhs {rhs_norm:.2e}");
            }
            return Ok(false);
        }
        step.iter_mut().for_each(|s| *s = Vec3::zeros());
        for (k, &v) in self.free_vertices.iter().enumerate() {
            step[v] = Vec3::new(sol[3 * k], sol[3 * k + 1], sol[3 * k + 2]);
        }
        self.back_substitute(step);
        Ok(true)
    }

    /// Objective E(x − x0) (closeness + fairness), without constraint terms.
    fn objective(&self, x: &[Vec3], x0: &[Vec3]) -> f64 {
        let o = &self.options;
        let mut e = 0.0;
        for &v in &self.free_vertices {
            e += 0.5 * o.closeness * (x[v] - x0[v]).norm_squared();
        }
        if o.fairness > 0.0 {
            for (v, nb) in &self.laplacian {
                let w = 1.0 / nb.len() as f64;
                let lv = (x[*v] - x0[*v]) - nb.iter().map(|&u| x[u] - x0[u]).sum::<Vec3>() * w;
                e += 0.5 * o.fairness * lv.norm_squared();
            }
        }
        e
    }

    /// Retraction onto the planar set: minimum-displacement Gauss–Newton projections
    /// (closeness anchored at the current iterate, no multipliers, a large penalty), which
    /// converge quadratically and move the vertices by the order of the violation. Returns
    /// whether every movable face reached `tol`. Multipliers and penalty are restored.
    fn project(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        let saved_lambda = std::mem::take(&mut self.lambda);
        let saved_penalty = self.penalty;
        self.lambda = vec![0.0; saved_lambda.len()];
        self.penalty = self.base_penalty * SNAP_PENALTY_FACTOR;
        self.fit_planes(x)?;
        let mut step = vec![Vec3::zeros(); self.num_vertices];
        let mut ok = self.movable_planarity(x).max <= tol;
        for _ in 0..PROJECTION_MAX_ITERATIONS {
            if ok {
                break;
            }
            let anchor = x.to_vec();
            self.lambda.iter_mut().for_each(|l| *l = 0.0);
            if !self.shifted_step(x, &anchor, false, 0.0, &mut step)? {
                break;
            }
            for &v in &self.free_vertices {
                x[v] += step[v];
            }
            let mut planes = self.planes.clone();
            self.trial_planes(1.0, &mut planes);
            self.planes = planes;
            ok = self.movable_planarity(x).max <= tol;
        }
        self.lambda = saved_lambda;
        self.penalty = saved_penalty;
        Ok(ok)
    }

    /// Sets λ to multiplier estimates at the (planar) `x` (planes refitted): the λ⁺ of a
    /// Gauss–Newton step, (J H⁻¹ Jᵀ + I/ρ)⁻¹ (c − J H⁻¹ ∇E). For closeness alone (H = w_c I)
    /// and c = 0 these are the least-squares multipliers argmin ‖∇E + Jᵀλ‖, up to a
    /// relative w_c/(ρσ²) for a constraint direction of singular value σ; with fairness
    /// they are a consistent estimate that vanishes with ∇E. A large proximal shift μ
    /// gives another estimate of the same limit (better conditioned where a constraint
    /// direction is weak, σ small); the one with the lower stationarity residual is kept
    /// (any λ bounds the least-squares residual from above). `x` is not changed.
    fn least_squares_multipliers(
        &mut self,
        x: &[Vec3],
        x0: &[Vec3],
        shifts: &[f64],
        step: &mut [Vec3],
    ) -> Result<()> {
        self.fit_planes(x)?;
        let mut best: Option<(f64, Vec<f64>)> = None;
        for &shift in shifts {
            self.lambda.iter_mut().for_each(|l| *l = 0.0);
            if self.shifted_step(x, x0, false, shift, step)? {
                let rho = self.penalty;
                for h in 0..self.lambda.len() {
                    self.lambda[h] = rho * self.lin_residual[h];
                }
                let r = self.stationarity(x, x0);
                if best.as_ref().is_none_or(|(b, _)| r < *b) {
                    best = Some((r, self.lambda.clone()));
                }
            }
        }
        match best {
            Some((_, l)) => self.lambda = l,
            None => self.lambda.iter_mut().for_each(|l| *l = 0.0),
        }
        Ok(())
    }

    /// Refines the multipliers at the fixed planar `x` by `rounds` proximal iterations
    /// λ ← λ + ρ (c + J Δz) of the Gauss–Newton system, whose matrix does not depend on λ:
    /// the factorization of the last `least_squares_multipliers` call with shift 0 is
    /// reused, so each round is an assembly and a solve. Each round divides the error of a
    /// constraint direction with singular value σ by 1 + ρσ²/w_c, which removes the bias of
    /// the single estimate in weakly constrained directions. Keeps the best λ seen.
    fn refine_multipliers(&mut self, x: &[Vec3], x0: &[Vec3], rounds: usize) -> Result<()> {
        let nf = self.free_vertices.len();
        let mut rhs = vec![0.0; 3 * nf];
        let mut step = vec![Vec3::zeros(); self.num_vertices];
        let mut best = (self.stationarity(x, x0), self.lambda.clone());
        let rho = self.penalty;
        for _ in 0..rounds {
            self.linearize(x, x0, false, &mut rhs)?;
            self.ldlt
                .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                    &mut rhs,
                    3 * nf,
                    1,
                ));
            if !rhs.iter().all(|v| v.is_finite()) {
                break;
            }
            for (k, &v) in self.free_vertices.iter().enumerate() {
                step[v] = Vec3::new(rhs[3 * k], rhs[3 * k + 1], rhs[3 * k + 2]);
            }
            self.back_substitute(&step);
            for h in 0..self.lambda.len() {
                self.lambda[h] += rho * self.lin_residual[h];
            }
            let r = self.stationarity(x, x0);
            if r < best.0 {
                best = (r, self.lambda.clone());
            }
        }
        self.lambda = best.1;
        Ok(())
    }

    /// The optimality phase (see `solve`): SQP from the feasible `x` towards a KKT point
    /// of min E(x − x0) subject to planarity. It starts from least-squares multipliers and
    /// takes projected-Newton SQP steps (the Lagrangian curvature with each face's block
    /// clamped to positive semi-definite, see `linearize`; a proximal shift only if the
    /// factorization still fails), with a backtracking line search on the
    /// augmented-Lagrangian merit and the proximal multiplier update, one factorization per
    /// iteration. It stops when the relative stationarity residual is ≤
    /// `STATIONARITY_TOLERANCE` and every movable face is within `tol`, then polishes
    /// feasibility by the snap projection if needed. Returns (iterations, final relative
    /// stationarity residual with the solver's multipliers).
    fn optimality_phase(
        &mut self,
        x: &mut Vec<Vec3>,
        x0: &[Vec3],
        tol: f64,
        trace: bool,
    ) -> Result<(usize, f64)> {
        let nv = self.num_vertices;
        self.penalty = self.base_penalty * OPTIMALITY_PENALTY_FACTOR;
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        self.fit_planes(x)?;
        let mut step = vec![Vec3::zeros(); nv];
        let w = self.options.closeness;
        // Least-squares multipliers first, so the SQP steps start with the right curvature.
        self.least_squares_multipliers(x, x0, &[0.0, 1e4 * w], &mut step)?;
        let mut kkt = self.stationarity(x, x0);
        let mut trial = x.clone();
        let mut iterations = 0;
        let mut shift = 0.0f64;
        while iterations < OPTIMALITY_MAX_ITERATIONS
            && !(kkt <= STATIONARITY_TOLERANCE && self.movable_planarity(x).max <= tol)
        {
            iterations += 1;
            let mut trial_shift = if shift < 1e-2 * w { 0.0 } else { shift / 4.0 };
            // Exact Lagrangian curvature first; where it is indefinite, the per-face
            // projection (and only then a proximal shift).
            self.convexify = false;
            let mut ok = trial_shift == 0.0 && self.shifted_step(x, x0, true, 0.0, &mut step)?;
            self.convexify = true;
            while !ok && trial_shift <= 1e4 * w {
                if self.shifted_step(x, x0, true, trial_shift, &mut step)? {
                    ok = true;
                    break;
                }
                trial_shift = if trial_shift == 0.0 {
                    1e-2 * w
                } else {
                    4.0 * trial_shift
                };
            }
            if !ok && !self.shifted_step(x, x0, false, 0.0, &mut step)? {
                break;
            }
            shift = if ok { trial_shift } else { 1e4 * w };
            // The step is tangent to the linearised constraints; the snap projection
            // (quadratically convergent, at most 8 factorizations) takes it back
            // onto the planar set, which also avoids the Maratos effect of a penalty merit.
            // On the planar set E itself is the merit: the step is kept if E decreased
            // (allowing round-off), else halved.
            let rho = self.penalty;
            let new_lambda: Vec<f64> = (0..self.lambda.len())
                .map(|h| self.lambda[h] + rho * self.lin_residual[h])
                .collect();
            let saved_planes = self.planes.clone();
            let current_e = self.objective(x, x0);
            let mut accepted = None;
            let mut alpha = 1.0;
            for _ in 0..20 {
                for &v in &self.free_vertices {
                    trial[v] = x[v] + step[v] * alpha;
                }
                let feasible = self.project(&mut trial, tol)?;
                let e = self.objective(&trial, x0);
                if feasible && e < current_e + 1e-13 * current_e.abs() {
                    accepted = Some(alpha);
                    break;
                }
                self.planes.copy_from_slice(&saved_planes);
                alpha *= 0.5;
            }
            let Some(alpha) = accepted else {
                self.planes.copy_from_slice(&saved_planes);
                if trace {
                    eprintln!("planarize optimality iter {iterations}: no decrease");
                }
                break;
            };
            std::mem::swap(x, &mut trial);
            // λ⁺ of the full step; for a shorter one, interpolate (λ⁺ is the Newton
            // estimate at the new point, so only full steps converge quadratically).
            for (l, nl) in self.lambda.iter_mut().zip(&new_lambda) {
                *l += alpha * (nl - *l);
            }
            kkt = self.stationarity(x, x0);
            if trace {
                eprintln!(
                    "planarize optimality iter {iterations}: curvature {ok} shift {shift:.2e} alpha {alpha} \
                     E {:.9e} stationarity {kkt:.3e} max {:.3e} %",
                    self.objective(x, x0),
                    self.movable_planarity(x).max
                );
            }
        }
        self.convexify = false;
        if self.movable_planarity(x).max > tol {
            // Feasibility polish: the snap projection moves the vertices by the order of
            // the remaining violation.
            self.project(x, tol)?;
        }
        // The reported residual uses multipliers re-estimated at the final mesh with its
        // best-fit planes (λ⁺ of the last step belongs to the step's planes), so it bounds
        // the least-squares residual from above.
        self.least_squares_multipliers(x, x0, &[0.0], &mut step)?;
        self.refine_multipliers(x, x0, MULTIPLIER_REFINEMENTS)?;
        Ok((iterations, self.stationarity(x, x0)))
    }

    /// Planarity statistics over the faces that have at least one free vertex.
    fn movable_planarity(&self, x: &[Vec3]) -> PlanarityStats {
        let movable = self
            .active_faces
            .iter()
            .map(|&f| self.faces.face(f))
            .filter(|face| face.iter().any(|&v| self.free_index[v] != NOT_FREE));
        PlanarityStats::of_faces(movable, x)
    }

    fn finish(
        &self,
        input: &[Vec3],
        positions: Vec<Vec3>,
        iterations: usize,
        input_planarity: PlanarityStats,
        message: Option<String>,
        start: Instant,
    ) -> PlanarizeResult {
        let output_planarity = PlanarityStats::of_positions(&self.faces, &positions);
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

    /// Best-fit planes of all active faces at `x` (normalized coordinates): the centroid
    /// and the eigenvector of the smallest eigenvalue of the scatter matrix. Fails on
    /// zero-area or collinear faces, which have no plane.
    fn fit_planes(&mut self, x: &[Vec3]) -> Result<()> {
        for &f in &self.active_faces {
            let face = self.faces.face(f);
            let c = face.iter().map(|&v| x[v]).sum::<Vec3>() / face.len() as f64;
            let mut scatter = Matrix3::zeros();
            for &v in face {
                let d = x[v] - c;
                scatter += d * d.transpose();
            }
            let eig = scatter.symmetric_eigen();
            let mut order = [0usize, 1, 2];
            order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
            let (l1, l2) = (eig.eigenvalues[order[1]], eig.eigenvalues[order[2]]);
            if !(l1 > 1e-28 && l1 > 1e-14 * l2) {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!(
                        "face {f} is degenerate (zero area or collinear vertices); it has no plane"
                    ),
                ));
            }
            let n: Vec3 = eig.eigenvectors.column(order[0]).into();
            self.planes[f] = Plane { n, d: n.dot(&c) };
        }
        Ok(())
    }

    /// Builds the reduced Newton system at (x, planes): per face, the plane unknowns
    /// q = (a, b, e) (normal rotation n ← normalize(n + a t₁ + b t₂), offset e relative to
    /// the face centroid m) are eliminated by a 3×3 Schur complement, leaving a block on the
    /// face's free vertices. Writes the face blocks into `values` and the right-hand side
    /// −∇ (after elimination) into `rhs`. With `newton`, the Hessian includes the constraint
    /// curvature λ_i ∂²c_i with the current multipliers (the Hessian of the Lagrangian, as
    /// in SQP; the exact augmented-Lagrangian Hessian would weight it by λ + ρc, which is
    /// huge and indefinite far from feasibility and equal at a feasible point); without
    /// it, this is Gauss–Newton. The gradient is always the exact one.
    fn linearize(&mut self, x: &[Vec3], x0: &[Vec3], newton: bool, rhs: &mut [f64]) -> Result<()> {
        let rho = self.penalty;
        let mut g = std::mem::take(&mut self.grad);
        self.objective_gradient(x, x0, &mut g);
        self.grad = g;
        let g = &mut self.grad;
        for (a, &f) in self.active_faces.iter().enumerate() {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let k = face.len();
            let Plane { n, d } = self.planes[f];
            let (t1, t2) = tangent_basis(n);
            let m = face.iter().map(|&v| x[v]).sum::<Vec3>() / k as f64;
            let e = d - n.dot(&m);
            let mut hqq = Matrix3::zeros();
            let mut gq = Vector3::zeros();
            let (mut curv, mut spread) = (0.0, 0.0);
            for (i, &v) in face.iter().enumerate() {
                let xt = x[v] - m;
                let w = n.dot(&xt);
                let c = w - e;
                let (u, vv) = (t1.dot(&xt), t2.dot(&xt));
                let y = self.lambda[s + i] + rho * c;
                let gi = Vector3::new(u, vv, -1.0);
                hqq += gi * gi.transpose() * rho;
                gq += gi * y;
                curv += self.lambda[s + i] * w;
                spread += u * u + vv * vv;
                self.corner_g[s + i] = gi;
                self.corner_y[s + i] = y;
            }
            // A vanishing proximal term on the plane step keeps the 3×3 block invertible
            // for any face shape; it changes the path, not the fixed point.
            let reg = 1e-10 * rho;
            hqq[(0, 0)] += reg * spread;
            hqq[(1, 1)] += reg * spread;
            hqq[(2, 2)] += reg * k as f64;
            let mut use_curv = newton;
            let hinv = loop {
                let mut h = hqq;
                if use_curv {
                    // ∂²c_i/∂a² = ∂²c_i/∂b² = −n·(x_i − m) (the normal moves on a sphere).
                    h[(0, 0)] -= curv;
                    h[(1, 1)] -= curv;
                }
                match h.cholesky() {
                    Some(ch) => break ch.inverse(),
                    None if use_curv => use_curv = false,
                    None => {
                        return Err(Error::Numerical(format!(
                            "planarize: the plane system of face {f} is singular"
                        )));
                    }
                }
            };
            // M_i = ∂²Φ/∂x_i∂q = ρ n g_iᵀ + y_i [t₁ t₂ 0].
            for i in 0..k {
                let gi = self.corner_g[s + i];
                let mut mi = n * gi.transpose() * rho;
                if use_curv {
                    let y = self.lambda[s + i];
                    for r in 0..3 {
                        mi[(r, 0)] += y * t1[r];
                        mi[(r, 1)] += y * t2[r];
                    }
                }
                self.corner_m[s + i] = mi;
            }
            self.face_local[f] = FaceLocal {
                t1,
                t2,
                m,
                e,
                hinv,
                gq,
                dq: Vector3::zeros(),
            };
            // Schur complement blocks S_ij = δ_ij ρ n nᵀ − M_i H⁻¹ M_jᵀ (free vertices only),
            // assembled densely over the face's free vertices.
            let nn = n * n.transpose() * rho;
            let hinv_gq = hinv * gq;
            let local: Vec<usize> = (0..k)
                .filter(|&i| self.free_index[face[i]] != NOT_FREE)
                .collect();
            let kf = local.len();
            let mut block = DMatrix::<f64>::zeros(3 * kf, 3 * kf);
            for (li, &i) in local.iter().enumerate() {
                let vi = face[i];
                let mi_h = self.corner_m[s + i] * hinv;
                g[vi] += n * self.corner_y[s + i] - self.corner_m[s + i] * hinv_gq;
                for (lj, &j) in local.iter().enumerate().take(li + 1) {
                    let mut b = -(mi_h * self.corner_m[s + j].transpose());
                    if i == j {
                        b += nn;
                    }
                    block.fixed_view_mut::<3, 3>(3 * li, 3 * lj).copy_from(&b);
                    if li != lj {
                        block
                            .fixed_view_mut::<3, 3>(3 * lj, 3 * li)
                            .copy_from(&b.transpose());
                    }
                }
            }
            if self.convexify && use_curv {
                // Projected Newton: the face's share of the closeness diagonal plus its
                // block, with negative eigenvalues clamped to zero, minus the share again.
                // The sum over faces stays ⪰ 0 (⪰ w_c I with the closeness term), so the
                // step is a descent direction without a global shift; faces whose local
                // Lagrangian Hessian is convex keep their exact curvature. It changes the
                // matrix, not the gradient, so not the fixed point.
                for (li, &i) in local.iter().enumerate() {
                    let share = self.options.closeness / self.active_valence[face[i]] as f64;
                    for r in 0..3 {
                        block[(3 * li + r, 3 * li + r)] += share;
                    }
                }
                let eig = block.clone().symmetric_eigen();
                if eig.eigenvalues.iter().any(|&l| l < 0.0) {
                    let clamped = eig.eigenvalues.map(|l| l.max(0.0));
                    block = &eig.eigenvectors
                        * DMatrix::from_diagonal(&clamped)
                        * eig.eigenvectors.transpose();
                }
                for (li, &i) in local.iter().enumerate() {
                    let share = self.options.closeness / self.active_valence[face[i]] as f64;
                    for r in 0..3 {
                        block[(3 * li + r, 3 * li + r)] -= share;
                    }
                }
            }
            // Values in the order of `new`: for each free i, for each free j ≤ i, the
            // 3×3 block (lower half on the diagonal).
            let mut off = self.face_value_offset[a];
            for li in 0..kf {
                for lj in 0..=li {
                    if li == lj {
                        for r in 0..3 {
                            for c in 0..=r {
                                self.values[off] = block[(3 * li + r, 3 * li + c)];
                                off += 1;
                            }
                        }
                    } else {
                        for r in 0..3 {
                            for c in 0..3 {
                                self.values[off] = block[(3 * li + r, 3 * lj + c)];
                                off += 1;
                            }
                        }
                    }
                }
            }
        }
        for (k, &v) in self.free_vertices.iter().enumerate() {
            rhs[3 * k] = -g[v].x;
            rhs[3 * k + 1] = -g[v].y;
            rhs[3 * k + 2] = -g[v].z;
        }
        Ok(())
    }

    /// Plane steps dq = −H⁻¹ (g_q + Σ_i M_iᵀ Δx_i), and the linearized constraint values
    /// c_i + n·Δx_i + g_i·dq for the multiplier update.
    fn back_substitute(&mut self, step: &[Vec3]) {
        let rho = self.penalty;
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let n = self.planes[f].n;
            let loc = &mut self.face_local[f];
            let mut acc = loc.gq;
            for (i, &v) in face.iter().enumerate() {
                if self.free_index[v] != NOT_FREE {
                    acc += self.corner_m[s + i].transpose() * step[v];
                }
            }
            let dq = -(loc.hinv * acc);
            loc.dq = dq;
            for (i, &v) in face.iter().enumerate() {
                let c = (self.corner_y[s + i] - self.lambda[s + i]) / rho;
                self.lin_residual[s + i] = c + n.dot(&step[v]) + self.corner_g[s + i].dot(&dq);
            }
        }
    }

    /// Planes after a step of length `alpha` along the last back-substituted plane steps.
    fn trial_planes(&self, alpha: f64, out: &mut [Plane]) {
        for &f in &self.active_faces {
            let loc = &self.face_local[f];
            let n = self.planes[f].n;
            let nn = (n + (loc.t1 * loc.dq[0] + loc.t2 * loc.dq[1]) * alpha).normalize();
            out[f] = Plane {
                n: nn,
                d: nn.dot(&loc.m) + loc.e + alpha * loc.dq[2],
            };
        }
    }

    /// Gradient of E (closeness + fairness of the displacement x − x0) at `x`, on every
    /// vertex (fixed ones included; callers read the free ones).
    fn objective_gradient(&self, x: &[Vec3], x0: &[Vec3], g: &mut [Vec3]) {
        let o = &self.options;
        g.iter_mut().for_each(|v| *v = Vec3::zeros());
        for &v in &self.free_vertices {
            g[v] = (x[v] - x0[v]) * o.closeness;
        }
        if o.fairness > 0.0 {
            for (v, nb) in &self.laplacian {
                let w = 1.0 / nb.len() as f64;
                let lv = (x[*v] - x0[*v]) - nb.iter().map(|&u| x[u] - x0[u]).sum::<Vec3>() * w;
                let lv = lv * o.fairness;
                g[*v] += lv;
                for &u in nb {
                    g[u] -= lv * w;
                }
            }
        }
    }

    /// Relative KKT stationarity residual at (x, planes, λ): ‖∇E + Jᵀλ‖ / ‖∇E‖ over the
    /// free positions and the plane parameters, with c_i = n_f·x_i − d_f. The plane part
    /// is Σ_i λ_i ∂c_i/∂(a, b, e) = Σ_i λ_i (t₁·(x_i − m), t₂·(x_i − m), −1). The least-
    /// squares multipliers could only do better, so this bounds the first-order optimality
    /// error (0 when ∇E is 0, i.e. nothing moved).
    fn stationarity(&self, x: &[Vec3], x0: &[Vec3]) -> f64 {
        let mut g = vec![Vec3::zeros(); self.num_vertices];
        self.objective_gradient(x, x0, &mut g);
        let grad_norm2: f64 = self
            .free_vertices
            .iter()
            .map(|&v| g[v].norm_squared())
            .sum();
        let mut plane_part = 0.0;
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let n = self.planes[f].n;
            let (t1, t2) = tangent_basis(n);
            let m = face.iter().map(|&v| x[v]).sum::<Vec3>() / face.len() as f64;
            let mut gq = Vector3::zeros();
            for (i, &v) in face.iter().enumerate() {
                let l = self.lambda[s + i];
                g[v] += n * l;
                gq += Vector3::new(t1.dot(&(x[v] - m)), t2.dot(&(x[v] - m)), -1.0) * l;
            }
            plane_part += gq.norm_squared();
        }
        let res2: f64 = self
            .free_vertices
            .iter()
            .map(|&v| g[v].norm_squared())
            .sum::<f64>()
            + plane_part;
        if grad_norm2 > 0.0 {
            (res2 / grad_norm2).sqrt()
        } else {
            0.0
        }
    }

    /// Augmented-Lagrangian merit E(x) + Σ λ c + ½ ρ Σ c², c_i = n_f·x_i − d_f.
    fn merit(&self, x: &[Vec3], x0: &[Vec3], planes: &[Plane]) -> f64 {
        let mut e = self.objective(x, x0);
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let Plane { n, d } = planes[f];
            for (i, &v) in self.faces.face(f).iter().enumerate() {
                let c = n.dot(&x[v]) - d;
                e += self.lambda[s + i] * c + 0.5 * self.penalty * c * c;
            }
        }
        e
    }
}

/// An orthonormal basis of the plane orthogonal to the unit vector `n`.
fn tangent_basis(n: Vec3) -> (Vec3, Vec3) {
    let a = if n.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let t1 = (a - n * n.dot(&a)).normalize();
    (t1, n.cross(&t1))
}

/// ‖K x − b‖ for K stored as its lower triangle (column-compressed).
fn residual_norm(k: &faer::sparse::SparseColMat<usize, f64>, x: &[f64], b: &[f64]) -> f64 {
    let k = k.as_ref();
    let sym = k.symbolic();
    let (ptr, rows, vals) = (sym.col_ptr(), sym.row_idx(), k.val());
    let nnz = sym.col_nnz();
    let mut y: Vec<f64> = b.iter().map(|v| -v).collect();
    for j in 0..x.len() {
        let end = nnz.map_or(ptr[j + 1], |c| ptr[j] + c[j]);
        for p in ptr[j]..end {
            let (i, v) = (rows[p], vals[p]);
            y[i] += v * x[j];
            if i != j {
                y[j] += v * x[i];
            }
        }
    }
    y.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Pattern entries of the 3×3 block between unknown vertices a and b (a's row block ≥ b's
/// in local face order; `SymmetricPattern` mirrors everything into the lower triangle). A
/// diagonal block contributes only its lower half, so no entry is counted twice.
fn push_block(entries: &mut Vec<(usize, usize)>, a: usize, b: usize) {
    if a == b {
        for r in 0..3 {
            for c in 0..=r {
                entries.push((3 * a + r, 3 * a + c));
            }
        }
    } else {
        for r in 0..3 {
            for c in 0..3 {
                entries.push((3 * a + r, 3 * b + c));
            }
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

/// How far a mesh is from planar, and whether [`Planarizer`] can fix it (cheap: no solve).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// Planarity of the mesh as it is.
    pub planarity: PlanarityStats,
    /// Faces of degree ≥ 4 above 1e-8 % (the default planarize tolerance).
    pub non_planar_faces: usize,
    /// Whether `planarize` (without fixed vertices) accepts this mesh.
    pub planarizable: bool,
    /// Why not, if it is not.
    pub reason: Option<String>,
}

/// How far `mesh` is from planar and whether `planarize` would accept it.
pub fn diagnose(mesh: &PolyMesh) -> Diagnosis {
    let planarity = PlanarityStats::of_positions(mesh.faces(), &mesh.positions);
    let mut buf = Vec::new();
    let non_planar_faces = (0..mesh.num_faces())
        .filter(|&f| {
            buf.clear();
            buf.extend(mesh.face_points(f));
            buf.len() >= 4 && polygon_planarity(&buf) > PlanarizeOptions::default().tolerance
        })
        .count();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let degenerate = mesh.degenerate_faces();
    let reason = if !topo.non_manifold_edges.is_empty() {
        Some(format!(
            "{} non-manifold edge(s)",
            topo.non_manifold_edges.len()
        ))
    } else if let Some(&f) = degenerate.first() {
        Some(format!(
            "{} degenerate face(s) (e.g. face {f}: a repeated vertex or zero area)",
            degenerate.len()
        ))
    } else {
        None
    };
    Diagnosis {
        planarity,
        non_planar_faces,
        planarizable: reason.is_none(),
        reason,
    }
}
