//! The kernels of the supernodal triangular solves (`tree_solve`): the forward step
//! (L y = b, then y ← D⁻¹y) and the backward step (Lᵀ x = y) of one supernode, for W
//! right-hand sides stored side by side in rows ([`Row`]).
//!
//! Why our own: faer's supernodal solve calls a dense triangular solve and a matrix product
//! per supernode (whose packing reads the block once more), and the default build targets
//! baseline x86-64 (SSE2, no FMA), so loops of ours compile without 256-bit vectors. Here
//! each supernode is read once per step, the three coordinates of a row (padded to four)
//! are one 256-bit vector, four columns of L share one pass over the pattern rows, the
//! backward sums run in several partial sums (not one chain of dependent additions), and a
//! version compiled for AVX2 with fused multiply-adds is chosen at run time where the CPU
//! has them ([`Kernel::detected`]; the portable version is the same loops with a product
//! and a sum). The two versions round differently (fused or not), so results differ between
//! them in the last bits; each is deterministic and does not depend on the thread count.
//! Measured in docs/performance.md ("SIMD rows for the supernodal solve").

use faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef;

/// One row of W right-hand sides side by side (W = 1, 2 or 4; x, y and z are padded to
/// four): each entry of L then updates a whole row with one vector multiply-add instead of
/// W scalar ones in W separate columns.
pub(crate) type Row<const W: usize> = [f64; W];

/// Which compiled version of the kernels runs: one built for AVX2 with fused multiply-adds
/// (chosen at run time where the CPU has them; the default build targets baseline x86-64,
/// i.e. SSE2 without FMA), or the portable one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kernel {
    Avx2Fma,
    Portable,
}

impl Kernel {
    /// The fastest kernel this CPU runs (detected once).
    pub fn detected() -> Kernel {
        static KERNEL: std::sync::OnceLock<Kernel> = std::sync::OnceLock::new();
        *KERNEL.get_or_init(|| {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Kernel::Avx2Fma;
            }
            Kernel::Portable
        })
    }
}

/// The multiply-add of a kernel: fused (one rounding, one instruction) in the AVX2 build,
/// a product and a sum in the portable one (`f64::mul_add` without hardware FMA is a
/// library call).
trait MulAdd {
    /// Whether this is the fused (AVX2/FMA) variant.
    const FUSED: bool;
    fn mul_add(a: f64, b: f64, c: f64) -> f64;
}
struct Fused;
struct Plain;
impl MulAdd for Fused {
    const FUSED: bool = true;
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}
impl MulAdd for Plain {
    const FUSED: bool = false;
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }
}

/// y ← y + l x, row-wise.
#[inline(always)]
fn add_scaled<const W: usize, M: MulAdd>(y: &mut Row<W>, l: f64, x: &Row<W>) {
    for i in 0..W {
        y[i] = M::mul_add(l, x[i], y[i]);
    }
}

/// y ← y − l x, row-wise.
#[inline(always)]
fn sub_scaled<const W: usize, M: MulAdd>(y: &mut Row<W>, l: f64, x: &Row<W>) {
    for i in 0..W {
        y[i] = M::mul_add(-l, x[i], y[i]);
    }
}

/// Rows of the right-hand sides, shared by the two threads of a solve: each thread
/// writes only the rows of its own subtrees and reads those and T's, which no thread
/// writes meanwhile (module docs), so no row is written by one thread while another
/// accesses it.
#[derive(Clone, Copy)]
pub(crate) struct Rows<const W: usize> {
    pub ptr: *mut Row<W>,
}
// SAFETY: see the type's comment.
unsafe impl<const W: usize> Send for Rows<W> {}
unsafe impl<const W: usize> Sync for Rows<W> {}

impl<const W: usize> Rows<W> {
    /// Rows start..start + len.
    ///
    /// SAFETY: the caller's thread owns these rows (see the type) and holds no other view of
    /// them.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn rows(&self, start: usize, len: usize) -> &mut [Row<W>] {
        unsafe { std::slice::from_raw_parts_mut(self.ptr.add(start), len) }
    }

    /// SAFETY: as `rows`, for one row.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn row(&self, i: usize) -> &mut Row<W> {
        unsafe { &mut *self.ptr.add(i) }
    }
}

