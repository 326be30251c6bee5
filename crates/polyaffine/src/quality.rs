//! Quality metrics: the paper's planarity measure, face areas and normals, bounding boxes,
//! and the compatibility (constraint) error of a set of per-face affine maps.

use crate::mesh::{PolyMesh, Vec3};
use nalgebra::Matrix3;

/// Below this ratio |ac × bd| / max corner cross product, [`quad_planarity`] leaves the
/// paper's diagonal distance for a vertex-to-plane distance (continuously). 0.1 keeps the
/// paper's figures on every mesh of the shared data set (SOURCES.md; catenoid3.off has
/// windows with a ratio near 0.3 whose paper values are well-defined).
pub const PARALLEL_DIAGONALS_RATIO: f64 = 0.1;

/// Planarity of the 4-vertex window (a, b, c, d) in percent, over its mean diagonal length
/// (the normalisation of paper §1).
///
/// The paper measures the distance between the diagonal lines ac and bd. That equals
/// V / |ac × bd|, with V = |(b − a)·(ac × bd)| six times the tetrahedron's volume, and it
/// is ill-defined when the diagonals are parallel: two parallel lines always lie in one
/// plane, yet their distance is not 0 (a planar hexagon can read 3 %). We divide V by
/// max(|ac × bd|, s₀ C) instead, where C is the largest of the four corner cross products
/// |(b − a) × (d − a)|, … (V / C is the smallest vertex-to-plane-of-the-other-three
/// distance) and s₀ = [`PARALLEL_DIAGONALS_RATIO`]. Hence the value is 0 exactly when the
/// four points are coplanar (V = 0), it is continuous wherever the points are not all
/// collinear, and it is the paper's measure whenever |ac × bd| ≥ s₀ C, i.e. unless the
/// diagonals are close to parallel.
pub fn quad_planarity(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> f64 {
    let d1 = c - a;
    let d2 = d - b;
    let mean_len = 0.5 * (d1.norm() + d2.norm());
    if mean_len == 0.0 {
        return 0.0;
    }
    let diagonals = d1.cross(&d2);
    let volume = (b - a).dot(&diagonals).abs();
    // The largest corner parallelogram (one square root: the root is monotone).
    let corners = [
        (b - a).cross(&(d - a)).norm_squared(),
        (c - b).cross(&(a - b)).norm_squared(),
        (d - c).cross(&(b - c)).norm_squared(),
        (a - d).cross(&(c - d)).norm_squared(),
    ]
    .into_iter()
    .fold(0.0f64, f64::max)
    .sqrt();
    let denominator = diagonals.norm().max(PARALLEL_DIAGONALS_RATIO * corners);
    if denominator == 0.0 {
        // All four points collinear: they lie in (infinitely many) planes.
        return 0.0;
    }
    100.0 * volume / denominator / mean_len
}

/// Planarity of a polygon in percent: 0 for triangles, the quad measure for quads, and for
/// an n-gon the mean of the quad measure over its n cyclic runs of 4 consecutive vertices.
pub fn polygon_planarity(points: &[Vec3]) -> f64 {
    let n = points.len();
    match n {
        0..=3 => 0.0,
        4 => quad_planarity(points[0], points[1], points[2], points[3]),
        _ => {
            let sum: f64 = (0..n)
                .map(|i| {
                    quad_planarity(
                        points[i],
                        points[(i + 1) % n],
                        points[(i + 2) % n],
                        points[(i + 3) % n],
                    )
                })
                .sum();
            sum / n as f64
        }
    }
}

/// Planarity (percent) of every face of `mesh`.
pub fn face_planarity(mesh: &PolyMesh) -> Vec<f64> {
    let mut buf = Vec::new();
    (0..mesh.num_faces())
        .map(|f| {
            buf.clear();
            buf.extend(mesh.face_points(f));
            polygon_planarity(&buf)
        })
        .collect()
}

/// The planarity summary every report carries (`info`, `deform`, `planarize`,
/// `interpolate`, `explore`, `bench`): the paper's planarity, in percent, over the faces
/// that can be non-planar (degree >= 4); all zero when there are none (a triangle mesh).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanaritySummary {
    /// Largest face planarity, percent.
    pub max: f64,
    /// Mean face planarity, percent.
    pub mean: f64,
    /// Nearest-rank 95th percentile.
    #[serde(default)]
    pub p95: f64,
    /// Faces above 1 %.
    #[serde(default)]
    pub over_1_percent: usize,
}

