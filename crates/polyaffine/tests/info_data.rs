//! `MeshInfo` on the small MIT-licensed meshes in tests/data reproduces the figures an
//! independent script measured (shared/data/SOURCES.md; see tests/data/README.md).

use polyaffine::info::MeshInfo;
use polyaffine::io::read_mesh;
use std::path::Path;

struct Expected {
    file: &'static str,
    weld: Option<f64>,
    v: usize,
    f: usize,
    degrees: &'static [(usize, usize)],
    loops: usize,
    chi: i64,
    components: usize,
    /// Planarity max and mean in percent, to 1 % relative.
    max: f64,
    mean: f64,
    inconsistent_edges: usize,
}

const CASES: &[Expected] = &[
    Expected {
        file: "chamfer-cube.off",
        weld: None,
        v: 24,
        f: 26,
        degrees: &[(3, 8), (4, 18)],
        loops: 0,
        chi: 2,
        components: 1,
        max: 0.0,
        mean: 0.0,
        inconsistent_edges: 0,
    },
    Expected {
        file: "hex_mesh.obj",
        weld: None,
        v: 453,
        f: 199,
        degrees: &[(6, 199)],
        loops: 1,
        chi: 1,
        components: 1,
        max: 4.872,
        mean: 1.135,
        inconsistent_edges: 361,
    },
    Expected {
        file: "quadmesh.obj",
        weld: None,
        v: 100,
        f: 81,
        degrees: &[(4, 81)],
        loops: 1,
        chi: 1,
        components: 1,
        max: 3.291,
        mean: 1.051,
        inconsistent_edges: 0,
    },
    Expected {
        file: "quadmesh_planar.obj",
        weld: None,
        v: 100,
        f: 81,
        degrees: &[(4, 81)],
        loops: 1,
        chi: 1,
        components: 1,
        max: 0.1498,
        mean: 0.05404,
        inconsistent_edges: 0,
    },
    Expected {
        file: "six_planarized.obj",
        weld: None,
        v: 720,
        f: 656,
        degrees: &[(4, 656)],
        loops: 2,
        chi: 0,
        components: 1,
        max: 0.006121,
        mean: 0.0007505,
        inconsistent_edges: 0,
    },
    Expected {
        file: "suzanne.obj",
        weld: None,
        v: 507,
        f: 500,
        degrees: &[(3, 32), (4, 468)],
        loops: 4,
        chi: 2,
        components: 3,
        max: 32.59,
        mean: 4.584,
        inconsistent_edges: 0,
    },
    // Welding joins the eyes to the head at single vertices: one (vertex-connected) piece.
    Expected {
        file: "suzanne.obj",
        weld: Some(1e-6),
        v: 505,
        f: 500,
        degrees: &[(3, 32), (4, 468)],
        loops: 4,
        chi: 0,
        components: 1,
        max: 32.59,
        mean: 4.584,
        inconsistent_edges: 0,
    },
];

fn close(got: f64, want: f64) -> bool {
    if want == 0.0 {
        got.abs() < 1e-12
    } else {
        ((got - want) / want).abs() <= 0.01
    }
}

#[test]
fn info_reproduces_reference_figures() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    for c in CASES {
        let loaded = read_mesh(&dir.join(c.file)).unwrap();
        let mut mesh = loaded.mesh;
        if let Some(tol) = c.weld {
            mesh.weld(tol);
        }
        let i = MeshInfo::compute(&mesh, loaded.one_based);
        let tag = format!("{} (weld {:?})", c.file, c.weld);
        assert_eq!((i.vertices, i.faces), (c.v, c.f), "{tag}");
        let degrees: Vec<(usize, usize)> = i.face_degrees.iter().map(|(d, n)| (*d, *n)).collect();
        assert_eq!(degrees, c.degrees, "{tag}");
        assert_eq!(i.boundary_loops, c.loops, "{tag}");
        assert_eq!(i.euler_characteristic, c.chi, "{tag}");
        assert_eq!(i.components, c.components, "{tag}");
        assert_eq!(i.inconsistent_edges, c.inconsistent_edges, "{tag}");
        assert!(
            close(i.planarity.max, c.max),
            "{tag}: max {} vs {}",
            i.planarity.max,
            c.max
        );
        assert!(
            close(i.planarity.mean, c.mean),
            "{tag}: mean {} vs {}",
            i.planarity.mean,
            c.mean
        );
        assert!(!i.one_based, "{tag}");
        // Internal consistency of the derived figures.
        assert_eq!(i.face_degrees.values().sum::<usize>(), i.faces, "{tag}");
        assert_eq!(
            i.euler_characteristic,
            (i.vertices - i.unused_vertices) as i64 - i.edges as i64 + i.faces as i64,
            "{tag}"
        );
        let halfedges = 2 * i.edges as i64 - i.boundary_edges as i64;
        assert_eq!(
            i.affine_dof_lower_bound,
            3 * i.faces as i64 + (i.vertices - i.unused_vertices) as i64 - halfedges,
            "{tag}"
        );
    }
}

#[test]
fn hex_mesh_is_orientable_despite_inconsistent_winding() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let mesh = read_mesh(&dir.join("hex_mesh.obj")).unwrap().mesh;
    let i = MeshInfo::compute(&mesh, false);
    assert!(i.inconsistent_edges > 0 && i.orientable);
}

#[test]
fn json_keys_are_the_contract() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let mesh = read_mesh(&dir.join("chamfer-cube.off")).unwrap().mesh;
    let v = serde_json::to_value(MeshInfo::compute(&mesh, false)).unwrap();
    for key in [
        "vertices",
        "faces",
        "edges",
        "boundary_loops",
        "components",
        "euler_characteristic",
        "genus",
        "face_degrees",
        "non_manifold_edges",
        "inconsistent_edges",
        "unused_vertices",
        "one_based",
        "planarity",
        "appendix_b_bound",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    for key in ["max", "mean", "p95", "over_1_percent"] {
        assert!(v["planarity"].get(key).is_some(), "missing planarity.{key}");
    }
    assert_eq!(v["face_degrees"], serde_json::json!({"3": 8, "4": 18}));
    assert_eq!(v["edges"], 48);
    assert_eq!(v["genus"], 0);
    // A closed genus-0 surface: 3F + V − 2E = 78 + 24 − 96.
    assert_eq!(v["appendix_b_bound"], 6);
}
