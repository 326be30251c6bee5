//! Sparse symmetric factorization, shared by every setup object (Deformer, Planarizer,
//! Interpolator, ShapeSpace).
//!
//! The pattern is analysed once (a fill-reducing ordering, + supernodal/simplicial
//! symbolic structure): AMD's order by default; under the process's
//! [`FillOrderingPolicy`] METIS's nested dissection instead (`Metis`), or both analysed and
//! the one whose factor stores fewer entries kept (`Smaller`), METIS only for patterns of at
//! least [`ordering::METIS_MIN_UNKNOWNS`] unknowns (`ordering`; a caller may adjust the
//! candidates, as the deformation's KKT system does);
//! the factor is of the matrix permuted into that order once, at the analysis, so
//! `factorize` only scatters new values into place (faer would otherwise permute the whole
//! matrix at every factorization). `factorize` can be called again for new values with the
//! same pattern, and `solve`
//! is a pair of triangular solves plus a diagonal scale for any number of right-hand sides
//! at once (x, y and z as three columns), by our own kernels with the right-hand sides
//! interleaved by row (AVX2/FMA where the processor has it, `simd`): `simplicial_solve`
//! for a simplicial factor, `supernode_kernels` for a supernodal one. Factorization and
//! `solve_in_place` are sequential (`Par::Seq`); `solve_in_place_parallel` splits a large
//! supernodal factor's elimination tree between two threads (`tree_solve`;
//! docs/performance.md measures it).

pub mod ordering;
pub(crate) mod simd;
mod simplicial_solve;
mod supernode_kernels;
mod tree_solve;

use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::{LdltParams, LdltRegularization};
use faer::prelude::ReborrowMut;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{Argsort, Pair, SparseColMat, SparseColMatRef, SymbolicSparseColMat};
use faer::{MatMut, Par, Side, Spec};
use simd::{Kernel, Row};
use simplicial_solve::{Factor, SimplicialSolve};
use std::cell::Cell;
use tree_solve::{SequentialSolve, TreeSolve};

pub use ordering::{
    FillOrdering, FillOrderingPolicy, amd_order, fill_ordering_policy, metis_order,
    set_fill_ordering_policy,
};

/// How many symbolic analyses and numeric factorizations the sparse LDLᵀ wrapper has done
/// on the calling thread since it started (see [`factorization_counts`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FactorizationCounts {
    /// Symbolic analyses (ordering and symbolic structure of a pattern).
    pub symbolic_analyses: usize,
    /// Numeric factorizations (new values on an analysed pattern).
    pub numeric_factorizations: usize,
}

thread_local! {
    static COUNTS: Cell<FactorizationCounts> = const {
        Cell::new(FactorizationCounts {
            symbolic_analyses: 0,
            numeric_factorizations: 0,
        })
    };
}

/// The sparse symbolic analyses and numeric factorizations done on the calling thread so
/// far, by every solver (all their sparse factorizations go through one LDLᵀ wrapper; small
/// dense ones, per face or per Gram matrix, are not counted). The wrapper works on the
/// thread that calls it (`Par::Seq`, no worker threads), so the difference of two readings
/// around a call counts that call's own work, whatever other threads do. It checks "the
/// pattern is analysed once": a later solve adds numeric factorizations only
/// (tests/factor_once.rs).
pub fn factorization_counts() -> FactorizationCounts {
    COUNTS.with(Cell::get)
}

fn count(f: impl FnOnce(&mut FactorizationCounts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}

/// A symmetric sparsity pattern assembled from (row, col) entries of the lower triangle
/// (duplicates allowed, summed). Keeping the argsort lets callers rebuild the numeric matrix
/// for new values without re-sorting.
#[derive(Debug, Clone)]
pub struct SymmetricPattern {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    num_entries: usize,
}

impl SymmetricPattern {
    /// `entries` are (row, col) pairs; each is stored in the lower triangle (row >= col).
    pub fn new(n: usize, entries: &[(usize, usize)]) -> Result<Self> {
        let pairs: Vec<Pair<usize, usize>> = entries
            .iter()
            .map(|&(r, c)| Pair {
                row: r.max(c),
                col: r.min(c),
            })
            .collect();
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| Error::Numerical(format!("cannot build sparse pattern: {e:?}")))?;
        Ok(SymmetricPattern {
            n,
            symbolic,
            argsort,
            num_entries: entries.len(),
        })
    }
    pub fn dim(&self) -> usize {
        self.n
    }
    /// The matrix with `values[k]` added at `entries[k]` (same order as in `new`).
    pub fn matrix(&self, values: &[f64]) -> Result<SparseColMat<usize, f64>> {
        assert_eq!(
            values.len(),
            self.num_entries,
            "values must match the pattern"
        );
        SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, values)
            .map_err(|e| Error::Numerical(format!("cannot assemble sparse matrix: {e:?}")))
    }
}

