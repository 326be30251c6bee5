//! Sparse symmetric factorization, shared by every setup object (Deformer, Planarizer,
//! Interpolator, ShapeSpace).
//!
//! The pattern is analysed once (AMD ordering, or a caller's adjustment of it from
//! [`amd_order`], + supernodal/simplicial symbolic structure);
//! `factorize` can then be called again for new values with the same pattern, and `solve`
//! is a pair of triangular solves plus a diagonal scale for any number of right-hand sides
//! at once (x, y and z as three columns). Factorization and solves are sequential
//! (`Par::Seq`): on the project's 2-core machine two threads did not pay for these
//! sizes in earlier measurements, which were not kept as a benchmark.

use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::{LdltParams, LdltRegularization};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LdltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side, Spec};
use std::cell::Cell;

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
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    signs: Vec<i8>,
    epsilon: f64,
    delta: f64,
    stack: MemBuffer,
    stack_cols: usize,
    /// Scratch of the numeric factorization (its size depends only on the symbolic
    /// structure, so it is allocated once, with the analysis).
    factor_stack: MemBuffer,
    numeric_factorizations: usize,
}

impl SparseLdlt {
    /// Symbolic analysis of `pattern` (done once per pattern), with faer's choice between
    /// the simplicial and the supernodal factorization.
    pub fn analyze(pattern: &SymmetricPattern, signs: Vec<i8>) -> Result<Self> {
        Self::analyze_with(pattern, signs, SupernodalThreshold::AUTO, None)
    }

    /// [`Self::analyze`] with a given elimination order (`order[k]` is the unknown
    /// eliminated k-th), e.g. [`amd_order`] adjusted by the caller.
    pub fn analyze_ordered(
        pattern: &SymmetricPattern,
        signs: Vec<i8>,
        order: &[usize],
    ) -> Result<Self> {
        Self::analyze_with(pattern, signs, SupernodalThreshold::AUTO, Some(order))
    }

    /// [`Self::analyze`] preferring the supernodal (dense-block) factorization, for
    /// patterns made of dense per-face blocks (the planarizer's): faer's default threshold
    /// keeps them simplicial, which factors hex_mesh.obj's system about 1.6× slower
    /// (docs/planarize.md, "Against mpfp").
    pub fn analyze_blocked(pattern: &SymmetricPattern, signs: Vec<i8>) -> Result<Self> {
        Self::analyze_with(pattern, signs, SupernodalThreshold(0.25), None)
    }

    fn analyze_with(
        pattern: &SymmetricPattern,
        signs: Vec<i8>,
        supernodal: SupernodalThreshold,
        order: Option<&[usize]>,
    ) -> Result<Self> {
        assert_eq!(signs.len(), pattern.n);
        let inverse = order.map(|o| {
            let mut inv = vec![0usize; o.len()];
            for (k, &i) in o.iter().enumerate() {
                inv[i] = k;
            }
            inv
        });
        let ordering = match (order, &inverse) {
            (Some(o), Some(inv)) => {
                SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(o, inv, pattern.n))
            }
            _ => SymmetricOrdering::Amd,
        };
        let symbolic = factorize_symbolic_cholesky(
            pattern.symbolic.as_ref(),
            Side::Lower,
            ordering,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: supernodal,
                ..Default::default()
            },
        )
        .map_err(|e| Error::Numerical(format!("symbolic factorization failed: {e:?}")))?;
        count(|c| c.symbolic_analyses += 1);
        let values = vec![0.0; symbolic.len_val()];
        let factor_stack =
            MemBuffer::new(symbolic.factorize_numeric_ldlt_scratch::<f64>(
                Par::Seq,
                Spec::<LdltParams, f64>::default(),
            ));
        Ok(SparseLdlt {
            symbolic,
            values,
            signs,
            epsilon: 0.0,
            delta: 0.0,
            stack: MemBuffer::new(faer::dyn_stack::StackReq::EMPTY),
            stack_cols: 0,
            factor_stack,
            numeric_factorizations: 0,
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
        count(|c| c.numeric_factorizations += 1);
        self.numeric_factorizations += 1;
        let reg = LdltRegularization {
            dynamic_regularization_signs: Some(&self.signs),
            dynamic_regularization_delta: self.delta,
            dynamic_regularization_epsilon: self.epsilon,
        };
        self.symbolic
            .factorize_numeric_ldlt::<f64>(
                &mut self.values,
                matrix.as_ref(),
                Side::Lower,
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
        Ok(())
    }

    /// Solves A X = B in place for all columns of `rhs` at once.
    pub fn solve_in_place(&mut self, rhs: MatMut<'_, f64>) {
        let k = rhs.ncols();
        // Nothing to solve; faer's solve asks for scratch even then (and panics without).
        if k == 0 || rhs.nrows() == 0 {
            return;
        }
        if k > self.stack_cols {
            self.stack = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(k, Par::Seq));
            self.stack_cols = k;
        }
        LdltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.stack),
        );
    }

    /// Numeric factorizations of this factor so far (one symbolic analysis, in `analyze`).
    pub fn numeric_factorizations(&self) -> usize {
        self.numeric_factorizations
    }

    /// Number of stored values of the numeric factor (its fill, for reports).
    pub fn factor_nnz(&self) -> usize {
        self.values.len()
    }
}

/// faer's AMD elimination order of `pattern` (the one [`SparseLdlt::analyze`] uses):
/// `order[k]` is the unknown eliminated k-th.
pub fn amd_order(pattern: &SymmetricPattern) -> Result<Vec<usize>> {
    use faer::sparse::linalg::amd;
    let n = pattern.n;
    let nnz = pattern.symbolic.row_idx().len();
    let mut perm = vec![0usize; n];
    let mut inv = vec![0usize; n];
    let mut mem = MemBuffer::new(amd::order_maybe_unsorted_scratch::<usize>(n, nnz));
    amd::order_maybe_unsorted(
        &mut perm,
        &mut inv,
        pattern.symbolic.as_ref(),
        amd::Control::default(),
        MemStack::new(&mut mem),
    )
    .map_err(|e| Error::Numerical(format!("AMD ordering failed: {e:?}")))?;
    Ok(perm)
}
