//! Reader/writer tests: every malformed-input case gets a located error (never a panic),
//! every supported syntax parses to the expected mesh, and writes round-trip bit-exactly.

use polyaffine::io::{self, Format, LoadedMesh, read_mesh, read_mesh_bytes, write_mesh};
use polyaffine::{Error, FaceList, Location, PolyMesh, Vec3};
use std::path::{Path, PathBuf};

fn parse(name: &str, bytes: &[u8]) -> polyaffine::Result<LoadedMesh> {
    let path = Path::new(name);
    read_mesh_bytes(bytes, Format::from_path(path)?, path)
}

/// The parse error for `bytes`; asserts that it is a `Parse` error at `location` whose
/// message starts with the file name and contains `needle`.
fn parse_error(name: &str, bytes: &[u8], location: Location, needle: &str) -> String {
    let err = match parse(name, bytes) {
        Ok(m) => panic!("{name}: expected an error, got {m:?}"),
        Err(e) => e,
    };
    let msg = err.to_string();
    match &err {
        Error::Parse { location: l, .. } => assert_eq!(*l, location, "{msg}"),
        other => panic!("expected a parse error, got {other:?}"),
    }
    assert!(msg.starts_with(name), "message should name the file: {msg}");
    assert!(
        msg.contains(needle),
        "message should contain '{needle}': {msg}"
    );
    msg
}

/// A fresh, empty directory under Cargo's per-target temp dir.
fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("io-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn faces_of(m: &PolyMesh) -> Vec<Vec<usize>> {
    m.faces().iter().map(|f| f.to_vec()).collect()
}

fn unit_square_positions() -> Vec<[f64; 3]> {
    vec![
        [0., 0., 0.],
        [1., 0., 0.],
        [1., 1., 0.],
        [0., 1., 0.],
        [0.5, 0.5, 1.],
    ]
}

fn assert_positions(m: &PolyMesh, expected: &[[f64; 3]]) {
    let got: Vec<[f64; 3]> = m.positions.iter().map(|p| [p.x, p.y, p.z]).collect();
    assert_eq!(got, expected);
}

// ---------------------------------------------------------------- OFF

#[test]
fn off_wrapped_records_comments_and_counts_on_header_line() {
    let text = b"OFF 5 2 0 # counts on the header line\n\
        # a comment line\n\
        0 0 0  1 0 0\n1 1\n0 0 1 0 0.5 0.5 1\n\
        4 0 1\n 2 3\n\
        3\n1 2 4\n";
    let m = parse("wrapped.off", text).unwrap();
    assert!(!m.one_based);
    assert_positions(&m.mesh, &unit_square_positions());
    assert_eq!(faces_of(&m.mesh), vec![vec![0, 1, 2, 3], vec![1, 2, 4]]);
}

#[test]
fn off_one_based_indices_are_detected_and_shifted() {
    let text = b"OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 1 2 3 4\n3 2 3 5\n";
    let m = parse("one.off", text).unwrap();
    assert!(m.one_based);
    assert_eq!(faces_of(&m.mesh), vec![vec![0, 1, 2, 3], vec![1, 2, 4]]);
}

#[test]
fn off_zero_based_file_without_index_zero_is_not_one_based() {
    // No index 0, but the largest index (4) is below V = 5: a valid 0-based file.
    let text = b"OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n3 1 2 4\n";
    let m = parse("zero.off", text).unwrap();
    assert!(!m.one_based);
    assert_eq!(faces_of(&m.mesh), vec![vec![1, 2, 4]]);
}

#[test]
fn off_colour_normal_variants_and_face_colours() {
    let coff = b"COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n";
    let m = parse("c.off", coff).unwrap();
    assert_positions(&m.mesh, &[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]]);
    let noff = b"NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n";
    let m = parse("n.off", noff).unwrap();
    assert_positions(&m.mesh, &[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]]);
    assert_eq!(faces_of(&m.mesh), vec![vec![0, 1, 2]]);
}

