//! Runs `polyaffine planarize`: the report contract on a noisy mesh, an impossible fixed set
//! (exit 0, converged false), and bad input (exit 2, nothing written).

mod common;

use common::{p, run};
use std::path::{Path, PathBuf};

fn temp_dir(name: &str) -> PathBuf {
    common::temp_dir("cli-planarize", name)
}

/// A 3×3 quad grid with its centre vertices lifted: 9 non-planar quads.
fn bumpy_grid(dir: &Path) -> PathBuf {
    let mut off = String::from("OFF\n16 9 0\n");
    for j in 0..4 {
        for i in 0..4 {
            let z = if (1..3).contains(&i) && (1..3).contains(&j) {
                0.3
            } else {
                0.0
            };
            off += &format!("{i} {j} {z}\n");
        }
    }
    for j in 0..3 {
        for i in 0..3 {
            let a = j * 4 + i;
            off += &format!("4 {} {} {} {}\n", a, a + 1, a + 5, a + 4);
        }
    }
    let path = dir.join("bumpy.off");
    std::fs::write(&path, off).unwrap();
    path
}

fn report(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn planarize_reaches_the_tolerance_and_reports() {
    let dir = temp_dir("ok");
    let mesh = bumpy_grid(&dir);
    let (out, rep) = (dir.join("flat.obj"), dir.join("r.json"));
    let o = run(&[p("planarize"), &mesh, p("-o"), &out, p("--report"), &rep]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = report(&rep);
    for key in [
        "iterations",
        "input_planarity",
        "output_planarity",
        "max_displacement",
        "mean_displacement",
        "timings_ms",
        "converged",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    assert!(r["input_planarity"]["max"].as_f64().unwrap() > 1.0);
    assert!(r["output_planarity"]["max"].as_f64().unwrap() <= 1e-8);
    assert!(r["converged"].as_bool().unwrap());
    assert!(out.exists());
}

#[test]
fn impossible_fixed_set_exits_0_unconverged() {
    let dir = temp_dir("impossible");
    let mesh = bumpy_grid(&dir);
    // The four corners of the centre quad (5, 6, 10, 9) and of a neighbour, all held.
    let fixed = dir.join("fixed.json");
    std::fs::write(
        &fixed,
        r#"{"roi":"all","handles":[{"vertices":[0,1,5,4,6,10,9]}]}"#,
    )
    .unwrap();
    let (out, rep) = (dir.join("out.obj"), dir.join("r.json"));
    let o = run(&[
        p("planarize"),
        &mesh,
        p("--fixed"),
        &fixed,
        p("-o"),
        &out,
        p("--report"),
        &rep,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = report(&rep);
    assert!(!r["converged"].as_bool().unwrap());
    assert!(r["output_planarity"]["max"].as_f64().unwrap().is_finite());
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = temp_dir("bad");
    let mesh = bumpy_grid(&dir);
    let out = dir.join("out.obj");
    let bad_mesh = dir.join("bad.off");
    std::fs::write(&bad_mesh, "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n").unwrap();
    let bad_fixed = dir.join("fixed.json");
    std::fs::write(&bad_fixed, r#"{"handles":[{"vertices":[1000]}]}"#).unwrap();
    let cases: [(Vec<&Path>, &str); 4] = [
        (vec![p("planarize"), &bad_mesh, p("-o"), &out], "bad.off"),
        (
            vec![
                p("planarize"),
                &mesh,
                p("--fixed"),
                &bad_fixed,
                p("-o"),
                &out,
            ],
            "vertex 1000",
        ),
        (
            vec![p("planarize"), &mesh, p("--tol=-1"), p("-o"), &out],
            "tolerance",
        ),
        (vec![p("planarize"), &mesh, p("-o"), &mesh], "overwrite"),
    ];
    for (k, (args, expect)) in cases.iter().enumerate() {
        let o = run(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "case {k}: {err}");
        assert!(err.contains(expect), "case {k}: {err}");
        assert!(!out.exists(), "case {k} wrote output");
    }
}

/// `--least-movement` runs the optimality phase: the report carries its stationarity
/// residual (≤ 1e-6), lower than the default's, and the movement is smaller. On
/// hex_mesh.obj the default stops at a planar mesh that is not the closest one (its
/// residual is about 0.5).
#[test]
fn least_movement_reports_stationarity_and_moves_less() {
    let dir = temp_dir("least-movement");
    let mesh = Path::new(env!("CARGO_MANIFEST_DIR")).join("../polyaffine/tests/data/hex_mesh.obj");
    let solve = |flag: Option<&str>, name: &str| {
        let (out, rep) = (
            dir.join(format!("{name}.obj")),
            dir.join(format!("{name}.json")),
        );
        let mut args = vec![p("planarize"), &mesh, p("-o"), &out, p("--report"), &rep];
        if let Some(f) = flag {
            args.push(p(f));
        }
        let o = run(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        report(&rep)
    };
    let plain = solve(None, "plain");
    let least = solve(Some("--least-movement"), "least");
    // Both reports carry a finite residual (never null); the optimality phase lowers it.
    let s_plain = plain["stationarity_residual"].as_f64().unwrap();
    let s = least["stationarity_residual"].as_f64().unwrap();
    assert!(s <= 1e-6, "stationarity {s:.3e}");
    assert!(s_plain > 0.1, "default stationarity {s_plain:.3e}");
    assert!(least["converged"].as_bool().unwrap());
    assert!(least["output_planarity"]["max"].as_f64().unwrap() <= 1e-8);
    // Σ|d|², the objective, from the written meshes (vertex order is kept).
    let vertices = |path: &Path| -> Vec<[f64; 3]> {
        std::fs::read_to_string(path)
            .unwrap()
            .lines()
            .filter(|l| l.starts_with("v "))
            .map(|l| {
                let c: Vec<f64> = l
                    .split_whitespace()
                    .skip(1)
                    .map(|t| t.parse().unwrap())
                    .collect();
                [c[0], c[1], c[2]]
            })
            .collect()
    };
    let input = vertices(&mesh);
    let movement = |name: &str| -> f64 {
        vertices(&dir.join(name))
            .iter()
            .zip(&input)
            .map(|(a, b)| (0..3).map(|c| (a[c] - b[c]).powi(2)).sum::<f64>())
            .sum()
    };
    let (m_plain, m_least) = (movement("plain.obj"), movement("least.obj"));
    // hex_mesh.obj: Σ|d|² 8.66e-3 against 1.41e-2 in units of the squared diagonal
    // (docs/planarize.md), i.e. well below 0.9 of the default's.
    assert!(m_least <= 0.9 * m_plain, "{m_least:.6e} vs {m_plain:.6e}");
}

/// docs/planarize.md: with `--fixed SETUP`, the handles and the vertices outside the ROI stay
/// put bit for bit, a transformed handle first moves to its target, and every other face
/// is planarized. Checked on the written mesh.
#[test]
fn fixed_setup_keeps_held_vertices_bit_for_bit_and_moves_handles_to_their_targets() {
    let dir = temp_dir("fixed-setup");
    let mesh = bumpy_grid(&dir);
    // ROI: the left three columns (x ≤ 2); vertex 4 held as it is, vertex 1 lifted by 0.1.
    let fixed = dir.join("fixed.json");
    std::fs::write(
        &fixed,
        r#"{"roi":{"box":{"min":[0,0,-1],"max":[2,3,1]}},
            "handles":[{"vertices":[4]},{"vertices":[1],"translate":[0,0,0.1]}]}"#,
    )
    .unwrap();
    let (out, rep) = (dir.join("out.obj"), dir.join("r.json"));
    let o = run(&[
        p("planarize"),
        &mesh,
        p("--fixed"),
        &fixed,
        p("-o"),
        &out,
        p("--report"),
        &rep,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(report(&rep)["converged"].as_bool().unwrap());
    let input = polyaffine::io::read_mesh(&mesh).unwrap().mesh;
    let output = polyaffine::io::read_mesh(&out).unwrap().mesh;
    let outside: Vec<usize> = (0..16).filter(|&v| v % 4 == 3).collect();
    for &v in outside.iter().chain(&[4]) {
        assert_eq!(output.positions[v], input.positions[v], "vertex {v} moved");
    }
    let lifted = input.positions[1] + polyaffine::Vec3::new(0.0, 0.0, 0.1);
    assert!(
        (output.positions[1] - lifted).norm() <= 1e-15,
        "handle 1 not at its target"
    );
    // The free vertices did move, and every face is planar in the written file.
    assert!((0..16).any(|v| (output.positions[v] - input.positions[v]).norm() > 1e-3));
    let max = polyaffine::quality::PlanaritySummary::of_mesh(&output).max;
    assert!(max <= 1e-8, "{max} %");
}
