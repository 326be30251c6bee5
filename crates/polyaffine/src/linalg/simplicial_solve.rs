//! The back-substitution of a simplicial LDLᵀ factor with the right-hand sides side by side.
//!
//! faer 0.24 stores a simplicial factor as one compressed column per unknown (`col_ptr`,
//! `row_idx`, values): the first entry of column j is D_jj, the others are L's
//! strictly-lower entries L_ij (unit diagonal implied). Its solve
//! (`SimplicialLdltRef::solve_in_place_with_conj`) is generic scalar code over one column
//! array per right-hand side: every factor entry reads or writes three separate arrays,
//! the forward pass scatters into rows that the next columns read again, and the backward
//! pass sums each column's dot product in one running sum (a chain of dependent
//! additions). On the small meshes (six.off, YasIsland.off: n ≈ 2 k, 67–72 k entries,
//! everything in L2) that is bound by instructions and latency, not memory
//! (docs/performance.md, "SIMD rows for the small meshes' solves").
//!
//! Here the right-hand sides are interleaved by row and padded to four (`Row`: one 256-bit
//! vector per row for x, y and z), written straight in elimination order by the
//! permutation (the permutation's gather is the interleaving, no extra pass). Both passes
//! are dot products over rows (forward: y_i = b_i − Σ_{j<i} L_ij y_j over row i of L;
//! backward: x_j = y_j / D_jj − Σ_{i>j} L_ij x_i over column j), each with four
//! independent accumulators and no stores in the inner loop; per factor entry that is one
//! broadcast and one fused multiply-add on a whole row. For that the factor is copied once
//! per factorization into both orientations (`Lower`, u32 indices). More than four columns
//! are solved in groups of four. The kernels are compiled twice: with AVX2 and FMA (chosen
//! at run time when the processor has them) and portable. Both solve L D Lᵀ x = b as faer
//! does (forward x ← L⁻¹b, backward x ← L⁻ᵀ(D⁻¹x)); the sums are taken in another order
//! and the fused products round once, so the results differ from faer's in round-off only.

use super::simd::{Kernel, Row, gather, scatter};
use faer::MatMut;

/// The strictly-lower entries of L as compressed lists (of rows or of columns): list k is
/// `idx[ptr[k]..ptr[k + 1]]` with `val` alongside. An index is stored as 4 i, the offset
/// of row i in the rows' f64s: the vector kernel's load then needs no shift (x86
/// addresses scale an index by at most 8), and u32 reads a third less than faer's usize.
#[derive(Default)]
struct Lower {
    ptr: Vec<usize>,
    idx: Vec<u32>,
    val: Vec<f64>,
}

/// Scratch and per-factorization data of the solve: the rows of the right-hand sides,
/// L by rows and by columns, and 1/D_jj (faer takes the reciprocal in every solve).
#[derive(Default)]
pub(crate) struct SimplicialSolve {
    rows: Vec<Row>,
    by_row: Lower,
    by_col: Lower,
    inv_diag: Vec<f64>,
    /// The factorization (`SparseLdlt::numeric_factorizations`) these belong to.
    prepared_for: Option<usize>,
}

/// A simplicial factor as faer stores it (see the module docs).
#[derive(Clone, Copy)]
pub(crate) struct Factor<'a> {
    pub col_ptr: &'a [usize],
    pub row_idx: &'a [usize],
    pub values: &'a [f64],
}

impl SimplicialSolve {
    /// Solves A X = B in place (`rhs` is B on entry, in the original order) for the factor
    /// of P A Pᵀ, where row p of the permuted system is row `order[p]` of A's (`order` a
    /// permutation of 0..n). `factorization` identifies the factor's current values (a
    /// counter that changes with every numeric factorization).
    pub(crate) fn solve(
        &mut self,
        factor: Factor<'_>,
        factorization: usize,
        order: &[usize],
        mut rhs: MatMut<'_, f64>,
        kernel: Kernel,
    ) {
        let n = order.len();
        assert_eq!(rhs.nrows(), n, "right-hand side of another size");
        if self.prepared_for != Some(factorization) {
            self.prepare(factor, n, factorization);
        }
        self.rows.resize(n, Row::default());
        let k = rhs.ncols();
        for c0 in (0..k).step_by(4) {
            let w = (k - c0).min(4);
            // Gather: permutation and interleaving in one pass.
            gather(rhs.as_ref().subcols(c0, w), order, &mut self.rows);
            let (l, lt, d) = (&self.by_row, &self.by_col, &self.inv_diag);
            #[cfg(target_arch = "x86_64")]
            if kernel.avx2_fma() {
                // SAFETY: a `Kernel` says AVX2 + FMA only where the processor has both
                // (`simd`); `prepare` built both lists with indices below n = `rows.len()`.
                unsafe { avx2::solve(l, lt, d, &mut self.rows) }
            } else {
                portable::solve(l, lt, d, &mut self.rows)
            }
            #[cfg(not(target_arch = "x86_64"))]
            {
                let _ = kernel; // off x86-64 only the portable kernel exists
                portable::solve(l, lt, d, &mut self.rows);
            }
            scatter(&self.rows, order, rhs.as_mut().subcols_mut(c0, w));
        }
    }

