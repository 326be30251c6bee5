//! A flat mesh mixing quads, hexagons and octagons: a patch of the truncated square
//! tiling (regular octagons and squares, vertex configuration 4.8.8), clipped to a
//! rectangle through the centres of its boundary octagons, which become hexagons (half
//! octagons). The patch is then rigidly rotated out of the xy plane.
//!
//! Flat, hence planar by construction; it exists so that tools that must handle faces of
//! several degrees (the planarizer, writers, the affine-map assembly) can be tested on a
//! mesh whose exact answer is known.

use super::{check_count, check_finite, check_positive, checked_faces, too_many};
use crate::error::{Error, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3};
use nalgebra::Rotation3;
use std::collections::HashMap;

/// An `nx × ny` patch of the 4.8.8 tiling with octagon edge length `edge`.
///
/// Octagons are centred at (i·s, j·s), 0 <= i <= nx, 0 <= j <= ny, with
/// s = edge·(1 + √2); squares (rotated 45°) at ((i + ½)s, (j + ½)s). The rectangle
/// [0, nx·s] × [0, ny·s] cuts the octagons on its sides in half (hexagons); the four
/// corner quarter-octagons are left out, so the face degrees are exactly 4, 6 and 8.
///
/// Counts: (nx−1)(ny−1) octagons, 2(nx−1) + 2(ny−1) hexagons, nx·ny squares, so
/// F = 2·nx·ny + nx + ny − 3 and V = 4·nx·ny + 2(nx + ny). Topology: disk, χ = 1,
/// one boundary loop. Before the rotation every face is counter-clockwise in the xy plane
/// (normal +z); the rotation (`rotation` = roll, pitch, yaw in radians, as in
/// [`nalgebra::Rotation3::from_euler_angles`]) turns all normals alike.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonMixParams {
    /// Octagon columns (>= 2).
    pub nx: usize,
    /// Octagon rows (>= 2).
    pub ny: usize,
    /// Edge length of the octagons and squares (> 0).
    pub edge: f64,
    /// Roll, pitch, yaw (radians) of the rigid rotation applied to the flat patch, which
    /// is centred on the origin first.
    pub rotation: [f64; 3],
}

impl Default for PolygonMixParams {
    fn default() -> Self {
        PolygonMixParams {
            nx: 6,
            ny: 5,
            edge: 0.2,
            // A generic tilt, so that no coordinate plane contains the mesh.
            rotation: [0.4, -0.3, 0.2],
        }
    }
}

/// A vertex of the tiling in exact symbolic form: x = hx·(s/2) + ox·(t/2) and
/// y = hy·(s/2) + oy·(t/2), with t the edge length and s = t(1 + √2). Every vertex gets
/// its coordinates from one evaluation of this key, so faces that share a vertex share it
/// bit for bit.
type Key = (i64, i8, i64, i8);

