//! Anderson acceleration of a fixed-point iteration x ← G(x) (Walker & Ni 2011; used for
//! local-global solvers by Peng et al. 2018, "Anderson Acceleration for Geometry
//! Optimization and Physics Simulation"). The caller guards it with the energy: an
//! accelerated iterate is accepted only if it does not increase the energy.

use nalgebra::{DMatrix, DVector};
use std::collections::VecDeque;

pub struct Anderson {
    depth: usize,
    /// Differences of successive G values and residuals F = G(x) − x.
    dg: VecDeque<Vec<f64>>,
    df: VecDeque<Vec<f64>>,
    /// gram[i][j] = ⟨df_i, df_j⟩, kept from step to step: each step adds one row instead
    /// of recomputing all of them (the dot products are the same, so are the results).
    gram: VecDeque<Vec<f64>>,
    prev_g: Vec<f64>,
    prev_f: Vec<f64>,
    /// Storage for the next residual (the previous `prev_f`, recycled).
    f: Vec<f64>,
    has_prev: bool,
}

impl Anderson {
    pub fn new(depth: usize) -> Self {
        Anderson {
            depth,
            dg: VecDeque::new(),
            df: VecDeque::new(),
            gram: VecDeque::new(),
            prev_g: Vec::new(),
            prev_f: Vec::new(),
            f: Vec::new(),
            has_prev: false,
        }
    }

    /// Given x and g = G(x), returns the accelerated next iterate (or g itself while the
    /// history is empty).
    #[cfg(test)]
    pub fn step(&mut self, x: &[f64], g: &[f64]) -> Vec<f64> {
        self.step_into(x, g, Vec::new())
    }

    /// [`Anderson::step`], the result written into `out`'s storage (the caller's spare
    /// vector: fresh vectors of this size cost page faults every step).
    ///
    /// Its arithmetic is that of the plain loops (each dot product one running sum, as
    /// `dot`; splitting one into partial sums changed the 100k-face PQ net's iteration
    /// count, docs/performance.md, "Both cores"), with the Gram row and the normal
    /// equations' right-hand side for all history vectors in one pass over the elements,
    /// the combination in another, and the storage recycled. It runs on one thread: on rayon's two (dot products side by side,
    /// elementwise parts in chunks; the same bits) it was not faster on this machine
    /// (docs/performance.md, "The rest of the loop").
    pub fn step_into(&mut self, x: &[f64], g: &[f64], mut out: Vec<f64>) -> Vec<f64> {
        let mut f = std::mem::take(&mut self.f);
        f.resize(g.len(), 0.0);
        zip_map(&mut f, g, x, |g, x| g - x);
        let mut pushed = false;
        if self.has_prev && self.depth > 0 {
            // The oldest differences' storage is reused when the history is full (fresh
            // vectors of this size cost page faults every step).
            let (mut dg, mut df) = (Vec::new(), Vec::new());
            if self.dg.len() == self.depth {
                dg = self.dg.pop_front().expect("full history");
                df = self.df.pop_front().expect("full history");
                self.gram.pop_front();
                for row in &mut self.gram {
                    row.remove(0);
                }
            }
            dg.resize(g.len(), 0.0);
            df.resize(g.len(), 0.0);
            zip_map(&mut dg, g, &self.prev_g, |a, b| a - b);
            zip_map(&mut df, &f, &self.prev_f, |a, b| a - b);
            self.dg.push_back(dg);
            self.df.push_back(df);
            pushed = true;
        }
        // ⟨df_i, df_new⟩ (the Gram matrix's new row and column, the same dot products as a
        // full recomputation) and ⟨df_i, f⟩ (the normal equations' right-hand side), one
        // pass over each df_i for both.
        let m = self.df.len();
        // (Without a new difference the history is empty: m = 0.)
        let dots: Vec<(f64, f64)> = if m == 0 {
            Vec::new()
        } else {
            history_dots(&self.df, &f)
        };
        if pushed {
            let row: Vec<f64> = dots.iter().map(|d| d.0).collect();
            for (r, &v) in self.gram.iter_mut().zip(&row) {
                r.push(v);
            }
            self.gram.push_back(row);
        }
        self.prev_g.resize(g.len(), 0.0);
        self.prev_g.copy_from_slice(g);
        self.f = std::mem::replace(&mut self.prev_f, f);
        self.has_prev = true;
        let fallback = |mut out: Vec<f64>| {
            out.clear();
            out.extend_from_slice(g);
            out
        };
        if m == 0 {
            return fallback(out);
        }
        // min_γ ‖f − ΔF γ‖ via the (regularized) normal equations; m ≤ depth is tiny.
        let mut gram = DMatrix::<f64>::zeros(m, m);
        let mut rhs = DVector::<f64>::zeros(m);
        for i in 0..m {
            rhs[i] = dots[i].1;
            for j in 0..m {
                gram[(i, j)] = self.gram[i][j];
            }
        }
        let scale = (0..m).map(|i| gram[(i, i)]).fold(0.0, f64::max);
        if !(scale > 0.0) || !scale.is_finite() {
            return fallback(out);
        }
        for i in 0..m {
            gram[(i, i)] += 1e-10 * scale;
        }
        let Some(gamma) = gram.cholesky().map(|c| c.solve(&rhs)) else {
            return fallback(out);
        };
        if gamma.iter().any(|v| !v.is_finite()) {
            return fallback(out);
        }
        // out = g − Σ_i γ_i dg_i, each element's terms subtracted in the order of i
        // (streaming passes).
        out.clear();
        out.resize(g.len(), 0.0);
        combine(&mut out, g, &self.dg, gamma.as_slice());
        out
    }
}

