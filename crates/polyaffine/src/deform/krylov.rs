//! Right-preconditioned GMRES (Saad & Schultz 1986) for the refinement of the global step:
//! the unregularized KKT system K₀ x = b, preconditioned by the back-substitution of the
//! regularized factor K_δ = LDLᵀ (see `global`).
//!
//! Plain iterative refinement x ← x + K_δ⁻¹(b − K₀x) is the Richardson iteration with this
//! preconditioner: it takes a unit step along each new correction. GMRES takes the
//! combination of all corrections of the cycle that minimizes ‖b − K₀x‖₂, so per
//! back-substitution it reduces the residual at least as much, and it removes the few slow
//! error modes (nearly dependent constraint rows, contraction δ / (δ + σ²) per refinement
//! step; inaccurate pivots of the factor) in one step each instead of a geometric tail.
//!
//! The columns (x, y, z) are independent systems with the same matrix; they run in lockstep
//! so that each step reads the factor and the matrix once for all of them.
//!
//! Why our own: faer 0.24's iterative solvers are conjugate gradients, BiCGSTAB and LSMR.
//! K₀ is symmetric indefinite (a KKT matrix), so CG does not apply, and MINRES would need a
//! positive definite preconditioner, which K_δ is not; BiCGSTAB does not minimize the
//! residual, so it gives no "never worse than plain refinement" guarantee (tested below).

use faer::{Mat, MatMut};

/// The outcome of one GMRES cycle.
pub(crate) struct Cycle {
    /// The correction to add to the current solution.
    pub correction: Mat<f64>,
    /// Back-substitutions (preconditioner applications) taken.
    pub steps: usize,
    /// The cycle stopped because a step reduced the residual by less than half: the
    /// system is inconsistent (its least-squares residual is reached) or at round-off.
    pub stalled: bool,
    /// The cycle's own estimate of the relative residual after the correction.
    pub estimate: f64,
}