impl PlanaritySummary {
    /// Planarity of `mesh` at its own positions.
    pub fn of_mesh(mesh: &PolyMesh) -> Self {
        Self::of_positions(mesh.faces(), &mesh.positions)
    }
    /// Planarity of `faces` placed at `positions` (any pose of a mesh).
    pub fn of_positions(faces: &crate::mesh::FaceList, positions: &[Vec3]) -> Self {
        Self::of_faces(faces.iter(), positions)
    }
    /// Planarity of a subset of faces (vertex lists) placed at `positions`; faces of
    /// degree < 4 are skipped.
    pub fn of_faces<'a>(faces: impl IntoIterator<Item = &'a [usize]>, positions: &[Vec3]) -> Self {
        let mut buf = Vec::new();
        let mut values = Vec::new();
        for face in faces {
            if face.len() < 4 {
                continue;
            }
            buf.clear();
            buf.extend(face.iter().map(|&v| positions[v]));
            values.push(polygon_planarity(&buf));
        }
        Self::of_values_unordered(&mut values)
    }
    /// The summary of any list of planarity values (zeros when empty).
    pub fn of_values(values: &[f64]) -> Self {
        Self::of_values_unordered(&mut values.to_vec())
    }
    /// Linear time (a selection, not a sort: this runs after every interactive solve).
    fn of_values_unordered(values: &mut [f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let n = values.len();
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = values.iter().sum::<f64>() / n as f64;
        let over_1_percent = values.iter().filter(|&&p| p > 1.0).count();
        // Nearest-rank 95th percentile.
        let rank = ((0.95 * n as f64).ceil() as usize).clamp(1, n);
        let (_, &mut p95, _) = values.select_nth_unstable_by(rank - 1, f64::total_cmp);
        PlanaritySummary {
            max,
            mean,
            p95,
            over_1_percent,
        }
    }
}

/// Newell's vector area of face `f`: its direction is a robust normal even for non-planar
/// or non-convex polygons, and its length is the (projected) area.
pub fn face_vector_area(mesh: &PolyMesh, f: usize) -> Vec3 {
    let face = mesh.face(f);
    let n = face.len();
    let mut acc = Vec3::zeros();
    for i in 0..n {
        let p = mesh.positions[face[i]];
        let q = mesh.positions[face[(i + 1) % n]];
        acc += p.cross(&q);
    }
    acc * 0.5
}

/// Unit normal of face `f` (Newell); zero for a zero-area face.
pub fn face_normal(mesh: &PolyMesh, f: usize) -> Vec3 {
    let a = face_vector_area(mesh, f);
    let n = a.norm();
    if n > 0.0 { a / n } else { Vec3::zeros() }
}

/// Area of face `f` (the norm of its Newell vector area).
pub fn face_area(mesh: &PolyMesh, f: usize) -> f64 {
    face_vector_area(mesh, f).norm()
}

/// Area of every face.
pub fn face_areas(mesh: &PolyMesh) -> Vec<f64> {
    (0..mesh.num_faces()).map(|f| face_area(mesh, f)).collect()
}

/// Mean of the vertex positions of face `f`.
pub fn face_centroid(mesh: &PolyMesh, f: usize) -> Vec3 {
    let face = mesh.face(f);
    face.iter().map(|&v| mesh.positions[v]).sum::<Vec3>() / face.len() as f64
}

/// Axis-aligned bounding box (min, max); zeros for an empty set.
pub fn bounding_box(points: &[Vec3]) -> (Vec3, Vec3) {
    if points.is_empty() {
        return (Vec3::zeros(), Vec3::zeros());
    }
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

/// Edge length ratios |q_i − q_j| / |p_i − p_j| of the vertex pairs `edges`, from the rest
/// positions `rest` to `deformed` (1 = the edge kept its length): the stretch and strain
/// figures of `bench deform` and the planar-space report.
pub fn edge_length_ratios<'a>(
    edges: impl IntoIterator<Item = (usize, usize)> + 'a,
    rest: &'a [Vec3],
    deformed: &'a [Vec3],
) -> impl Iterator<Item = f64> + 'a {
    edges
        .into_iter()
        .map(move |(i, j)| (deformed[i] - deformed[j]).norm() / (rest[i] - rest[j]).norm())
}

/// Length of the diagonal of [`bounding_box`] (0 for an empty set).
pub fn bounding_box_diagonal(points: &[Vec3]) -> f64 {
    let (lo, hi) = bounding_box(points);
    (hi - lo).norm()
}