/// LDLᵀ factorization of a symmetric matrix stored as its lower triangle.
///
/// `signs` (one per unknown, +1 or −1) enable faer's dynamic regularization: a pivot whose
/// sign is wrong or whose magnitude is below `epsilon` is replaced by ±`delta`. With all
/// +1 this factors positive semi-definite matrices robustly; with −1 on multiplier rows it
/// factors quasi-definite KKT systems.
pub struct SparseLdlt {
    /// Symbolic factor of the matrix already permuted into elimination order (identity
    /// ordering): faer then factors the permuted values as they are, instead of permuting
    /// the matrix again at every numeric factorization (7 % of `planarize
    /// --least-movement` on hex_mesh.obj, which factors ~100 times).
    symbolic: SymbolicCholesky<usize>,
    /// The permuted matrix's structure: lower triangle for the supernodal factor, upper
    /// for the simplicial one (the side each one reads, so neither transposes).
    permuted: SymbolicSparseColMat<usize>,
    side: Side,
    /// `scatter[k]`: where the k-th stored value of the analysed pattern goes in
    /// `permuted`'s values.
    scatter: Vec<usize>,
    /// Column pointers of the analysed pattern, to check that a matrix has its structure.
    pattern_col_ptr: Vec<usize>,
    permuted_values: Vec<f64>,
    /// The elimination order: `order[k]` is the unknown eliminated k-th (position k of
    /// the permuted system).
    order: Vec<usize>,
    /// Where `order` came from, and every candidate order's factor size.
    ordering: FillOrdering,
    candidate_nnz: Vec<(FillOrdering, usize)>,
    /// The solve of a simplicial factor (`simplicial_solve`: its own rows and 1/D).
    simplicial: SimplicialSolve,
    values: Vec<f64>,
    /// Regularization signs in elimination order.
    signs: Vec<i8>,
    epsilon: f64,
    delta: f64,
    /// Scratch of the numeric factorization (its size depends only on the symbolic
    /// structure, so it is allocated once, with the analysis).
    factor_stack: MemBuffer,
    numeric_factorizations: usize,
    /// `solve_in_place_parallel`'s tree partition (built on its first call; None inside
    /// when the factor is simplicial, small or its tree does not split).
    tree: Option<Option<TreeSolve>>,
    /// The one-thread supernodal solve's node list and scratch (built on first use).
    sequential: Option<SequentialSolve>,
    /// The right-hand sides of a supernodal solve, rows side by side (`simd::Row`).
    rows_buf: Vec<Row>,
    /// Which compiled kernels the supernodal solves run (the CPU's best; tests pin one).
    kernel: Kernel,
}

impl SparseLdlt {
    /// Symbolic analysis of `pattern` (done once per pattern), with faer's choice between
    /// the simplicial and the supernodal factorization, on the better of
    /// [`candidate_orders`].
    pub fn analyze(pattern: &SymmetricPattern, signs: Vec<i8>) -> Result<Self> {
        let candidates = candidate_orders(pattern)?;
        Self::analyze_with(pattern, signs, SupernodalThreshold::AUTO, candidates)
    }

    /// [`Self::analyze`] with a given elimination order (`order[k]` is the unknown
    /// eliminated k-th).
    #[cfg(test)]
    pub fn analyze_ordered(
        pattern: &SymmetricPattern,
        signs: Vec<i8>,
        order: &[usize],
    ) -> Result<Self> {
        let candidates = vec![(FillOrdering::Given, order.to_vec())];
        Self::analyze_with(pattern, signs, SupernodalThreshold::AUTO, candidates)
    }

    /// [`Self::analyze`] on the candidate order (e.g. [`candidate_orders`] adjusted by the
    /// caller) whose factor stores the fewest entries; the first of equal ones. At least
    /// one candidate.
    pub fn analyze_candidates(
        pattern: &SymmetricPattern,
        signs: Vec<i8>,
        candidates: Vec<(FillOrdering, Vec<usize>)>,
    ) -> Result<Self> {
        Self::analyze_with(pattern, signs, SupernodalThreshold::AUTO, candidates)
    }

    /// [`Self::analyze`] preferring the supernodal (dense-block) factorization, for
    /// patterns made of dense per-face blocks (the planarizer's): faer's default threshold
    /// keeps them simplicial, which factors hex_mesh.obj's system about 1.6× slower
    /// (docs/planarize.md, "Against mpfp").
    pub fn analyze_blocked(pattern: &SymmetricPattern, signs: Vec<i8>) -> Result<Self> {
        let candidates = candidate_orders(pattern)?;
        Self::analyze_with(pattern, signs, SupernodalThreshold(0.25), candidates)
    }

