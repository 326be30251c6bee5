//! `MeshInfo::loops` on six_planarized.obj (tests/data): checked against boundary edges
//! counted independently from the face list, and against the numbering that a setup's
//! `"boundary_loop": k` resolves to.

use polyaffine::info::MeshInfo;
use polyaffine::io::read_mesh;
use polyaffine::setup::Setup;
use polyaffine::{Topology, Vec3};
use std::collections::HashMap;
use std::path::Path;

fn six() -> polyaffine::PolyMesh {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/six_planarized.obj");
    read_mesh(&path).unwrap().mesh
}

#[test]
fn loops_walk_every_boundary_edge_once_and_loop_0_is_the_outer_rim() {
    let mesh = six();
    let info = MeshInfo::compute(&mesh, false);
    assert_eq!(info.loops.len(), 2);
    assert_eq!(info.boundary_loops, 2);

    // Boundary edges: edges used by exactly one face, counted from the face list.
    let mut uses: HashMap<(usize, usize), usize> = HashMap::new();
    for face in mesh.faces().iter() {
        for i in 0..face.len() {
            let (a, b) = (face[i], face[(i + 1) % face.len()]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let boundary: Vec<(usize, usize)> = uses
        .iter()
        .filter(|&(_, &n)| n == 1)
        .map(|(&e, _)| e)
        .collect();
    assert_eq!(boundary.len(), 128);

    let mut walked: HashMap<(usize, usize), usize> = HashMap::new();
    for (k, l) in info.loops.iter().enumerate() {
        assert_eq!(l.index, k);
        assert_eq!(l.vertex_count, l.vertices.len());
        let n = l.vertices.len();
        let mut length = 0.0;
        for i in 0..n {
            let (a, b) = (l.vertices[i], l.vertices[(i + 1) % n]);
            *walked.entry((a.min(b), a.max(b))).or_default() += 1;
            length += (mesh.positions[a] - mesh.positions[b]).norm();
        }
        assert!(
            (l.length - length).abs() <= 1e-12 * length,
            "loop {k} length"
        );
        let points: Vec<Vec3> = l.vertices.iter().map(|&v| mesh.positions[v]).collect();
        let centroid = points.iter().sum::<Vec3>() / n as f64;
        for a in 0..3 {
            assert!((l.centroid[a] - centroid[a]).abs() <= 1e-12 * (1.0 + centroid[a].abs()));
            let lo = points.iter().map(|p| p[a]).fold(f64::INFINITY, f64::min);
            let hi = points
                .iter()
                .map(|p| p[a])
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(
                (l.bbox.min[a], l.bbox.max[a]),
                (lo, hi),
                "loop {k} axis {a}"
            );
        }
    }
    // Every boundary edge is walked exactly once, and the loops walk nothing else.
    assert_eq!(walked.len(), boundary.len());
    for e in &boundary {
        assert_eq!(walked.get(e), Some(&1), "boundary edge {e:?}");
    }
    // The two loops are the outer rim (96 vertices) and the hole (32 vertices): the rim
    // spans the mesh's whole x and y extent and its box strictly contains the hole's.
    let (rim, hole) = (&info.loops[0], &info.loops[1]);
    assert_eq!((rim.vertex_count, hole.vertex_count), (96, 32));
    let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
    for a in 0..2 {
        assert_eq!(
            (rim.bbox.min[a], rim.bbox.max[a]),
            (lo[a], hi[a]),
            "axis {a}"
        );
        assert!(rim.bbox.min[a] < hole.bbox.min[a] && hole.bbox.max[a] < rim.bbox.max[a]);
    }
    assert!(rim.length > hole.length);
}

#[test]
fn loop_numbers_are_the_ones_setups_resolve() {
    let mesh = six();
    let info = MeshInfo::compute(&mesh, false);
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    for l in &info.loops {
        let setup = Setup::from_json(&format!(
            r#"{{"handles":[{{"boundary_loop":{}}}]}}"#,
            l.index
        ))
        .unwrap();
        let resolved = setup.resolve(&mesh, &topo).unwrap();
        let mut want = l.vertices.clone();
        want.sort_unstable();
        assert_eq!(resolved.handles[0].vertices, want, "loop {}", l.index);
    }
}
