//! The rigidity energy of the planar space (`deform::planar_space`): edge springs on the
//! face-boundary edges whose targets come from a local step, its value, its local step
//! and its exact per-face Hessian.
//!
//! Per face f with a free vertex and per boundary edge (i, j) of f, with e = x_i − x_j,
//! d = p_i − p_j (normalized rest) and w = 1 / (N |d|²) (N the number of face-edge pairs):
//!
//! ```text
//!   E(x) = Σ_f Σ_{(i,j) ∈ ∂f} w [ α ½ |e − T_f d|²  +  (1 − α) ½ (|e| − |d|)² ]
//! ```
//!
//! The first term is the edge-based ARAP energy with one rotation T_f = R_f per face (ASAP:
//! a similarity s_f R_f; Sorkine & Alexa 2007 with face cells); the second the mass-spring
//! energy of the edge lengths, ½ Σ w (|e| − |d|)² = ½ Σ (|e|/|d| − 1)² / N, the squared
//! relative strain. Both are minima over local variables of springs ½ w |e − r|²: the face
//! term over T_f (r = T_f d), the length term over the unit direction u (r = |d| u, best u =
//! e / |e|), so the planarizer's springs with targets set by [`PlanarEnergy::targets`] carry
//! both (an interior edge has springs in both its faces). α (`face_weight`) keeps the
//! faces' shear and bending modes stiff, which edge lengths alone leave free.

use super::local::{Energy, best_map};
use crate::mesh::{FaceList, Vec3};
use crate::planarize::LocalStep;
use nalgebra::allocator::Allocator;
use nalgebra::{
    Const, DMatrix, DefaultAllocator, Dim, DimDiff, DimSub, Dyn, Matrix3, OMatrix, OVector, U1, U3,
};
use std::cell::RefCell;

/// A square matrix of dimension D (dynamic, or fixed for the quads).
type Square<D> = OMatrix<f64, D, D>;

/// One face's springs: `first..first + rotation` carry the face map, the next `length`
/// the edge lengths; `local` holds each spring's (i, j) as positions in the face.
pub(super) struct FaceSprings {
    /// Position in `PlanarEnergy::groups` (the face index).
    index: usize,
    first: usize,
    rotation: usize,
    length: usize,
    degree: usize,
    local: Vec<(usize, usize)>,
}

impl FaceSprings {
    fn count(&self) -> usize {
        self.rotation + self.length
    }
}

/// The springs of the energy, grouped by face (every mesh face, in order, so the group
/// index is the face index the planarizer's Hessian corrections use).
pub(super) struct PlanarEnergy {
    energy: Energy,
    /// (i, j, weight) per spring, the planarizer's springs.
    pub(super) springs: Vec<(usize, usize, f64)>,
    /// Per spring: normalized rest difference p_i − p_j.
    rest: Vec<Vec3>,
    groups: Vec<FaceSprings>,
    /// Per face group: the cross-covariance S of the last [`Self::face_map`] and its
    /// (T, R). The SQP asks for the map twice at every accepted point (its targets, then
    /// the Hessian), and the polar decomposition (an SVD) is a large share of a face's
    /// work; a bitwise-equal S gives the same map, so the cache changes no result.
    last_map: RefCell<Vec<Option<FaceMap>>>,
}

/// A face's S and its map (T, R), see [`PlanarEnergy::face_map`].
#[derive(Clone, Copy)]
struct FaceMap {
    s: Matrix3<f64>,
    t: Matrix3<f64>,
    r: Matrix3<f64>,
}

