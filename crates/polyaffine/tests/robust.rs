//! Regression tests for the failure classes the fuzzing campaign of issue 16 found: each
//! input here once hung, panicked, aborted or was silently misread.

use polyaffine::info::MeshInfo;
use polyaffine::io::{Format, read_mesh_bytes};
use polyaffine::setup::Setup;
use polyaffine::shape_space::{EigenSolver, ShapeSpace, ShapeSpaceOptions, TrivialFilter};
use polyaffine::{Error, Location, PolyMesh, Topology, Vec3};
use std::path::Path;
use std::time::Instant;

fn read(name: &str, bytes: &[u8]) -> polyaffine::Result<PolyMesh> {
    let path = Path::new(name);
    read_mesh_bytes(bytes, Format::from_path(path)?, path).map(|l| l.mesh)
}

fn triangle() -> PolyMesh {
    PolyMesh::from_faces(
        vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        &[vec![0, 1, 2]],
    )
    .unwrap()
}

#[test]
fn ply_elements_without_properties_cannot_make_the_reader_loop() {
    let head = "ply\nformat ascii 1.0\nelement foo 18446744073709551615\nelement vertex 3\n\
                property float x\nproperty float y\nproperty float z\nelement face 1\n\
                property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    let err = read("huge.ply", head.as_bytes()).unwrap_err().to_string();
    assert!(
        err.contains("element 'foo' declares 18446744073709551615"),
        "{err}"
    );
    let binary = b"ply\nformat binary_little_endian 1.0\nelement foo 18446744073709551615\n\
                   element vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    assert!(read("huge.ply", binary).is_err());
    // Within the bound, property-less instances are skipped without looping over them.
    let t0 = Instant::now();
    let many = head.replace("18446744073709551615", "4000000000");
    let mesh = read("many.ply", many.as_bytes()).unwrap();
    assert_eq!((mesh.num_vertices(), mesh.num_faces()), (3, 1));
    assert!(t0.elapsed().as_secs_f64() < 1.0, "{:?}", t0.elapsed());
}

