//! Shape-space exploration (paper §5, App. B): the linear space of meshes whose faces are
//! affine images of the rest faces, its fairness-energy modes, and navigation in it.
//!
//! # Setup and hot calls
//! [`ShapeSpace::new`] normalizes the mesh (unit bounding-box diagonal, centred), computes
//! the per-coordinate null basis E of the compatibility rows ([`null_space`]), the energy
//! Hessian at the origin, the intrinsic Hessian H^I = Ẽᵀ H Ẽ (eq. 7, Ẽ = E ⊗ I₃: the same
//! basis for x, y and z) and its lowest non-trivial eigenvectors (the modes). Evaluating a
//! point, [`ShapeSpace::point`] / [`ShapeSpace::at`], is then one |V| × k product or a
//! combination of two stored mode vectors. [`ShapeSpace::recenter`] moves the expansion
//! point and recomputes H^I and the modes there; the basis is constant (the space is
//! linear), only the Hessian changes (for the similarity energy; the Dirichlet energy is
//! quadratic).
//!
//! # The normal fibre
//! A shape is a set of vertex positions q. Each face's map also has a normal image m_f,
//! which moves no vertex (§5.1: the fibre). It is not a shape-space coordinate: the
//! compatibility rows of planar faces do not involve it ([`null_space`]), and the energy of
//! a shape is F(q) = min_m F(q, m), i.e. m is eliminated at its energy-optimal value. So the
//! gradient is ∂F/∂q at the optimal m (envelope theorem) and the Hessian is the Schur
//! complement S = H_qq − H_qm H_mm⁻¹ H_mq, which we never form: H^I = ẼᵀH_qqẼ − YᵀH_mm⁻¹Y
//! with Y = H_mq Ẽ (k sparse solves), or, in the sparse solver, a solve with the whole
//! sparse (q, m) matrix. A relative 1e-10 ridge on H_mm keeps the elimination defined where
//! the energy does not see a fibre direction (a flat region under the Dirichlet energy
//! alone); it changes eigenvalues by that relative amount at most.
//!
//! # Trivial modes
//! Global affine maps of each connected component, x ↦ xA + t, are always in the space (they
//! make every A_f equal). [`TrivialFilter`] chooses which of them are filtered out
//! (translations, rotations and uniform scale about the bounding-box centre, or all 12):
//! modes are the eigenvectors of H^I restricted to the orthogonal complement of the chosen
//! fields, so they are orthogonal to them exactly (in ambient positions, since E is
//! orthonormal).
//!
//! # Two eigensolvers
//! - Dense: eigen-decomposition of the (3k − t)² compressed H^I. Right when k is small
//!   (architectural quad and hex meshes: k ≈ χ + |B|/2).
//! - Sparse: when the space is large (a triangle mesh: every displacement is compatible,
//!   k = |V|), a dense H^I is O(|V|²) memory and O(|V|³) time. We find the lowest modes by
//!   block shift-invert subspace iteration (Rayleigh–Ritz; a block method because symmetric
//!   meshes have repeated eigenvalues) on the constrained problem: one
//!   sparse LDLᵀ of the quasi-definite matrix [[H_qq + δI, H_qm, Ĉᵀ], [H_mq, H_mm, 0],
//!   [Ĉ, 0, −εI]] gives (S + δI)⁻¹ on {Ĉ q = 0} without forming S or a basis, and the
//!   trivial fields are deflated exactly by the constrained-inverse formula
//!   x = Bv − W (TᵀW)⁻¹ Wᵀ v, W = B T. Memory O(nnz(L) + |V| · block).

pub mod energy;
pub mod null_space;

pub use energy::{EnergyMix, Fairness};
pub use null_space::{ConstraintMatrix, NullBasis};

use crate::affine::{CompatibilitySystem, fairness_weights};
use crate::error::{Element, Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::{PolyMesh, Topology, Vec3};
use crate::quality;
use faer::linalg::matmul::matmul;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Accum, Mat, MatRef, Par, Side};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Which global affine fields count as trivial modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TrivialFilter {
    /// The three global translations.
    pub translations: bool,
    /// The three infinitesimal global rotations.
    pub rotations: bool,
    /// Uniform global scaling.
    pub scale: bool,
    /// All 12 global affine maps (implies the three above).
    pub affine: bool,
}

impl TrivialFilter {
    /// Filter nothing.
    pub const NONE: TrivialFilter = TrivialFilter {
        translations: false,
        rotations: false,
        scale: false,
        affine: false,
    };
    /// Translations, rotations and scale (7 fields).
    pub const SIMILARITY: TrivialFilter = TrivialFilter {
        translations: true,
        rotations: true,
        scale: true,
        affine: false,
    };
    /// All 12 global affine fields (the default).
    pub const AFFINE: TrivialFilter = TrivialFilter {
        translations: true,
        rotations: true,
        scale: true,
        affine: true,
    };
}

impl Default for TrivialFilter {
    fn default() -> Self {
        TrivialFilter::AFFINE
    }
}

/// Dense or sparse eigensolver (see the module docs); `Auto` picks dense when the compressed
/// intrinsic Hessian and the basis products fit comfortably in memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EigenSolver {
    /// Dense when it fits, else sparse.
    #[default]
    Auto,
    /// Dense eigensolver on the compressed intrinsic Hessian.
    Dense,
    /// Sparse shift-invert subspace iteration.
    Sparse,
}

/// Options of a [`ShapeSpace`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ShapeSpaceOptions {
    /// The fairness energy whose Hessian gives the modes.
    pub energy: EnergyMix,
    /// Number of non-trivial modes to compute.
    pub modes: usize,
    /// Singular-value threshold τ of the null space: keep directions e with ‖C e‖ ≤ τ
    /// (‖e‖ = 1, C with orthonormal face rows, mesh at unit bbox diagonal). `None` (the
    /// default): the numerical rank at the largest gap of the spectrum
    /// ([`null_space::RankRule::Gap`]), so the dimension does not depend on a threshold.
    pub tol: Option<f64>,
    /// Which global affine fields are filtered as trivial modes.
    pub trivial: TrivialFilter,
    /// Dense or sparse eigensolver.
    pub solver: EigenSolver,
}

impl Default for ShapeSpaceOptions {
    fn default() -> Self {
        ShapeSpaceOptions {
            energy: EnergyMix::default(),
            modes: 8,
            tol: None,
            trivial: TrivialFilter::default(),
            solver: EigenSolver::Auto,
        }
    }
}

/// Wall-clock times of [`ShapeSpace::new`], milliseconds.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct ShapeSpaceTimings {
    /// Null space of the compatibility rows.
    pub null_space: f64,
    /// Intrinsic Hessian assembly.
    pub hessian: f64,
    /// Eigen-decomposition.
    pub eigen: f64,
    /// The whole precomputation.
    pub total: f64,
}

