//! `polyaffine interpolate`: the report's keys (a contract), one file per frame, endpoints
//! reproduced, blends of several targets, and bad input exits 2 with nothing written.

use polyaffine::generate::TranslationalParams;
use polyaffine::interp::exp_rotation;
use polyaffine::io::{read_mesh, write_mesh};
use polyaffine::quality::bounding_box_diagonal;
use polyaffine::{PolyMesh, Vec3};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
}

/// A fresh, empty scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_interpolate")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run polyaffine")
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn rotated(p: &PolyMesh, axis: Vec3, deg: f64) -> PolyMesh {
    let r = exp_rotation(axis.normalize() * deg.to_radians());
    p.with_positions(p.positions.iter().map(|x| r * x).collect())
        .unwrap()
}

/// Source and a rigidly rotated target written into `dir`.
fn inputs(dir: &Path) -> (PathBuf, PathBuf, PolyMesh, PolyMesh) {
    let p = TranslationalParams {
        nx: 8,
        ny: 6,
        ..Default::default()
    }
    .build()
    .unwrap();
    let q = rotated(&p, Vec3::new(1.0, 0.0, 1.0), 60.0);
    let (ps, qs) = (dir.join("source.obj"), dir.join("target.obj"));
    write_mesh(&ps, &p).unwrap();
    write_mesh(&qs, &q).unwrap();
    (ps, qs, p, q)
}

fn files_in(dir: &Path) -> Vec<String> {
    if !dir.exists() {
        return Vec::new();
    }
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    v.sort();
    v
}

