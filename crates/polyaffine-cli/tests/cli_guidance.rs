//! Telling the truth after a solve: `deform` says in plain words when the result left the
//! exact affine space or the faces distorted, and suggests what helps; a planar curve held
//! off its plane is reported (report field and warning); option errors name the option.

mod common;
use common::{run, temp_dir};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A planar vase (surface of revolution): boundary loop 0 is the bottom ring (z = 0),
/// loop 1 the top ring.
fn vase(dir: &Path) -> PathBuf {
    let path = dir.join("vase.obj");
    let o = run(&["generate", "revolution", "-o", s(&path)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    path
}

/// `deform … --json` in the affine space (whose guidance these tests check; the default
/// `--space auto` solves such edits in the planar space, see the last test), or with
/// `extra` (which may name another space).
fn deform(mesh: &Path, setup: &str, dir: &Path, extra: &[&str]) -> (Value, String) {
    let extra: Vec<&str> = if extra.contains(&"--space") || extra.contains(&"--planarize") {
        extra.to_vec()
    } else {
        [&["--space", "affine"][..], extra].concat()
    };
    let setup_path = dir.join("setup.json");
    std::fs::write(&setup_path, setup).unwrap();
    let out = dir.join("out.obj");
    let mut args = vec![
        "deform",
        s(mesh),
        "--setup",
        s(&setup_path),
        "-o",
        s(&out),
        "--json",
    ];
    args.extend(extra);
    let o = run(&args);
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "{stderr}");
    (serde_json::from_slice(&o.stdout).unwrap(), stderr)
}

const LEAVES_THE_SPACE: &str = "outside the space of planar meshes";

#[test]
fn an_edit_outside_the_affine_space_is_called_so_with_what_helps() {
    let dir = temp_dir("cli_guidance", "outside");
    let mesh = vase(&dir);
    // Bending the vase sideways: trapezoids cannot follow exactly (README: met in least
    // squares).
    let bend = r#"{"relative": true, "roi": "all", "handles": [
        {"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
        {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]},
         "rotate": {"axis": [0, 1, 0], "degrees": 30}}]}"#;
    let (r, stderr) = deform(&mesh, bend, &dir, &[]);
    assert!(r["max_constraint_error"].as_f64().unwrap() > 1e-9, "{r}");
    assert!(stderr.contains(LEAVES_THE_SPACE), "{stderr}");
    assert!(stderr.contains("--planarize"), "{stderr}");
    assert!(stderr.contains("fewer fixed vertices"), "{stderr}");

    // With --planarize the result is planar: no such warning, and no --planarize advice.
    let (r, stderr) = deform(&mesh, bend, &dir, &["--planarize"]);
    assert!(r["planarize"]["output_planarity"]["max"].as_f64().unwrap() <= 1e-8);
    assert!(!stderr.contains(LEAVES_THE_SPACE), "{stderr}");

    // Lifting the top ring keeps every trapezoid a trapezoid: the edit is in the space.
    let lift = r#"{"roi": "all", "handles": [{"boundary_loop": 0},
        {"boundary_loop": 1, "translate": [0, 0, 0.3]}]}"#;
    let (r, stderr) = deform(&mesh, lift, &dir, &["--energy", "asap"]);
    assert!(r["max_constraint_error"].as_f64().unwrap() <= 1e-9, "{r}");
    assert!(!stderr.contains(LEAVES_THE_SPACE), "{stderr}");
}

#[test]
fn an_unconverged_solve_says_which_option_continues_it() {
    let dir = temp_dir("cli_guidance", "unconverged");
    let mesh = vase(&dir);
    let stretch = r#"{"roi": "all", "handles": [{"boundary_loop": 0},
        {"boundary_loop": 1, "translate": [0, 0, 3]}]}"#;
    let (r, stderr) = deform(
        &mesh,
        stretch,
        &dir,
        &["--max-iters", "1", "--anderson", "0"],
    );
    assert_eq!(r["converged"], false, "{r}");
    assert!(
        stderr.contains("stopped at the iteration limit (1)") && stderr.contains("--max-iters"),
        "{stderr}"
    );
    let (r, stderr) = deform(&mesh, stretch, &dir, &[]);
    assert_eq!(r["converged"], true, "{r}");
    assert!(!stderr.contains("iteration limit"), "{stderr}");
}

