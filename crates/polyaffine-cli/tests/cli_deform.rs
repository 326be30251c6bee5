//! Runs `polyaffine deform`: the report contract, `--planarize`, and bad setups giving exit
//! code 2 with a clear message and no output file.

mod common;

use common::{p, run};
use std::path::{Path, PathBuf};

fn temp_dir(name: &str) -> PathBuf {
    common::temp_dir("cli-deform", name)
}

/// A generated planar-hexagon mesh and a PQ grid written into `dir`.
fn meshes(dir: &Path) -> (PathBuf, PathBuf) {
    let hex = dir.join("hex.obj");
    let grid = dir.join("grid.off");
    for (kind, path, extra) in [
        ("planar-hex", &hex, ["--nx", "6", "--ny", "6"]),
        ("translational", &grid, ["--nx", "8", "--ny", "6"]),
    ] {
        let mut args: Vec<&Path> = vec![p("generate"), p(kind)];
        args.extend(extra.iter().map(|s| p(s)));
        args.extend([p("-o"), path.as_path()]);
        let out = run(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    (hex, grid)
}

const BEND: &str = r#"{"roi":"all","relative":true,"handles":[
    {"box":{"min":[0,0,0],"max":[0.2,1,1]}},
    {"box":{"min":[0.8,0,0],"max":[1,1,1]},"rotate":{"axis":[0,1,0],"degrees":40}}]}"#;

