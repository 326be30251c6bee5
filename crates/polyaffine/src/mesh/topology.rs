//! Connectivity derived from a face list: edges, halfedges, boundary loops, components.
//! Nothing here reads positions.

use super::FaceList;

/// Marker for "no halfedge" (a boundary edge has only one).
pub const NONE: usize = usize::MAX;

/// An undirected edge. `halfedges[0]` is the first corner found that runs along it; the
/// edge's vertices are given in that halfedge's direction. `halfedges[1]` is `NONE` on the
/// boundary. Non-manifold edges (more than two faces) keep their first two halfedges here
/// and are listed in [`Topology::non_manifold_edges`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// The two end vertices, in the direction of `halfedges[0]`.
    pub vertices: [usize; 2],
    /// The (up to) two halfedges (corners) along the edge; `halfedges[1]` is `NONE` on the
    /// boundary.
    pub halfedges: [usize; 2],
}

impl Edge {
    /// True when only one face has this edge.
    pub fn is_boundary(&self) -> bool {
        self.halfedges[1] == NONE
    }
}

/// Connectivity of a face list: edges, halfedges (one per face corner), boundary loops,
/// components and manifold/orientation problems.
#[derive(Debug, Clone)]
pub struct Topology {
    num_vertices: usize,
    /// Face of each corner/halfedge.
    pub corner_face: Vec<usize>,
    /// Edge of each halfedge (corner h runs from its vertex to the next corner's vertex).
    pub corner_edge: Vec<usize>,
    /// Undirected edges, in the order they are first met.
    pub edges: Vec<Edge>,
    /// Ordered vertex loops along the boundary, in the order they are first met when
    /// scanning halfedges in face order. Each loop follows the direction of its halfedges.
    pub boundary_loops: Vec<Vec<usize>>,
    /// Connected component of each face (components are linked through shared edges).
    pub face_component: Vec<usize>,
    /// Number of edge-connected components.
    pub num_components: usize,
    /// Edges with more than two incident faces.
    pub non_manifold_edges: Vec<usize>,
    /// Vertices whose incident faces form more than one fan.
    pub non_manifold_vertices: Vec<usize>,
    /// Interior edges whose two halfedges run the same way (faces wound inconsistently).
    pub inconsistent_edges: Vec<usize>,
    /// Vertex -> corners CSR: corners `vertex_corners[vertex_offsets[v]..vertex_offsets[v+1]]`.
    vertex_offsets: Vec<usize>,
    vertex_corners: Vec<usize>,
    num_used_vertices: usize,
}

