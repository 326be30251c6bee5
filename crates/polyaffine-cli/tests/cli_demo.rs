//! The README's first command: `polyaffine demo` runs end to end, its exact edit stays planar,
//! a re-run replaces its own output, and a foreign non-empty directory is refused.

use std::path::Path;
use std::process::Command;

fn demo(out: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(["demo", "--out"])
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn demo_runs_and_is_exact() {
    let base = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-demo");
    let _ = std::fs::remove_dir_all(&base);
    let out = base.join("demo");
    let o = demo(&out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(s["deform"]["output_planarity"]["max"].as_f64().unwrap() <= 1e-8);
    assert!(s["deform"]["max_constraint_error"].as_f64().unwrap() <= 1e-10);
    assert!(
        s["hex_planarize"]["output_planarity"]["max"]
            .as_f64()
            .unwrap()
            <= 1e-8
    );
    // The README: the bent hexagons can only be met in least squares (about 2 %), the
    // interpolated and extrapolated vases stay planar.
    let bent = s["hex_deform"]["output_planarity"]["max"].as_f64().unwrap();
    assert!(bent > 1.0, "{bent}");
    let frames = s["interpolate"].as_array().unwrap();
    assert_eq!(frames.len(), 2);
    for f in frames {
        assert!(
            f["output_planarity"]["max"].as_f64().unwrap() <= 1e-8,
            "{f}"
        );
    }
    for f in ["vase.obj", "vase-deformed.obj", "hex-bent-planarized.obj"] {
        // Measured on the written mesh, not taken from the summary.
        let mesh = polyaffine::io::read_mesh(&out.join(f)).unwrap().mesh;
        let max = polyaffine::quality::PlanaritySummary::of_mesh(&mesh).max;
        assert!(max <= 1e-8, "{f}: {max} %");
    }
    // A re-run replaces its own output.
    assert!(demo(&out).status.success());
    // A foreign non-empty directory is refused, untouched.
    let other = base.join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::write(other.join("keep.txt"), "mine").unwrap();
    let o = demo(&other);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_dir(&other).unwrap().count(), 1);
}

/// The demo writes the setups it used next to its meshes, and `deform` with them on those
/// meshes reproduces the demo's edits.
#[test]
fn demo_setups_reproduce_its_edits() {
    let base = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-demo-setups");
    let _ = std::fs::remove_dir_all(&base);
    let out = base.join("demo");
    let o = demo(&out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // (mesh, setup, energy, the demo's own result)
    let cases = [
        (
            "vase.obj",
            "vase-setup.json",
            "asap",
            Some("vase-deformed.obj"),
        ),
        ("hex.obj", "hex-setup.json", "arap", Some("hex-bent.obj")),
        ("net.obj", "compare-setup.json", "asap", None),
    ];
    for (mesh, setup, energy, expected) in cases {
        let result = base.join(format!("re-{mesh}"));
        let report = base.join(format!("re-{mesh}.json"));
        let o = Command::new(env!("CARGO_BIN_EXE_polyaffine"))
            .arg("deform")
            .arg(out.join(mesh))
            .arg("--setup")
            .arg(out.join(setup))
            // The demo's edits are affine-space solves (deform's default is --space auto).
            .args(["--energy", energy, "--space", "affine", "-o"])
            .arg(&result)
            .arg("--report")
            .arg(&report)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{setup}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let got = polyaffine::io::read_mesh(&result).unwrap().mesh;
        match expected {
            Some(name) => {
                let want = polyaffine::io::read_mesh(&out.join(name)).unwrap().mesh;
                let diag = polyaffine::quality::bounding_box_diagonal(&want.positions);
                let worst = got
                    .positions
                    .iter()
                    .zip(&want.positions)
                    .map(|(a, b)| (a - b).norm())
                    .fold(0.0, f64::max);
                // Both went through the same text format: agreement to its printed digits.
                assert!(worst <= 1e-9 * diag, "{setup}: {worst} from {name}");
            }
            None => {
                // The Fig. 1 edit is inside the affine space: exactly planar.
                let r: serde_json::Value =
                    serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
                assert!(
                    r["output_planarity"]["max"].as_f64().unwrap() <= 1e-8,
                    "{r}"
                );
            }
        }
    }
}