impl PlanarEnergy {
    /// The springs on every face with a vertex that is not `held`, over the normalized
    /// rest positions `rest`; `face_weight` is α ∈ [0, 1] (1: face maps only, 0: edge
    /// lengths only).
    pub(super) fn new(
        energy: Energy,
        faces: &FaceList,
        held: &[bool],
        rest: &[Vec3],
        face_weight: f64,
    ) -> PlanarEnergy {
        let mut springs = Vec::new();
        let mut spring_rest = Vec::new();
        let mut groups = Vec::new();
        for face in faces.iter() {
            let first = springs.len();
            let mut local = Vec::new();
            let (mut rotation, mut length) = (0, 0);
            if face.iter().any(|&v| !held[v]) {
                let k = face.len();
                for (share, count) in [
                    (face_weight, &mut rotation),
                    (1.0 - face_weight, &mut length),
                ] {
                    if share <= 0.0 {
                        continue;
                    }
                    for a in 0..k {
                        let b = (a + 1) % k;
                        let (i, j) = (face[a], face[b]);
                        let d = rest[i] - rest[j];
                        springs.push((i, j, share / d.norm_squared()));
                        spring_rest.push(d);
                        local.push((a, b));
                        *count += 1;
                    }
                }
            }
            groups.push(FaceSprings {
                index: groups.len(),
                first,
                rotation,
                length,
                degree: face.len(),
                local,
            });
        }
        let pairs: usize = groups
            .iter()
            .map(|g| if g.count() > 0 { g.degree } else { 0 })
            .sum();
        let total = pairs.max(1) as f64;
        for s in &mut springs {
            s.2 /= total;
        }
        PlanarEnergy {
            energy,
            springs,
            rest: spring_rest,
            last_map: RefCell::new(vec![None; groups.len()]),
            groups,
        }
    }