/// The same triangle in the three formats, with LF line endings.
fn triangle_files() -> [(&'static str, String); 3] {
    [
        ("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".into()),
        ("t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n".into()),
        (
            "t.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
             property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
             end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
                .into(),
        ),
    ]
}

#[test]
fn byte_order_marks_and_cr_or_crlf_line_endings_read_the_same_mesh() {
    let expected = triangle();
    for (name, lf) in triangle_files() {
        let variants = [
            format!("\u{feff}{lf}"),
            lf.replace('\n', "\r"),
            lf.replace('\n', "\r\n"),
            format!("\u{feff}{}", lf.replace('\n', "\r")),
        ];
        for text in variants {
            let mesh =
                read(name, text.as_bytes()).unwrap_or_else(|e| panic!("{name} {text:?}: {e}"));
            assert_eq!(mesh, expected, "{name} {text:?}");
        }
    }
    // A binary PLY with a CR-only header keeps its body byte for byte (0x0D inside it).
    let mesh = PolyMesh::from_faces(
        vec![
            Vec3::new(13.0, 0.0, 0.0),
            Vec3::new(1.0, 13.0, 0.0),
            Vec3::new(0.0, 1.0, 13.0),
        ],
        &[vec![0, 1, 2]],
    )
    .unwrap();
    let bytes = polyaffine::io::ply::to_bytes(
        &mesh,
        &[],
        polyaffine::io::ply::Encoding::BinaryLittleEndian,
    )
    .unwrap();
    let split = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap()
        + 11;
    let mut cr = bytes[..split].to_vec();
    cr.iter_mut()
        .filter(|b| **b == b'\n')
        .for_each(|b| *b = b'\r');
    cr.extend_from_slice(&bytes[split..]);
    assert_eq!(read("b.ply", &cr).unwrap(), mesh);
    // With a byte-order mark in front, byte offsets in messages are still the file's: the
    // same place, three bytes further on.
    let cut = &bytes[..bytes.len() - 5];
    let bom = [&[0xEF, 0xBB, 0xBF][..], cut].concat();
    let (Err(Error::Parse { location: a, .. }), Err(Error::Parse { location: b, .. })) =
        (read("cut.ply", cut), read("cut.ply", &bom))
    else {
        panic!("both are parse errors")
    };
    match (a, b) {
        (Location::Byte(a), Location::Byte(b)) => assert_eq!(b, a + 3),
        other => panic!("{other:?}"),
    }
}

#[test]
fn coordinates_that_would_overflow_are_refused_with_their_location() {
    for (name, text, line) in [
        ("big.obj", "v 0 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n", 2),
        (
            "big.off",
            "OFF\n3 1 0\n0 0 0\n0 -1.7e308 0\n0 1 0\n3 0 1 2\n",
            4,
        ),
    ] {
        match read(name, text.as_bytes()) {
            Err(Error::Parse {
                location, message, ..
            }) => {
                assert_eq!(location, Location::Line(line), "{message}");
                assert!(
                    message.contains("vertex 1") && message.contains("overflow"),
                    "{message}"
                );
            }
            other => panic!("{name}: expected a parse error, got {other:?}"),
        }
    }
    // The limit itself is fine.
    assert!(read("ok.obj", b"v 0 0 0\nv 1e100 0 0\nv 0 1 0\nf 1 2 3\n").is_ok());
}

#[test]
fn setups_whose_targets_would_overflow_are_refused() {
    let mesh = triangle();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    for setup in [
        r#"{"roi":"all","handles":[{"vertices":[0],"translate":[1e308,0,0]}]}"#,
        r#"{"roi":"all","handles":[{"vertices":[0],"rotate":{"axis":[0,0,1],"degrees":30,"center":[1e200,0,0]}}]}"#,
        // Each number within range, the product not.
        r#"{"roi":"all","handles":[{"vertices":[0,1],"scale":1e99,"translate":[1e100,0,0]}]}"#,
        r#"{"roi":"all","handles":[{"vertices":[0],"positions":[[0,-1e300,0]]}]}"#,
    ] {
        let r = Setup::from_json(setup).and_then(|s| s.resolve(&mesh, &topo));
        match r {
            Err(Error::InvalidSetup { message: m, .. }) => {
                assert!(m.contains("overflow"), "{setup}: {m}")
            }
            other => panic!("{setup}: expected a refusal, got {other:?}"),
        }
    }
}

#[test]
fn control_bytes_from_the_file_are_escaped_in_messages() {
    let err = read("c.obj", b"v 0 0 \x1b[31mred\nf 1 2 3\n")
        .unwrap_err()
        .to_string();
    assert!(!err.chars().any(char::is_control), "{err:?}");
    assert!(err.contains("\\u{1b}[31mred"), "{err}");
    let err = read("c.ply", b"ply\nformat ascii 1.0\n\x07bell 1\nend_header\n")
        .unwrap_err()
        .to_string();
    assert!(!err.chars().any(char::is_control), "{err:?}");
}

/// `Topology::new` and `MeshInfo::compute` on `faces` over `nv` vertices, in seconds.
fn info_seconds(positions: Vec<Vec3>, faces: &[Vec<usize>]) -> (f64, MeshInfo) {
    let mesh = PolyMesh::from_faces(positions, faces).unwrap();
    let t0 = Instant::now();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let info = MeshInfo::compute(&mesh, false);
    assert_eq!(topo.num_faces(), faces.len());
    (t0.elapsed().as_secs_f64(), info)
}

/// Issue 16 asks for a bound here: the quadratic versions took 28–49 s in release on these
/// inputs; the bound is generous for the unoptimized test profile on a shared machine
/// (release: `polyaffine info` on the fan, 0.7 s including the OBJ parse).
const NEAR_LINEAR_SECONDS: f64 = 5.0;

#[test]
fn topology_is_near_linear_in_the_corners_around_one_vertex() {
    let n = 100_000;
    // A valid fan of 100,000 triangles around vertex 0.
    let mut positions = vec![Vec3::zeros()];
    positions.extend((0..=n).map(|i| {
        let a = std::f64::consts::TAU * i as f64 / (n + 1) as f64;
        Vec3::new(a.cos(), a.sin(), 0.0)
    }));
    let fan: Vec<Vec<usize>> = (0..n).map(|i| vec![0, i + 1, i + 2]).collect();
    let (secs, info) = info_seconds(positions, &fan);
    assert_eq!(info.faces, n);
    assert!(secs < NEAR_LINEAR_SECONDS, "fan: {secs} s");

    // One face repeating one vertex 100,000 times.
    let tri = triangle().positions;
    let (secs, _) = info_seconds(tri.clone(), &[vec![0; n]]);
    assert!(
        secs < NEAR_LINEAR_SECONDS,
        "one 100000-corner face: {secs} s"
    );

    // 50,000 identical triangles.
    let same = vec![vec![0, 1, 2]; 50_000];
    let (secs, info) = info_seconds(tri, &same);
    assert_eq!(info.non_manifold_edges, 3);
    assert!(
        secs < NEAR_LINEAR_SECONDS,
        "50000 identical triangles: {secs} s"
    );
}

fn ngon(n: usize) -> PolyMesh {
    let p = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            Vec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    PolyMesh::from_faces(p, &[(0..n).collect()]).unwrap()
}

#[test]
fn tiny_and_degenerate_shape_spaces_are_normal_cases() {
    // The null space may be empty (tol 1e-16 keeps nothing): no faer panic.
    let c: Vec<Vec3> = (0..4).map(|i| Vec3::new(i as f64, 0.0, 0.0)).collect();
    let d: Vec<Vec3> = (0..3)
        .map(|j| Vec3::new(0.0, j as f64, 0.1 * (j * j) as f64))
        .collect();
    let grid = polyaffine::generate::translational_net(&c, &d).unwrap();
    let space = ShapeSpace::new(
        &grid,
        &ShapeSpaceOptions {
            tol: Some(1e-16),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(space.report().dimension, 0, "{:?}", space.report());
    assert!(space.modes().is_empty());
    // One triangle, nothing filtered, either solver: a 9-dimensional problem.
    for solver in [EigenSolver::Sparse, EigenSolver::Dense] {
        let space = ShapeSpace::new(
            &triangle(),
            &ShapeSpaceOptions {
                trivial: TrivialFilter::NONE,
                solver,
                ..Default::default()
            },
        )
        .unwrap();
        let r = space.report();
        let name = if solver == EigenSolver::Sparse {
            "sparse"
        } else {
            "dense"
        };
        assert_eq!(r.solver, name);
        assert_eq!(r.dimension, 3);
        assert_eq!(space.modes().len(), 8, "{r:?}");
        assert!(space.modes().iter().all(|m| m.eigenvalue.is_finite()));
        // The 7 similarities of a triangle cost no energy (up to the 1e-10 relative fibre
        // ridge, as the module docs say); the other two directions of the 9 do.
        let top = r.eigenvalues.iter().fold(0.0f64, |a, &b| a.max(b));
        let zeros = r
            .eigenvalues
            .iter()
            .filter(|&&l| l.abs() <= 1e-10 * top)
            .count();
        assert_eq!(zeros, 7, "{solver:?}: {r:?}");
    }
}

#[test]
fn one_huge_face_is_solved_in_bounded_memory_or_refused() {
    // A 200-gon: its rows are dense, CᵀC is summed once per entry (it used to store n³).
    let space = ShapeSpace::new(&ngon(200), &ShapeSpaceOptions::default()).unwrap();
    assert_eq!(space.report().dimension, 3);
    // Beyond the budget: a clear refusal naming the face size, not an 8 GiB allocation.
    let err = ShapeSpace::new(&ngon(1100), &ShapeSpaceOptions::default())
        .err()
        .expect("a 1100-gon is refused")
        .to_string();
    assert!(
        err.contains("1100 vertices") && err.contains("too large"),
        "{err}"
    );
}

#[test]
fn huge_amplitudes_are_refused_instead_of_returning_infinities() {
    let c: Vec<Vec3> = (0..5).map(|i| Vec3::new(i as f64, 0.0, 0.0)).collect();
    let d: Vec<Vec3> = (0..4)
        .map(|j| Vec3::new(0.0, j as f64, 0.1 * (j * j) as f64))
        .collect();
    let grid = polyaffine::generate::translational_net(&c, &d).unwrap();
    let space = ShapeSpace::new(&grid, &ShapeSpaceOptions::default()).unwrap();
    assert!(space.modes().len() >= 2);
    assert!(space.at((0, 1), 0.01, 0.02).is_ok());
    let err = space.at((0, 1), 1e300, 1e300).unwrap_err().to_string();
    assert!(err.contains("too far"), "{err}");
}
