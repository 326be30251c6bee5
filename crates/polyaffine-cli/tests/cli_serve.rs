//! Runs the `polyaffine` binary: `serve` refuses bad input with exit code 2 and a located
//! message (before binding anything), and `bench drag` prints its JSON line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli-serve")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn serve_refuses_a_broken_mesh_with_a_located_error() {
    let dir = temp_dir("broken");
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nf 1 2 5\n").unwrap();
    let out = run(&["serve", bad.to_str().unwrap(), "--port", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.obj") && err.contains("line 3"), "{err}");
    let out = run(&["serve", "--frame-budget-ms=-1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--frame-budget-ms"));
}

#[test]
fn bench_drag_prints_one_json_line_and_stays_planar_inside_the_affine_space() {
    let dir = temp_dir("bench");
    let mesh = dir.join("net.obj");
    // On a translational net, lifting the far slab (rows or columns, whichever axis the
    // bench picks) against the near one is a translational-net edit: exactly planar.
    let generated = run(&[
        "generate",
        "translational",
        "--nx",
        "12",
        "--ny",
        "6",
        "-o",
        mesh.to_str().unwrap(),
    ]);
    assert!(
        generated.status.success(),
        "{}",
        String::from_utf8_lossy(&generated.stderr)
    );
    // A generous frame budget: whether the last update converged must not depend on how
    // loaded the machine is (the default budget is a frame time, 16 ms).
    let out = run(&[
        "bench",
        "drag",
        mesh.to_str().unwrap(),
        "--updates",
        "10",
        "--frame-budget-ms",
        "10000",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 1);
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    let median = v["median_ms"].as_f64().unwrap();
    let max = v["max_ms"].as_f64().unwrap();
    assert!(median > 0.0 && median <= max, "{v}");
    assert_eq!(v["updates"], 10);
    assert_eq!(v["converged"], true);
    let pmax = v["planarity"]["max"].as_f64().unwrap();
    assert!(v["planarity"]["mean"].as_f64().unwrap() <= pmax);
    assert!(pmax < 1e-6, "{v}");
}
