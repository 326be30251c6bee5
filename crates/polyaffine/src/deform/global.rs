//! The global step (paper §3.2–3.3, eqs. 4–6, App. A): for fixed targets T_f, minimise
//!
//! ```text
//!   Σ_f w_f ‖A_f − T_f‖²_F + λ Σ_{f,g} w_fg ‖A_f − A_g‖²_F   subject to compatibility,
//! ```
//!
//! with held vertices moved to the right-hand side. The unknowns per coordinate are the free
//! vertex coordinates and the normal images m_f (see `affine`). The KKT system of App. A,
//!
//! ```text
//!   [ H   Cᵀ ] [x]   [b]
//!   [ C  −δI ] [y] = [d]
//! ```
//!
//! is made quasi-definite by a small δ on the multiplier block, so a sparse LDLᵀ with a
//! fixed sign pattern (+ for unknowns, − for multipliers) exists for any fill-reducing
//! ordering, even when C is rank deficient or the constraints are inconsistent. Refinement
//! against δ = 0 (GMRES preconditioned by the regularized factor, `krylov`) then recovers
//! the exact constrained solution when it exists; when the constraints are inconsistent the
//! regularized system gives a least-squares compromise with finite values, and the
//! violation is reported by the caller.
//!
//! The matrix depends only on the mesh, the active faces and which vertices are held, so it
//! is factored once; each iteration only rebuilds the right-hand side and back-substitutes.
//!
//! # Inconsistent constraints
//! When the edit leaves the affine space, no x meets C x = d. The warm-started solve is
//! then one step of the method of multipliers from the previous solution (K_δ sol = rhs −
//! δ y_prev), and the refinement stalls at its first step, which it takes (`krylov`): the
//! multipliers drift along the null directions of Cᵀ, and the positions move, step after
//! step, towards least squares in the nearly dependent rows. So a global step is a
//! compromise that depends on the steps taken before it, not the minimizer of a fixed
//! problem: the energy of the iterates can rise (README, "Local step and stopping"; `bench
//! deform`'s `largest_energy_rise`), and where the iteration stops depends on rounding (the
//! 100k-face net of `bench deform --generated-pq 100000` took 15 iterations at effa30b, 17
//! with the cheaper closest rotations of `local`, 25 in a trial that formed the warm
//! start's residual by a sum; docs/performance.md, "Inconsistent constraints").
//! Once two refinements in a row removed less than 1 % of the residual, no refinement is
//! run while the residual stays within 1 % of where the last one ended (`refine`): the
//! warm start alone is then the step, one back-substitution per solve (docs/performance.md,
//! "Skipping the dead refinement").
//!
//! # Eliminating m_f of non-planar quads
//! A quad has one compatibility row per coordinate, r·q_f + c_f m_f = 0 (`affine`), whose
//! coefficient c_f on m_f measures the rest face's non-planarity (it is 0 for a planar
//! face: four points in general position fix an affine map of space, four coplanar ones do
//! not). Where |c_f| is at least [`GlobalSystem::ELIMINATION_THRESHOLD`] times the row's
//! norm, the row is solved for m_f = −(1/c_f) r·q_f and substituted into every term that
//! contains m_f (the face term of eq. 4 and the Dirichlet pairs of eq. 5, which then couple
//! the neighbours' vertices instead of their normal images). This is an exact
//! reformulation, not a penalty: the eliminated problem has exactly the feasible set and
//! the energy of the original one, and its unknowns are fewer (no m_f, no row, no
//! multiplier). The substitution is local to the face, so it adds no Schur-complement
//! fill. When every row is eliminated (a mesh of non-planar quads and triangles), the
//! global matrix is SPD and has no δ to refine away: one back-substitution, and the
//! residual check that follows it refines (GMRES, as below) only when the residual of the
//! SPD system is above round-off (at most one step on the test grids).
//!
//! What it costs: the stiffness of an eliminated face grows like 1/c_f², and so does the
//! rounding error of assembling and factoring it (ε/c_f² relative: the test in
//! `global/tests.rs` checks the un-eliminated KKT residual at the eliminated solution
//! against that bound). Near-planar faces, below the threshold, keep their m_f and row, and
//! the KKT path stays for them; multipliers of rows next to eliminated faces are then
//! pivoted after their unknowns (`defer_stiff_multipliers`). On dragon_quad.off one global
//! solve at the threshold 3e-3 differs from the KKT one by 1.9e-7 of the largest vertex
//! move (3.2e-8 at 1e-2, 3.2e-10 at 0.1; two KKT solves at δ = 1e-8 and 1e-10 differ by
//! 4e-11): docs/performance.md, "Eliminating m_f".

