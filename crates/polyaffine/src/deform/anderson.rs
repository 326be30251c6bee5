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
            has_prev: false,
        }
    }

    /// Given x and g = G(x), returns the accelerated next iterate (or g itself while the
    /// history is empty).
    pub fn step(&mut self, x: &[f64], g: &[f64]) -> Vec<f64> {
        let f: Vec<f64> = g.iter().zip(x).map(|(g, x)| g - x).collect();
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
            dg.clear();
            dg.extend(g.iter().zip(&self.prev_g).map(|(a, b)| a - b));
            df.clear();
            df.extend(f.iter().zip(&self.prev_f).map(|(a, b)| a - b));
            // The new row and column of the Gram matrix, with the same dot products
            // ⟨df_i, df_j⟩ as a full recomputation.
            let new_row: Vec<f64> = self
                .df
                .iter()
                .map(|d| dot(d, &df))
                .chain(std::iter::once(dot(&df, &df)))
                .collect();
            for (row, &v) in self.gram.iter_mut().zip(&new_row) {
                row.push(v);
            }
            self.gram.push_back(new_row);
            self.dg.push_back(dg);
            self.df.push_back(df);
        }
        self.prev_g.clear();
        self.prev_g.extend_from_slice(g);
        self.prev_f.clone_from(&f);
        self.has_prev = true;
        let m = self.df.len();
        if m == 0 {
            return g.to_vec();
        }
        // min_γ ‖f − ΔF γ‖ via the (regularized) normal equations; m ≤ depth is tiny.
        let mut gram = DMatrix::<f64>::zeros(m, m);
        let mut rhs = DVector::<f64>::zeros(m);
        for i in 0..m {
            rhs[i] = dot(&self.df[i], &f);
            for j in 0..m {
                gram[(i, j)] = self.gram[i][j];
            }
        }
        let scale = (0..m).map(|i| gram[(i, i)]).fold(0.0, f64::max);
        if !(scale > 0.0) || !scale.is_finite() {
            return g.to_vec();
        }
        for i in 0..m {
            gram[(i, i)] += 1e-10 * scale;
        }
        let Some(gamma) = gram.cholesky().map(|c| c.solve(&rhs)) else {
            return g.to_vec();
        };
        if gamma.iter().any(|v| !v.is_finite()) {
            return g.to_vec();
        }
        let mut out = g.to_vec();
        for (i, dgi) in self.dg.iter().enumerate() {
            let c = gamma[i];
            for (o, d) in out.iter_mut().zip(dgi) {
                *o -= c * d;
            }
        }
        out
    }
}

/// ⟨a, b⟩ summed in 8 interleaved partial sums (element i into sum i mod 8, then the
/// sums in order, then the tail). A single running sum waits for each addition to finish
/// (about 4 cycles per element: 5.9 ms per Anderson step on the 200 × 200 triangle grid,
/// eleven products of 357 k entries); independent sums vectorize. The order is fixed, so
/// the result does not depend on anything but a and b.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    const LANES: usize = 8;
    assert_eq!(a.len(), b.len());
    let (ca, cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let (ta, tb) = (ca.remainder(), cb.remainder());
    let mut acc = [0.0; LANES];
    for (x, y) in ca.zip(cb) {
        for l in 0..LANES {
            acc[l] += x[l] * y[l];
        }
    }
    let mut sum = acc.iter().sum::<f64>();
    for (x, y) in ta.iter().zip(tb) {
        sum += x * y;
    }
    sum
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

    /// The lane-interleaved dot product is the dot product: exact on small integers (every
    /// partial sum representable), for lengths with and without a tail, and within a few
    /// ulps of a running sum in extended order on general data.
    #[test]
    fn interleaved_dot_is_the_dot_product() {
        for n in [0usize, 1, 7, 8, 9, 23, 64, 1001] {
            let a: Vec<f64> = (0..n).map(|i| ((i * 7) % 13) as f64 - 6.0).collect();
            let b: Vec<f64> = (0..n).map(|i| ((i * 5) % 11) as f64 - 5.0).collect();
            let exact: i64 = (0..n)
                .map(|i| ((i * 7) % 13) as i64 - 6)
                .zip((0..n).map(|i| ((i * 5) % 11) as i64 - 5))
                .map(|(x, y)| x * y)
                .sum();
            assert_eq!(dot(&a, &b), exact as f64, "n = {n}");
        }
        let a: Vec<f64> = (0..10_007).map(|i| (i as f64 * 0.37).sin()).collect();
        let b: Vec<f64> = (0..10_007).map(|i| (i as f64 * 0.91).cos() + 0.5).collect();
        // Reference: pairs of f64 products summed as a compensated (Kahan) sum.
        let (mut sum, mut c) = (0.0f64, 0.0f64);
        for (x, y) in a.iter().zip(&b) {
            let t = x * y - c;
            let s = sum + t;
            c = (s - sum) - t;
            sum = s;
        }
        let abs: f64 = a.iter().zip(&b).map(|(x, y)| (x * y).abs()).sum();
        assert!((dot(&a, &b) - sum).abs() <= 16.0 * f64::EPSILON * abs);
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
}
