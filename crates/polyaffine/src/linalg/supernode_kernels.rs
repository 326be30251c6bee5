//! The kernels of the supernodal triangular solves (`tree_solve`): the forward step
//! (L y = b, then y ← D⁻¹y) and the backward step (Lᵀ x = y) of one supernode, for up to
//! four right-hand sides side by side in rows (`simd::Row`).
//!
//! Why our own: faer's supernodal solve calls a dense triangular solve and a matrix product
//! per supernode (whose packing reads the block once more), and the default build targets
//! baseline x86-64 (SSE2, no FMA), so loops of ours compile without 256-bit vectors. Here
//! each supernode is read once per step, the three coordinates of a row (padded to four)
//! are one 256-bit vector, four columns of L share one pass over the pattern rows, the
//! backward sums run in several partial sums (not one chain of dependent additions), and a
//! version written with AVX2/FMA intrinsics is chosen at run time where the CPU has them
//! (`simd::Kernel`; the portable version is the same arithmetic in plain loops, a product
//! and a sum for each fused multiply-add). The two versions round differently (fused or not), so results differ between
//! them in the last bits; each is deterministic and does not depend on the thread count.
//! Measured in docs/performance.md ("SIMD rows for the supernodal solve").

use super::simd::{Kernel, Row};
use faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef;

/// Rows of the right-hand sides, shared by the two threads of a solve: each thread
/// writes only the rows of its own subtrees and reads those and T's, which no thread
/// writes meanwhile (`tree_solve`'s module docs), so no row is written by one thread while
/// another accesses it.
#[derive(Clone, Copy)]
pub(crate) struct Rows {
    pub ptr: *mut Row,
}
// SAFETY: see the type's comment.
unsafe impl Send for Rows {}
unsafe impl Sync for Rows {}

impl Rows {
    /// Rows start..start + len.
    ///
    /// SAFETY: the caller's thread owns these rows (see the type) and holds no other view of
    /// them.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn rows(&self, start: usize, len: usize) -> &mut [Row] {
        unsafe { std::slice::from_raw_parts_mut(self.ptr.add(start), len) }
    }

    /// SAFETY: as `rows`, for one row.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn row(&self, i: usize) -> &mut Row {
        unsafe { &mut *self.ptr.add(i) }
    }
}

/// Forward steps of `nodes` in order. `split[s]`: where supernode s's pattern reaches the
/// rows of T, whose updates go to `acc` (indexed by `top_pos`); empty `split` (T's nodes,
/// the one-thread solve): every pattern row is updated in place.
#[allow(clippy::too_many_arguments)]
pub(crate) fn forward(
    kernel: Kernel,
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows,
    nodes: &[usize],
    split: &[usize],
    top_pos: &[usize],
    tmp: &mut [Row],
    acc: &mut [Row],
) {
    for &s in nodes {
        let cut = split.get(s).copied().unwrap_or(usize::MAX);
        #[cfg(target_arch = "x86_64")]
        if kernel.avx2_fma() {
            // SAFETY: a `Kernel` says AVX2 + FMA only where the processor has both (`simd`).
            unsafe { avx2::forward_node(factor, x, s, cut, top_pos, tmp, acc) };
            continue;
        }
        let _ = kernel;
        portable::forward_node(factor, x, s, cut, top_pos, tmp, acc);
    }
}

/// Backward steps of `nodes`, last first.
pub(crate) fn backward(
    kernel: Kernel,
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows,
    nodes: &[usize],
    tmp: &mut [Row],
) {
    for &s in nodes.iter().rev() {
        #[cfg(target_arch = "x86_64")]
        if kernel.avx2_fma() {
            // SAFETY: as in `forward`.
            unsafe { avx2::backward_node(factor, x, s, tmp) };
            continue;
        }
        let _ = kernel;
        portable::backward_node(factor, x, s, tmp);
    }
}

