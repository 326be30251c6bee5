//! The affine-map compatibility system of the paper (§2, eqs. 1–3, App. B), in a reduced
//! parametrization.
//!
//! # Parametrization
//! The paper's unknowns are one 3×3 map A_f per face and the new positions q, tied by the
//! compatibility conditions (p_i − p_j) A_f = q_i − q_j on every halfedge (eq. 2, row
//! vectors). We use instead the vertex positions q plus, per face, one vector m_f: the
//! image of the face's (scaled) rest normal, m_f = h_f n_f A_f. A_f is then the
//! least-squares fit
//!
//! ```text
//!   A_f = M_f⁺ [D_f; m_f],   M_f = [e_0; …; e_{n−1}; h_f n_f]   ((n+1)×3),
//! ```
//!
//! with rest edges e_k = p_{k+1} − p_k and target edges D_k = q_{k+1} − q_k. This is linear
//! in (q, m_f): every column of A_f is `op_f · (q_{v_0..v_{n−1}}, m_f)` for a fixed 3×(n+1)
//! operator. The compatibility conditions become "the fit is exact": the residual
//! (I − M_f M_f⁺)[D_f; m_f] must vanish. That projector has rank n − 2; one direction,
//! (1,…,1,0), is satisfied identically because target edges around a face sum to zero (the
//! paper's redundant edge equation), so we keep an orthonormal basis Y_f of the other n − 3
//! directions and impose Y_fᵀ[D_f; m_f] = 0: n − 3 independent rows per face, none for
//! triangles. The rank deficiency is thus removed explicitly, face by face.
//!
//! Why this form: it is *equivalent* to eq. 2 for every non-degenerate rest face, planar or
//! not (\[M_f\] has rank 3, so an exact A_f is unique and m_f = h_f n_f A_f recovers the
//! paper's variables), it has 3|F| fewer unknowns and constraint rows than the full (A, q)
//! system, it makes the normal fibre of §5.1 an explicit, regularized unknown, and the
//! remaining constraints are exactly App. B's count (n − 3 rows per face plus the
//! "phantom" normal condition absorbed into m_f). For an exactly planar face the rows do
//! not involve m_f at all: they say the new face is an affine image of the old one.
//!
//! The coordinates separate: the same operators act on the x, y and z columns.

use crate::error::{Element, Error, Result};
use crate::mesh::{PolyMesh, Vec3};
use crate::quality::{face_centroid, face_vector_area};
use nalgebra::{DMatrix, Matrix3};

/// Per-face rest frames and compatibility operators for one rest mesh.
#[derive(Debug, Clone)]
pub struct CompatibilitySystem {
    /// `op[op_offset(f) + j]`, j = 0..=n: column-operator weights. Column c of A_f is
    /// Σ_j op_j q_{v_j}[c] + op_n m_f[c]; as a matrix, A_f = Σ_j op_j q_jᵀ + op_n m_fᵀ.
    op: Vec<Vec3>,
    /// Constraint rows, flat: face f has `degree − 3` rows of length `degree + 1`.
    rows: Vec<f64>,
    row_offset: Vec<usize>,
    face_offset: Vec<usize>,
    degree: Vec<usize>,
    /// Rest unit normal (Newell), rest plane basis (t1, t2), normal scale h_f (mean edge
    /// length), rest area and centroid of each face.
    pub normals: Vec<Vec3>,
    /// Per face: an orthonormal basis (t1, t2) of the rest plane.
    pub tangents: Vec<[Vec3; 2]>,
    /// Per face: the normal scale h_f (mean edge length), so m_f = h_f n_f A_f has edge units.
    pub normal_scale: Vec<f64>,
    /// Per face: the rest area.
    pub areas: Vec<f64>,
    /// Per face: the rest centroid.
    pub centroids: Vec<Vec3>,
}

impl CompatibilitySystem {
    /// Builds the operators for the rest positions of `mesh`. Fails on a face whose rest
    /// geometry has no well-defined affine frame (repeated vertex, zero area, collinear).
    pub fn new(mesh: &PolyMesh) -> Result<Self> {
        Self::build(mesh, None)
            .map_err(|(f, why)| Error::invalid_mesh(Element::Face(f), format!("face {f}: {why}")))
    }

