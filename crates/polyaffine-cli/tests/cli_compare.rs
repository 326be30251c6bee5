//! `polyaffine compare` (the paper's Fig. 1) on a generated, exactly planar translational net
//! with an edit inside its affine space: (a) stays planar to round-off while (b) vertex ARAP
//! and (c) the first-order step lose planarity.

mod common;
use common::{run, temp_dir};

#[test]
fn compare_writes_three_meshes_a_picture_and_the_planarity_table() {
    let dir = temp_dir("cli_compare", "net");
    let (nx, ny) = (16, 10);
    let net = dir.join("net.obj");
    let r = run(&[
        "generate",
        "translational",
        "--nx",
        "16",
        "--ny",
        "10",
        "-o",
        net.to_str().unwrap(),
    ]);
    assert!(r.status.success());
    // Row 0 held, column 0 turned by 60° about the x axis through vertex 0: the unique
    // compatible answer is a new translational net (see tests/deform.rs of the library).
    let text = std::fs::read_to_string(&net).unwrap();
    let v0: Vec<f64> = text
        .lines()
        .find(|l| l.starts_with("v "))
        .unwrap()
        .split_whitespace()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let row: Vec<usize> = (0..=nx).collect();
    let col: Vec<usize> = (1..=ny).map(|j| j * (nx + 1)).collect();
    let setup = serde_json::json!({"roi": "all", "handles": [
        {"vertices": row},
        {"vertices": col, "rotate": {"axis": [1, 0, 0], "degrees": 60, "center": v0}}]});
    let setup_path = dir.join("setup.json");
    std::fs::write(&setup_path, setup.to_string()).unwrap();
    let out = dir.join("out");
    let r = run(&[
        "compare",
        net.to_str().unwrap(),
        "--setup",
        setup_path.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--size",
        "600x300",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    let max = |k: &str| report[k]["planarity"]["max"].as_f64().unwrap();
    assert!(max("polyaffine") <= 1e-8, "(a) {} %", max("polyaffine"));
    assert!(max("vertex_arap") > 0.5, "(b) {} %", max("vertex_arap"));
    assert!(max("first_order") > 0.5, "(c) {} %", max("first_order"));
    for k in ["polyaffine", "vertex_arap", "first_order"] {
        assert!(report[k]["planarity"]["mean"].as_f64().unwrap() <= max(k));
        assert!(
            report[k]["max_handle_error"].as_f64().unwrap() < 1e-9,
            "{k} misses a handle"
        );
        let file = report[k]["file"].as_str().unwrap();
        // The table is the planarity of the written mesh, measured here.
        let mesh = polyaffine::io::read_mesh(&out.join(file)).unwrap().mesh;
        let measured = polyaffine::quality::PlanaritySummary::of_mesh(&mesh).max;
        assert!(
            (measured - max(k)).abs() <= 1e-9 * max(k).max(1e-12),
            "{k}: {measured} measured, {} reported",
            max(k)
        );
    }
    let png = std::fs::read(out.join("compare.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 600);
}

#[test]
fn compare_with_a_bad_setup_exits_2_and_writes_nothing() {
    let dir = temp_dir("cli_compare", "bad");
    let net = dir.join("net.obj");
    assert!(
        run(&["generate", "translational", "-o", net.to_str().unwrap()])
            .status
            .success()
    );
    let setup = dir.join("setup.json");
    std::fs::write(
        &setup,
        r#"{"roi": "all", "handles": [{"vertices": [999999]}]}"#,
    )
    .unwrap();
    let out = dir.join("out");
    let r = run(&[
        "compare",
        net.to_str().unwrap(),
        "--setup",
        setup.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("999999"));
    assert!(!out.exists());
}