    /// Checks the structure (the kernels' indices are not bounds-checked), copies L by rows
    /// and by columns and takes the diagonal's reciprocals: O(nnz), once per factorization
    /// (`SparseLdlt::factorize` calls it).
    pub(crate) fn prepare(&mut self, factor: Factor<'_>, n: usize, factorization: usize) {
        let Factor {
            col_ptr,
            row_idx,
            values,
        } = factor;
        assert_eq!(col_ptr.len(), n + 1, "a factor of another size");
        assert!(col_ptr[0] == 0 && col_ptr[n] <= row_idx.len() && col_ptr[n] <= values.len());
        // Indices are stored as u32 offsets 4 i (`Lower`).
        assert!(u32::try_from(4 * n).is_ok(), "a factor of {n} unknowns");
        // Each column starts with its diagonal, so column j's strict part starts at
        // col_ptr[j] − j in the copy.
        let strict = col_ptr[n] - n;
        let (l, lt) = (&mut self.by_row, &mut self.by_col);
        self.inv_diag.resize(n, 0.0);
        lt.ptr.resize(n + 1, 0);
        lt.idx.resize(strict, 0);
        lt.val.resize(strict, 0.0);
        l.ptr.clear();
        l.ptr.resize(n + 1, 0);
        for j in 0..n {
            let (s, e) = (col_ptr[j], col_ptr[j + 1]);
            assert!(
                s < e && row_idx[s] == j,
                "column {j} does not start with its diagonal"
            );
            self.inv_diag[j] = values[s].recip();
            let (t, u) = (s - j, e - j - 1);
            lt.ptr[j + 1] = u;
            let (rows, vals) = (&row_idx[s + 1..e], &values[s + 1..e]);
            for ((o, w), (&i, &v)) in lt.idx[t..u]
                .iter_mut()
                .zip(&mut lt.val[t..u])
                .zip(rows.iter().zip(vals))
            {
                assert!(
                    i > j && i < n,
                    "column {j} has a row outside the strict lower triangle"
                );
                *o = 4 * i as u32;
                *w = v;
                l.ptr[i + 1] += 1;
            }
        }
        // By rows: counted above; prefix sums, then place (columns in increasing order).
        for i in 0..n {
            l.ptr[i + 1] += l.ptr[i];
        }
        l.idx.resize(strict, 0);
        l.val.resize(strict, 0.0);
        let mut next = l.ptr[..n].to_vec();
        for j in 0..n {
            for p in lt.ptr[j]..lt.ptr[j + 1] {
                let i = lt.idx[p] as usize / 4;
                let q = next[i];
                l.idx[q] = 4 * j as u32;
                l.val[q] = lt.val[p];
                next[i] = q + 1;
            }
        }
        self.prepared_for = Some(factorization);
    }
}

/// The kernels as plain Rust, and the reference the vector ones follow step by step.
mod portable {
    use super::{Lower, Row};