/// Up to this many history vectors are read side by side in one pass (`history_dots`,
/// `combine`); longer histories take one pass per vector.
const FUSED_MAX: usize = 8;

/// (⟨df_i, df_new⟩, ⟨df_i, f⟩) for every history vector df_i (df_new the last), each the
/// same running sum in element order as `dot2` (so the same bits), in one pass over the
/// elements for histories up to `FUSED_MAX`: df_new and f are read once instead of once per
/// history vector.
fn history_dots(df: &VecDeque<Vec<f64>>, f: &[f64]) -> Vec<(f64, f64)> {
    fn fixed<const M: usize>(df: &VecDeque<Vec<f64>>, f: &[f64]) -> Vec<(f64, f64)> {
        let n = f.len();
        let v: [&[f64]; M] = std::array::from_fn(|i| &df[i][..n]);
        let new = v[M - 1];
        let (mut ab, mut ac) = ([-0.0; M], [-0.0; M]);
        for j in 0..n {
            let (nj, fj) = (new[j], f[j]);
            for i in 0..M {
                let d = v[i][j];
                ab[i] += d * nj;
                ac[i] += d * fj;
            }
        }
        ab.into_iter().zip(ac).collect()
    }
    match df.len() {
        1 => fixed::<1>(df, f),
        2 => fixed::<2>(df, f),
        3 => fixed::<3>(df, f),
        4 => fixed::<4>(df, f),
        5 => fixed::<5>(df, f),
        6 => fixed::<6>(df, f),
        7 => fixed::<7>(df, f),
        8 => fixed::<FUSED_MAX>(df, f),
        m => (0..m).map(|i| dot2(&df[i], &df[m - 1], f)).collect(),
    }
}