/// The report; its JSON keys are a contract (`explore`'s modes.json).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ShapeSpaceReport {
    /// Per-coordinate dimension of the (approximate) null space.
    pub dimension: usize,
    /// True only when the numerical rank sits at a gap of at least 1e3 between the kept
    /// and the dropped singular values (or there are no constraint rows). False in the
    /// sparse solver with constraint rows: `dimension` is then the App. B count (a lower
    /// bound), not a computed rank.
    pub dimension_exact: bool,
    /// App. B count 3|F| + |V| − |H| per coordinate (χ + |B|/2 for pure quad meshes): the
    /// reference the computed dimension is compared with.
    pub appendix_b_bound: i64,
    /// Compatibility rows minus the rank of C (rank = |V| − dimension): 0 when the rows are
    /// independent.
    pub dependent_constraints: i64,
    /// How the rank was chosen: "gap" (default) or "tolerance" (`--tol`).
    pub rank_rule: String,
    /// Up to three kept singular values just below the gap, and up to three dropped ones
    /// just above it, ascending.
    pub sigma_below_gap: Vec<f64>,
    /// Up to three dropped singular values just above the gap, ascending.
    pub sigma_above_gap: Vec<f64>,
    /// Trivial fields filtered (ambient, all coordinates together).
    pub trivial_modes: usize,
    /// Lowest non-trivial eigenvalues of H^I, ascending.
    pub eigenvalues: Vec<f64>,
    /// The eigensolver used: "dense" or "sparse".
    pub solver: String,
    /// Set when the requested solver could not be used (e.g. the sparse factorization broke
    /// down and the dense solver was used instead): what happened.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver_note: Option<String>,
    /// The singular-value threshold: `--tol` under the tolerance rule; under the gap rule
    /// the geometric mean of the two sides of the gap (any threshold inside the gap gives
    /// the same dimension).
    pub tolerance: f64,
    /// ρ = ‖C T‖₂ over the affine fields: the input's own incompatibility.
    pub input_incompatibility: f64,
    /// Largest kept and smallest dropped singular value, and their ratio (the gap, with
    /// the kept side floored at the round-off level 1e-12 × C's largest column norm).
    pub sigma_kept_max: f64,
    /// Smallest dropped singular value (None when nothing was dropped).
    pub sigma_dropped_min: Option<f64>,
    /// `sigma_dropped_min` / max(`sigma_kept_max`, round-off floor).
    pub gap: Option<f64>,
    /// Compatibility rows per coordinate (incl. pins of unused vertices).
    pub constraint_rows: usize,
    /// Subspace iterations of the null-space computation.
    pub null_space_iterations: usize,
    /// Faces whose similarity Hessian block was PSD-projected at the expansion point.
    pub projected_faces: usize,
    /// Where the time went.
    pub timings_ms: ShapeSpaceTimings,
}

/// One mode: an ambient displacement (mesh-independent units: max vertex move = 1 bbox
/// diagonal) and its coordinates in the basis.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue of the intrinsic Hessian H^I for this mode.
    pub eigenvalue: f64,
    /// Coordinate-major displacement, `3 |V|` (x block, y block, z block), internal units.
    pub displacement: Vec<f64>,
    /// Coordinates u in the basis (`3k`, coordinate-major), empty in the sparse solver.
    pub coefficients: Vec<f64>,
}

enum Basis {
    /// Orthonormal |V| × k.
    Dense(Mat<f64>),
    /// The whole space (no constraint rows): E = I, u = displacement.
    Full,
    /// Not materialized (sparse solver with constraint rows).
    Implicit,
}

/// Precomputed shape space of one mesh.
pub struct ShapeSpace {
    rest: PolyMesh,
    centre: Vec3,
    scale: f64,
    rest_n: PolyMesh,
    compat: CompatibilitySystem,
    face_weights: Vec<f64>,
    dirichlet: Vec<(usize, usize, f64)>,
    constraints: ConstraintMatrix,
    options: ShapeSpaceOptions,
    basis: Basis,
    /// Expansion point: internal positions (coordinate-major 3|V|) and normal images (3|F|).
    origin_q: Vec<f64>,
    origin_m: Vec<f64>,
    /// Orthonormal trivial fields, ambient 3|V| × t.
    trivial: Mat<f64>,
    modes: Vec<Mode>,
    report: ShapeSpaceReport,
}

