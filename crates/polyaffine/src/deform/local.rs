//! The local step (paper §3.1): the closest rigid or similarity map to a face's current
//! affine map.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// Polygon count from which [`fit_polygons`] runs on rayon's threads. A set value, not a
/// measured crossover (docs/performance.md, "Both cores"): the meshes below it (six.off,
/// YasIsland.off) spend 0.2–0.3 ms in the local step; on the 79 k-triangle grid two
/// threads take it from 23 to 15–19 ms.
pub(crate) const PARALLEL_MIN_POLYGONS: usize = 4096;

/// A rotation as a unit quaternion (w, x, y, z): the local step's warm start, one per
/// polygon, kept from one evaluation to the next.
pub(crate) type Quat = [f64; 4];

/// The identity rotation.
pub(crate) const IDENTITY: Quat = [1.0, 0.0, 0.0, 0.0];

/// The local step's per-polygon outputs, written in place (buffers reused between
/// evaluations, so no page faults): its map, its target, its rotation and its weighted
/// face term.
pub(crate) struct Fits<'a> {
    pub maps: &'a mut [Matrix3<f64>],
    pub targets: &'a mut [Matrix3<f64>],
    pub rotations: &'a mut [Quat],
    pub energies: &'a mut [f64],
}

/// One polygon's slots in [`Fits`], as rayon's zip hands them out.
type FitRefs<'a> = (
    ((&'a mut Matrix3<f64>, &'a mut Matrix3<f64>), &'a mut Quat),
    &'a mut f64,
);

/// Fills `fits` with `fit(p)` for every polygon p, on rayon's threads (chunks of at least
/// 1024 polygons) when there are at least [`PARALLEL_MIN_POLYGONS`]. Each polygon's value
/// is computed alone, so the result is the same bit for bit on any number of threads.
pub(crate) fn fit_polygons(
    fits: Fits<'_>,
    fit: impl Fn(usize) -> (Matrix3<f64>, Matrix3<f64>, Quat, f64) + Sync,
) {
    use rayon::prelude::*;
    let n = fits.maps.len();
    assert!(fits.targets.len() == n && fits.rotations.len() == n && fits.energies.len() == n);
    let store = |(p, (((map, target), rotation), energy)): (usize, FitRefs<'_>)| {
        (*map, *target, *rotation, *energy) = fit(p);
    };
    let seq = fits
        .maps
        .iter_mut()
        .zip(fits.targets.iter_mut())
        .zip(fits.rotations.iter_mut())
        .zip(fits.energies.iter_mut());
    if n < PARALLEL_MIN_POLYGONS {
        seq.enumerate().for_each(store);
    } else {
        fits.maps
            .par_iter_mut()
            .zip(fits.targets.par_iter_mut())
            .zip(fits.rotations.par_iter_mut())
            .zip(fits.energies.par_iter_mut())
            .enumerate()
            .with_min_len(1024)
            .for_each(store);
    }
}

/// Which fairness measure the local step projects onto.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Energy {
    /// As-rigid-as-possible: T = R, the closest rotation.
    #[default]
    Arap,
    /// As-similar-as-possible: T = s R, the closest similarity (s = tr(RᵀA)/3).
    Asap,
}

/// Closest rotation U Vᵀ to `a` (orthogonal Procrustes), with det > 0: a reflection is
/// turned into a rotation by flipping the singular direction of the smallest singular value.
///
/// For det A > 0 (every face that is not folded over) this is the orthogonal polar factor of
/// A, computed by Higham's scaled Newton iteration X ← (ζX + X⁻ᵀ/ζ)/2, ζ = (‖X⁻¹‖/‖X‖)^½
/// (Higham, "Computing the polar decomposition", 1986, who proves quadratic convergence),
/// which costs a few 3×3 inverses (cofactors: cross products of the columns) instead of a
/// 3×3 SVD; A within 10 % of a rotation (the usual case in a local-global solve) takes 2–3
/// scaled steps and one final unscaled one (test
/// `near_rotations_take_two_to_three_newton_steps`). Folded (det ≤ 0), nearly singular or
/// non-finite maps use the SVD. `closest_rotation_from` is the same rotation from a
/// nearby start.
pub fn closest_rotation(a: &Matrix3<f64>) -> Matrix3<f64> {
    polar_rotation(a).unwrap_or_else(|| svd_rotation(a))
}