    fn analyze_with(
        pattern: &SymmetricPattern,
        signs: Vec<i8>,
        supernodal: SupernodalThreshold,
        candidates: Vec<(FillOrdering, Vec<usize>)>,
    ) -> Result<Self> {
        assert_eq!(signs.len(), pattern.n);
        assert!(!candidates.is_empty(), "no candidate order");
        let n = pattern.n;
        // Every candidate's symbolic factor (a small cost next to one numeric
        // factorization: docs/performance.md); the one storing the fewest values wins.
        let mut best = None;
        let mut candidate_nnz = Vec::with_capacity(candidates.len());
        for (ordering, order) in candidates {
            assert_eq!(order.len(), n, "an order of another size");
            let mut inverse = vec![0usize; n];
            for (k, &i) in order.iter().enumerate() {
                inverse[i] = k;
            }
            // faer 0.24 reads the pattern of an identity-ordered analysis as the upper
            // triangle (whatever `side` says); the supernodal numeric factorization reads
            // the lower one, the simplicial one the upper.
            let upper = permute_pattern(&pattern.symbolic, &inverse, Side::Upper);
            let symbolic = factorize_symbolic_cholesky(
                upper.0.as_ref(),
                Side::Upper,
                SymmetricOrdering::Identity,
                CholeskySymbolicParams {
                    supernodal_flop_ratio_threshold: supernodal,
                    ..Default::default()
                },
            )
            .map_err(|e| Error::Numerical(format!("symbolic factorization failed: {e:?}")))?;
            let nnz = symbolic.len_val();
            candidate_nnz.push((ordering, nnz));
            if best
                .as_ref()
                .is_none_or(|(_, _, _, s): &(_, _, _, SymbolicCholesky<usize>)| nnz < s.len_val())
            {
                best = Some((ordering, order, (inverse, upper), symbolic));
            }
        }
        let (ordering, order, (inverse, upper), symbolic) = best.expect("one candidate");
        let (side, (permuted, scatter)) = match symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(_) => (
                Side::Lower,
                permute_pattern(&pattern.symbolic, &inverse, Side::Lower),
            ),
            SymbolicCholeskyRaw::Simplicial(_) => (Side::Upper, upper),
        };
        count(|c| c.symbolic_analyses += 1);
        let values = vec![0.0; symbolic.len_val()];
        let factor_stack =
            MemBuffer::new(symbolic.factorize_numeric_ldlt_scratch::<f64>(
                Par::Seq,
                Spec::<LdltParams, f64>::default(),
            ));
        let signs = order.iter().map(|&i| signs[i]).collect();
        Ok(SparseLdlt {
            symbolic,
            permuted_values: vec![0.0; scatter.len()],
            permuted,
            side,
            scatter,
            pattern_col_ptr: pattern.symbolic.col_ptr().to_vec(),
            order,
            ordering,
            candidate_nnz,
            simplicial: SimplicialSolve::default(),
            values,
            signs,
            epsilon: 0.0,
            delta: 0.0,
            factor_stack,
            numeric_factorizations: 0,
            tree: None,
            sequential: None,
            rows_buf: Vec::new(),
            kernel: Kernel::detected(),
        })
    }

    /// Sets the dynamic-regularization threshold and replacement value (absolute).
    pub fn set_regularization(&mut self, epsilon: f64, delta: f64) {
        self.epsilon = epsilon;
        self.delta = delta;
    }

    /// Numeric factorization for a matrix with the analysed pattern.
    pub fn factorize(&mut self, matrix: &SparseColMat<usize, f64>) -> Result<()> {
        let par = Par::Seq;
        if matrix.symbolic().col_ptr() != self.pattern_col_ptr.as_slice()
            || matrix.val().len() != self.scatter.len()
        {
            return Err(Error::Numerical(
                "matrix does not have the analysed sparsity pattern".into(),
            ));
        }
        count(|c| c.numeric_factorizations += 1);
        self.numeric_factorizations += 1;
        for (&v, &k) in matrix.val().iter().zip(&self.scatter) {
            self.permuted_values[k] = v;
        }
        let reg = LdltRegularization {
            dynamic_regularization_signs: Some(&self.signs),
            dynamic_regularization_delta: self.delta,
            dynamic_regularization_epsilon: self.epsilon,
        };
        self.symbolic
            .factorize_numeric_ldlt::<f64>(
                &mut self.values,
                SparseColMatRef::new(self.permuted.as_ref(), &self.permuted_values),
                self.side,
                reg,
                par,
                MemStack::new(&mut self.factor_stack),
                Spec::<LdltParams, f64>::default(),
            )
            .map_err(|e| Error::Numerical(format!("LDLT factorization failed: {e:?}")))?;
        if self.values.iter().any(|v| !v.is_finite()) {
            return Err(Error::Numerical(
                "LDLT factorization produced non-finite values".into(),
            ));
        }
        if let SymbolicCholeskyRaw::Simplicial(simplicial) = self.symbolic.raw() {
            // The solve's copy of the factor (`simplicial_solve`), made here so that it is
            // part of the factorization's cost rather than of the first solve's.
            let factor = Factor {
                col_ptr: simplicial.col_ptr(),
                row_idx: simplicial.row_idx(),
                values: &self.values,
            };
            let n = self.order.len();
            self.simplicial
                .prepare(factor, n, self.numeric_factorizations);
        }
        Ok(())
    }

    /// Solves A X = B in place for all columns of `rhs` at once (one thread).
    pub fn solve_in_place(&mut self, rhs: MatMut<'_, f64>) {
        if rhs.ncols() == 0 || rhs.nrows() == 0 {
            return;
        }
        match self.symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(_) => self.solve_supernodal(rhs, false),
            SymbolicCholeskyRaw::Simplicial(simplicial) => {
                // Our own kernels, rows interleaved (`simplicial_solve`): faer's generic
                // solve takes about twice as long on the small meshes' factors
                // (docs/performance.md, "SIMD rows for the small meshes' solves").
                let factor = Factor {
                    col_ptr: simplicial.col_ptr(),
                    row_idx: simplicial.row_idx(),
                    values: &self.values,
                };
                self.simplicial.solve(
                    factor,
                    self.numeric_factorizations,
                    &self.order,
                    rhs,
                    self.kernel,
                );
            }
        }
    }

    /// Factors with fewer stored entries than this are solved by `solve_in_place` even in
    /// `solve_in_place_parallel`. A set value, not a measured crossover: the meshes below
    /// it (six.off, YasIsland.off: 0.07 M, simplicial) solve in about 0.1 ms (`bench
    /// deform`'s solve step: 0.08–0.13 ms per iteration), where a fork and the
    /// accumulators are not worth risking, and the smallest measured factor above it
    /// (dragon_quad.off, 2.66 M) gains in two of three measured pairs (docs/performance.md,
    /// "Both cores").
    pub const PARALLEL_SOLVE_MIN_NNZ: usize = 1 << 20;

    /// [`Self::solve_in_place`] on two threads: a supernodal factor of at least
    /// [`Self::PARALLEL_SOLVE_MIN_NNZ`] entries whose elimination tree splits is solved by
    /// `tree_solve` (each thread reads about half of the factor); others by
    /// `solve_in_place`. The result does not depend on the number of threads rayon has
    /// (bit for bit) and differs from `solve_in_place`'s in round-off only.
    pub fn solve_in_place_parallel(&mut self, rhs: MatMut<'_, f64>) {
        if self.values.len() < Self::PARALLEL_SOLVE_MIN_NNZ {
            return self.solve_in_place(rhs);
        }
        self.solve_in_place_tree(rhs);
    }

    /// [`Self::solve_in_place_parallel`] whatever the factor's size.
    fn solve_in_place_tree(&mut self, rhs: MatMut<'_, f64>) {
        if !matches!(self.symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_)) {
            return self.solve_in_place(rhs);
        }
        self.solve_supernodal(rhs, true);
    }

    /// The supernodal solve with our kernels (`tree_solve`): the right-hand sides gathered
    /// into the factor's order four columns at a time, side by side in rows
    /// (`simd::Row`), solved on two threads when `parallel` and the tree splits, else
    /// on one, and scattered back.
    fn solve_supernodal(&mut self, mut rhs: MatMut<'_, f64>, parallel: bool) {
        let (n, k) = (rhs.nrows(), rhs.ncols());
        if k == 0 || n == 0 {
            return;
        }
        assert_eq!(n, self.order.len(), "right-hand side of another size");
        let SymbolicCholeskyRaw::Supernodal(supernodal) = self.symbolic.raw() else {
            unreachable!("a supernodal factor");
        };
        let factor = SupernodalLdltRef::new(supernodal, &self.values);
        let tree = if parallel {
            self.tree
                .get_or_insert_with(|| TreeSolve::new(supernodal))
                .as_mut()
        } else {
            None
        };
        let mut solver = match tree {
            Some(tree) => Solver::Tree(tree),
            None => Solver::Sequential(
                self.sequential
                    .get_or_insert_with(|| SequentialSolve::new(supernodal)),
            ),
        };
        let (kernel, order, buf) = (self.kernel, &self.order, &mut self.rows_buf);
        for j in (0..k).step_by(4) {
            let cols = rhs.rb_mut().subcols_mut(j, (k - j).min(4));
            solve_rows(kernel, factor, order, cols, buf, &mut solver);
        }
    }

    /// The entries of L on each thread and in the shared top of the tree of
    /// `solve_in_place_parallel`'s partition (None if it solves sequentially or has not run).
    #[cfg(test)]
    fn parallel_solve_split(&self) -> Option<[usize; 3]> {
        self.tree.as_ref()?.as_ref().map(|t| t.weights)
    }

    /// Numeric factorizations of this factor so far (one symbolic analysis, in `analyze`).
    pub fn numeric_factorizations(&self) -> usize {
        self.numeric_factorizations
    }

    /// Number of stored values of the numeric factor (its fill, for reports).
    pub fn factor_nnz(&self) -> usize {
        self.values.len()
    }

    /// The ordering the factor's elimination order came from.
    pub fn ordering(&self) -> FillOrdering {
        self.ordering
    }

    /// Each candidate order analysed, with the number of values its factor would store
    /// (the chosen one's is [`Self::factor_nnz`]), in the order they were given.
    pub fn candidate_nnz(&self) -> &[(FillOrdering, usize)] {
        &self.candidate_nnz
    }
}