/// Supernode s: its first column, its width, its row pattern (below the diagonal block)
/// and its values, column-major with leading dimension width + pattern length (faer's
/// layout: the full square diagonal block, D on its diagonal and L's unit-lower part below
/// it, then the pattern rows).
#[inline(always)]
fn node(factor: SupernodalLdltRef<'_, usize, f64>, s: usize) -> (usize, usize, &[usize], &[f64]) {
    let sym = factor.symbolic();
    let (start, end) = (sym.supernode_begin()[s], sym.supernode_end()[s]);
    let pattern = sym.supernode(s).pattern();
    let vals = &factor.values()[sym.col_ptr_for_val()[s]..sym.col_ptr_for_val()[s + 1]];
    (start, end - start, pattern, vals)
}

/// The kernels in plain Rust (any processor).
mod portable {
    use super::{Row, Rows, node};
    use faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef;

    /// y ← y + l x.
    #[inline(always)]
    fn add_scaled(y: &mut Row, l: f64, x: &Row) {
        for i in 0..4 {
            y.0[i] += l * x.0[i];
        }
    }

    /// Forward step of supernode s in one pass over its values (faer's solve instead calls
    /// a triangular solve and a matrix product, whose packing reads the block once more):
    /// for each column c in turn x_c is final; the rows below it in the diagonal block are
    /// updated in x, the pattern rows in `tmp`, which is then scattered (rows from `split`
    /// on, T's, into `acc`). Then y_s ← D_s⁻¹ y_s, which no later forward step reads.
    pub(super) fn forward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows,
        s: usize,
        split: usize,
        top_pos: &[usize],
        tmp: &mut [Row],
        acc: &mut [Row],
    ) {
        let (start, size, pattern, vals) = node(factor, s);
        let np = pattern.len();
        let ld = size + np;
        let tmp = &mut tmp[..np];
        tmp.fill(Row::default());
        // SAFETY: supernode s's own rows belong to the calling thread (Rows).
        let xs = unsafe { x.rows(start, size) };
        for c in 0..size {
            let col = &vals[c * ld..(c + 1) * ld];
            let xc = xs[c];
            for r in c + 1..size {
                add_scaled(&mut xs[r], -col[r], &xc);
            }
            for (t, &l) in tmp.iter_mut().zip(&col[size..]) {
                add_scaled(t, l, &xc);
            }
        }
        for (c, xc) in xs.iter_mut().enumerate() {
            let d_inv = vals[c * ld + c].recip();
            for v in xc.0.iter_mut() {
                *v *= d_inv;
            }
        }
        let cut = split.min(np);
        for (t, &i) in tmp[..cut].iter().zip(&pattern[..cut]) {
            // SAFETY: rows before `cut` are in the calling thread's subtree (or `split` is
            // MAX and one thread runs).
            let xi = unsafe { x.row(i) };
            add_scaled(xi, -1.0, t);
        }
        for (t, &i) in tmp[cut..].iter().zip(&pattern[cut..]) {
            add_scaled(&mut acc[top_pos[i]], 1.0, t);
        }
    }

    /// Backward step of supernode s in one pass over its values: for each column c from the
    /// last, x_c ← x_c − Σ_{r>c} L_rc x_r over the pattern rows (gathered first, two
    /// partial sums: not one chain of dependent additions) and the diagonal block (rows
    /// already final).
    pub(super) fn backward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows,
        s: usize,
        tmp: &mut [Row],
    ) {
        let (start, size, pattern, vals) = node(factor, s);
        let np = pattern.len();
        let ld = size + np;
        let tmp = &mut tmp[..np];
        for (t, &i) in tmp.iter_mut().zip(pattern) {
            // SAFETY: reads of ancestors' rows, which no thread writes in this phase.
            *t = unsafe { *x.row(i) };
        }
        let tmp = &*tmp;
        // SAFETY: supernode s's own rows belong to the calling thread.
        let xs = unsafe { x.rows(start, size) };
        for c in (0..size).rev() {
            let col = &vals[c * ld..(c + 1) * ld];
            let p = &col[size..];
            let mut sums = [Row::default(); 2];
            for k in 0..np / 2 {
                add_scaled(&mut sums[0], p[2 * k], &tmp[2 * k]);
                add_scaled(&mut sums[1], p[2 * k + 1], &tmp[2 * k + 1]);
            }
            if np % 2 == 1 {
                add_scaled(&mut sums[0], p[np - 1], &tmp[np - 1]);
            }
            let mut sum = sums[0];
            add_scaled(&mut sum, 1.0, &sums[1]);
            for r in c + 1..size {
                add_scaled(&mut sum, col[r], &xs[r]);
            }
            add_scaled(&mut xs[c], -1.0, &sum);
        }
    }
}

