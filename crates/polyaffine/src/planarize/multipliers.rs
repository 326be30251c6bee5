//! The reported first-order optimality residual: least-squares multipliers with the planes
//! eliminated, solved exactly (sparse normal equations, corrected).
//!
//! At a planar mesh with best-fit planes, the KKT conditions of min E(x) subject to
//! n_f·x_i − d_f = 0 ask for multipliers λ with ∇E + Σ λ_{f,i} n_f e_{v_i} = 0 on the free
//! vertices and Σ_i λ_{f,i} ∂c_{f,i}/∂(plane) = 0 per face. The plane part says that λ_f
//! (one entry per corner of the face) is orthogonal to the constant vector and to the
//! in-plane coordinates (u_i, v_i) of the face's vertices, i.e. λ_f = N_f y_f with N_f an
//! orthonormal k × (k − 3) basis of that complement (from a Householder QR of [1 u v]).
//! What is left is a linear least-squares problem over y,
//!
//! ```text
//!   min_y ‖g + A y‖,   (A y)_v = Σ_{(f,i): v_i = v} n_f (N_f y_f)_i   (free v only),
//! ```
//!
//! whose normal matrix M = AᵀA couples faces that share a free vertex: its pattern depends
//! only on connectivity and the fixed set, so it is analysed once, in `Planarizer::new`.
//! The solution is refined by corrected semi-normal equations (the residual formed from A
//! itself, then one more solve with M), which recovers the accuracy that forming AᵀA loses.
//!
//! Why not the SQP's own estimate: the proximal multiplier update converges in a weakly
//! constrained direction (a collinear run of face vertices) at the rate 1/(1 + ρσ²/w),
//! so its residual stalls at a floor set by the factor's round-off; the exact fit has no
//! such floor, and any λ bounds the least-squares residual from above, so the fit is the
//! tightest honest report.

use super::{NOT_FREE, Plane, tangent_basis};
use crate::error::Result;
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::{FaceList, Vec3};
use nalgebra::DMatrix;

/// Rounds of the corrected semi-normal equations after the first solve.
const CORRECTIONS: usize = 2;

/// Which unknowns and corners the fit has (connectivity and fixed set only).
struct Layout {
    /// Fitted faces (degree ≥ 4, at least one free vertex).
    faces: Vec<usize>,
    /// Per fitted face: offset of its k − 3 unknowns in y, and of its basis in `basis`.
    offset: Vec<usize>,
    basis_offset: Vec<usize>,
    /// Per free vertex (in `free_vertices` order, CSR): its corners in fitted faces as
    /// (fitted face, corner index within the face).
    corner_start: Vec<usize>,
    corners: Vec<(usize, usize)>,
    unknowns: usize,
}

/// The planes-eliminated multiplier fit of one planarizer (pattern analysed once).
pub(super) struct MultiplierFit {
    layout: Layout,
    /// Per fitted face, N_f row-major (k rows, k − 3 columns), refreshed by `solve`.
    basis: Vec<f64>,
    pattern: SymmetricPattern,
    ldlt: SparseLdlt,
}

impl MultiplierFit {
    /// Pattern and symbolic analysis for `active_faces` of `faces` (faces whose vertices
    /// are all fixed are skipped: nothing moves them, their planes need no multipliers).
    pub(super) fn new(
        faces: &FaceList,
        active_faces: &[usize],
        free_index: &[usize],
        free_vertices: &[usize],
    ) -> Result<Self> {
        let fitted: Vec<usize> = active_faces
            .iter()
            .copied()
            .filter(|&f| faces.face(f).iter().any(|&v| free_index[v] != NOT_FREE))
            .collect();
        let mut offset = Vec::with_capacity(fitted.len());
        let mut basis_offset = Vec::with_capacity(fitted.len());
        let (mut unknowns, mut basis_len) = (0, 0);
        let mut per_vertex: Vec<Vec<(usize, usize)>> = vec![Vec::new(); free_vertices.len()];
        for (a, &f) in fitted.iter().enumerate() {
            let face = faces.face(f);
            offset.push(unknowns);
            basis_offset.push(basis_len);
            unknowns += face.len() - 3;
            basis_len += face.len() * (face.len() - 3);
            for (i, &v) in face.iter().enumerate() {
                if free_index[v] != NOT_FREE {
                    per_vertex[free_index[v]].push((a, i));
                }
            }
        }
        let mut corner_start = vec![0];
        let mut corners = Vec::new();
        for list in per_vertex {
            corners.extend(list);
            corner_start.push(corners.len());
        }
        let layout = Layout {
            faces: fitted,
            offset,
            basis_offset,
            corner_start,
            corners,
            unknowns,
        };
        let mut entries = Vec::new();
        layout.for_each_entry(faces, None, free_index, |r, c, _| entries.push((r, c)));
        let pattern = SymmetricPattern::new(unknowns, &entries)?;
        // Dense per-face blocks, as the step's matrix: supernodal (faer's default keeps
        // them simplicial; hex_mesh.obj --least-movement fits 19 times).
        let mut ldlt = SparseLdlt::analyze_blocked(&pattern, vec![1; unknowns])?;
        // M ⪰ 0 with O(1) entries (orthonormal bases, unit normals); a pivot this small
        // belongs to a dependent direction, whose multiplier is then left at ≈ 0.
        ldlt.set_regularization(1e-13, 1.0);
        Ok(MultiplierFit {
            layout,
            basis: vec![0.0; basis_len],
            pattern,
            ldlt,
        })
    }