#[test]
fn a_large_rigidity_error_is_explained_and_a_rigid_motion_is_not() {
    let dir = temp_dir("cli_guidance", "rigidity");
    let mesh = vase(&dir);
    // Both rings moved by the same translation: a rigid motion, rigidity error 0.
    let rigid = r#"{"roi": "all", "handles": [
        {"boundary_loop": 0, "translate": [1, 2, 3]},
        {"boundary_loop": 1, "translate": [1, 2, 3]}]}"#;
    let (r, stderr) = deform(&mesh, rigid, &dir, &[]);
    assert!(r["rigidity_error"].as_f64().unwrap() < 1e-6, "{r}");
    assert!(!stderr.contains("warning"), "{stderr}");
    // Lifting the top ring far stretches every face along the meridian.
    let stretch = r#"{"roi": "all", "handles": [{"boundary_loop": 0},
        {"boundary_loop": 1, "translate": [0, 0, 3]}]}"#;
    let (r, stderr) = deform(&mesh, stretch, &dir, &[]);
    let e = r["rigidity_error"].as_f64().unwrap();
    assert!(e > 0.1, "{r}");
    assert!(
        stderr.contains("rigidity error is") && stderr.contains("0 = every face moved rigidly"),
        "{stderr}"
    );
}

/// The largest distance of the given vertices of `mesh` from the plane n·x = n·p.
fn off_plane(mesh: &Path, vertices: &[usize], n: [f64; 3], p: [f64; 3]) -> f64 {
    let m = polyaffine::io::read_mesh(mesh).unwrap().mesh;
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    vertices
        .iter()
        .map(|&v| {
            let q = m.positions[v];
            ((q[0] - p[0]) * n[0] + (q[1] - p[1]) * n[1] + (q[2] - p[2]) * n[2]).abs() / len
        })
        .fold(0.0, f64::max)
}

#[test]
fn a_planar_curve_on_held_vertices_is_reported_with_its_residual() {
    let dir = temp_dir("cli_guidance", "curve");
    let mesh = vase(&dir);
    let info = run(&["info", s(&mesh), "--json"]);
    let info: Value = serde_json::from_slice(&info.stdout).unwrap();
    let bottom: Vec<usize> = info["loops"][0]["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    let diag = info["bbox_diagonal"].as_f64().unwrap();
    // The bottom ring is held by a handle, and also asked to lie on a tilted plane it is
    // not on: the curve cannot be met.
    let setup = r#"{"roi": "all", "handles": [{"boundary_loop": 0},
        {"boundary_loop": 1, "translate": [0, 0, 0.3]}],
        "planar_curves": [{"boundary_loop": 0,
            "plane": {"normal": [0.3, 0, 1], "point": [0, 0, 0]}}]}"#;
    let (r, stderr) = deform(&mesh, setup, &dir, &[]);
    let residual = r["planar_curve_residual"].as_f64().unwrap();
    // An independent measure: the output's bottom ring against that plane.
    let expected = off_plane(&dir.join("out.obj"), &bottom, [0.3, 0.0, 1.0], [0.0; 3]) / diag;
    assert!(expected > 1e-3, "{expected}");
    assert!(
        (residual - expected).abs() <= 1e-12 + 1e-9 * expected,
        "{residual} vs {expected}"
    );
    assert_eq!(r["planar_curves"][0]["held_vertices"], bottom.len());
    assert!(
        stderr.contains("warning: planar curve 0 is off its plane"),
        "{stderr}"
    );
    assert!(stderr.contains("are held"), "{stderr}");

    // The same plane on the free top ring is met: residual at round-off, no warning.
    let free = r#"{"roi": "all", "handles": [{"boundary_loop": 0}],
        "planar_curves": [{"boundary_loop": 1,
            "plane": {"normal": [0.3, 0, 1], "point": [0, 0, 2]}}]}"#;
    let (r, stderr) = deform(&mesh, free, &dir, &[]);
    assert!(r["planar_curve_residual"].as_f64().unwrap() < 1e-9, "{r}");
    assert!(!stderr.contains("planar curve 0 is off"), "{stderr}");
}