    /// Like `new`, but a failure gives the offending face and the reason separately, and
    /// faces with `required[f] == false` may be degenerate: they get an inert placeholder
    /// (zero operator, no rows, zero area) and must not be used as map unknowns.
    pub(crate) fn build(
        mesh: &PolyMesh,
        required: Option<&[bool]>,
    ) -> std::result::Result<Self, (usize, String)> {
        let nf = mesh.num_faces();
        let faces = mesh.faces();
        let mut sys = CompatibilitySystem {
            op: Vec::with_capacity(faces.num_corners() + nf),
            rows: Vec::new(),
            row_offset: Vec::with_capacity(nf + 1),
            face_offset: Vec::with_capacity(nf + 1),
            degree: Vec::with_capacity(nf),
            normals: Vec::with_capacity(nf),
            tangents: Vec::with_capacity(nf),
            normal_scale: Vec::with_capacity(nf),
            areas: Vec::with_capacity(nf),
            centroids: Vec::with_capacity(nf),
        };
        sys.row_offset.push(0);
        sys.face_offset.push(0);
        let mut pts = Vec::new();
        for f in 0..nf {
            pts.clear();
            pts.extend(mesh.face_points(f));
            let va = face_vector_area(mesh, f);
            if let Err(why) = sys.push_polygon(&pts, va, true) {
                if required.is_none_or(|r| r[f]) {
                    return Err((f, why));
                }
                sys.push_placeholder(pts.len());
            }
            sys.centroids.push(face_centroid(mesh, f));
        }
        Ok(sys)
    }

    /// Appends one polygon (a face, or a planar curve treated as one, paper §3.4).
    /// `closed`: whether the last vertex connects back to the first. Returns a reason on
    /// degenerate input.
    pub(crate) fn push_polygon(
        &mut self,
        pts: &[Vec3],
        vector_area: Vec3,
        closed: bool,
    ) -> std::result::Result<(), String> {
        let n = pts.len();
        let ne = if closed { n } else { n - 1 };
        let edges: Vec<Vec3> = (0..ne).map(|k| pts[(k + 1) % n] - pts[k]).collect();
        let mean_len = edges.iter().map(|e| e.norm()).sum::<f64>() / ne as f64;
        if !(mean_len > 0.0) {
            return Err("all its vertices coincide".into());
        }
        if (0..n).any(|i| (i + 1..n).any(|j| (pts[i] - pts[j]).norm() <= 1e-12 * mean_len)) {
            return Err("two of its vertices coincide".into());
        }
        // Normal: Newell for faces; for open curves the best-fit plane normal.
        let normal = if closed && vector_area.norm() > 1e-12 * mean_len * mean_len {
            vector_area.normalize()
        } else {
            best_fit_normal(pts).ok_or("its vertices are collinear")?
        };
        let area = vector_area.norm();
        let h = mean_len;
        // For an open curve, project the rest edges into the best-fit plane so that the
        // curve's image is planar even if the rest curve is only nearly so.
        let edges: Vec<Vec3> = if closed {
            edges
        } else {
            edges.iter().map(|e| e - normal * normal.dot(e)).collect()
        };
        // M = [e_0; …; e_{ne−1}; h n], MᵀM = Σ e eᵀ + h² n nᵀ.
        let mut mtm = normal * normal.transpose() * (h * h);
        for e in &edges {
            mtm += e * e.transpose();
        }
        let inv = mtm
            .try_inverse()
            .filter(|m| m.iter().all(|x| x.is_finite()))
            .ok_or("its edges do not span a plane (collinear vertices)")?;
        // Conditioning check: a sliver face gives an ill-defined map.
        let cond = mtm.norm() * inv.norm();
        if !(cond < 1e12) {
            return Err("it is too thin to define an affine frame".into());
        }
        // P = (MᵀM)⁻¹ Mᵀ, columns P_k = inv e_k (k < ne), P_ne = inv h n.
        let pcol: Vec<Vec3> = edges
            .iter()
            .map(|e| inv * e)
            .chain(std::iter::once(inv * normal * h))
            .collect();
        // op_j = P_{j−1} − P_j (from D_k = q_{k+1} − q_k), op_n = P_ne.
        for j in 0..n {
            let into = if closed || j > 0 {
                pcol[(j + ne - 1) % ne]
            } else {
                Vec3::zeros()
            };
            let out = if j < ne { pcol[j] } else { Vec3::zeros() };
            self.op.push(into - out);
        }
        self.op.push(pcol[ne]);

        // Residual projector R = I − M P on (ne+1)-space; remove the identically satisfied
        // direction w = (1,…,1,0)/√n of closed polygons; keep the eigenvectors with
        // eigenvalue 1 (R is an orthogonal projector, so its eigenvalues are 0 or 1).
        let dim = ne + 1;
        let mrow = |k: usize| if k < ne { edges[k] } else { normal * h };
        let mut r = DMatrix::<f64>::identity(dim, dim);
        for a in 0..dim {
            for b in 0..dim {
                r[(a, b)] -= mrow(a).dot(&pcol[b]);
            }
        }
        if closed {
            let s = 1.0 / ne as f64;
            for a in 0..ne {
                for b in 0..ne {
                    r[(a, b)] -= s;
                }
            }
        }
        let expected = if closed {
            n.saturating_sub(3)
        } else {
            ne.saturating_sub(2)
        };
        if expected > 0 {
            let eig = r.symmetric_eigen();
            let keep: Vec<usize> = (0..dim).filter(|&i| eig.eigenvalues[i] > 0.5).collect();
            if keep.len() != expected {
                return Err(format!(
                    "its compatibility rows have rank {} instead of {expected}",
                    keep.len()
                ));
            }
            // Row for eigenvector y over local unknowns (q_0..q_{n−1}, m):
            // coefficient of q_j is y_{j−1} − y_j, of m is y_ne.
            for &i in &keep {
                let y = eig.eigenvectors.column(i);
                for j in 0..n {
                    let into = if closed || j > 0 {
                        y[(j + ne - 1) % ne]
                    } else {
                        0.0
                    };
                    let out = if j < ne { y[j] } else { 0.0 };
                    self.rows.push(into - out);
                }
                self.rows.push(y[ne]);
            }
        }
        self.row_offset.push(self.rows.len());
        self.face_offset.push(self.op.len());
        self.degree.push(n);
        let t1 = any_perpendicular(normal);
        self.tangents.push([t1, normal.cross(&t1)]);
        self.normals.push(normal);
        self.normal_scale.push(h);
        self.areas.push(area);
        Ok(())
    }

