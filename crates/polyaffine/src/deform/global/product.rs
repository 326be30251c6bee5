//! The KKT product of the refinement, K₀ x for the three coordinates at once.

use faer::Mat;
use faer::sparse::SparseColMat;

/// resid −= K₀ x, with K₀ the unregularized KKT matrix: `kkt` less its −δ multiplier block
/// (the rows from `nx` on).
pub(super) fn subtract_product(
    kkt: &SparseColMat<usize, f64>,
    nx: usize,
    delta: f64,
    x: &Mat<f64>,
    resid: &mut Mat<f64>,
) {
    match x.ncols() {
        1 => subtract_kkt_product::<1>(kkt, nx, delta, x, resid),
        2 => subtract_kkt_product::<2>(kkt, nx, delta, x, resid),
        3 => subtract_kkt_product::<3>(kkt, nx, delta, x, resid),
        k => unreachable!("{k} coordinates"),
    }
}

/// resid −= K₀ x for the K columns at once, so the stored lower triangle is read once
/// per product rather than once per coordinate.
fn subtract_kkt_product<const K: usize>(
    kkt: &SparseColMat<usize, f64>,
    nx: usize,
    delta: f64,
    x: &Mat<f64>,
    resid: &mut Mat<f64>,
) {
    let a = kkt.as_ref();
    let col_ptr = a.symbolic().col_ptr();
    let row_idx = a.symbolic().row_idx();
    let val = a.val();
    let n = a.ncols();
    let x: [&[f64]; K] =
        std::array::from_fn(|c| x.col(c).try_as_col_major().expect("contiguous").as_slice());
    let mut cols = resid.col_iter_mut();
    let r: [&mut [f64]; K] = std::array::from_fn(|_| {
        cols.next()
            .expect("one column per coordinate")
            .try_as_col_major_mut()
            .expect("contiguous")
            .as_slice_mut()
    });
    for j in 0..n {
        let xj: [f64; K] = std::array::from_fn(|c| x[c][j]);
        let mut acc = [0.0; K];
        for p in col_ptr[j]..col_ptr[j + 1] {
            let (i, v) = (row_idx[p], val[p]);
            for c in 0..K {
                r[c][i] -= v * xj[c];
                acc[c] += v * x[c][i];
            }
        }
        // The diagonal entry was counted twice above.
        let d = diag_of(col_ptr, row_idx, val, j);
        for c in 0..K {
            r[c][j] -= acc[c] - d * xj[c];
        }
    }
    // Undo the −δ regularization on the multiplier block.
    for c in 0..K {
        for i in nx..n {
            r[c][i] -= delta * x[c][i];
        }
    }
}

/// The stored diagonal entry of column j of a lower-triangular CSC matrix (rows sorted, so
/// it is the first entry when present).
#[inline]
fn diag_of(col_ptr: &[usize], row_idx: &[usize], val: &[f64], j: usize) -> f64 {
    let p = col_ptr[j];
    if p < col_ptr[j + 1] && row_idx[p] == j {
        val[p]
    } else {
        0.0
    }
}
