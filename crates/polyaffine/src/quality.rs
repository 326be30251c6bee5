//! Quality metrics: the paper's planarity measure, face areas and normals, bounding boxes,
//! and the compatibility (constraint) error of a set of per-face affine maps.

use crate::mesh::{PolyMesh, Vec3};
use nalgebra::Matrix3;

/// Planarity of the quad (a, b, c, d) in percent: the distance between the diagonal lines
/// ac and bd divided by the mean diagonal length, × 100 (paper §1).
pub fn quad_planarity(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> f64 {
    let d1 = c - a;
    let d2 = d - b;
    let mean_len = 0.5 * (d1.norm() + d2.norm());
    if mean_len == 0.0 {
        return 0.0;
    }
    let n = d1.cross(&d2);
    let nn = n.norm();
    let w = b - a;
    // Parallel diagonals (only in degenerate quads): use the distance between the lines.
    let dist = if nn > 1e-300 && nn > 1e-14 * d1.norm() * d2.norm() {
        w.dot(&n).abs() / nn
    } else {
        let l = d1.norm().max(d2.norm());
        if l == 0.0 {
            0.0
        } else {
            w.cross(&(if d1.norm() >= d2.norm() { d1 } else { d2 }))
                .norm()
                / l
        }
    };
    100.0 * dist / mean_len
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

/// Summary of per-face planarity over the faces that can be non-planar (degree >= 4).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanaritySummary {
    pub max: f64,
    pub mean: f64,
    pub p95: f64,
    pub over_1_percent: usize,
}

impl PlanaritySummary {
    pub fn of_mesh(mesh: &PolyMesh) -> Self {
        let values: Vec<f64> = face_planarity(mesh)
            .into_iter()
            .enumerate()
            .filter(|(f, _)| mesh.faces().degree(*f) >= 4)
            .map(|(_, p)| p)
            .collect();
        Self::of_values(&values)
    }
    pub fn of_values(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        // Nearest-rank 95th percentile.
        let rank = ((0.95 * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
        PlanaritySummary {
            max: sorted[sorted.len() - 1],
            mean: sorted.iter().sum::<f64>() / sorted.len() as f64,
            p95: sorted[rank - 1],
            over_1_percent: sorted.iter().filter(|&&p| p > 1.0).count(),
        }
    }
}

/// Maximum and mean planarity (percent) over faces of degree ≥ 4: the pair every report
/// (deform, planarize, interpolate, explore) carries.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanarityStats {
    pub max: f64,
    pub mean: f64,
}

impl PlanarityStats {
    pub fn of_mesh(mesh: &PolyMesh) -> Self {
        Self::of_positions(mesh.faces(), &mesh.positions)
    }
    /// Planarity of `faces` placed at `positions` (any pose of a mesh).
    pub fn of_positions(faces: &crate::mesh::FaceList, positions: &[Vec3]) -> Self {
        Self::of_faces(faces.iter(), positions)
    }
    /// Planarity of a subset of faces (vertex lists) placed at `positions`.
    pub fn of_faces<'a>(faces: impl IntoIterator<Item = &'a [usize]>, positions: &[Vec3]) -> Self {
        let mut buf = Vec::new();
        let (mut max, mut sum, mut count) = (0.0f64, 0.0, 0usize);
        for face in faces {
            if face.len() < 4 {
                continue;
            }
            buf.clear();
            buf.extend(face.iter().map(|&v| positions[v]));
            let p = polygon_planarity(&buf);
            max = max.max(p);
            sum += p;
            count += 1;
        }
        PlanarityStats {
            max,
            mean: if count > 0 { sum / count as f64 } else { 0.0 },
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

pub fn face_area(mesh: &PolyMesh, f: usize) -> f64 {
    face_vector_area(mesh, f).norm()
}

pub fn face_areas(mesh: &PolyMesh) -> Vec<f64> {
    (0..mesh.num_faces()).map(|f| face_area(mesh, f)).collect()
}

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
