//! The (approximate) null space of the per-coordinate compatibility matrix at the origin.
//!
//! # The matrix
//! With the maps eliminated ([`crate::affine`]), face f contributes its n_f − 3 rows
//! `row(f, r)` over (q_{v_0..v_{n−1}}, m_f). For an exactly planar face the m_f coefficient
//! is zero and the rows say "the new face is an affine image of the old one"; we keep only
//! their q part. That is the phantom condition of App. B made concrete: the normal fibre
//! is not a shape-space direction (it does not move a vertex), it is fixed afterwards by
//! the energies (see `ShapeSpace`). For a nearly planar face the dropped coefficient is of
//! the order of its planarity; the rows then describe affine images of the face's
//! projection onto its Newell plane, and the rest mesh itself satisfies them only up to
//! that planarity, which is what the tolerance below absorbs (§5.1).
//!
//! The result C is sparse, Σ(n_f − 3) rows over |V| columns, the same for x, y and z, with
//! orthonormal local rows (so its singular values are dimensionless and O(1) at most).
//!
//! # The method
//! We need the right singular vectors of C with σ ≤ τ: few of them, of a large sparse
//! matrix. Block inverse (subspace) iteration on K = CᵀC + μI with one sparse LDLᵀ
//! (`crate::linalg::SparseLdlt`) amplifies the directions with σ² ≪ μ... by
//! (σ_{b+1}² + μ)/(σ_i² + μ) per step, so with μ ≪ τ² the wanted block converges in two or
//! three steps. Each step orthonormalizes the block and performs the Rayleigh–Ritz step with
//! a thin SVD of C X (not XᵀKX, whose eigenvalues σ² would lose everything below
//! √ε ≈ 1e-8). If every vector of the block is null, the block was too small
//! (dependent constraints: the dimension exceeds the App. B count) and it grows.
//! What is stored is the factor L and a few |V| × b blocks (b the block width); nothing of
//! size |V|² is formed (`bench explore` reports the peak memory, `peak_rss_mb`).
//!
//! # Where the null space ends: the rank at a gap
//! A fixed threshold τ lands inside a continuum of singular values on real, nearly planar
//! meshes (six.off: 1.2e-4, 2.6e-4, 7.8e-4, … above the gap, `sigma_above_gap` in the
//! modes.json of `polyaffine explore six.off -o DIR`), so a count at a fixed τ among them
//! would depend on τ. [`RankRule::Gap`] (the default) instead cuts the computed
//! spectrum σ_0 ≤ σ_1 ≤ … at the largest ratio σ_k / max(σ_{k−1}, σ_floor) of
//! consecutive values inside a scale-aware window:
//! - σ_floor = [`SIGMA_FLOOR`] × max column norm of C is the round-off level; values below
//!   it count as zero (so ratios between two round-off values are not gaps);
//! - the largest kept value σ_{k−1} is at most [`SIGMA_KEEP_MAX`] = 1e-3 × that norm (a
//!   kept direction changes no face by more than 0.1 % of its displacement);
//! - the split stays out of the top eighth of the block, whose Ritz values converge
//!   last, and the block grows by half until the trusted values reach above that largest
//!   keepable value, so every candidate split has been seen.
//!
//! The dimension is called exact only when that ratio is at least [`EXACT_GAP`] = 1e3.

