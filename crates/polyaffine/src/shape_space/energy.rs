//! Fairness energies in the ambient space (paper §3.3, §5): the similarity (ASAP) energy
//! and the Dirichlet energy of the per-face affine maps, in any weighted mix, with value,
//! gradient and sparse Hessian at any point (q, m).
//!
//! # Ambient variables
//! The maps are parametrized as in [`crate::affine`]: A_f = Σ_j op_j q_jᵀ + op_n m_fᵀ
//! (row-vector convention), linear in the vertex positions q and the normal image m_f.
//! Variables are ordered coordinate-major: q(v, c) = c·|V| + v, then
//! m(f, c) = 3|V| + c·|F| + f. Column c of every A_f depends only on coordinate c of q and
//! m, which is why the Dirichlet term separates into three identical scalar problems.
//!
//! # The energies
//! - Similarity: φ(A) = min_{s, R ∈ SO(3)} ‖A − sR‖², the squared distance to the
//!   similarities. Its minimizers are R = closest rotation (polar factor) and
//!   s = tr(RᵀA)/3, so by the envelope theorem ∇φ = 2(A − sR). Minimizing over the normal
//!   image m_f as well (the shape space does, see `ShapeSpace`) makes the normal row of
//!   A − sR vanish and leaves the in-plane Procrustes problem. For a fixed A the minimizer
//!   sR is the ASAP target of §3.1 ([`crate::deform::local::best_map`]).
//! - Dirichlet (eq. 5): Σ_fg w_fg ‖A_f − A_g‖² over interior edges, quadratic.
//!
//! Weights are those of `deform` ([`crate::affine::fairness_weights`]): the face weights are
//! a weighted mean (inverse area) and the Dirichlet weights |e|/|e*| over the total area, on
//! the mesh scaled to unit bounding-box diagonal, so the mix `similarity=1,dirichlet=1`
//! means the same as λ = 1 in `deform`.
//!
//! # The Hessian of φ away from the origin
//! d∇φ = 2(dA − ds R − s dR) with ds = tr(Rᵀ dA)/3 and dR = R\[ω\]×, where
//! (tr S · I − S) ω = axial(Rᵀ dA − dAᵀ R), S = RᵀA (differentiating RᵀA = Sᵀ). At a
//! similarity (in particular at the origin, A = I) this is 2 × the projector onto
//! trace-free symmetric matrices, positive semi-definite. Far from the similarities φ is not
//! convex; each face's 9×9 block is then projected onto the PSD cone (negative eigenvalues
//! clamped to zero), the standard projected-Newton choice, so that the intrinsic Hessian
//! stays positive semi-definite and its lowest eigenvectors stay meaningful. The projection
//! is exact (a no-op) wherever the block is already PSD; [`Fairness::hessian`] reports how
//! many blocks were projected.

use crate::affine::CompatibilitySystem;
use crate::deform::local::closest_rotation;
use crate::mesh::{PolyMesh, Vec3};
use faer::sparse::Triplet;
use nalgebra::{Matrix3, SMatrix};
use serde::{Deserialize, Serialize};

type Mat9 = SMatrix<f64, 9, 9>;

/// Weights of the energy mix F = similarity · F_sim + dirichlet · F_dir.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EnergyMix {
    /// Weight of the similarity term F_sim.
    pub similarity: f64,
    /// Weight of the Dirichlet term F_dir.
    pub dirichlet: f64,
}

impl Default for EnergyMix {
    fn default() -> Self {
        EnergyMix {
            similarity: 1.0,
            dirichlet: 1.0,
        }
    }
}

/// The fairness energy of one rest mesh (internal units), ready to be evaluated anywhere.
pub struct Fairness<'a> {
    pub(crate) compat: &'a CompatibilitySystem,
    pub(crate) mesh: &'a PolyMesh,
    pub(crate) face_weights: &'a [f64],
    pub(crate) dirichlet: &'a [(usize, usize, f64)],
    pub(crate) mix: EnergyMix,
}

/// A symmetric sparse Hessian as full (both triangles) triplets over the ambient variables.
pub struct Hessian {
    /// Number of ambient variables (rows and columns).
    pub dim: usize,
    /// Entries (both triangles; duplicates are summed).
    pub triplets: Vec<Triplet<usize, usize, f64>>,
    /// Faces whose similarity block was not PSD and was projected.
    pub projected_faces: usize,
}