    fn push_placeholder(&mut self, n: usize) {
        self.op.extend(std::iter::repeat_n(Vec3::zeros(), n + 1));
        self.row_offset.push(self.rows.len());
        self.face_offset.push(self.op.len());
        self.degree.push(n);
        self.tangents.push([Vec3::x(), Vec3::y()]);
        self.normals.push(Vec3::z());
        self.normal_scale.push(0.0);
        self.areas.push(0.0);
    }

    /// Number of polygons (faces, then any curves appended after construction).
    pub fn len(&self) -> usize {
        self.degree.len()
    }
    /// True when there are no polygons.
    pub fn is_empty(&self) -> bool {
        self.degree.is_empty()
    }
    /// Number of vertices n of polygon f.
    pub fn degree(&self, f: usize) -> usize {
        self.degree[f]
    }
    /// The 3×(n+1) map operator of polygon f, as n+1 column vectors.
    pub fn operator(&self, f: usize) -> &[Vec3] {
        &self.op[self.face_offset[f]..self.face_offset[f + 1]]
    }
    /// Number of compatibility rows of polygon f (n − 3 for a face).
    pub fn num_rows(&self, f: usize) -> usize {
        (self.row_offset[f + 1] - self.row_offset[f]) / (self.degree[f] + 1)
    }
    /// Row r of polygon f: n+1 coefficients over (q_{v_0..v_{n−1}}, m_f).
    pub fn row(&self, f: usize, r: usize) -> &[f64] {
        let w = self.degree[f] + 1;
        let s = self.row_offset[f] + r * w;
        &self.rows[s..s + w]
    }
    /// Compatibility rows over all polygons (Σ n_f − 3 for the faces).
    pub fn total_rows(&self) -> usize {
        (0..self.len()).map(|f| self.num_rows(f)).sum()
    }

    /// The rest normal image h_f n_f: the value of m_f for the identity map.
    pub fn rest_normal_image(&self, f: usize) -> Vec3 {
        self.normals[f] * self.normal_scale[f]
    }

    /// A_f from the positions of the polygon's vertices (in order) and m_f.
    pub fn map_from(&self, f: usize, pts: impl Iterator<Item = Vec3>, m: Vec3) -> Matrix3<f64> {
        let op = self.operator(f);
        let mut a = op[op.len() - 1] * m.transpose();
        for (o, q) in op.iter().zip(pts) {
            a += o * q.transpose();
        }
        a
    }