/// Largest compatibility residual |(p_i − p_j) A_f − (q_i − q_j)| over all halfedges
/// (paper eq. 2, row-vector convention), in absolute units.
pub fn max_constraint_error(rest: &PolyMesh, deformed: &[Vec3], maps: &[Matrix3<f64>]) -> f64 {
    let mut worst: f64 = 0.0;
    for (f, a) in maps.iter().enumerate() {
        let face = rest.face(f);
        let n = face.len();
        for k in 0..n {
            let (i, j) = (face[k], face[(k + 1) % n]);
            let e = (rest.positions[i] - rest.positions[j]).transpose() * a;
            let d = (deformed[i] - deformed[j]).transpose();
            worst = worst.max((e - d).norm());
        }
    }
    worst
}

/// Largest distance of `points` from a plane: the prescribed `(unit normal, point)`, or,
/// for `None`, the least-squares plane through them (normal: the eigenvector of the
/// smallest eigenvalue of their covariance). The residual of a planar curve (§3.4).
pub fn distance_from_plane(points: &[Vec3], plane: Option<(Vec3, Vec3)>) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let (normal, origin) = match plane {
        Some(p) => p,
        None => {
            let centroid = points.iter().sum::<Vec3>() / points.len() as f64;
            let mut cov = Matrix3::zeros();
            for p in points {
                let d = p - centroid;
                cov += d * d.transpose();
            }
            let eigen = cov.symmetric_eigen();
            let k = eigen.eigenvalues.imin();
            (eigen.eigenvectors.column(k).into_owned(), centroid)
        }
    };
    points
        .iter()
        .map(|p| normal.dot(&(p - origin)).abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance between the lines a + s(c − a) and b + t(d − b), by solving for the closest
    /// points (an independent computation of the paper's measure).
    fn diagonal_line_distance(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> f64 {
        let (u, v, w) = (c - a, d - b, a - b);
        let (uu, uv, vv, uw, vw) = (u.dot(&u), u.dot(&v), v.dot(&v), u.dot(&w), v.dot(&w));
        let det = uu * vv - uv * uv;
        let s = (uv * vw - vv * uw) / det;
        let t = (uu * vw - uv * uw) / det;
        ((a + u * s) - (b + v * t)).norm()
    }

    #[test]
    fn planar_hexagon_with_parallel_window_diagonals_reads_zero() {
        let p = |x: f64, y: f64| Vec3::new(x, y, 0.0);
        let hex = [
            p(0.0, 0.0),
            p(1.0, 0.0),
            p(2.0, 1.0),
            p(3.0, 1.0),
            p(2.0, 3.0),
            p(-1.0, 2.0),
        ];
        // The window (0,0) (1,0) (2,1) (3,1) has parallel diagonals (both along (2,1)),
        // 1/√5 apart: the distance between the lines is not a planarity measure there.
        let dist = (hex[1] - hex[0])
            .cross(&(hex[2] - hex[0]).normalize())
            .norm();
        assert!(dist > 0.4);
        assert_eq!(polygon_planarity(&hex), 0.0);
        // Lifted into a general plane, round-off only.
        let r = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 0.7);
        let t = Vec3::new(5.0, -2.0, 1.0);
        let moved: Vec<Vec3> = hex.iter().map(|q| r * q + t).collect();
        assert!(polygon_planarity(&moved) < 1e-13);
    }

    #[test]
    fn equals_the_diagonal_distance_on_convex_windows() {
        // A convex quad, twisted by ±h out of its plane.
        for &h in &[1e-6, 1e-3, 0.05, 0.2] {
            let (a, b, c, d) = (
                Vec3::new(0.0, 0.0, h),
                Vec3::new(1.2, 0.1, -h),
                Vec3::new(1.0, 0.9, h),
                Vec3::new(-0.1, 1.1, -h),
            );
            let mean = 0.5 * ((c - a).norm() + (d - b).norm());
            let paper = 100.0 * diagonal_line_distance(a, b, c, d) / mean;
            let ours = quad_planarity(a, b, c, d);
            assert!(
                (ours - paper).abs() <= 1e-9 * paper,
                "h {h}: {ours} vs {paper}"
            );
        }
    }

    #[test]
    fn continuous_as_diagonals_become_parallel() {
        // Diagonal bd at angle θ to ac and offset z0 out of the plane: the four points
        // leave a common plane by about z0·sin θ, so the measure must vanish with θ (the
        // paper's line distance stays at z0 for every θ > 0 and jumps at θ = 0). From
        // θ = 1e-3 on, |ac × bd| is below 0.1 × the largest corner cross product.
        let z0 = 0.3;
        let mut last = f64::INFINITY;
        for k in 3..=14 {
            let theta = 10f64.powi(-k);
            let (a, c) = (Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
            let b = Vec3::new(0.5, 1.0, z0);
            let d = b + Vec3::new(theta.cos(), theta.sin(), 0.0) * 2.0;
            let p = quad_planarity(a, b, c, d);
            let mean = 2.0;
            assert!(p > 0.0 && p < last, "θ {theta}: {p}");
            // Bounded by the distance of d to the plane abc over s₀ (×100 / mean length),
            // up to the round-off of forming d (1e-16 absolute).
            let n = (b - a).cross(&(c - a)).normalize();
            let dist_d = n.dot(&(d - a)).abs();
            let bound = 100.0 * (dist_d + 1e-15) / PARALLEL_DIAGONALS_RATIO / mean;
            assert!(p <= bound, "θ {theta}: {p} > {bound}");
            last = p;
        }
        assert!(last < 1e-10, "{last}"); // the paper's measure reads 15 % here
        let b = Vec3::new(0.5, 1.0, z0);
        let parallel = quad_planarity(Vec3::zeros(), b, Vec3::new(2.0, 0.0, 0.0), b + Vec3::x());
        assert_eq!(parallel, 0.0);
    }

    #[test]
    fn positive_for_non_coplanar_windows() {
        // A regular tetrahedron's vertices, and a skew hexagon.
        let t = [
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(1.0, -1.0, -1.0),
            Vec3::new(-1.0, 1.0, -1.0),
            Vec3::new(-1.0, -1.0, 1.0),
        ];
        assert!(quad_planarity(t[0], t[1], t[2], t[3]) > 10.0);
        let hex: Vec<Vec3> = (0..6)
            .map(|i| {
                let a = i as f64 * std::f64::consts::PI / 3.0;
                Vec3::new(a.cos(), a.sin(), if i % 2 == 0 { 0.01 } else { -0.01 })
            })
            .collect();
        assert!(polygon_planarity(&hex) > 0.1);
    }

    #[test]
    fn distance_from_plane_is_zero_on_the_plane_and_the_offset_off_it() {
        let ring: Vec<Vec3> = (0..6)
            .map(|k| {
                let a = k as f64;
                Vec3::new(a.cos(), a.sin(), 0.5 * a.cos() + 0.25 * a.sin() + 2.0)
            })
            .collect();
        // A tilted plane: the least-squares plane is that plane itself.
        assert!(distance_from_plane(&ring, None) < 1e-12);
        // Against z = 0 the distance is the largest height.
        let top = ring.iter().map(|p| p.z).fold(0.0, f64::max);
        let d = distance_from_plane(&ring, Some((Vec3::z(), Vec3::zeros())));
        assert!((d - top).abs() < 1e-12);
        // One point lifted by h off a planar square: the best plane splits the offset,
        // the four-point fit puts h/4 at each corner (to O(h²) of the tilt).
        let h = 0.01;
        let square = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 1.0, h),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let d = distance_from_plane(&square, None);
        assert!((d - h / 4.0).abs() < 1e-3 * h, "{d}");
    }

    #[test]
    fn planarity_summary_is_the_nearest_rank_percentile_of_a_sort() {
        // 1, 2, …, 20 shuffled: the 95th percentile by nearest rank is the 19th value.
        let values: Vec<f64> = (0..20).map(|k| ((k * 7) % 20 + 1) as f64).collect();
        let s = PlanaritySummary::of_values(&values);
        assert_eq!(
            (s.max, s.mean, s.p95, s.over_1_percent),
            (20.0, 10.5, 19.0, 19)
        );
        // Against a sort, on uneven counts (where the rank rounds up).
        for n in [1usize, 2, 3, 19, 21, 101] {
            let v: Vec<f64> = (0..n).map(|k| ((k * 37 + 11) % 97) as f64 * 0.03).collect();
            let mut sorted = v.clone();
            sorted.sort_by(f64::total_cmp);
            let rank = (0.95 * n as f64).ceil() as usize;
            assert_eq!(
                PlanaritySummary::of_values(&v).p95,
                sorted[rank - 1],
                "n = {n}"
            );
        }
        assert_eq!(
            PlanaritySummary::of_values(&[]),
            PlanaritySummary::default()
        );
    }
}
