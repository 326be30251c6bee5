//! Translational surfaces: vertex (i, j) = c_i + d_j for two polylines c and d.
//!
//! Every quad (c_i + d_j, c_{i+1} + d_j, c_{i+1} + d_{j+1}, c_i + d_{j+1}) has the edge
//! vectors Δc_i and Δd_j on opposite sides, so it is a parallelogram and hence planar.
//! These translational nets are the simplest conjugate nets, i.e. the classical source of
//! planar-quad (PQ) meshes that the paper's affine maps deform (Vaxman 2012, §1–2).

use super::{check_count, check_finite, check_positive, checked_faces};
use crate::error::{Error, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3};

/// The translational net of two polylines: vertex `i + j * c.len()` is `c[i] + d[j]`, and
/// quad `i + j * (c.len() - 1)` is
/// `[v(i, j), v(i+1, j), v(i+1, j+1), v(i, j+1)]`, a planar parallelogram.
///
/// Counts: with m = c.len() − 1 and n = d.len() − 1 there are (m+1)(n+1) vertices and m·n
/// quads. Topology: a disk (χ = 1, one boundary loop), whatever the curves.
///
/// Orientation: the face normal is along Δc_i × Δd_j; for curves running in +x and +y
/// (as in [`TranslationalParams`]) it points to +z.
///
/// Errors: fewer than 2 points on either curve, a non-finite coordinate, a zero-length
/// segment, or a segment of `c` parallel to a segment of `d` (a zero-area quad).
pub fn translational_net(c: &[Vec3], d: &[Vec3]) -> Result<PolyMesh> {
    check_count("the first curve's point count", c.len(), 2)?;
    check_count("the second curve's point count", d.len(), 2)?;
    let (m, n) = (c.len() - 1, d.len() - 1);
    checked_faces(&[m, n])?;
    for (name, curve) in [("first", c), ("second", d)] {
        if let Some(k) = curve.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
            return Err(Error::invalid_setup(format!(
                "point {k} of the {name} curve has a non-finite coordinate"
            )));
        }
    }
    let dc: Vec<Vec3> = c.windows(2).map(|w| w[1] - w[0]).collect();
    let dd: Vec<Vec3> = d.windows(2).map(|w| w[1] - w[0]).collect();
    for (name, segs) in [("first", &dc), ("second", &dd)] {
        if let Some(k) = segs.iter().position(|s| s.norm() == 0.0) {
            return Err(Error::invalid_setup(format!(
                "segment {k} of the {name} curve has zero length"
            )));
        }
    }
    // A quad's area is |Δc_i × Δd_j|; reject (near-)parallel segment pairs, whose quads
    // would be degenerate slivers without a well-defined plane.
    for (i, a) in dc.iter().enumerate() {
        for (j, b) in dd.iter().enumerate() {
            if a.cross(b).norm() <= 1e-12 * a.norm() * b.norm() {
                return Err(Error::invalid_setup(format!(
                    "segment {i} of the first curve is parallel to segment {j} of the \
                     second, so quad ({i}, {j}) would have zero area"
                )));
            }
        }
    }

    // Each vertex is one rounded sum c_i + d_j, computed once; the four corners of a quad
    // are then a parallelogram up to a single rounding per coordinate.
    let mut positions = Vec::with_capacity((m + 1) * (n + 1));
    for dj in d {
        for ci in c {
            positions.push(ci + dj);
        }
    }
    let row = m + 1;
    let mut faces = FaceList::with_capacity(m * n, 4 * m * n);
    for j in 0..n {
        for i in 0..m {
            let v = i + j * row;
            faces.push(&[v, v + 1, v + 1 + row, v + row]);
        }
    }
    PolyMesh::new(positions, faces)
}

