//! Runs the `polyaffine` binary: `info --json` on a small mesh, and malformed input giving
//! exit code 2 with a located message on stderr (no panic).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli-info")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .output()
        .unwrap()
}

/// A unit cube (8 vertices, 6 quads, closed), one face wound the wrong way, one unused
/// vertex (the first, so the largest index still equals V and 1-based indexing is
/// detectable), written with 1-based OFF indices and a record wrapped over two lines.
const CUBE_OFF: &str = "OFF\n9 6 0\n\
    5 5 5\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n\
    4 2 5 4 3\n4 9 8 7 6\n4 2 3\n 7 6\n4 3 4 8 7\n4 4 5 9 8\n4 5 2 6 9\n";

#[test]
fn info_json_reports_the_contract_keys() {
    let dir = temp_dir("json");
    let path = dir.join("cube.off");
    std::fs::write(&path, CUBE_OFF).unwrap();
    let out = run(&["info".as_ref(), path.as_os_str(), "--json".as_ref()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let expect = serde_json::json!({
        "vertices": 9, "faces": 6, "edges": 12, "boundary_loops": 0, "components": 1,
        "euler_characteristic": 2, "genus": 0, "face_degrees": {"4": 6},
        "non_manifold_edges": 0, "unused_vertices": 1, "one_based": true,
        // 3F + V - 2E = 18 + 8 - 24.
        "appendix_b_bound": 2,
    });
    for (k, want) in expect.as_object().unwrap() {
        assert_eq!(&v[k], want, "key {k}");
    }
    // Face 1 (the top, "8 7 6 5") is wound inwards while the other five faces are wound
    // outwards, so its four edges disagree.
    assert_eq!(v["inconsistent_edges"], 4);
    let p = &v["planarity"];
    assert_eq!(
        (p["max"].as_f64(), p["mean"].as_f64()),
        (Some(0.0), Some(0.0))
    );
    assert_eq!(
        (p["p95"].as_f64(), p["over_1_percent"].as_u64()),
        (Some(0.0), Some(0))
    );

    // Human-readable output names the file and the key figures.
    let out = run(&["info".as_ref(), path.as_os_str()]);
    assert!(out.status.success());
    assert!(out.stdout.is_empty(), "the human report is on stderr");
    let text = String::from_utf8(out.stderr).unwrap();
    assert!(
        text.contains("cube.off") && text.contains("1-based"),
        "{text}"
    );
    assert!(text.contains("4 inconsistently oriented edges"), "{text}");
}

#[test]
fn info_weld_merges_duplicate_positions() {
    // Two triangles sharing an edge, written as a soup (6 vertices, 2 of them duplicated
    // up to 1e-9).
    let dir = temp_dir("weld");
    let path = dir.join("soup.obj");
    std::fs::write(
        &path,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 1e-9\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 4 5 6\n",
    )
    .unwrap();
    let info = |extra: &[&str]| -> serde_json::Value {
        let mut args: Vec<&std::ffi::OsStr> =
            vec!["info".as_ref(), path.as_os_str(), "--json".as_ref()];
        args.extend(extra.iter().map(std::ffi::OsStr::new));
        let out = run(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let raw = info(&[]);
    assert_eq!(
        (raw["vertices"].as_u64(), raw["components"].as_u64()),
        (Some(6), Some(2))
    );
    let welded = info(&["--weld", "1e-6"]);
    assert_eq!(welded["vertices"], 4);
    assert_eq!(welded["edges"], 5);
    assert_eq!(welded["components"], 1);
    assert_eq!(welded["boundary_loops"], 1);
    assert_eq!(welded["weld"]["vertices_before"], 6);
    // Below the gap only the exact duplicate merges.
    assert_eq!(info(&["--weld", "1e-12"])["vertices"], 5);
}

/// Runs `info` on `path` and checks the failure contract: exit code 2, one message on
/// stderr naming the file and containing `needle`, no panic, nothing on stdout.
fn assert_fails(path: &Path, needle: &str) {
    let out = run(&["info".as_ref(), path.as_os_str(), "--json".as_ref()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}: {stderr}", path.display());
    assert!(!stderr.contains("panicked"), "{stderr}");
    let name = path.file_name().unwrap().to_string_lossy();
    assert!(
        stderr.contains(&*name),
        "stderr should name the file: {stderr}"
    );
    assert!(
        stderr.contains(needle),
        "stderr should contain '{needle}': {stderr}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn malformed_input_exits_2_with_a_located_message() {
    let dir = temp_dir("bad");
    let cases: &[(&str, &[u8], &str)] = &[
        (
            "nan.off",
            b"OFF\n3 1 0\n0 0 0\n0 nan 0\n0 1 0\n3 0 1 2\n",
            "line 4: vertex 1 has a non-finite coordinate",
        ),
        (
            "inf.obj",
            b"v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n",
            "line 2: vertex 1 has a non-finite coordinate",
        ),
        (
            "range.obj",
            b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
            "line 4: vertex index 9 is out of range",
        ),
        (
            "range.off",
            b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
            "line 6: face 0 refers to vertex 5",
        ),
        (
            "short.off",
            b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
            "line 6: face 0 has 2 vertices",
        ),
        ("empty.ply", b"", "empty file"),
        ("empty.obj", b"\n\n", "empty file"),
        (
            "garbage.off",
            b"OFF\n3 1 0\n0 0 0\n1 0 0\nzero 1 0\n3 0 1 2\n",
            "line 5: expected coordinate x of vertex 2, found 'zero'",
        ),
        ("mesh.stl", b"solid\n", "unknown mesh format"),
    ];
    for (name, bytes, needle) in cases {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        assert_fails(&path, needle);
    }
    // A binary PLY cut short inside its face data.
    let mut ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
        property float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\n\
        end_header\n"
        .to_vec();
    let body = ply.len();
    ply.extend(std::iter::repeat_n(0u8, 36));
    ply.push(3);
    ply.extend(0u32.to_le_bytes());
    ply.extend(1u32.to_le_bytes());
    let path = dir.join("cut.ply");
    std::fs::write(&path, &ply).unwrap();
    assert_fails(
        &path,
        &format!("byte {}: unexpected end of file (truncated)", body + 45),
    );
    // A directory, and a file that does not exist.
    let sub = dir.join("folder.off");
    std::fs::create_dir_all(&sub).unwrap();
    assert_fails(&sub, "is a directory");
    assert_fails(&dir.join("missing.obj"), "missing.obj");
}

#[test]
fn bad_weld_tolerance_exits_2() {
    let dir = temp_dir("tol");
    let path = dir.join("cube.off");
    std::fs::write(&path, CUBE_OFF).unwrap();
    let out = run(&["info".as_ref(), path.as_os_str(), "--weld=-1".as_ref()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--weld needs a finite, non-negative fraction of the diagonal"),
        "{stderr}"
    );
}

/// `info` lists every boundary loop: in JSON with its vertices, in text without them.
#[test]
fn info_lists_the_boundary_loops() {
    let mesh =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../polyaffine/tests/data/six_planarized.obj");
    let out = run(&["info".as_ref(), mesh.as_os_str(), "--json".as_ref()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let loops = v["loops"].as_array().unwrap();
    assert_eq!(loops.len(), 2);
    for (k, l) in loops.iter().enumerate() {
        assert_eq!(l["index"], k);
        let keys: Vec<&str> = l.as_object().unwrap().keys().map(|s| s.as_str()).collect();
        for key in [
            "index",
            "vertex_count",
            "length",
            "centroid",
            "bbox",
            "vertices",
        ] {
            assert!(keys.contains(&key), "loop {k} lacks {key}: {keys:?}");
        }
        assert_eq!(l["vertices"].as_array().unwrap().len(), l["vertex_count"]);
        assert_eq!(l["bbox"]["min"].as_array().unwrap().len(), 3);
        assert_eq!(l["bbox"]["max"].as_array().unwrap().len(), 3);
    }
    assert_eq!(
        (
            loops[0]["vertex_count"].as_u64(),
            loops[1]["vertex_count"].as_u64()
        ),
        (Some(96), Some(32))
    );

    let out = run(&["info".as_ref(), mesh.as_os_str()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("boundary loop "))
        .collect();
    assert_eq!(lines.len(), 2, "{text}");
    assert!(
        lines[0].contains("boundary loop 0: 96 vertices, length 119"),
        "{}",
        lines[0]
    );
    assert!(
        lines[1].contains("boundary loop 1: 32 vertices, length 19.3"),
        "{}",
        lines[1]
    );
    // No vertex lists in the text output.
    assert!(text.len() < 2000, "{text}");
}

/// Issue 12 §6 acceptance, end to end: the planar hexagon whose window (0,0) (1,0) (2,1)
/// (3,1) has parallel diagonals reads 0 % in `info`, and `planarize` leaves it untouched.
#[test]
fn the_planar_hexagon_with_parallel_window_diagonals_reads_zero() {
    let dir = temp_dir("hexagon");
    let path = dir.join("hexagon.obj");
    std::fs::write(
        &path,
        "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 3 1 0\nv 2 3 0\nv -1 2 0\nf 1 2 3 4 5 6\n",
    )
    .unwrap();
    let out = run(&["info".as_ref(), path.as_os_str(), "--json".as_ref()]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["planarity"]["max"], 0.0, "{}", v["planarity"]);
    let (planar, report) = (dir.join("planar.obj"), dir.join("r.json"));
    let out = run(&[
        "planarize".as_ref(),
        path.as_os_str(),
        "-o".as_ref(),
        planar.as_os_str(),
        "--report".as_ref(),
        report.as_os_str(),
    ]);
    assert!(out.status.success());
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(r["iterations"], 0, "{r}");
    assert_eq!(r["input_planarity"]["max"], 0.0);
    assert_eq!(r["converged"], true);
}