impl ShapeSpace {
    /// Computes the null space, the intrinsic Hessian and the lowest modes of `mesh`.
    pub fn new(mesh: &PolyMesh, options: &ShapeSpaceOptions) -> Result<ShapeSpace> {
        let t0 = Instant::now();
        check_options(options)?;
        let nv = mesh.num_vertices();
        if mesh.num_faces() == 0 {
            return Err(Error::invalid_mesh(Element::Mesh, "the mesh has no faces"));
        }
        null_space::check_problem_size(mesh.faces())?;
        let topo = Topology::new(mesh.faces(), nv);
        let (lo, hi) = quality::bounding_box(&mesh.positions);
        let centre = (lo + hi) * 0.5;
        let scale = (hi - lo).norm();
        if !(scale > 0.0) {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                "the mesh has zero extent",
            ));
        }
        let rest_n = mesh.with_positions(
            mesh.positions
                .iter()
                .map(|&p| (p - centre) / scale)
                .collect(),
        )?;
        let compat = CompatibilitySystem::new(&rest_n)?;
        let (face_weights, dirichlet) = fairness_weights(&compat, &topo, &rest_n.positions);
        let constraints = constraint_matrix(&rest_n, &compat);
        let bound = topo.affine_dof_lower_bound();

        let mut origin_q = vec![0.0; 3 * nv];
        for (v, p) in rest_n.positions.iter().enumerate() {
            for c in 0..3 {
                origin_q[c * nv + v] = p[c];
            }
        }
        let origin_m: Vec<f64> = {
            let nf = mesh.num_faces();
            let mut m = vec![0.0; 3 * nf];
            for f in 0..nf {
                let h = compat.rest_normal_image(f);
                for c in 0..3 {
                    m[c * nf + f] = h[c];
                }
            }
            m
        };

        // The input's own incompatibility: ‖C T‖₂ over orthonormal affine fields x, y, z, 1
        // (per coordinate). Exactly planar meshes give round-off.
        let affine = {
            let mut t = Mat::<f64>::zeros(nv, 4);
            let used = mesh.used_vertices();
            for v in 0..nv {
                if used[v] {
                    let p = rest_n.positions[v];
                    t[(v, 0)] = p.x;
                    t[(v, 1)] = p.y;
                    t[(v, 2)] = p.z;
                    t[(v, 3)] = 1.0;
                }
            }
            range_basis(t.as_ref(), 1e-9)?
        };
        let rho = {
            let ct = constraints.apply(affine.as_ref());
            if ct.nrows() == 0 || ct.ncols() == 0 {
                0.0
            } else {
                ct.singular_values()
                    .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?
                    .first()
                    .copied()
                    .unwrap_or(0.0)
            }
        };
        let rule = match options.tol {
            Some(t) => null_space::RankRule::Tolerance(t),
            None => null_space::RankRule::Gap,
        };

        let expected = bound.max(4) as usize;
        let solver = match options.solver {
            EigenSolver::Auto => {
                // Dense needs about 4 arrays of 3(|V| + |F|) × 3k doubles; k from App. B.
                let k = expected.min(nv);
                let doubles = 36.0 * (nv + mesh.num_faces()) as f64 * k as f64;
                if constraints.num_rows() == 0 && nv > 3000 || doubles > 4e8 || k > 3000 {
                    EigenSolver::Sparse
                } else {
                    EigenSolver::Dense
                }
            }
            s => s,
        };

        let mut report = ShapeSpaceReport {
            appendix_b_bound: bound,
            tolerance: options.tol.unwrap_or(0.0),
            rank_rule: if options.tol.is_some() {
                "tolerance".into()
            } else {
                "gap".into()
            },
            input_incompatibility: rho,
            constraint_rows: constraints.num_rows(),
            ..Default::default()
        };
        let t_null = Instant::now();
        let basis = if constraints.num_rows() == 0 {
            report.dimension = nv;
            report.dimension_exact = true;
            if solver == EigenSolver::Dense {
                Basis::Dense(Mat::identity(nv, nv))
            } else {
                Basis::Full
            }
        } else if solver == EigenSolver::Dense {
            dense_basis(&constraints, rule, expected, &mut report)?
        } else {
            report.dimension = bound.max(0) as usize;
            report.dimension_exact = false;
            Basis::Implicit
        };
        // rank C = |V| − dimension; in the implicit (sparse) case the dimension is the App. B
        // count and this is 0 by construction, which `dimension_exact: false` flags.
        report.dependent_constraints =
            constraints.num_rows() as i64 - (nv as i64 - report.dimension as i64);
        report.timings_ms.null_space = t_null.elapsed().as_secs_f64() * 1e3;
        report.solver = match solver {
            EigenSolver::Sparse => "sparse".into(),
            _ => "dense".into(),
        };

        let trivial = trivial_fields(&rest_n, &topo, options.trivial)?;
        let mut space = ShapeSpace {
            rest: mesh.clone(),
            centre,
            scale,
            rest_n,
            compat,
            face_weights,
            dirichlet,
            constraints,
            options: options.clone(),
            basis,
            origin_q,
            origin_m,
            trivial,
            modes: Vec::new(),
            report,
        };
        match space.compute_modes() {
            Ok(()) => {}
            // The sparse shift-invert factorization can break down (a zero pivot of the
            // quasi-definite (q, m, λ) matrix under the similarity energy alone, or
            // non-finite values); the dense path has no such factorization. Fall back to it
            // when it fits, and say so.
            Err(Error::Numerical(msg)) if solver == EigenSolver::Sparse => {
                let k = if space.constraints.num_rows() == 0 {
                    nv
                } else {
                    expected.min(nv)
                };
                let doubles = 36.0 * (nv + mesh.num_faces()) as f64 * k as f64;
                if doubles > 4e8 || k > 3000 {
                    return Err(Error::Numerical(format!(
                        "the sparse eigensolver failed ({msg}), and the dense one is too                          large for this mesh (about {:.1} GB); try another --energy mix",
                        doubles * 8.0 / 1e9
                    )));
                }
                let t_null = Instant::now();
                space.basis = if space.constraints.num_rows() == 0 {
                    Basis::Dense(Mat::identity(nv, nv))
                } else {
                    let constraints = space.constraints.clone();
                    dense_basis(&constraints, rule, expected, &mut space.report)?
                };
                space.report.dependent_constraints = space.constraints.num_rows() as i64
                    - (nv as i64 - space.report.dimension as i64);
                space.report.timings_ms.null_space = t_null.elapsed().as_secs_f64() * 1e3;
                space.report.solver = "dense".into();
                space.report.solver_note = Some(format!(
                    "the sparse eigensolver failed ({msg}); used the dense one instead"
                ));
                space.compute_modes()?;
            }
            Err(e) => return Err(e),
        }
        space.report.timings_ms.total = t0.elapsed().as_secs_f64() * 1e3;
        Ok(space)
    }

    /// What the precomputation found.
    pub fn report(&self) -> &ShapeSpaceReport {
        &self.report
    }
    /// The non-trivial modes, lowest eigenvalue first.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }
    /// The options the space was built with.
    pub fn options(&self) -> &ShapeSpaceOptions {
        &self.options
    }
    /// Per-coordinate basis size k (|V| for the full space; 0 if not materialized).
    pub fn basis_dim(&self) -> usize {
        match &self.basis {
            Basis::Dense(e) => e.ncols(),
            Basis::Full => self.rest.num_vertices(),
            Basis::Implicit => 0,
        }
    }
    /// Basis vector i (per coordinate, length |V|), if the basis is materialized.
    pub fn basis_vector(&self, i: usize) -> Option<Vec<f64>> {
        match &self.basis {
            Basis::Dense(e) if i < e.ncols() => Some(e.col_as_slice(i).to_vec()),
            Basis::Full if i < self.rest.num_vertices() => {
                let mut v = vec![0.0; self.rest.num_vertices()];
                v[i] = 1.0;
                Some(v)
            }
            _ => None,
        }
    }
    /// The per-coordinate compatibility rows (q part) on the normalized mesh.
    pub fn constraints(&self) -> &ConstraintMatrix {
        &self.constraints
    }
    /// The orthonormal trivial fields (ambient, coordinate-major, 3|V| × t).
    pub fn trivial_fields(&self) -> MatRef<'_, f64> {
        self.trivial.as_ref()
    }

    /// The fairness energy of this mesh (internal units, ambient (q, m) variables).
    pub fn energy(&self) -> Fairness<'_> {
        Fairness {
            compat: &self.compat,
            mesh: &self.rest_n,
            face_weights: &self.face_weights,
            dirichlet: &self.dirichlet,
            mix: self.options.energy,
        }
    }

    /// x(u) = x0 + Σ u_i e_i with u in basis coordinates (3k, coordinate-major), mesh units.
    pub fn point(&self, u: &[f64]) -> Result<Vec<Vec3>> {
        let nv = self.rest.num_vertices();
        let k = self.basis_dim();
        if matches!(self.basis, Basis::Implicit) {
            return Err(Error::invalid_setup(
                "the sparse solver does not materialize a basis; navigate along modes",
            ));
        }
        if u.len() != 3 * k {
            return Err(Error::invalid_setup(format!(
                "expected {} basis coordinates (3 × {k}), got {}",
                3 * k,
                u.len()
            )));
        }
        check_finite(u)?;
        let mut x = self.origin_q.clone();
        match &self.basis {
            Basis::Dense(e) => {
                let um = MatRef::from_column_major_slice(u, k, 3);
                let mut d = Mat::<f64>::zeros(nv, 3);
                matmul(d.as_mut(), Accum::Replace, e.as_ref(), um, 1.0, Par::Seq);
                for c in 0..3 {
                    for v in 0..nv {
                        x[c * nv + v] += d[(v, c)];
                    }
                }
            }
            _ => {
                for (xi, ui) in x.iter_mut().zip(u) {
                    *xi += ui;
                }
            }
        }
        in_range(self.to_mesh_units(&x))
    }

    /// x0 + u·mode_a + v·mode_b, with u, v in units of the bounding-box diagonal (each
    /// mode's largest vertex displacement is one diagonal). Mesh units.
    pub fn at(&self, pair: (usize, usize), u: f64, v: f64) -> Result<Vec<Vec3>> {
        self.along_modes(&[(pair.0, u), (pair.1, v)])
    }

    /// x0 + Σ a_i · mode_i (amplitudes relative to the bbox diagonal), mesh units.
    pub fn along_modes(&self, amplitudes: &[(usize, f64)]) -> Result<Vec<Vec3>> {
        let x = self.internal_along_modes(amplitudes)?;
        in_range(self.to_mesh_units(&x))
    }

    fn internal_along_modes(&self, amplitudes: &[(usize, f64)]) -> Result<Vec<f64>> {
        let mut x = self.origin_q.clone();
        for &(i, a) in amplitudes {
            let mode = self.modes.get(i).ok_or_else(|| {
                Error::invalid_setup(format!(
                    "mode {i} does not exist ({} modes were computed)",
                    self.modes.len()
                ))
            })?;
            if !a.is_finite() {
                return Err(Error::invalid_setup(format!(
                    "amplitude {a} of mode {i} is not finite"
                )));
            }
            for (xi, d) in x.iter_mut().zip(&mode.displacement) {
                *xi += a * d;
            }
        }
        Ok(x)
    }

    /// Moves the expansion point to x0 + Σ a_i mode_i and recomputes H^I and the modes
    /// there (§5.1). The basis is unchanged.
    pub fn recenter(&mut self, amplitudes: &[(usize, f64)]) -> Result<()> {
        let t0 = Instant::now();
        let x = self.internal_along_modes(amplitudes)?;
        self.origin_q = x;
        self.relax_normals()?;
        self.compute_modes()?;
        self.report.timings_ms.total = t0.elapsed().as_secs_f64() * 1e3;
        Ok(())
    }

    /// Moves the expansion point to the point of the space nearest `positions` (a mesh of
    /// the same connectivity, in mesh units: e.g. an earlier explored or deformed shape),
    /// the orthogonal projection x0 + Ẽ Ẽᵀ (x − x0), and recomputes H^I and the modes there
    /// like [`ShapeSpace::recenter`]. Returns how far `positions` was from the space: the
    /// largest vertex distance to its projection over the bounding-box diagonal (round-off
    /// for a point of the space).
    pub fn recenter_at(&mut self, positions: &[Vec3]) -> Result<f64> {
        let t0 = Instant::now();
        let nv = self.rest.num_vertices();
        if positions.len() != nv {
            return Err(Error::invalid_setup(format!(
                "the new origin has {} vertices, the mesh {nv}",
                positions.len()
            )));
        }
        if let Some(v) = positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(Error::invalid_setup(format!(
                "the new origin has a non-finite position at vertex {v}"
            )));
        }
        let mut x: Vec<f64> = vec![0.0; 3 * nv];
        for (v, p) in positions.iter().enumerate() {
            let q = (p - self.centre) / self.scale;
            for c in 0..3 {
                x[c * nv + v] = q[c] - self.origin_q[c * nv + v];
            }
        }
        let projected: Vec<f64> = match &self.basis {
            Basis::Full => x.clone(),
            Basis::Dense(e) => {
                let k = e.ncols();
                let xm = MatRef::from_column_major_slice(&x, nv, 3);
                let mut u = Mat::<f64>::zeros(k, 3);
                matmul(
                    u.as_mut(),
                    Accum::Replace,
                    e.as_ref().transpose(),
                    xm,
                    1.0,
                    Par::Seq,
                );
                let mut px = Mat::<f64>::zeros(nv, 3);
                matmul(
                    px.as_mut(),
                    Accum::Replace,
                    e.as_ref(),
                    u.as_ref(),
                    1.0,
                    Par::Seq,
                );
                (0..3 * nv).map(|i| px[(i % nv, i / nv)]).collect()
            }
            Basis::Implicit => {
                return Err(Error::invalid_setup(
                    "recentring at a given mesh needs the null basis: use the dense solver",
                ));
            }
        };
        let distance = (0..nv)
            .map(|v| {
                (0..3)
                    .map(|c| (x[c * nv + v] - projected[c * nv + v]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max);
        for (o, d) in self.origin_q.iter_mut().zip(&projected) {
            *o += d;
        }
        self.relax_normals()?;
        self.compute_modes()?;
        self.report.timings_ms.total = t0.elapsed().as_secs_f64() * 1e3;
        Ok(distance)
    }

    /// The mesh at the current expansion point (mesh units).
    pub fn origin(&self) -> Vec<Vec3> {
        self.to_mesh_units(&self.origin_q)
    }

    fn to_mesh_units(&self, x: &[f64]) -> Vec<Vec3> {
        let nv = self.rest.num_vertices();
        (0..nv)
            .map(|v| Vec3::new(x[v], x[nv + v], x[2 * nv + v]) * self.scale + self.centre)
            .collect()
    }

    /// The expansion point in [`Fairness`]'s variables (internal units): positions
    /// coordinate-major (3|V|), then the energy-optimal normal images m_f (3|F|).
    pub fn expansion_point(&self) -> Vec<f64> {
        self.ambient()
    }

    fn ambient(&self) -> Vec<f64> {
        let mut x = self.origin_q.clone();
        x.extend_from_slice(&self.origin_m);
        x
    }

    /// m at the expansion point: a few Newton steps on F(q, ·) from the area-scaled target
    /// normals (the energy fixes the fibre; see the module docs).
    fn relax_normals(&mut self) -> Result<()> {
        let nv = self.rest.num_vertices();
        let nf = self.rest.num_faces();
        let q: Vec<Vec3> = (0..nv)
            .map(|v| {
                Vec3::new(
                    self.origin_q[v],
                    self.origin_q[nv + v],
                    self.origin_q[2 * nv + v],
                )
            })
            .collect();
        for f in 0..nf {
            let pts: Vec<Vec3> = self.rest.face(f).iter().map(|&v| q[v]).collect();
            let m = self.compat.normal_image_for(f, &pts);
            for c in 0..3 {
                self.origin_m[c * nf + f] = m[c];
            }
        }
        for _ in 0..5 {
            let x = self.ambient();
            let energy = self.energy();
            let g = energy.gradient(&x);
            let gm = &g[3 * nv..];
            let gnorm = gm.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(gnorm > 1e-13) {
                break;
            }
            let h = energy.hessian(&x);
            let blocks = split_hessian(&h.triplets, 3 * nv, 3 * nf);
            let mut mm = factor_mm(&blocks.mm_lower, 3 * nf)?;
            let mut step = Mat::<f64>::from_fn(3 * nf, 1, |i, _| gm[i]);
            mm.solve_in_place(step.as_mut());
            for i in 0..3 * nf {
                self.origin_m[i] -= step[(i, 0)];
            }
        }
        Ok(())
    }

    fn compute_modes(&mut self) -> Result<()> {
        let t_h = Instant::now();
        let nv = self.rest.num_vertices();
        let nf = self.rest.num_faces();
        let x = self.ambient();
        let h = self.energy().hessian(&x);
        self.report.projected_faces = h.projected_faces;
        let blocks = split_hessian(&h.triplets, 3 * nv, 3 * nf);
        drop(h);
        let want = self.options.modes;
        let (values, vectors, coefficients) = match &self.basis {
            Basis::Dense(e) => {
                let hi = intrinsic_hessian(e.as_ref(), &blocks, nv, nf)?;
                self.report.timings_ms.hessian = t_h.elapsed().as_secs_f64() * 1e3;
                let t_e = Instant::now();
                let k = e.ncols();
                // Trivial fields in basis coordinates: Tc = Ẽᵀ T.
                let t = self.trivial.ncols();
                let mut tc = Mat::<f64>::zeros(3 * k, t);
                for c in 0..3 {
                    let tb = self.trivial.as_ref().subrows(c * nv, nv);
                    matmul(
                        tc.as_mut().subrows_mut(c * k, k),
                        Accum::Replace,
                        e.as_ref().transpose(),
                        tb,
                        1.0,
                        par_for(9 * (nv + nf) * k * k),
                    );
                }
                let (z, nt) = complement(tc.as_ref())?;
                self.report.trivial_modes = nt;
                let mut hz = Mat::<f64>::zeros(z.ncols(), z.ncols());
                let mut tmp = Mat::<f64>::zeros(3 * k, z.ncols());
                matmul(
                    tmp.as_mut(),
                    Accum::Replace,
                    hi.as_ref(),
                    z.as_ref(),
                    1.0,
                    par_for(9 * (nv + nf) * k * k),
                );
                matmul(
                    hz.as_mut(),
                    Accum::Replace,
                    z.as_ref().transpose(),
                    tmp.as_ref(),
                    1.0,
                    par_for(9 * (nv + nf) * k * k),
                );
                let hz = symmetrize(hz);
                if hz.nrows() == 0 {
                    // Nothing but trivial fields: the space has no modes to explore.
                    self.report.timings_ms.eigen = t_e.elapsed().as_secs_f64() * 1e3;
                    self.modes.clear();
                    self.report.eigenvalues.clear();
                    return Ok(());
                }
                let eig = hz
                    .self_adjoint_eigen(Side::Lower)
                    .map_err(|e| Error::Numerical(format!("eigen-decomposition failed: {e:?}")))?;
                let s = eig.S().column_vector();
                let u = eig.U();
                let n = want.min(z.ncols());
                let mut vals = Vec::with_capacity(n);
                let mut vecs = Vec::with_capacity(n);
                let mut coefs = Vec::with_capacity(n);
                for i in 0..n {
                    let mut coef = vec![0.0; 3 * k];
                    for (r, cf) in coef.iter_mut().enumerate() {
                        let mut acc = 0.0;
                        for j in 0..z.ncols() {
                            acc += z[(r, j)] * u[(j, i)];
                        }
                        *cf = acc;
                    }
                    let cm = MatRef::from_column_major_slice(&coef, k, 3);
                    let mut d = Mat::<f64>::zeros(nv, 3);
                    matmul(d.as_mut(), Accum::Replace, e.as_ref(), cm, 1.0, Par::Seq);
                    let mut disp = vec![0.0; 3 * nv];
                    for c in 0..3 {
                        for v in 0..nv {
                            disp[c * nv + v] = d[(v, c)];
                        }
                    }
                    vals.push(s[i]);
                    vecs.push(disp);
                    coefs.push(coef);
                }
                self.report.timings_ms.eigen = t_e.elapsed().as_secs_f64() * 1e3;
                (vals, vecs, coefs)
            }
            Basis::Full | Basis::Implicit => {
                let (vals, vecs, t_hess, nt) = sparse_modes(
                    &blocks,
                    &self.constraints,
                    self.trivial.as_ref(),
                    nv,
                    nf,
                    want,
                )?;
                self.report.trivial_modes = nt;
                self.report.timings_ms.hessian = t_h.elapsed().as_secs_f64() * 1e3 - t_hess.1;
                self.report.timings_ms.eigen = t_hess.1;
                let full = matches!(self.basis, Basis::Full);
                let coefs = vecs
                    .iter()
                    .map(|v| if full { v.clone() } else { Vec::new() })
                    .collect();
                (vals, vecs, coefs)
            }
        };
        // Normalize: largest vertex displacement = 1 (one bbox diagonal), sign fixed so the
        // largest-magnitude coordinate is positive (deterministic output).
        self.modes = values
            .into_iter()
            .zip(vectors)
            .zip(coefficients)
            .map(|((eigenvalue, mut d), mut coef)| {
                let mut best = 0.0f64;
                let mut sign = 1.0;
                let mut maxc = 0.0f64;
                for v in 0..nv {
                    let n = (d[v].powi(2) + d[nv + v].powi(2) + d[2 * nv + v].powi(2)).sqrt();
                    best = best.max(n);
                }
                for &c in &d {
                    if c.abs() > maxc {
                        maxc = c.abs();
                        sign = c.signum();
                    }
                }
                let s = if best > 0.0 { sign / best } else { 1.0 };
                d.iter_mut().for_each(|x| *x *= s);
                coef.iter_mut().for_each(|x| *x *= s);
                Mode {
                    eigenvalue,
                    displacement: d,
                    coefficients: coef,
                }
            })
            .collect();
        self.report.eigenvalues = self.modes.iter().map(|m| m.eigenvalue).collect();
        if let Some(m) = self.modes.iter().position(|m| {
            !m.eigenvalue.is_finite() || m.displacement.iter().any(|d| !d.is_finite())
        }) {
            return Err(Error::Numerical(format!(
                "mode {m} is not finite (the energy may vanish on this mesh, e.g. dirichlet \
                 alone on a mesh without interior edges)"
            )));
        }
        Ok(())
    }
}

/// Positions far beyond the mesh (huge amplitudes) are refused, not returned as ±∞.
fn in_range(p: Vec<Vec3>) -> Result<Vec<Vec3>> {
    if let Some((v, problem)) = p.iter().enumerate().find_map(|(v, q)| {
        q.iter()
            .find_map(|&c| crate::mesh::coordinate_problem(c))
            .map(|m| (v, m))
    }) {
        return Err(Error::invalid_setup(format!(
            "the amplitudes move vertex {v} too far: it would have {problem}"
        )));
    }
    Ok(p)
}

/// The dense null basis of `constraints` and its part of the report.
fn dense_basis(
    constraints: &ConstraintMatrix,
    rule: null_space::RankRule,
    expected: usize,
    report: &mut ShapeSpaceReport,
) -> Result<Basis> {
    let nb = null_space::null_basis(constraints, rule, expected)?;
    let k = nb.basis.ncols();
    report.dimension = k;
    report.dimension_exact = nb.gap.is_none_or(|g| g >= null_space::EXACT_GAP);
    report.sigma_kept_max = nb.kept_sigma.iter().copied().fold(0.0, f64::max);
    report.sigma_dropped_min = nb.next_sigma;
    report.gap = nb.gap;
    report.sigma_below_gap = nb.spectrum[k.saturating_sub(3)..k].to_vec();
    report.sigma_above_gap = nb.spectrum[k..(k + 3).min(nb.spectrum.len())].to_vec();
    if rule == null_space::RankRule::Gap {
        report.tolerance = match nb.next_sigma {
            Some(next) => (next * report.sigma_kept_max.max(nb.sigma_floor)).sqrt(),
            None => report.sigma_kept_max.max(nb.sigma_floor),
        };
    }
    report.null_space_iterations = nb.iterations;
    Ok(Basis::Dense(nb.basis))
}

fn check_options(o: &ShapeSpaceOptions) -> Result<()> {
    let e = o.energy;
    let ok = |w: f64| w.is_finite() && w >= 0.0;
    if !ok(e.similarity) || !ok(e.dirichlet) {
        return Err(Error::invalid_setup(format!(
            "energy weights must be finite and non-negative, got similarity={} dirichlet={}",
            e.similarity, e.dirichlet
        )));
    }
    if e.similarity + e.dirichlet == 0.0 {
        return Err(Error::invalid_setup(
            "the energy mix is zero: give similarity and/or dirichlet a positive weight",
        ));
    }
    if o.modes == 0 {
        return Err(Error::invalid_setup("modes must be at least 1"));
    }
    if let Some(t) = o.tol
        && !(t.is_finite() && t > 0.0)
    {
        return Err(Error::invalid_setup(format!(
            "the null-space tolerance must be a positive number, got {t}"
        )));
    }
    Ok(())
}

fn check_finite(u: &[f64]) -> Result<()> {
    if let Some(i) = u.iter().position(|x| !x.is_finite()) {
        return Err(Error::invalid_setup(format!(
            "coordinate {i} ({}) is not finite",
            u[i]
        )));
    }
    Ok(())
}

/// The q part of every face row, plus a unit row pinning each unused vertex (otherwise
/// every unused vertex would be a free, energy-less direction).
fn constraint_matrix(mesh: &PolyMesh, compat: &CompatibilitySystem) -> ConstraintMatrix {
    let mut c = ConstraintMatrix {
        num_cols: mesh.num_vertices(),
        offsets: vec![0],
        cols: Vec::new(),
        vals: Vec::new(),
    };
    for f in 0..mesh.num_faces() {
        let face = mesh.face(f);
        for r in 0..compat.num_rows(f) {
            let row = compat.row(f, r);
            for (j, &v) in face.iter().enumerate() {
                c.cols.push(v);
                c.vals.push(row[j]);
            }
            c.offsets.push(c.cols.len());
        }
    }
    for v in mesh.unused_vertices() {
        c.cols.push(v);
        c.vals.push(1.0);
        c.offsets.push(c.cols.len());
    }
    c
}

/// Orthonormal basis of the range of `a` (rank cut `rel` × largest singular value).
fn range_basis(a: MatRef<'_, f64>, rel: f64) -> Result<Mat<f64>> {
    if a.ncols() == 0 {
        return Ok(Mat::zeros(a.nrows(), 0));
    }
    let svd = a
        .thin_svd()
        .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?;
    let s = svd.S().column_vector();
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    let r = (0..s.nrows()).filter(|&i| s[i] > rel * smax).count();
    Ok(svd.U().subcols(0, r).to_owned())
}

/// An orthonormal basis of the orthogonal complement of range(t) and the rank of t.
fn complement(t: MatRef<'_, f64>) -> Result<(Mat<f64>, usize)> {
    let n = t.nrows();
    if t.ncols() == 0 {
        return Ok((Mat::identity(n, n), 0));
    }
    let svd = t
        .svd()
        .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?;
    let s = svd.S().column_vector();
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    let r = (0..s.nrows()).filter(|&i| s[i] > 1e-8 * smax).count();
    Ok((svd.U().subcols(r, n - r).to_owned(), r))
}

/// Threads only pay off for large products on this 2-core machine; small ones run
/// sequentially (thread hand-off cost more than the product itself).
fn par_for(size: usize) -> Par {
    if size > 400_000_000 {
        Par::rayon(0)
    } else {
        Par::Seq
    }
}

fn symmetrize(m: Mat<f64>) -> Mat<f64> {
    let n = m.nrows();
    Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
}

/// Trivial fields of every connected component (ambient 3|V|, coordinate-major),
/// orthonormalized. Rotations and scale are about the component's centroid.
fn trivial_fields(mesh: &PolyMesh, topo: &Topology, filter: TrivialFilter) -> Result<Mat<f64>> {
    let nv = mesh.num_vertices();
    let mut comp = vec![usize::MAX; nv];
    for f in 0..mesh.num_faces() {
        for &v in mesh.face(f) {
            comp[v] = topo.face_component[f];
        }
    }
    let mut cols: Vec<Vec<f64>> = Vec::new();
    for k in 0..topo.num_components {
        let verts: Vec<usize> = (0..nv).filter(|&v| comp[v] == k).collect();
        let c = verts.iter().map(|&v| mesh.positions[v]).sum::<Vec3>() / verts.len() as f64;
        let field = |g: &dyn Fn(Vec3) -> Vec3| {
            let mut x = vec![0.0; 3 * nv];
            for &v in &verts {
                let d = g(mesh.positions[v] - c);
                for a in 0..3 {
                    x[a * nv + v] = d[a];
                }
            }
            x
        };
        let unit = |a: usize| {
            let mut e = Vec3::zeros();
            e[a] = 1.0;
            e
        };
        if filter.translations || filter.affine {
            for a in 0..3 {
                cols.push(field(&|_| unit(a)));
            }
        }
        if filter.rotations && !filter.affine {
            for a in 0..3 {
                cols.push(field(&|p| unit(a).cross(&p)));
            }
        }
        if filter.scale && !filter.affine {
            cols.push(field(&|p| p));
        }
        if filter.affine {
            for a in 0..3 {
                for b in 0..3 {
                    cols.push(field(&|p| unit(b) * p[a]));
                }
            }
        }
    }
    let t = Mat::from_fn(3 * nv, cols.len(), |i, j| cols[j][i]);
    range_basis(t.as_ref(), 1e-9)
}

/// The Hessian split into the blocks the elimination of m needs.
struct Blocks {
    /// q–q block, full, as three column blocks (coordinate d: columns d|V|..(d+1)|V|).
    qq_cols: Vec<SparseColMat<usize, f64>>,
    /// m–q block (3|F| × 3|V|) as three column blocks.
    mq_cols: Vec<SparseColMat<usize, f64>>,
    /// Lower-triangle entries (all blocks) for the sparse solver, and of the m–m block.
    all_lower: Vec<(usize, usize, f64)>,
    mm_lower: Vec<(usize, usize, f64)>,
}

fn split_hessian(t: &[Triplet<usize, usize, f64>], nq: usize, nm: usize) -> Blocks {
    let nv = nq / 3;
    let mut qq: Vec<Vec<Triplet<usize, usize, f64>>> = vec![Vec::new(); 3];
    let mut mq: Vec<Vec<Triplet<usize, usize, f64>>> = vec![Vec::new(); 3];
    let mut all_lower = Vec::new();
    let mut mm_lower = Vec::new();
    for e in t {
        let (r, c, v) = (e.row, e.col, e.val);
        if r >= c {
            all_lower.push((r, c, v));
        }
        if c < nq {
            let d = c / nv;
            let cl = c - d * nv;
            if r < nq {
                qq[d].push(Triplet::new(r, cl, v));
            } else {
                mq[d].push(Triplet::new(r - nq, cl, v));
            }
        } else if r >= nq && r >= c {
            mm_lower.push((r - nq, c - nq, v));
        }
    }
    let build = |rows: usize, t: &[Triplet<usize, usize, f64>]| {
        SparseColMat::try_new_from_triplets(rows, nv, t).expect("indices are in range")
    };
    Blocks {
        qq_cols: qq.iter().map(|t| build(nq, t)).collect(),
        mq_cols: mq.iter().map(|t| build(nm, t)).collect(),
        all_lower,
        mm_lower,
    }
}

fn mean_diag(lower: &[(usize, usize, f64)], n: usize) -> f64 {
    let s: f64 = lower.iter().filter(|e| e.0 == e.1).map(|e| e.2).sum();
    if n == 0 {
        1.0
    } else {
        (s / n as f64).max(1e-300)
    }
}

/// LDLᵀ of H_mm + ridge (see the module docs on the fibre).
fn factor_mm(lower: &[(usize, usize, f64)], n: usize) -> Result<SparseLdlt> {
    let ridge = 1e-10 * mean_diag(lower, n);
    let mut entries: Vec<(usize, usize)> = lower.iter().map(|e| (e.0, e.1)).collect();
    let mut values: Vec<f64> = lower.iter().map(|e| e.2).collect();
    for i in 0..n {
        entries.push((i, i));
        values.push(ridge);
    }
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n])?;
    ldlt.set_regularization(0.5 * ridge, ridge);
    ldlt.factorize(&pattern.matrix(&values)?)?;
    Ok(ldlt)
}

