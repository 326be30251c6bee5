//! The local step (paper §3.1): the closest rigid or similarity map to a face's current
//! affine map.

use nalgebra::Matrix3;

/// Polygon count from which [`map_polygons`] runs on rayon's threads. A set value, not a
/// measured crossover (docs/performance.md, "Both cores"): the meshes below it (six.off,
/// YasIsland.off) spend 0.2–0.3 ms in the local step; on the 79 k-triangle grid two
/// threads take it from 23 to 15–19 ms.
pub(crate) const PARALLEL_MIN_POLYGONS: usize = 4096;

/// `(0..n).map(f).collect()`, on rayon's threads (chunks of at least 1024 polygons) when n
/// is at least [`PARALLEL_MIN_POLYGONS`]. Each polygon's value is computed alone and the
/// result keeps the order, so it is the same bit for bit on any number of threads.
pub(crate) fn map_polygons<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    use rayon::prelude::*;
    if n < PARALLEL_MIN_POLYGONS {
        (0..n).map(f).collect()
    } else {
        (0..n).into_par_iter().with_min_len(1024).map(&f).collect()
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
/// which costs a few 3×3 inverses instead of a 3×3 SVD; A within 10 % of a rotation (the
/// usual case in a local-global solve) takes 3–4 scaled steps and one final unscaled one
/// (test `near_rotations_take_three_to_four_newton_steps`). Folded (det ≤ 0), nearly singular or non-finite
/// maps use the SVD.
pub fn closest_rotation(a: &Matrix3<f64>) -> Matrix3<f64> {
    polar_rotation(a).unwrap_or_else(|| svd_rotation(a))
}

/// The polar factor of a well-conditioned A with det A > 0, or None.
fn polar_rotation(a: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    polar_newton(a).map(|(r, _)| r)
}

/// [`polar_rotation`] and the number of Newton steps it took (the final unscaled one
/// included).
fn polar_newton(a: &Matrix3<f64>) -> Option<(Matrix3<f64>, usize)> {
    let norm = a.norm();
    let det = a.determinant();
    // det / (‖A‖/√3)³ is 1 for a similarity and small for a stretched or nearly singular map;
    // below 1e-2 the Newton iterate drifts from the SVD answer by more than 1e-12 (measured
    // by the test below), so strongly stretched maps take the SVD route.
    if !(norm.is_finite() && det > 1e-2 * (norm / 3f64.sqrt()).powi(3)) {
        return None;
    }
    let mut x = *a;
    for steps in 1..=30 {
        let inv_t = x.try_inverse()?.transpose();
        let zeta = (inv_t.norm() / x.norm()).sqrt();
        let next = (x * zeta + inv_t / zeta) * 0.5;
        let step = (next - x).norm();
        x = next;
        if step <= 1e-9 {
            // Quadratic convergence: one more (unscaled) step reaches round-off.
            let inv_t = x.try_inverse()?.transpose();
            return Some(((x + inv_t) * 0.5, steps + 1));
        }
    }
    None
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

/// s = tr(RᵀA)/3, the scale of the closest similarity s R to `a` for its closest rotation R.
pub fn similarity_scale(a: &Matrix3<f64>, r: &Matrix3<f64>) -> f64 {
    (r.transpose() * a).trace().max(0.0) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Vec3;
    use nalgebra::Rotation3;

    /// `map_polygons` above its threshold (on two threads) gives the sequential map's
    /// values, bit for bit and in order.
    #[test]
    fn map_polygons_on_two_threads_equals_the_sequential_map() {
        let n = 3 * PARALLEL_MIN_POLYGONS + 17;
        let a = |p: usize| {
            let x = p as f64;
            *Rotation3::from_euler_angles(0.7 * x, 1.3 * x.sin(), 0.11 * x).matrix()
                * Matrix3::from_fn(|r, c| {
                    f64::from(u8::from(r == c)) + 0.05 * (x + (3 * r + c) as f64).sin()
                })
        };
        let seq: Vec<Matrix3<f64>> = (0..n).map(|p| closest_rotation(&a(p))).collect();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let par = pool.install(|| map_polygons(n, |p| closest_rotation(&a(p))));
        assert_eq!(par.len(), n);
        for (x, y) in seq.iter().zip(&par) {
            assert!(
                x.iter()
                    .zip(y.iter())
                    .all(|(u, v)| u.to_bits() == v.to_bits())
            );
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
        for i in 0..3000 {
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
            let a = r * s * 10f64.powf(3.0 * (0.21 * x).cos());
            if a.determinant() <= 0.0 {
                continue;
            }
            let expect = svd_rotation(&a);
            let got = closest_rotation(&a);
            if polar_rotation(&a).is_some() {
                worst_newton = worst_newton.max((got - expect).norm());
            }
            newton += usize::from(polar_rotation(&a).is_some());
            worst = worst.max((got - expect).norm());
            assert!((got.transpose() * got - Matrix3::identity()).norm() < 1e-14);
            assert!((got.determinant() - 1.0).abs() < 1e-14);
        }
        assert!(
            worst < 1e-12,
            "largest difference from the SVD rotation {worst:e}"
        );
        // Many of these maps take the Newton route (the strongly stretched ones the SVD).
        assert!(newton > 1000, "{newton}");
    }

    /// The rustdoc of `closest_rotation`: a map within 10 % of a rotation (the usual
    /// local-step input) takes 3–4 scaled Newton steps plus the final unscaled one.
    #[test]
    fn near_rotations_take_three_to_four_newton_steps() {
        let mut counts = [0usize; 31];
        for i in 0..500 {
            let x = i as f64;
            let r = *Rotation3::from_euler_angles(0.7 * x, 1.3 * x.sin(), 0.11 * x).matrix();
            // Up to 10 % away from the rotation, in every direction and scale.
            let eps = 0.1 * ((0.37 * x).sin() + 1.0) / 2.0;
            let e = Matrix3::from_fn(|a, b| ((a * 3 + b) as f64 * 1.7 + 0.3 * x).sin());
            let a = r * (Matrix3::identity() + e * (eps / e.norm())) * (1.0 + 0.5 * x.cos());
            let (got, steps) = polar_newton(&a).expect("well conditioned");
            assert!((got - svd_rotation(&a)).norm() < 1e-13);
            counts[steps] += 1;
        }
        let outside: usize = counts
            .iter()
            .enumerate()
            .filter(|&(s, _)| !(4..=5).contains(&s))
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
}
