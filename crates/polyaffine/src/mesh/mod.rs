//! Polygon meshes: geometry (`PolyMesh`: positions + faces) and derived connectivity
//! (`Topology`: edges, halfedges, boundary loops, components).
//!
//! Topology is computed from the face list alone and never looks at positions, so one
//! `Topology` serves every pose of a mesh (deformations, interpolation frames, ...).

mod repair;
mod topology;

pub use repair::{OrientReport, WeldReport};
pub use topology::{Edge, Topology};

use crate::error::{Element, Error, Result};
use nalgebra::Vector3;

/// A 3-D point or vector (f64).
pub type Vec3 = Vector3<f64>;

/// Faces of any degree >= 3 in compressed-row (CSR) storage: the vertices of face `f` are
/// `indices[offsets[f]..offsets[f+1]]`, in cyclic order. A "corner" (or halfedge) is a
/// position `h` in `indices`; halfedge `h` of face `f` runs from corner `h` to the next
/// corner of the same face.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FaceList {
    offsets: Vec<usize>,
    indices: Vec<usize>,
}

impl FaceList {
    /// No faces.
    pub fn new() -> Self {
        FaceList {
            offsets: vec![0],
            indices: Vec::new(),
        }
    }
    /// No faces, with room for `faces` faces of `corners` corners in total.
    pub fn with_capacity(faces: usize, corners: usize) -> Self {
        let mut offsets = Vec::with_capacity(faces + 1);
        offsets.push(0);
        FaceList {
            offsets,
            indices: Vec::with_capacity(corners),
        }
    }
    /// Appends one face. Validation happens in [`PolyMesh::new`].
    pub fn push(&mut self, face: &[usize]) {
        self.indices.extend_from_slice(face);
        self.offsets.push(self.indices.len());
    }
    /// Number of faces.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }
    /// True when there are no faces.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Total number of corners (= halfedges).
    pub fn num_corners(&self) -> usize {
        self.indices.len()
    }
    /// The vertex indices of face `f`, in order.
    pub fn face(&self, f: usize) -> &[usize] {
        &self.indices[self.offsets[f]..self.offsets[f + 1]]
    }
    /// The vertex indices of face `f`, writable (e.g. to reorient it).
    pub fn face_mut(&mut self, f: usize) -> &mut [usize] {
        &mut self.indices[self.offsets[f]..self.offsets[f + 1]]
    }
    /// The number of vertices of face `f`.
    pub fn degree(&self, f: usize) -> usize {
        self.offsets[f + 1] - self.offsets[f]
    }
    /// Index of the first corner of face `f`.
    pub fn first_corner(&self, f: usize) -> usize {
        self.offsets[f]
    }
    /// The corner after `h` within its face `f` (cyclic).
    pub fn next_corner(&self, f: usize, h: usize) -> usize {
        if h + 1 == self.offsets[f + 1] {
            self.offsets[f]
        } else {
            h + 1
        }
    }
    /// Every face's vertex indices, in face order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[usize]> + '_ {
        self.offsets.windows(2).map(|w| &self.indices[w[0]..w[1]])
    }
    /// CSR offsets: face f is `indices()[offsets()[f]..offsets()[f + 1]]`.
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }
    /// All faces' vertex indices, concatenated.
    pub fn indices(&self) -> &[usize] {
        &self.indices
    }
    /// All faces' vertex indices, writable (the face sizes stay).
    pub fn indices_mut(&mut self) -> &mut [usize] {
        &mut self.indices
    }
}

impl<'a> FromIterator<&'a [usize]> for FaceList {
    fn from_iter<T: IntoIterator<Item = &'a [usize]>>(iter: T) -> Self {
        let mut list = FaceList::new();
        for f in iter {
            list.push(f);
        }
        list
    }
}

/// The largest coordinate magnitude a mesh may have. Geometry squares lengths (areas,
/// normals, the paper's planarity) and the solvers square those again, so coordinates much
/// beyond 1e100 would overflow to infinity; readers and setups refuse them with a message
/// instead of computing with them.
pub const MAX_COORDINATE: f64 = 1e100;

/// Why a coordinate cannot be used, if it cannot: non-finite or beyond [`MAX_COORDINATE`].
pub fn coordinate_problem(c: f64) -> Option<String> {
    if !c.is_finite() {
        Some(format!("a non-finite coordinate ({c})"))
    } else if c.abs() > MAX_COORDINATE {
        Some(format!(
            "a coordinate of magnitude {c:e}, beyond the supported {MAX_COORDINATE:e} (it would overflow)"
        ))
    } else {
        None
    }
}