/// The candidate elimination orders [`SparseLdlt::analyze`] chooses from, under the
/// process's [`FillOrderingPolicy`] (see [`candidate_orders_with`]).
pub fn candidate_orders(pattern: &SymmetricPattern) -> Result<Vec<(FillOrdering, Vec<usize>)>> {
    candidate_orders_with(pattern, ordering::fill_ordering_policy())
}

/// [`candidate_orders`] under a given policy: AMD's order, METIS's, or both. METIS is
/// called only for a pattern of at least [`ordering::METIS_MIN_UNKNOWNS`] unknowns; below
/// that, or if it fails, AMD's order stands in for it (not an error: AMD's is always a
/// valid order).
pub fn candidate_orders_with(
    pattern: &SymmetricPattern,
    policy: FillOrderingPolicy,
) -> Result<Vec<(FillOrdering, Vec<usize>)>> {
    let metis = || {
        (pattern.n >= ordering::METIS_MIN_UNKNOWNS)
            .then(|| metis_order(pattern).ok())
            .flatten()
    };
    Ok(match policy {
        FillOrderingPolicy::Amd => vec![(FillOrdering::Amd, amd_order(pattern)?)],
        FillOrderingPolicy::Metis => match metis() {
            Some(order) => vec![(FillOrdering::Metis, order)],
            None => vec![(FillOrdering::Amd, amd_order(pattern)?)],
        },
        FillOrderingPolicy::Smaller => {
            let mut candidates = vec![(FillOrdering::Amd, amd_order(pattern)?)];
            candidates.extend(metis().map(|order| (FillOrdering::Metis, order)));
            candidates
        }
    })
}