#[test]
fn report_contract_and_planarize() {
    let dir = temp_dir("report");
    let (hex, _) = meshes(&dir);
    let setup = dir.join("bend.json");
    std::fs::write(&setup, BEND).unwrap();
    let out_mesh = dir.join("out.ply");
    let report = dir.join("report.json");
    let out = run(&[
        p("deform"),
        &hex,
        p("--setup"),
        &setup,
        p("--space"),
        p("affine"),
        p("--planarize"),
        p("-o"),
        &out_mesh,
        p("--report"),
        &report,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    for key in [
        "iterations",
        "converged",
        "energy",
        "rigidity_error",
        "input_planarity",
        "output_planarity",
        "max_constraint_error",
        "max_handle_error",
        "timings_ms",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    for key in ["setup", "factorize", "per_iteration", "total"] {
        assert!(r["timings_ms"][key].as_f64().is_some(), "timings_ms.{key}");
    }
    for key in [
        "local_ms",
        "rhs_ms",
        "solve_ms",
        "refine_ms",
        "anderson_ms",
        "refine_steps",
    ] {
        assert!(r["profile"][key].as_f64().is_some(), "profile.{key}");
    }
    assert!(r["profile"]["factor_nnz"].as_u64().unwrap() > 0);
    // Pure hexagons are affinely rigid: the bend is met in least squares, and planarize
    // then makes every face exact.
    assert!(r["output_planarity"]["max"].as_f64().unwrap() > 1e-3);
    assert!(r["planarize"]["converged"].as_bool().unwrap());
    assert!(r["planarize"]["output_planarity"]["max"].as_f64().unwrap() <= 1e-8);
    // README: the planarize step keeps the handles where the edit put them. Compared with
    // the same edit without --planarize, on the written meshes (PLY keeps doubles exactly).
    let plain_mesh = dir.join("plain.ply");
    let plain = run(&[
        p("deform"),
        &hex,
        p("--setup"),
        &setup,
        p("--space"),
        p("affine"),
        p("-o"),
        &plain_mesh,
    ]);
    assert!(plain.status.success());
    let rest = polyaffine::io::read_mesh(&hex).unwrap().mesh;
    let edited = polyaffine::io::read_mesh(&plain_mesh).unwrap().mesh;
    let planarized = polyaffine::io::read_mesh(&out_mesh).unwrap().mesh;
    let (lo, hi) = polyaffine::quality::bounding_box(&rest.positions);
    let fx = |v: usize| (rest.positions[v].x - lo.x) / (hi.x - lo.x);
    let handles: Vec<usize> = (0..rest.num_vertices())
        .filter(|&v| fx(v) <= 0.2 || fx(v) >= 0.8)
        .collect();
    assert!(handles.len() > 10);
    for &v in &handles {
        assert_eq!(
            planarized.positions[v], edited.positions[v],
            "handle vertex {v}"
        );
    }
    // The held slab is where it was, to the round-off of deform's unit-diagonal scaling.
    let diag = (hi - lo).norm();
    for v in (0..rest.num_vertices()).filter(|&v| fx(v) <= 0.2) {
        let moved = (planarized.positions[v] - rest.positions[v]).norm();
        assert!(moved <= 1e-15 * diag, "held vertex {v} moved by {moved:e}");
    }
    let measured = polyaffine::quality::PlanaritySummary::of_mesh(&planarized).max;
    assert!(measured <= 1e-8, "{measured} %");
}

/// The default `--space auto` on an edit the affine space meets only in least squares:
/// the planar space, with the reason, exact planarity and exact handles in the report.
#[test]
fn space_auto_solves_in_the_planar_space_and_says_why() {
    let dir = temp_dir("space");
    let (hex, _) = meshes(&dir);
    let setup = dir.join("bend.json");
    std::fs::write(&setup, BEND).unwrap();
    let out_mesh = dir.join("out.obj");
    let report = dir.join("report.json");
    let out = run(&[
        p("deform"),
        &hex,
        p("--setup"),
        &setup,
        p("-o"),
        &out_mesh,
        p("--report"),
        &report,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let s = &r["space"];
    assert_eq!(s["used"], "planar", "{s}");
    assert!(
        s["reason"]
            .as_str()
            .unwrap()
            .contains("leave the affine space"),
        "{s}"
    );
    assert!(s["planarity"]["max"].as_f64().unwrap() <= 1e-8, "{s}");
    assert!(
        r["output_planarity"]["max"].as_f64().unwrap() <= 1e-8,
        "{r}"
    );
    assert_eq!(s["max_handle_error"].as_f64().unwrap(), 0.0);
    assert!(s["stationarity_residual"].as_f64().unwrap().is_finite());
    // (The energy may exceed the affine result's: that one is not planar, so it is not a
    // candidate of the planar problem; tests/planar_space.rs compares with it made planar.)
    assert!(s["energy"].as_f64().unwrap().is_finite());
    for key in [
        "held_faces",
        "held_face_list",
        "mean_edge_strain",
        "max_edge_strain",
    ] {
        assert!(s.get(key).is_some(), "missing space.{key}");
    }
    // The written mesh is planar everywhere (this input is planar, held faces included).
    let mesh = polyaffine::io::read_mesh(&out_mesh).unwrap().mesh;
    assert!(polyaffine::quality::PlanaritySummary::of_mesh(&mesh).max <= 1e-8);
    // A face weight outside [0, 1] or a negative bending weight: exit 2, the option named,
    // nothing written.
    let bad_out = dir.join("bad_weight.obj");
    for (option, needle) in [
        (
            &["--face-weight", "1.5"][..],
            "--face-weight must be in [0, 1]",
        ),
        (
            &["--bending=-1"][..],
            "--bending must be a non-negative number",
        ),
    ] {
        let mut args: Vec<&Path> = vec![p("deform"), &hex, p("--setup"), &setup, p("-o"), &bad_out];
        args.extend(option.iter().map(|s| p(s)));
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{option:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{option:?}: {err}");
        assert!(!bad_out.exists(), "{option:?}");
    }
}

#[test]
fn bad_setups_exit_2_and_write_nothing() {
    let dir = temp_dir("bad");
    let (_, grid) = meshes(&dir);
    let mut degenerate = std::fs::read_to_string(&grid).unwrap();
    // Collapse vertex 1 onto vertex 0: face 0 repeats a position (zero-length edge).
    let lines: Vec<String> = degenerate.lines().map(String::from).collect();
    let (v0, _) = (lines[2].clone(), lines[3].clone());
    let mut l = lines.clone();
    l[3] = v0;
    degenerate = l.join("\n");
    let degenerate_path = dir.join("degenerate.off");
    std::fs::write(&degenerate_path, degenerate).unwrap();
    let cases: [(&Path, &str, &str); 6] = [
        (
            &grid,
            r#"{"handles":[{"vertices":[99999]}]}"#,
            "vertex 99999 does not exist",
        ),
        (
            &grid,
            r#"{"roi":{"vertices":[]},"handles":[]}"#,
            "region of interest is empty",
        ),
        (
            &grid,
            r#"{"roi":{"vertices":[0,1,2]},"handles":[{"vertices":[40]}]}"#,
            "outside the region of interest",
        ),
        (
            &degenerate_path,
            r#"{"handles":[{"vertices":[60]}]}"#,
            "degenerate",
        ),
        (
            &grid,
            r#"{"handles":[{"vertices":[1]}], "unknown": 3}"#,
            "unknown field",
        ),
        (
            &grid,
            r#"{"handles":[{"vertices":[1],"rotate":{"axis":[0,0,0],"degrees":3}}]}"#,
            "rotation axis is zero",
        ),
    ];
    for (k, (mesh, json, expect)) in cases.iter().enumerate() {
        let setup = dir.join(format!("setup{k}.json"));
        std::fs::write(&setup, json).unwrap();
        let out_mesh = dir.join(format!("out{k}.obj"));
        let report = dir.join(format!("report{k}.json"));
        let out = run(&[
            p("deform"),
            mesh,
            p("--setup"),
            &setup,
            p("-o"),
            &out_mesh,
            p("--report"),
            &report,
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "case {k}: {err}");
        assert!(err.contains(expect), "case {k}: {err}");
        assert!(!err.contains("panicked"), "case {k}: {err}");
        assert!(
            !out_mesh.exists() && !report.exists(),
            "case {k} wrote output"
        );
    }
    // Refuses to overwrite its input.
    let setup = dir.join("bend.json");
    std::fs::write(&setup, BEND).unwrap();
    let before = std::fs::read(&grid).unwrap();
    let out = run(&[p("deform"), &grid, p("--setup"), &setup, p("-o"), &grid]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read(&grid).unwrap(), before);
}