#[test]
fn option_errors_name_the_option_not_the_setup() {
    let dir = temp_dir("cli_guidance", "options");
    let mesh = vase(&dir);
    let setup = dir.join("bend.json");
    std::fs::write(&setup, r#"{"handles": [{"boundary_loop": 0}]}"#).unwrap();
    for (opt, value) in [
        ("--max-iters", "0"),
        ("--planar-iters", "0"),
        ("--tol", "0"),
        ("--lambda", "-1"),
    ] {
        let out = dir.join("o.obj");
        let arg = format!("{opt}={value}");
        let o = run(&[
            "deform",
            s(&mesh),
            "--setup",
            s(&setup),
            "-o",
            s(&out),
            &arg,
        ]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.starts_with(&format!("error: {opt} ")), "{stderr}");
        if value == "0" && opt.ends_with("iters") {
            assert!(stderr.contains("must be at least 1"), "{stderr}");
        }
        assert!(
            !stderr.contains("bend.json") && !stderr.contains("invalid setup"),
            "{stderr}"
        );
        assert!(!out.exists());
    }
}

#[test]
fn the_default_space_meets_an_edit_outside_the_affine_space_exactly_and_says_which() {
    let dir = temp_dir("cli_guidance", "auto");
    let mesh = vase(&dir);
    let bend = r#"{"relative": true, "roi": "all", "handles": [
        {"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
        {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]},
         "rotate": {"axis": [0, 1, 0], "degrees": 30}}]}"#;
    let (r, stderr) = deform(&mesh, bend, &dir, &["--space", "auto"]);
    assert_eq!(r["space"]["used"], "planar", "{r}");
    assert!(
        r["space"]["planarity"]["max"].as_f64().unwrap() <= 1e-8,
        "{r}"
    );
    assert!(
        r["output_planarity"]["max"].as_f64().unwrap() <= 1e-8,
        "{r}"
    );
    assert!(stderr.contains("space planar"), "{stderr}");
    // The written mesh is exact: no advice to planarize it.
    assert!(!stderr.contains(LEAVES_THE_SPACE), "{stderr}");
    assert!(!stderr.contains("--planarize"), "{stderr}");
    // The planar solve's iteration limit is an option, and a stop at it names the option.
    let (r, _) = deform(
        &mesh,
        bend,
        &dir,
        &["--space", "planar", "--planar-iters", "2"],
    );
    assert!(r["space"]["iterations"].as_u64().unwrap() <= 2, "{r}");
    assert_eq!(r["space"]["converged"], false, "{r}");
    let why = r["space"]["message"].as_str().unwrap();
    assert!(why.contains("--planar-iters"), "{why}");
    // --planarize belongs to the affine space; with another space it is an error.
    std::fs::write(dir.join("bend.json"), bend).unwrap();
    let o = run(&[
        "deform",
        s(&mesh),
        "--setup",
        s(&dir.join("bend.json")),
        "--space",
        "planar",
        "--planarize",
        "-o",
        s(&dir.join("x.obj")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--planarize applies to the affine space only"),
        "{err}"
    );
    assert!(!err.contains("invalid setup"), "{err}");
    assert!(!dir.join("x.obj").exists());
}

/// The curve residuals describe the written mesh: after `--planarize` (which moves the
/// free vertices again) and in the planar space they are measured on the output file, not
/// taken from the affine solve.
#[test]
fn planar_curve_residuals_describe_the_written_mesh() {
    let dir = temp_dir("cli_guidance", "curve_written");
    let mesh = vase(&dir);
    let info = run(&["info", s(&mesh), "--json"]);
    let info: Value = serde_json::from_slice(&info.stdout).unwrap();
    let top: Vec<usize> = info["loops"][1]["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    let diag = info["bbox_diagonal"].as_f64().unwrap();
    // A bend (outside the affine space) with the top ring asked to stay in z = 2 (the
    // affine space and --planarize) or in a plane of its own (the planar space, which
    // takes no prescribed planes).
    let setup = |plane: &str| {
        format!(
            r#"{{"relative": true, "roi": "all", "handles": [{{"boundary_loop": 0}},
            {{"box": {{"min": [0.8, 0, 0.7], "max": [1, 1, 0.95]}},
             "rotate": {{"axis": [0, 1, 0], "degrees": 20}}}}],
            "planar_curves": [{{"boundary_loop": 1{plane}}}]}}"#
        )
    };
    let z2 = setup(r#", "plane": {"normal": [0, 0, 1], "point": [0, 0, 2]}"#);
    let free = setup("");
    let mut residuals = Vec::new();
    for (extra, setup) in [
        (&["--space", "affine"][..], &z2),
        (&["--planarize"], &z2),
        (&["--space", "planar"], &free),
    ] {
        let (r, _) = deform(&mesh, setup, &dir, extra);
        let residual = r["planar_curve_residual"].as_f64().unwrap();
        let out = dir.join("out.obj");
        let measured = if setup == &z2 {
            off_plane(&out, &top, [0.0, 0.0, 1.0], [0.0, 0.0, 2.0]) / diag
        } else {
            let m = polyaffine::io::read_mesh(&out).unwrap().mesh;
            let pts: Vec<_> = top.iter().map(|&v| m.positions[v]).collect();
            polyaffine::quality::distance_from_plane(&pts, None) / diag
        };
        assert!(
            (residual - measured).abs() <= 1e-12 + 1e-9 * measured,
            "{extra:?}: {residual} vs {measured}"
        );
        assert_eq!(
            r["planar_curves"][0]["residual"].as_f64().unwrap(),
            residual
        );
        residuals.push(residual);
    }
    // The affine solve meets the curve; planarize moves it off again, so a residual
    // copied from the affine solve would have failed above.
    assert!(residuals[0] <= 1e-9, "{residuals:?}");
    assert!(residuals[1] > 1e-6, "{residuals:?}");
}
