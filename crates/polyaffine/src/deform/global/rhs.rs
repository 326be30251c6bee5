//! The target part of the global step's right-hand side as a precomputed sparse product:
//! b = D (base + J T), with J the (row, polygon, coefficient) terms of the face and
//! Dirichlet energies grouped by row (CSR), T the local step's targets and D the diagonal
//! scaling of the KKT system.
//!
//! Each row's terms keep the order in which `GlobalSystem::with_options` generated them,
//! and a row is summed alone (base, then its terms in that order, then the scaling), so the
//! result is the same bit for bit as the term-by-term loop it replaces and on any number of
//! threads.

use crate::mesh::Vec3;
use faer::Mat;
use nalgebra::Matrix3;

/// Row count from which [`TargetProduct::apply`] splits the rows over rayon's threads
/// (chunks of [`CHUNK_ROWS`]). Measured (docs/performance.md, "The rest of the loop"): on
/// six.off and YasIsland.off (2.0k, 2.7k rows, 20–50 µs) threads at every size were
/// slower, on dragon_quad.off (24.5k rows, 1.1 ms) no faster; the triangle grid (119k
/// rows) and the 100k-face PQ net (262k) gain from two threads.
pub(crate) const PARALLEL_MIN_ROWS: usize = 65_536;
const CHUNK_ROWS: usize = 4096;

/// The terms b[row] += coef · T_p[:, coord], grouped by row.
pub(crate) struct TargetProduct {
    /// Terms of row r: `terms[row_ptr[r]..row_ptr[r + 1]]`.
    row_ptr: Vec<usize>,
    terms: Vec<(usize, Vec3)>,
}

impl TargetProduct {
    /// Groups (row, polygon, coefficient) terms by row, keeping their order within a row.
    pub(crate) fn new(n: usize, t_terms: &[(usize, usize, Vec3)]) -> Self {
        let mut row_ptr = vec![0usize; n + 1];
        for &(row, _, _) in t_terms {
            row_ptr[row + 1] += 1;
        }
        for r in 0..n {
            row_ptr[r + 1] += row_ptr[r];
        }
        let mut next = row_ptr.clone();
        let mut terms = vec![(0usize, Vec3::zeros()); t_terms.len()];
        for &(row, p, coef) in t_terms {
            terms[next[row]] = (p, coef);
            next[row] += 1;
        }
        TargetProduct { row_ptr, terms }
    }

    /// rhs[:, kk] = scale ⊙ (base[:, kk] + J T[:, coords[kk]]) for every coordinate.
    pub(crate) fn apply(
        &self,
        t: &[Matrix3<f64>],
        coords: &[usize],
        base: &Mat<f64>,
        scale: &[f64],
        rhs: &mut Mat<f64>,
    ) {
        use rayon::prelude::*;
        let n = self.row_ptr.len() - 1;
        assert!(base.nrows() == n && rhs.nrows() == n && scale.len() == n);
        let rows = |start: usize, out: &mut [&mut [f64]]| {
            for (i, r) in (start..start + out[0].len()).enumerate() {
                let terms = &self.terms[self.row_ptr[r]..self.row_ptr[r + 1]];
                for (kk, &coord) in coords.iter().enumerate() {
                    let mut v = base[(r, kk)];
                    for &(p, coef) in terms {
                        v += coef.dot(&t[p].column(coord));
                    }
                    out[kk][i] = v * scale[r];
                }
            }
        };
        // One slice per coordinate, cut into the same row chunks.
        let mut cols: Vec<std::slice::ChunksMut<'_, f64>> = rhs
            .col_iter_mut()
            .map(|c| {
                c.try_as_col_major_mut()
                    .expect("contiguous")
                    .as_slice_mut()
                    .chunks_mut(CHUNK_ROWS)
            })
            .collect();
        let chunks: Vec<(usize, Vec<&mut [f64]>)> = (0..n.div_ceil(CHUNK_ROWS))
            .map(|c| {
                let parts = cols
                    .iter_mut()
                    .map(|it| it.next().expect("chunk"))
                    .collect();
                (c * CHUNK_ROWS, parts)
            })
            .collect();
        if n < PARALLEL_MIN_ROWS {
            for (start, mut out) in chunks {
                rows(start, &mut out);
            }
        } else {
            chunks
                .into_par_iter()
                .for_each(|(start, mut out)| rows(start, &mut out));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The term-by-term loop `GlobalSystem::solve` had before the product: base, every
    /// term added in generation order, then the scaling.
    fn term_by_term(
        n: usize,
        t_terms: &[(usize, usize, Vec3)],
        t: &[Matrix3<f64>],
        coords: &[usize],
        base: &Mat<f64>,
        scale: &[f64],
    ) -> Mat<f64> {
        let mut rhs = base.clone();
        for &(row, p, coef) in t_terms {
            for (kk, &coord) in coords.iter().enumerate() {
                rhs[(row, kk)] += coef.dot(&t[p].column(coord));
            }
        }
        for j in 0..coords.len() {
            for i in 0..n {
                rhs[(i, j)] *= scale[i];
            }
        }
        rhs
    }

    /// Above the threshold, on one and on two threads, the product gives the term-by-term
    /// loop's right-hand side bit for bit (rows with no term, with one, and with many terms
    /// in scattered order; one and three coordinates).
    #[test]
    fn product_on_two_threads_equals_the_term_by_term_loop() {
        let n = 3 * PARALLEL_MIN_ROWS + 77;
        let np = 5000;
        let t: Vec<Matrix3<f64>> = (0..np)
            .map(|p| Matrix3::from_fn(|r, c| ((p * 9 + r * 3 + c) as f64 * 0.37).sin()))
            .collect();
        let mut t_terms = Vec::new();
        for k in 0..4 * n {
            let row = (k * 7919) % n;
            if row % 11 == 3 {
                continue; // rows without terms
            }
            let x = k as f64;
            t_terms.push((
                row,
                (k * 31) % np,
                Vec3::new((0.3 * x).sin(), (0.7 * x).cos(), 1e-3 * x),
            ));
        }
        let scale: Vec<f64> = (0..n)
            .map(|i| 1.0 + (i as f64 * 0.01).sin().abs())
            .collect();
        let product = TargetProduct::new(n, &t_terms);
        for coords in [vec![0, 1, 2], vec![2]] {
            let k = coords.len();
            let base = Mat::<f64>::from_fn(n, k, |i, j| ((i + 3 * j) as f64 * 0.013).cos());
            let expect = term_by_term(n, &t_terms, &t, &coords, &base, &scale);
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                let mut got = Mat::<f64>::zeros(n, k);
                pool.install(|| product.apply(&t, &coords, &base, &scale, &mut got));
                for j in 0..k {
                    for i in 0..n {
                        assert_eq!(
                            got[(i, j)].to_bits(),
                            expect[(i, j)].to_bits(),
                            "row {i}, column {j}, {threads} threads"
                        );
                    }
                }
            }
        }
    }
}
