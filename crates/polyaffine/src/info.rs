//! `MeshInfo`: the summary `polyaffine info` prints. Its JSON key names are a contract:
//! `vertices, faces, edges, boundary_loops, components, euler_characteristic,
//! genus, face_degrees, non_manifold_edges, inconsistent_edges, unused_vertices, one_based,
//! planarity {max, mean, p95, over_1_percent}, appendix_b_bound, loops [{index,
//! vertex_count, length, centroid, bbox {min, max}, vertices}]`. The other keys are extras
//! and may grow.

use crate::mesh::{PolyMesh, Topology};
use crate::quality::{self, PlanaritySummary};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// What welding did before the analysis (set by the caller that welded).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WeldInfo {
    /// Absolute distance tolerance.
    pub tolerance: f64,
    /// Vertex count before welding.
    pub vertices_before: usize,
    /// Vertex count after welding.
    pub vertices_after: usize,
}

/// What `polyaffine info` reports about a mesh (`info --json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshInfo {
    /// Every vertex in the file, used or not.
    pub vertices: usize,
    /// Faces.
    pub faces: usize,
    /// Undirected edges.
    pub edges: usize,
    /// Boundary loops (see `loops`).
    pub boundary_loops: usize,
    /// Connected components: faces linked through shared *vertices*, i.e. the connected
    /// pieces of the mesh as a graph. Two surfaces pinched together at one vertex are one
    /// component here (this is the convention of the reference figures in
    /// shared/data/SOURCES.md: welded suzanne.obj is 1 component). See `edge_components`.
    pub components: usize,
    /// V − E + F, counting only vertices that faces use.
    pub euler_characteristic: i64,
    /// Sum over components of the genus from χ_c = 2 − 2 g_c − b_c.
    pub genus: i64,
    /// Face degree -> number of faces (JSON keys are the degrees as strings, ascending).
    pub face_degrees: BTreeMap<usize, usize>,
    /// Edges with more than two faces.
    pub non_manifold_edges: usize,
    /// Interior edges whose two faces are wound inconsistently.
    pub inconsistent_edges: usize,
    /// Vertices no face uses.
    pub unused_vertices: usize,
    /// The file used 1-based indices where 0-based ones are the convention (OFF).
    pub one_based: bool,
    /// The paper's planarity, in percent, over faces of degree >= 4 (all zero if none).
    pub planarity: PlanaritySummary,
    /// 3|F| + |V| − |H| with |H| = 2|E| − |B| (paper, Appendix B), per coordinate. The
    /// JSON key is `appendix_b_bound`, the name `explore` reports the same count under.
    #[serde(rename = "appendix_b_bound")]
    pub affine_dof_lower_bound: i64,

    // Extras beyond the contract.
    /// Faces that planarity is measured on (degree >= 4).
    pub planarity_faces: usize,
    /// Components with faces linked only through shared edges (`Topology::num_components`):
    /// the surface patches that orientation and genus are computed on.
    pub edge_components: usize,
    /// Edges with one face.
    pub boundary_edges: usize,
    /// Vertices whose faces form more than one fan.
    pub non_manifold_vertices: usize,
    /// Faces with a repeated vertex or zero area.
    pub degenerate_faces: usize,
    /// Whether every component can be oriented consistently (checked by orienting a copy).
    pub orientable: bool,
    /// Length of the bounding-box diagonal.
    pub bbox_diagonal: f64,
    /// What welding did, when the caller welded first (`info --weld`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weld: Option<WeldInfo>,
    /// How many faces are above the planarizer's default tolerance (1e-8 %) and whether
    /// `polyaffine planarize` can bring the mesh to it.
    pub planarize: crate::planarize::Diagnosis,
    /// Every boundary loop, in the numbering that a setup's `"boundary_loop": k` uses
    /// (`Topology::boundary_loops`).
    #[serde(default)]
    pub loops: Vec<BoundaryLoopInfo>,
}

/// One boundary loop, as `info` lists it so that a user can pick `"boundary_loop": k`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoundaryLoopInfo {
    /// The loop's number `k` (its position in `Topology::boundary_loops`).
    pub index: usize,
    /// Vertices on the loop.
    pub vertex_count: usize,
    /// Sum of the loop's edge lengths, the closing edge (last vertex to first) included.
    pub length: f64,
    /// Mean of the loop's vertex positions.
    pub centroid: [f64; 3],
    /// Axis-aligned bounding box of the loop's vertices.
    pub bbox: LoopBox,
    /// The vertex indices in walking order (0-based, the order `"boundary_loop"` uses).
    pub vertices: Vec<usize>,
}

