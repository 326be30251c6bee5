//! What the row-interleaved kernels share (`simplicial_solve`, `supernode_kernels`, the
//! deformation's KKT product): a row of up to four right-hand sides as one 256-bit vector,
//! the gather into rows in elimination order and the scatter back, and the run-time choice
//! between the AVX2 + FMA and the portable version of a kernel.

use faer::{ColMut, ColRef, MatMut, MatRef};
use std::sync::atomic::{AtomicU8, Ordering};

/// One row of up to four right-hand sides (unused lanes zero), aligned for vector loads.
#[derive(Clone, Copy, Default, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct Row(pub [f64; 4]);

/// Which compiled version of a kernel runs: the one compiled with
/// `#[target_feature(enable = "avx2,fma")]` or the portable one (plain Rust for the
/// target's baseline: SSE2 on x86-64, as the release build sets no `target-cpu`). The
/// vector one can only be chosen where the processor has both features (the field is
/// private), which is what makes calling it sound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Kernel {
    avx2_fma: bool,
}

impl Kernel {
    /// The portable kernel (any processor).
    pub(crate) const PORTABLE: Kernel = Kernel { avx2_fma: false };

    /// The fastest kernel this processor runs (detected once per process).
    pub(crate) fn detected() -> Kernel {
        // 0: not detected yet, 1: portable, 2: AVX2 + FMA.
        static CHOICE: AtomicU8 = AtomicU8::new(0);
        match CHOICE.load(Ordering::Relaxed) {
            1 => Kernel::PORTABLE,
            2 => Kernel { avx2_fma: true },
            _ => {
                let avx2_fma = Self::has_avx2_fma();
                CHOICE.store(if avx2_fma { 2 } else { 1 }, Ordering::Relaxed);
                Kernel { avx2_fma }
            }
        }
    }

    fn has_avx2_fma() -> bool {
        #[cfg(target_arch = "x86_64")]
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            return true;
        }
        false
    }

    /// Whether this is the AVX2 + FMA kernel (then the processor has both features).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    pub(crate) fn avx2_fma(self) -> bool {
        self.avx2_fma
    }

    /// Every kernel this processor runs (the portable one first), for tests of both paths.
    #[cfg(test)]
    pub(crate) fn all() -> Vec<Kernel> {
        let mut all = vec![Kernel::PORTABLE];
        if Kernel::detected() != Kernel::PORTABLE {
            all.push(Kernel::detected());
        }
        all
    }
}

/// rows[p] = (b[order[p], 0], …, b[order[p], w − 1], 0, …) for the w ≤ 4 columns of b.
pub(crate) fn gather(b: MatRef<'_, f64>, order: &[usize], rows: &mut [Row]) {
    fn rows_of<const W: usize>(b: MatRef<'_, f64>, order: &[usize], rows: &mut [Row]) {
        let cols: [ColRef<'_, f64>; W] = std::array::from_fn(|c| b.col(c));
        match cols.map(|c| c.try_as_col_major()) {
            // Contiguous columns (every caller's): slices, one pass.
            slices if slices.iter().all(Option::is_some) => {
                let cols = slices.map(|c| c.expect("contiguous").as_slice());
                for (row, &i) in rows.iter_mut().zip(order) {
                    let mut r = [0.0; 4];
                    for c in 0..W {
                        r[c] = cols[c][i];
                    }
                    row.0 = r;
                }
            }
            _ => {
                for (row, &i) in rows.iter_mut().zip(order) {
                    row.0 = std::array::from_fn(|c| if c < W { cols[c][i] } else { 0.0 });
                }
            }
        }
    }
    match b.ncols() {
        1 => rows_of::<1>(b, order, rows),
        2 => rows_of::<2>(b, order, rows),
        3 => rows_of::<3>(b, order, rows),
        4 => rows_of::<4>(b, order, rows),
        w => unreachable!("a group of {w} columns"),
    }
}

/// x[order[p], c] = rows[p][c], the inverse of [`gather`].
pub(crate) fn scatter(rows: &[Row], order: &[usize], x: MatMut<'_, f64>) {
    fn cols_of<const W: usize>(rows: &[Row], order: &[usize], x: MatMut<'_, f64>) {
        let mut it = x.col_iter_mut();
        let mut cols: [ColMut<'_, f64>; W] = std::array::from_fn(|_| it.next().expect("W columns"));
        if cols.iter().all(|c| c.as_ref().try_as_col_major().is_some()) {
            let cols = cols.map(|c| c.try_as_col_major_mut().expect("contiguous").as_slice_mut());
            for (row, &i) in rows.iter().zip(order) {
                for c in 0..W {
                    cols[c][i] = row.0[c];
                }
            }
        } else {
            for (row, &i) in rows.iter().zip(order) {
                for (c, col) in cols.iter_mut().enumerate() {
                    col[i] = row.0[c];
                }
            }
        }
    }
    match x.ncols() {
        1 => cols_of::<1>(rows, order, x),
        2 => cols_of::<2>(rows, order, x),
        3 => cols_of::<3>(rows, order, x),
        4 => cols_of::<4>(rows, order, x),
        w => unreachable!("a group of {w} columns"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vector kernel is chosen exactly where the processor has AVX2 and FMA (on this
    /// project's x86-64 machines: chosen), and the choice is the same on every call.
    #[test]
    fn the_vector_kernel_is_chosen_where_the_processor_has_it() {
        #[cfg(target_arch = "x86_64")]
        let has = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
        #[cfg(not(target_arch = "x86_64"))]
        let has = false;
        assert_eq!(Kernel::detected().avx2_fma(), has);
        assert_eq!(Kernel::detected(), Kernel::detected());
        assert!(!Kernel::PORTABLE.avx2_fma());
        assert_eq!(Kernel::all().len(), if has { 2 } else { 1 });
    }
}