use super::krylov;
use crate::affine::CompatibilitySystem;
use crate::error::Result;
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::Vec3;
use faer::Mat;
use nalgebra::Matrix3;
use order::defer_stiff_multipliers;
use product::KktProduct;
use rhs::TargetProduct;

pub(crate) const NONE: usize = usize::MAX;

/// How far the refinement of a global solve goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Accuracy {
    /// For intermediate iterates: a relative KKT residual of 1e-10 keeps the energy
    /// monotone to round-off (its error is quadratic in the residual).
    Iterate,
    /// For results: refine to round-off (or until the residual stalls at the least-squares
    /// violation of inconsistent constraints; not at all while the residual sits where two
    /// refinements in a row could not lower it: `GlobalSystem::refine`).
    Exact,
}

/// Everything the global system needs to know about the polygons (faces, then planar-curve
/// pseudo-faces) and their couplings.
pub(crate) struct Problem<'a> {
    pub compat: &'a CompatibilitySystem,
    /// Vertex indices of each polygon, in order.
    pub polygon_vertices: &'a [Vec<usize>],
    /// Active polygons get a map unknown; inactive ones keep the identity map.
    pub active: &'a [bool],
    /// Normalized face weights w_f (0 for inactive).
    pub weights: &'a [f64],
    /// (f, g, w_fg) with g = NONE for a neighbour outside the ROI (its map is the identity).
    pub dirichlet: &'a [(usize, usize, f64)],
    pub lambda: f64,
    /// Regularize the deviation from the targets, Σ w_fg ‖(A_f − T_f) − (A_g − T_g)‖²,
    /// instead of the plain Dirichlet term ‖A_f − A_g‖² of eq. 5. With compatible targets
    /// this makes the targets themselves the exact minimizer (needed by interpolation,
    /// whose endpoints must come back exactly).
    pub deviation_dirichlet: bool,
    /// Extra hard linear conditions Σ_v c_v q_v = value (per coordinate), e.g. pinning a
    /// centroid; their values are passed to `solve`. Held vertices must not appear in them.
    pub vertex_rows: &'a [Vec<(usize, f64)>],
}

/// One factored KKT system, shared by the coordinates in `coords` (they have the same held
/// vertices).
pub(crate) struct GlobalSystem {
    pub coords: Vec<usize>,
    /// Per vertex: unknown index, or NONE if held in these coordinates.
    pub free: Vec<usize>,
    /// Per polygon: unknown index of m_p, or NONE (inactive, or m_p eliminated).
    pub m_index: Vec<usize>,
    /// Polygons whose m_p is eliminated (module docs, "Eliminating m_f"):
    /// m_p = Σ_j g_j q_{v_j}, as (polygon, range into `elim_terms`).
    elim_polygons: Vec<(usize, std::ops::Range<usize>)>,
    /// (vertex, g_j) terms of the eliminated polygons' m_p.
    elim_terms: Vec<(usize, f64)>,
    nx: usize,
    ny: usize,
    /// K₀, the unregularized KKT matrix (the factored one without its −δ multiplier
    /// block), for the refinement's products.
    product: KktProduct,
    ldlt: SparseLdlt,
    /// b[row] += coef · T_p[:, c], grouped by row (`rhs`).
    target_product: TargetProduct,
    /// b[row] += coef · held[v][c]
    held_terms: Vec<(usize, usize, f64)>,
    /// b[row] += coef[c] (the identity map of inactive neighbours)
    const_terms: Vec<(usize, Vec3)>,
    first_vertex_row: usize,
    num_vertex_rows: usize,
    /// Symmetric diagonal scaling of the KKT system (unknowns, then constraint rows).
    scale: Vec<f64>,
    rhs: Mat<f64>,
    sol: Mat<f64>,
    pub factorize_ms: f64,
    /// Cumulative time and counts of the solve's parts (for the per-step profile).
    pub profile: SolveProfile,
    /// Whether `solve` starts from the previous (scaled) solution `prev`.
    warm_start: bool,
    has_warm: bool,
    prev: Mat<f64>,
    /// The right-hand side of the solve that returned `prev`, and that solve's last
    /// residual `rhs_prev − K₀ prev` when it was computed (`prev_resid_known`): the next
    /// warm start then needs no product (see `solve`).
    prev_rhs: Mat<f64>,
    prev_resid: Mat<f64>,
    prev_resid_known: bool,
    /// Scratch: the residual of the current solution during refinement.
    resid: Mat<f64>,
    /// Consecutive refinements that removed less than 1 % of the residual (ending above
    /// 1e-10), and the relative residual the last one ended at (`refine`).
    dead_refinements: usize,
    dead_floor: Option<f64>,
}

