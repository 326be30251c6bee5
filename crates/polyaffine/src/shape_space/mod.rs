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
//! alone); it changes eigenvalues by about that relative amount (the seven zero-energy
//! similarities of one triangle come out below 1e-10 × the largest eigenvalue: test
//! `tiny_and_degenerate_shape_spaces_are_normal_cases`).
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

mod dense;
pub mod energy;
mod hessian;
mod modes;
pub mod null_space;
mod options;
mod sparse;
mod trivial;

pub use energy::{EnergyMix, Fairness};
pub use null_space::{ConstraintMatrix, NullBasis};
pub use options::{
    EigenSolver, Mode, ShapeSpaceOptions, ShapeSpaceReport, ShapeSpaceTimings, TrivialFilter,
};

use dense::range_basis;
use hessian::{factor_mm, split_hessian};
use options::check_options;
use trivial::trivial_fields;

use crate::affine::{CompatibilitySystem, fairness_weights};
use crate::error::{Element, Error, Result};
use crate::mesh::{PolyMesh, Topology, Vec3};
use crate::quality;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};
use std::time::Instant;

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