impl Fairness<'_> {
    /// Number of position variables, 3 |V|.
    pub fn num_q(&self) -> usize {
        3 * self.mesh.num_vertices()
    }
    /// Number of ambient variables, 3 (|V| + |F|): positions, then the normal images m_f.
    pub fn num_vars(&self) -> usize {
        3 * (self.mesh.num_vertices() + self.mesh.num_faces())
    }

    /// Ambient index of local variable j (j < n: vertex j of the face, j = n: m_f), coord c.
    #[inline]
    fn var(&self, f: usize, face: &[usize], j: usize, c: usize) -> usize {
        let (nv, nf) = (self.mesh.num_vertices(), self.mesh.num_faces());
        if j < face.len() {
            c * nv + face[j]
        } else {
            3 * nv + c * nf + f
        }
    }

    /// A_f at the ambient point x (length `num_vars`).
    pub fn map(&self, x: &[f64], f: usize) -> Matrix3<f64> {
        let face = self.mesh.face(f);
        let op = self.compat.operator(f);
        let mut a = Matrix3::zeros();
        for (j, o) in op.iter().enumerate() {
            let z = Vec3::new(
                x[self.var(f, face, j, 0)],
                x[self.var(f, face, j, 1)],
                x[self.var(f, face, j, 2)],
            );
            a += o * z.transpose();
        }
        a
    }

    fn maps(&self, x: &[f64]) -> Vec<Matrix3<f64>> {
        (0..self.mesh.num_faces()).map(|f| self.map(x, f)).collect()
    }

    /// The energy at the ambient point x (length [`Fairness::num_vars`]).
    pub fn value(&self, x: &[f64]) -> f64 {
        let maps = self.maps(x);
        let mut e = 0.0;
        if self.mix.similarity != 0.0 {
            for (f, a) in maps.iter().enumerate() {
                let (r, s) = similarity_fit(a);
                e += self.mix.similarity * self.face_weights[f] * (a - r * s).norm_squared();
            }
        }
        if self.mix.dirichlet != 0.0 {
            for &(f, g, w) in self.dirichlet {
                e += self.mix.dirichlet * w * (maps[f] - maps[g]).norm_squared();
            }
        }
        e
    }

    /// ∇F at x (length `num_vars`).
    pub fn gradient(&self, x: &[f64]) -> Vec<f64> {
        let maps = self.maps(x);
        let mut g = vec![0.0; self.num_vars()];
        // dF/dz_j[c] = Σ_r op_j[r] G[r][c] for G = dF/dA.
        let mut scatter = |f: usize, gm: &Matrix3<f64>, sign: f64| {
            let face = self.mesh.face(f);
            for (j, o) in self.compat.operator(f).iter().enumerate() {
                let row = o.transpose() * gm;
                for c in 0..3 {
                    g[self.var(f, face, j, c)] += sign * row[c];
                }
            }
        };
        if self.mix.similarity != 0.0 {
            for (f, a) in maps.iter().enumerate() {
                let (r, s) = similarity_fit(a);
                let gm = (a - r * s) * (2.0 * self.mix.similarity * self.face_weights[f]);
                scatter(f, &gm, 1.0);
            }
        }
        if self.mix.dirichlet != 0.0 {
            for &(f, h, w) in self.dirichlet {
                let gm = (maps[f] - maps[h]) * (2.0 * self.mix.dirichlet * w);
                scatter(f, &gm, 1.0);
                scatter(h, &gm, -1.0);
            }
        }
        g
    }

    /// The Hessian at x, as full symmetric triplets (duplicates are to be summed).
    pub fn hessian(&self, x: &[f64]) -> Hessian {
        let mut t = Vec::new();
        let mut projected = 0;
        if self.mix.similarity != 0.0 {
            for f in 0..self.mesh.num_faces() {
                let a = self.map(x, f);
                let (mut h, was_projected) = similarity_hessian(&a);
                projected += was_projected as usize;
                h *= self.mix.similarity * self.face_weights[f];
                let face = self.mesh.face(f);
                let op = self.compat.operator(f);
                // H_z[(j,c),(k,d)] = Σ_{r,s} op_j[r] op_k[s] H_A[(r,c),(s,d)], vec(A) = 3r + c.
                for (j, oj) in op.iter().enumerate() {
                    for (k, ok) in op.iter().enumerate() {
                        for c in 0..3 {
                            for d in 0..3 {
                                let mut v = 0.0;
                                for r in 0..3 {
                                    for s in 0..3 {
                                        v += oj[r] * ok[s] * h[(3 * r + c, 3 * s + d)];
                                    }
                                }
                                t.push(Triplet::new(
                                    self.var(f, face, j, c),
                                    self.var(f, face, k, d),
                                    v,
                                ));
                            }
                        }
                    }
                }
            }
        }
        if self.mix.dirichlet != 0.0 {
            // 2w (u_a · u_b) between all local variables of f (u = op^f) and g (u = −op^g),
            // the same for each coordinate.
            let mut local: Vec<(usize, usize, Vec3)> = Vec::new();
            for &(f, g, w) in self.dirichlet {
                local.clear();
                for (p, sign) in [(f, 1.0), (g, -1.0)] {
                    for (j, o) in self.compat.operator(p).iter().enumerate() {
                        local.push((p, j, o * sign));
                    }
                }
                let s = 2.0 * self.mix.dirichlet * w;
                for &(p, j, u) in &local {
                    for &(p2, k, u2) in &local {
                        let v = s * u.dot(&u2);
                        for c in 0..3 {
                            t.push(Triplet::new(
                                self.var(p, self.mesh.face(p), j, c),
                                self.var(p2, self.mesh.face(p2), k, c),
                                v,
                            ));
                        }
                    }
                }
            }
        }
        Hessian {
            dim: self.num_vars(),
            triplets: t,
            projected_faces: projected,
        }
    }
}

