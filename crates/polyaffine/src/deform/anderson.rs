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

/// ⟨a, b⟩ as one running sum. Eight interleaved partial sums (vectorized) took Anderson
/// on the 200 × 200 triangle grid from 6.3–6.9 to 5.8–5.9 ms per iteration, but their other
/// rounding changed the 100k-face PQ net's least-squares compromise: 20 iterations
/// instead of 15 (docs/performance.md, "Both cores"); not kept.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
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
}