/// H^I = ẼᵀH_qqẼ − YᵀH_mm⁻¹Y, Y = H_mq Ẽ (3k × 3k, coordinate-major).
fn intrinsic_hessian(e: MatRef<'_, f64>, b: &Blocks, nv: usize, nf: usize) -> Result<Mat<f64>> {
    let k = e.ncols();
    let par = par_for(9 * (nv + nf) * k * k);
    let mut hi = Mat::<f64>::zeros(3 * k, 3 * k);
    let mut y = Mat::<f64>::zeros(3 * nf, 3 * k);
    for d in 0..3 {
        let mut he = Mat::<f64>::zeros(3 * nv, k);
        faer::sparse::linalg::matmul::sparse_dense_matmul(
            he.as_mut(),
            Accum::Replace,
            b.qq_cols[d].as_ref(),
            e,
            1.0,
            par,
        );
        for c in 0..3 {
            matmul(
                hi.as_mut().submatrix_mut(c * k, d * k, k, k),
                Accum::Replace,
                e.transpose(),
                he.as_ref().subrows(c * nv, nv),
                1.0,
                par,
            );
        }
        faer::sparse::linalg::matmul::sparse_dense_matmul(
            y.as_mut().subcols_mut(d * k, k),
            Accum::Replace,
            b.mq_cols[d].as_ref(),
            e,
            1.0,
            par,
        );
    }
    let mut ldlt = factor_mm(&b.mm_lower, 3 * nf)?;
    let mut x = y.clone();
    ldlt.solve_in_place(x.as_mut());
    matmul(
        hi.as_mut(),
        Accum::Add,
        y.transpose(),
        x.as_ref(),
        -1.0,
        par,
    );
    Ok(symmetrize(hi))
}