#[test]
fn off_unsupported_variants_and_trailing_data_are_errors() {
    parse_error("b.off", b"OFF BINARY\n", Location::Line(1), "binary OFF");
    parse_error(
        "4.off",
        b"4OFF\n1 0 0\n0 0 0 0\n",
        Location::Line(1),
        "unsupported OFF variant",
    );
    parse_error("x.off", b"\n\nPLY\n", Location::Line(3), "not an OFF file");
    parse_error(
        "t.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
        Location::Line(7),
        "after the last of the 1 faces",
    );
}

// ---------------------------------------------------------------- OBJ

#[test]
fn obj_corner_forms_negative_indices_comments_and_ignored_statements() {
    let text = b"# comment\nmtllib a.mtl\no thing\ng group\ns off\nusemtl m\n\
        v 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.1 0.2 0.3\nv 0 1 0\n\
        vt 0 0\nvt 1 0\nvn 0 0 1\n\
        f 1/1/1 2/2/1 3/1/1 4/2/1 # inline comment\n\
        v 0.5 0.5 1\n\
        f -4//1 -3//1 -1//1\n\
        f 2/1 3/2 \\\n 5/1\n\
        l 1 2\n";
    let m = parse("forms.obj", text).unwrap();
    assert!(!m.one_based);
    assert_positions(&m.mesh, &unit_square_positions());
    assert_eq!(
        faces_of(&m.mesh),
        vec![vec![0, 1, 2, 3], vec![1, 2, 4], vec![1, 2, 4]]
    );
}

#[test]
fn obj_index_errors() {
    let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    parse_error(
        "z.obj",
        format!("{v}f 0 1 2\n").as_bytes(),
        Location::Line(4),
        "index 0",
    );
    parse_error(
        "r.obj",
        format!("{v}f -1 -2 -4\n").as_bytes(),
        Location::Line(4),
        "relative index -4",
    );
    parse_error(
        "g.obj",
        format!("{v}f 1 2 x/1\n").as_bytes(),
        Location::Line(4),
        "found 'x/1'",
    );
    parse_error("c.obj", b"v 0 0\n", Location::Line(1), "no z coordinate");
    parse_error(
        "n.obj",
        b"# only comments\nvt 0 0\n",
        Location::File,
        "no vertex (v) or face (f) statements",
    );
}

// ---------------------------------------------------------------- PLY

/// A PLY file with a vertex element of mixed types (an int before x, float coordinates,
/// uchar colours), a face element with `vertex_indices` (uchar count, int index) and a
/// float, and an extra `edge` element with a list property; `endian` picks the body.
fn sample_ply(endian: Option<bool>) -> Vec<u8> {
    let format = match endian {
        None => "ascii",
        Some(false) => "binary_little_endian",
        Some(true) => "binary_big_endian",
    };
    let header = format!(
        "ply\nFORMAT {format} 1.0\ncomment mixed case keywords\nElement vertex 5\n\
         property int flags\nproperty float x\nPROPERTY FLOAT Y\nproperty float32 z\n\
         property uchar red\nelement face 2\nproperty list uchar int vertex_indices\n\
         property float weight\nelement edge 1\nproperty list ushort uint ids\nproperty short w\n\
         end_header\n"
    );
    let mut out = header.into_bytes();
    let pts = unit_square_positions();
    let faces: [&[i32]; 2] = [&[0, 1, 2, 3], &[1, 2, 4]];
    match endian {
        None => {
            for (i, p) in pts.iter().enumerate() {
                out.extend(format!("{i} {} {} {} 200\n", p[0], p[1], p[2]).bytes());
            }
            out.extend(b"4 0 1 2 3 0.5\n3 1 2 4 -1\n2 7 8 -3\n");
        }
        Some(be) => {
            let mut put = |b: &[u8]| {
                let mut v = b.to_vec();
                if be {
                    v.reverse();
                }
                out.extend(v);
            };
            for (i, p) in pts.iter().enumerate() {
                put(&(i as i32).to_le_bytes());
                for c in p {
                    put(&(*c as f32).to_le_bytes());
                }
                put(&[200]);
            }
            for f in faces {
                put(&[f.len() as u8]);
                for &i in f {
                    put(&i.to_le_bytes());
                }
                put(&0.5f32.to_le_bytes());
            }
            put(&2u16.to_le_bytes());
            put(&7u32.to_le_bytes());
            put(&8u32.to_le_bytes());
            put(&(-3i16).to_le_bytes());
        }
    }
    out
}