impl Topology {
    /// Builds the connectivity of `faces` over `num_vertices` vertices.
    pub fn new(faces: &FaceList, num_vertices: usize) -> Topology {
        let nc = faces.num_corners();
        let idx = faces.indices();
        let mut corner_face = vec![0; nc];
        for f in 0..faces.len() {
            let s = faces.first_corner(f);
            corner_face[s..s + faces.degree(f)].fill(f);
        }
        let next = |h: usize| faces.next_corner(corner_face[h], h);

        // Edges by sorting halfedges on their unordered vertex pair: faster and more
        // predictable than hashing for 10^5..10^6 corners.
        let mut keyed: Vec<(usize, usize, usize)> = (0..nc)
            .map(|h| {
                let (a, b) = (idx[h], idx[next(h)]);
                (a.min(b), a.max(b), h)
            })
            .collect();
        keyed.sort_unstable();
        let mut corner_edge = vec![0; nc];
        let mut edges = Vec::with_capacity(nc / 2 + 1);
        let mut non_manifold_edges = Vec::new();
        let mut inconsistent_edges = Vec::new();
        let mut i = 0;
        while i < keyed.len() {
            let mut j = i;
            while j < keyed.len() && keyed[j].0 == keyed[i].0 && keyed[j].1 == keyed[i].1 {
                j += 1;
            }
            let e = edges.len();
            let h0 = keyed[i].2;
            let h1 = if j - i >= 2 { keyed[i + 1].2 } else { NONE };
            for k in &keyed[i..j] {
                corner_edge[k.2] = e;
            }
            if j - i > 2 {
                non_manifold_edges.push(e);
            } else if h1 != NONE && idx[h0] == idx[h1] {
                inconsistent_edges.push(e);
            }
            edges.push(Edge {
                vertices: [idx[h0], idx[next(h0)]],
                halfedges: [h0, h1],
            });
            i = j;
        }

        // Vertex -> corners by counting sort.
        let mut vertex_offsets = vec![0usize; num_vertices + 1];
        for &v in idx {
            vertex_offsets[v + 1] += 1;
        }
        for v in 0..num_vertices {
            vertex_offsets[v + 1] += vertex_offsets[v];
        }
        let mut fill = vertex_offsets.clone();
        let mut vertex_corners = vec![0; nc];
        for (h, &v) in idx.iter().enumerate() {
            vertex_corners[fill[v]] = h;
            fill[v] += 1;
        }
        let num_used_vertices = (0..num_vertices)
            .filter(|&v| vertex_offsets[v + 1] > vertex_offsets[v])
            .count();

        let mut topo = Topology {
            num_vertices,
            corner_face,
            corner_edge,
            edges,
            boundary_loops: Vec::new(),
            face_component: Vec::new(),
            num_components: 0,
            non_manifold_edges,
            non_manifold_vertices: Vec::new(),
            inconsistent_edges,
            vertex_offsets,
            vertex_corners,
            num_used_vertices,
        };
        topo.boundary_loops = topo.find_boundary_loops(faces);
        let (comp, n) = topo.find_components(faces.len());
        topo.face_component = comp;
        topo.num_components = n;
        topo.non_manifold_vertices = topo.find_non_manifold_vertices(faces);
        topo
    }

    /// Number of vertices (used or not).
    pub fn num_vertices(&self) -> usize {
        self.num_vertices
    }
    /// Vertices referenced by at least one face.
    pub fn num_used_vertices(&self) -> usize {
        self.num_used_vertices
    }
    /// Number of undirected edges.
    pub fn num_edges(&self) -> usize {
        self.edges.len()
    }
    /// Number of faces.
    pub fn num_faces(&self) -> usize {
        self.face_component.len()
    }
    /// Number of halfedges (face corners).
    pub fn num_halfedges(&self) -> usize {
        self.corner_face.len()
    }
    /// Number of edges with one face.
    pub fn num_boundary_edges(&self) -> usize {
        self.edges.iter().filter(|e| e.is_boundary()).count()
    }
    /// Per vertex: true iff it lies on a boundary edge (the vertices an umbrella
    /// Laplacian over interior vertices leaves out).
    pub fn boundary_vertex_mask(&self) -> Vec<bool> {
        let mut on_boundary = vec![false; self.num_vertices()];
        for e in self.edges.iter().filter(|e| e.is_boundary()) {
            on_boundary[e.vertices[0]] = true;
            on_boundary[e.vertices[1]] = true;
        }
        on_boundary
    }
    /// Corners (halfedges starting) at vertex `v`.
    pub fn vertex_corners(&self, v: usize) -> &[usize] {
        &self.vertex_corners[self.vertex_offsets[v]..self.vertex_offsets[v + 1]]
    }
    /// The face across edge `e` from halfedge `h`, if any.
    pub fn opposite_face(&self, h: usize) -> Option<usize> {
        let e = &self.edges[self.corner_edge[h]];
        let other = if e.halfedges[0] == h {
            e.halfedges[1]
        } else {
            e.halfedges[0]
        };
        (other != NONE).then(|| self.corner_face[other])
    }

    /// χ = V − E + F, counting only vertices used by faces.
    pub fn euler_characteristic(&self) -> i64 {
        self.num_used_vertices as i64 - self.edges.len() as i64 + self.num_faces() as i64
    }