fn max_dist(a: &[Vec3], b: &[Vec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

#[test]
fn frames_and_report_follow_the_contract() {
    let dir = scratch("contract");
    let (ps, qs, p, q) = inputs(&dir);
    let out = dir.join("frames");
    let o = run(&[
        "interpolate",
        s(&ps),
        s(&qs),
        "--t",
        "-0.5,0,0.25,0.5,1,1.5",
        "--lambda",
        "2",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert!(report["timings_ms"]["factorize"].as_f64().unwrap() >= 0.0);
    // Default endpoints, and the (compatible) target's distance from the affine space.
    assert_eq!(report["endpoints"], "exact");
    let dist = report["target_distance_from_space"].as_array().unwrap();
    assert_eq!(dist.len(), 1);
    assert!(dist[0].as_f64().unwrap() < 1e-9, "{dist:?}");
    let frames = report["frames"].as_array().unwrap();
    let ts = [-0.5, 0.0, 0.25, 0.5, 1.0, 1.5];
    assert_eq!(frames.len(), ts.len());
    let diag = bounding_box_diagonal(&p.positions);
    for (f, &t) in frames.iter().zip(&ts) {
        assert_eq!(f["t"].as_f64().unwrap(), t);
        assert!(f.get("weights").is_none());
        for key in ["max_constraint_error", "solve_ms"] {
            assert!(f[key].as_f64().unwrap() >= 0.0, "{key}");
        }
        let pl = &f["output_planarity"];
        assert!(pl["max"].as_f64().unwrap() <= 1e-8);
        assert!(pl["mean"].as_f64().unwrap() <= pl["max"].as_f64().unwrap());
        let file = f["file"].as_str().unwrap();
        assert!(!file.contains('/'), "{file} is a name inside OUTDIR");
        let m = read_mesh(&out.join(file)).unwrap().mesh;
        assert!(m.same_connectivity(&p));
        // The endpoints come back (the meshes are written with full precision).
        if t == 0.0 {
            assert!(max_dist(&m.positions, &p.positions) <= 1e-10 * diag);
        }
        if t == 1.0 {
            assert!(max_dist(&m.positions, &q.positions) <= 1e-8 * diag);
        }
    }
    let mut expected: Vec<String> = frames
        .iter()
        .map(|f| f["file"].as_str().unwrap().to_string())
        .collect();
    expected.push("report.json".into());
    expected.sort();
    assert_eq!(files_in(&out), expected);
}

#[test]
fn weight_sets_blend_several_targets() {
    let dir = scratch("blend");
    let (ps, qs, p, q) = inputs(&dir);
    let q2 = rotated(&p, Vec3::new(0.0, 1.0, 0.0), -40.0);
    let q2s = dir.join("target2.off");
    write_mesh(&q2s, &q2).unwrap();
    let out = dir.join("blend");
    let o = run(&[
        "interpolate",
        s(&ps),
        s(&qs),
        s(&q2s),
        "--weights",
        "1,0;0.5,0.5",
        "--weights",
        "0,1",
        "--format",
        "ply",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let frames = report["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 3);
    let diag = bounding_box_diagonal(&p.positions);
    let want = [Some(&q), None, Some(&q2)];
    let weights = [[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]];
    for ((f, w), target) in frames.iter().zip(&weights).zip(want) {
        assert!(f.get("t").is_none());
        let got: Vec<f64> = f["weights"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(got, w);
        let file = f["file"].as_str().unwrap();
        assert!(file.ends_with(".ply"));
        let m = read_mesh(&out.join(file)).unwrap().mesh;
        if let Some(target) = target {
            assert!(max_dist(&m.positions, &target.positions) <= 1e-8 * diag);
        }
    }
}

/// Runs a failing command and checks: exit code 2, a message containing `needle`, and
/// no output directory created.
fn fails(args: &[&str], out: &Path, needle: &str) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected '{needle}' in: {err}"
    );
    assert!(!out.exists(), "{args:?} wrote {}", out.display());
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = scratch("bad");
    let (ps, qs, p, _) = inputs(&dir);
    let out = dir.join("never");
    let o = s(&out);

    // Different vertex count.
    let other = TranslationalParams {
        nx: 5,
        ny: 6,
        ..Default::default()
    }
    .build()
    .unwrap();
    let other_s = dir.join("other.obj");
    write_mesh(&other_s, &other).unwrap();
    fails(
        &["interpolate", s(&ps), s(&other_s), "--t", "0.5", "-o", o],
        &out,
        "vertices",
    );

    // Same vertex count, different connectivity.
    let mut faces: Vec<Vec<usize>> = p.faces().iter().map(|f| f.to_vec()).collect();
    faces[3].reverse();
    let rewired = PolyMesh::from_faces(p.positions.clone(), &faces).unwrap();
    let rewired_s = dir.join("rewired.obj");
    write_mesh(&rewired_s, &rewired).unwrap();
    fails(
        &["interpolate", s(&ps), s(&rewired_s), "--t", "0.5", "-o", o],
        &out,
        "connectivity",
    );

    // NaN / infinite parameters and weights, wrong weight count, malformed lists.
    for t in ["NaN", "0.5,inf", "0.5,,1", "x"] {
        fails(
            &["interpolate", s(&ps), s(&qs), "--t", t, "-o", o],
            &out,
            "--t",
        );
    }
    for w in ["nan", "0.5,0.5", "1;0.5,0.5"] {
        fails(
            &["interpolate", s(&ps), s(&qs), "--weights", w, "-o", o],
            &out,
            "--weights",
        );
    }
    // --t needs exactly one target; --t and --weights exclude each other; one is needed.
    fails(
        &["interpolate", s(&ps), s(&qs), s(&qs), "--t", "0.5", "-o", o],
        &out,
        "one target",
    );
    fails(
        &[
            "interpolate",
            s(&ps),
            s(&qs),
            "--t",
            "0.5",
            "--weights",
            "0.5",
            "-o",
            o,
        ],
        &out,
        "not both",
    );
    fails(&["interpolate", s(&ps), s(&qs), "-o", o], &out, "--t");
    fails(
        &[
            "interpolate",
            s(&ps),
            s(&qs),
            "--t",
            "0.5",
            "--lambda",
            "-1",
            "-o",
            o,
        ],
        &out,
        "lambda",
    );
    // A missing target file.
    fails(
        &["interpolate", s(&ps), "missing.obj", "--t", "0.5", "-o", o],
        &out,
        "missing.obj",
    );
}

#[test]
fn inputs_are_never_overwritten() {
    let dir = scratch("inputs");
    let (_, _, p, q) = inputs(&dir);
    // Inputs named like the frames, inside OUTDIR itself.
    let ps = dir.join("frame_000.obj");
    let qs = dir.join("frame_001.obj");
    write_mesh(&ps, &p).unwrap();
    write_mesh(&qs, &q).unwrap();
    let before = (std::fs::read(&ps).unwrap(), std::fs::read(&qs).unwrap());
    let o = run(&[
        "interpolate",
        s(&ps),
        s(&qs),
        "--t",
        "0.5,0.7",
        "-o",
        s(&dir),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("refusing to overwrite"));
    assert_eq!(std::fs::read(&ps).unwrap(), before.0);
    assert_eq!(std::fs::read(&qs).unwrap(), before.1);
    assert!(!dir.join("report.json").exists());
}

#[test]
fn endpoints_option_for_a_target_off_the_affine_space() {
    let dir = scratch("endpoints");
    let (ps, _, p, _) = inputs(&dir);
    // A target with non-affine vertex noise (1 % of the diagonal): not in the space.
    let diag = bounding_box_diagonal(&p.positions);
    let noisy = p
        .with_positions(
            p.positions
                .iter()
                .enumerate()
                .map(|(i, x)| x + Vec3::new(0.0, 0.0, (i as f64 * 1.7).sin() * 0.01 * diag))
                .collect(),
        )
        .unwrap();
    let qs = dir.join("noisy.obj");
    write_mesh(&qs, &noisy).unwrap();
    for (mode, exact) in [("exact", true), ("compatible", false)] {
        let out = dir.join(mode);
        let o = run(&[
            "interpolate",
            s(&ps),
            s(&qs),
            "--t",
            "0,1",
            "--endpoints",
            mode,
            "-o",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(
            stderr.contains("away from the source's affine space"),
            "{stderr}"
        );
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap())
                .unwrap();
        assert_eq!(report["endpoints"], mode);
        let dist = report["target_distance_from_space"][0].as_f64().unwrap();
        assert!(dist > 1e-3, "{dist}");
        let f1 = read_mesh(&out.join("frame_001.obj")).unwrap().mesh;
        let miss = max_dist(&f1.positions, &noisy.positions) / diag;
        if exact {
            // The OBJ round trip keeps ~1e-15 relative.
            assert!(miss < 1e-12, "{miss:e}");
        } else {
            assert!(
                (miss - dist).abs() < 1e-9 * diag.max(1.0),
                "{miss} vs {dist}"
            );
        }
    }
}