/// Cumulative cost of the global solves of one system: right-hand-side assembly, the first
/// back-substitution (with the warm-start residual), and the iterative refinement.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SolveProfile {
    pub rhs_ms: f64,
    pub solve_ms: f64,
    pub refine_ms: f64,
    pub solves: usize,
    pub refine_steps: usize,
    /// Refinements not run because the residual sat at the level where two refinements
    /// in a row removed less than 1 % of it (`refine`).
    pub skipped_refinements: usize,
}

#[derive(Clone, Copy)]
enum Slot {
    Free(usize),
    Held(usize),
}

impl GlobalSystem {
    /// The multiplier regularization δ (relative to the unit diagonal of the equilibrated H)
    /// of [`GlobalSystem::new`].
    pub const DEFAULT_DELTA: f64 = 1e-8;

    /// Smallest |c_f| / ‖row‖ at which a quad's m_f is eliminated (module docs,
    /// "Eliminating m_f"); `f64::INFINITY` keeps every row.
    pub const ELIMINATION_THRESHOLD: f64 = 3e-3;

    /// The plain KKT system (no elimination) at the default δ. The interpolator's: its
    /// frames take one refinement step (`Accuracy::Iterate`), and with elimination their
    /// constraint error on dragon_quad.off rose from 5.7e-12 to 1.5e-9 (`bench interpolate`,
    /// docs/performance.md), so it keeps every row.
    pub fn new(problem: &Problem, coords: Vec<usize>, held: &[bool]) -> Result<Self> {
        Self::with_options(problem, coords, held, Self::DEFAULT_DELTA, f64::INFINITY)
    }