/// [`closest_rotation`] started from a nearby rotation (the polygon's rotation of the
/// previous local step), and that rotation as a quaternion for the next start.
///
/// Why a different iteration: Higham's Newton iteration gains nothing from a start
/// rotation. For a rotation Q, X ← QX commutes with it ((QX)⁻ᵀ = QX⁻ᵀ, ‖QX‖ = ‖X‖), so
/// from B = R_prevᵀ A it takes exactly the steps it takes from A (test
/// `newton_steps_do_not_depend_on_a_start_rotation`): its steps depend on the singular
/// values alone. Instead, from R = `start` this maximizes tr(RᵀA) over the rotations by
/// Newton's method on the rotation group: with B = RᵀA, S = (B + Bᵀ)/2 and
/// g = (B₃₂ − B₂₃, B₁₃ − B₃₁, B₂₁ − B₁₂), tr((R e^[ω]ₓ)ᵀA) = tr B + g·ω − ½ ωᵀHω + O(‖ω‖³)
/// with H = tr(S) I − S, so ω = H⁻¹g and R ← R cay(ω) (the Cayley rotation, exact in the
/// quaternion (1, ω/2) normalized). H is positive definite at the maximum (its
/// eigenvalues are the sums σᵢ + σⱼ of two singular values) and at none of the other
/// critical points R = U diag(±1) Vᵀ, so a step with H not positive definite, or more
/// than [`WARM_MAX_STEPS`] steps, falls back to [`closest_rotation`]. Convergence is
/// quadratic: a start 10⁻³ rad away takes 2 steps (test
/// `a_near_start_takes_fewer_steps_than_newton`); the result equals the SVD rotation to
/// 1e-12 from any start (test `warm_start_from_any_rotation_matches_the_svd_rotation`).
pub(crate) fn closest_rotation_from(
    a: &Matrix3<f64>,
    start: Option<&Quat>,
) -> (Matrix3<f64>, Quat) {
    if well_conditioned(a)
        && let Some((r, q, _)) = start.and_then(|s| polar_warm(a, s))
    {
        return (r, q);
    }
    let r = closest_rotation(a);
    (r, quat_of(&r))
}

/// Largest number of Newton steps on the rotation group from a start (then the cold
/// iteration): a start within 10⁻² rad takes 2–3.
pub(crate) const WARM_MAX_STEPS: usize = 6;

/// det A / (‖A‖/√3)³ is 1 for a similarity and small for a stretched or nearly singular
/// map; below 1e-2 the Newton iterates drift from the SVD answer by more than 1e-12
/// (measured by the tests below), so strongly stretched maps take the SVD route.
fn well_conditioned(a: &Matrix3<f64>) -> bool {
    let norm = a.norm();
    norm.is_finite() && a.determinant() > 1e-2 * (norm / 3f64.sqrt()).powi(3)
}

/// cof(X) = det(X) X⁻ᵀ (columns x₁×x₂, x₂×x₀, x₀×x₁) and det X = x₀·(x₁×x₂).
#[inline]
fn cofactor(x: &Matrix3<f64>) -> (Matrix3<f64>, f64) {
    let (x0, x1, x2) = (x.column(0), x.column(1), x.column(2));
    let c0 = x1.cross(&x2);
    let det = x0.dot(&c0);
    (
        Matrix3::from_columns(&[c0, x2.cross(&x0), x0.cross(&x1)]),
        det,
    )
}

/// The polar factor of a well-conditioned A with det A > 0, or None.
fn polar_rotation(a: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    polar_newton(a).map(|(r, _)| r)
}

/// Steps of Higham's iteration until a step of this size (Frobenius norm); then one
/// unscaled step. Near convergence the error of the next iterate is about half the square
/// of the step, so after a step of 10⁻⁴ the iterate is within ~10⁻⁸ and the final step
/// takes it to round-off (the tests below compare with the SVD to 1e-12 and 1e-13).
const NEWTON_LAST_STEP: f64 = 1e-4;