    /// The normal image m_f that an exact map taking the rest polygon to target points
    /// `pts` would give, choosing the target's normal direction and scaling it by the
    /// square root of the area ratio (so similarities map exactly).
    pub fn normal_image_for(&self, f: usize, pts: &[Vec3]) -> Vec3 {
        let n = pts.len();
        let mut va = Vec3::zeros();
        for i in 0..n {
            va += pts[i].cross(&pts[(i + 1) % n]);
        }
        va *= 0.5;
        let a = va.norm();
        if a == 0.0 || self.areas[f] == 0.0 {
            return self.rest_normal_image(f);
        }
        va / a * (self.normal_scale[f] * (a / self.areas[f]).sqrt())
    }
}

/// The fairness weights of paper eqs. 4–5 with every face active and inverse-area face
/// weights, as (face weights, Dirichlet pairs), computed by
/// [`crate::deform::FairnessWeights`] (the one definition of the weights). The Dirichlet
/// weights are returned without deform's reference stiffness κ: shape-space exploration
/// mixes the energies with its own user-given ratio (`--energy similarity=…,dirichlet=…`),
/// which plays the role of κλ. `positions` must be those `compat` was built from.
pub fn fairness_weights(
    compat: &CompatibilitySystem,
    topo: &crate::mesh::Topology,
    positions: &[Vec3],
) -> (Vec<f64>, Vec<(usize, usize, f64)>) {
    let active = vec![true; topo.num_faces()];
    let w = crate::deform::FairnessWeights::new(
        topo,
        compat,
        positions,
        &active,
        crate::deform::FaceWeighting::InverseArea,
    );
    let kappa = crate::deform::weights::DIRICHLET_STIFFNESS;
    let pairs = w
        .dirichlet
        .into_iter()
        .map(|(f, g, wfg)| (f, g, wfg / kappa))
        .collect();
    (w.faces, pairs)
}

/// Unit normal of the least-squares plane through `pts`, or None if they are collinear.
pub fn best_fit_normal(pts: &[Vec3]) -> Option<Vec3> {
    let c = pts.iter().sum::<Vec3>() / pts.len() as f64;
    let mut cov = Matrix3::zeros();
    for p in pts {
        let d = p - c;
        cov += d * d.transpose();
    }
    let eig = cov.symmetric_eigen();
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    // Collinear: the two smallest spreads both vanish.
    if eig.eigenvalues[idx[1]] <= 1e-24 * eig.eigenvalues[idx[2]].max(f64::MIN_POSITIVE) {
        return None;
    }
    Some(eig.eigenvectors.column(idx[0]).into_owned().normalize())
}

