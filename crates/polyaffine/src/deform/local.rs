//! The local step (paper §3.1): the closest rigid or similarity map to a face's current
//! affine map.

use nalgebra::Matrix3;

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
pub fn closest_rotation(a: &Matrix3<f64>) -> Matrix3<f64> {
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