type SparseModes = (Vec<f64>, Vec<Vec<f64>>, (f64, f64), usize);

/// Block shift-invert iteration on the constrained, fibre-eliminated Hessian (module docs).
/// Returns eigenvalues, ambient q vectors, (factor ms, eigen ms) and the trivial rank.
fn sparse_modes(
    b: &Blocks,
    c: &ConstraintMatrix,
    trivial: MatRef<'_, f64>,
    nv: usize,
    nf: usize,
    want: usize,
) -> Result<SparseModes> {
    let nq = 3 * nv;
    let nm = 3 * nf;
    let nr = c.num_rows();
    let n = nq + nm + 3 * nr;
    let dq = mean_diag(
        &b.all_lower
            .iter()
            .copied()
            .filter(|e| e.0 < nq)
            .collect::<Vec<_>>(),
        nq,
    );
    let dm = mean_diag(&b.mm_lower, nm);
    let shift = 1e-6 * dq;
    let ridge = 1e-10 * dm;
    let eps = 1e-12 * dq;
    let mut entries: Vec<(usize, usize)> = Vec::with_capacity(b.all_lower.len() + n);
    let mut values: Vec<f64> = Vec::with_capacity(b.all_lower.len() + n);
    for &(r, cc, v) in &b.all_lower {
        entries.push((r, cc));
        values.push(v);
    }
    for i in 0..nq {
        entries.push((i, i));
        values.push(shift);
    }
    for i in nq..nq + nm {
        entries.push((i, i));
        values.push(ridge);
    }
    for i in 0..nr {
        for d in 0..3 {
            let li = nq + nm + d * nr + i;
            for (v, val) in c.row(i) {
                entries.push((li, d * nv + v));
                values.push(val);
            }
            entries.push((li, li));
            values.push(-eps);
        }
    }
    let mut signs = vec![1i8; nq + nm];
    signs.extend(std::iter::repeat_n(-1i8, 3 * nr));
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, signs)?;
    ldlt.set_regularization(1e-3 * eps.min(ridge), eps.min(ridge));
    let t_f = Instant::now();
    ldlt.factorize(&pattern.matrix(&values)?)?;
    let factor_ms = t_f.elapsed().as_secs_f64() * 1e3;
    let t_e = Instant::now();

    // B v: the q block of the KKT solve with right-hand side (v, 0, 0).
    let mut apply = |v: MatRef<'_, f64>| -> Mat<f64> {
        let mut rhs = Mat::<f64>::zeros(n, v.ncols());
        rhs.as_mut().subrows_mut(0, nq).copy_from(v);
        ldlt.solve_in_place(rhs.as_mut());
        rhs.as_ref().subrows(0, nq).to_owned()
    };
    let t = trivial;
    let nt = t.ncols();
    let w = apply(t);
    let mut g = Mat::<f64>::zeros(nt, nt);
    matmul(
        g.as_mut(),
        Accum::Replace,
        t.transpose(),
        w.as_ref(),
        1.0,
        Par::Seq,
    );
    let g = symmetrize(g);
    let ginv = if nt > 0 {
        let lu = g.as_ref().partial_piv_lu();
        use faer::linalg::solvers::DenseSolveCore;
        lu.inverse()
    } else {
        Mat::zeros(0, 0)
    };
    // Deflated operator P(V) = BV − W G⁻¹ Wᵀ V, followed by explicit reorthogonalization
    // against T (P(V) ⟂ T in exact arithmetic). Applied to a whole block at once, so the
    // triangular solves run with many right-hand sides.
    let mut op = |v: MatRef<'_, f64>| -> Mat<f64> {
        let mut x = apply(v);
        if nt > 0 {
            let mut wtv = Mat::<f64>::zeros(nt, v.ncols());
            matmul(
                wtv.as_mut(),
                Accum::Replace,
                w.as_ref().transpose(),
                v,
                1.0,
                Par::Seq,
            );
            let mut coef = Mat::<f64>::zeros(nt, v.ncols());
            matmul(
                coef.as_mut(),
                Accum::Replace,
                ginv.as_ref(),
                wtv.as_ref(),
                1.0,
                Par::Seq,
            );
            matmul(
                x.as_mut(),
                Accum::Add,
                w.as_ref(),
                coef.as_ref(),
                -1.0,
                Par::Seq,
            );
        }
        for j in 0..x.ncols() {
            project_out(x.col_as_slice_mut(j), t);
        }
        x
    };

    let space = nq.saturating_sub(nt);
    let want = want.min(space);
    if want == 0 {
        return Ok((Vec::new(), Vec::new(), (factor_ms, 0.0), nt));
    }
    // Block shift-invert subspace iteration with Rayleigh–Ritz. A block method, not
    // single-vector Lanczos: symmetric meshes have exactly repeated eigenvalues, which a
    // single Krylov sequence only finds through round-off. Convergence per iteration is
    // (λ_i + δ)/(λ_{b+1} + δ) for the wanted i.
    let b = (2 * want + 8).min(space);
    let mut x = {
        let r = null_space::random_block(nq, b, 3);
        let mut r = r;
        for j in 0..b {
            project_out(r.col_as_slice_mut(j), t);
        }
        r.qr().compute_thin_Q()
    };
    let mut result = None;
    for _ in 0..200 {
        let y = op(x.as_ref());
        let mut g = Mat::<f64>::zeros(b, b);
        matmul(
            g.as_mut(),
            Accum::Replace,
            x.as_ref().transpose(),
            y.as_ref(),
            1.0,
            Par::Seq,
        );
        let g = symmetrize(g);
        let eig = g
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| Error::Numerical(format!("eigen-decomposition failed: {e:?}")))?;
        let s = eig.S().column_vector();
        // Descending θ = 1/(λ + δ): the lowest λ first.
        let order: Vec<usize> = (0..b).rev().collect();
        let mut sv = Mat::<f64>::zeros(b, b);
        for (new, &old) in order.iter().enumerate() {
            sv.col_mut(new).copy_from(eig.U().col(old));
        }
        let mut xr = Mat::<f64>::zeros(nq, b);
        let mut yr = Mat::<f64>::zeros(nq, b);
        matmul(
            xr.as_mut(),
            Accum::Replace,
            x.as_ref(),
            sv.as_ref(),
            1.0,
            Par::Seq,
        );
        matmul(
            yr.as_mut(),
            Accum::Replace,
            y.as_ref(),
            sv.as_ref(),
            1.0,
            Par::Seq,
        );
        let theta: Vec<f64> = order.iter().map(|&i| s[i]).collect();
        let converged = (0..want).all(|i| {
            let (xc, yc) = (xr.col_as_slice(i), yr.col_as_slice(i));
            let r: f64 = xc
                .iter()
                .zip(yc)
                .map(|(a, bb)| (bb - theta[i] * a).powi(2))
                .sum::<f64>()
                .sqrt();
            // Ritz values are accurate to the square of this (relative): ~1e-12.
            r <= 1e-6 * theta[i].abs()
        });
        if converged {
            result = Some((theta, xr));
            break;
        }
        let mut next = yr;
        for j in 0..b {
            project_out(next.col_as_slice_mut(j), t);
        }
        x = next.qr().compute_thin_Q();
        result = Some((theta, xr));
    }
    let (theta, xr) = result.ok_or_else(|| Error::Numerical("no eigen iteration ran".into()))?;
    let eigen_ms = t_e.elapsed().as_secs_f64() * 1e3;
    let lambdas: Vec<f64> = theta[..want].iter().map(|th| 1.0 / th - shift).collect();
    let vecs = (0..want).map(|i| xr.col_as_slice(i).to_vec()).collect();
    Ok((lambdas, vecs, (factor_ms, eigen_ms), nt))
}

fn project_out(x: &mut [f64], t: MatRef<'_, f64>) {
    for j in 0..t.ncols() {
        let col = t.col(j);
        let d: f64 = (0..x.len()).map(|i| x[i] * col[i]).sum();
        for i in 0..x.len() {
            x[i] -= d * col[i];
        }
    }
}