    /// The system with the multiplier regularization δ and the elimination threshold
    /// (module docs; the Deformer's default is [`Self::ELIMINATION_THRESHOLD`]).
    /// Refinement contracts the error along a constraint direction of (scaled) singular
    /// value σ by δ / (δ + σ²) per step, so a smaller δ needs fewer refinement steps on
    /// nearly dependent rows (near-planar faces), at the price of a less accurate first
    /// back-substitution.
    pub fn with_options(
        problem: &Problem,
        coords: Vec<usize>,
        held: &[bool],
        delta: f64,
        elimination_threshold: f64,
    ) -> Result<Self> {
        let nv = held.len();
        let np = problem.polygon_vertices.len();
        let mut free = vec![NONE; nv];
        let mut nx = 0;
        // Only vertices that some active polygon touches are unknowns.
        let mut touched = vec![false; nv];
        for p in 0..np {
            if problem.active[p] {
                for &v in &problem.polygon_vertices[p] {
                    touched[v] = true;
                }
            }
        }
        for v in 0..nv {
            if touched[v] && !held[v] {
                free[v] = nx;
                nx += 1;
            }
        }
        // Eliminated polygons: a single row (quads) whose m-coefficient c is large enough.
        // m_p = Σ_j g_j q_{v_j} with g_j = −r_j / c; the map operator becomes
        // op_j + g_j op_m over the vertices alone.
        let mut eliminated: Vec<Option<Vec<f64>>> = vec![None; np];
        for p in 0..np {
            if !problem.active[p] || problem.compat.num_rows(p) != 1 {
                continue;
            }
            let row = problem.compat.row(p, 0);
            let (c, r) = row.split_last().expect("a row has the m coefficient");
            let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
            if c.abs() >= elimination_threshold * norm {
                eliminated[p] = Some(r.iter().map(|rj| -rj / c).collect());
            }
        }
        let mut m_index = vec![NONE; np];
        for p in 0..np {
            if problem.active[p] && eliminated[p].is_none() {
                m_index[p] = nx;
                nx += 1;
            }
        }
        let mut elim_polygons = Vec::new();
        let mut elim_terms = Vec::new();
        for (p, g) in eliminated.iter().enumerate() {
            if let Some(g) = g {
                let start = elim_terms.len();
                elim_terms.extend(
                    problem.polygon_vertices[p]
                        .iter()
                        .copied()
                        .zip(g.iter().copied()),
                );
                elim_polygons.push((p, start..elim_terms.len()));
            }
        }
        // The map operator of polygon p over its slots (vertices, then m_p unless
        // eliminated).
        let operator = |p: usize| -> Vec<Vec3> {
            let op = problem.compat.operator(p);
            match &eliminated[p] {
                None => op.to_vec(),
                Some(g) => {
                    let (om, ov) = op.split_last().expect("an operator has the m column");
                    ov.iter().zip(g).map(|(o, &gj)| o + om * gj).collect()
                }
            }
        };
        let slots = |p: usize| -> Vec<Slot> {
            let mut s: Vec<Slot> = problem.polygon_vertices[p]
                .iter()
                .map(|&v| {
                    if free[v] != NONE {
                        Slot::Free(free[v])
                    } else {
                        Slot::Held(v)
                    }
                })
                .collect();
            if eliminated[p].is_none() {
                s.push(Slot::Free(m_index[p]));
            }
            s
        };

        let mut entries: Vec<(usize, usize)> = Vec::new();
        let mut values: Vec<f64> = Vec::new();
        let mut t_terms = Vec::new();
        let mut held_terms = Vec::new();
        let mut const_terms = Vec::new();

        // Adds w ‖Σ_a ops[a] u_a − target‖² for the merged slot list.
        let add_quadratic =
            |sl: &[Slot],
             ops: &[Vec3],
             w: f64,
             entries: &mut Vec<(usize, usize)>,
             values: &mut Vec<f64>,
             held_terms: &mut Vec<(usize, usize, f64)>| {
                for (a, sa) in sl.iter().enumerate() {
                    let Slot::Free(ia) = *sa else { continue };
                    for (b, sb) in sl.iter().enumerate() {
                        let v = w * ops[a].dot(&ops[b]);
                        match *sb {
                            Slot::Free(ib) if ib <= ia => {
                                entries.push((ia, ib));
                                values.push(v);
                            }
                            Slot::Free(_) => {}
                            Slot::Held(vb) => held_terms.push((ia, vb, -v)),
                        }
                    }
                }
            };

        for p in 0..np {
            if !problem.active[p] || problem.weights[p] == 0.0 {
                continue;
            }
            let sl = slots(p);
            let ops = operator(p);
            let w = problem.weights[p];
            add_quadratic(&sl, &ops, w, &mut entries, &mut values, &mut held_terms);
            for (a, sa) in sl.iter().enumerate() {
                if let Slot::Free(ia) = *sa {
                    t_terms.push((ia, p, ops[a] * w));
                }
            }
        }
        for &(f, g, w) in problem.dirichlet {
            let w = w * problem.lambda;
            if w == 0.0 {
                continue;
            }
            // Merge the two polygons' slots (shared vertices appear once) with signs.
            let mut sl = slots(f);
            let mut ops: Vec<Vec3> = operator(f);
            if g != NONE && problem.active[g] {
                for (s, o) in slots(g).into_iter().zip(operator(g)) {
                    let same = sl.iter().position(|t| match (t, &s) {
                        (Slot::Free(a), Slot::Free(b)) => a == b,
                        (Slot::Held(a), Slot::Held(b)) => a == b,
                        _ => false,
                    });
                    match same {
                        Some(k) => ops[k] -= o,
                        None => {
                            sl.push(s);
                            ops.push(-o);
                        }
                    }
                }
                add_quadratic(&sl, &ops, w, &mut entries, &mut values, &mut held_terms);
                if problem.deviation_dirichlet {
                    // b += w Jᵀ (T_f − T_g)
                    for (a, sa) in sl.iter().enumerate() {
                        if let Slot::Free(ia) = *sa {
                            t_terms.push((ia, f, ops[a] * w));
                            t_terms.push((ia, g, -ops[a] * w));
                        }
                    }
                }
            } else {
                // Neighbour outside the ROI keeps A_g = T_g = I: w ‖A_f − I‖², or
                // w ‖A_f − T_f‖² for the deviation form.
                add_quadratic(&sl, &ops, w, &mut entries, &mut values, &mut held_terms);
                for (a, sa) in sl.iter().enumerate() {
                    if let Slot::Free(ia) = *sa {
                        if problem.deviation_dirichlet {
                            t_terms.push((ia, f, ops[a] * w));
                        } else {
                            const_terms.push((ia, ops[a] * w));
                        }
                    }
                }
            }
        }

        // Symmetric diagonal (Jacobi) scaling of the KKT matrix, diag(D_x, D_y): unknowns by
        // 1/√H_ii, constraint rows to unit norm after that. The Dirichlet part of H is
        // orders of magnitude stiffer than the face part, and m_f differ in scale from q;
        // without equilibration the refinement below contracts slowly on the weak modes.
        let mut diag = vec![0.0; nx];
        for (&(i, j), &v) in entries.iter().zip(&values) {
            if i == j {
                diag[i] += v;
            }
        }
        let mut scale: Vec<f64> = diag
            .iter()
            .map(|&d| {
                if d > 0.0 && d.is_finite() {
                    1.0 / d.sqrt()
                } else {
                    1.0
                }
            })
            .collect();

        // Compatibility rows. A row whose unknown part vanishes (every vertex held and the
        // face planar) carries no information about the unknowns: drop it; its residual is
        // still reported by the caller.
        let mut ny = 0;
        for p in 0..np {
            // An eliminated row holds by construction of m_p.
            if !problem.active[p] || eliminated[p].is_some() {
                continue;
            }
            let sl = slots(p);
            for r in 0..problem.compat.num_rows(p) {
                let row = problem.compat.row(p, r);
                let full: f64 = row.iter().map(|c| c * c).sum::<f64>().sqrt();
                let free_part: f64 = sl
                    .iter()
                    .zip(row)
                    .filter(|(s, _)| matches!(s, Slot::Free(_)))
                    .map(|(_, c)| c * c)
                    .sum::<f64>()
                    .sqrt();
                if free_part <= 1e-9 * full {
                    continue;
                }
                let k = nx + ny;
                ny += 1;
                let mut norm = 0.0;
                for (s, &c) in sl.iter().zip(row) {
                    match *s {
                        Slot::Free(i) => {
                            entries.push((k, i));
                            values.push(c);
                            norm += (c * scale[i]).powi(2);
                        }
                        Slot::Held(v) => held_terms.push((k, v, -c)),
                    }
                }
                scale.push(1.0 / norm.sqrt());
                entries.push((k, k));
                values.push(0.0);
            }
        }
        let first_vertex_row = nx + ny;
        for (k, row) in problem.vertex_rows.iter().enumerate() {
            let r = nx + ny;
            ny += 1;
            let mut norm = 0.0;
            for &(v, c) in row {
                if free[v] == NONE {
                    return Err(crate::error::Error::invalid_setup(format!(
                        "linear condition {k} involves vertex {v}, which is held"
                    )));
                }
                entries.push((r, free[v]));
                values.push(c);
                norm += (c * scale[free[v]]).powi(2);
            }
            if !(norm > 0.0) {
                return Err(crate::error::Error::invalid_setup(format!(
                    "linear condition {k} has no non-zero coefficient"
                )));
            }
            scale.push(1.0 / norm.sqrt());
            entries.push((r, r));
            values.push(0.0);
        }
        // Every unknown gets a diagonal entry so the pattern is complete.
        for i in 0..nx {
            entries.push((i, i));
            values.push(0.0);
        }
        let n = nx + ny;
        for (&(i, j), v) in entries.iter().zip(values.iter_mut()) {
            *v *= scale[i] * scale[j];
            if i == j && i >= nx {
                *v = -delta;
            }
        }
        let pattern = SymmetricPattern::new(n, &entries)?;
        let kkt = pattern.matrix(&values)?;
        let mut signs = vec![1i8; n];
        signs[nx..].fill(-1);
        let t0 = std::time::Instant::now();
        // With eliminated faces, multipliers whose row touches one of their (now stiff)
        // vertices are pivoted after that row's unknowns: see `defer_stiff_multipliers`.
        let mut stiff_unknowns = vec![false; nx];
        for (p, _) in &elim_polygons {
            for &v in &problem.polygon_vertices[*p] {
                if free[v] != NONE {
                    stiff_unknowns[free[v]] = true;
                }
            }
        }
        // The policy's candidate orders (AMD's by default; METIS's too with
        // `FillOrderingPolicy::Smaller`, the smaller factor kept), each adjusted.
        let mut candidates = crate::linalg::candidate_orders(&pattern)?;
        if ny > 0 && !elim_polygons.is_empty() {
            for (_, order) in &mut candidates {
                *order = defer_stiff_multipliers(order, &entries, nx, &stiff_unknowns);
            }
        }
        let mut ldlt = SparseLdlt::analyze_candidates(&pattern, signs, candidates)?;
        ldlt.set_regularization(1e-13, 1e-8);
        ldlt.factorize(&kkt)?;
        let factorize_ms = t0.elapsed().as_secs_f64() * 1e3;
        let k = coords.len();
        Ok(GlobalSystem {
            coords,
            free,
            m_index,
            elim_polygons,
            elim_terms,
            nx,
            ny,
            product: KktProduct::new(&kkt, nx, delta),
            ldlt,
            target_product: TargetProduct::new(n, &t_terms),
            held_terms,
            const_terms,
            first_vertex_row,
            num_vertex_rows: problem.vertex_rows.len(),
            scale,
            rhs: Mat::zeros(n, k),
            sol: Mat::zeros(n, k),
            factorize_ms,
            profile: SolveProfile::default(),
            warm_start: false,
            has_warm: false,
            prev: Mat::zeros(n, k),
            prev_rhs: Mat::zeros(n, k),
            prev_resid: Mat::zeros(n, k),
            prev_resid_known: false,
            resid: Mat::zeros(n, k),
            dead_refinements: 0,
            dead_floor: None,
        })
    }

