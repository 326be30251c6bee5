//! One JSON vocabulary: every command's report (`--json` on stdout, and the report files it
//! writes) and every bench line is checked against docs/reports.keys.json, the key list
//! docs/reports.md explains; and without `--json` nothing but bench lines reaches stdout.

mod common;
use common::{run, temp_dir};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn keys_file() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/reports.keys.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn type_ok(schema: &Value, ty: &str, v: &Value) -> Result<(), String> {
    if let Some(base) = ty.strip_suffix("|null") {
        return if v.is_null() {
            Ok(())
        } else {
            type_ok(schema, base, v)
        };
    }
    let ok = match ty {
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_i64() || v.is_u64(),
        "boolean" => v.is_boolean(),
        "array" => v.is_array(),
        "object" => v.is_object(),
        shared => {
            let def = schema["shared"][shared]
                .as_object()
                .unwrap_or_else(|| panic!("unknown type {shared} in reports.keys.json"));
            let obj = v
                .as_object()
                .ok_or_else(|| format!("expected a {shared} object, got {v}"))?;
            for (k, t) in def {
                let field = obj
                    .get(k)
                    .ok_or_else(|| format!("{shared} object lacks {k}: {v}"))?;
                type_ok(schema, t.as_str().unwrap(), field).map_err(|e| format!("{k}: {e}"))?;
            }
            // Exactly the shared keys: one shape everywhere.
            if let Some(extra) = obj.keys().find(|k| !def.contains_key(*k)) {
                return Err(format!("{shared} object has the extra key {extra}: {v}"));
            }
            true
        }
    };
    if ok {
        Ok(())
    } else {
        Err(format!("expected {ty}, got {v}"))
    }
}

/// The rules that hold at every depth: shared objects keep their shape wherever they
/// appear, and the retired names appear nowhere.
fn check_everywhere(schema: &Value, v: &Value, path: &str) -> Result<(), String> {
    let rules = &schema["rules"];
    let forbidden: Vec<&str> = rules["forbidden_keys"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k.as_str().unwrap())
        .collect();
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                let at = format!("{path}.{k}");
                if forbidden.contains(&k.as_str()) {
                    return Err(format!("{at}: retired key (see docs/reports.md)"));
                }
                if k.ends_with(rules["timings_suffix"].as_str().unwrap()) {
                    type_ok(schema, "timings_ms", child).map_err(|e| format!("{at}: {e}"))?;
                }
                if k.contains(rules["planarity_word"].as_str().unwrap()) && child.is_object() {
                    type_ok(schema, "planarity", child).map_err(|e| format!("{at}: {e}"))?;
                }
                check_everywhere(schema, child, &at)?;
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                check_everywhere(schema, child, &format!("{path}[{i}]"))?;
            }
        }
        _ => {}
    }
    Ok(())
}

fn check_report(schema: &Value, kind: &str, v: &Value) {
    let spec = schema["reports"][kind]
        .as_object()
        .unwrap_or_else(|| panic!("no report {kind} in reports.keys.json"));
    for (k, t) in spec {
        let field = v
            .get(k)
            .unwrap_or_else(|| panic!("{kind} report lacks {k}: {v:#}"));
        if let Err(e) = type_ok(schema, t.as_str().unwrap(), field) {
            panic!("{kind} report, {k}: {e}");
        }
    }
    for k in schema["rules"]["forbidden_top_level_keys"]
        .as_array()
        .unwrap()
    {
        let k = k.as_str().unwrap();
        assert!(v.get(k).is_none(), "{kind} report has {k} (use mesh)");
    }
    if let Err(e) = check_everywhere(schema, v, kind) {
        panic!("{e}");
    }
}

/// Runs a command that must succeed; returns stdout.
fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

struct Fixture {
    dir: PathBuf,
    grid: PathBuf,
    tube: PathBuf,
    setup: PathBuf,
}

fn fixture(name: &str) -> Fixture {
    let dir = temp_dir("cli_reports", name);
    let grid = dir.join("grid.obj");
    let tube = dir.join("tube.obj");
    ok(&[
        "generate",
        "translational",
        "--nx",
        "6",
        "--ny",
        "4",
        "-o",
        s(&grid),
    ]);
    ok(&[
        "generate",
        "revolution",
        "--rings",
        "4",
        "--segments",
        "8",
        "-o",
        s(&tube),
    ]);
    let setup = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/setups/bend-slab.json");
    Fixture {
        dir,
        grid,
        tube,
        setup,
    }
}