    /// The face map T_f at x: its best rotation (ARAP) or similarity (ASAP) and the polar
    /// factor data (S, R) of the cross-covariance.
    fn face_map(&self, g: &FaceSprings, x: &[Vec3]) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
        // T maximising Σ w (x_i − x_j)·T d_ij: the cross-covariance S = Σ w e dᵀ. For
        // ARAP the closest rotation to S (polar factor); for ASAP, min Σ w |e − sRd|²
        // gives the same R and s = tr(RᵀS) / Σ w |d|².
        let mut s = Matrix3::zeros();
        let mut wd2 = 0.0;
        for k in g.first..g.first + g.rotation {
            let (i, j, w) = self.springs[k];
            let d = self.rest[k];
            s += (x[i] - x[j]) * d.transpose() * w;
            wd2 += w * d.norm_squared();
        }
        let mut cache = self.last_map.borrow_mut();
        if let Some(m) = cache[g.index].filter(|m| m.s == s) {
            return (m.t, m.s, m.r);
        }
        let r = best_map(Energy::Arap, &s);
        let t = match self.energy {
            Energy::Arap => r,
            Energy::Asap => r * ((r.transpose() * s).trace().max(0.0) / wd2),
        };
        cache[g.index] = Some(FaceMap { s, t, r });
        (t, s, r)
    }

    /// The local step at normalized x: the spring targets (T_f d for the face springs,
    /// |d| e/|e| for the length springs) and the energy E(x) with them (the true energy:
    /// the local step minimises over the local variables exactly).
    pub(super) fn targets(&self, x: &[Vec3]) -> (Vec<Vec3>, f64) {
        let mut targets = vec![Vec3::zeros(); self.springs.len()];
        let mut e = 0.0;
        for g in &self.groups {
            if g.count() == 0 {
                continue;
            }
            if g.rotation > 0 {
                let (t, _, _) = self.face_map(g, x);
                for k in g.first..g.first + g.rotation {
                    targets[k] = t * self.rest[k];
                }
            }
            for k in g.first + g.rotation..g.first + g.count() {
                let (i, j, _) = self.springs[k];
                let d = x[i] - x[j];
                let len = d.norm();
                // A collapsed edge has every direction as its minimiser; keep the rest one.
                targets[k] = if len > 0.0 {
                    d * (self.rest[k].norm() / len)
                } else {
                    self.rest[k]
                };
            }
            for k in g.first..g.first + g.count() {
                let (i, j, w) = self.springs[k];
                e += 0.5 * w * (x[i] - x[j] - targets[k]).norm_squared();
            }
        }
        (targets, e)
    }

    /// The exact Hessian of face f's share of E at x minus the springs' part K_f (dense over
    /// the face's vertices in face order, 3k × 3k), projected so that K_f + correction ⪰ 0
    /// (projected Newton) where it is not already.
    ///
    /// Face term (ARAP): with S = Σ w e dᵀ, R its polar factor and P = RᵀS (symmetric),
    /// E_f = ½ Σ w (|e|² + |d|²) − φ(S), φ(S) = max_R tr(RᵀS), ∇φ = R. Differentiating
    /// S = RP with Rᵀ dR = [ω]×: the skew part of RᵀdS is [ω]×P + P[ω]× = [Gω]× with G =
    /// tr(P) I − P, so d²φ = ⟨dR, dS⟩ = aᵀ G⁻¹ a with a = axial(RᵀdS − dSᵀR) = Σ w [d]× Rᵀ de.
    /// Hence the Hessian is K_f − Bᵀ G⁻¹ B with B de = a. (ASAP: none, its springs' matrix
    /// is a majoriser, so its face steps are local-global steps.)
    ///
    /// Length term: ½ w (|e| − l)² has Hessian w (I − (l/|e|)(I − ûûᵀ)) in e, û = e/|e|:
    /// the correction is −w (l/|e|)(I − ûûᵀ), negative across a compressed edge's
    /// direction beyond w (the buckling modes).
    ///
    /// Both are checked against finite differences of the gradient in the tests below.
    pub(super) fn hessian_correction(&self, g: &FaceSprings, x: &[Vec3]) -> Option<DMatrix<f64>> {
        // Quads (most faces of the edits) on stack matrices: the same operations in the same
        // order, without the heap allocations of the dynamic matrices.
        if g.degree == 4 {
            let (kf, correction) = self.exact_hessian_in(g, x, Const::<12>)?;
            let h = kf + correction;
            let out = if semi_definite(&h, &kf) {
                correction
            } else {
                positive_part_without_translations(&h, 4) - kf
            };
            return Some(DMatrix::from_column_slice(12, 12, out.as_slice()));
        }
        let (kf, correction) = self.exact_hessian(g, x)?;
        let h = &kf + &correction;
        if semi_definite(&h, &kf) {
            return Some(correction);
        }
        Some(positive_part_without_translations(&h, g.degree) - kf)
    }

    /// The springs' matrix K_f of face f and the exact Hessian's difference from it (both
    /// dense over the face's vertices in face order), see [`Self::hessian_correction`].
    fn exact_hessian(&self, g: &FaceSprings, x: &[Vec3]) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        self.exact_hessian_in(g, x, Dyn(3 * g.degree))
    }

    /// [`Self::exact_hessian`] in matrices of dimension `dim` = 3k (dynamic, or fixed for
    /// the quads).
    fn exact_hessian_in<D: Dim>(
        &self,
        g: &FaceSprings,
        x: &[Vec3],
        dim: D,
    ) -> Option<(Square<D>, Square<D>)>
    where
        DefaultAllocator: Allocator<D, D> + Allocator<U3, D> + Allocator<D, U3>,
    {
        if g.count() == 0 {
            return None;
        }
        let mut kf = OMatrix::<f64, D, D>::zeros_generic(dim, dim);
        for (k, &(la, lb)) in (g.first..g.first + g.count()).zip(&g.local) {
            let w = self.springs[k].2;
            for c in 0..3 {
                kf[(3 * la + c, 3 * la + c)] += w;
                kf[(3 * lb + c, 3 * lb + c)] += w;
                kf[(3 * la + c, 3 * lb + c)] -= w;
                kf[(3 * lb + c, 3 * la + c)] -= w;
            }
        }
        let mut correction = OMatrix::<f64, D, D>::zeros_generic(dim, dim);
        if g.rotation > 0 && self.energy == Energy::Arap {
            let (_, s, r) = self.face_map(g, x);
            let p = r.transpose() * s;
            let p = (p + p.transpose()) * 0.5;
            let gm = Matrix3::identity() * p.trace() - p;
            let ginv = gm.cholesky()?.inverse();
            let mut b = OMatrix::<f64, U3, D>::zeros_generic(U3, dim);
            for (k, &(la, lb)) in (g.first..g.first + g.rotation).zip(&g.local) {
                let w = self.springs[k].2;
                let block = self.rest[k].cross_matrix() * r.transpose() * w;
                for (l, sign) in [(la, 1.0), (lb, -1.0)] {
                    let mut dst = b.fixed_view_mut::<3, 3>(0, 3 * l);
                    dst += block * sign;
                }
            }
            correction -= b.transpose() * ginv * &b;
        }
        for (k, &(la, lb)) in
            (g.first + g.rotation..g.first + g.count()).zip(&g.local[g.rotation..])
        {
            let (i, j, w) = self.springs[k];
            let e = x[i] - x[j];
            let len = e.norm();
            if len <= 0.0 {
                continue;
            }
            let u = e / len;
            let c = (Matrix3::identity() - u * u.transpose()) * (-w * self.rest[k].norm() / len);
            for (ra, rb, sign) in [(la, la, 1.0), (lb, lb, 1.0), (la, lb, -1.0), (lb, la, -1.0)] {
                let mut dst = correction.fixed_view_mut::<3, 3>(3 * ra, 3 * rb);
                dst += c * sign;
            }
        }
        Some((kf, correction))
    }
}