/// [`polar_rotation`] and the number of Newton steps it took (the final unscaled one
/// included).
fn polar_newton(a: &Matrix3<f64>) -> Option<(Matrix3<f64>, usize)> {
    if !well_conditioned(a) {
        return None;
    }
    let mut x = *a;
    for steps in 1..=30 {
        let (cof, det) = cofactor(&x);
        if !(det > 0.0) {
            return None;
        }
        let inv_t = cof / det;
        let zeta = (inv_t.norm() / x.norm()).sqrt();
        let next = (x * zeta + inv_t / zeta) * 0.5;
        let step = (next - x).norm();
        x = next;
        if step <= NEWTON_LAST_STEP {
            // Quadratic convergence: one more (unscaled) step reaches round-off.
            let (cof, det) = cofactor(&x);
            return Some(((x + cof / det) * 0.5, steps + 1));
        }
    }
    None
}

/// Newton's method for max tr(RᵀA) over the rotations from `start`
/// ([`closest_rotation_from`]): the rotation, its quaternion and the steps taken.
fn polar_warm(a: &Matrix3<f64>, start: &Quat) -> Option<(Matrix3<f64>, Quat, usize)> {
    // A step this small leaves an error of order its square (quadratic convergence).
    const LAST_STEP: f64 = 1e-8;
    let mut q = *start;
    for steps in 1..=WARM_MAX_STEPS {
        let b = quat_matrix(&q).transpose() * a;
        let g = Vector3::new(b.m32 - b.m23, b.m13 - b.m31, b.m21 - b.m12);
        let t = b.m11 + b.m22 + b.m33;
        let h = Matrix3::new(
            t - b.m11,
            -0.5 * (b.m12 + b.m21),
            -0.5 * (b.m13 + b.m31),
            -0.5 * (b.m12 + b.m21),
            t - b.m22,
            -0.5 * (b.m23 + b.m32),
            -0.5 * (b.m13 + b.m31),
            -0.5 * (b.m23 + b.m32),
            t - b.m33,
        );
        // Positive definite: its leading minors (the last is the determinant).
        let (cof, det) = cofactor(&h);
        if !(h.m11 > 0.0 && cof.m33 > 0.0 && det > 0.0) {
            return None;
        }
        // H is symmetric, so is its cofactor matrix: H⁻¹ = cof(H) / det H.
        let w = cof * g / det;
        let [qw, qx, qy, qz] = q;
        let (dx, dy, dz) = (0.5 * w.x, 0.5 * w.y, 0.5 * w.z);
        // q ⊗ (1, ω/2), renormalized.
        let n = [
            qw - qx * dx - qy * dy - qz * dz,
            qx + qw * dx + qy * dz - qz * dy,
            qy + qw * dy + qz * dx - qx * dz,
            qz + qw * dz + qx * dy - qy * dx,
        ];
        let inv = 1.0 / (n[0] * n[0] + n[1] * n[1] + n[2] * n[2] + n[3] * n[3]).sqrt();
        q = n.map(|v| v * inv);
        if w.norm_squared() <= LAST_STEP * LAST_STEP {
            return Some((quat_matrix(&q), q, steps));
        }
    }
    None
}