use crate::error::{Element, Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

/// The q part of the compatibility rows, in compressed rows over vertex columns.
#[derive(Debug, Clone)]
pub struct ConstraintMatrix {
    /// Number of columns (vertices).
    pub num_cols: usize,
    /// CSR row offsets into `cols`/`vals`.
    pub offsets: Vec<usize>,
    /// Column (vertex) of each entry.
    pub cols: Vec<usize>,
    /// Value of each entry.
    pub vals: Vec<f64>,
}

impl ConstraintMatrix {
    /// Number of rows.
    pub fn num_rows(&self) -> usize {
        self.offsets.len() - 1
    }
    /// The (column, value) entries of row i.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let r = self.offsets[i]..self.offsets[i + 1];
        self.cols[r.clone()]
            .iter()
            .copied()
            .zip(self.vals[r].iter().copied())
    }
    /// C x for every column of `x` (|V| × k) into a rows × k matrix.
    pub fn apply(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        let mut out = Mat::zeros(self.num_rows(), x.ncols());
        for j in 0..x.ncols() {
            let xc = x.col(j);
            for i in 0..self.num_rows() {
                let mut s = 0.0;
                for (c, v) in self.row(i) {
                    s += v * xc[c];
                }
                out[(i, j)] = s;
            }
        }
        out
    }
    /// ‖C x‖ for one vector.
    pub fn residual_norm(&self, x: &[f64]) -> f64 {
        (0..self.num_rows())
            .map(|i| self.row(i).map(|(c, v)| v * x[c]).sum::<f64>().powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

/// Singular values below this multiple of C's largest column norm are round-off.
pub const SIGMA_FLOOR: f64 = 1e-12;
/// The largest singular value a kept direction may have, relative to C's largest column
/// norm, under [`RankRule::Gap`].
pub const SIGMA_KEEP_MAX: f64 = 1e-3;
/// The smallest ratio (first dropped / last kept singular value) that makes the numerical
/// rank, and so the dimension, exact.
pub const EXACT_GAP: f64 = 1e3;

/// How the numerical rank of C is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RankRule {
    /// At the largest ratio of consecutive singular values in the window (module docs).
    Gap,
    /// Keep every direction with ‖C e‖ ≤ τ.
    Tolerance(f64),
}

/// What the null-space computation found.
#[derive(Debug, Clone)]
pub struct NullBasis {
    /// Orthonormal basis, |V| × k, ordered by increasing singular value.
    pub basis: Mat<f64>,
    /// Singular values ‖C e_i‖ of the kept vectors.
    pub kept_sigma: Vec<f64>,
    /// The smallest dropped singular value (None if nothing was dropped within the block,
    /// i.e. the whole space is kept).
    pub next_sigma: Option<f64>,
    /// The converged part of the computed spectrum, ascending (kept and dropped values).
    pub spectrum: Vec<f64>,
    /// next_sigma / max(largest kept, σ_floor); None when nothing was dropped.
    pub gap: Option<f64>,
    /// The round-off level σ_floor used for `gap`.
    pub sigma_floor: f64,
    /// Subspace iterations run.
    pub iterations: usize,
    /// Block size of the last iteration.
    pub block_size: usize,
}

/// The number of kept directions at the largest ratio of consecutive values of `sigma`
/// (ascending) within the window `1..=end`, and that ratio; None if every value up to
/// `end` is round-off (the null space may be larger than the block).
pub fn rank_at_gap(sigma: &[f64], end: usize, floor: f64, keep_max: f64) -> Option<(usize, f64)> {
    let end = end.min(sigma.len().saturating_sub(1));
    let mut best: Option<(usize, f64)> = None;
    for k in 1..=end {
        if sigma[k - 1] > keep_max {
            break;
        }
        let ratio = sigma[k] / sigma[k - 1].max(floor);
        if ratio > 1.0 && best.is_none_or(|(_, r)| ratio > r) {
            best = Some((k, ratio));
        }
    }
    best
}

fn orthonormalize(x: &Mat<f64>) -> Mat<f64> {
    x.qr().compute_thin_Q()
}

/// Deterministic pseudo-random block (xorshift), entries in [−1, 1].
pub(crate) fn random_block(n: usize, k: usize, seed: u64) -> Mat<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    Mat::from_fn(n, k, |_, _| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    })
}

/// The most multiply-adds forming CᵀC may take (Σ over rows of the row length squared):
/// one 1000-gon passes, a 1050-gon does not (test `one_thousand_gon_passes_the_budget`). The
/// energies' Hessian of such a face costs more (one 1000-gon: 3.1 s and 0.73 GB for the whole
/// `explore`, release build, load average 4.3: `python3 scripts/make_ngon.py 1000 ngon1000.obj`
/// then `/usr/bin/time -v polyaffine explore ngon1000.obj -o DIR`), growing with the cube of
/// its size, so this is where a single face stops being a reasonable problem.
pub const MAX_PRODUCT_WORK: f64 = 1.1e9;

fn too_large(work: f64, widest: usize) -> Error {
    Error::invalid_mesh(
        Element::Mesh,
        format!(
            "the shape space's constraint system is too large to form: CᵀC needs {work:.2e} \
         products (limit {MAX_PRODUCT_WORK:.1e}); its widest row couples {widest} vertices \
         (one face with that many corners); split very large faces first"
        ),
    )
}

/// The same bound, checked on the faces before any work (face f gives n_f − 3 rows over
/// its n_f corners): a 1100-gon is refused at once instead of after building its rows.
pub(crate) fn check_problem_size(faces: &crate::mesh::FaceList) -> Result<()> {
    let work: f64 = faces
        .iter()
        .map(|f| {
            let n = f.len() as f64;
            (n - 3.0) * n * n
        })
        .sum();
    if work > MAX_PRODUCT_WORK {
        let widest = faces.iter().map(|f| f.len()).max().unwrap_or(0);
        return Err(too_large(work, widest));
    }
    Ok(())
}