    /// Σ over list k of `l` of L·x_idx, in four partial sums (entry p into sum p mod 4).
    fn dot(l: &Lower, k: usize, x: &[Row]) -> [f64; 4] {
        let (s, e) = (l.ptr[k], l.ptr[k + 1]);
        let (idx, val) = (&l.idx[s..e], &l.val[s..e]);
        let mut acc = [[0.0f64; 4]; 4];
        let (idx4, val4) = (idx.chunks_exact(4), val.chunks_exact(4));
        let (idx_rest, val_rest) = (idx4.remainder(), val4.remainder());
        for (ii, vv) in idx4.zip(val4) {
            for q in 0..4 {
                let xi = x[ii[q] as usize / 4].0;
                for c in 0..4 {
                    acc[q][c] += vv[q] * xi[c];
                }
            }
        }
        for (q, (&i, &v)) in idx_rest.iter().zip(val_rest).enumerate() {
            let xi = x[i as usize / 4].0;
            for c in 0..4 {
                acc[q][c] += v * xi[c];
            }
        }
        std::array::from_fn(|c| (acc[0][c] + acc[1][c]) + (acc[2][c] + acc[3][c]))
    }

    pub(super) fn solve(l: &Lower, lt: &Lower, inv_diag: &[f64], x: &mut [Row]) {
        let n = inv_diag.len();
        // Forward: y_i = b_i − Σ_{j<i} L_ij y_j (row i of L).
        for i in 0..n {
            let s = dot(l, i, x);
            for (c, v) in x[i].0.iter_mut().enumerate() {
                *v -= s[c];
            }
        }
        // Backward: x_j = y_j / D_jj − Σ_{i>j} L_ij x_i (column j of L).
        for j in (0..n).rev() {
            let s = dot(lt, j, x);
            let d = inv_diag[j];
            for (c, v) in x[j].0.iter_mut().enumerate() {
                *v = *v * d - s[c];
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{Lower, Row};
    use std::arch::x86_64::*;
    /// [`super::portable`]'s dot product on 256-bit vectors with fused multiply-adds.
    ///
    /// # Safety
    /// Every index of list k below the number of rows at `xp`; k + 1 < `l.ptr.len()`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    unsafe fn dot(l: &Lower, k: usize, xp: *const f64) -> __m256d {
        // SAFETY: the caller's contract; `prepare` made ptr non-decreasing and within idx
        // and val; rows are 32-byte aligned (`Row`).
        unsafe {
            let (mut p, e) = (*l.ptr.get_unchecked(k), *l.ptr.get_unchecked(k + 1));
            let (ip, vp) = (l.idx.as_ptr(), l.val.as_ptr());
            let load = |p: usize| {
                let x = _mm256_load_pd(xp.add(*ip.add(p) as usize));
                (_mm256_broadcast_sd(&*vp.add(p)), x)
            };
            let mut a = [_mm256_setzero_pd(); 4];
            while p + 4 <= e {
                for (q, aq) in a.iter_mut().enumerate() {
                    let (v, x) = load(p + q);
                    *aq = _mm256_fmadd_pd(v, x, *aq);
                }
                p += 4;
            }
            let mut q = 0;
            while p < e {
                let (v, x) = load(p);
                a[q] = _mm256_fmadd_pd(v, x, a[q]);
                p += 1;
                q += 1;
            }
            _mm256_add_pd(_mm256_add_pd(a[0], a[1]), _mm256_add_pd(a[2], a[3]))
        }
    }

    /// [`super::portable::solve`] on 256-bit vectors.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA; `l` and `lt` as built by
    /// `SimplicialSolve::prepare` for n = `inv_diag.len()` = `x.len()`.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn solve(l: &Lower, lt: &Lower, inv_diag: &[f64], x: &mut [Row]) {
        let n = inv_diag.len();
        assert!(x.len() == n && l.ptr.len() == n + 1 && lt.ptr.len() == n + 1);
        let xp = x.as_mut_ptr() as *mut f64;
        // SAFETY: indices below n (`prepare`), rows aligned (`Row`).
        unsafe {
            for i in 0..n {
                let xi = xp.add(4 * i);
                let s = dot(l, i, xp);
                _mm256_store_pd(xi, _mm256_sub_pd(_mm256_load_pd(xi), s));
            }
            for j in (0..n).rev() {
                let xj = xp.add(4 * j);
                let s = dot(lt, j, xp);
                let d = _mm256_broadcast_sd(inv_diag.get_unchecked(j));
                _mm256_store_pd(xj, _mm256_fmsub_pd(_mm256_load_pd(xj), d, s));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::SparseLdlt;
    use crate::linalg::tests::{faer_solve, residual, rhs, system};
    use faer::Mat;
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;

    fn our_solve(ldlt: &mut SparseLdlt, b: &Mat<f64>, kernel: Kernel) -> Mat<f64> {
        let SymbolicCholeskyRaw::Simplicial(s) = ldlt.symbolic.raw() else {
            panic!("the test needs a simplicial factor");
        };
        let factor = Factor {
            col_ptr: s.col_ptr(),
            row_idx: s.row_idx(),
            values: &ldlt.values,
        };
        let mut x = b.clone();
        ldlt.simplicial.solve(
            factor,
            ldlt.numeric_factorizations,
            &ldlt.order,
            x.as_mut(),
            kernel,
        );
        x
    }

    /// Both kernels against faer's solve of the same factor and by the residual of
    /// A x = b, for 1 to 5 columns (a partial group of four, a full one, and one more),
    /// on an SPD system and on a quasi-definite one with negative pivots.
    #[test]
    fn the_row_solve_matches_faer_and_solves_the_system() {
        for rows in [None, Some(0.05)] {
            let (pattern, values, signs, _) = system(14, rows);
            let n = pattern.dim();
            let a = pattern.matrix(&values).unwrap();
            let mut ldlt = SparseLdlt::analyze(&pattern, signs).unwrap();
            ldlt.factorize(&a).unwrap();
            let SymbolicCholeskyRaw::Simplicial(s) = ldlt.symbolic.raw() else {
                panic!("the test needs a simplicial factor");
            };
            // The quasi-definite system has as many negative pivots as constraint rows
            // (the SPD one none), so both signs of D go through the kernels.
            let negative = (0..n)
                .filter(|&j| ldlt.values[s.col_ptr()[j]] < 0.0)
                .count();
            assert_eq!(negative, n - 3 * 14 * 14, "rows {rows:?}");
            for kernel in Kernel::all() {
                for k in 1..=5 {
                    let b = rhs(n, k);
                    let x = our_solve(&mut ldlt, &b, kernel);
                    let reference = faer_solve(&ldlt, &b);
                    let diff = (&x - &reference).norm_max() / reference.norm_max();
                    let res = residual(&a, &x, &b);
                    let res_faer = residual(&a, &reference, &b);
                    // Measured: diff ≤ 2.6e-15, residuals 7e-16 to 1.6e-14 (faer's within
                    // 20 % of ours).
                    assert!(diff <= 1e-13, "{rows:?} {kernel:?} k {k}: {diff:e}");
                    assert!(
                        res <= 1e-13,
                        "{rows:?} {kernel:?} k {k}: {res:e} (faer {res_faer:e})"
                    );
                }
            }
        }
    }

    /// `SparseLdlt::solve_in_place` takes this solve for a simplicial factor (bit for bit
    /// the detected kernel's result, also for non-contiguous columns), and a new
    /// factorization is seen: 2A has the factor
    /// L (2D) exactly, so its solution is x / 2 exactly, which the reciprocals of the first
    /// factorization's D would miss by a factor 2.
    #[test]
    fn solve_in_place_uses_the_row_solve_with_the_current_factor() {
        let (pattern, values, signs, _) = system(10, Some(0.05));
        let n = pattern.dim();
        let mut ldlt = SparseLdlt::analyze(&pattern, signs).unwrap();
        ldlt.factorize(&pattern.matrix(&values).unwrap()).unwrap();
        let b = rhs(n, 3);
        let mut x = b.clone();
        ldlt.solve_in_place(x.as_mut());
        let ours = our_solve(&mut ldlt, &b, Kernel::detected());
        // Columns that are not contiguous (a transposed view: row stride 3) take the
        // indexed gather and scatter, to the same bits.
        let mut bt = b.transpose().to_owned();
        ldlt.solve_in_place(bt.as_mut().transpose_mut());
        let doubled: Vec<f64> = values.iter().map(|v| 2.0 * v).collect();
        ldlt.factorize(&pattern.matrix(&doubled).unwrap()).unwrap();
        let mut half = b.clone();
        ldlt.solve_in_place(half.as_mut());
        for j in 0..3 {
            for i in 0..n {
                assert_eq!(x[(i, j)].to_bits(), ours[(i, j)].to_bits());
                assert_eq!(x[(i, j)].to_bits(), bt[(j, i)].to_bits());
                assert_eq!(half[(i, j)].to_bits(), (0.5 * x[(i, j)]).to_bits());
            }
        }
    }
}