    /// Least-squares multipliers (one per corner of `faces`, 0 on faces not fitted) at the
    /// planar `x` with planes `planes` and objective gradient `g`.
    pub(super) fn solve(
        &mut self,
        faces: &FaceList,
        planes: &[Plane],
        free_index: &[usize],
        free_vertices: &[usize],
        x: &[Vec3],
        g: &[Vec3],
    ) -> Result<Vec<f64>> {
        let normals: Vec<Vec3> = self.layout.faces.iter().map(|&f| planes[f].n).collect();
        for (a, &f) in self.layout.faces.iter().enumerate() {
            let face = faces.face(f);
            let k = face.len();
            let (t1, t2) = tangent_basis(planes[f].n);
            let centre = face.iter().map(|&v| x[v]).sum::<Vec3>() / k as f64;
            let b = DMatrix::from_fn(k, 3, |i, c| match c {
                0 => 1.0,
                1 => t1.dot(&(x[face[i]] - centre)),
                _ => t2.dot(&(x[face[i]] - centre)),
            });
            // Qᵀ of the Householder QR of [1 u v]: its last k − 3 rows span the complement.
            let mut qt = DMatrix::identity(k, k);
            b.qr().q_tr_mul(&mut qt);
            let n = &mut self.basis
                [self.layout.basis_offset[a]..self.layout.basis_offset[a] + k * (k - 3)];
            for i in 0..k {
                for j in 0..k - 3 {
                    n[i * (k - 3) + j] = qt[(3 + j, i)];
                }
            }
        }
        let mut values = Vec::new();
        self.layout.for_each_entry(
            faces,
            Some((&self.basis, &normals)),
            free_index,
            |_, _, v| values.push(v),
        );
        let matrix = self.pattern.matrix(&values)?;
        self.ldlt.factorize(&matrix)?;
        // y = 0, then y ← y − M⁻¹ Aᵀ (g + A y): the first pass is the normal equations, the
        // later ones the corrections. The best y (smallest residual) is kept.
        let mut y = vec![0.0; self.layout.unknowns];
        let mut best: Option<(f64, Vec<f64>)> = None;
        for _ in 0..=CORRECTIONS {
            let residual = self
                .layout
                .residual(&self.basis, faces, &normals, free_vertices, g, &y);
            let norm: f64 = residual.iter().map(|r| r.norm_squared()).sum();
            if best.as_ref().is_none_or(|(b, _)| norm < *b) {
                best = Some((norm, y.clone()));
            }
            let mut rhs =
                self.layout
                    .transpose_product(&self.basis, faces, &normals, free_index, &residual);
            self.ldlt
                .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                    &mut rhs,
                    self.layout.unknowns,
                    1,
                ));
            if !rhs.iter().all(|v| v.is_finite()) {
                break;
            }
            y.iter_mut().zip(&rhs).for_each(|(y, d)| *y -= d);
        }
        let residual = self
            .layout
            .residual(&self.basis, faces, &normals, free_vertices, g, &y);
        let norm: f64 = residual.iter().map(|r| r.norm_squared()).sum();
        if best.as_ref().is_none_or(|(b, _)| norm < *b) {
            best = Some((norm, y));
        }
        let y = best.map(|(_, y)| y).unwrap_or_default();
        let mut lambda = vec![0.0; faces.num_corners()];
        for (a, &f) in self.layout.faces.iter().enumerate() {
            let (k, s) = (faces.degree(f), faces.first_corner(f));
            let n = &self.basis[self.layout.basis_offset[a]..];
            for i in 0..k {
                lambda[s + i] = (0..k - 3)
                    .map(|j| n[i * (k - 3) + j] * y[self.layout.offset[a] + j])
                    .sum();
            }
        }
        Ok(lambda)
    }
}