    /// Makes `solve` start from its previous solution (for a sequence of related solves,
    /// such as local-global iterates; any start reaches the same `Accuracy::Exact` answer).
    pub fn set_warm_start(&mut self, on: bool) {
        self.warm_start = on;
        self.has_warm = false;
        self.dead_refinements = 0;
        self.dead_floor = None;
    }

    /// Forgets the previous solution, so the next solve starts cold (as a fresh system).
    pub fn forget_previous(&mut self) {
        self.has_warm = false;
        self.dead_refinements = 0;
        self.dead_floor = None;
    }

    /// Stored entries of the LDLᵀ factor (its fill).
    #[cfg(test)]
    pub fn factor_nnz(&self) -> usize {
        self.ldlt.factor_nnz()
    }

    /// Numeric factorizations of this system so far (1: it is factored in `with_options`).
    pub fn numeric_factorizations(&self) -> usize {
        self.ldlt.numeric_factorizations()
    }

    /// Polygons whose m_p was eliminated (module docs).
    pub fn num_eliminated(&self) -> usize {
        self.elim_polygons.len()
    }

    pub fn num_unknowns(&self) -> usize {
        self.nx
    }
    pub fn num_constraints(&self) -> usize {
        self.ny
    }

    /// Right-hand-side part that depends only on the held positions and the values of the
    /// extra vertex rows (once per solve).
    pub fn held_rhs(&self, held_positions: &[Vec3], row_values: &[Vec3]) -> Mat<f64> {
        assert_eq!(row_values.len(), self.num_vertex_rows);
        let n = self.nx + self.ny;
        let mut b = Mat::<f64>::zeros(n, self.coords.len());
        for &(row, v, c) in &self.held_terms {
            for (k, &coord) in self.coords.iter().enumerate() {
                b[(row, k)] += c * held_positions[v][coord];
            }
        }
        for &(row, coef) in &self.const_terms {
            for (k, &coord) in self.coords.iter().enumerate() {
                b[(row, k)] += coef[coord];
            }
        }
        for (i, val) in row_values.iter().enumerate() {
            for (k, &coord) in self.coords.iter().enumerate() {
                b[(self.first_vertex_row + i, k)] += val[coord];
            }
        }
        b
    }