/// Forward steps of `nodes` in order (`split` and `top_pos` empty: every pattern row is
/// updated in place, for one thread).
#[allow(clippy::too_many_arguments)]
pub(crate) fn forward<const W: usize>(
    kernel: Kernel,
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    split: &[usize],
    top_pos: &[usize],
    tmp: &mut [Row<W>],
    acc: &mut [Row<W>],
) {
    match kernel {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Kernel::Avx2Fma` is only chosen where the CPU has AVX2 and FMA.
        Kernel::Avx2Fma => unsafe { forward_avx2(factor, x, nodes, split, top_pos, tmp, acc) },
        _ => forward_with::<W, Plain>(factor, x, nodes, split, top_pos, tmp, acc),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
unsafe fn forward_avx2<const W: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    split: &[usize],
    top_pos: &[usize],
    tmp: &mut [Row<W>],
    acc: &mut [Row<W>],
) {
    forward_with::<W, Fused>(factor, x, nodes, split, top_pos, tmp, acc)
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn forward_with<const W: usize, M: MulAdd>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    split: &[usize],
    top_pos: &[usize],
    tmp: &mut [Row<W>],
    acc: &mut [Row<W>],
) {
    for &s in nodes {
        let cut = split.get(s).copied().unwrap_or(usize::MAX);
        #[cfg(target_arch = "x86_64")]
        if M::FUSED && W == 4 {
            // SAFETY: the fused variant runs only in the AVX2/FMA build (`forward_avx2`);
            // W == 4, so the casts are identities.
            unsafe {
                avx2::forward_node(
                    factor,
                    Rows::<4> { ptr: x.ptr.cast() },
                    s,
                    cut,
                    top_pos,
                    std::slice::from_raw_parts_mut(tmp.as_mut_ptr().cast(), tmp.len()),
                    std::slice::from_raw_parts_mut(acc.as_mut_ptr().cast(), acc.len()),
                )
            };
            continue;
        }
        forward_node::<W, M>(factor, x, s, cut, top_pos, tmp, acc);
    }
}

/// Backward steps of `nodes`, last first.
pub(crate) fn backward<const W: usize>(
    kernel: Kernel,
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    tmp: &mut [Row<W>],
) {
    match kernel {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Kernel::Avx2Fma` is only chosen where the CPU has AVX2 and FMA.
        Kernel::Avx2Fma => unsafe { backward_avx2(factor, x, nodes, tmp) },
        _ => backward_with::<W, Plain>(factor, x, nodes, tmp),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn backward_avx2<const W: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    tmp: &mut [Row<W>],
) {
    backward_with::<W, Fused>(factor, x, nodes, tmp)
}

#[inline(always)]
fn backward_with<const W: usize, M: MulAdd>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    nodes: &[usize],
    tmp: &mut [Row<W>],
) {
    for &s in nodes.iter().rev() {
        #[cfg(target_arch = "x86_64")]
        if M::FUSED && W == 4 {
            // SAFETY: as in `forward_with`.
            unsafe {
                avx2::backward_node(
                    factor,
                    Rows::<4> { ptr: x.ptr.cast() },
                    s,
                    std::slice::from_raw_parts_mut(tmp.as_mut_ptr().cast(), tmp.len()),
                )
            };
            continue;
        }
        backward_node::<W, M>(factor, x, s, tmp);
    }
}

/// Supernode s: its first column, its width, its row pattern (below the diagonal block)
/// and its values, column-major with leading dimension width + pattern length.
#[inline(always)]
fn node(factor: SupernodalLdltRef<'_, usize, f64>, s: usize) -> (usize, usize, &[usize], &[f64]) {
    let sym = factor.symbolic();
    let (start, end) = (sym.supernode_begin()[s], sym.supernode_end()[s]);
    let pattern = sym.supernode(s).pattern();
    let vals = &factor.values()[sym.col_ptr_for_val()[s]..sym.col_ptr_for_val()[s + 1]];
    (start, end - start, pattern, vals)
}

/// Forward step of supernode s in one pass over its values (faer's solve instead calls a
/// triangular solve and a matrix product, whose packing reads the block once more): columns
/// two at a time, x_c final when its column is reached; the rows below it in the diagonal
/// block are updated in x, the pattern rows in `tmp` (one read and write of a `tmp` row per
/// two entries of L), which is then scattered (rows from `split` on, T's, into `acc`,
/// indexed by `top_pos`). Then y_s ← D_s⁻¹ y_s, which no later forward step reads.
#[inline(always)]
fn forward_node<const W: usize, M: MulAdd>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    s: usize,
    split: usize,
    top_pos: &[usize],
    tmp: &mut [Row<W>],
    acc: &mut [Row<W>],
) {
    let (start, size, pattern, vals) = node(factor, s);
    let np = pattern.len();
    let ld = size + np;
    let tmp = &mut tmp[..np];
    tmp.fill([0.0; W]);
    // SAFETY: supernode s's own rows belong to the calling thread (Rows).
    let xs = unsafe { x.rows(start, size) };
    let mut c = 0;
    while c + 1 < size {
        let (col0, col1) = (
            &vals[c * ld..(c + 1) * ld],
            &vals[(c + 1) * ld..(c + 2) * ld],
        );
        let x0 = xs[c];
        for r in c + 1..size {
            sub_scaled::<W, M>(&mut xs[r], col0[r], &x0);
        }
        let x1 = xs[c + 1];
        for r in c + 2..size {
            sub_scaled::<W, M>(&mut xs[r], col1[r], &x1);
        }
        for ((t, &l0), &l1) in tmp.iter_mut().zip(&col0[size..]).zip(&col1[size..]) {
            add_scaled::<W, M>(t, l0, &x0);
            add_scaled::<W, M>(t, l1, &x1);
        }
        c += 2;
    }
    if c < size {
        let col = &vals[c * ld..(c + 1) * ld];
        let xc = xs[c];
        for r in c + 1..size {
            sub_scaled::<W, M>(&mut xs[r], col[r], &xc);
        }
        for (t, &l) in tmp.iter_mut().zip(&col[size..]) {
            add_scaled::<W, M>(t, l, &xc);
        }
    }
    for (c, xc) in xs.iter_mut().enumerate() {
        let d_inv = vals[c * ld + c].recip();
        for v in xc.iter_mut() {
            *v *= d_inv;
        }
    }
    let cut = split.min(np);
    for (t, &i) in tmp[..cut].iter().zip(&pattern[..cut]) {
        // SAFETY: rows before `cut` are in the calling thread's subtree (or, for T's
        // nodes and the one-thread solve, `split` is MAX and one thread runs).
        let xi = unsafe { x.row(i) };
        for k in 0..W {
            xi[k] -= t[k];
        }
    }
    for (t, &i) in tmp[cut..].iter().zip(&pattern[cut..]) {
        let a = &mut acc[top_pos[i]];
        for k in 0..W {
            a[k] += t[k];
        }
    }
}

