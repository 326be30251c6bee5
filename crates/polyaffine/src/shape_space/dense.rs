//! Small dense helpers shared by the basis, the trivial fields and both eigensolvers.

use crate::error::{Error, Result};
use faer::{Mat, MatRef, Par};

/// Orthonormal basis of the range of `a` (rank cut `rel` × largest singular value).
pub(super) fn range_basis(a: MatRef<'_, f64>, rel: f64) -> Result<Mat<f64>> {
    if a.ncols() == 0 {
        return Ok(Mat::zeros(a.nrows(), 0));
    }
    let svd = a
        .thin_svd()
        .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?;
    let s = svd.S().column_vector();
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    let r = (0..s.nrows()).filter(|&i| s[i] > rel * smax).count();
    Ok(svd.U().subcols(0, r).to_owned())
}

/// An orthonormal basis of the orthogonal complement of range(t) and the rank of t.
pub(super) fn complement(t: MatRef<'_, f64>) -> Result<(Mat<f64>, usize)> {
    let n = t.nrows();
    if t.ncols() == 0 {
        return Ok((Mat::identity(n, n), 0));
    }
    let svd = t
        .svd()
        .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?;
    let s = svd.S().column_vector();
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    let r = (0..s.nrows()).filter(|&i| s[i] > 1e-8 * smax).count();
    Ok((svd.U().subcols(r, n - r).to_owned(), r))
}

/// Threads only pay off for large products on this 2-core machine; small ones run
/// sequentially (thread hand-off cost more than the product itself).
pub(super) fn par_for(size: usize) -> Par {
    if size > 400_000_000 {
        Par::rayon(0)
    } else {
        Par::Seq
    }
}

pub(super) fn symmetrize(m: Mat<f64>) -> Mat<f64> {
    let n = m.nrows();
    Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
}
