//! The KKT product of the refinement, K₀ x for the three coordinates at once.
//!
//! The coordinates are interleaved by row and padded to four (`Row`, as in the simplicial
//! back-substitution, `linalg::simplicial_solve`): per stored entry of the lower triangle
//! the product is then one broadcast, one fused multiply-add into the column's sum and one
//! into the scattered row, on 256-bit vectors, instead of three of each on separate
//! arrays (docs/performance.md, "SIMD rows for the small meshes' solves").

use crate::linalg::simd::{Kernel, Row, gather, scatter};
use faer::Mat;
use faer::sparse::SparseColMat;

/// K₀ (the unregularized KKT matrix) stored for the product, and its scratch.
pub(super) struct KktProduct {
    /// Column j's entries below the diagonal are `rows[col_ptr[j]..col_ptr[j + 1]]` with
    /// `vals` alongside. A row i is stored as 4 i, its offset in the rows' f64s (u32: a
    /// quarter less to read than faer's usize; the offset needs no shift in an x86
    /// address, as in `linalg::simplicial_solve`).
    col_ptr: Vec<usize>,
    rows: Vec<u32>,
    vals: Vec<f64>,
    /// K₀'s diagonal: the stored one, plus δ on the multiplier rows (undoing the −δ of
    /// the regularized matrix).
    diag: Vec<f64>,
    x: Vec<Row>,
    r: Vec<Row>,
    /// 0..n: the rows' order for `simd::gather` and `simd::scatter` (the product keeps
    /// the system's own order).
    identity: Vec<usize>,
}

impl KktProduct {
    /// K₀ from `kkt`, the lower triangle of the regularized KKT matrix (−δ added on the
    /// diagonal of the rows from `nx` on).
    pub(super) fn new(kkt: &SparseColMat<usize, f64>, nx: usize, delta: f64) -> Self {
        let a = kkt.as_ref();
        let n = a.ncols();
        assert!(a.nrows() == n && nx <= n && u32::try_from(4 * n).is_ok());
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut rows = Vec::with_capacity(a.val().len());
        let mut vals = Vec::with_capacity(a.val().len());
        let mut diag = vec![0.0; n];
        col_ptr.push(0);
        for (j, d) in diag.iter_mut().enumerate() {
            for (&i, &v) in a.row_idx_of_col_raw(j).iter().zip(a.val_of_col(j)) {
                // The kernels do not bounds-check: rows below the diagonal, within n.
                assert!(i >= j && i < n, "not a lower triangle");
                if i == j {
                    *d += v;
                } else {
                    rows.push(4 * i as u32);
                    vals.push(v);
                }
            }
            if j >= nx {
                *d += delta;
            }
            col_ptr.push(rows.len());
        }
        KktProduct {
            col_ptr,
            rows,
            vals,
            diag,
            x: Vec::new(),
            r: Vec::new(),
            identity: (0..n).collect(),
        }
    }