#[test]
fn every_command_report_matches_the_documented_keys() {
    let schema = keys_file();
    let f = fixture("commands");
    let d = &f.dir;

    check_report(&schema, "info", &json(&ok(&["info", s(&f.grid), "--json"])));

    let g = d.join("g.off");
    let v = json(&ok(&["generate", "torus", "-o", s(&g), "--json"]));
    check_report(&schema, "generate", &v);
    assert_eq!(v["mesh"], s(&g));

    let c = d.join("c.ply");
    check_report(
        &schema,
        "convert",
        &json(&ok(&[
            "convert",
            s(&f.grid),
            "-o",
            s(&c),
            "--weld",
            "1e-7",
            "--json",
        ])),
    );

    // deform: --json on stdout and the --report file are the same report.
    let (out, rep) = (d.join("bent.obj"), d.join("bent.json"));
    let stdout = ok(&[
        "deform",
        s(&f.grid),
        "--setup",
        s(&f.setup),
        "-o",
        s(&out),
        "--report",
        s(&rep),
        "--json",
    ]);
    let v = json(&stdout);
    check_report(&schema, "deform", &v);
    assert_eq!(v, json(&std::fs::read_to_string(&rep).unwrap()));
    // total is the whole command: at least its setup, factorization and iterations.
    let t = &v["timings_ms"];
    let parts = t["setup"].as_f64().unwrap()
        + t["factorize"].as_f64().unwrap()
        + t["per_iteration"].as_f64().unwrap() * v["iterations"].as_f64().unwrap();
    assert!(t["total"].as_f64().unwrap() >= parts, "{t}");

    let out2 = d.join("bent-planar.obj");
    let v = json(&ok(&[
        "deform",
        s(&f.grid),
        "--setup",
        s(&f.setup),
        "-o",
        s(&out2),
        "--planarize",
        "--json",
    ]));
    check_report(&schema, "deform", &v);
    check_report(&schema, "planarize", &{
        // The nested planarize report shares the vocabulary (its time is in the total).
        let mut p = v["planarize"].clone();
        p["mesh"] = v["mesh"].clone();
        p["timings_ms"] = v["timings_ms"].clone();
        p
    });
    assert!(v["planarize"].get("timings_ms").is_none());

    let p = d.join("planar.obj");
    check_report(
        &schema,
        "planarize",
        &json(&ok(&["planarize", s(&out), "-o", s(&p), "--json"])),
    );

    let frames = d.join("frames");
    let v = json(&ok(&[
        "interpolate",
        s(&f.grid),
        s(&out),
        "--t",
        "0,0.5,1",
        "-o",
        s(&frames),
        "--json",
    ]));
    check_report(&schema, "interpolate", &v);
    assert_eq!(v["mesh"], s(&f.grid));
    assert_eq!(
        v,
        json(&std::fs::read_to_string(frames.join("report.json")).unwrap())
    );

    let modes = d.join("modes");
    let v = json(&ok(&[
        "explore",
        s(&f.tube),
        "--modes",
        "2",
        "-o",
        s(&modes),
        "--json",
    ]));
    check_report(&schema, "explore", &v);
    assert_eq!(
        v,
        json(&std::fs::read_to_string(modes.join("modes.json")).unwrap())
    );
    let grid = d.join("space-grid");
    check_report(
        &schema,
        "explore_grid",
        &json(&ok(&[
            "explore",
            s(&f.tube),
            "--modes",
            "2",
            "--pair",
            "0,1",
            "--grid",
            "2",
            "-o",
            s(&grid),
            "--json",
        ])),
    );
    let cmp = d.join("compare");
    let v = json(&ok(&[
        "compare",
        s(&f.grid),
        "--setup",
        s(&f.setup),
        "-o",
        s(&cmp),
        "--size",
        "320x240",
        "--json",
    ]));
    check_report(&schema, "compare", &v);
    assert_eq!(
        v,
        json(&std::fs::read_to_string(cmp.join("compare.json")).unwrap())
    );
    let at = d.join("at.obj");
    check_report(
        &schema,
        "explore_at",
        &json(&ok(&[
            "explore",
            s(&f.tube),
            "--modes",
            "2",
            "--pair",
            "0,1",
            "--at",
            "0.01,0",
            "-o",
            s(&at),
            "--json",
        ])),
    );
}

