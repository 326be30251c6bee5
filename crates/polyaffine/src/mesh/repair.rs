//! Opt-in repairs: consistent orientation, welding duplicate positions, dropping unused
//! vertices. Each returns a new mesh (or edits in place) and says what it changed.

use super::{FaceList, PolyMesh, Topology, Vec3};

/// What [`PolyMesh::orient_consistently`] changed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct OrientReport {
    /// Faces whose winding was reversed.
    pub flipped_faces: usize,
    /// Edges that still disagree afterwards: non-zero only for non-orientable components.
    pub remaining_inconsistent_edges: usize,
}

/// What [`PolyMesh::weld`] changed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct WeldReport {
    /// Vertex count before.
    pub vertices_before: usize,
    /// Vertex count after.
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

    /// Welds duplicate positions by snapping: vertices whose coordinates round to the same
    /// multiple of `cell` (per axis) are merged into the first of them, and faces are
    /// renumbered. Faces that collapse keep their repeated indices (so face numbering is
    /// preserved); `degenerate_faces` reports them.
    ///
    /// Snapping is deterministic and order-independent, and it is the convention of the
    /// reference figures in shared/data/SOURCES.md (catenoid3.off welded with a cell of
    /// 1e-7 × its diagonal). Two points closer than `cell` can stay apart when they straddle a
    /// cell boundary; a larger cell then merges them.
    pub fn weld(&mut self, cell: f64) -> WeldReport {
        let n = self.num_vertices();
        let before = n;
        let key = |p: &Vec3| -> [i64; 3] {
            if cell > 0.0 {
                [
                    (p.x / cell).round() as i64,
                    (p.y / cell).round() as i64,
                    (p.z / cell).round() as i64,
                ]
            } else {
                [
                    p.x.to_bits() as i64,
                    p.y.to_bits() as i64,
                    p.z.to_bits() as i64,
                ]
            }
        };
        let mut first: std::collections::HashMap<[i64; 3], usize> =
            std::collections::HashMap::with_capacity(n);
        let mut remap = vec![0; n];
        let mut kept: Vec<Vec3> = Vec::new();
        for v in 0..n {
            let p = self.positions[v];
            remap[v] = *first.entry(key(&p)).or_insert_with(|| {
                kept.push(p);
                kept.len() - 1
            });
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

#[cfg(test)]
mod tests {
    use super::*;

    fn strip() -> PolyMesh {
        // Three quads in a row; the middle one wound the other way; vertex 8 unused.
        let pos = (0..9)
            .map(|i| Vec3::new((i % 4) as f64, (i / 4) as f64, 0.0))
            .collect();
        PolyMesh::from_faces(pos, &[vec![0, 1, 5, 4], vec![1, 5, 6, 2], vec![2, 3, 7, 6]]).unwrap()
    }

    #[test]
    fn orienting_flips_the_odd_face_out() {
        let mut m = strip();
        let before = Topology::new(m.faces(), m.num_vertices());
        assert_eq!(before.inconsistent_edges.len(), 2);
        let r = m.orient_consistently();
        assert_eq!(r.flipped_faces, 1);
        assert_eq!(r.remaining_inconsistent_edges, 0);
        assert_eq!(m.face(1), &[2, 6, 5, 1]);
    }

    #[test]
    fn dropping_unused_vertices_renumbers_faces() {
        let mut m = strip();
        let map = m.drop_unused_vertices();
        assert_eq!(map[8], None);
        assert_eq!(m.num_vertices(), 8);
        assert!(m.unused_vertices().is_empty());
    }

    #[test]
    fn welding_snaps_to_the_grid_cell() {
        // Two triangles sharing an edge stored as a soup with tiny offsets.
        let pos = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(1.0 + 1e-9, 0.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(0.0, 1.0 - 1e-9, 0.0),
        ];
        let mut m = PolyMesh::from_faces(pos, &[vec![0, 1, 2], vec![3, 4, 5]]).unwrap();
        let r = m.weld(1e-6);
        assert_eq!((r.vertices_before, r.vertices_after), (6, 4));
        assert_eq!(m.face(1), &[1, 3, 2]);
        let t = Topology::new(m.faces(), m.num_vertices());
        assert_eq!(t.num_edges(), 5);
        // A cell smaller than the offsets keeps them apart.
        let mut apart = strip();
        apart.positions[1].x += 1e-9;
        assert_eq!(apart.weld(1e-12).vertices_after, 9);
    }

    /// The groups of original vertices that `weld` merged (each sorted, the list sorted).
    fn weld_groups(mut m: PolyMesh, cell: f64, original: &[usize]) -> Vec<Vec<usize>> {
        let n = m.num_vertices();
        // One triangle per vertex (v, v, v) records where each vertex went.
        let mut faces = FaceList::new();
        for v in 0..n {
            faces.push(&[v, v, v]);
        }
        m.faces = faces;
        m.weld(cell);
        let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
        for v in 0..n {
            groups.entry(m.face(v)[0]).or_default().push(original[v]);
        }
        let mut out: Vec<Vec<usize>> = groups
            .into_values()
            .map(|mut g| {
                g.sort();
                g
            })
            .collect();
        out.sort();
        out
    }

    #[test]
    fn welding_is_order_independent_and_cell_boundaries_can_split_close_points() {
        // Seven points: 0, 1, 2 within 1e-9 of each other, 3 and 4 likewise, 5 and 6 apart.
        let p = [
            [0.0, 0.0, 0.0],
            [1e-9, 0.0, 0.0],
            [0.0, -1e-9, 1e-9],
            [1.0, 2.0, 3.0],
            [1.0, 2.0 + 1e-9, 3.0],
            [5.0, 0.0, 0.0],
            [0.0, 5.0, 0.0],
        ];
        let mesh = |order: &[usize]| {
            let pos = order
                .iter()
                .map(|&i| Vec3::new(p[i][0], p[i][1], p[i][2]))
                .collect();
            PolyMesh::from_faces(pos, &[vec![0, 1, 2]]).unwrap()
        };
        let forward: Vec<usize> = (0..7).collect();
        let shuffled = [6, 4, 1, 5, 3, 2, 0];
        let expected = vec![vec![0, 1, 2], vec![3, 4], vec![5], vec![6]];
        assert_eq!(weld_groups(mesh(&forward), 1e-6, &forward), expected);
        assert_eq!(weld_groups(mesh(&shuffled), 1e-6, &shuffled), expected);
        // x = 0.49 and 0.51 are 0.02 apart, closer than a cell of 1, but round to 0 and 1;
        // a cell of 2 merges them.
        let pair = || {
            PolyMesh::from_faces(
                vec![
                    Vec3::new(0.49, 0.0, 0.0),
                    Vec3::new(0.51, 0.0, 0.0),
                    Vec3::new(9.0, 9.0, 9.0),
                ],
                &[vec![0, 1, 2]],
            )
            .unwrap()
        };
        assert_eq!(pair().weld(1.0).vertices_after, 3);
        assert_eq!(pair().weld(2.0).vertices_after, 2);
    }

    #[test]
    fn a_face_that_welding_collapses_keeps_its_corners_and_reads_degenerate() {
        let mut m = PolyMesh::from_faces(
            vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1e-9, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            &[vec![0, 1, 2], vec![0, 1, 3]],
        )
        .unwrap();
        m.weld(1e-6);
        assert_eq!(m.num_faces(), 2);
        assert_eq!(m.face(0), &[0, 1, 1]);
        assert_eq!(
            crate::info::MeshInfo::compute(&m, false).degenerate_faces,
            1
        );
    }
}