impl PolygonMixParams {
    /// Faces the parameters give.
    pub fn num_faces(&self) -> usize {
        let (nx, ny) = (self.nx, self.ny);
        nx.saturating_mul(ny)
            .saturating_mul(2)
            .saturating_add(nx)
            .saturating_add(ny)
            .saturating_sub(3)
    }
    /// Vertices the parameters give.
    pub fn num_vertices(&self) -> usize {
        let (nx, ny) = (self.nx, self.ny);
        nx.saturating_mul(ny)
            .saturating_mul(4)
            .saturating_add(nx.saturating_add(ny).saturating_mul(2))
    }
    /// Same shape, nx = ny the smallest size with at least `target` faces.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let target = target.clamp(1, super::MAX_FACES);
        let mut n = 2;
        // F = 2n² + 2n − 3 grows quadratically: start near the root and step up.
        let approx = ((target as f64) / 2.0).sqrt() as usize;
        if approx > 3 {
            n = approx - 2;
        }
        while 2 * n * n + 2 * n - 3 < target {
            n += 1;
        }
        PolygonMixParams {
            nx: n,
            ny: n,
            ..self.clone()
        }
    }

    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("nx", self.nx, 2)?;
        check_count("ny", self.ny, 2)?;
        checked_faces(&[self.nx, self.ny, 2])?;
        check_positive("edge", self.edge)?;
        for (name, a) in ["roll", "pitch", "yaw"].iter().zip(self.rotation) {
            check_finite(name, a)?;
        }
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        let t = self.edge;
        let s = t * (1.0 + 2f64.sqrt());
        let (cx, cy) = (0.5 * nx as f64 * s, 0.5 * ny as f64 * s);
        let rot =
            Rotation3::from_euler_angles(self.rotation[0], self.rotation[1], self.rotation[2]);

        let mut index: HashMap<Key, usize> = HashMap::with_capacity(self.num_vertices());
        let mut positions: Vec<Vec3> = Vec::with_capacity(self.num_vertices());
        let mut faces = FaceList::with_capacity(self.num_faces(), 6 * self.num_faces());
        let mut face: Vec<usize> = Vec::with_capacity(8);
        let mut emit = |keys: &[Key], faces: &mut FaceList| {
            face.clear();
            for &k in keys {
                let v = *index.entry(k).or_insert_with(|| {
                    let (hx, ox, hy, oy) = k;
                    let x = hx as f64 * (0.5 * s) + ox as f64 * (0.5 * t) - cx;
                    let y = hy as f64 * (0.5 * s) + oy as f64 * (0.5 * t) - cy;
                    positions.push(rot * Vec3::new(x, y, 0.0));
                    positions.len() - 1
                });
                face.push(v);
            }
            faces.push(&face);
        };

        for j in 0..=ny {
            for i in 0..=nx {
                let on_x = i == 0 || i == nx;
                let on_y = j == 0 || j == ny;
                if on_x && on_y {
                    continue; // corner quarter-octagons are left out
                }
                let (ci, cj) = (2 * i, 2 * j);
                // Counter-clockwise from the lower end of the right vertical edge.
                let oct: [Key; 8] = [
                    (ci + 1, 0, cj, -1),
                    (ci + 1, 0, cj, 1),
                    (ci, 1, cj + 1, 0),
                    (ci, -1, cj + 1, 0),
                    (ci - 1, 0, cj, 1),
                    (ci - 1, 0, cj, -1),
                    (ci, -1, cj - 1, 0),
                    (ci, 1, cj - 1, 0),
                ];
                let clipped = if i == 0 {
                    clip(&oct, Axis::X, ci, 1)
                } else if i == nx {
                    clip(&oct, Axis::X, ci, -1)
                } else if j == 0 {
                    clip(&oct, Axis::Y, cj, 1)
                } else if j == ny {
                    clip(&oct, Axis::Y, cj, -1)
                } else {
                    oct.to_vec()
                };
                emit(&clipped, &mut faces);
            }
        }
        for j in 0..ny {
            for i in 0..nx {
                let (ci, cj) = (2 * i + 1, 2 * j + 1);
                // Bottom, right, top, left corner of the 45°-rotated square.
                let sq: [Key; 4] = [
                    (ci, 0, cj - 1, 1),
                    (ci + 1, -1, cj, 0),
                    (ci, 0, cj + 1, -1),
                    (ci - 1, 1, cj, 0),
                ];
                emit(&sq, &mut faces);
            }
        }
        if faces.len() != self.num_faces() || positions.len() != self.num_vertices() {
            return Err(Error::Numerical(format!(
                "polygon-mix construction produced {} vertices and {} faces, expected {} and {}",
                positions.len(),
                faces.len(),
                self.num_vertices(),
                self.num_faces()
            )));
        }
        if positions.len() > 4 * super::MAX_FACES {
            return Err(too_many());
        }
        PolyMesh::new(positions, faces)
    }
}

#[derive(Clone, Copy)]
enum Axis {
    X,
    Y,
}

/// Sign of a key's coordinate relative to the line at half-index `h0` along `axis`:
/// x − h0·s/2 = (hx − h0)·s/2 + ox·t/2, and |t/2| < s/2, so the half-index difference
/// decides unless it is 0.
fn side(k: Key, axis: Axis, h0: i64) -> i64 {
    let (h, o) = match axis {
        Axis::X => (k.0, k.1),
        Axis::Y => (k.2, k.3),
    };
    if h != h0 { (h - h0).signum() } else { o as i64 }
}

/// Keeps the part of the octagon on side `keep` (±1) of the line through its centre
/// (Sutherland–Hodgman). Octagon vertices are never on the line; the two edges crossing
/// it are perpendicular to it and symmetric about it, so the crossing points are the
/// edges' midpoints: the same key with a zero offset along `axis`.
fn clip(poly: &[Key], axis: Axis, h0: i64, keep: i64) -> Vec<Key> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let (p, q) = (poly[k], poly[(k + 1) % n]);
        let (sp, sq) = (side(p, axis, h0), side(q, axis, h0));
        if sp == keep {
            out.push(p);
        }
        if sp != sq {
            out.push(match axis {
                Axis::X => (p.0, 0, p.2, p.3),
                Axis::Y => (p.0, p.1, p.2, 0),
            });
        }
    }
    out
}