    /// Sum over components of the genus g_c from χ_c = 2 − 2 g_c − b_c (orientable surfaces).
    pub fn genus(&self, faces: &FaceList) -> i64 {
        let nc = self.num_components;
        let mut chi = vec![0i64; nc];
        let mut loops = vec![0i64; nc];
        for c in &self.face_component {
            chi[*c] += 1;
        }
        for e in &self.edges {
            chi[self.face_component[self.corner_face[e.halfedges[0]]]] -= 1;
        }
        let mut seen = vec![false; self.num_vertices];
        for (h, &v) in faces.indices().iter().enumerate() {
            if !seen[v] {
                seen[v] = true;
                chi[self.face_component[self.corner_face[h]]] += 1;
            }
        }
        for l in &self.boundary_loops {
            let h = self.vertex_corners(l[0])[0];
            loops[self.face_component[self.corner_face[h]]] += 1;
        }
        (0..nc).map(|c| ((2 - chi[c] - loops[c]) / 2).max(0)).sum()
    }

    /// The paper's Appendix-B count of the per-coordinate affine shape-space dimension,
    /// 3|F| + |V| − |H| with |H| = 2|E| − |B| (eq. 9): a lower bound, since constraints
    /// can be dependent. Only vertices used by faces count.
    pub fn affine_dof_lower_bound(&self) -> i64 {
        let h = 2 * self.edges.len() as i64 - self.num_boundary_edges() as i64;
        3 * self.num_faces() as i64 + self.num_used_vertices as i64 - h
    }

    fn find_boundary_loops(&self, faces: &FaceList) -> Vec<Vec<usize>> {
        // Walk boundary edges as an undirected graph so that inconsistent winding or
        // non-manifold vertices cannot break the walk; each loop starts along the direction
        // of its first halfedge.
        let idx = faces.indices();
        let mut adj: Vec<Vec<usize>> = Vec::new();
        let mut slot = vec![NONE; self.num_vertices];
        let mut boundary_edges = Vec::new();
        for (e, edge) in self.edges.iter().enumerate() {
            if edge.is_boundary() {
                boundary_edges.push(e);
                for &v in &edge.vertices {
                    if slot[v] == NONE {
                        slot[v] = adj.len();
                        adj.push(Vec::new());
                    }
                    adj[slot[v]].push(e);
                }
            }
        }
        if boundary_edges.is_empty() {
            return Vec::new();
        }
        // One loop per connected component of the boundary-edge graph: a closed walk
        // through all of its edges (Hierholzer). On a manifold boundary that is the simple
        // ordered loop; where boundaries pinch at a vertex (degree 4, 6, ...) the loop passes
        // the vertex more than once instead of breaking into arbitrary pieces.
        let mut used = vec![false; self.edges.len()];
        let mut loops = Vec::new();
        let mut next_slot = vec![0usize; adj.len()];
        let other = |e: usize, v: usize| {
            let [a, b] = self.edges[e].vertices;
            if a == v { b } else { a }
        };
        // Scan halfedges in face order so loop numbering is stable and intuitive.
        for h in 0..idx.len() {
            let e0 = self.corner_edge[h];
            if !self.edges[e0].is_boundary() || used[e0] {
                continue;
            }
            used[e0] = true;
            let start = self.edges[e0].vertices[0];
            // Start along e0, in its halfedge's direction.
            let mut stack = vec![start, self.edges[e0].vertices[1]];
            let mut circuit = Vec::new();
            while let Some(&v) = stack.last() {
                let list = &adj[slot[v]];
                let k = &mut next_slot[slot[v]];
                while *k < list.len() && used[list[*k]] {
                    *k += 1;
                }
                if *k < list.len() {
                    let e = list[*k];
                    used[e] = true;
                    stack.push(other(e, v));
                } else {
                    circuit.push(v);
                    stack.pop();
                }
            }
            circuit.reverse();
            // A closed walk ends where it began; an open chain (odd-degree vertices, only
            // at non-manifold configurations) is kept whole.
            if circuit.len() > 1 && circuit.first() == circuit.last() {
                circuit.pop();
            }
            loops.push(circuit);
        }
        loops
    }