/// (R, s): the closest similarity sR to A, R the closest rotation, s = tr(RᵀA)/3.
pub fn similarity_fit(a: &Matrix3<f64>) -> (Matrix3<f64>, f64) {
    let r = closest_rotation(a);
    let s = (r.transpose() * a).trace() / 3.0;
    (r, s)
}

/// The 9×9 Hessian of φ(A) = min ‖A − sR‖² (vec(A) index 3r + c), PSD-projected; the flag
/// says whether the projection changed it.
pub fn similarity_hessian(a: &Matrix3<f64>) -> (Mat9, bool) {
    let h = similarity_hessian_exact(a);
    let eig = h.symmetric_eigen();
    let scale = eig.eigenvalues.amax().max(f64::MIN_POSITIVE);
    if eig.eigenvalues.iter().all(|&l| l >= -1e-12 * scale) {
        return (h, false);
    }
    let clamped = eig.eigenvalues.map(|l| l.max(0.0));
    let p = eig.eigenvectors * Mat9::from_diagonal(&clamped) * eig.eigenvectors.transpose();
    ((p + p.transpose()) * 0.5, true)
}

/// The exact (symmetrized) 9×9 Hessian of φ. φ(A) = ‖A‖² − tr(RᵀA)²/3 is not convex: off
/// the similarities this Hessian has a negative eigenvalue of the order of the distance.
pub fn similarity_hessian_exact(a: &Matrix3<f64>) -> Mat9 {
    let (r, s) = similarity_fit(a);
    let sm = r.transpose() * a;
    let sm = (sm + sm.transpose()) * 0.5;
    let k = Matrix3::identity() * sm.trace() - sm;
    let kinv = k.try_inverse();
    let mut h = Mat9::zeros();
    for col in 0..9 {
        let mut da = Matrix3::zeros();
        da[(col / 3, col % 3)] = 1.0;
        let ds = (r.transpose() * da).trace() / 3.0;
        let skew = r.transpose() * da - da.transpose() * r;
        let axial = Vec3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
        // Where two singular values sum to zero the rotation is not differentiable; leave
        // its derivative out there (the PSD projection below keeps the result usable).
        let dr = match kinv {
            Some(ki) => r * (ki * axial).cross_matrix(),
            None => Matrix3::zeros(),
        };
        let dg = (da - r * ds - dr * s) * 2.0;
        for row in 0..9 {
            h[(row, col)] = dg[(row / 3, row % 3)];
        }
    }
    (h + h.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    fn phi(a: &Matrix3<f64>) -> f64 {
        let (r, s) = similarity_fit(a);
        (a - r * s).norm_squared()
    }

    #[test]
    fn similarity_hessian_matches_finite_differences_of_the_gradient() {
        let a = Matrix3::new(1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3);
        let h = similarity_hessian_exact(&a);
        let grad = |a: &Matrix3<f64>| {
            let (r, s) = similarity_fit(a);
            (a - r * s) * 2.0
        };
        let eps = 1e-6;
        for col in 0..9 {
            let mut d = Matrix3::zeros();
            d[(col / 3, col % 3)] = eps;
            let fd = (grad(&(a + d)) - grad(&(a - d))) / (2.0 * eps);
            for row in 0..9 {
                let e = (fd[(row / 3, row % 3)] - h[(row, col)]).abs();
                assert!(e < 1e-6, "({row},{col}): {e}");
            }
        }
        // And the gradient is that of φ.
        let g = grad(&a);
        for k in 0..9 {
            let mut d = Matrix3::zeros();
            d[(k / 3, k % 3)] = eps;
            let fd = (phi(&(a + d)) - phi(&(a - d))) / (2.0 * eps);
            assert!((fd - g[(k / 3, k % 3)]).abs() < 1e-8);
        }
    }

    #[test]
    fn far_from_the_similarities_the_hessian_is_projected_to_psd() {
        // Here the exact Hessian has eigenvalues −0.33 and −0.05.
        let a = Matrix3::new(1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3);
        let (h, projected) = similarity_hessian(&a);
        assert!(projected);
        let eig = h.symmetric_eigen().eigenvalues;
        assert!(eig.iter().all(|&l| l >= -1e-12 * eig.amax()), "{eig}");
    }

    #[test]
    fn hessian_at_identity_is_twice_the_tracefree_symmetric_projector() {
        let (h, _) = similarity_hessian(&Matrix3::identity());
        let eig = h.symmetric_eigen();
        let mut l: Vec<f64> = eig.eigenvalues.iter().copied().collect();
        l.sort_by(f64::total_cmp);
        // 3 skew + 1 trace directions are free, 5 trace-free symmetric ones cost 2.
        for (i, v) in l.iter().enumerate() {
            let want = if i < 4 { 0.0 } else { 2.0 };
            assert!((v - want).abs() < 1e-12, "{l:?}");
        }
    }
}