/// The supernodal solve a call runs: on two threads over the tree's partition, or on one.
enum Solver<'a> {
    Tree(&'a mut TreeSolve),
    Sequential(&'a mut SequentialSolve),
}

/// Up to four columns of `rhs` (original order) solved in place: gathered into the
/// factor's order as rows (padded with zeros), solved, scattered back.
fn solve_rows(
    kernel: Kernel,
    factor: SupernodalLdltRef<'_, usize, f64>,
    order: &[usize],
    rhs: MatMut<'_, f64>,
    buf: &mut Vec<Row>,
    solver: &mut Solver<'_>,
) {
    buf.resize(rhs.nrows(), Row::default());
    simd::gather(rhs.as_ref(), order, buf);
    match solver {
        Solver::Tree(t) => t.solve(kernel, factor, buf),
        Solver::Sequential(s) => s.solve(kernel, factor, buf),
    }
    simd::scatter(buf, order, rhs);
}

/// The structure of P A Pᵀ (`inverse[i]`: the position of unknown i in elimination order)
/// for a lower-triangle pattern of A, stored on `side` of the diagonal (row indices
/// unsorted within a column, which faer's analysis and factorization accept), and where
/// each of A's stored values goes in it. A permutation maps distinct entries to distinct
/// entries, so no two values meet. Two linear passes (count per column, then place), as
/// the analysis of a 100k-face mesh permutes millions of entries.
fn permute_pattern(
    pattern: &SymbolicSparseColMat<usize>,
    inverse: &[usize],
    side: Side,
) -> (SymbolicSparseColMat<usize>, Vec<usize>) {
    let n = inverse.len();
    let col_ptr = pattern.col_ptr();
    let row_idx = pattern.row_idx();
    let nnz = row_idx.len();
    // (row, column) of the entry (r, c) after the permutation, on `side`.
    let target = |r: usize, c: usize| {
        let (a, b) = (inverse[r], inverse[c]);
        match side {
            Side::Lower => (a.max(b), a.min(b)),
            Side::Upper => (a.min(b), a.max(b)),
        }
    };
    let mut new_col_ptr = vec![0usize; n + 1];
    for c in 0..n {
        for &r in &row_idx[col_ptr[c]..col_ptr[c + 1]] {
            new_col_ptr[target(r, c).1 + 1] += 1;
        }
    }
    for c in 0..n {
        new_col_ptr[c + 1] += new_col_ptr[c];
    }
    let mut next = new_col_ptr[..n].to_vec();
    let mut scatter = vec![0usize; nnz];
    let mut new_row_idx = vec![0usize; nnz];
    for c in 0..n {
        for k in col_ptr[c]..col_ptr[c + 1] {
            let (r2, c2) = target(row_idx[k], c);
            scatter[k] = next[c2];
            new_row_idx[next[c2]] = r2;
            next[c2] += 1;
        }
    }
    let symbolic = SymbolicSparseColMat::new_unsorted_checked(n, n, new_col_ptr, None, new_row_idx);
    (symbolic, scatter)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use faer::sparse::linalg::cholesky::LdltRef;
    use faer::{Conj, Mat};

    /// faer's own solve of the same factor (the reference of the tests of our kernels):
    /// the right-hand side permuted into elimination order (row k is row `order[k]` of
    /// b), solved, permuted back.
    pub(crate) fn faer_solve(ldlt: &SparseLdlt, b: &Mat<f64>) -> Mat<f64> {
        let mut y = Mat::from_fn(b.nrows(), b.ncols(), |p, j| b[(ldlt.order[p], j)]);
        let req = ldlt
            .symbolic
            .solve_in_place_scratch::<f64>(b.ncols(), Par::Seq);
        let mut stack = MemBuffer::new(req);
        LdltRef::new(&ldlt.symbolic, &ldlt.values).solve_in_place_with_conj(
            Conj::No,
            y.as_mut(),
            Par::Seq,
            MemStack::new(&mut stack),
        );
        let mut x = b.clone();
        for j in 0..b.ncols() {
            for (p, &i) in ldlt.order.iter().enumerate() {
                x[(i, j)] = y[(p, j)];
            }
        }
        x
    }

    /// A g × g grid of 3 unknowns per node (a vector Laplacian plus a shift and couplings
    /// between a node's unknowns: SPD) and, with `rows`, a constraint row on every fifth
    /// node with `−reg` on its diagonal (a quasi-definite KKT system: negative pivots);
    /// with n its size. Large grids (60) give a supernodal factor whose tree splits, small
    /// ones (10–14) a simplicial one.
    pub(crate) fn system(
        g: usize,
        rows: Option<f64>,
    ) -> (SymmetricPattern, Vec<f64>, Vec<i8>, usize) {
        let id = |i: usize, j: usize, c: usize| 3 * (j * g + i) + c;
        let nx = 3 * g * g;
        let (mut entries, mut values) = (Vec::new(), Vec::new());
        for j in 0..g {
            for i in 0..g {
                for c in 0..3 {
                    let a = id(i, j, c);
                    entries.push((a, a));
                    values.push(4.5 + 0.2 * ((a as f64) * 0.7).sin());
                    if c > 0 {
                        entries.push((a, a - 1));
                        values.push(0.4 - 0.1 * c as f64);
                    }
                    for (di, dj) in [(1, 0), (0, 1)] {
                        if i + di < g && j + dj < g {
                            entries.push((id(i + di, j + dj, c), a));
                            values.push(-1.0 - 0.05 * ((a + di) as f64).cos());
                        }
                    }
                }
            }
        }
        let mut n = nx;
        if let Some(reg) = rows {
            for node in (0..g * g).step_by(5) {
                let r = n;
                n += 1;
                for (c, w) in [(0, 1.0), (1, -0.5), (2, 0.25)] {
                    entries.push((r, 3 * node + c));
                    values.push(w);
                }
                entries.push((r, r));
                values.push(-reg);
            }
        }
        let mut signs = vec![1i8; n];
        signs[nx..].fill(-1);
        (
            SymmetricPattern::new(n, &entries).unwrap(),
            values,
            signs,
            n,
        )
    }

    pub(crate) fn rhs(n: usize, k: usize) -> Mat<f64> {
        Mat::from_fn(n, k, |i, j| {
            ((i * 3 + j) as f64 * 0.37).sin() + 0.1 * j as f64
        })
    }

    /// max |A x − b| / max |b|, with A from its lower triangle.
    pub(crate) fn residual(a: &SparseColMat<usize, f64>, x: &Mat<f64>, b: &Mat<f64>) -> f64 {
        let mut r = b.clone();
        for col in 0..a.ncols() {
            let rows = a.row_idx_of_col_raw(col);
            let vals = a.val_of_col(col);
            for (&row, &v) in rows.iter().zip(vals) {
                for j in 0..x.ncols() {
                    r[(row, j)] -= v * x[(col, j)];
                    if row != col {
                        r[(col, j)] -= v * x[(row, j)];
                    }
                }
            }
        }
        r.norm_max() / b.norm_max()
    }

    /// The tree-split solve against faer's sequential one and the residual of A x = b, for
    /// an SPD and a quasi-definite system and 1, 2 and 3 columns; and the same bits on one
    /// thread as on two.
    #[test]
    fn tree_solve_matches_faer_and_does_not_depend_on_the_thread_count() {
        for rows in [false, true] {
            let (pattern, values, signs, n) = system(60, rows.then_some(0.1));
            let a = pattern.matrix(&values).unwrap();
            let mut ldlt = SparseLdlt::analyze(&pattern, signs).unwrap();
            ldlt.factorize(&a).unwrap();
            assert!(
                matches!(ldlt.symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_)),
                "the test needs a supernodal factor"
            );
            for k in 1..=3 {
                let b = rhs(n, k);
                let seq = faer_solve(&ldlt, &b);
                let on = |threads: usize, ldlt: &mut SparseLdlt| {
                    let pool = rayon::ThreadPoolBuilder::new()
                        .num_threads(threads)
                        .build()
                        .unwrap();
                    let mut x = b.clone();
                    pool.install(|| ldlt.solve_in_place_tree(x.as_mut()));
                    x
                };
                let one = on(1, &mut ldlt);
                let two = on(2, &mut ldlt);
                let [w0, w1, top] = ldlt.parallel_solve_split().expect("the tree splits");
                // Both threads get work, and the shared top is a small part.
                assert!(
                    w0.min(w1) as f64 > 0.3 * (w0 + w1 + top) as f64,
                    "{w0} {w1} {top}"
                );
                for j in 0..k {
                    for i in 0..n {
                        assert_eq!(one[(i, j)].to_bits(), two[(i, j)].to_bits());
                    }
                }
                let diff = (&two - &seq).norm_max() / seq.norm_max();
                let res = residual(&a, &two, &b);
                let res_seq = residual(&a, &seq, &b);

                // Same solution up to round-off (1.8e-15 at most here) and a residual of the
                // same size as faer's (both are backward stable; 1.1e-15 to 1.0e-14 here).
                assert!(diff < 1e-14, "rows {rows} k {k}: {diff:e}");
                assert!(res < 3.0 * res_seq, "{res:e} against faer {res_seq:e}");
            }
        }
    }

    /// Our supernodal solve, in both compiled versions (AVX2/FMA where this CPU has it, and
    /// the portable one), on one thread and on the tree's two, against faer's solve and by
    /// its residual: 1 to 5 columns (groups of four rows side by side, padded: 3 and 5 leave
    /// padding lanes), an SPD and a quasi-definite system, and a 4-column solve before a
    /// 3-column one (stale padding in the reused buffer must not leak).
    #[test]
    fn supernodal_kernels_match_faer_for_any_column_count() {
        let kernels = Kernel::all();
        for rows in [false, true] {
            let (pattern, values, signs, n) = system(60, rows.then_some(0.1));
            let a = pattern.matrix(&values).unwrap();
            let mut ldlt = SparseLdlt::analyze(&pattern, signs).unwrap();
            ldlt.factorize(&a).unwrap();
            assert!(matches!(
                ldlt.symbolic.raw(),
                SymbolicCholeskyRaw::Supernodal(_)
            ));
            for &kernel in &kernels {
                ldlt.kernel = kernel;
                for k in [1, 2, 3, 4, 5, 4, 3] {
                    let b = rhs(n, k);
                    let reference = faer_solve(&ldlt, &b);
                    let res_faer = residual(&a, &reference, &b);
                    for tree in [false, true] {
                        let mut x = b.clone();
                        if tree {
                            ldlt.solve_in_place_tree(x.as_mut());
                        } else {
                            ldlt.solve_in_place(x.as_mut());
                        }
                        let diff = (&x - &reference).norm_max() / reference.norm_max();
                        let res = residual(&a, &x, &b);
                        // Round-off apart (a few ε here): faer's is as backward stable.
                        assert!(
                            diff < 1e-14,
                            "{kernel:?} rows {rows} k {k} tree {tree}: {diff:e}"
                        );
                        assert!(
                            res < 3.0 * res_faer.max(1e-16),
                            "{kernel:?} k {k}: {res:e} against faer {res_faer:e}"
                        );
                    }
                }
            }
        }
    }

    /// A symmetric positive definite matrix with the sparsity of a 2D grid Laplacian plus
    /// random couplings, as (row, col, value) of its lower triangle with duplicates.
    fn grid_matrix(side: usize) -> (usize, Vec<(usize, usize)>, Vec<f64>) {
        let n = side * side;
        let mut entries = Vec::new();
        let mut values = Vec::new();
        let mut seed = 7u64;
        let mut rand = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..side {
            for j in 0..side {
                let v = i * side + j;
                for u in [
                    (i + 1 < side).then(|| v + side),
                    (j + 1 < side).then(|| v + 1),
                ]
                .into_iter()
                .flatten()
                {
                    let w = 0.5 + rand();
                    // Lower triangle given either way round, and the diagonal in two parts.
                    entries.extend([(u, v), (v, v), (u, u)]);
                    values.extend([-w, w, w]);
                }
                entries.push((v, v));
                values.push(0.1 + rand());
            }
        }
        (n, entries, values)
    }

    /// The residual of a solve on `n × 3` random right-hand sides, relative to them.
    fn relative_residual(
        ldlt: &mut SparseLdlt,
        matrix: &SparseColMat<usize, f64>,
        n: usize,
    ) -> f64 {
        let b: Vec<f64> = (0..3 * n)
            .map(|i| ((i * 37 % 101) as f64 - 50.0) / 7.0)
            .collect();
        let mut x = b.clone();
        ldlt.solve_in_place(MatMut::from_column_major_slice_mut(&mut x, n, 3));
        // A is stored as its lower triangle: A x = L x + Lᵀ x − diag x.
        let mut ax = vec![0.0; 3 * n];
        let (cp, ri, val) = (
            matrix.symbolic().col_ptr(),
            matrix.symbolic().row_idx(),
            matrix.val(),
        );
        for k in 0..3 {
            for c in 0..n {
                for p in cp[c]..cp[c + 1] {
                    let r = ri[p];
                    ax[k * n + r] += val[p] * x[k * n + c];
                    if r != c {
                        ax[k * n + c] += val[p] * x[k * n + r];
                    }
                }
            }
        }
        let res: f64 = ax.iter().zip(&b).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
        let nb: f64 = b.iter().map(|v| v * v).sum::<f64>();
        (res / nb).sqrt()
    }

    #[test]
    fn permuted_factor_solves_the_original_system() {
        let (n, entries, values) = grid_matrix(80);
        let pattern = SymmetricPattern::new(n, &entries).unwrap();
        let matrix = pattern.matrix(&values).unwrap();
        // The supernodal and the simplicial factor, AMD and a given (reversed) order.
        let reversed: Vec<usize> = (0..n).rev().collect();
        let factors = [
            SparseLdlt::analyze(&pattern, vec![1; n]).unwrap(),
            SparseLdlt::analyze_blocked(&pattern, vec![1; n]).unwrap(),
            SparseLdlt::analyze_ordered(&pattern, vec![1; n], &reversed).unwrap(),
        ];
        let mut kinds = Vec::new();
        for mut ldlt in factors {
            kinds.push(matches!(
                ldlt.symbolic.raw(),
                SymbolicCholeskyRaw::Supernodal(_)
            ));
            ldlt.factorize(&matrix).unwrap();
            let r = relative_residual(&mut ldlt, &matrix, n);
            assert!(r < 1e-12, "relative residual {r:e}");
            // A second factorization with other values on the same factor.
            let scaled: Vec<f64> = values.iter().map(|v| 2.0 * v).collect();
            let matrix2 = pattern.matrix(&scaled).unwrap();
            ldlt.factorize(&matrix2).unwrap();
            let r = relative_residual(&mut ldlt, &matrix2, n);
            assert!(r < 1e-12, "relative residual after refactoring {r:e}");
        }
        assert!(
            kinds.contains(&true) && kinds.contains(&false),
            "kinds {kinds:?}"
        );
    }

    #[test]
    fn a_matrix_of_another_pattern_is_an_error() {
        let (n, entries, values) = grid_matrix(6);
        let pattern = SymmetricPattern::new(n, &entries).unwrap();
        let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n]).unwrap();
        let diagonal: Vec<(usize, usize)> = (0..n).map(|i| (i, i)).collect();
        let other = SymmetricPattern::new(n, &diagonal).unwrap();
        let matrix = other.matrix(&vec![1.0; n]).unwrap();
        assert!(ldlt.factorize(&matrix).is_err());
        ldlt.factorize(&pattern.matrix(&values).unwrap()).unwrap();
    }
}
