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
