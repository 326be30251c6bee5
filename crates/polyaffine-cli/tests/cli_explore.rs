//! `polyaffine explore`: the three forms and the error contract (exit 2, nothing written).

use polyaffine::generate::TranslationalParams;
use polyaffine::quality::face_planarity;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "polyaffine-cli-explore-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn grid_mesh(dir: &Path) -> PathBuf {
    let m = TranslationalParams {
        nx: 8,
        ny: 6,
        ..Default::default()
    }
    .build()
    .unwrap();
    let p = dir.join("grid.obj");
    polyaffine::io::write_mesh(&p, &m).unwrap();
    p
}

fn max_planarity(p: &Path) -> f64 {
    let m = polyaffine::io::read_mesh(p).unwrap().mesh;
    face_planarity(&m).into_iter().fold(0.0, f64::max)
}

#[test]
fn modes_json_and_mode_meshes() {
    let d = tmp("modes");
    let mesh = grid_mesh(&d);
    let out = d.join("out");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .args(["--energy", "similarity=1,dirichlet=1", "--modes", "4", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("modes.json")).unwrap()).unwrap();
    assert_eq!(json["dimension"], 8 + 6 + 1);
    assert_eq!(json["appendix_b_bound"], 8 + 6 + 1);
    assert_eq!(json["trivial_modes"], 12);
    assert_eq!(json["eigenvalues"].as_array().unwrap().len(), 4);
    for k in ["null_space", "hessian", "eigen", "total"] {
        assert!(json["stages_ms"][k].as_f64().unwrap() >= 0.0);
    }
    // docs/shape_space.md: amplitudes are relative to the bbox diagonal (a mode's largest
    // vertex displacement is amplitude × diagonal; the default amplitude is 0.05).
    let rest = polyaffine::io::read_mesh(&mesh).unwrap().mesh;
    let diag = polyaffine::quality::bounding_box_diagonal(&rest.positions);
    for i in 0..4 {
        for s in ["minus", "plus"] {
            let p = out.join(format!("mode_{i}_{s}.obj"));
            assert!(max_planarity(&p) < 1e-8);
            let m = polyaffine::io::read_mesh(&p).unwrap().mesh;
            let moved = m
                .positions
                .iter()
                .zip(&rest.positions)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            assert!((moved / diag - 0.05).abs() <= 1e-9, "mode {i} {s}: {moved}");
        }
    }
}