#[test]
fn ply_ascii_and_both_binary_endians() {
    for endian in [None, Some(false), Some(true)] {
        let m = parse("s.ply", &sample_ply(endian)).unwrap_or_else(|e| panic!("{endian:?}: {e}"));
        assert_positions(&m.mesh, &unit_square_positions());
        assert_eq!(
            faces_of(&m.mesh),
            vec![vec![0, 1, 2, 3], vec![1, 2, 4]],
            "{endian:?}"
        );
    }
}

#[test]
fn ply_vertex_index_name_and_other_integer_types() {
    let mut b =
        b"ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n\
          property double z\nelement face 1\nproperty list uint ushort vertex_index\nend_header\n"
            .to_vec();
    for p in [[0.1, 0.2, 0.3], [1.0, 0.0, -0.0], [0.0, 1.0, 1e-300]] {
        for c in p {
            b.extend(f64::to_be_bytes(c));
        }
    }
    b.extend(3u32.to_be_bytes());
    for i in [2u16, 0, 1] {
        b.extend(i.to_be_bytes());
    }
    let m = parse("vi.PLY", &b).unwrap();
    assert_positions(
        &m.mesh,
        &[[0.1, 0.2, 0.3], [1.0, 0.0, -0.0], [0.0, 1.0, 1e-300]],
    );
    assert_eq!(faces_of(&m.mesh), vec![vec![2, 0, 1]]);
}