/// The height field z = f(x) + g(y) with f(x) = a·x², g(y) = b·y² over the rectangle
/// [−size_x/2, size_x/2] × [−size_y/2, size_y/2], as an `nx × ny` grid of planar quads.
///
/// a, b > 0 gives a dome-like bowl (elliptic paraboloid), a·b < 0 a saddle (hyperbolic
/// paraboloid), a = b = 0 a flat grid. `grading` makes the spacing non-uniform (the same
/// along both axes): with t uniform in [−1, 1], x = (size_x/2)·φ(t) with
/// φ(t) = sinh(k t)/sinh(k) for k = grading > 0 (rows concentrated at the centre) and
/// φ(t) = tanh(|k| t)/tanh(|k|) for k < 0 (concentrated at the rim); k = 0 is uniform.
///
/// Counts: V = (nx+1)(ny+1), F = nx·ny quads, E = nx(ny+1) + ny(nx+1). Topology: disk,
/// χ = 1, one boundary loop of 2(nx+ny) edges. Normals point to +z.
#[derive(Debug, Clone, PartialEq)]
pub struct TranslationalParams {
    /// Quads along x (>= 1).
    pub nx: usize,
    /// Quads along y (>= 1).
    pub ny: usize,
    /// Extent along x (> 0).
    pub size_x: f64,
    /// Extent along y (> 0).
    pub size_y: f64,
    /// f(x) = a x².
    pub a: f64,
    /// g(y) = b y².
    pub b: f64,
    /// Spacing grading k, |k| <= 20 (0 = uniform).
    pub grading: f64,
}

impl Default for TranslationalParams {
    fn default() -> Self {
        // A gentle saddle: visibly doubly curved, so a planar-quad mesh of it is not
        // trivially flat, and every quad still a parallelogram.
        TranslationalParams {
            nx: 20,
            ny: 20,
            size_x: 2.0,
            size_y: 2.0,
            a: 0.3,
            b: -0.2,
            grading: 0.0,
        }
    }
}

impl TranslationalParams {
    /// Faces the parameters give (nx · ny).
    pub fn num_faces(&self) -> usize {
        self.nx.saturating_mul(self.ny)
    }
    /// Vertices the parameters give ((nx + 1)(ny + 1)).
    pub fn num_vertices(&self) -> usize {
        (self.nx.saturating_add(1)).saturating_mul(self.ny.saturating_add(1))
    }
    /// Same shape, with nx = ny the smallest size giving at least `target` faces.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let n = super::ceil_sqrt(target.clamp(1, super::MAX_FACES));
        TranslationalParams {
            nx: n,
            ny: n,
            ..self.clone()
        }
    }

    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("nx", self.nx, 1)?;
        check_count("ny", self.ny, 1)?;
        checked_faces(&[self.nx, self.ny])?;
        check_positive("size_x", self.size_x)?;
        check_positive("size_y", self.size_y)?;
        check_finite("a", self.a)?;
        check_finite("b", self.b)?;
        check_finite("grading", self.grading)?;
        if self.grading.abs() > 20.0 {
            return Err(Error::invalid_setup(format!(
                "grading must be in [-20, 20], got {}",
                self.grading
            )));
        }
        let xs = graded(self.nx, 0.5 * self.size_x, self.grading);
        let ys = graded(self.ny, 0.5 * self.size_y, self.grading);
        // c_i = (x_i, 0, f_i) and d_j = (0, y_j, g_j): their sum is exactly
        // (x_i, y_j, f_i + g_j) with one rounding, in the z coordinate only.
        let c: Vec<Vec3> = xs
            .iter()
            .map(|&x| Vec3::new(x, 0.0, self.a * x * x))
            .collect();
        let d: Vec<Vec3> = ys
            .iter()
            .map(|&y| Vec3::new(0.0, y, self.b * y * y))
            .collect();
        translational_net(&c, &d)
    }
}

/// n+1 strictly increasing coordinates from −half to half (see [`TranslationalParams`]).
fn graded(n: usize, half: f64, k: f64) -> Vec<f64> {
    (0..=n)
        .map(|i| {
            // Exactly ±1 at the ends, so the extent is exactly ±half.
            let t = if i == n {
                1.0
            } else {
                -1.0 + 2.0 * i as f64 / n as f64
            };
            let phi = if k > 0.0 {
                (k * t).sinh() / k.sinh()
            } else if k < 0.0 {
                (k.abs() * t).tanh() / k.abs().tanh()
            } else {
                t
            };
            half * phi
        })
        .collect()
}
