//! The `"nearest"` and `"plane"` vertex selectors of setups, on a small grid whose vertex
//! positions are known, and their errors for bad values.

use polyaffine::setup::Setup;
use polyaffine::{Error, FaceList, PolyMesh, Topology, Vec3};

/// A 4 × 3 grid of vertices at (i, j, 0.5 i), i = 0..4, j = 0..3; vertex i + 4 j. The
/// bounding box is [0,3] × [0,2] × [0,1.5].
fn grid() -> PolyMesh {
    let mut positions = Vec::new();
    for j in 0..3 {
        for i in 0..4 {
            positions.push(Vec3::new(i as f64, j as f64, 0.5 * i as f64));
        }
    }
    let mut faces = FaceList::new();
    for j in 0..2 {
        for i in 0..3 {
            let v = i + 4 * j;
            faces.push(&[v, v + 1, v + 5, v + 4]);
        }
    }
    PolyMesh::new(positions, faces).unwrap()
}

fn handle_vertices(mesh: &PolyMesh, json: &str) -> polyaffine::Result<Vec<usize>> {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let r = Setup::from_json(json)?.resolve(mesh, &topo)?;
    Ok(r.handles[0].vertices.clone())
}

fn setup_error(mesh: &PolyMesh, json: &str) -> String {
    match handle_vertices(mesh, json) {
        Err(e) => e.to_string(),
        Ok(v) => panic!("{json} was accepted, selecting {v:?}"),
    }
}

#[test]
fn nearest_picks_the_closest_vertex_to_each_point() {
    let mesh = grid();
    // (2.9, 0.2, 1.4) is closest to vertex 3 = (3,0,1.5); (0.4, 1.45, 0) to 4 = (0,1,0)
    // (distance² 0.16 + 0.2025) rather than 8 = (0,2,0) (0.16 + 0.3025) or 5 = (1,1,0.5).
    let v = handle_vertices(
        &mesh,
        r#"{"handles":[{"nearest":[[2.9,0.2,1.4],[0.4,1.45,0]]}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![3, 4]);
    // Two points at the same vertex select it once.
    let v = handle_vertices(&mesh, r#"{"handles":[{"nearest":[[0,0,0],[0.1,0,0]]}]}"#).unwrap();
    assert_eq!(v, vec![0]);
    // Relative: fractions of the bounding box, (1, 1, 1) is the corner (3, 2, 1.5).
    let v = handle_vertices(
        &mesh,
        r#"{"relative":true,"handles":[{"nearest":[[1,1,1]]}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![11]);
}

#[test]
fn nearest_breaks_ties_by_the_lowest_index() {
    let mesh = grid();
    // (0.5, 0, 0.25) is at distance² 0.3125 from both vertex 0 = (0,0,0) and 1 = (1,0,0.5)
    // (exact in binary), and (1.5, 0, 0.75) from both 1 and 2 = (2,0,1).
    let v = handle_vertices(&mesh, r#"{"handles":[{"nearest":[[0.5,0,0.25]]}]}"#).unwrap();
    assert_eq!(v, vec![0]);
    let v = handle_vertices(&mesh, r#"{"handles":[{"nearest":[[1.5,0,0.75]]}]}"#).unwrap();
    assert_eq!(v, vec![1]);
}

#[test]
fn plane_selects_one_side_including_the_plane() {
    let mesh = grid();
    // x >= 2: columns 2 and 3 (vertices on the plane x = 2 included).
    let v = handle_vertices(
        &mesh,
        r#"{"handles":[{"plane":{"normal":[1,0,0],"point":[2,0,0],"side":"above"}}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![2, 3, 6, 7, 10, 11]);
    let v = handle_vertices(
        &mesh,
        r#"{"handles":[{"plane":{"normal":[1,0,0],"point":[2,0,0],"side":"below"}}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![0, 1, 2, 4, 5, 6, 8, 9, 10]);
    // The normal need not be unit; an oblique plane y - x >= 0.5.
    let v = handle_vertices(
        &mesh,
        r#"{"handles":[{"plane":{"normal":[-2,2,0],"point":[0,0.5,0],"side":"above"}}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![4, 8, 9]);
    // Relative: the point is a fraction of the box (y = 0.5 * 2 = 1), the normal a direction.
    let v = handle_vertices(
        &mesh,
        r#"{"relative":true,"handles":[{"plane":{"normal":[0,1,0],"point":[0,0.5,0],"side":"above"}}]}"#,
    )
    .unwrap();
    assert_eq!(v, vec![4, 5, 6, 7, 8, 9, 10, 11]);
    // The ROI takes the same selectors: holding row 0 with the ROI y <= 1 leaves row 2 out.
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let r = Setup::from_json(
        r#"{"roi":{"plane":{"normal":[0,1,0],"point":[0,1,0],"side":"below"}},
            "handles":[{"nearest":[[0,0,0]]}]}"#,
    )
    .unwrap()
    .resolve(&mesh, &topo)
    .unwrap();
    let in_roi: Vec<usize> = (0..12).filter(|&v| r.in_roi[v]).collect();
    assert_eq!(in_roi, (0..8).collect::<Vec<_>>());
}

#[test]
fn bad_selector_values_are_located_errors() {
    let mesh = grid();
    let e = setup_error(&mesh, r#"{"handles":[{"nearest":[]}]}"#);
    assert!(e.contains("handle 0") && e.contains("nearest"), "{e}");
    // The second handle is named (the first is fine).
    let e = setup_error(&mesh, r#"{"handles":[{"vertices":[0]},{"nearest":[]}]}"#);
    assert!(e.contains("handle 1") && e.contains("nearest"), "{e}");
    let e = setup_error(
        &mesh,
        r#"{"handles":[{"plane":{"normal":[0,0,0],"point":[0,0,0],"side":"above"}}]}"#,
    );
    assert!(
        e.contains("handle 0") && e.contains("normal is zero"),
        "{e}"
    );
    let e = setup_error(
        &mesh,
        r#"{"handles":[{"plane":{"normal":[0,0,1],"point":[0,0,9],"side":"above"}}]}"#,
    );
    assert!(
        e.contains("handle 0") && e.contains("selects no vertices"),
        "{e}"
    );
    let e = setup_error(
        &mesh,
        r#"{"handles":[{"nearest":[[0,0,0]],"vertices":[1]}]}"#,
    );
    assert!(
        e.contains("exactly one of") && e.contains("\"plane\""),
        "{e}"
    );
    // A bad side names the line it is on and the accepted values.
    match Setup::from_json(
        "{\"handles\":[\n{\"plane\":{\"normal\":[0,0,1],\"point\":[0,0,0],\"side\":\"up\"}}]}",
    ) {
        Err(Error::Parse {
            location, message, ..
        }) => {
            assert_eq!(location, polyaffine::Location::Line(2), "{message}");
            assert!(
                message.contains("above") && message.contains("below"),
                "{message}"
            );
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
    // A point with two coordinates is a parse error too.
    assert!(Setup::from_json(r#"{"handles":[{"nearest":[[0,0]]}]}"#).is_err());
}