impl Layout {
    /// Calls `emit(row, col, value)` for every lower-triangle entry of M = AᵀA, in a fixed
    /// order (the pattern's); with `basis` (the bases N_f and the fitted faces' normals)
    /// None the values are 0 (pattern only).
    fn for_each_entry(
        &self,
        faces: &FaceList,
        basis: Option<(&[f64], &[Vec3])>,
        free_index: &[usize],
        mut emit: impl FnMut(usize, usize, f64),
    ) {
        // Diagonal blocks N_fᵀ D N_f (D selects the free corners): I − the fixed corners'
        // part when most corners are free, so a large face costs (k − 3)² per fixed corner.
        for (a, &f) in self.faces.iter().enumerate() {
            let face = faces.face(f);
            let (k, m) = (face.len(), face.len() - 3);
            let fixed = face.iter().filter(|&&v| free_index[v] == NOT_FREE).count();
            for j in 0..m {
                for l in 0..=j {
                    let value = basis.map_or(0.0, |(basis, _)| {
                        let n = &basis[self.basis_offset[a]..];
                        let part = |free: bool| -> f64 {
                            (0..k)
                                .filter(|&i| (free_index[face[i]] != NOT_FREE) == free)
                                .map(|i| n[i * m + j] * n[i * m + l])
                                .sum()
                        };
                        if 2 * fixed <= k {
                            f64::from(u8::from(j == l)) - part(false)
                        } else {
                            part(true)
                        }
                    });
                    emit(self.offset[a] + j, self.offset[a] + l, value);
                }
            }
        }
        // Off-diagonal blocks: faces a > b sharing a free vertex, (n_a·n_b) N_a[i]ᵀ N_b[i'].
        for w in 0..self.corner_start.len() - 1 {
            let list = &self.corners[self.corner_start[w]..self.corner_start[w + 1]];
            for &(a, ia) in list {
                for &(b, ib) in list {
                    if a <= b {
                        continue;
                    }
                    let (ma, mb) = (
                        faces.degree(self.faces[a]) - 3,
                        faces.degree(self.faces[b]) - 3,
                    );
                    let dot = basis.map_or(0.0, |(_, n)| n[a].dot(&n[b]));
                    for j in 0..ma {
                        for l in 0..mb {
                            let value = basis.map_or(0.0, |(basis, _)| {
                                dot * basis[self.basis_offset[a] + ia * ma + j]
                                    * basis[self.basis_offset[b] + ib * mb + l]
                            });
                            emit(self.offset[a] + j, self.offset[b] + l, value);
                        }
                    }
                }
            }
        }
    }

    /// g + A y per free vertex (in `free_vertices` order).
    fn residual(
        &self,
        basis: &[f64],
        faces: &FaceList,
        normals: &[Vec3],
        free_vertices: &[usize],
        g: &[Vec3],
        y: &[f64],
    ) -> Vec<Vec3> {
        free_vertices
            .iter()
            .enumerate()
            .map(|(w, &v)| {
                let list = &self.corners[self.corner_start[w]..self.corner_start[w + 1]];
                list.iter().fold(g[v], |acc, &(a, i)| {
                    let m = faces.degree(self.faces[a]) - 3;
                    let n = &basis[self.basis_offset[a] + i * m..][..m];
                    let l: f64 = n.iter().zip(&y[self.offset[a]..]).map(|(n, y)| n * y).sum();
                    acc + normals[a] * l
                })
            })
            .collect()
    }