/// A polygon mesh: f64 vertex positions and faces of any degree >= 3.
///
/// Invariants (checked by [`PolyMesh::new`]): all coordinates are finite and at most
/// [`MAX_COORDINATE`] in magnitude, every face has at
/// least 3 vertices, and every index is in range. Geometric degeneracies (zero area,
/// repeated vertices) are *not* rejected here, because real files contain them; see
/// [`PolyMesh::degenerate_faces`].
#[derive(Debug, Clone, PartialEq)]
pub struct PolyMesh {
    /// Vertex positions; a face refers to them by index.
    pub positions: Vec<Vec3>,
    faces: FaceList,
}

impl PolyMesh {
    /// A mesh from positions and faces; checks the invariants above.
    pub fn new(positions: Vec<Vec3>, faces: FaceList) -> Result<Self> {
        for (v, p) in positions.iter().enumerate() {
            if let Some(problem) = p.iter().find_map(|&c| coordinate_problem(c)) {
                return Err(Error::invalid_mesh(
                    Element::Vertex(v),
                    format!("vertex {v} has {problem}: ({}, {}, {})", p.x, p.y, p.z),
                ));
            }
        }
        let n = positions.len();
        for (f, face) in faces.iter().enumerate() {
            if face.len() < 3 {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!(
                        "face {f} has {} vertices; a face needs at least 3",
                        face.len()
                    ),
                ));
            }
            if let Some(&v) = face.iter().find(|&&v| v >= n) {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!("face {f} refers to vertex {v}, but the mesh has {n} vertices"),
                ));
            }
        }
        Ok(PolyMesh { positions, faces })
    }

    /// Convenience constructor from nested face lists (tests, generators).
    pub fn from_faces(positions: Vec<Vec3>, faces: &[Vec<usize>]) -> Result<Self> {
        PolyMesh::new(positions, faces.iter().map(|f| f.as_slice()).collect())
    }

    /// The faces.
    pub fn faces(&self) -> &FaceList {
        &self.faces
    }
    /// Number of vertices (used or not).
    pub fn num_vertices(&self) -> usize {
        self.positions.len()
    }
    /// Number of faces.
    pub fn num_faces(&self) -> usize {
        self.faces.len()
    }
    /// The vertex indices of face `f`, in order.
    pub fn face(&self, f: usize) -> &[usize] {
        self.faces.face(f)
    }
    /// Positions of the vertices of face `f`, in order.
    pub fn face_points(&self, f: usize) -> impl ExactSizeIterator<Item = Vec3> + '_ {
        self.faces.face(f).iter().map(|&v| self.positions[v])
    }

    /// Same connectivity, new positions (e.g. a deformation result).
    pub fn with_positions(&self, positions: Vec<Vec3>) -> Result<Self> {
        if positions.len() != self.positions.len() {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                format!(
                    "expected {} positions, got {}",
                    self.positions.len(),
                    positions.len()
                ),
            ));
        }
        PolyMesh::new(positions, self.faces.clone())
    }

    /// True if `other` has the same vertex count and the same faces.
    pub fn same_connectivity(&self, other: &PolyMesh) -> bool {
        self.num_vertices() == other.num_vertices() && self.faces == other.faces
    }

    /// Flags, per vertex, whether some face uses it.
    pub fn used_vertices(&self) -> Vec<bool> {
        let mut used = vec![false; self.num_vertices()];
        for &v in self.faces.indices() {
            used[v] = true;
        }
        used
    }

    /// Indices of the vertices no face uses, ascending.
    pub fn unused_vertices(&self) -> Vec<usize> {
        self.used_vertices()
            .iter()
            .enumerate()
            .filter(|(_, u)| !**u)
            .map(|(v, _)| v)
            .collect()
    }

    /// Faces that repeat a vertex or have (relative) zero area: these have no well-defined
    /// plane, so the affine methods reject them inside a region of interest.
    pub fn degenerate_faces(&self) -> Vec<usize> {
        let diag = crate::quality::bounding_box_diagonal(&self.positions);
        let tiny = (1e-14 * diag).powi(2);
        (0..self.num_faces())
            .filter(|&f| {
                let face = self.face(f);
                let repeated = face
                    .iter()
                    .enumerate()
                    .any(|(i, v)| face[i + 1..].contains(v));
                repeated || crate::quality::face_vector_area(self, f).norm() <= tiny
            })
            .collect()
    }

    /// Translates and uniformly scales the positions so the bounding-box diagonal is 1 and
    /// its centre is the origin. Returns (centre, scale) such that original = p * scale + centre.
    pub fn normalize(&mut self) -> (Vec3, f64) {
        let (lo, hi) = crate::quality::bounding_box(&self.positions);
        let centre = (lo + hi) * 0.5;
        let diag = (hi - lo).norm();
        let scale = if diag > 0.0 { diag } else { 1.0 };
        for p in &mut self.positions {
            *p = (*p - centre) / scale;
        }
        (centre, scale)
    }
}