/// A unit vector perpendicular to the unit vector `n`.
pub fn any_perpendicular(n: Vec3) -> Vec3 {
    let a = if n.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    n.cross(&a).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(z: f64) -> PolyMesh {
        PolyMesh::from_faces(
            vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.2, 1.0, z),
                Vec3::new(0.1, 0.9, 0.0),
            ],
            &[vec![0, 1, 2, 3]],
        )
        .unwrap()
    }

    #[test]
    fn identity_positions_give_identity_map_and_zero_residual() {
        for z in [0.0, 0.05] {
            let m = quad(z);
            let sys = CompatibilitySystem::new(&m).unwrap();
            let a = sys.map_from(0, m.positions.iter().copied(), sys.rest_normal_image(0));
            assert!((a - Matrix3::identity()).norm() < 1e-13, "{a}");
            assert_eq!(sys.num_rows(0), 1);
            let row = sys.row(0, 0);
            let res: f64 = (0..3)
                .map(|c| {
                    let mut s = row[4] * sys.rest_normal_image(0)[c];
                    for j in 0..4 {
                        s += row[j] * m.positions[j][c];
                    }
                    s.abs()
                })
                .sum();
            assert!(res < 1e-14);
        }
    }

    #[test]
    fn planar_face_rows_do_not_involve_the_normal() {
        let sys = CompatibilitySystem::new(&quad(0.0)).unwrap();
        assert!(sys.row(0, 0)[4].abs() < 1e-14);
        let bent = CompatibilitySystem::new(&quad(0.1)).unwrap();
        assert!(bent.row(0, 0)[4].abs() > 1e-3);
    }

    #[test]
    fn affine_image_satisfies_rows_and_is_recovered() {
        let m = quad(0.0);
        let sys = CompatibilitySystem::new(&m).unwrap();
        let a = Matrix3::new(1.1, 0.2, -0.3, 0.1, 0.9, 0.4, 0.3, -0.2, 1.3);
        let t = Vec3::new(0.5, -1.0, 2.0);
        let q: Vec<Vec3> = m
            .positions
            .iter()
            .map(|p| (p.transpose() * a).transpose() + t)
            .collect();
        let mimg = (sys.rest_normal_image(0).transpose() * a).transpose();
        let got = sys.map_from(0, q.iter().copied(), mimg);
        assert!((got - a).norm() < 1e-12);
        let row = sys.row(0, 0);
        for c in 0..3 {
            let mut s = row[4] * mimg[c];
            for j in 0..4 {
                s += row[j] * q[j][c];
            }
            assert!(s.abs() < 1e-13);
        }
        // A non-affine (bent) target violates the row.
        let mut bent = q.clone();
        bent[2].z += 0.1;
        let s: f64 = (0..4).map(|j| row[j] * bent[j].z).sum::<f64>() + row[4] * mimg.z;
        assert!(s.abs() > 1e-3);
    }

    /// README "Parametrization": the rows are equivalent to eq. 2 (with the phantom normal
    /// condition) for every non-degenerate face, planar or not. Per coordinate, eq. 2's
    /// solutions (q, m) = (p A + t, h n A) form the 4-dimensional span of the fields
    /// (p_x, h n_x), (p_y, h n_y), (p_z, h n_z) and (1, 0). The face's n − 3 rows must be
    /// independent and vanish on those four fields: then their null space, of dimension
    /// (n + 1) − (n − 3) = 4, is exactly that span.
    #[test]
    fn rows_have_exactly_the_solutions_of_eq_2_planar_or_not() {
        use nalgebra::DMatrix;
        let polygon = |n: usize, bend: f64| -> PolyMesh {
            let pts: Vec<Vec3> = (0..n)
                .map(|k| {
                    let t = k as f64 * std::f64::consts::TAU / n as f64;
                    let (x, y) = (1.3 * t.cos(), 0.8 * t.sin() + 0.1 * t);
                    Vec3::new(x, y, bend * (x * y + 0.3 * x * x))
                })
                .collect();
            PolyMesh::from_faces(pts, &[(0..n).collect()]).unwrap()
        };
        for n in [4, 5, 6, 8] {
            for bend in [0.0, 0.05, 0.4] {
                let mesh = polygon(n, bend);
                let sys = CompatibilitySystem::new(&mesh).unwrap();
                let k = sys.num_rows(0);
                assert_eq!(k, n - 3, "n = {n}");
                let rows = DMatrix::from_fn(k, n + 1, |r, c| sys.row(0, r)[c]);
                let sv = rows.clone().svd(false, false).singular_values;
                let smax = sv.max();
                assert!(sv.iter().all(|&x| x > 1e-6 * smax), "n = {n}: {sv}");
                let hn = sys.rest_normal_image(0);
                let fields = DMatrix::from_fn(n + 1, 4, |i, c| match (i < n, c) {
                    (true, 3) => 1.0,
                    (true, c) => mesh.positions[i][c],
                    (false, 3) => 0.0,
                    (false, c) => hn[c],
                });
                let fsv = fields.clone().svd(false, false).singular_values;
                assert!(fsv.min() > 1e-6 * fsv.max(), "n = {n}: {fsv}");
                let res = (&rows * &fields).norm();
                assert!(
                    res <= 1e-12 * smax * fields.norm(),
                    "n = {n}, bend {bend}: {res}"
                );
            }
        }
    }

    #[test]
    fn hexagon_has_three_rows_triangle_none() {
        let hex: Vec<Vec3> = (0..6)
            .map(|k| {
                let t = k as f64 * std::f64::consts::PI / 3.0;
                Vec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        let m = PolyMesh::from_faces(hex, &[vec![0, 1, 2, 3, 4, 5], vec![0, 1, 2]]).unwrap();
        let sys = CompatibilitySystem::new(&m).unwrap();
        assert_eq!(sys.num_rows(0), 3);
        assert_eq!(sys.num_rows(1), 0);
    }

    #[test]
    fn degenerate_faces_are_rejected_with_their_index() {
        let m = PolyMesh::from_faces(
            vec![Vec3::zeros(), Vec3::x(), Vec3::x() * 2.0, Vec3::y()],
            &[vec![0, 1, 3], vec![0, 1, 2]],
        )
        .unwrap();
        let e = CompatibilitySystem::new(&m).unwrap_err().to_string();
        assert!(e.contains("face 1"), "{e}");
    }
}