/// Nothing to project when H + εI has a Cholesky factorization (H ⪰ −εI; H is at best
/// semi-definite, the translations are in its null space): this skips the eigen
/// decomposition where it would change nothing. ε = 1e-12 × the mean diagonal of the
/// springs' matrix K_f, far below the scale of the step's matrix.
fn semi_definite<D: Dim>(h: &OMatrix<f64, D, D>, kf: &OMatrix<f64, D, D>) -> bool
where
    DefaultAllocator: Allocator<D, D>,
{
    let (n, _) = h.shape_generic();
    let eps = 1e-12 * kf.trace() / n.value() as f64;
    let shifted = h + OMatrix::<f64, D, D>::identity_generic(n, n) * eps;
    shifted.cholesky().is_some()
}

/// The positive part V max(Λ, 0) Vᵀ of a face's Hessian H (3k × 3k, vertex-major over its
/// k vertices), whose null space holds the three translations exactly (every term depends
/// on differences x_i − x_j only). Their eigenvalue is 0 and stays 0, so the eigen
/// decomposition is taken in their orthogonal complement only: with the Householder
/// reflection P_k = I − β v vᵀ that swaps 1/√k (1, …, 1) and e_k, P = P_k ⊗ I₃ maps the
/// translations to the last three coordinates, where PHP vanishes, and the leading
/// 3(k − 1) block M = Y Λ Yᵀ of PHP gives H₊ = H + Σ_{λ < 0} |λ| z zᵀ with z = P [y; 0]
/// (only the negative pairs: a few rank-one updates, no dense product). PHP itself is a
/// rank-3 update of H. The same matrix as the full decomposition's up to round-off (a
/// unit test compares the two), at (3k − 3)³ instead of (3k)³ for the eigen decomposition.
/// Generic over the dimension: quads use stack matrices (12 × 12, no heap allocation; the
/// quads of the planar space's edits spent most of the face Hessians' time here), the
/// other polygons dynamic ones, with the same operations in the same order (unit test
/// `quad_positive_part_matches_the_general_one`).
fn positive_part_without_translations<D>(h: &Square<D>, k: usize) -> Square<D>
where
    D: DimSub<U3>,
    DimDiff<D, U3>: DimSub<U1>,
    DefaultAllocator: Allocator<D, D>
        + Allocator<D, U3>
        + Allocator<U3, D>
        + Allocator<D>
        + Allocator<DimDiff<D, U3>, DimDiff<D, U3>>
        + Allocator<DimDiff<D, U3>>
        + Allocator<DimDiff<DimDiff<D, U3>, U1>>,
{
    let (n, _) = h.shape_generic();
    let m = n.sub(U3);
    let mut v = vec![1.0 / (k as f64).sqrt(); k];
    v[k - 1] -= 1.0;
    let beta = 2.0 / v.iter().map(|a| a * a).sum::<f64>();
    // V = v ⊗ I₃ (n × 3), P = I − β V Vᵀ; PHP = H − β V (HV)ᵀ − β (HV) Vᵀ + β² V (VᵀHV) Vᵀ.
    let vm = OMatrix::<f64, D, U3>::from_fn_generic(
        n,
        U3,
        |r, c| {
            if r % 3 == c { v[r / 3] } else { 0.0 }
        },
    );
    let hv = h * &vm;
    let vhv = vm.transpose() * &hv;
    let mut php = h - (&vm * hv.transpose() + &hv * vm.transpose()) * beta;
    php += &vm * vhv * vm.transpose() * (beta * beta);
    let eig = php
        .generic_view((0, 0), (m, m))
        .into_owned()
        .symmetric_eigen();
    let mut positive = h.clone();
    for (j, &l) in eig.eigenvalues.iter().enumerate() {
        if l < 0.0 {
            let mut z = OVector::<f64, D>::zeros_generic(n, Const::<1>);
            z.generic_view_mut((0, 0), (m, Const::<1>))
                .copy_from(&eig.eigenvectors.column(j));
            let vz = vm.transpose() * &z;
            z -= &vm * vz * beta;
            positive.ger(-l, &z, &z, 1.0);
        }
    }
    positive
}