    /// Solves the global step for targets `t` (one per polygon; unused for inactive ones).
    /// `base` is `held_rhs(...)`. Writes the free vertex coordinates into `q` and the normal
    /// images into `m`; `q` must hold the held positions in this system's coordinates (the
    /// eliminated normal images are computed from all of a face's vertices). Returns the
    /// relative KKT residual after refinement (0 without constraint rows and eliminated
    /// faces: that solve is direct and its residual is not computed).
    pub fn solve(
        &mut self,
        t: &[Matrix3<f64>],
        base: &Mat<f64>,
        q: &mut [Vec3],
        m: &mut [Vec3],
        accuracy: Accuracy,
    ) -> f64 {
        let k = self.coords.len();
        let t_rhs = std::time::Instant::now();
        self.target_product
            .apply(t, &self.coords, base, &self.scale, &mut self.rhs);
        let t_solve = std::time::Instant::now();
        self.profile.rhs_ms += (t_solve - t_rhs).as_secs_f64() * 1e3;
        if self.ny == 0 && self.elim_polygons.is_empty() {
            // No constraint rows and no eliminated face (a triangle mesh): the matrix is SPD
            // and δ plays no part, so one back-substitution of its LDLᵀ (a Cholesky factor
            // up to the diagonal scaling) is the exact solution: no warm start, no
            // refinement. With eliminated faces the SPD system takes the general path
            // below (warm start, residual check): their 1/c_f² stiffness makes its factor
            // less accurate, and the check refines when the residual is above round-off.
            self.sol.copy_from(&self.rhs);
            self.ldlt.solve_in_place_parallel(self.sol.as_mut());
            self.profile.solve_ms += t_solve.elapsed().as_secs_f64() * 1e3;
            self.profile.solves += 1;
            for j in 0..k {
                for (i, d) in self.scale[..self.nx].iter().enumerate() {
                    self.sol[(i, j)] *= d;
                }
            }
            self.scatter(q, m);
            return 0.0;
        }
        if self.warm_start && self.has_warm {
            // Start from the previous solution: sol = prev + K_δ⁻¹ (rhs − K₀ prev). Between
            // local-global iterates the right-hand side changes less and less, so the
            // refinement below needs fewer steps as the iteration converges.
            self.sol.copy_from(&self.prev);
            let mut resid = std::mem::replace(&mut self.resid, Mat::new());
            if self.prev_resid_known {
                // rhs − K₀ prev = (rhs − rhs_prev) + (rhs_prev − K₀ prev), and the last
                // term is the residual the previous solve ended with: no product. The
                // two differ by the rounding of the sums (ε ‖rhs‖), far below the
                // refinement's 1e-14 target.
                for c in 0..k {
                    let r = krylov::col_mut(&mut resid, c);
                    let (b, b0) = (krylov::col(&self.rhs, c), krylov::col(&self.prev_rhs, c));
                    let r0 = krylov::col(&self.prev_resid, c);
                    for (i, ri) in r.iter_mut().enumerate() {
                        *ri = (b[i] - b0[i]) + r0[i];
                    }
                }
            } else {
                self.residual(&mut resid);
            }
            self.ldlt.solve_in_place_parallel(resid.as_mut());
            self.sol += &resid;
            self.resid = resid;
        } else {
            self.sol.copy_from(&self.rhs);
            self.ldlt.solve_in_place_parallel(self.sol.as_mut());
        }
        // Iterative refinement against the unregularized (δ = 0) KKT system. It converges
        // to the exact constrained solution when the constraints are consistent; when they
        // are not, the residual stalls at the least-squares violation and we stop.
        let t_refine = std::time::Instant::now();
        self.profile.solve_ms += (t_refine - t_solve).as_secs_f64() * 1e3;
        self.profile.solves += 1;
        let (rel, resid_known) = self.refine(accuracy);
        self.profile.refine_ms += t_refine.elapsed().as_secs_f64() * 1e3;
        if self.warm_start {
            self.prev.copy_from(&self.sol);
            self.has_warm = true;
            self.prev_rhs.copy_from(&self.rhs);
            // `resid` is scratch: swap, not copy.
            std::mem::swap(&mut self.prev_resid, &mut self.resid);
            self.prev_resid_known = resid_known;
        }
        for j in 0..k {
            for (i, d) in self.scale[..self.nx].iter().enumerate() {
                self.sol[(i, j)] *= d;
            }
        }
        self.scatter(q, m);
        rel
    }

