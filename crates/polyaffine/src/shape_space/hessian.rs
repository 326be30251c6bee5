//! The energy Hessian split into its (q, m) blocks, and the elimination of the normal fibre
//! (module docs, "The normal fibre").

use super::dense::{par_for, symmetrize};
use crate::error::Result;
use crate::linalg::{SparseLdlt, SymmetricPattern};
use faer::linalg::matmul::matmul;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Accum, Mat, MatRef};

/// The Hessian split into the blocks the elimination of m needs.
pub(super) struct Blocks {
    /// q–q block, full, as three column blocks (coordinate d: columns d|V|..(d+1)|V|).
    pub(super) qq_cols: Vec<SparseColMat<usize, f64>>,
    /// m–q block (3|F| × 3|V|) as three column blocks.
    pub(super) mq_cols: Vec<SparseColMat<usize, f64>>,
    /// Lower-triangle entries (all blocks) for the sparse solver, and of the m–m block.
    pub(super) all_lower: Vec<(usize, usize, f64)>,
    pub(super) mm_lower: Vec<(usize, usize, f64)>,
}

pub(super) fn split_hessian(t: &[Triplet<usize, usize, f64>], nq: usize, nm: usize) -> Blocks {
    let nv = nq / 3;
    let mut qq: Vec<Vec<Triplet<usize, usize, f64>>> = vec![Vec::new(); 3];
    let mut mq: Vec<Vec<Triplet<usize, usize, f64>>> = vec![Vec::new(); 3];
    let mut all_lower = Vec::new();
    let mut mm_lower = Vec::new();
    for e in t {
        let (r, c, v) = (e.row, e.col, e.val);
        if r >= c {
            all_lower.push((r, c, v));
        }
        if c < nq {
            let d = c / nv;
            let cl = c - d * nv;
            if r < nq {
                qq[d].push(Triplet::new(r, cl, v));
            } else {
                mq[d].push(Triplet::new(r - nq, cl, v));
            }
        } else if r >= nq && r >= c {
            mm_lower.push((r - nq, c - nq, v));
        }
    }
    let build = |rows: usize, t: &[Triplet<usize, usize, f64>]| {
        SparseColMat::try_new_from_triplets(rows, nv, t).expect("indices are in range")
    };
    Blocks {
        qq_cols: qq.iter().map(|t| build(nq, t)).collect(),
        mq_cols: mq.iter().map(|t| build(nm, t)).collect(),
        all_lower,
        mm_lower,
    }
}

pub(super) fn mean_diag(lower: &[(usize, usize, f64)], n: usize) -> f64 {
    let s: f64 = lower.iter().filter(|e| e.0 == e.1).map(|e| e.2).sum();
    if n == 0 {
        1.0
    } else {
        (s / n as f64).max(1e-300)
    }
}

/// LDLᵀ of H_mm + ridge (see the module docs on the fibre).
pub(super) fn factor_mm(lower: &[(usize, usize, f64)], n: usize) -> Result<SparseLdlt> {
    let ridge = 1e-10 * mean_diag(lower, n);
    let mut entries: Vec<(usize, usize)> = lower.iter().map(|e| (e.0, e.1)).collect();
    let mut values: Vec<f64> = lower.iter().map(|e| e.2).collect();
    for i in 0..n {
        entries.push((i, i));
        values.push(ridge);
    }
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n])?;
    ldlt.set_regularization(0.5 * ridge, ridge);
    ldlt.factorize(&pattern.matrix(&values)?)?;
    Ok(ldlt)
}

/// H^I = ẼᵀH_qqẼ − YᵀH_mm⁻¹Y, Y = H_mq Ẽ (3k × 3k, coordinate-major).
pub(super) fn intrinsic_hessian(
    e: MatRef<'_, f64>,
    b: &Blocks,
    nv: usize,
    nf: usize,
) -> Result<Mat<f64>> {
    let k = e.ncols();
    let par = par_for(9 * (nv + nf) * k * k);
    let mut hi = Mat::<f64>::zeros(3 * k, 3 * k);
    let mut y = Mat::<f64>::zeros(3 * nf, 3 * k);
    for d in 0..3 {
        let mut he = Mat::<f64>::zeros(3 * nv, k);
        faer::sparse::linalg::matmul::sparse_dense_matmul(
            he.as_mut(),
            Accum::Replace,
            b.qq_cols[d].as_ref(),
            e,
            1.0,
            par,
        );
        for c in 0..3 {
            matmul(
                hi.as_mut().submatrix_mut(c * k, d * k, k, k),
                Accum::Replace,
                e.transpose(),
                he.as_ref().subrows(c * nv, nv),
                1.0,
                par,
            );
        }
        faer::sparse::linalg::matmul::sparse_dense_matmul(
            y.as_mut().subcols_mut(d * k, k),
            Accum::Replace,
            b.mq_cols[d].as_ref(),
            e,
            1.0,
            par,
        );
    }
    let mut ldlt = factor_mm(&b.mm_lower, 3 * nf)?;
    let mut x = y.clone();
    ldlt.solve_in_place(x.as_mut());
    matmul(
        hi.as_mut(),
        Accum::Add,
        y.transpose(),
        x.as_ref(),
        -1.0,
        par,
    );
    Ok(symmetrize(hi))
}