/// Right singular vectors of `c` spanning its numerical null space, chosen by `rule`.
/// `expected` (the App. B count) sizes the first block.
pub fn null_basis(c: &ConstraintMatrix, rule: RankRule, expected: usize) -> Result<NullBasis> {
    let n = c.num_cols;
    if n == 0 {
        return Err(Error::invalid_mesh(
            Element::Mesh,
            "the mesh has no vertices",
        ));
    }
    // K = CᵀC + μI, lower triangle, each entry summed once: the n − 3 rows of an n-gon are
    // dense over its n corners, so storing every row's outer product separately would keep
    // Σ |row|² ≈ n³ duplicates (3 GB for one 500-gon). The product's cost is still Σ |row|²
    // multiply-adds, so a problem beyond a fixed budget is refused instead of run for hours.
    // Memory: Σ over faces of (corners)², the size of the result.
    let work: f64 = (0..c.num_rows())
        .map(|i| ((c.offsets[i + 1] - c.offsets[i]) as f64).powi(2))
        .sum();
    if work > MAX_PRODUCT_WORK {
        let widest = (0..c.num_rows())
            .map(|i| c.offsets[i + 1] - c.offsets[i])
            .max()
            .unwrap_or(0);
        return Err(too_large(work, widest));
    }
    let mut entries = Vec::new();
    let mut values = Vec::new();
    let mut diag = vec![0.0; n];
    let mut i = 0;
    while i < c.num_rows() {
        // Consecutive rows over the same columns (one face's rows) give one dense Gram
        // block RᵀR, formed by a dense product.
        let cols = &c.cols[c.offsets[i]..c.offsets[i + 1]];
        let mut j = i + 1;
        while j < c.num_rows() && c.cols[c.offsets[j]..c.offsets[j + 1]] == *cols {
            j += 1;
        }
        let r = Mat::from_fn(j - i, cols.len(), |a, b| c.vals[c.offsets[i + a] + b]);
        let g = r.transpose() * &r;
        for (a, &ca) in cols.iter().enumerate() {
            for (b, &cb) in cols.iter().enumerate() {
                if ca >= cb {
                    entries.push((ca, cb));
                    values.push(g[(a, b)]);
                }
                if ca == cb {
                    diag[ca] += g[(a, b)];
                }
            }
        }
        i = j;
    }
    let max_diag = diag.iter().copied().fold(0.0, f64::max);
    let scale = if max_diag > 0.0 { max_diag } else { 1.0 };
    let floor = 1e-13 * scale;
    let mu = match rule {
        RankRule::Tolerance(tol) => (1e-4 * tol * tol).max(floor),
        RankRule::Gap => floor,
    };
    let sigma_floor = SIGMA_FLOOR * scale.sqrt();
    let keep_max = SIGMA_KEEP_MAX * scale.sqrt();
    for v in 0..n {
        entries.push((v, v));
        values.push(mu);
    }
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n])?;
    // Pivots that round-off pushes below the shift are replaced by it: the factor is then
    // of a slightly perturbed K, which only changes the iteration's speed, not its limit
    // (convergence is judged on C itself).
    ldlt.set_regularization(0.5 * mu, mu);
    ldlt.factorize(&pattern.matrix(&values)?)?;

    let mut b = (expected + (expected / 4).max(16)).max(24).min(n);
    let mut x = random_block(n, b, 1);
    let mut prev: Option<(usize, Vec<f64>)> = None;
    let mut iterations = 0;
    loop {
        iterations += 1;
        ldlt.solve_in_place(x.as_mut());
        let q = orthonormalize(&x);
        // Rayleigh–Ritz on C: thin SVD of C Q (rows × b), σ descending.
        let cq = c.apply(q.as_ref());
        let (sigma, v) = if cq.nrows() == 0 {
            (vec![0.0; b], Mat::<f64>::identity(b, b))
        } else {
            let svd = cq
                .thin_svd()
                .map_err(|e| Error::Numerical(format!("SVD failed: {e:?}")))?;
            let s = svd.S().column_vector();
            let mut sig: Vec<f64> = (0..b)
                .map(|i| if i < s.nrows() { s[i] } else { 0.0 })
                .collect();
            let mut vv = Mat::<f64>::zeros(b, b);
            let vm = svd.V();
            for j in 0..vm.ncols() {
                for i in 0..b {
                    vv[(i, j)] = vm[(i, j)];
                }
            }
            // A wide C Q (fewer rows than b) has b − rows exactly null directions: complete
            // the basis with the orthogonal complement.
            if vm.ncols() < b {
                let full = orthonormalize(&{
                    let mut m = vv.clone();
                    let r = random_block(b, b - vm.ncols(), 7);
                    for j in vm.ncols()..b {
                        for i in 0..b {
                            m[(i, j)] = r[(i, j - vm.ncols())];
                        }
                    }
                    m
                });
                vv = full;
                for s in sig.iter_mut().skip(vm.ncols()) {
                    *s = 0.0;
                }
            }
            (sig, vv)
        };
        // Ascending order.
        let mut order: Vec<usize> = (0..b).collect();
        order.sort_by(|&i, &j| sigma[i].total_cmp(&sigma[j]));
        let mut ritz = Mat::<f64>::zeros(n, b);
        {
            let mut vs = Mat::<f64>::zeros(b, b);
            for (new, &old) in order.iter().enumerate() {
                for i in 0..b {
                    vs[(i, new)] = v[(i, old)];
                }
            }
            matmul(
                ritz.as_mut(),
                Accum::Replace,
                q.as_ref(),
                vs.as_ref(),
                1.0,
                if n * b > 2_000_000 {
                    Par::rayon(0)
                } else {
                    Par::Seq
                },
            );
        }
        // Exact residuals ‖C e‖ of the Ritz vectors (more accurate than the SVD's), in
        // ascending order.
        let mut sig: Vec<f64> = (0..b)
            .map(|j| c.residual_norm(ritz.col_as_slice(j)))
            .collect();
        {
            let mut order: Vec<usize> = (0..b).collect();
            order.sort_by(|&i, &j| sig[i].total_cmp(&sig[j]));
            let sorted = Mat::from_fn(n, b, |i, j| ritz[(i, order[j])]);
            sig = order.iter().map(|&j| sig[j]).collect();
            ritz = sorted;
        }
        // The top of the block converges last: only the values below it are trusted.
        let reliable = if b == n {
            b
        } else {
            b - (b / 8).max(4).min(b - 1)
        };
        let kept = match rule {
            RankRule::Tolerance(tol) => sig.iter().filter(|&&s| s <= tol).count(),
            RankRule::Gap => match rank_at_gap(&sig, reliable - 1, sigma_floor, keep_max) {
                Some((k, _)) => k,
                // Every trusted value is round-off: all of them are kept (and the block
                // grows below if it is not the whole space).
                None => {
                    if sig[0] > keep_max {
                        0
                    } else if b == n {
                        n
                    } else {
                        reliable
                    }
                }
            },
        };
        // The trusted window must reach above the largest value that could be kept, or a
        // split further up was not seen: the space is larger than the block. Grow it.
        let ceiling = match rule {
            RankRule::Tolerance(tol) => tol,
            RankRule::Gap => keep_max,
        };
        if sig[reliable - 1] <= ceiling && b < n {
            x = grow_block(&ritz, n, b, iterations);
            b = x.ncols();
            prev = None;
            continue;
        }
        let next = if kept < b { sig[kept] } else { f64::INFINITY };
        // Converged when the split and every value up to the first dropped one are stable
        // (a not yet converged null vector can sit far above round-off for a step or two).
        // The growth test above runs at every step, so a top value that comes down below
        // the ceiling while these converge still grows the block.
        let watched = (kept + 1).min(b);
        let converged = match &prev {
            Some((k0, p0)) => {
                *k0 == kept
                    && (0..watched)
                        .all(|j| (p0[j] - sig[j]).abs() <= 1e-3 * sig[j].max(sigma_floor))
            }
            None => false,
        };
        if converged || iterations >= 40 {
            let mut basis = Mat::<f64>::zeros(n, kept);
            for j in 0..kept {
                basis.col_mut(j).copy_from(ritz.col(j));
            }
            return Ok(NullBasis {
                basis,
                kept_sigma: sig[..kept].to_vec(),
                next_sigma: next.is_finite().then_some(next),
                spectrum: sig[..reliable.max(kept)].to_vec(),
                gap: next
                    .is_finite()
                    .then(|| next / sig[..kept].last().copied().unwrap_or(0.0).max(sigma_floor)),
                sigma_floor,
                iterations,
                block_size: b,
            });
        }
        prev = Some((kept, sig.clone()));
        x = ritz;
    }
}

/// The Ritz block `ritz` (n × b) widened by half (at least 16 columns, at most to n) with
/// random ones.
fn grow_block(ritz: &Mat<f64>, n: usize, b: usize, iterations: usize) -> Mat<f64> {
    let extra = (b + (b / 2).max(16)).min(n) - b;
    let r = random_block(n, extra, 11 + iterations as u64);
    let mut grown = Mat::<f64>::zeros(n, b + extra);
    for j in 0..b {
        grown.col_mut(j).copy_from(ritz.col(j));
    }
    for j in 0..extra {
        grown.col_mut(b + j).copy_from(r.col(j));
    }
    grown
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::FaceList;

    fn one_face(n: usize) -> FaceList {
        let mut faces = FaceList::new();
        faces.push(&(0..n).collect::<Vec<_>>());
        faces
    }

    #[test]
    fn one_thousand_gon_passes_the_budget() {
        // The figures in MAX_PRODUCT_WORK's doc: (n − 3)·n² products for one n-gon.
        assert!(check_problem_size(&one_face(1000)).is_ok());
        let err = check_problem_size(&one_face(1050)).unwrap_err().to_string();
        assert!(err.contains("1050 vertices"), "{err}");
    }
}
