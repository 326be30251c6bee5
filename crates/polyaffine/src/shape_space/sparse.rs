//! The sparse eigensolver: block shift-invert iteration on the constrained problem (module
//! docs, "Two eigensolvers").

use super::dense::symmetrize;
use super::hessian::{Blocks, mean_diag};
use super::{ConstraintMatrix, null_space};
use crate::error::{Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par, Side};
use std::time::Instant;

pub(super) type SparseModes = (Vec<f64>, Vec<Vec<f64>>, (f64, f64), usize);

/// Block shift-invert iteration on the constrained, fibre-eliminated Hessian (module docs).
/// Returns eigenvalues, ambient q vectors, (factor ms, eigen ms) and the trivial rank.
pub(super) fn sparse_modes(
    b: &Blocks,
    c: &ConstraintMatrix,
    trivial: MatRef<'_, f64>,
    nv: usize,
    nf: usize,
    want: usize,
) -> Result<SparseModes> {
    let nq = 3 * nv;
    let nm = 3 * nf;
    let nr = c.num_rows();
    let n = nq + nm + 3 * nr;
    let dq = mean_diag(
        &b.all_lower
            .iter()
            .copied()
            .filter(|e| e.0 < nq)
            .collect::<Vec<_>>(),
        nq,
    );
    let dm = mean_diag(&b.mm_lower, nm);
    let shift = 1e-6 * dq;
    let ridge = 1e-10 * dm;
    let eps = 1e-12 * dq;
    let mut entries: Vec<(usize, usize)> = Vec::with_capacity(b.all_lower.len() + n);
    let mut values: Vec<f64> = Vec::with_capacity(b.all_lower.len() + n);
    for &(r, cc, v) in &b.all_lower {
        entries.push((r, cc));
        values.push(v);
    }
    for i in 0..nq {
        entries.push((i, i));
        values.push(shift);
    }
    for i in nq..nq + nm {
        entries.push((i, i));
        values.push(ridge);
    }
    for i in 0..nr {
        for d in 0..3 {
            let li = nq + nm + d * nr + i;
            for (v, val) in c.row(i) {
                entries.push((li, d * nv + v));
                values.push(val);
            }
            entries.push((li, li));
            values.push(-eps);
        }
    }
    let mut signs = vec![1i8; nq + nm];
    signs.extend(std::iter::repeat_n(-1i8, 3 * nr));
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, signs)?;
    ldlt.set_regularization(1e-3 * eps.min(ridge), eps.min(ridge));
    let t_f = Instant::now();
    ldlt.factorize(&pattern.matrix(&values)?)?;
    let factor_ms = t_f.elapsed().as_secs_f64() * 1e3;
    let t_e = Instant::now();

    // B v: the q block of the KKT solve with right-hand side (v, 0, 0).
    let mut apply = |v: MatRef<'_, f64>| -> Mat<f64> {
        let mut rhs = Mat::<f64>::zeros(n, v.ncols());
        rhs.as_mut().subrows_mut(0, nq).copy_from(v);
        ldlt.solve_in_place(rhs.as_mut());
        rhs.as_ref().subrows(0, nq).to_owned()
    };
    let t = trivial;
    let nt = t.ncols();
    let w = apply(t);
    let mut g = Mat::<f64>::zeros(nt, nt);
    matmul(
        g.as_mut(),
        Accum::Replace,
        t.transpose(),
        w.as_ref(),
        1.0,
        Par::Seq,
    );
    let g = symmetrize(g);
    let ginv = if nt > 0 {
        let lu = g.as_ref().partial_piv_lu();
        use faer::linalg::solvers::DenseSolveCore;
        lu.inverse()
    } else {
        Mat::zeros(0, 0)
    };
    // Deflated operator P(V) = BV − W G⁻¹ Wᵀ V, followed by explicit reorthogonalization
    // against T (P(V) ⟂ T in exact arithmetic). Applied to a whole block at once, so the
    // triangular solves run with many right-hand sides.
    let mut op = |v: MatRef<'_, f64>| -> Mat<f64> {
        let mut x = apply(v);
        if nt > 0 {
            let mut wtv = Mat::<f64>::zeros(nt, v.ncols());
            matmul(
                wtv.as_mut(),
                Accum::Replace,
                w.as_ref().transpose(),
                v,
                1.0,
                Par::Seq,
            );
            let mut coef = Mat::<f64>::zeros(nt, v.ncols());
            matmul(
                coef.as_mut(),
                Accum::Replace,
                ginv.as_ref(),
                wtv.as_ref(),
                1.0,
                Par::Seq,
            );
            matmul(
                x.as_mut(),
                Accum::Add,
                w.as_ref(),
                coef.as_ref(),
                -1.0,
                Par::Seq,
            );
        }
        for j in 0..x.ncols() {
            project_out(x.col_as_slice_mut(j), t);
        }
        x
    };

    let space = nq.saturating_sub(nt);
    let want = want.min(space);
    if want == 0 {
        return Ok((Vec::new(), Vec::new(), (factor_ms, 0.0), nt));
    }
    // Block shift-invert subspace iteration with Rayleigh–Ritz. A block method, not
    // single-vector Lanczos: symmetric meshes have exactly repeated eigenvalues, which a
    // single Krylov sequence only finds through round-off. Convergence per iteration is
    // (λ_i + δ)/(λ_{b+1} + δ) for the wanted i.
    let b = (2 * want + 8).min(space);
    let mut x = {
        let r = null_space::random_block(nq, b, 3);
        let mut r = r;
        for j in 0..b {
            project_out(r.col_as_slice_mut(j), t);
        }
        r.qr().compute_thin_Q()
    };
    let mut result = None;
    for _ in 0..200 {
        let y = op(x.as_ref());
        let mut g = Mat::<f64>::zeros(b, b);
        matmul(
            g.as_mut(),
            Accum::Replace,
            x.as_ref().transpose(),
            y.as_ref(),
            1.0,
            Par::Seq,
        );
        let g = symmetrize(g);
        let eig = g
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| Error::Numerical(format!("eigen-decomposition failed: {e:?}")))?;
        let s = eig.S().column_vector();
        // Descending θ = 1/(λ + δ): the lowest λ first.
        let order: Vec<usize> = (0..b).rev().collect();
        let mut sv = Mat::<f64>::zeros(b, b);
        for (new, &old) in order.iter().enumerate() {
            sv.col_mut(new).copy_from(eig.U().col(old));
        }
        let mut xr = Mat::<f64>::zeros(nq, b);
        let mut yr = Mat::<f64>::zeros(nq, b);
        matmul(
            xr.as_mut(),
            Accum::Replace,
            x.as_ref(),
            sv.as_ref(),
            1.0,
            Par::Seq,
        );
        matmul(
            yr.as_mut(),
            Accum::Replace,
            y.as_ref(),
            sv.as_ref(),
            1.0,
            Par::Seq,
        );
        let theta: Vec<f64> = order.iter().map(|&i| s[i]).collect();
        let converged = (0..want).all(|i| {
            let (xc, yc) = (xr.col_as_slice(i), yr.col_as_slice(i));
            let r: f64 = xc
                .iter()
                .zip(yc)
                .map(|(a, bb)| (bb - theta[i] * a).powi(2))
                .sum::<f64>()
                .sqrt();
            // Ritz values are accurate to the square of this (relative): ~1e-12.
            r <= 1e-6 * theta[i].abs()
        });
        if converged {
            result = Some((theta, xr));
            break;
        }
        let mut next = yr;
        for j in 0..b {
            project_out(next.col_as_slice_mut(j), t);
        }
        x = next.qr().compute_thin_Q();
        result = Some((theta, xr));
    }
    let (theta, xr) = result.ok_or_else(|| Error::Numerical("no eigen iteration ran".into()))?;
    let eigen_ms = t_e.elapsed().as_secs_f64() * 1e3;
    let lambdas: Vec<f64> = theta[..want].iter().map(|th| 1.0 / th - shift).collect();
    let vecs = (0..want).map(|i| xr.col_as_slice(i).to_vec()).collect();
    Ok((lambdas, vecs, (factor_ms, eigen_ms), nt))
}

pub(super) fn project_out(x: &mut [f64], t: MatRef<'_, f64>) {
    for j in 0..t.ncols() {
        let col = t.col(j);
        let d: f64 = (0..x.len()).map(|i| x[i] * col[i]).sum();
        for i in 0..x.len() {
            x[i] -= d * col[i];
        }
    }
}