    /// K₀ as a dense matrix (for tests against dense solves).
    #[cfg(test)]
    pub(super) fn dense(&self) -> nalgebra::DMatrix<f64> {
        let n = self.diag.len();
        let mut k0 =
            nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(&self.diag));
        for j in 0..n {
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.rows[p] as usize / 4;
                k0[(i, j)] += self.vals[p];
                k0[(j, i)] += self.vals[p];
            }
        }
        k0
    }

    /// resid −= K₀ x (one to four coordinates as columns).
    pub(super) fn subtract(&mut self, x: &Mat<f64>, resid: &mut Mat<f64>) {
        self.run(x, resid, false, Kernel::detected());
    }

    /// out = K₀ x.
    pub(super) fn apply(&mut self, x: &Mat<f64>, out: &mut Mat<f64>) {
        self.run(x, out, true, Kernel::detected());
    }

    /// resid −= K₀ x, or with `fresh` out = K₀ x (computed as −(0 − K₀ x)).
    fn run(&mut self, x: &Mat<f64>, out: &mut Mat<f64>, fresh: bool, kernel: Kernel) {
        let n = self.diag.len();
        let k = x.ncols();
        assert!(k <= 4 && out.ncols() == k, "{k} coordinates");
        assert!(
            x.nrows() == n && out.nrows() == n,
            "vectors of another size"
        );
        self.x.resize(n, Row::default());
        gather(x.as_ref(), &self.identity, &mut self.x);
        if fresh {
            self.r.clear();
            self.r.resize(n, Row::default());
        } else {
            self.r.resize(n, Row::default());
            gather(out.as_ref(), &self.identity, &mut self.r);
        }
        let m = Matrix {
            col_ptr: &self.col_ptr,
            rows: &self.rows,
            vals: &self.vals,
            diag: &self.diag,
        };
        #[cfg(target_arch = "x86_64")]
        if kernel.avx2_fma() {
            // SAFETY: a `Kernel` says AVX2 + FMA only where the processor has both
            // (`linalg::simd`); the row indices were checked in `new`, and both row
            // buffers have n rows.
            unsafe { avx2::subtract(m, &self.x, &mut self.r) }
        } else {
            portable::subtract(m, &self.x, &mut self.r)
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = kernel; // off x86-64 only the portable kernel exists
            portable::subtract(m, &self.x, &mut self.r);
        }
        scatter(&self.r, &self.identity, out.as_mut());
        if fresh {
            // out = −(0 − K₀ x): negation is exact, so these are the bits of K₀ x.
            for j in 0..k {
                for v in out.col_mut(j).iter_mut() {
                    *v = -*v;
                }
            }
        }
    }
}

#[derive(Clone, Copy)]
struct Matrix<'a> {
    col_ptr: &'a [usize],
    rows: &'a [u32],
    vals: &'a [f64],
    diag: &'a [f64],
}

mod portable {
    use super::{Matrix, Row};