    /// Refines `sol` until the relative KKT residual is below the target, stalls (the
    /// constraints are inconsistent) or the step limit is reached; returns the residual,
    /// and whether `self.resid` then holds the residual of the returned `sol`.
    fn refine(&mut self, accuracy: Accuracy) -> (f64, bool) {
        let rhs_norm = krylov::norm(&self.rhs).max(f64::MIN_POSITIVE);
        let mut resid = std::mem::replace(&mut self.resid, Mat::new());
        self.residual(&mut resid);
        let rel = krylov::norm(&resid) / rhs_norm;
        let out = match accuracy {
            Accuracy::Iterate => {
                // One plain refinement step, and no product to report its residual.
                if rel >= 1e-10 {
                    self.ldlt.solve_in_place_parallel(resid.as_mut());
                    self.profile.refine_steps += 1;
                    self.sol += &resid;
                    (rel, false)
                } else {
                    (rel, rel < 1e-12)
                }
            }
            Accuracy::Exact => {
                // A refinement that removed less than 1 % of the residual twice in a row,
                // with the residual still at the level where it stopped, is not repeated:
                // the residual sits at the least-squares violation of inconsistent
                // constraints, which no refinement lowers (the 100k-face PQ net of `bench
                // deform`: 9.629e-5 before and after in every solve), and each skipped
                // refinement is a back-substitution and two products saved. A residual that
                // left that level (by 1 %) is refined again. (A single weak cycle is not
                // enough: hex_mesh.obj's refinement went from 6.5e-7 to 6.3e-7 in one solve
                // and to 5e-12 in the next.) docs/performance.md, "Skipping the dead
                // refinement".
                if let Some(floor) = self.dead_floor
                    && self.dead_refinements >= 2
                    && (rel - floor).abs() <= 0.01 * floor
                {
                    self.profile.skipped_refinements += 1;
                    self.resid = resid;
                    // `resid` is this solution's residual, for the next warm start.
                    return (rel, true);
                }
                let before = rel;
                let rel = self.refine_krylov(&mut resid, rel, rhs_norm);
                if rel > 1e-10 && rel > 0.99 * before {
                    self.dead_refinements += 1;
                    self.dead_floor = Some(rel);
                } else {
                    self.dead_refinements = 0;
                    self.dead_floor = None;
                }
                // Only a residual at round-off is handed to the next warm start. Where it
                // stalled at the least-squares violation of inconsistent constraints, the
                // iterates are sensitive to rounding (the 100k-face PQ net of `bench
                // deform` took 25 iterations instead of 15 with the residual formed
                // that way), so the next solve computes its product as before.
                (rel, rel < 1e-12)
            }
        };
        self.resid = resid;
        out
    }