    /// Aᵀ r for r per free vertex.
    fn transpose_product(
        &self,
        basis: &[f64],
        faces: &FaceList,
        normals: &[Vec3],
        free_index: &[usize],
        r: &[Vec3],
    ) -> Vec<f64> {
        let mut out = vec![0.0; self.unknowns];
        for (a, &f) in self.faces.iter().enumerate() {
            let face = faces.face(f);
            let m = face.len() - 3;
            let n = &basis[self.basis_offset[a]..];
            for (i, &v) in face.iter().enumerate() {
                if free_index[v] == NOT_FREE {
                    continue;
                }
                let force = normals[a].dot(&r[free_index[v]]);
                for j in 0..m {
                    out[self.offset[a] + j] += n[i * m + j] * force;
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On three faces with fixed corners (a pentagon with 3 of 5 fixed takes the "free
    /// part" branch of its diagonal block, a hexagon with 3 of 6 the "I − fixed part" one):
    /// M from `for_each_entry` equals AᵀA formed densely from the definition of A, and
    /// `solve` reaches the least-squares residual of a dense SVD solve.
    #[test]
    fn fit_matches_a_dense_least_squares_solve() {
        let mut faces = FaceList::new();
        faces.push(&[0, 1, 2, 3, 4, 5]);
        faces.push(&[2, 1, 6, 7, 8]);
        faces.push(&[3, 2, 9, 10]);
        let nv = 11;
        let x: Vec<Vec3> = (0..nv)
            .map(|v| {
                let t = v as f64;
                Vec3::new(
                    t.cos() * (1.0 + 0.1 * t),
                    t.sin() * 0.7,
                    0.05 * (t * 1.3).sin(),
                )
            })
            .collect();
        let g: Vec<Vec3> = (0..nv)
            .map(|v| Vec3::new((v as f64 * 0.9).sin(), (v as f64 * 1.7).cos(), 0.3))
            .collect();
        let planes: Vec<Plane> = (0..faces.len())
            .map(|f| {
                let c = faces.face(f);
                let n = (x[c[1]] - x[c[0]]).cross(&(x[c[2]] - x[c[0]])).normalize();
                Plane {
                    n,
                    d: n.dot(&x[c[0]]),
                }
            })
            .collect();
        let fixed = [0, 4, 5, 6, 7];
        let mut free_index = vec![NOT_FREE; nv];
        let mut free_vertices = Vec::new();
        for v in (0..nv).filter(|v| !fixed.contains(v)) {
            free_index[v] = free_vertices.len();
            free_vertices.push(v);
        }
        let mut fit = MultiplierFit::new(&faces, &[0, 1, 2], &free_index, &free_vertices).unwrap();
        let lambda = fit
            .solve(&faces, &planes, &free_index, &free_vertices, &x, &g)
            .unwrap();
        let layout = &fit.layout;
        let normals: Vec<Vec3> = planes.iter().map(|p| p.n).collect();
        let mut m = DMatrix::zeros(layout.unknowns, layout.unknowns);
        layout.for_each_entry(
            &faces,
            Some((&fit.basis, &normals)),
            &free_index,
            |r, c, v| {
                assert!(r >= c);
                m[(r, c)] += v;
                if r != c {
                    m[(c, r)] += v;
                }
            },
        );
        // A: one column per unknown, 3 rows per free vertex; b = g on the free vertices.
        let rows = 3 * free_vertices.len();
        let mut a = DMatrix::zeros(rows, layout.unknowns);
        for (f, &face) in layout.faces.iter().enumerate() {
            let corners = faces.face(face);
            let k = corners.len() - 3;
            for (i, &v) in corners.iter().enumerate() {
                if free_index[v] == NOT_FREE {
                    continue;
                }
                for j in 0..k {
                    let w = fit.basis[layout.basis_offset[f] + i * k + j];
                    for r in 0..3 {
                        a[(3 * free_index[v] + r, layout.offset[f] + j)] += normals[f][r] * w;
                    }
                }
            }
        }
        let expected = a.transpose() * &a;
        assert!((&m - &expected).amax() <= 1e-14, "{m} vs {expected}");
        let b = nalgebra::DVector::from_fn(rows, |r, _| g[free_vertices[r / 3]][r % 3]);
        let y = a.clone().svd(true, true).solve(&(-&b), 1e-14).unwrap();
        let dense = (&b + &a * y).norm();
        // The residual of the returned corner multipliers, formed from their definition.
        let mut force: Vec<Vec3> = free_vertices.iter().map(|&v| g[v]).collect();
        for f in 0..faces.len() {
            for (i, &v) in faces.face(f).iter().enumerate() {
                if free_index[v] != NOT_FREE {
                    force[free_index[v]] += normals[f] * lambda[faces.first_corner(f) + i];
                }
            }
        }
        let ours = force.iter().map(|r| r.norm_squared()).sum::<f64>().sqrt();
        // The planes' stationarity rows vanish: each face's λ is orthogonal to 1 and to its
        // in-plane coordinates.
        for (f, plane) in planes.iter().enumerate() {
            let c = faces.face(f);
            let l = &lambda[faces.first_corner(f)..][..c.len()];
            let (t1, t2) = tangent_basis(plane.n);
            let centre = c.iter().map(|&v| x[v]).sum::<Vec3>() / c.len() as f64;
            let rows = [
                l.iter().sum::<f64>(),
                c.iter()
                    .zip(l)
                    .map(|(&v, l)| t1.dot(&(x[v] - centre)) * l)
                    .sum(),
                c.iter()
                    .zip(l)
                    .map(|(&v, l)| t2.dot(&(x[v] - centre)) * l)
                    .sum(),
            ];
            let scale = l.iter().fold(0.0f64, |a, l| a.max(l.abs()));
            assert!(
                scale > 0.0 && rows.iter().all(|r| r.abs() <= 1e-13 * scale),
                "{rows:?}"
            );
        }
        assert!(
            dense > 0.1,
            "the test must have a non-zero residual: {dense}"
        );
        assert!((ours - dense).abs() <= 1e-12 * dense, "{ours} vs {dense}");
    }
}