    /// r −= K₀ x on interleaved rows: column j's entries below the diagonal update the
    /// rows below (K_ij x_j) and sum into row j (K_ji x_i, by symmetry), in two partial
    /// sums.
    pub(super) fn subtract(m: Matrix<'_>, x: &[Row], r: &mut [Row]) {
        for j in 0..x.len() {
            let xj = x[j].0;
            let mut acc = [[0.0f64; 4]; 2];
            let (s, e) = (m.col_ptr[j], m.col_ptr[j + 1]);
            for (q, (&i, &v)) in m.rows[s..e].iter().zip(&m.vals[s..e]).enumerate() {
                let i = i as usize / 4;
                let (xi, a) = (x[i].0, &mut acc[q & 1]);
                let ri = &mut r[i].0;
                for c in 0..4 {
                    ri[c] -= v * xj[c];
                    a[c] += v * xi[c];
                }
            }
            let d = m.diag[j];
            let rj = &mut r[j].0;
            for c in 0..4 {
                rj[c] -= (acc[0][c] + acc[1][c]) + d * xj[c];
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{Matrix, Row};
    use std::arch::x86_64::*;

    /// [`super::portable::subtract`] on 256-bit vectors with fused multiply-adds.
    ///
    /// # Safety
    /// AVX2 and FMA; every row index of `m` below `x.len()` = `r.len()` = `m.diag.len()`.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn subtract(m: Matrix<'_>, x: &[Row], r: &mut [Row]) {
        let n = x.len();
        assert!(r.len() == n && m.diag.len() == n && m.col_ptr.len() == n + 1);
        assert!(m.col_ptr[n] <= m.rows.len() && m.col_ptr[n] <= m.vals.len());
        let (xp, rp) = (x.as_ptr() as *const f64, r.as_mut_ptr() as *mut f64);
        let (ri, vp) = (m.rows.as_ptr(), m.vals.as_ptr());
        // SAFETY: row indices below n (the caller), col_ptr[n] within rows and vals (just
        // checked; col_ptr is non-decreasing by construction); rows 32-byte aligned (`Row`).
        unsafe {
            for j in 0..n {
                let xj = _mm256_load_pd(xp.add(4 * j));
                let (s, e) = (*m.col_ptr.get_unchecked(j), *m.col_ptr.get_unchecked(j + 1));
                let (mut a0, mut a1) = (_mm256_setzero_pd(), _mm256_setzero_pd());
                let mut p = s;
                while p + 2 <= e {
                    let (i0, i1) = (*ri.add(p) as usize, *ri.add(p + 1) as usize);

                    let (v0, v1) = (
                        _mm256_broadcast_sd(&*vp.add(p)),
                        _mm256_broadcast_sd(&*vp.add(p + 1)),
                    );
                    a0 = _mm256_fmadd_pd(v0, _mm256_load_pd(xp.add(i0)), a0);
                    let r0 = rp.add(i0);
                    _mm256_store_pd(r0, _mm256_fnmadd_pd(v0, xj, _mm256_load_pd(r0)));
                    a1 = _mm256_fmadd_pd(v1, _mm256_load_pd(xp.add(i1)), a1);
                    let r1 = rp.add(i1);
                    _mm256_store_pd(r1, _mm256_fnmadd_pd(v1, xj, _mm256_load_pd(r1)));
                    p += 2;
                }
                if p < e {
                    let i0 = *ri.add(p) as usize;
                    let v0 = _mm256_broadcast_sd(&*vp.add(p));
                    a0 = _mm256_fmadd_pd(v0, _mm256_load_pd(xp.add(i0)), a0);
                    let r0 = rp.add(i0);
                    _mm256_store_pd(r0, _mm256_fnmadd_pd(v0, xj, _mm256_load_pd(r0)));
                }
                let d = _mm256_broadcast_sd(m.diag.get_unchecked(j));
                let acc = _mm256_fmadd_pd(d, xj, _mm256_add_pd(a0, a1));
                let rj = rp.add(4 * j);
                _mm256_store_pd(rj, _mm256_sub_pd(_mm256_load_pd(rj), acc));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// A KKT-shaped lower triangle (an SPD-ish block on the first nx unknowns, −δ on the
    /// rest, couplings between them; an empty column and a column without its diagonal)
    /// and the dense K₀ it stands for.
    fn kkt(n: usize, nx: usize, delta: f64) -> (SparseColMat<usize, f64>, Vec<Vec<f64>>) {
        let mut triplets = Vec::new();
        let mut dense = vec![vec![0.0; n]; n];
        for j in 0..n {
            for i in j..n {
                let keep = i == j || (i * 7 + j * 3) % 5 == 0;
                if !keep || j == 3 || (i == j && j == 5) {
                    continue;
                }
                let v = if i == j && j >= nx {
                    -delta
                } else {
                    ((i * 13 + j * 5) as f64 * 0.31).sin() + if i == j { 3.0 } else { 0.0 }
                };
                triplets.push(Triplet::new(i, j, v));
                let v0 = if i == j && j >= nx { 0.0 } else { v };
                dense[i][j] = v0;
                dense[j][i] = v0;
            }
        }
        (
            SparseColMat::try_new_from_triplets(n, n, &triplets).unwrap(),
            dense,
        )
    }

    /// Both kernels against the dense product, subtracting and fresh, for 1 to 3
    /// coordinates (padded lanes must not leak into the result).
    #[test]
    fn the_row_product_is_the_dense_product() {
        let (n, nx, delta) = (37, 29, 1e-3);
        let (a, dense) = kkt(n, nx, delta);
        let mut product = KktProduct::new(&a, nx, delta);
        for kernel in Kernel::all() {
            for k in 1..=3 {
                let x = Mat::from_fn(n, k, |i, c| ((i * 3 + c) as f64 * 0.7).cos());
                let r0 = Mat::from_fn(n, k, |i, c| ((i + 5 * c) as f64 * 0.3).sin());
                for fresh in [false, true] {
                    let mut out = r0.clone();
                    product.run(&x, &mut out, fresh, kernel);
                    for c in 0..k {
                        for i in 0..n {
                            let ax: f64 = (0..n).map(|j| dense[i][j] * x[(j, c)]).sum();
                            let want = if fresh { ax } else { r0[(i, c)] - ax };
                            let err = (out[(i, c)] - want).abs();
                            assert!(err <= 1e-14, "{kernel:?} k {k} {fresh} ({i}, {c}): {err:e}");
                        }
                    }
                }
            }
        }
    }
}
