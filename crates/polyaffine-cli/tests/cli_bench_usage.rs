//! Every `bench` subcommand given no mesh prints its usage and exits 2 (instead of
//! measuring nothing and exiting 0).

use std::process::Command;

#[test]
fn bench_without_a_mesh_prints_usage_and_exits_2() {
    for which in [
        "deform",
        "explore",
        "interpolate",
        "load",
        "planarize",
        "render",
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_polyaffine"))
            .args(["bench", which])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "bench {which}: {err}");
        assert!(
            err.contains("Usage: polyaffine bench") && err.contains(which),
            "bench {which}: {err}"
        );
        assert!(out.stdout.is_empty(), "bench {which} printed results");
    }
}

/// `bench deform --elimination T` (docs/performance.md, "Eliminating m_f"): a negative or
/// NaN threshold is an option error (exit 2, the option named), not a panic or a silent
/// default; `inf` (no elimination) and 0 (every bent quad) are accepted.
#[test]
fn bench_deform_rejects_a_bad_elimination_threshold() {
    let mesh = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../polyaffine/tests/data/quadmesh_planar.obj"
    );
    let run = |t: &str| {
        Command::new(env!("CARGO_BIN_EXE_polyaffine"))
            .args(["bench", "deform", mesh, "--runs", "1"])
            .arg(format!("--elimination={t}"))
            .output()
            .unwrap()
    };
    for bad in ["-1", "NaN"] {
        let out = run(bad);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{bad}: {err}");
        assert!(
            err.contains("--elimination must be a non-negative number"),
            "{bad}: {err}"
        );
        assert!(out.stdout.is_empty(), "{bad}: printed results");
    }
    // inf: the KKT system, nothing eliminated; 0: every (slightly bent) quad eliminated, so
    // no row is left and the global matrix is SPD.
    for (t, path, eliminated, echoed) in [
        ("inf", "kkt", 0, serde_json::json!("inf")),
        ("0", "spd", 81, serde_json::json!(0.0)),
    ] {
        let out = run(t);
        assert!(
            out.status.success(),
            "{t}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let line: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(line["global_path"], path, "{t}: {line}");
        assert_eq!(line["eliminated_faces"], eliminated, "{t}: {line}");
        assert_eq!(line["faces"], 81, "{t}: {line}");
        // The threshold is echoed (infinity as "inf", never null).
        assert_eq!(line["elimination"], echoed, "{t}: {line}");
    }
}

/// `bench deform --ordering` (docs/performance.md, "Nested dissection (METIS) against
/// AMD"): the report names the ordering kept and each candidate's factor size. By default
/// only AMD's is analysed; `smaller` analyses METIS's too and keeps the smaller factor;
/// below METIS's size threshold (quadmesh_planar.obj) `metis` falls back to AMD.
#[test]
fn bench_deform_reports_the_ordering_and_both_factor_sizes() {
    let run = |args: &[&str]| -> serde_json::Value {
        let out = Command::new(env!("CARGO_BIN_EXE_polyaffine"))
            .args(["bench", "deform", "--runs", "1", "--max-iters", "2"])
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let nnz = |line: &serde_json::Value, key: &str| line[key].as_u64().unwrap();
    // A generated net whose KKT system has more unknowns than METIS's threshold (5000).
    let net = ["--generated-pq", "2500"];
    let amd = run(&net);
    assert_eq!(amd["ordering"], "amd", "{amd}");
    assert_eq!(nnz(&amd, "factor_nnz_metis"), 0, "{amd}");
    assert_eq!(
        nnz(&amd, "factor_nnz_amd"),
        nnz(&amd, "factor_nnz"),
        "{amd}"
    );
    let both = run(&[&net[..], &["--ordering", "smaller"]].concat());
    let (a, m) = (nnz(&both, "factor_nnz_amd"), nnz(&both, "factor_nnz_metis"));
    assert_eq!(a, nnz(&amd, "factor_nnz"), "{both}");
    assert!(m > 0, "{both}");
    assert_eq!(nnz(&both, "factor_nnz"), a.min(m), "{both}");
    assert_eq!(
        both["ordering"],
        if m < a { "metis" } else { "amd" },
        "{both}"
    );
    let metis = run(&[&net[..], &["--ordering", "metis"]].concat());
    assert_eq!(metis["ordering"], "metis", "{metis}");
    assert_eq!(nnz(&metis, "factor_nnz"), m, "{metis}");
    let small = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../polyaffine/tests/data/quadmesh_planar.obj"
    );
    let fallback = run(&[small, "--ordering", "metis"]);
    assert_eq!(fallback["ordering"], "amd", "{fallback}");
    assert_eq!(nnz(&fallback, "factor_nnz_metis"), 0, "{fallback}");
}