/// Backward step of supernode s in one pass over its values: columns two at a time from
/// the last, x_c ← x_c − Σ_{r>c} L_rc x_r over the pattern rows (gathered first; both
/// columns' sums from one read of each gathered row, two partial sums each, so the sums are
/// not one chain of dependent additions) and the diagonal block (rows already final).
#[inline(always)]
fn backward_node<const W: usize, M: MulAdd>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Rows<W>,
    s: usize,
    tmp: &mut [Row<W>],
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
    let mut c = size;
    while c >= 2 {
        let (a, b) = (c - 1, c - 2);
        let (col_a, col_b) = (&vals[a * ld..(a + 1) * ld], &vals[b * ld..(b + 1) * ld]);
        let (pa, pb) = (&col_a[size..], &col_b[size..]);
        let mut sums = [[0.0; W]; 4];
        let pairs = np / 2;
        for k in 0..pairs {
            let (t0, t1) = (&tmp[2 * k], &tmp[2 * k + 1]);
            add_scaled::<W, M>(&mut sums[0], pa[2 * k], t0);
            add_scaled::<W, M>(&mut sums[1], pa[2 * k + 1], t1);
            add_scaled::<W, M>(&mut sums[2], pb[2 * k], t0);
            add_scaled::<W, M>(&mut sums[3], pb[2 * k + 1], t1);
        }
        if np % 2 == 1 {
            add_scaled::<W, M>(&mut sums[0], pa[np - 1], &tmp[np - 1]);
            add_scaled::<W, M>(&mut sums[2], pb[np - 1], &tmp[np - 1]);
        }
        let mut sum_a = sums[0];
        for k in 0..W {
            sum_a[k] += sums[1][k];
        }
        for r in a + 1..size {
            add_scaled::<W, M>(&mut sum_a, col_a[r], &xs[r]);
        }
        for k in 0..W {
            xs[a][k] -= sum_a[k];
        }
        let mut sum_b = sums[2];
        for k in 0..W {
            sum_b[k] += sums[3][k];
        }
        for r in b + 1..size {
            add_scaled::<W, M>(&mut sum_b, col_b[r], &xs[r]);
        }
        for k in 0..W {
            xs[b][k] -= sum_b[k];
        }
        c -= 2;
    }
    if c == 1 {
        let col = &vals[..ld];
        let p = &col[size..];
        let mut sums = [[0.0; W]; 2];
        for k in 0..np / 2 {
            add_scaled::<W, M>(&mut sums[0], p[2 * k], &tmp[2 * k]);
            add_scaled::<W, M>(&mut sums[1], p[2 * k + 1], &tmp[2 * k + 1]);
        }
        if np % 2 == 1 {
            add_scaled::<W, M>(&mut sums[0], p[np - 1], &tmp[np - 1]);
        }
        let mut sum = sums[0];
        for k in 0..W {
            sum[k] += sums[1][k];
        }
        for r in 1..size {
            add_scaled::<W, M>(&mut sum, col[r], &xs[r]);
        }
        for k in 0..W {
            xs[0][k] -= sum[k];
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
    fn ld(p: &Row<4>) -> __m256d {
        // SAFETY: a row is four contiguous f64.
        unsafe { _mm256_loadu_pd(p.as_ptr()) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn st(p: &mut Row<4>, v: __m256d) {
        // SAFETY: as `ld`.
        unsafe { _mm256_storeu_pd(p.as_mut_ptr(), v) }
    }
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn bc(v: f64) -> __m256d {
        _mm256_set1_pd(v)
    }

    /// See `forward_node`: the same arithmetic in another order.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn forward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows<4>,
        s: usize,
        split: usize,
        top_pos: &[usize],
        tmp: &mut [Row<4>],
        acc: &mut [Row<4>],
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
                tmp.fill([0.0; 4]);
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

    /// See `backward_node`: four columns per pass over the gathered pattern rows, two
    /// partial sums per column.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn backward_node(
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: Rows<4>,
        s: usize,
        tmp: &mut [Row<4>],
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