#[test]
fn one_point_of_a_plane() {
    let d = tmp("at");
    let mesh = grid_mesh(&d);
    let out = d.join("p.obj");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .args(["--pair", "0,1", "--at", "-0.5,2", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    assert!(max_planarity(&out) < 1e-8);
    let a = polyaffine::io::read_mesh(&out).unwrap().mesh;
    let b = polyaffine::io::read_mesh(&mesh).unwrap().mesh;
    assert!(a.same_connectivity(&b));
    assert_ne!(a.positions, b.positions);
}

#[test]
fn grid_of_a_plane() {
    let d = tmp("grid");
    let mesh = grid_mesh(&d);
    let out = d.join("g");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .args(["--pair", "0,2", "--grid", "5", "--amplitude", "0.2", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    for r in 0..5 {
        for c in 0..5 {
            assert!(max_planarity(&out.join(format!("grid_{r}_{c}.obj"))) < 1e-8);
        }
    }
    assert!(out.join("grid.json").exists());
    // The grid spans the plane: its centre is the mesh itself, its corners are not.
    let read = |name: &str| polyaffine::io::read_mesh(&out.join(name)).unwrap().mesh;
    let rest = polyaffine::io::read_mesh(&mesh).unwrap().mesh;
    let diag = polyaffine::quality::bounding_box_diagonal(&rest.positions);
    let dist = |a: &polyaffine::PolyMesh| {
        a.positions
            .iter()
            .zip(&rest.positions)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max)
            / diag
    };
    assert!(dist(&read("grid_2_2.obj")) <= 1e-12);
    for corner in [
        "grid_0_0.obj",
        "grid_0_4.obj",
        "grid_4_0.obj",
        "grid_4_4.obj",
    ] {
        assert!(dist(&read(corner)) > 1e-2, "{corner}");
    }
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let d = tmp("bad");
    let mesh = grid_mesh(&d);
    let missing = d.join("missing.obj");
    let cases: Vec<Vec<String>> = vec![
        vec![
            missing.display().to_string(),
            "-o".into(),
            d.join("o1").display().to_string(),
        ],
        vec![
            mesh.display().to_string(),
            "--energy".into(),
            "bogus=1".into(),
            "-o".into(),
            d.join("o2").display().to_string(),
        ],
        vec![
            mesh.display().to_string(),
            "--modes".into(),
            "2".into(),
            "--pair".into(),
            "0,5".into(),
            "--at".into(),
            "1,1".into(),
            "-o".into(),
            d.join("o3.obj").display().to_string(),
        ],
        vec![
            mesh.display().to_string(),
            "--tol".into(),
            "-1".into(),
            "-o".into(),
            d.join("o4").display().to_string(),
        ],
        vec![
            mesh.display().to_string(),
            "--pair".into(),
            "0,1".into(),
            "--at".into(),
            "0,0".into(),
            "-o".into(),
            mesh.display().to_string(),
        ],
    ];
    let before = std::fs::read(&mesh).unwrap();
    for (i, args) in cases.iter().enumerate() {
        let st = bin().arg("explore").args(args).output().unwrap();
        assert_eq!(
            st.status.code(),
            Some(2),
            "case {i}: {}",
            String::from_utf8_lossy(&st.stderr)
        );
        assert!(!String::from_utf8_lossy(&st.stderr).is_empty());
    }
    for o in ["o1", "o2", "o3.obj", "o4"] {
        assert!(!d.join(o).exists(), "{o} was written");
    }
    assert_eq!(
        std::fs::read(&mesh).unwrap(),
        before,
        "the input was overwritten"
    );
}

#[test]
fn no_modes_says_why_and_what_to_try() {
    // Planar hexagons: only the global affine maps (4 per coordinate, App. B), all
    // filtered by the default --trivial affine.
    let d = tmp("nomodes");
    let m = polyaffine::generate::PlanarHexParams::default()
        .build()
        .unwrap();
    let mesh = d.join("hex.obj");
    polyaffine::io::write_mesh(&mesh, &m).unwrap();
    let out = d.join("out");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(st.status.success());
    let stderr = String::from_utf8_lossy(&st.stderr);
    assert!(stderr.contains("no non-trivial modes"), "{stderr}");
    assert!(stderr.contains("--trivial similarity"), "{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("modes.json")).unwrap()).unwrap();
    assert_eq!(json["dimension"], 4);
    assert_eq!(json["eigenvalues"].as_array().unwrap().len(), 0);
    assert!(
        json["note"]
            .as_str()
            .unwrap()
            .contains("--trivial similarity")
    );
    // With the advice followed there are modes, and no note.
    let out2 = d.join("out2");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .args(["--trivial", "similarity", "-o"])
        .arg(&out2)
        .output()
        .unwrap();
    assert!(st.status.success());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out2.join("modes.json")).unwrap()).unwrap();
    assert_eq!(json["eigenvalues"].as_array().unwrap().len(), 5);
    assert!(json.get("note").is_none());
}

#[test]
fn origin_recentres_at_a_given_mesh() {
    let d = tmp("origin");
    let mesh = grid_mesh(&d);
    let first = d.join("first");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .arg("-o")
        .arg(&first)
        .output()
        .unwrap();
    assert!(st.status.success());
    let point = first.join("mode_0_plus.obj");
    let out = d.join("second");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .arg("--origin")
        .arg(&point)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let a: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(first.join("modes.json")).unwrap()).unwrap();
    let b: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("modes.json")).unwrap()).unwrap();
    // The point is in the space (distance: the OBJ round trip's round-off), and the
    // Hessian there differs from the one at the rest mesh.
    assert!(b["origin_distance"].as_f64().unwrap() < 1e-9, "{b}");
    assert_ne!(a["eigenvalues"], b["eigenvalues"]);
    // The modes are displacements about the new origin: mode meshes stay planar.
    assert!(max_planarity(&out.join("mode_0_plus.obj")) < 1e-8);
    // A mesh of another connectivity: exit 2, nothing written.
    let other = d.join("other.obj");
    let m = TranslationalParams {
        nx: 3,
        ny: 3,
        ..Default::default()
    }
    .build()
    .unwrap();
    polyaffine::io::write_mesh(&other, &m).unwrap();
    let bad = d.join("bad");
    let st = bin()
        .arg("explore")
        .arg(&mesh)
        .arg("--origin")
        .arg(&other)
        .arg("-o")
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(st.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&st.stderr).contains("--origin"));
    assert!(!bad.exists());
}
