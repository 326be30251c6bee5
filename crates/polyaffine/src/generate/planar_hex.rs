//! Planar-hexagon meshes from tangent planes of a convex surface.
//!
//! Take a regular triangulation of sample points p_v on a convex surface, with tangent
//! planes P_v. For each triangle (u, v, w), the three planes meet in one point, the
//! triangle's dual vertex. The dual face of an interior sample v is the cycle of dual
//! vertices of the triangles around v. All of them lie on P_v (each is on the tangent
//! plane of every corner of its triangle), so the face is planar by construction: this is
//! the classical tangent-plane construction of planar-hexagon (P-Hex) meshes, the dual of
//! a triangulation, and the kind of polyhedral surface the paper's affine maps act on
//! (Vaxman 2012, §1 and Fig. 9).
//!
//! Numerically, a dual vertex is a 3×3 solve. LU with partial pivoting is backward
//! stable, so its *residuals* n_i·x − d_i are a few ulps of the data even though the
//! system is ill-conditioned for nearby, almost parallel planes. Solving relative to the
//! triangle's centroid keeps those data (and so the residuals) at the scale of the
//! triangle, not of the whole mesh. The residual is exactly the distance to each plane,
//! i.e. the non-planarity.
//!
//! Convexity: the faces are convex when the triangulation is Delaunay in the right sense.
//! For the paraboloid z = ½ uᵀK u, the tangent planes at u_i, u_j meet above the
//! K-bisector of u_i, u_j, so the projected faces are the Voronoi cells of the samples in
//! the metric K. We therefore place a regular triangular lattice in w = K^{1/2} u, where
//! its Voronoi cells are regular hexagons: every projected face is an affine image of a
//! regular hexagon. For the sphere, the faces are the central projections of the
//! spherical Voronoi cells; the lattice is lifted to the sphere by inverse stereographic
//! projection, which maps circles to circles and so keeps the triangulation Delaunay,
//! hence the cells (and their projections) convex. `build` checks convexity and
//! orientation of every face anyway.

use super::{check_count, check_positive, checked_faces, split_target};
use crate::error::{Error, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3};
use nalgebra::Matrix3;

/// The convex surface whose tangent planes are intersected. Both are bowls opening to +z
/// with their lowest point at the origin; the face normals point to +z (into the bowl).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ConvexSurface {
    /// z = ½ (a x² + b y²), curvatures a, b > 0 at the apex.
    Paraboloid {
        /// Curvature along x at the apex (> 0).
        a: f64,
        /// Curvature along y at the apex (> 0).
        b: f64,
    },
    /// The sphere of `radius` centred at (0, 0, radius); the lattice covers part of its
    /// lower hemisphere.
    Sphere {
        /// Sphere radius (> 0).
        radius: f64,
    },
}

/// A disk of `nx × ny` planar convex hexagons (rows offset by half a cell, like a
/// honeycomb), from the tangent planes of `surface` at a triangular lattice of width
/// `size` (in lattice units; see the module docs).
///
/// Counts: F = nx·ny hexagons, V = 2(nx·ny + nx + ny), E = V + F − 1. Topology: disk,
/// χ = 1, one boundary loop of 4(nx + ny) − 2 edges. Every face is convex and oriented
/// with its normal to +z.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarHexParams {
    /// Hexagons per row (>= 1).
    pub nx: usize,
    /// Rows of hexagons (>= 1).
    pub ny: usize,
    /// Lattice width in x (> 0). For the sphere it must keep the lattice inside the
    /// lower hemisphere (its half-diagonal < 2·radius).
    pub size: f64,
    /// The surface whose tangent planes make the faces.
    pub surface: ConvexSurface,
}

impl Default for PlanarHexParams {
    fn default() -> Self {
        PlanarHexParams {
            nx: 12,
            ny: 12,
            size: 2.0,
            surface: ConvexSurface::Paraboloid { a: 1.0, b: 0.6 },
        }
    }
}