/// out = g − Σ_i γ_i dg_i, each element's terms subtracted in the order of i (the same bits
/// as one pass per history vector), in one pass for histories up to `FUSED_MAX`.
fn combine(out: &mut [f64], g: &[f64], dg: &VecDeque<Vec<f64>>, gamma: &[f64]) {
    fn fixed<const M: usize>(out: &mut [f64], g: &[f64], dg: &VecDeque<Vec<f64>>, gamma: &[f64]) {
        let n = g.len();
        let v: [&[f64]; M] = std::array::from_fn(|i| &dg[i][..n]);
        let c: [f64; M] = std::array::from_fn(|i| gamma[i]);
        for (j, o) in out[..n].iter_mut().enumerate() {
            let mut e = g[j];
            for i in 0..M {
                e -= c[i] * v[i][j];
            }
            *o = e;
        }
    }
    match dg.len() {
        1 => fixed::<1>(out, g, dg, gamma),
        2 => fixed::<2>(out, g, dg, gamma),
        3 => fixed::<3>(out, g, dg, gamma),
        4 => fixed::<4>(out, g, dg, gamma),
        5 => fixed::<5>(out, g, dg, gamma),
        6 => fixed::<6>(out, g, dg, gamma),
        7 => fixed::<7>(out, g, dg, gamma),
        8 => fixed::<FUSED_MAX>(out, g, dg, gamma),
        _ => {
            out.copy_from_slice(g);
            for (d, c) in dg.iter().zip(gamma) {
                for (o, d) in out.iter_mut().zip(d) {
                    *o -= c * d;
                }
            }
        }
    }
}

/// out[j] = op(a[j], b[j]).
fn zip_map(out: &mut [f64], a: &[f64], b: &[f64], op: impl Fn(f64, f64) -> f64) {
    for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
        *o = op(a, b);
    }
}