/// Penalty factor of the SQP's optimality phase for this energy (the planarizer's default
/// is 1e2). The penalty ρ (the inverse regularisation of the multiplier block) also acts
/// on nearly dependent planarity constraints (singular value σ small), where ρσ² caps the
/// step: along a tangent direction in which E is nearly flat the steps stayed a fraction of
/// the way to the minimum, and YasIsland's bend crept for 100 iterations without
/// converging. 1e-2 made the three edits of docs/planar-space.md converge (1e-1 gave a
/// worse local minimum on quadmesh); with the present SQP (Gauss–Newton fallback,
/// one-factorization retraction, bending term) 3e-3 takes fewer factorizations on all
/// three: six lift 33 → 33, quadmesh bend 75 → 50, YasIsland bend 36 → 30, the same
/// minima (the scan over 1e-3…3e-2 is in docs/planar-space.md, "Penalty").
const PENALTY_FACTOR: f64 = 3e-3;

impl LocalStep for PlanarEnergy {
    fn penalty_factor(&self) -> Option<f64> {
        Some(PENALTY_FACTOR)
    }

    fn targets(&self, x: &[Vec3]) -> Vec<Vec3> {
        PlanarEnergy::targets(self, x).0
    }

    fn hessian_corrections(&self, x: &[Vec3], _targets: &[Vec3]) -> Vec<Option<DMatrix<f64>>> {
        if self.energy == Energy::Asap && self.groups.iter().all(|g| g.length == 0) {
            return Vec::new();
        }
        self.groups
            .iter()
            .map(|g| self.hessian_correction(g, x))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// The springs' gradient at x with the local step's targets there (envelope theorem).
    fn gradient(energy: &PlanarEnergy, x: &[Vec3]) -> Vec<Vec3> {
        let (targets, _) = energy.targets(x);
        let mut g = vec![Vec3::zeros(); x.len()];
        for (&(i, j, w), r) in energy.springs.iter().zip(&targets) {
            let f = (x[i] - x[j] - r) * w;
            g[i] += f;
            g[j] -= f;
        }
        g
    }

    /// A mildly deformed pentagon (rest and deformed positions).
    fn pentagon() -> (Vec<Vec3>, Vec<Vec3>) {
        let rest: Vec<Vec3> = (0..5)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 5.0;
                Vec3::new(t.cos(), 0.8 * t.sin(), 0.05 * (2.0 * t).sin())
            })
            .collect();
        let rot = *nalgebra::Rotation3::from_euler_angles(0.4, -0.3, 0.9).matrix();
        let x = rest
            .iter()
            .enumerate()
            .map(|(k, p)| rot * p * 1.1 + Vec3::new(0.03 * k as f64, -0.02, 0.04 * (k % 2) as f64))
            .collect();
        (rest, x)
    }

    /// K_f + correction is the Hessian of the face's energy: compared with central
    /// differences of the gradient on the deformed pentagon, along several directions,
    /// where the projection to ⪰ 0 is inactive (the pentagon is stretched, 1.1×), for the
    /// face term, the length term and a mix. The gradient itself is checked against
    /// central differences of the energy.
    #[test]
    fn hessian_and_gradient_match_finite_differences() {
        let (rest, x) = pentagon();
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2, 3, 4]);
        let held = vec![false; 5];
        for alpha in [1.0, 0.0, 0.3] {
            let energy = PlanarEnergy::new(Energy::Arap, &faces, &held, &rest, alpha);
            let correction = energy.hessian_correction(&energy.groups[0], &x).unwrap();
            let mut kf = DMatrix::<f64>::zeros(15, 15);
            for &(i, j, w) in &energy.springs {
                for c in 0..3 {
                    kf[(3 * i + c, 3 * i + c)] += w;
                    kf[(3 * j + c, 3 * j + c)] += w;
                    kf[(3 * i + c, 3 * j + c)] -= w;
                    kf[(3 * j + c, 3 * i + c)] -= w;
                }
            }
            let h = &kf + &correction;
            // The exact Hessian differs from K_f (else this test could not fail).
            assert!(
                correction.norm() > 1e-2 * kf.norm(),
                "alpha {alpha}: {}",
                correction.norm()
            );
            let eps = 1e-6;
            for dir in 0..6 {
                let v: Vec<Vec3> = (0..5)
                    .map(|k| {
                        let s = (dir * 5 + k) as f64;
                        Vec3::new((1.3 * s).sin(), (0.7 * s).cos(), (2.1 * s).sin())
                    })
                    .collect();
                let shifted = |sign: f64| -> Vec<Vec3> {
                    x.iter()
                        .zip(&v)
                        .map(|(p, d)| p + d * (sign * eps))
                        .collect()
                };
                let (xp, xm) = (shifted(1.0), shifted(-1.0));
                let (gp, gm) = (gradient(&energy, &xp), gradient(&energy, &xm));
                let vv =
                    nalgebra::DVector::from_iterator(15, v.iter().flat_map(|p| [p.x, p.y, p.z]));
                let hv = &h * &vv;
                let mut err = 0.0f64;
                let mut scale = 0.0f64;
                for k in 0..5 {
                    let fd = (gp[k] - gm[k]) / (2.0 * eps);
                    for c in 0..3 {
                        err = err.max((fd[c] - hv[3 * k + c]).abs());
                        scale = scale.max(fd[c].abs());
                    }
                }
                assert!(
                    err <= 1e-6 * scale.max(1.0),
                    "alpha {alpha}, direction {dir}: {err:e} (scale {scale:e})"
                );
                // Directional derivative of E against the gradient.
                let fd_e = (energy.targets(&xp).1 - energy.targets(&xm).1) / (2.0 * eps);
                let g = gradient(&energy, &x);
                let gv: f64 = g.iter().zip(&v).map(|(a, b)| a.dot(b)).sum();
                assert!(
                    (fd_e - gv).abs() <= 1e-7 * gv.abs().max(1e-3),
                    "alpha {alpha}, direction {dir}: dE {fd_e:e} vs g·v {gv:e}"
                );
            }
        }
    }

    /// A compressed edge makes the length term indefinite: the exact Hessian has a negative
    /// eigenvalue, and the correction is projected so that K_f + correction ⪰ 0.
    #[test]
    fn compressed_edges_are_projected_to_positive_semidefinite() {
        let (rest, x) = pentagon();
        let x: Vec<Vec3> = x.iter().map(|p| p * 0.5).collect();
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2, 3, 4]);
        let energy = PlanarEnergy::new(Energy::Arap, &faces, &[false; 5], &rest, 0.0);
        let (kf, exact) = energy.exact_hessian(&energy.groups[0], &x).unwrap();
        let exact_min = (&kf + &exact).symmetric_eigen().eigenvalues.min();
        assert!(exact_min < -1e-3 * kf.norm(), "{exact_min:e}");
        let correction = energy.hessian_correction(&energy.groups[0], &x).unwrap();
        let min = (&kf + &correction).symmetric_eigen().eigenvalues.min();
        assert!(min >= -1e-12 * kf.norm(), "{min:e}");
    }

    /// The projection taken in the complement of the translations is the full eigen
    /// decomposition's positive part (computed here on the whole 3k × 3k matrix), on a
    /// compressed face (length term) and a sheared one (face term, α = 1).
    #[test]
    fn projection_without_translations_is_the_full_positive_part() {
        let (rest, x) = pentagon();
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2, 3, 4]);
        let compressed: Vec<Vec3> = x.iter().map(|p| p * 0.5).collect();
        let sheared: Vec<Vec3> = x
            .iter()
            .map(|p| Vec3::new(p.x + 0.6 * p.y, p.y, p.z))
            .collect();
        let mut indefinite = 0;
        for (alpha, x) in [(0.0, &compressed), (1.0, &sheared), (0.3, &compressed)] {
            let energy = PlanarEnergy::new(Energy::Arap, &faces, &[false; 5], &rest, alpha);
            let (kf, exact) = energy.exact_hessian(&energy.groups[0], x).unwrap();
            let h = &kf + &exact;
            let eig = h.clone().symmetric_eigen();
            if eig.eigenvalues.min() < -1e-6 * h.norm() {
                indefinite += 1;
            }
            let clamped = eig.eigenvalues.map(|l| l.max(0.0));
            let full =
                &eig.eigenvectors * DMatrix::from_diagonal(&clamped) * eig.eigenvectors.transpose();
            let deflated = positive_part_without_translations(&h, 5);
            let err = (&deflated - &full).norm();
            assert!(
                err <= 1e-12 * h.norm(),
                "alpha {alpha}: {err:e} vs {:e}",
                h.norm()
            );
        }
        assert!(indefinite >= 2, "{indefinite}");
    }

    /// The quad's positive part on stack matrices (12 × 12) is the dynamic matrices' one,
    /// bit for bit, on compressed and sheared quads (whose Hessians are indefinite, so the clamping runs).
    #[test]
    fn quad_positive_part_matches_the_general_one() {
        let rest = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(0.3, 0.02, 0.0),
            Vec3::new(0.32, 0.27, 0.01),
            Vec3::new(-0.01, 0.25, 0.0),
        ];
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2, 3]);
        let compressed: Vec<Vec3> = rest.iter().map(|p| p * 0.6).collect();
        let sheared: Vec<Vec3> = rest
            .iter()
            .map(|p| Vec3::new(p.x + 0.7 * p.y, 1.3 * p.y, p.z + 0.2 * p.x))
            .collect();
        let mut clamped = 0;
        for (alpha, x) in [
            (0.0, &compressed),
            (1.0, &sheared),
            (0.2, &compressed),
            (0.2, &sheared),
        ] {
            let energy = PlanarEnergy::new(Energy::Arap, &faces, &[false; 4], &rest, alpha);
            let (kf, exact) = energy.exact_hessian(&energy.groups[0], x).unwrap();
            let h = &kf + &exact;
            let general = positive_part_without_translations(&h, 4);
            if general != h {
                clamped += 1;
            }
            let quad = positive_part_without_translations(
                &SMatrix::<f64, 12, 12>::from_column_slice(h.as_slice()),
                4,
            );
            assert_eq!(quad.as_slice(), general.as_slice(), "alpha {alpha}");
        }
        assert!(clamped >= 2, "{clamped}");
    }
}
