//! Opt-in repairs: consistent orientation, welding duplicate positions, dropping unused
//! vertices. Each returns a new mesh (or edits in place) and says what it changed.

use super::{FaceList, PolyMesh, Topology, Vec3};

#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct OrientReport {
    /// Faces whose winding was reversed.
    pub flipped_faces: usize,
    /// Edges that still disagree afterwards: non-zero only for non-orientable components.
    pub remaining_inconsistent_edges: usize,
}

#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct WeldReport {
    pub vertices_before: usize,
    pub vertices_after: usize,
}

impl PolyMesh {
    /// Orients each connected component consistently (breadth-first over manifold edges,
    /// keeping the winding of each component's first face).
    pub fn orient_consistently(&mut self) -> OrientReport {
        let topo = Topology::new(&self.faces, self.num_vertices());
        let nf = self.num_faces();
        let mut flip = vec![false; nf];
        let mut seen = vec![false; nf];
        let mut queue = std::collections::VecDeque::new();
        let idx = self.faces.indices();
        for root in 0..nf {
            if seen[root] {
                continue;
            }
            seen[root] = true;
            queue.push_back(root);
            while let Some(f) = queue.pop_front() {
                let s = self.faces.first_corner(f);
                for h in s..s + self.faces.degree(f) {
                    let e = topo.corner_edge[h];
                    let edge = &topo.edges[e];
                    if edge.is_boundary() || topo.non_manifold_edges.binary_search(&e).is_ok() {
                        continue;
                    }
                    let other = if edge.halfedges[0] == h {
                        edge.halfedges[1]
                    } else {
                        edge.halfedges[0]
                    };
                    let g = topo.corner_face[other];
                    if seen[g] {
                        continue;
                    }
                    seen[g] = true;
                    // Same start vertex means both halfedges run the same way: the two
                    // faces disagree in their current winding.
                    let disagree = idx[h] == idx[other];
                    flip[g] = flip[f] ^ disagree;
                    queue.push_back(g);
                }
            }
        }
        let flipped_faces = flip.iter().filter(|&&b| b).count();
        for (f, &fl) in flip.iter().enumerate() {
            if fl {
                self.faces.face_mut(f).reverse();
            }
        }
        let after = Topology::new(&self.faces, self.num_vertices());
        OrientReport {
            flipped_faces,
            remaining_inconsistent_edges: after.inconsistent_edges.len(),
        }
    }

    /// Merges vertices closer than `tol` (absolute distance) and renumbers faces. Faces that
    /// collapse to fewer than 3 distinct vertices are kept as they are (repeated indices),
    /// so that face numbering is preserved; `degenerate_faces` reports them.
    pub fn weld(&mut self, tol: f64) -> WeldReport {
        let n = self.num_vertices();
        let before = n;
        // Grid hashing with cell size tol: any two points within tol lie in the same or
        // adjacent cells.
        let cell = if tol > 0.0 { tol } else { f64::MIN_POSITIVE };
        let key = |p: &Vec3| {
            [
                (p.x / cell).floor() as i64,
                (p.y / cell).floor() as i64,
                (p.z / cell).floor() as i64,
            ]
        };
        let mut grid: std::collections::HashMap<[i64; 3], Vec<usize>> =
            std::collections::HashMap::with_capacity(n);
        let mut remap = vec![usize::MAX; n];
        let mut kept: Vec<Vec3> = Vec::new();
        for v in 0..n {
            let p = self.positions[v];
            let k = key(&p);
            let mut found = None;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        if let Some(list) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                            for &w in list {
                                if (kept[w] - p).norm() <= tol {
                                    found = Some(w);
                                    break 'search;
                                }
                            }
                        }
                    }
                }
            }
            remap[v] = match found {
                Some(w) => w,
                None => {
                    kept.push(p);
                    grid.entry(k).or_default().push(kept.len() - 1);
                    kept.len() - 1
                }
            };
        }
        for i in self.faces.indices_mut() {
            *i = remap[*i];
        }
        self.positions = kept;
        WeldReport {
            vertices_before: before,
            vertices_after: self.num_vertices(),
        }
    }

    /// Removes vertices no face uses; returns old -> new index (`None` for removed ones).
    pub fn drop_unused_vertices(&mut self) -> Vec<Option<usize>> {
        let used = self.used_vertices();
        let mut map = vec![None; used.len()];
        let mut positions = Vec::with_capacity(used.len());
        for (v, &u) in used.iter().enumerate() {
            if u {
                map[v] = Some(positions.len());
                positions.push(self.positions[v]);
            }
        }
        for i in self.faces.indices_mut() {
            *i = map[*i].expect("used vertex");
        }
        self.positions = positions;
        map
    }
}

impl FaceList {
    /// Reverses the winding of every face.
    pub fn reverse_all(&mut self) {
        for f in 0..self.len() {
            self.face_mut(f).reverse();
        }
    }
}
