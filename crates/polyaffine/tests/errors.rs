//! The library's errors are typed: a caller can match the variant and read the element or
//! the setup key from fields, while `Display` keeps the full message for a person.

use polyaffine::deform::{DeformOptions, Deformer};
use polyaffine::setup::Setup;
use polyaffine::{Element, Error, PolyMesh, Topology, Vec3};

/// Two unit quads side by side: vertices 0..6, faces [0,1,4,3] and [1,2,5,4].
fn two_quads() -> PolyMesh {
    let positions = (0..6)
        .map(|v| Vec3::new((v % 3) as f64, (v / 3) as f64, 0.0))
        .collect();
    PolyMesh::from_faces(positions, &[vec![0, 1, 4, 3], vec![1, 2, 5, 4]]).unwrap()
}

fn resolve(mesh: &PolyMesh, json: &str) -> polyaffine::Result<polyaffine::setup::ResolvedSetup> {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    Setup::from_json(json)?.resolve(mesh, &topo)
}

#[test]
fn invalid_meshes_name_the_face_or_vertex_in_a_field() {
    let square = || {
        (0..4)
            .map(|v| Vec3::new(v as f64, 0.0, 0.0))
            .collect::<Vec<_>>()
    };
    match PolyMesh::from_faces(square(), &[vec![0, 1, 2], vec![2, 3]]) {
        Err(e @ Error::InvalidMesh { .. }) => {
            assert!(
                matches!(
                    e,
                    Error::InvalidMesh {
                        element: Element::Face(1),
                        ..
                    }
                ),
                "{e:?}"
            );
            assert_eq!(
                e.to_string(),
                "invalid mesh: face 1 has 2 vertices; a face needs at least 3"
            );
        }
        other => panic!("expected InvalidMesh, got {other:?}"),
    }
    match PolyMesh::from_faces(square(), &[vec![0, 1, 2], vec![1, 2, 9]]) {
        Err(Error::InvalidMesh { element, message }) => {
            assert_eq!(element, Element::Face(1));
            assert_eq!(
                message,
                "face 1 refers to vertex 9, but the mesh has 4 vertices"
            );
        }
        other => panic!("expected InvalidMesh, got {other:?}"),
    }
    let mut bad = square();
    bad[2].y = f64::NAN;
    match PolyMesh::from_faces(bad, &[vec![0, 1, 2]]) {
        Err(Error::InvalidMesh { element, .. }) => assert_eq!(element, Element::Vertex(2)),
        other => panic!("expected InvalidMesh, got {other:?}"),
    }
}

#[test]
fn a_non_manifold_edge_is_reported_as_an_edge() {
    // Three triangles share the edge 0-1.
    let positions = vec![
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.5, 1.0, 0.0),
        Vec3::new(0.5, -1.0, 0.0),
        Vec3::new(0.5, 0.0, 1.0),
    ];
    let mesh =
        PolyMesh::from_faces(positions, &[vec![0, 1, 2], vec![1, 0, 3], vec![0, 1, 4]]).unwrap();
    let setup = resolve(&mesh, r#"{"handles": [{"vertices": [2]}]}"#).unwrap();
    match Deformer::new(&mesh, &setup, &DeformOptions::default()) {
        Err(Error::InvalidMesh {
            element: Element::Edge(a, b),
            ..
        }) => assert_eq!((a.min(b), a.max(b)), (0, 1)),
        Err(other) => panic!("expected an edge, got {other:?}"),
        Ok(_) => panic!("a non-manifold mesh was accepted"),
    }
}

#[test]
fn invalid_setups_name_the_json_key() {
    let mesh = two_quads();
    let cases = [
        (r#"{"roi": {"vertices": []}}"#, "roi"),
        (
            r#"{"handles": [{"vertices": [0]},
                {"vertices": [5], "rotate": {"axis": [0, 0, 0], "degrees": 10}}]}"#,
            "handles[1].rotate.axis",
        ),
        (
            r#"{"handles": [{"boundary_loop": 7}]}"#,
            "handles[0].boundary_loop",
        ),
        (r#"{"handles": [{"nearest": []}]}"#, "handles[0].nearest"),
        (
            r#"{"handles": [{"vertices": [0, 40]}]}"#,
            "handles[0].vertices",
        ),
        (
            r#"{"handles": [{"vertices": [0], "scale": -1}]}"#,
            "handles[0].scale",
        ),
        (
            r#"{"handles": [{"vertices": [0], "translate": [0, 1e300, 0]}]}"#,
            "handles[0].translate",
        ),
        (
            r#"{"handles": [{"vertices": [0]}], "planar_curves": [{"vertices": [0, 1]}]}"#,
            "planar_curves[0]",
        ),
    ];
    for (json, want) in cases {
        match resolve(&mesh, json) {
            Err(Error::InvalidSetup { key, message }) => {
                assert_eq!(key.as_deref(), Some(want), "{json}: {message}");
                assert!(!message.is_empty());
            }
            other => panic!("{json}: expected InvalidSetup, got {other:?}"),
        }
    }
    // Display is unchanged by the structured fields: "invalid setup: " and the message.
    let e = resolve(&mesh, r#"{"handles": [{"boundary_loop": 7}]}"#).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid setup: handle 0: boundary loop 7 does not exist (the mesh has 1)"
    );
    assert_eq!(
        e.message(),
        "handle 0: boundary loop 7 does not exist (the mesh has 1)"
    );
}

#[test]
fn constructors_build_the_matching_variants() {
    let e = Error::invalid_setup("no key");
    assert!(matches!(&e, Error::InvalidSetup { key: None, message } if message == "no key"));
    assert_eq!(e.to_string(), "invalid setup: no key");
    let e = Error::invalid_setup_key("--tol", "must be positive");
    assert!(matches!(&e, Error::InvalidSetup { key: Some(k), .. } if k == "--tol"));
    let e = Error::invalid_mesh(Element::Mesh, "the mesh has no faces");
    assert_eq!(e.to_string(), "invalid mesh: the mesh has no faces");
}