    fn find_components(&self, num_faces: usize) -> (Vec<usize>, usize) {
        let mut parent: Vec<usize> = (0..num_faces).collect();
        fn find(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        for (h, &e) in self.corner_edge.iter().enumerate() {
            let h0 = self.edges[e].halfedges[0];
            let (a, b) = (
                find(&mut parent, self.corner_face[h]),
                find(&mut parent, self.corner_face[h0]),
            );
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
        let mut label = vec![NONE; num_faces];
        let mut comp = vec![0; num_faces];
        let mut n = 0;
        for f in 0..num_faces {
            let r = find(&mut parent, f);
            if label[r] == NONE {
                label[r] = n;
                n += 1;
            }
            comp[f] = label[r];
        }
        (comp, n)
    }

    fn find_non_manifold_vertices(&self, faces: &FaceList) -> Vec<usize> {
        // Count the fans around each vertex: its corners, joined when two of them share an
        // edge incident to the vertex (the outgoing edge of one is an edge of the other).
        let mut out = Vec::new();
        let mut local: Vec<usize> = Vec::new();
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for v in 0..self.num_vertices {
            let corners = self.vertex_corners(v);
            if corners.len() <= 1 {
                continue;
            }
            local.clear();
            local.extend(0..corners.len());
            fn find(p: &mut [usize], mut x: usize) -> usize {
                while p[x] != x {
                    p[x] = p[p[x]];
                    x = p[x];
                }
                x
            }
            // Each corner c at v touches two edges: outgoing (corner_edge[c]) and incoming
            // (corner_edge of the previous corner in its face).
            let edges_of = |c: usize| {
                let f = self.corner_face[c];
                let s = faces.first_corner(f);
                let prev = if c == s {
                    s + faces.degree(f) - 1
                } else {
                    c - 1
                };
                [self.corner_edge[c], self.corner_edge[prev]]
            };
            // Join corners that share an edge: sort (edge, corner) pairs so that corners of
            // one edge are adjacent. O(k log k) in the k corners at v, not O(k²): a vertex
            // may carry 10^5 corners (a fan, or a face repeating one vertex).
            pairs.clear();
            for (i, &c) in corners.iter().enumerate() {
                for e in edges_of(c) {
                    pairs.push((e, i));
                }
            }
            pairs.sort_unstable();
            for w in pairs.windows(2) {
                if w[0].0 == w[1].0 {
                    let (a, b) = (find(&mut local, w[0].1), find(&mut local, w[1].1));
                    if a != b {
                        local[a.max(b)] = a.min(b);
                    }
                }
            }
            let fans = (0..corners.len())
                .filter(|&i| find(&mut local, i) == i)
                .count();
            if fans > 1 {
                out.push(v);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn loops(faces: &[Vec<usize>], nv: usize) -> Vec<Vec<usize>> {
        let list: FaceList = faces.iter().map(|f| f.as_slice()).collect();
        Topology::new(&list, nv).boundary_loops
    }

    #[test]
    fn simple_boundary_loop_follows_the_halfedges() {
        // Two quads side by side: one loop of 6 vertices in face-winding order.
        let l = loops(&[vec![0, 1, 4, 3], vec![1, 2, 5, 4]], 6);
        assert_eq!(l, vec![vec![0, 1, 2, 5, 4, 3]]);
    }

    #[test]
    fn pinched_boundary_is_one_closed_walk_through_the_pinch() {
        // Two triangles touching at vertex 0 (a bow tie): one boundary component, walked
        // once, passing vertex 0 twice.
        let l = loops(&[vec![0, 1, 2], vec![0, 3, 4]], 5);
        assert_eq!(l.len(), 1);
        assert_eq!(l[0].len(), 6);
        assert_eq!(l[0].iter().filter(|&&v| v == 0).count(), 2);
    }

    #[test]
    fn annulus_has_two_loops() {
        // A ring of 4 quads around a square hole.
        let outer = [0, 1, 2, 3];
        let inner = [4, 5, 6, 7];
        let faces: Vec<Vec<usize>> = (0..4)
            .map(|k| vec![outer[k], outer[(k + 1) % 4], inner[(k + 1) % 4], inner[k]])
            .collect();
        let l = loops(&faces, 8);
        assert_eq!(l.len(), 2);
        assert!(l.iter().all(|lp| lp.len() == 4));
    }
}
