//! `polyaffine generate`: each kind writes a mesh that reads back exactly planar with the
//! requested counts; `--faces` reaches its target; bad parameters exit 2 with a message
//! and leave no file.

use polyaffine::quality::face_planarity;
use polyaffine::{PolyMesh, Topology};
use std::path::PathBuf;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
}

/// A fresh path in Cargo's per-target scratch directory.
fn out_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_generate");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    let _ = std::fs::remove_file(&p);
    p
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run polyaffine")
}

fn generate(args: &[&str], file: &str) -> (PolyMesh, String) {
    let path = out_path(file);
    let mut all: Vec<&str> = vec!["generate"];
    all.extend_from_slice(args);
    let p = path.to_str().unwrap();
    all.extend_from_slice(&["-o", p]);
    let out = run(&all);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{args:?} failed: {stderr}");
    let mesh = polyaffine::io::read_mesh(&path).unwrap().mesh;
    let max = face_planarity(&mesh).into_iter().fold(0.0, f64::max);
    assert!(
        max <= 1e-10,
        "{args:?}: planarity {max:e} % after write and read"
    );
    // The human line is on stderr (stdout carries only --json).
    assert!(out.stdout.is_empty());
    (mesh, String::from_utf8_lossy(&out.stderr).to_string())
}

fn topo(mesh: &PolyMesh) -> Topology {
    Topology::new(mesh.faces(), mesh.num_vertices())
}

#[test]
fn every_kind_writes_an_exactly_planar_mesh() {
    let (m, stdout) = generate(&["translational", "--nx", "40", "--ny", "30"], "grid.obj");
    assert_eq!((m.num_vertices(), m.num_faces()), (41 * 31, 1200));
    assert!(stdout.contains("1200 faces"), "{stdout}");

    let (m, _) = generate(
        &[
            "translational",
            "--nx",
            "8",
            "--ny",
            "6",
            "--a",
            "-0.5",
            "--grading",
            "-2",
        ],
        "graded.off",
    );
    assert_eq!(m.num_faces(), 48);

    let (m, _) = generate(
        &["revolution", "--rings", "10", "--segments", "24"],
        "vase.ply",
    );
    assert_eq!((m.num_vertices(), m.num_faces()), (11 * 24, 240));
    assert_eq!(topo(&m).boundary_loops.len(), 2);

    let (m, _) = generate(
        &[
            "revolution",
            "--profile",
            "0,0 1,0.5 1.2,1.5",
            "--segments",
            "16",
        ],
        "cup.obj",
    );
    assert_eq!((m.num_vertices(), m.num_faces()), (1 + 2 * 16, 32));
    assert_eq!(topo(&m).euler_characteristic(), 1);

    let (m, _) = generate(
        &[
            "revolution",
            "--profile",
            "2,0 3,0 2.5,1",
            "--closed",
            "--segments",
            "12",
        ],
        "prism_torus.obj",
    );
    assert_eq!(m.num_faces(), 36);
    assert_eq!(topo(&m).euler_characteristic(), 0);

    let (m, _) = generate(
        &["torus", "--segments", "20", "--minor-segments", "10"],
        "torus.obj",
    );
    let t = topo(&m);
    assert_eq!(
        (m.num_faces(), t.boundary_loops.len(), t.genus(m.faces())),
        (200, 0, 1)
    );

    let (m, _) = generate(&["planar-hex", "--nx", "9", "--ny", "7"], "hex.obj");
    assert_eq!(m.num_faces(), 63);
    assert!((0..m.num_faces()).all(|f| m.faces().degree(f) == 6));

    let (m, _) = generate(
        &[
            "planar-hex",
            "--nx",
            "5",
            "--ny",
            "5",
            "--surface",
            "sphere",
            "--radius",
            "2",
        ],
        "hex_sphere.ply",
    );
    assert_eq!(m.num_faces(), 25);

    let (m, _) = generate(&["mixed", "--rings", "6", "--segments", "10"], "dome.obj");
    assert_eq!((m.num_vertices(), m.num_faces()), (61, 60));
    let (m, _) = generate(
        &["mixed", "--rings", "6", "--segments", "10", "--closed"],
        "sph.obj",
    );
    assert_eq!((m.num_vertices(), m.num_faces()), (52, 60));
    assert_eq!(topo(&m).euler_characteristic(), 2);

    let (m, _) = generate(&["polygon-mix", "--nx", "4", "--ny", "3"], "mix.obj");
    assert_eq!(m.num_faces(), 2 * 12 + 4 + 3 - 3);
    let (m, _) = generate(&["polygon-mix", "--flat"], "mix_flat.off");
    assert!(m.positions.iter().all(|p| p.z == 0.0));
}

#[test]
fn faces_target_reaches_one_hundred_thousand() {
    for kind in ["translational", "planar-hex", "mixed"] {
        let (m, _) = generate(&[kind, "--faces", "100000"], &format!("{kind}_100k.ply"));
        assert!(m.num_faces() >= 100_000, "{kind}: {}", m.num_faces());
        assert!(m.num_faces() <= 105_000, "{kind}: {}", m.num_faces());
    }
}

#[test]
fn bad_parameters_exit_2_without_output() {
    for (args, needle) in [
        (vec!["translational", "--nx", "0"], "nx"),
        (vec!["translational", "--size-x", "-1"], "size_x"),
        (vec!["translational", "--a", "NaN"], "a must be"),
        (vec!["torus", "--minor-radius", "5"], "minor_radius"),
        (vec!["revolution", "--segments", "2"], "segments"),
        (vec!["revolution", "--profile", "1,0 x,1"], "--profile"),
        (vec!["revolution", "--profile", "1,0 1,0"], "coincide"),
        (
            vec!["planar-hex", "--surface", "sphere", "--radius", "0.1"],
            "hemisphere",
        ),
        (vec!["mixed", "--rings", "1"], "rings"),
        (vec!["polygon-mix", "--edge", "0"], "edge"),
        (vec!["translational", "--faces", "0"], "--faces"),
        (vec!["translational", "--faces", "100000000000"], "limit"),
    ] {
        let path = out_path("never_written.obj");
        let mut all = vec!["generate"];
        all.extend_from_slice(&args);
        all.extend_from_slice(&["-o", path.to_str().unwrap()]);
        let out = run(&all);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(needle),
            "{args:?}: message {stderr:?} lacks {needle:?}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(!path.exists(), "{args:?} left an output file");
    }
    // Unknown output format: refused before anything is written.
    let path = out_path("grid.xyz");
    let out = run(&["generate", "translational", "-o", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!path.exists());
    // Conflicting size and target.
    let out = run(&[
        "generate",
        "translational",
        "--nx",
        "3",
        "--faces",
        "10",
        "-o",
        "x.obj",
    ]);
    assert!(!out.status.success());
}