impl PlanarHexParams {
    /// Faces the parameters give (nx · ny).
    pub fn num_faces(&self) -> usize {
        self.nx.saturating_mul(self.ny)
    }
    /// Vertices the parameters give (2 (nx·ny + nx + ny)).
    pub fn num_vertices(&self) -> usize {
        self.nx
            .saturating_mul(self.ny)
            .saturating_add(self.nx)
            .saturating_add(self.ny)
            .saturating_mul(2)
    }
    /// Same shape with roughly as many rows as columns (in length) and at least `target`
    /// faces. Rows are √3/2 of a column apart, so ny ≈ nx · 2/√3 for a square patch.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let (ny, nx) = split_target(target, 2.0 / 3f64.sqrt(), 1);
        PlanarHexParams {
            nx,
            ny,
            ..self.clone()
        }
    }

    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("nx", self.nx, 1)?;
        check_count("ny", self.ny, 1)?;
        checked_faces(&[self.nx, self.ny])?;
        check_positive("size", self.size)?;
        let (cols, rows) = (self.nx + 2, self.ny + 2);
        let s = self.size / (cols as f64 - 0.5);
        let h = s * 0.75f64.sqrt();
        // Lattice point (i, j): x = (i + (j mod 2)/2)·s, y = j·h, centred on the origin.
        let (cx, cy) = (0.5 * (cols as f64 - 0.5) * s, 0.5 * (rows - 1) as f64 * h);
        let lattice = |i: usize, j: usize| {
            let x = (i as f64 + if j % 2 == 1 { 0.5 } else { 0.0 }) * s - cx;
            (x, j as f64 * h - cy)
        };
        let sample = match self.surface {
            ConvexSurface::Paraboloid { a, b } => {
                check_positive("the paraboloid curvature a", a)?;
                check_positive("the paraboloid curvature b", b)?;
                Sampler::Paraboloid {
                    ia: 1.0 / a.sqrt(),
                    ib: 1.0 / b.sqrt(),
                    a,
                    b,
                }
            }
            ConvexSurface::Sphere { radius } => {
                check_positive("the sphere radius", radius)?;
                let half_diag = (cx * cx + cy * cy).sqrt();
                if half_diag >= 2.0 * radius {
                    return Err(Error::invalid_setup(format!(
                        "the lattice (half-diagonal {half_diag}) does not fit in the lower \
                         hemisphere of the sphere of radius {radius}: use size < {}",
                        self.size * 2.0 * radius / half_diag
                    )));
                }
                Sampler::Sphere { radius }
            }
        };

        // Samples: point and unit normal on the surface.
        let id = |i: usize, j: usize| i + j * cols;
        let mut points = Vec::with_capacity(cols * rows);
        let mut normals = Vec::with_capacity(cols * rows);
        let mut plane_xy = Vec::with_capacity(cols * rows);
        for j in 0..rows {
            for i in 0..cols {
                let w = lattice(i, j);
                let (p, n) = sample.point_normal(w);
                points.push(p);
                normals.push(n);
                plane_xy.push(w);
            }
        }

        // The triangles between consecutive rows, counter-clockwise in the lattice plane.
        let mut tris: Vec<[usize; 3]> = Vec::with_capacity(2 * cols * rows);
        for j in 0..rows - 1 {
            for i in 0..cols - 1 {
                let (t1, t2) = if j % 2 == 0 {
                    // Row j+1 is shifted right: (i, j+1) sits above the gap i..i+1.
                    (
                        [id(i, j), id(i + 1, j), id(i, j + 1)],
                        [id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)],
                    )
                } else {
                    // Row j is shifted right: (i, j) sits below the gap i..i+1 of row j+1.
                    (
                        [id(i, j), id(i + 1, j + 1), id(i, j + 1)],
                        [id(i, j), id(i + 1, j), id(i + 1, j + 1)],
                    )
                };
                tris.push(t1);
                tris.push(t2);
            }
        }
        for t in &mut tris {
            let [a, b, c] = t.map(|v| plane_xy[v]);
            let area2 = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
            if area2 < 0.0 {
                t.swap(1, 2);
            }
        }

        // Triangles around each sample.
        let mut around: Vec<Vec<usize>> = vec![Vec::new(); points.len()];
        for (t, tri) in tris.iter().enumerate() {
            for &v in tri {
                around[v].push(t);
            }
        }

        let mut dual_index = vec![usize::MAX; tris.len()];
        let mut positions: Vec<Vec3> = Vec::new();
        let mut faces = FaceList::with_capacity(self.num_faces(), 6 * self.num_faces());
        let mut ring: Vec<usize> = Vec::with_capacity(8);
        for v in 0..points.len() {
            if !closed_ring(v, &around[v], &tris, &mut ring) {
                continue; // a boundary sample: its ring of triangles is incomplete
            }
            let mut face = Vec::with_capacity(ring.len());
            for &t in &ring {
                if dual_index[t] == usize::MAX {
                    dual_index[t] = positions.len();
                    positions.push(dual_vertex(&tris[t], &points, &normals)?);
                }
                face.push(dual_index[t]);
            }
            check_convex(v, &face, &positions, normals[v])?;
            faces.push(&face);
        }
        if faces.len() != self.num_faces() {
            return Err(Error::Numerical(format!(
                "planar-hex construction produced {} faces, expected {}",
                faces.len(),
                self.num_faces()
            )));
        }
        PolyMesh::new(positions, faces)
    }
}