#[test]
fn every_bench_line_matches_the_documented_keys() {
    let schema = keys_file();
    let f = fixture("bench");
    let (g, t) = (s(&f.grid), s(&f.tube));
    let runs: Vec<Vec<&str>> = vec![
        vec!["bench", "deform", g, "--runs", "1"],
        vec!["bench", "drag", g, "--updates", "3"],
        vec!["bench", "explore", t, "--modes", "2", "--runs", "1"],
        vec!["bench", "interpolate", g, "--runs", "1"],
        vec!["bench", "load", g, "--runs", "1"],
        vec!["bench", "planarize", g, "--runs", "1"],
        vec!["bench", "render", g, "--runs", "1", "--size", "320x240"],
    ];
    for args in runs {
        let text = ok(&args);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: {text}");
        let v = json(lines[0]);
        check_report(&schema, "bench", &v);
        assert_eq!(v["bench"], args[1], "{v}");
    }
}

/// Machine output only when asked: without `--json` stdout stays empty (bench prints its
/// JSON lines by design), and the human lines are on stderr.
#[test]
fn without_json_stdout_is_empty_and_the_human_line_is_on_stderr() {
    let f = fixture("quiet");
    let d = &f.dir;
    let (g, t) = (s(&f.grid), s(&f.tube));
    let out = d.join("o.obj");
    let p = d.join("p.obj");
    let cases: Vec<Vec<String>> = vec![
        vec!["info".into(), g.into()],
        vec![
            "generate".into(),
            "torus".into(),
            "-o".into(),
            s(&d.join("t.obj")).into(),
        ],
        vec![
            "convert".into(),
            g.into(),
            "-o".into(),
            s(&d.join("c.off")).into(),
        ],
        vec![
            "deform".into(),
            g.into(),
            "--setup".into(),
            s(&f.setup).into(),
            "-o".into(),
            s(&out).into(),
        ],
        vec!["planarize".into(), g.into(), "-o".into(), s(&p).into()],
        vec![
            "interpolate".into(),
            g.into(),
            g.into(),
            "--t".into(),
            "0.5".into(),
            "-o".into(),
            s(&d.join("frames")).into(),
        ],
        vec![
            "explore".into(),
            t.into(),
            "--modes".into(),
            "2".into(),
            "-o".into(),
            s(&d.join("modes")).into(),
        ],
        vec![
            "compare".into(),
            g.into(),
            "--setup".into(),
            s(&f.setup).into(),
            "--size".into(),
            "320x240".into(),
            "-o".into(),
            s(&d.join("compare")).into(),
        ],
        vec![
            "render".into(),
            g.into(),
            "--size".into(),
            "320x240".into(),
            "-o".into(),
            s(&d.join("g.png")).into(),
        ],
    ];
    for args in cases {
        let o = run(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{args:?}: {stderr}");
        assert!(
            o.stdout.is_empty(),
            "{args:?} printed on stdout: {}",
            String::from_utf8_lossy(&o.stdout)
        );
        assert!(!stderr.trim().is_empty(), "{args:?}: no human line");
        assert!(!stderr.contains('{'), "{args:?}: JSON on stderr: {stderr}");
    }
}

/// The doc and the key list are one source: docs/reports.md names every key the list
/// requires.
#[test]
fn the_reports_doc_names_every_listed_key() {
    let schema = keys_file();
    let doc = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/reports.md"),
    )
    .unwrap();
    let mut keys: Vec<String> = Vec::new();
    for section in ["shared", "reports"] {
        for (_, fields) in schema[section].as_object().unwrap() {
            keys.extend(fields.as_object().unwrap().keys().cloned());
        }
    }
    keys.extend(schema["shared"].as_object().unwrap().keys().cloned());
    for k in keys {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/reports.md does not explain `{k}`"
        );
    }
}