/// The forward and backward steps of one supernode for four right-hand sides side by side,
/// written with AVX2/FMA intrinsics: one 256-bit row per entry of L, four columns of L per
/// pass over the pattern rows (left to itself the compiler vectorizes across rows, with
/// shuffles).
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{Row, Rows, node};
    use faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef;
    use std::arch::x86_64::*;

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn ld(p: &Row) -> __m256d {
        // SAFETY: a row is four contiguous f64, 32-byte aligned.
        unsafe { _mm256_load_pd(p.0.as_ptr()) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn st(p: &mut Row, v: __m256d) {
        // SAFETY: as `ld`.
        unsafe { _mm256_store_pd(p.0.as_mut_ptr(), v) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn bc(v: f64) -> __m256d {
        _mm256_set1_pd(v)
    }

    /// See `portable::forward_node`: the same arithmetic, four columns of L per pass over
    /// the pattern rows.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn forward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows,
        s: usize,
        split: usize,
        top_pos: &[usize],
        tmp: &mut [Row],
        acc: &mut [Row],
    ) {
        let (start, size, pattern, vals) = node(factor, s);
        let np = pattern.len();
        let ld_ = size + np;
        let tmp = &mut tmp[..np];
        // SAFETY (whole body): rows as in `super::forward_node`; loads and stores stay in
        // the slices' bounds (indices below their lengths).
        unsafe {
            let xs = x.rows(start, size);
            let mut c = 0;
            let mut first = true;
            while c < size {
                let w = (size - c).min(4);
                let mut xv = [_mm256_setzero_pd(); 4];
                for k in 0..w {
                    let col = &vals[(c + k) * ld_..(c + k + 1) * ld_];
                    xv[k] = ld(&xs[c + k]);
                    for r in c + k + 1..size {
                        let v = _mm256_fnmadd_pd(bc(col[r]), xv[k], ld(&xs[r]));
                        st(&mut xs[r], v);
                    }
                }
                let p = |k: usize| &vals[(c + k) * ld_ + size..(c + k + 1) * ld_];
                match w {
                    4 => {
                        let (p0, p1, p2, p3) = (p(0), p(1), p(2), p(3));
                        for i in 0..np {
                            let mut t = if first {
                                _mm256_setzero_pd()
                            } else {
                                ld(&tmp[i])
                            };
                            t = _mm256_fmadd_pd(bc(p0[i]), xv[0], t);
                            t = _mm256_fmadd_pd(bc(p1[i]), xv[1], t);
                            t = _mm256_fmadd_pd(bc(p2[i]), xv[2], t);
                            t = _mm256_fmadd_pd(bc(p3[i]), xv[3], t);
                            st(&mut tmp[i], t);
                        }
                    }
                    _ => {
                        for i in 0..np {
                            let mut t = if first {
                                _mm256_setzero_pd()
                            } else {
                                ld(&tmp[i])
                            };
                            for (k, &xk) in xv.iter().enumerate().take(w) {
                                t = _mm256_fmadd_pd(bc(p(k)[i]), xk, t);
                            }
                            st(&mut tmp[i], t);
                        }
                    }
                }
                first = false;
                c += w;
            }
            if first {
                tmp.fill(Row::default());
            }
            for (c, xc) in xs.iter_mut().enumerate() {
                let d_inv = bc(vals[c * ld_ + c].recip());
                st(xc, _mm256_mul_pd(ld(xc), d_inv));
            }
            let cut = split.min(np);
            for (t, &i) in tmp[..cut].iter().zip(&pattern[..cut]) {
                let xi = x.row(i);
                st(xi, _mm256_sub_pd(ld(xi), ld(t)));
            }
            for (t, &i) in tmp[cut..].iter().zip(&pattern[cut..]) {
                let a = &mut acc[top_pos[i]];
                st(a, _mm256_add_pd(ld(a), ld(t)));
            }
        }
    }

    /// See `portable::backward_node`: four columns per pass over the gathered pattern rows, two
    /// partial sums per column.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn backward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows,
        s: usize,
        tmp: &mut [Row],
    ) {
        let (start, size, pattern, vals) = node(factor, s);
        let np = pattern.len();
        let ld_ = size + np;
        let tmp = &mut tmp[..np];
        // SAFETY (whole body): as `super::backward_node`; indices within the slices.
        unsafe {
            for (t, &i) in tmp.iter_mut().zip(pattern) {
                *t = *x.row(i);
            }
            let tmp = &*tmp;
            let xs = x.rows(start, size);
            let mut c = size;
            while c > 0 {
                let w = c.min(4);
                let lo = c - w;
                // Columns lo..c: pattern sums.
                let p = |k: usize| &vals[(lo + k) * ld_ + size..(lo + k + 1) * ld_];
                let mut sums = [_mm256_setzero_pd(); 4];
                if w == 4 {
                    let (p0, p1, p2, p3) = (p(0), p(1), p(2), p(3));
                    let mut odd = [_mm256_setzero_pd(); 4];
                    let pairs = np / 2;
                    for j in 0..pairs {
                        let (i0, i1) = (2 * j, 2 * j + 1);
                        let (t0, t1) = (ld(&tmp[i0]), ld(&tmp[i1]));
                        sums[0] = _mm256_fmadd_pd(bc(p0[i0]), t0, sums[0]);
                        sums[1] = _mm256_fmadd_pd(bc(p1[i0]), t0, sums[1]);
                        sums[2] = _mm256_fmadd_pd(bc(p2[i0]), t0, sums[2]);
                        sums[3] = _mm256_fmadd_pd(bc(p3[i0]), t0, sums[3]);
                        odd[0] = _mm256_fmadd_pd(bc(p0[i1]), t1, odd[0]);
                        odd[1] = _mm256_fmadd_pd(bc(p1[i1]), t1, odd[1]);
                        odd[2] = _mm256_fmadd_pd(bc(p2[i1]), t1, odd[2]);
                        odd[3] = _mm256_fmadd_pd(bc(p3[i1]), t1, odd[3]);
                    }
                    if np % 2 == 1 {
                        let t = ld(&tmp[np - 1]);
                        sums[0] = _mm256_fmadd_pd(bc(p0[np - 1]), t, sums[0]);
                        sums[1] = _mm256_fmadd_pd(bc(p1[np - 1]), t, sums[1]);
                        sums[2] = _mm256_fmadd_pd(bc(p2[np - 1]), t, sums[2]);
                        sums[3] = _mm256_fmadd_pd(bc(p3[np - 1]), t, sums[3]);
                    }
                    for k in 0..4 {
                        sums[k] = _mm256_add_pd(sums[k], odd[k]);
                    }
                } else {
                    for i in 0..np {
                        let t = ld(&tmp[i]);
                        for (k, sum) in sums.iter_mut().enumerate().take(w) {
                            *sum = _mm256_fmadd_pd(bc(p(k)[i]), t, *sum);
                        }
                    }
                }
                // The diagonal block, last column first (each x_r final when read).
                for k in (0..w).rev() {
                    let col = lo + k;
                    let vcol = &vals[col * ld_..col * ld_ + size];
                    // Four partial sums (an FMA's latency is four of its issue slots).
                    let mut part = [
                        sums[k],
                        _mm256_setzero_pd(),
                        _mm256_setzero_pd(),
                        _mm256_setzero_pd(),
                    ];
                    let mut r = col + 1;
                    while r + 4 <= size {
                        for (q, p) in part.iter_mut().enumerate() {
                            *p = _mm256_fmadd_pd(bc(vcol[r + q]), ld(&xs[r + q]), *p);
                        }
                        r += 4;
                    }
                    while r < size {
                        part[0] = _mm256_fmadd_pd(bc(vcol[r]), ld(&xs[r]), part[0]);
                        r += 1;
                    }
                    let sum = _mm256_add_pd(
                        _mm256_add_pd(part[0], part[1]),
                        _mm256_add_pd(part[2], part[3]),
                    );
                    let v = _mm256_sub_pd(ld(&xs[col]), sum);
                    st(&mut xs[col], v);
                }
                c = lo;
            }
        }
    }
}