enum Sampler {
    /// Lattice coordinates w map to u = (w_x/√a, w_y/√b).
    Paraboloid {
        a: f64,
        b: f64,
        ia: f64,
        ib: f64,
    },
    Sphere {
        radius: f64,
    },
}

impl Sampler {
    fn point_normal(&self, (wx, wy): (f64, f64)) -> (Vec3, Vec3) {
        match *self {
            Sampler::Paraboloid { a, b, ia, ib } => {
                let (x, y) = (wx * ia, wy * ib);
                let p = Vec3::new(x, y, 0.5 * (a * x * x + b * y * y));
                (p, Vec3::new(-a * x, -b * y, 1.0).normalize())
            }
            Sampler::Sphere { radius } => {
                // Inverse stereographic projection from the north pole (0, 0, 2R) onto the
                // sphere through the origin (its south pole), from the plane z = 0.
                let r2 = wx * wx + wy * wy;
                let t = 4.0 * radius * radius / (r2 + 4.0 * radius * radius);
                let p = Vec3::new(t * wx, t * wy, 2.0 * radius * (1.0 - t));
                let n = (Vec3::new(0.0, 0.0, radius) - p).normalize();
                (p, n)
            }
        }
    }
}

/// Orders the triangles around `v` counter-clockwise into `ring`; false if they do not
/// close up (v is on the boundary of the triangulation).
fn closed_ring(v: usize, incident: &[usize], tris: &[[usize; 3]], ring: &mut Vec<usize>) -> bool {
    ring.clear();
    if incident.len() < 3 {
        return false;
    }
    // For a counter-clockwise triangle (v, a, b), the next one around v is (v, b, c).
    let rotated = |t: usize| {
        let tri = tris[t];
        let k = tri.iter().position(|&x| x == v).unwrap_or(0);
        (tri[(k + 1) % 3], tri[(k + 2) % 3])
    };
    let first = incident[0];
    let mut cur = first;
    loop {
        ring.push(cur);
        let (_, b) = rotated(cur);
        match incident.iter().copied().find(|&t| rotated(t).0 == b) {
            Some(next) if next == first => break,
            Some(next) if ring.len() < incident.len() => cur = next,
            _ => return false,
        }
    }
    ring.len() == incident.len()
}

/// The intersection of the tangent planes at the corners of `tri`, solved relative to the
/// triangle's centroid g: rows n_i, right-hand side n_i · (p_i − g).
fn dual_vertex(tri: &[usize; 3], points: &[Vec3], normals: &[Vec3]) -> Result<Vec3> {
    let g = (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0;
    let m = Matrix3::from_rows(&[
        normals[tri[0]].transpose(),
        normals[tri[1]].transpose(),
        normals[tri[2]].transpose(),
    ]);
    let rhs = Vec3::new(
        normals[tri[0]].dot(&(points[tri[0]] - g)),
        normals[tri[1]].dot(&(points[tri[1]] - g)),
        normals[tri[2]].dot(&(points[tri[2]] - g)),
    );
    m.lu()
        .solve(&rhs)
        .map(|y| g + y)
        .filter(|x| x.iter().all(|c| c.is_finite()))
        .ok_or_else(|| {
            Error::Numerical(format!(
                "the tangent planes at samples {}, {}, {} do not meet in a point",
                tri[0], tri[1], tri[2]
            ))
        })
}

/// Every turn of the face must be strictly to the left about the tangent-plane normal:
/// the face is convex and wound counter-clockwise seen from the normal's side.
fn check_convex(sample: usize, face: &[usize], positions: &[Vec3], normal: Vec3) -> Result<()> {
    let d = face.len();
    for k in 0..d {
        let (a, b, c) = (
            positions[face[k]],
            positions[face[(k + 1) % d]],
            positions[face[(k + 2) % d]],
        );
        let turn = (b - a).cross(&(c - b)).dot(&normal);
        if turn <= 0.0 {
            return Err(Error::Numerical(format!(
                "the dual face of sample {sample} is not convex at its corner {}",
                (k + 1) % d
            )));
        }
    }
    Ok(())
}