/// ⟨a, b⟩ as one running sum. Eight interleaved partial sums (vectorized) took Anderson
/// on the 200 × 200 triangle grid from 6.3–6.9 to 5.8–5.9 ms per iteration, but their other
/// rounding changed the 100k-face PQ net's least-squares compromise: 20 iterations
/// instead of 15 (docs/performance.md, "Both cores"); not kept. (`step` computes it
/// inside `dot2`; this one is the tests' reference.)
#[cfg(test)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// (⟨a, b⟩, ⟨a, c⟩) in one pass, each the same running sum as `dot` (bit for bit).
fn dot2(a: &[f64], b: &[f64], c: &[f64]) -> (f64, f64) {
    let (mut ab, mut ac) = (-0.0, -0.0);
    for ((x, y), z) in a.iter().zip(b).zip(c) {
        ab += x * y;
        ac += x * z;
    }
    (ab, ac)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accelerates_a_linear_contraction() {
        // x ← M x + c with a slow contraction: plain iteration needs hundreds of steps.
        let g = |x: &[f64]| vec![0.99 * x[0] + 0.01, 0.5 * x[1] + 0.3 * x[0]];
        let mut x = vec![0.0, 0.0];
        let mut aa = Anderson::new(3);
        for _ in 0..12 {
            let gx = g(&x);
            x = aa.step(&x, &gx);
        }
        let fixed = [1.0, 0.6];
        assert!(
            (x[0] - fixed[0]).abs() < 1e-8 && (x[1] - fixed[1]).abs() < 1e-8,
            "{x:?}"
        );
    }

    /// The kept Gram matrix is the one a full recomputation gives, bit for bit, also after
    /// the history is full and old entries are dropped.
    #[test]
    fn kept_gram_matrix_equals_recomputed_dot_products() {
        let g = |x: &[f64]| -> Vec<f64> {
            (0..x.len())
                .map(|i| 0.9 * x[(i + 1) % x.len()] + 0.05 * (i as f64).sin())
                .collect()
        };
        let mut x: Vec<f64> = (0..7).map(|i| (i as f64 * 0.3).cos()).collect();
        let mut aa = Anderson::new(3);
        for step in 0..12 {
            let gx = g(&x);
            x = aa.step(&x, &gx);
            assert_eq!(aa.gram.len(), aa.df.len());
            assert_eq!(aa.df.len(), step.min(3));
            for (i, row) in aa.gram.iter().enumerate() {
                assert_eq!(row.len(), aa.df.len());
                for (j, &v) in row.iter().enumerate() {
                    assert_eq!(v.to_bits(), dot(&aa.df[i], &aa.df[j]).to_bits());
                }
            }
        }
    }

    /// The step as it was before the fused passes (one running sum per dot
    /// product, recomputed Gram matrix), for the test below.
    fn reference_steps(depth: usize, xs: &[Vec<f64>], gs: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let (mut dg, mut df): (VecDeque<Vec<f64>>, VecDeque<Vec<f64>>) = Default::default();
        let mut prev: Option<(Vec<f64>, Vec<f64>)> = None;
        let mut outs = Vec::new();
        for (x, g) in xs.iter().zip(gs) {
            let f: Vec<f64> = g.iter().zip(x).map(|(g, x)| g - x).collect();
            if let Some((pg, pf)) = &prev {
                if dg.len() == depth {
                    dg.pop_front();
                    df.pop_front();
                }
                dg.push_back(g.iter().zip(pg).map(|(a, b)| a - b).collect());
                df.push_back(f.iter().zip(pf).map(|(a, b)| a - b).collect());
            }
            prev = Some((g.clone(), f.clone()));
            let m = df.len();
            if m == 0 {
                outs.push(g.clone());
                continue;
            }
            let mut gram = DMatrix::<f64>::from_fn(m, m, |i, j| dot(&df[i], &df[j]));
            let rhs = DVector::<f64>::from_fn(m, |i, _| dot(&df[i], &f));
            let scale = (0..m).map(|i| gram[(i, i)]).fold(0.0, f64::max);
            for i in 0..m {
                gram[(i, i)] += 1e-10 * scale;
            }
            let gamma = gram.cholesky().expect("positive definite").solve(&rhs);
            let mut out = g.clone();
            for (i, d) in dg.iter().enumerate() {
                for (o, d) in out.iter_mut().zip(d) {
                    *o -= gamma[i] * d;
                }
            }
            outs.push(out);
        }
        outs
    }

    /// The steps (fused dot products, recycled storage) give the reference's iterates bit
    /// for bit through a full history, in a 1-thread and a 2-thread pool.
    #[test]
    fn steps_equal_the_reference_on_one_and_two_threads() {
        let n = 66_770;
        // 3: the fused passes; 10: longer than `FUSED_MAX`, one pass per vector.
        for depth in [3, 10] {
            steps_equal_the_reference(n, depth);
        }
    }

    fn steps_equal_the_reference(n: usize, depth: usize) {
        let g = |x: &[f64], k: usize| -> Vec<f64> {
            (0..n)
                .map(|i| 0.95 * x[(i + 1) % n] + 0.03 * ((i * (k + 2)) as f64 * 1e-3).sin())
                .collect()
        };
        // The iterates of the sequence, fed to both as the caller would (x ← step(x, G(x))).
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut aa = Anderson::new(depth);
            let mut x: Vec<f64> = (0..n).map(|i| (i as f64 * 3e-4).cos()).collect();
            let (mut xs, mut gs, mut outs) = (Vec::new(), Vec::new(), Vec::new());
            for k in 0..depth + 5 {
                let gx = g(&x, k);
                let out = pool.install(|| aa.step(&x, &gx));
                xs.push(x);
                gs.push(gx);
                outs.push(out.clone());
                x = out;
            }
            let expect = reference_steps(depth, &xs, &gs);
            for (k, (a, b)) in outs.iter().zip(&expect).enumerate() {
                assert!(
                    a.iter().zip(b).all(|(u, v)| u.to_bits() == v.to_bits()),
                    "step {k}, {threads} threads"
                );
            }
            // The history was used (the steps are not just G(x)).
            let last = outs.len() - 1;
            assert!(outs[last].iter().zip(&gs[last]).any(|(a, b)| a != b));
        }
    }
}