/// The rotation matrix of a unit quaternion.
fn quat_matrix(q: &Quat) -> Matrix3<f64> {
    let [w, x, y, z] = *q;
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// The unit quaternion of a rotation matrix.
fn quat_of(r: &Matrix3<f64>) -> Quat {
    let u = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    [u.w, u.i, u.j, u.k]
}

fn svd_rotation(a: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = a.svd(true, true);
    let (mut u, v_t) = (svd.u.expect("u"), svd.v_t.expect("v_t"));
    let r = u * v_t;
    if r.determinant() >= 0.0 {
        return r;
    }
    let k = (0..3)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .expect("3 singular values");
    let mut col = u.column_mut(k);
    col.neg_mut();
    u * v_t
}

/// The local-step target T_f for map `a`: the minimizer of ‖A − T‖²_F over the rotations
/// (ARAP) or the similarities s R, s ≥ 0 (ASAP). The Frobenius norm is the one the global
/// step minimizes (`global`: Σ w_f ‖A_f − T_f‖²_F, with a scalar w_f per face), so each
/// local step minimizes the energy E(x, T) over T exactly and the local-global iteration is
/// a descent method for both energies.
///
/// For ASAP, ‖A − sR‖² = ‖A‖² − 2s⟨A, R⟩ + 3s²: for fixed R the best s is ⟨A, R⟩/3, which
/// leaves ‖A‖² − ⟨A, R⟩²/3, so R maximizes ⟨A, R⟩ = tr(RᵀA), i.e. R is the closest rotation
/// (where tr(RᵀA) = σ₁ + σ₂ ± σ₃ ≥ 0, so s ≥ 0 holds by itself).
pub fn best_map(energy: Energy, a: &Matrix3<f64>) -> Matrix3<f64> {
    let r = closest_rotation(a);
    match energy {
        Energy::Arap => r,
        Energy::Asap => r * similarity_scale(a, &r),
    }
}

/// [`best_map`] from a start rotation ([`closest_rotation_from`]): the target and the
/// rotation for the next start.
pub(crate) fn best_map_from(
    energy: Energy,
    a: &Matrix3<f64>,
    start: Option<&Quat>,
) -> (Matrix3<f64>, Quat) {
    let (r, q) = closest_rotation_from(a, start);
    match energy {
        Energy::Arap => (r, q),
        Energy::Asap => (r * similarity_scale(a, &r), q),
    }
}

/// s = tr(RᵀA)/3, the scale of the closest similarity s R to `a` for its closest rotation R.
pub fn similarity_scale(a: &Matrix3<f64>, r: &Matrix3<f64>) -> f64 {
    (r.transpose() * a).trace().max(0.0) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Vec3;
    use nalgebra::Rotation3;

    /// `fit_polygons` above its threshold (on two threads) gives the sequential values,
    /// bit for bit and in place, warm-started or not.
    #[test]
    fn fit_polygons_on_two_threads_equals_the_sequential_fits() {
        let n = 3 * PARALLEL_MIN_POLYGONS + 17;
        let a = |p: usize| {
            let x = p as f64;
            *Rotation3::from_euler_angles(0.7 * x, 1.3 * x.sin(), 0.11 * x).matrix()
                * Matrix3::from_fn(|r, c| {
                    f64::from(u8::from(r == c)) + 0.05 * (x + (3 * r + c) as f64).sin()
                })
        };
        let starts: Vec<Quat> = (0..n).map(|p| quat_of(&closest_rotation(&a(p)))).collect();
        let fit = |warm: bool| {
            let starts = &starts;
            move |p: usize| {
                let m = a(p);
                let (t, q) = best_map_from(Energy::Asap, &m, warm.then(|| &starts[p]));
                (m, t, q, (m - t).norm_squared())
            }
        };
        for warm in [false, true] {
            let seq: Vec<_> = (0..n).map(fit(warm)).collect();
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(2)
                .build()
                .unwrap();
            let (mut maps, mut targets) = (vec![Matrix3::zeros(); n], vec![Matrix3::zeros(); n]);
            let (mut rotations, mut energies) = (vec![IDENTITY; n], vec![0.0; n]);
            pool.install(|| {
                fit_polygons(
                    Fits {
                        maps: &mut maps,
                        targets: &mut targets,
                        rotations: &mut rotations,
                        energies: &mut energies,
                    },
                    fit(warm),
                )
            });
            let same =
                |x: &[f64], y: &[f64]| x.iter().zip(y).all(|(u, v)| u.to_bits() == v.to_bits());
            for (p, (m, t, q, e)) in seq.iter().enumerate() {
                assert!(same(m.as_slice(), maps[p].as_slice()));
                assert!(same(t.as_slice(), targets[p].as_slice()));
                assert!(same(q, &rotations[p]));
                assert_eq!(e.to_bits(), energies[p].to_bits());
            }
        }
    }

    #[test]
    fn rotation_is_a_fixed_point_and_reflections_are_fixed() {
        let r = *Rotation3::from_euler_angles(0.3, -1.2, 2.0).matrix();
        assert!((closest_rotation(&r) - r).norm() < 1e-14);
        let refl = r * Matrix3::from_diagonal(&Vec3::new(1.0, 1.0, -0.2));
        let t = closest_rotation(&refl);
        assert!((t.determinant() - 1.0).abs() < 1e-12);
        assert!((t.transpose() * t - Matrix3::identity()).norm() < 1e-12);
    }

    #[test]
    fn newton_polar_factor_matches_the_svd_rotation() {
        // Maps from near-rotations to strongly stretched ones, several scales, det > 0.
        let mut worst: f64 = 0.0;
        let mut newton = 0;
        let mut worst_newton: f64 = 0.0;
        for a in stretched_maps() {
            let expect = svd_rotation(&a);
            let got = closest_rotation(&a);
            if polar_rotation(&a).is_some() {
                worst_newton = worst_newton.max((got - expect).norm());
            }
            newton += usize::from(polar_rotation(&a).is_some());
            worst = worst.max((got - expect).norm());
            assert_rotation(&got);
        }
        assert!(
            worst < 1e-12,
            "largest difference from the SVD rotation {worst:e}"
        );
        // Many of these maps take the Newton route (the strongly stretched ones the SVD).
        assert!(newton > 1000, "{newton}");
    }

    /// The rustdoc of `closest_rotation`: a map within 10 % of a rotation (the usual
    /// local-step input) takes 2–3 scaled Newton steps plus the final unscaled one.
    #[test]
    fn near_rotations_take_two_to_three_newton_steps() {
        let mut counts = [0usize; 31];
        for i in 0..500 {
            let x = i as f64;
            // Up to 10 % away from a rotation, in every direction, and at every scale.
            let a = near_rotation(x) * (1.0 + 0.5 * x.cos());
            let (got, steps) = polar_newton(&a).expect("well conditioned");
            assert!((got - svd_rotation(&a)).norm() < 1e-13);
            counts[steps] += 1;
        }
        let outside: usize = counts
            .iter()
            .enumerate()
            .filter(|&(s, _)| !(3..=4).contains(&s))
            .map(|(_, &c)| c)
            .sum();
        assert_eq!(outside, 0, "steps histogram {counts:?}");
    }

    #[test]
    fn asap_target_is_the_closest_similarity_in_the_frobenius_norm() {
        // A = diag(2, 4, 10): the closest similarity is (16/3) I.
        let a = Matrix3::from_diagonal(&Vec3::new(2.0, 4.0, 10.0));
        let s = best_map(Energy::Asap, &a);
        assert!((s - Matrix3::identity() * (16.0 / 3.0)).norm() < 1e-13);
        // Independent checks on a general map: first-order conditions of min ‖B − sR‖²
        // (∂/∂s: ⟨B − sR, R⟩ = 0; rotations R e^[ω]×: RᵀB symmetric), and no sampled
        // similarity near the answer is closer.
        let b = Matrix3::new(1.3, -0.4, 0.2, 0.5, 0.9, -0.7, 0.1, 0.6, 2.1);
        let t = best_map(Energy::Asap, &b);
        let r = closest_rotation(&b);
        let sc = similarity_scale(&b, &r);
        assert!((r.transpose() * (b - t)).trace().abs() < 1e-13);
        let rb = r.transpose() * b;
        assert!((rb - rb.transpose()).norm() < 1e-13);
        let best = (b - t).norm();
        for i in 0..2000 {
            let x = i as f64;
            let axis = Vec3::new((0.37 * x).sin(), (0.71 * x).cos(), (1.13 * x).sin());
            let turn = *Rotation3::new(axis * 0.05 * (0.29 * x).sin()).matrix();
            let other = r * turn * (sc * (1.0 + 0.05 * (0.53 * x).cos()));
            assert!((b - other).norm() >= best - 1e-14);
        }
    }

    /// A map within 10 % of a rotation (the usual local-step input), a different one and
    /// a different direction of the 10 % for each x.
    fn near_rotation(x: f64) -> Matrix3<f64> {
        let r = *Rotation3::from_euler_angles(0.7 * x, 1.3 * x.sin(), 0.11 * x).matrix();
        let eps = 0.1 * ((0.37 * x).sin() + 1.0) / 2.0;
        let e = Matrix3::from_fn(|a, b| ((a * 3 + b) as f64 * 1.7 + 0.3 * x).sin());
        r * (Matrix3::identity() + e * (eps / e.norm()))
    }

    /// Asserts that `r` is a rotation to 1e-14 (orthonormal, det 1).
    fn assert_rotation(r: &Matrix3<f64>) {
        assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
    }

    /// Maps from near-rotations to strongly stretched ones at several scales (det > 0).
    fn stretched_maps() -> Vec<Matrix3<f64>> {
        (0..3000)
            .map(|i| {
                let x = i as f64;
                let r = *Rotation3::from_euler_angles(0.7 * x, 1.3 * x.sin(), 0.11 * x).matrix();
                let stretch = 10f64.powf(2.5 * (0.37 * x).sin());
                let s = Matrix3::new(
                    1.0 + 0.3 * (0.5 * x).sin(),
                    0.2 * (0.3 * x).cos(),
                    0.1,
                    0.0,
                    stretch,
                    0.4 * (0.9 * x).sin(),
                    0.05,
                    0.0,
                    0.8 + 0.1 * (1.7 * x).cos(),
                );
                r * s * 10f64.powf(3.0 * (0.21 * x).cos())
            })
            .filter(|a| a.determinant() > 0.0)
            .collect()
    }

    /// `closest_rotation_from` equals the SVD rotation to 1e-12 from any start: the
    /// answer itself, starts 1e-6 to 0.3 rad away, a quarter turn and a half turn away
    /// (where H is not positive definite and the cold iteration takes over), and the
    /// identity. The returned quaternion is the returned rotation's.
    #[test]
    fn warm_start_from_any_rotation_matches_the_svd_rotation() {
        let mut worst: f64 = 0.0;
        let mut warm_route = 0;
        for (i, a) in stretched_maps().iter().enumerate() {
            let expect = svd_rotation(a);
            let axis = Vec3::new((i as f64).sin(), (1.3 * i as f64).cos(), 0.5).normalize();
            for angle in [0.0, 1e-6, 1e-3, 0.1, 0.3, 1.5, 3.1, f64::NAN] {
                let start = if angle.is_nan() {
                    IDENTITY
                } else {
                    quat_of(&(expect * Rotation3::new(axis * angle).matrix()))
                };
                let (got, q) = closest_rotation_from(a, Some(&start));
                worst = worst.max((got - expect).norm());
                assert_rotation(&got);
                assert!((quat_matrix(&q) - got).norm() < 1e-14);
                warm_route += usize::from(well_conditioned(a) && polar_warm(a, &start).is_some());
            }
        }
        assert!(
            worst < 1e-12,
            "largest difference from the SVD rotation {worst:e}"
        );
        // Most of these (the well-conditioned maps from the near starts) take the warm route.
        assert!(warm_route > 5000, "{warm_route}");
    }

    /// Why the warm start needs its own iteration: Higham's Newton iteration from
    /// B = R_prevᵀ A takes exactly the steps it takes from A, however close R_prev is.
    #[test]
    fn newton_steps_do_not_depend_on_a_start_rotation() {
        for i in 0..500 {
            let x = i as f64;
            let a = near_rotation(x);
            let prev = closest_rotation(&a) * Rotation3::new(Vec3::new(1e-3, 0.0, 0.0)).matrix();
            let (_, cold) = polar_newton(&a).expect("well conditioned");
            let (_, from_prev) = polar_newton(&(prev.transpose() * a)).expect("well conditioned");
            assert_eq!(cold, from_prev);
        }
    }

    /// The rustdoc of `closest_rotation_from`: from a start 1e-3 rad away from the answer
    /// (a local step whose faces turned that much since the last one) the warm iteration
    /// takes at most 2 steps, fewer than Newton's 3–4; from 1e-2 rad at most 3.
    #[test]
    fn a_near_start_takes_fewer_steps_than_newton() {
        for i in 0..500 {
            let x = i as f64;
            let a = near_rotation(x) * (1.0 + 0.5 * x.cos());
            let exact = svd_rotation(&a);
            let axis = Vec3::new(x.sin(), (1.3 * x).cos(), 0.5).normalize();
            let (_, newton) = polar_newton(&a).expect("well conditioned");
            for (angle, most) in [(1e-3, 2), (1e-2, 3)] {
                let start = quat_of(&(exact * Rotation3::new(axis * angle).matrix()));
                let (got, _, steps) = polar_warm(&a, &start).expect("near start");
                assert!((got - exact).norm() < 1e-13);
                assert!(steps <= most, "{steps} steps from {angle} rad");
                if angle == 1e-3 {
                    assert!(steps < newton, "{steps} warm, {newton} Newton");
                }
            }
        }
    }
}