fn binary_triangle_ply(x1: f32, idx2: i32, degree: u8) -> Vec<u8> {
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
        property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n\
        end_header\n"
        .to_vec();
    for p in [[0.0, 0.0, 0.0], [x1, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        for c in p {
            b.extend(f32::to_le_bytes(c));
        }
    }
    b.push(degree);
    for i in [0, 1, idx2].iter().take(degree as usize) {
        b.extend(i.to_le_bytes());
    }
    b
}

/// Byte offset of the body of `binary_triangle_ply` (the header length).
fn body_offset(b: &[u8]) -> u64 {
    (b.windows(11).position(|w| w == b"end_header\n").unwrap() + 11) as u64
}

// ---------------------------------------------------------------- malformed input

#[test]
fn nan_and_inf_coordinates() {
    parse_error(
        "nan.off",
        b"OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
        Location::Line(4),
        "vertex 1 has a non-finite coordinate (NaN)",
    );
    parse_error(
        "inf.obj",
        b"v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n",
        Location::Line(2),
        "vertex 1 has a non-finite coordinate (inf)",
    );
    let b = binary_triangle_ply(f32::NAN, 2, 3);
    // Vertex 1's x is the 4th float of the body.
    parse_error(
        "nan.ply",
        &b,
        Location::Byte(body_offset(&b) + 12),
        "vertex 1 has a non-finite coordinate",
    );
}

#[test]
fn index_out_of_range() {
    parse_error(
        "oob.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n7\n",
        Location::Line(7),
        "face 0 refers to vertex 7, but the file has 3 vertices",
    );
    parse_error(
        "oob.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n",
        Location::Line(5),
        "vertex index 4 is out of range: the file has 3 vertices",
    );
    let b = binary_triangle_ply(1.0, 3, 3);
    parse_error(
        "oob.ply",
        &b,
        Location::Byte(body_offset(&b) + 36 + 1 + 8),
        "face 0 refers to vertex 3",
    );
    let b = binary_triangle_ply(1.0, -1, 3);
    parse_error(
        "neg.ply",
        &b,
        Location::Byte(body_offset(&b) + 45),
        "vertex -1",
    );
    parse_error(
        "neg.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
        Location::Line(6),
        "negative vertex index -1",
    );
}

#[test]
fn face_with_fewer_than_three_vertices() {
    parse_error(
        "two.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
        Location::Line(6),
        "face 0 has 2 vertices; a face needs at least 3",
    );
    parse_error(
        "two.obj",
        b"v 0 0 0\nv 1 0 0\nf 1 2\n",
        Location::Line(3),
        "face 0 has 2 vertices; a face needs at least 3",
    );
    let b = binary_triangle_ply(1.0, 2, 2);
    parse_error(
        "two.ply",
        &b,
        Location::Byte(body_offset(&b) + 36),
        "face 0 has 2 vertices; a face needs at least 3",
    );
}

#[test]
fn truncated_binary_ply() {
    let full = binary_triangle_ply(1.0, 2, 3);
    // Cut inside the last index: the size pre-check passes (lists may be short), the read fails.
    let cut = &full[..full.len() - 2];
    parse_error(
        "cut.ply",
        cut,
        Location::Byte(body_offset(&full) + 45),
        "unexpected end of file (truncated): a int needs 4 bytes, 2 left",
    );
    // Cut inside the vertex data: the header's counts cannot fit in what is left.
    let cut = &full[..body_offset(&full) as usize + 20];
    parse_error(
        "cut2.ply",
        cut,
        Location::Byte(cut.len() as u64),
        "truncated",
    );
    // Cut inside the header.
    parse_error("cut3.ply", &full[..30], Location::File, "no end_header");
}

#[test]
fn empty_files() {
    parse_error("e.off", b"", Location::File, "empty file");
    parse_error(
        "e.off",
        b"  \n # just a comment\n",
        Location::File,
        "empty file",
    );
    parse_error("e.obj", b"", Location::File, "empty file");
    parse_error("e.ply", b"", Location::File, "empty file");
}

#[test]
fn unknown_format() {
    let dir = temp_dir("unknown");
    let p = dir.join("mesh.stl");
    std::fs::write(&p, b"solid x\n").unwrap();
    let msg = read_mesh(&p).unwrap_err().to_string();
    assert!(
        msg.contains("mesh.stl") && msg.contains("unknown mesh format '.stl'"),
        "{msg}"
    );
    let p = dir.join("noext");
    std::fs::write(&p, b"OFF\n0 0 0\n").unwrap();
    let msg = read_mesh(&p).unwrap_err().to_string();
    assert!(
        msg.contains("noext") && msg.contains("no extension"),
        "{msg}"
    );
    // Extensions are case-insensitive.
    let p = dir.join("UPPER.OFF");
    std::fs::write(&p, b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
    assert_eq!(read_mesh(&p).unwrap().mesh.num_faces(), 1);
    // A PLY magic in an .off file is not silently accepted.
    parse_error(
        "p.off",
        b"ply\nformat ascii 1.0\n",
        Location::Line(1),
        "not an OFF file",
    );
    parse_error("o.ply", b"OFF\n", Location::Line(1), "not a PLY file");
}

#[test]
fn directory_instead_of_file_and_missing_file() {
    let dir = temp_dir("dir");
    let sub = dir.join("folder.obj");
    std::fs::create_dir(&sub).unwrap();
    let err = read_mesh(&sub).unwrap_err();
    let msg = err.to_string();
    assert!(
        matches!(
            err,
            Error::Parse {
                location: Location::File,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(
        msg.contains("folder.obj") && msg.contains("is a directory"),
        "{msg}"
    );
    let missing = dir.join("missing.off");
    let err = read_mesh(&missing).unwrap_err();
    assert!(matches!(err, Error::Io { .. }), "{err:?}");
    assert!(err.to_string().contains("missing.off"), "{err}");
}

#[test]
fn garbage_tokens() {
    parse_error(
        "g.off",
        b"OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
        Location::Line(4),
        "expected coordinate y of vertex 1, found 'zero'",
    );
    parse_error("g.off", b"OFF\n3 x 0\n", Location::Line(2), "face count");
    parse_error(
        "g.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n",
        Location::Line(6),
        "found '2.5'",
    );
    parse_error(
        "g.obj",
        b"v 0 0 0\nv 1 \xff\xfe 0\n",
        Location::Line(2),
        "expected the y coordinate of vertex 1",
    );
    let mut ply = sample_ply(None);
    let at = ply.windows(5).position(|w| w == b"0 0 0").unwrap();
    ply[at + 2] = b'q';
    parse_error(
        "g.ply",
        &ply,
        Location::Line(17),
        "expected a number, found 'q'",
    );
    parse_error(
        "h.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n",
        Location::Line(4),
        "unknown property type 'quaternion'",
    );
    parse_error(
        "f.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n\
          property uchar red\nend_header\n0 0 0 300\n",
        Location::Line(9),
        "300 does not fit the declared type uchar",
    );
}

#[test]
fn huge_counts_do_not_allocate_or_panic() {
    parse_error(
        "huge.off",
        b"OFF\n1000000000000000 1000000000000000 0\n0 0 0\n",
        Location::Line(3),
        "unexpected end of file: expected coordinate x of vertex 1",
    );
    parse_error(
        "huge.off",
        b"OFF\n0 1 0\n1000000000000000000 0 1 2\n",
        Location::Line(3),
        "unexpected end of file: expected index 3 of face 0",
    );
    let huge = b"ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\n\
          property double x\nproperty double y\nproperty double z\nend_header\n";
    // Reported where the data runs out: right after the header.
    parse_error(
        "huge.ply",
        huge,
        Location::Byte(huge.len() as u64),
        "truncated",
    );
    parse_error(
        "huge.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty double x\n\
          property double y\nproperty double z\nend_header\n0 0 0\n",
        Location::Line(8),
        "unexpected end of file (reading property 'x' of vertex 1)",
    );
    let over = b"ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\nend_header\n";
    parse_error("over.ply", over, Location::Line(3), "bad count");
}

// ---------------------------------------------------------------- writing

/// Coordinates that a lossy writer would change: non-terminating binary fractions, -0.0,
/// tiny, subnormal and huge magnitudes.
fn awkward_mesh() -> PolyMesh {
    let v = |x, y, z| Vec3::new(x, y, z);
    let positions = vec![
        v(0.1, 1.0 / 3.0, -0.0),
        v(std::f64::consts::PI, 1e-300, 5e-324),
        v(1e100, -2.5e-17, 123456789.12345679),
        v(0.30000000000000004, -9.999999999999999e99, 1e21),
        v(2.0f64.sqrt(), f64::EPSILON, -7.0),
    ];
    let mut faces = FaceList::new();
    faces.push(&[0, 1, 2, 3]);
    faces.push(&[3, 2, 4]);
    PolyMesh::new(positions, faces).unwrap()
}

#[test]
fn write_read_round_trip_is_bit_exact() {
    let dir = temp_dir("roundtrip");
    let mesh = awkward_mesh();
    for name in ["m.obj", "m.off", "m.ply", "m.OBJ"] {
        let path = dir.join(name);
        write_mesh(&path, &mesh).unwrap();
        let back = read_mesh(&path).unwrap();
        assert!(!back.one_based, "{name}");
        assert_eq!(faces_of(&back.mesh), faces_of(&mesh), "{name}");
        for (a, b) in mesh.positions.iter().zip(&back.mesh.positions) {
            for k in 0..3 {
                assert_eq!(
                    a[k].to_bits(),
                    b[k].to_bits(),
                    "{name}: {} vs {}",
                    a[k],
                    b[k]
                );
            }
        }
    }
    // The ASCII and big-endian PLY encodings round-trip too.
    for enc in [io::ply::Encoding::Ascii, io::ply::Encoding::BinaryBigEndian] {
        let bytes = io::ply::to_bytes_with_planarity(&mesh, enc);
        let back = parse("m.ply", &bytes).unwrap().mesh;
        let bits = |m: &PolyMesh| -> Vec<u64> {
            m.positions
                .iter()
                .flat_map(|p| p.iter().map(|c| c.to_bits()).collect::<Vec<_>>())
                .collect()
        };
        assert_eq!(bits(&back), bits(&mesh), "{enc:?}");
    }
}

#[test]
fn ply_stores_face_planarity() {
    // A non-planar quad (one corner lifted) and a triangle.
    let mesh = PolyMesh::from_faces(
        vec![
            Vec3::new(0., 0., 0.),
            Vec3::new(1., 0., 0.),
            Vec3::new(1., 1., 0.3),
            Vec3::new(0., 1., 0.),
            Vec3::new(2., 0., 0.),
        ],
        &[vec![0, 1, 2, 3], vec![1, 4, 2]],
    )
    .unwrap();
    let expected = polyaffine::quality::face_planarity(&mesh);
    assert!(expected[0] > 1.0 && expected[1] == 0.0, "{expected:?}");
    let text = io::ply::to_bytes_with_planarity(&mesh, io::ply::Encoding::Ascii);
    let text = String::from_utf8(text).unwrap();
    assert!(text.contains("property double planarity\nproperty float quality\nend_header\n"));
    // Face lines: "n i0 .. planarity quality".
    let face_lines: Vec<&str> = text.lines().rev().take(2).collect();
    let first_face: Vec<&str> = face_lines[1].split(' ').collect();
    assert_eq!(first_face[..5], ["4", "0", "1", "2", "3"]);
    assert_eq!(first_face[5].parse::<f64>().unwrap(), expected[0]);
    assert_eq!(first_face[6].parse::<f32>().unwrap(), expected[0] as f32);
    // The binary file the writer produces carries the same header.
    let dir = temp_dir("planarity");
    let path = dir.join("p.ply");
    write_mesh(&path, &mesh).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let header = String::from_utf8_lossy(&bytes[..body_offset(&bytes) as usize]);
    assert!(
        header.contains("format binary_little_endian 1.0"),
        "{header}"
    );
    assert!(header.contains("property double planarity"), "{header}");
    // Body: 5 vertices × 24 bytes, then face 0: count (1) + 4 × 4 indices, then the double.
    let at = body_offset(&bytes) as usize + 5 * 24 + 1 + 16;
    let stored = f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
    assert_eq!(stored, expected[0]);
}

#[test]
fn atomic_write_leaves_no_temporary_file() {
    let dir = temp_dir("atomic");
    let mesh = awkward_mesh();
    let path = dir.join("out.off");
    write_mesh(&path, &mesh).unwrap();
    // Overwriting an existing file also goes through a temporary and a rename.
    write_mesh(&path, &mesh).unwrap();
    let names = |d: &Path| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(&dir), vec!["out.off".to_string()]);

    // Failure: the destination is a directory, so the rename fails; the temporary must go.
    let blocker = dir.join("blocked.obj");
    std::fs::create_dir(&blocker).unwrap();
    let err = write_mesh(&blocker, &mesh).unwrap_err();
    assert!(err.to_string().contains("blocked.obj"), "{err}");
    assert_eq!(
        names(&dir),
        vec!["blocked.obj".to_string(), "out.off".to_string()]
    );
    assert!(names(&blocker).is_empty());

    // Failure: the directory does not exist; nothing is created.
    let err = write_mesh(&dir.join("nope").join("x.ply"), &mesh).unwrap_err();
    assert!(matches!(err, Error::Io { .. }), "{err:?}");
    assert!(!dir.join("nope").exists());

    // Unknown extension: refused before anything is written.
    assert!(write_mesh(&dir.join("x.stl"), &mesh).is_err());
    assert_eq!(
        names(&dir),
        vec!["blocked.obj".to_string(), "out.off".to_string()]
    );
}

#[test]
fn write_ply_with_custom_face_scalars_validates_lengths() {
    let dir = temp_dir("scalars");
    let mesh = awkward_mesh();
    let ok = [io::ply::FaceScalar {
        name: "area",
        values: &[1.0, 2.0],
        single_precision: false,
    }];
    io::write_ply_with_face_scalars(&dir.join("a.ply"), &mesh, &ok).unwrap();
    assert_eq!(read_mesh(&dir.join("a.ply")).unwrap().mesh.num_faces(), 2);
    let short = [io::ply::FaceScalar {
        name: "area",
        values: &[1.0],
        single_precision: false,
    }];
    let err = io::write_ply_with_face_scalars(&dir.join("b.ply"), &mesh, &short).unwrap_err();
    assert!(err.to_string().contains("1 values for 2 faces"), "{err}");
    assert!(!dir.join("b.ply").exists());
}

/// One regular n-gon in the plane z = 0.
fn ngon(n: usize) -> PolyMesh {
    let positions = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            Vec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    let mut faces = FaceList::new();
    faces.push(&(0..n).collect::<Vec<_>>());
    PolyMesh::new(positions, faces).unwrap()
}

#[test]
fn ply_face_count_is_uchar_up_to_255_corners_and_uint_beyond() {
    // `io::ply::to_bytes`' doc: the count type is uchar when every face has at most 255
    // vertices, else uint, and both read back to the same face.
    for (n, count_ty) in [(255, "uchar"), (256, "uint")] {
        let mesh = ngon(n);
        for enc in [
            io::ply::Encoding::Ascii,
            io::ply::Encoding::BinaryLittleEndian,
        ] {
            let bytes = io::ply::to_bytes(&mesh, &[], enc).unwrap();
            let header = String::from_utf8_lossy(&bytes[..bytes.len().min(400)]).to_string();
            let expected = format!("property list {count_ty} int vertex_indices");
            assert!(header.contains(&expected), "{n}-gon, {enc:?}: {header}");
            let back = parse("m.ply", &bytes).unwrap().mesh;
            assert_eq!(faces_of(&back), faces_of(&mesh), "{n}-gon, {enc:?}");
        }
    }
}

#[test]
fn obj_face_may_refer_forward_and_off_variants_with_texture_and_colour_parse() {
    // obj.rs: positive indices may refer to vertices defined later in the file.
    let m = parse("fwd.obj", b"f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
    assert_eq!(faces_of(&m.mesh), vec![vec![0, 1, 2]]);
    assert_positions(&m.mesh, &[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]]);
    // off.rs: STOFF (2 texture values per vertex) and CNOFF / NCOFF (normal, then a colour
    // that ends the vertex's line) read the same triangle.
    let variants: [&[u8]; 3] = [
        b"STOFF\n3 1 0\n0 0 0 0.5 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n",
        b"CNOFF\n3 1 0\n0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 0 255 0\n0 1 0 0 0 1 0 0 255\n3 0 1 2\n",
        b"NCOFF\n3 1 0\n0 0 0 0 0 1 1 0 0 1\n1 0 0 0 0 1 0 1 0 1\n0 1 0 0 0 1 0 0 1 1\n3 0 1 2\n",
    ];
    for bytes in variants {
        let name = String::from_utf8_lossy(&bytes[..5]).to_string();
        let m = parse("v.off", bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_positions(&m.mesh, &[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]]);
        assert_eq!(faces_of(&m.mesh), vec![vec![0, 1, 2]], "{name}");
    }
}