    /// Refinement to the result's accuracy by restarted GMRES cycles preconditioned by the
    /// regularized factor (`krylov`): fewer back-substitutions than plain refinement
    /// (docs/performance.md, `bench deform`'s `refine_steps_per_iteration`).
    fn refine_krylov(&mut self, resid: &mut Mat<f64>, mut rel: f64, rhs_norm: f64) -> f64 {
        // 1e-14 is the round-off floor of the residual (2.7e-15 to 8e-15 relative on the
        // meshes of `bench deform`): a lower target was never met (docs/performance.md).
        const TARGET: f64 = 1e-14;
        const MAX_STEPS: usize = 30;
        // Directions kept per cycle (memory: two n × k blocks per direction).
        const CYCLE: usize = 10;
        let mut left = MAX_STEPS;
        while rel >= TARGET && left > 0 {
            let product = &mut self.product;
            let ldlt = &mut self.ldlt;
            let cycle = krylov::cycle(
                resid,
                rhs_norm,
                TARGET,
                left.min(CYCLE),
                &mut |z| ldlt.solve_in_place_parallel(z),
                &mut |z, out| product.apply(z, out),
            );
            self.sol += &cycle.correction;
            left -= cycle.steps;
            self.profile.refine_steps += cycle.steps;
            self.residual(resid);
            let new = krylov::norm(resid) / rhs_norm;
            // Stop when a cycle stalled (inconsistent constraints: the residual reached
            // their least-squares violation), made no progress, or ended with a true
            // residual far above its own estimate: the round-off floor of the residual
            // product, which a restart would not get below.
            let done =
                cycle.stalled || cycle.steps == 0 || new > 0.5 * rel || new > 10.0 * cycle.estimate;
            rel = new;
            if done {
                break;
            }
        }
        rel
    }

    fn scatter(&self, q: &mut [Vec3], m: &mut [Vec3]) {
        for (v, &i) in self.free.iter().enumerate() {
            if i != NONE {
                for (kk, &coord) in self.coords.iter().enumerate() {
                    q[v][coord] = self.sol[(i, kk)];
                }
            }
        }
        for (p, &i) in self.m_index.iter().enumerate() {
            if i != NONE {
                for (kk, &coord) in self.coords.iter().enumerate() {
                    m[p][coord] = self.sol[(i, kk)];
                }
            }
        }
        // Eliminated normal images from the face's vertices (free ones just written, held
        // ones as the caller passed them).
        for (p, range) in &self.elim_polygons {
            for &coord in &self.coords {
                let terms = &self.elim_terms[range.clone()];
                m[*p][coord] = terms.iter().map(|&(v, g)| g * q[v][coord]).sum();
            }
        }
    }

    /// resid = rhs − K₀ sol (scaled system), with K₀ the unregularized KKT matrix.
    fn residual(&mut self, resid: &mut Mat<f64>) {
        resid.copy_from(&self.rhs);
        self.product.subtract(&self.sol, resid);
    }
}

mod order;
mod product;
mod rhs;
#[cfg(test)]
mod tests;
