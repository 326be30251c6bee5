//! The local step (paper §3.1): the closest rigid or similarity map to a face's current
//! affine map.

use crate::mesh::Vec3;
use nalgebra::Matrix3;

/// Which fairness measure the local step projects onto.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Energy {
    /// As-rigid-as-possible: T = U Vᵀ.
    #[default]
    Arap,
    /// As-similar-as-possible: T = s U Vᵀ, s the mean in-plane singular value.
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

/// The local-step target T_f for map `a` of a face whose rest plane is spanned by the
/// orthonormal `tangents`.
pub fn best_map(energy: Energy, a: &Matrix3<f64>, tangents: &[Vec3; 2]) -> Matrix3<f64> {
    let r = closest_rotation(a);
    match energy {
        Energy::Arap => r,
        Energy::Asap => r * in_plane_scale(a, tangents),
    }
}

/// Mean of the two singular values of `a` restricted to the rest plane (row convention:
/// the plane's vectors t map to t A). They are the square roots of the eigenvalues of the
/// 2×2 Gram matrix B Bᵀ, B = [t1; t2] A.
pub fn in_plane_scale(a: &Matrix3<f64>, tangents: &[Vec3; 2]) -> f64 {
    let b1 = a.transpose() * tangents[0];
    let b2 = a.transpose() * tangents[1];
    let (g11, g12, g22) = (b1.dot(&b1), b1.dot(&b2), b2.dot(&b2));
    let tr = g11 + g22;
    let det = (g11 * g22 - g12 * g12).max(0.0);
    let disc = (0.25 * tr * tr - det).max(0.0).sqrt();
    let l1 = (0.5 * tr + disc).max(0.0);
    let l2 = (0.5 * tr - disc).max(0.0);
    0.5 * (l1.sqrt() + l2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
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
    fn asap_scale_is_the_in_plane_mean() {
        let t = [Vec3::x(), Vec3::y()];
        // Stretch x by 2, y by 4, normal by 10: in-plane mean 3.
        let a = Matrix3::from_diagonal(&Vec3::new(2.0, 4.0, 10.0));
        assert!((in_plane_scale(&a, &t) - 3.0).abs() < 1e-14);
        let s = best_map(Energy::Asap, &a, &t);
        assert!((s - Matrix3::identity() * 3.0).norm() < 1e-13);
    }
}
