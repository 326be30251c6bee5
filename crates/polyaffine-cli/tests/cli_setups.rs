//! The setups in examples/setups (used in the README) run with `deform` on the meshes the
//! README names (generated, or in tests/data), and each does the edit it says it does,
//! checked on the output positions against the rest mesh.

use polyaffine::Vec3;
use std::path::{Path, PathBuf};
use std::process::Command;

fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli-setups")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn polyaffine(args: &[&std::ffi::OsStr]) {
    let o = Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn setup(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/setups")
        .join(name)
}

/// Generates `polyaffine generate KIND [args] -o DIR/KIND.obj`, deforms it with the example
/// setup and returns (rest positions, deformed positions, the report).
fn run_example(
    dir: &Path,
    mesh: &Path,
    setup_name: &str,
    extra: &[&str],
) -> (Vec<Vec3>, Vec<Vec3>, serde_json::Value) {
    let out = dir.join("out.obj");
    let report = dir.join("report.json");
    let mut args: Vec<&std::ffi::OsStr> =
        vec!["deform".as_ref(), mesh.as_os_str(), "--setup".as_ref()];
    let s = setup(setup_name);
    args.push(s.as_os_str());
    args.extend(extra.iter().map(std::ffi::OsStr::new));
    args.extend(["-o".as_ref(), out.as_os_str()]);
    args.extend(["--report".as_ref(), report.as_os_str()]);
    polyaffine(&args);
    let rest = polyaffine::io::read_mesh(mesh).unwrap().mesh.positions;
    let got = polyaffine::io::read_mesh(&out).unwrap().mesh.positions;
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(r["converged"], true, "{setup_name}: {r}");
    (rest, got, r)
}

fn generate(dir: &Path, kind: &str, args: &[&str]) -> PathBuf {
    let path = dir.join(format!("{kind}.obj"));
    let mut a: Vec<&std::ffi::OsStr> = vec!["generate".as_ref(), kind.as_ref()];
    a.extend(args.iter().map(std::ffi::OsStr::new));
    a.extend(["-o".as_ref(), path.as_os_str()]);
    polyaffine(&a);
    path
}

/// The generated vase is z in [0, 2]: the bottom ring (loop 0) at z = 0, the top ring
/// (loop 1) at z = 2.
fn ring(rest: &[Vec3], z: f64) -> Vec<usize> {
    let r: Vec<usize> = (0..rest.len())
        .filter(|&v| (rest[v].z - z).abs() < 1e-12)
        .collect();
    assert_eq!(r.len(), 32);
    r
}

fn assert_unmoved(rest: &[Vec3], got: &[Vec3], vs: &[usize], what: &str) {
    for &v in vs {
        assert!(
            (got[v] - rest[v]).norm() <= 1e-12,
            "{what}: vertex {v} moved"
        );
    }
}

#[test]
fn lift_loop_lifts_the_top_ring_exactly_planar() {
    let dir = temp_dir("lift");
    let vase = generate(&dir, "revolution", &[]);
    let (rest, got, r) = run_example(&dir, &vase, "lift-loop.json", &["--energy", "asap"]);
    assert_unmoved(&rest, &got, &ring(&rest, 0.0), "bottom ring");
    for v in ring(&rest, 2.0) {
        let want = rest[v] + Vec3::new(0.0, 0.0, 3.0);
        assert!((got[v] - want).norm() <= 1e-12, "top vertex {v}");
    }
    // A vertical stretch of a surface of revolution is inside its affine space.
    assert!(
        r["output_planarity"]["max"].as_f64().unwrap() <= 1e-8,
        "{r}"
    );
    assert!(r["max_constraint_error"].as_f64().unwrap() <= 1e-12, "{r}");
}

#[test]
fn twist_turns_the_top_ring_by_30_degrees_about_the_axis() {
    let dir = temp_dir("twist");
    let vase = generate(&dir, "revolution", &[]);
    let (rest, got, _) = run_example(&dir, &vase, "twist.json", &[]);
    assert_unmoved(&rest, &got, &ring(&rest, 0.0), "bottom ring");
    for v in ring(&rest, 2.0) {
        let (p, q) = (rest[v], got[v]);
        let turn = (q.y.atan2(q.x) - p.y.atan2(p.x))
            .to_degrees()
            .rem_euclid(360.0);
        assert!((turn - 30.0).abs() <= 1e-9, "vertex {v}: turned {turn}°");
        assert!((q.xy().norm() - p.xy().norm()).abs() <= 1e-12 && (q.z - p.z).abs() <= 1e-12);
    }
}

#[test]
fn planar_curve_puts_the_top_ring_in_the_tilted_plane() {
    let dir = temp_dir("planar-curve");
    let vase = generate(&dir, "revolution", &[]);
    let (rest, got, _) = run_example(&dir, &vase, "planar-curve.json", &[]);
    assert_unmoved(&rest, &got, &ring(&rest, 0.0), "bottom ring");
    // The plane through (0, 0, 2) with normal (0.3, 0, 1): 0.3 x + z = 2.
    let top = ring(&rest, 2.0);
    for &v in &top {
        let off = (0.3 * got[v].x + got[v].z - 2.0) / 1.09f64.sqrt();
        assert!(off.abs() <= 1e-9, "vertex {v}: {off} off the plane");
    }
    // It did tilt: the ring is no longer at z = 2 everywhere.
    assert!(top.iter().any(|&v| (got[v].z - 2.0).abs() > 0.1));
}

#[test]
fn bend_slab_turns_the_far_slab_rigidly_by_30_degrees() {
    let dir = temp_dir("bend");
    let net = generate(&dir, "translational", &["--nx", "16", "--ny", "10"]);
    let (rest, got, _) = run_example(&dir, &net, "bend-slab.json", &[]);
    let (lo, hi) = polyaffine::quality::bounding_box(&rest);
    let frac = |v: usize| (rest[v].x - lo.x) / (hi.x - lo.x);
    let near: Vec<usize> = (0..rest.len()).filter(|&v| frac(v) <= 0.1).collect();
    let far: Vec<usize> = (0..rest.len()).filter(|&v| frac(v) >= 0.9).collect();
    assert!(!near.is_empty() && !far.is_empty());
    assert_unmoved(&rest, &got, &near, "near slab");
    // About the far slab's centroid, 30° about +y.
    let c = far.iter().map(|&v| rest[v]).sum::<Vec3>() / far.len() as f64;
    let (s, co) = 30f64.to_radians().sin_cos();
    for &v in &far {
        let d = rest[v] - c;
        let want = c + Vec3::new(co * d.x + s * d.z, d.y, -s * d.x + co * d.z);
        assert!((got[v] - want).norm() <= 1e-12, "far vertex {v}");
    }
}

/// The README's setup block is valid JSON, a valid setup, and the same as the example file
/// it names.
#[test]
fn readme_setup_block_is_the_twist_example() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"))
            .unwrap();
    let start = readme.find("```json\n").expect("a json block") + "```json\n".len();
    let len = readme[start..].find("```").unwrap();
    let block = &readme[start..start + len];
    let parsed: serde_json::Value = serde_json::from_str(block).unwrap();
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(setup("twist.json")).unwrap()).unwrap();
    assert_eq!(parsed, file);
    polyaffine::setup::Setup::from_json(block).unwrap();
}