/// An axis-aligned box, `{"min": [x,y,z], "max": [x,y,z]}` as in setups.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoopBox {
    /// Smallest coordinates.
    pub min: [f64; 3],
    /// Largest coordinates.
    pub max: [f64; 3],
}

impl BoundaryLoopInfo {
    /// The summary of loop `index` whose vertices are `vertices` (in walking order).
    pub fn of_loop(mesh: &PolyMesh, index: usize, vertices: &[usize]) -> Self {
        let points: Vec<_> = vertices.iter().map(|&v| mesh.positions[v]).collect();
        let n = points.len();
        let length = (0..n)
            .map(|i| (points[(i + 1) % n] - points[i]).norm())
            .sum();
        let centroid = points.iter().sum::<crate::mesh::Vec3>() / n.max(1) as f64;
        let (lo, hi) = quality::bounding_box(&points);
        BoundaryLoopInfo {
            index,
            vertex_count: n,
            length,
            centroid: centroid.into(),
            bbox: LoopBox {
                min: lo.into(),
                max: hi.into(),
            },
            vertices: vertices.to_vec(),
        }
    }
}

impl MeshInfo {
    /// Analyses `mesh`; `one_based` is what the reader found
    /// ([`crate::io::LoadedMesh::one_based`]).
    pub fn compute(mesh: &PolyMesh, one_based: bool) -> MeshInfo {
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        let mut face_degrees = BTreeMap::new();
        for face in mesh.faces().iter() {
            *face_degrees.entry(face.len()).or_insert(0) += 1;
        }
        let planarity_faces = mesh.faces().iter().filter(|f| f.len() >= 4).count();
        // Orientability only needs a second pass when the winding is inconsistent now.
        let orientable = topo.inconsistent_edges.is_empty() || {
            let mut copy = mesh.clone();
            copy.orient_consistently().remaining_inconsistent_edges == 0
        };
        MeshInfo {
            vertices: mesh.num_vertices(),
            faces: mesh.num_faces(),
            edges: topo.num_edges(),
            boundary_loops: topo.boundary_loops.len(),
            components: vertex_components(mesh),
            euler_characteristic: topo.euler_characteristic(),
            genus: topo.genus(mesh.faces()),
            face_degrees,
            non_manifold_edges: topo.non_manifold_edges.len(),
            inconsistent_edges: topo.inconsistent_edges.len(),
            unused_vertices: mesh.num_vertices() - topo.num_used_vertices(),
            one_based,
            planarity: PlanaritySummary::of_mesh(mesh),
            affine_dof_lower_bound: topo.affine_dof_lower_bound(),
            planarity_faces,
            edge_components: topo.num_components,
            boundary_edges: topo.num_boundary_edges(),
            non_manifold_vertices: topo.non_manifold_vertices.len(),
            degenerate_faces: mesh.degenerate_faces().len(),
            orientable,
            bbox_diagonal: quality::bounding_box_diagonal(&mesh.positions),
            weld: None,
            planarize: crate::planarize::diagnose(mesh),
            loops: topo
                .boundary_loops
                .iter()
                .enumerate()
                .map(|(k, l)| BoundaryLoopInfo::of_loop(mesh, k, l))
                .collect(),
        }
    }
}

/// Number of groups of faces connected through shared vertices (union-find over faces,
/// joining each face to the first face seen at each of its vertices).
fn vertex_components(mesh: &PolyMesh) -> usize {
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let nf = mesh.num_faces();
    let mut parent: Vec<usize> = (0..nf).collect();
    let mut first_face = vec![usize::MAX; mesh.num_vertices()];
    for (f, face) in mesh.faces().iter().enumerate() {
        for &v in face {
            if first_face[v] == usize::MAX {
                first_face[v] = f;
            } else {
                let (a, b) = (find(&mut parent, f), find(&mut parent, first_face[v]));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    (0..nf).filter(|&f| find(&mut parent, f) == f).count()
}