/// One GMRES cycle from the residual `r0` = b − K₀x (n × k, one column per system), until
/// the estimated relative residual ‖r‖_F / `b_norm` is below `target`, a step stalls, or
/// `max_steps` back-substitutions were taken. `precond` applies K_δ⁻¹ in place to all
/// columns, `product(z, out)` sets out = K₀ z.
pub(crate) fn cycle(
    r0: &Mat<f64>,
    b_norm: f64,
    target: f64,
    max_steps: usize,
    precond: &mut dyn FnMut(MatMut<'_, f64>),
    product: &mut dyn FnMut(&Mat<f64>, &mut Mat<f64>),
) -> Cycle {
    let (n, k) = (r0.nrows(), r0.ncols());
    // Per column: the Arnoldi basis v_0.., the preconditioned directions z_j = K_δ⁻¹ v_j
    // (stored so that the correction needs no further back-substitution), the Hessenberg
    // matrix reduced to upper-triangular form by Givens rotations, and the rotated
    // right-hand side g (|g_{j+1}| is the residual norm after step j).
    let mut basis: Vec<Mat<f64>> = Vec::new();
    let mut dirs: Vec<Mat<f64>> = Vec::new();
    let mut r: Vec<Vec<Vec<f64>>> = vec![Vec::new(); k];
    let mut rot: Vec<Vec<(f64, f64)>> = vec![Vec::new(); k];
    let mut g: Vec<Vec<f64>> = vec![Vec::new(); k];
    let mut v0 = Mat::<f64>::zeros(n, k);
    for c in 0..k {
        let beta = dot(col(r0, c), col(r0, c)).sqrt();
        g[c].push(beta);
        if beta > 0.0 {
            for (v, x) in col_mut(&mut v0, c).iter_mut().zip(col(r0, c)) {
                *v = x / beta;
            }
        }
    }
    basis.push(v0);
    let estimate = |g: &[Vec<f64>]| -> f64 {
        g.iter()
            .map(|gc| gc.last().map_or(0.0, |x| x * x))
            .sum::<f64>()
            .sqrt()
            / b_norm
    };
    let mut rel = estimate(&g);
    let mut stalled = false;
    let mut w = Mat::<f64>::zeros(n, k);
    // The first direction K_δ⁻¹ r0, before its normalization: the plain refinement step.
    let mut plain_step = None;
    while dirs.len() < max_steps && rel >= target {
        let j = dirs.len();
        let z = if j == 0 {
            let mut raw = r0.clone();
            precond(raw.as_mut());
            let mut z = raw.clone();
            for c in 0..k {
                let beta = g[c][0];
                for v in col_mut(&mut z, c) {
                    *v = if beta > 0.0 { *v / beta } else { 0.0 };
                }
            }
            plain_step = Some(raw);
            z
        } else {
            let mut z = basis[j].clone();
            precond(z.as_mut());
            z
        };
        product(&z, &mut w);
        dirs.push(z);
        let mut next = Mat::<f64>::zeros(n, k);
        for c in 0..k {
            // Modified Gram–Schmidt against this column's basis.
            let mut h = vec![0.0; j + 2];
            let wc = col_mut(&mut w, c);
            for (i, v) in basis.iter().enumerate() {
                let vc = col(v, c);
                let hij = dot(vc, wc);
                h[i] = hij;
                for (wr, vr) in wc.iter_mut().zip(vc) {
                    *wr -= hij * vr;
                }
            }
            let hn = dot(wc, wc).sqrt();
            h[j + 1] = hn;
            if hn > 0.0 {
                for (nr, wr) in col_mut(&mut next, c).iter_mut().zip(wc.iter()) {
                    *nr = wr / hn;
                }
            }
            // Apply the previous rotations, then one that zeroes h_{j+1}.
            for (i, &(cs, sn)) in rot[c].iter().enumerate() {
                let (a, b) = (h[i], h[i + 1]);
                h[i] = cs * a + sn * b;
                h[i + 1] = -sn * a + cs * b;
            }
            let (a, b) = (h[j], h[j + 1]);
            let d = a.hypot(b);
            // d = 0: K₀ z_j = 0 (a null direction of a rank-deficient K₀). The step reduces
            // nothing: the rotation (0, 1) keeps |g_j| as the residual, and R's zero pivot
            // gives the direction no weight below.
            let (cs, sn) = if d > 0.0 { (a / d, b / d) } else { (0.0, 1.0) };
            h[j] = d;
            rot[c].push((cs, sn));
            let gj = g[c][j];
            g[c][j] = cs * gj;
            g[c].push(-sn * gj);
            h.truncate(j + 1);
            r[c].push(h);
        }
        basis.push(next);
        let new = estimate(&g);
        // A step that removes less than half of the residual: inconsistent constraints
        // (the least-squares residual is reached) or round-off; stop, as the plain
        // refinement did.
        stalled = new > 0.5 * rel;
        rel = new;
        if stalled {
            break;
        }
    }
    let m = dirs.len();
    let mut correction = Mat::<f64>::zeros(n, k);
    if let (true, 1, Some(step)) = (stalled, m, plain_step) {
        // Stalled at once: the constraints are inconsistent and the residual is already at
        // their least-squares violation. Take the plain refinement step K_δ⁻¹ r0, exactly
        // as plain refinement did: the regularized compromise that the global step promises
        // there (the residual-minimizing multiple of it is another compromise, which
        // changed the iterates of the inconsistent 100k-face PQ net of `bench deform`).
        return Cycle {
            correction: step,
            steps: 1,
            stalled,
            estimate: rel,
        };
    }
    // Back-substitution R y = g for each column; the correction is Σ_j y_j z_j.
    for c in 0..k {
        let pivot_floor = 1e-12 * (0..m).map(|i| r[c][i][i].abs()).fold(0.0, f64::max);
        let mut y = vec![0.0; m];
        for i in (0..m).rev() {
            let mut s = g[c][i];
            for (jj, yj) in y.iter().enumerate().skip(i + 1) {
                s -= r[c][jj][i] * yj;
            }
            let d = r[c][i][i];
            // A zero pivot is a direction K₀ maps to (almost) nothing: a multiplier
            // combination that the rank-deficient constraints leave free. Skip it.
            y[i] = if d.abs() > pivot_floor { s / d } else { 0.0 };
        }
        let out = col_mut(&mut correction, c);
        for (yj, z) in y.iter().zip(&dirs) {
            for (o, zr) in out.iter_mut().zip(col(z, c)) {
                *o += yj * zr;
            }
        }
    }
    Cycle {
        correction,
        steps: m,
        stalled,
        estimate: rel,
    }
}

/// The Frobenius norm, as a plain sum of squares: the residuals and right-hand sides of the
/// (equilibrated) global system are far from overflow, and faer's overflow-safe `norm_l2`
/// took 6.6–8.6 % of the perf samples of `bench deform` on six.off and YasIsland.off
/// (docs/performance.md).
pub(crate) fn norm(a: &Mat<f64>) -> f64 {
    (0..a.ncols())
        .map(|c| dot(col(a, c), col(a, c)))
        .sum::<f64>()
        .sqrt()
}

/// Σ aᵢbᵢ with four independent partial sums. A single running sum is one chain of
/// dependent additions (one per 4 cycles of latency); the Arnoldi dot products and residual
/// norms of each GMRES step are over the whole system (2.6k rows per column on six.off);
/// with four sums `cycle` fell from 4.7–4.8 % to 3.6–3.9 % of the perf samples of `bench
/// deform` on six.off and YasIsland.off (docs/performance.md).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    debug_assert_eq!(a.len(), b.len());
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for i in 0..4 {
            acc[i] += x[i] * y[i];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

pub(crate) fn col(a: &Mat<f64>, c: usize) -> &[f64] {
    a.col(c).try_as_col_major().expect("contiguous").as_slice()
}

pub(crate) fn col_mut(a: &mut Mat<f64>, c: usize) -> &mut [f64] {
    a.col_mut(c)
        .try_as_col_major_mut()
        .expect("contiguous")
        .as_slice_mut()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A small KKT system [H Cᵀ; C 0] with a nearly dependent pair of constraint rows (the
    /// slow mode of plain refinement), its regularized form with −δ on the multiplier
    /// block, and two right-hand sides.
    fn system() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (nx, ny, delta) = (12, 4, 1e-6);
        // Deterministic pseudo-random entries in [−1, 1) (full rank, unlike smooth ones).
        let noise = |i: usize, j: usize, s: usize| {
            let t = ((i * 131 + j * 71 + s * 29 + 17) as f64 * 12.9898).sin() * 43758.5453;
            2.0 * (t - t.floor()) - 1.0
        };
        let b = DMatrix::from_fn(nx, nx, |i, j| noise(i, j, 1));
        let h = &b * b.transpose() + DMatrix::identity(nx, nx);
        let mut c = DMatrix::from_fn(ny, nx, |i, j| noise(i, j, 2));
        for j in 0..nx {
            c[(3, j)] = c[(2, j)] + 1e-3 * noise(3, j, 3);
        }
        let n = nx + ny;
        let mut k0 = DMatrix::zeros(n, n);
        k0.view_mut((0, 0), (nx, nx)).copy_from(&h);
        k0.view_mut((nx, 0), (ny, nx)).copy_from(&c);
        k0.view_mut((0, nx), (nx, ny)).copy_from(&c.transpose());
        let mut kd = k0.clone();
        for i in nx..n {
            kd[(i, i)] = -delta;
        }
        let rhs = DMatrix::from_fn(n, 2, |i, j| ((i + 3 * j) as f64 * 0.71).sin() + 0.1);
        (k0, kd, rhs)
    }

    fn to_faer(m: &DMatrix<f64>) -> Mat<f64> {
        Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
    }

    fn to_na(m: &Mat<f64>) -> DMatrix<f64> {
        DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
    }

    fn run(k0: &DMatrix<f64>, kd: &DMatrix<f64>, r0: &DMatrix<f64>, steps: usize) -> Cycle {
        let lu = kd.clone().lu();
        let b_norm = r0.norm();
        cycle(
            &to_faer(r0),
            b_norm,
            0.0,
            steps,
            &mut |mut z| {
                let x = lu.solve(&to_na(&z.to_owned())).expect("regular");
                for i in 0..z.nrows() {
                    for j in 0..z.ncols() {
                        z[(i, j)] = x[(i, j)];
                    }
                }
            },
            &mut |z, out| {
                let p = k0 * to_na(z);
                *out = to_faer(&p);
            },
        )
    }

    #[test]
    fn gmres_solves_the_unregularized_system() {
        let (k0, kd, b) = system();
        // One cycle from x = 0 with no target: it runs until a step stalls at round-off.
        let cyc = run(&k0, &kd, &b, 12);
        let (x, steps) = (to_na(&cyc.correction), cyc.steps);
        assert!(cyc.stalled);
        // Independent check: a dense LU solve of K₀ itself. The nearly dependent rows make
        // K₀ ill-conditioned, so both answers are accurate only to about ε · cond(K₀).
        let exact = k0.clone().lu().solve(&b).expect("K₀ is regular here");
        let sv = k0.singular_values();
        let cond = sv.max() / sv.min();
        let err = (&x - &exact).norm() / exact.norm();
        assert!(
            err < 100.0 * f64::EPSILON * cond,
            "relative error {err:e}, cond {cond:e}"
        );
        // The residual is at round-off: normwise backward error ‖r‖ / (‖K₀‖‖x‖ + ‖b‖)
        // (its multipliers are large, so ‖r‖ / ‖b‖ cannot reach ε).
        let backward = (&b - &k0 * &x).norm() / (sv.max() * x.norm() + b.norm());
        assert!(
            backward < 10.0 * f64::EPSILON,
            "backward error {backward:e}"
        );
        assert!(steps <= 6, "{steps} back-substitutions");
    }

    /// The module's claim: per back-substitution GMRES reduces the residual at least as much
    /// as plain refinement x ← x + K_δ⁻¹(b − K₀x) (whose iterates lie in GMRES's search
    /// space), and here much more, as refinement contracts the nearly dependent rows' mode
    /// only by δ / (δ + σ²) per step.
    #[test]
    fn gmres_residual_is_at_most_that_of_plain_refinement() {
        let (k0, kd, b) = system();
        let lu = kd.clone().lu();
        let mut x = DMatrix::zeros(b.nrows(), b.ncols());
        let mut beat = 0;
        for m in 1..=4 {
            x += lu.solve(&(&b - &k0 * &x)).expect("regular");
            let plain = (&b - &k0 * &x).norm();
            let cyc = run(&k0, &kd, &b, m);
            assert_eq!(cyc.steps, m, "no stall on a consistent system");
            let gm = (&b - &k0 * to_na(&cyc.correction)).norm();
            assert!(gm <= plain * (1.0 + 1e-9), "m = {m}: {gm:e} > {plain:e}");
            beat += usize::from(gm < 1e-3 * plain);
        }
        assert!(beat >= 1, "GMRES never far ahead of plain refinement");
    }

    /// A cycle whose first step removes nothing (as on inconsistent constraints) returns the
    /// plain refinement step K_δ⁻¹ r0 itself, bit for bit.
    #[test]
    fn a_cycle_stalled_at_its_first_step_is_the_plain_refinement_step() {
        let r0 = Mat::<f64>::from_fn(9, 3, |i, j| ((i * 3 + j) as f64 * 0.77).sin() + 0.2);
        let precond_of = |x: f64, i: usize| x * (1.3 + 0.1 * i as f64) - 0.01 * x * x;
        let cyc = cycle(
            &r0,
            r0.norm_l2(),
            1e-14,
            10,
            &mut |mut z| {
                for j in 0..z.ncols() {
                    for i in 0..z.nrows() {
                        z[(i, j)] = precond_of(z[(i, j)], i);
                    }
                }
            },
            // K₀ z = 0: no step can reduce the residual.
            &mut |_, out| out.fill(0.0),
        );
        assert!(cyc.stalled);
        assert_eq!(cyc.steps, 1);
        for j in 0..3 {
            for i in 0..9 {
                let plain = precond_of(r0[(i, j)], i);
                assert_eq!(cyc.correction[(i, j)].to_bits(), plain.to_bits());
            }
        }
    }
}
