//! Outputs and errors: a directory output is replaced whole on a re-run (no stale frames or
//! modes) and a foreign directory is refused; `--format` never silently disagrees with
//! `-o`; errors blame the right thing (the missing directory, the short line of an OFF, the
//! target by 0-based number and file, a JSON error's line once).

mod common;
use common::{run, temp_dir};
use std::path::{Path, PathBuf};

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn generated(dir: &Path, kind: &str, name: &str) -> PathBuf {
    let path = dir.join(name);
    let o = run(&["generate", kind, "-o", s(&path)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    path
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn fails(args: &[&str], needle: &str) -> String {
    let o = run(args);
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(
        stderr.contains(needle),
        "{args:?}: expected '{needle}' in {stderr}"
    );
    // Only a setup file's own problem is an "invalid setup"; options and outputs are not.
    if !needle.contains("setup") {
        assert!(!stderr.contains("invalid setup"), "{args:?}: {stderr}");
    }
    assert!(o.stdout.is_empty());
    stderr
}

#[test]
fn rerunning_interpolate_replaces_its_output_whole_and_refuses_foreign_directories() {
    let dir = temp_dir("cli_outputs", "interpolate");
    let vase = generated(&dir, "revolution", "vase.obj");
    let frames = dir.join("frames");
    let ok = |t: &str| {
        let o = run(&[
            "interpolate",
            s(&vase),
            s(&vase),
            "--t",
            t,
            "-o",
            s(&frames),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    ok("0,0.5,1");
    assert_eq!(
        names(&frames),
        [
            "frame_000.obj",
            "frame_001.obj",
            "frame_002.obj",
            "report.json"
        ]
    );
    ok("0.5");
    // The earlier run's frame_001/002 are gone: the directory is exactly this run's.
    assert_eq!(names(&frames), ["frame_000.obj", "report.json"]);
    // Named with a trailing slash: the same directory, replaced in place, no staging
    // directory left beside it.
    let slash = format!("{}/", s(&frames));
    let o = run(&[
        "interpolate",
        s(&vase),
        s(&vase),
        "--t",
        "0,1",
        "-o",
        &slash,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        names(&frames),
        ["frame_000.obj", "frame_001.obj", "report.json"]
    );
    assert_eq!(names(&dir), ["frames", "vase.obj"]);
    let o = run(&[
        "interpolate",
        s(&vase),
        s(&vase),
        "--t",
        "0.5",
        "-o",
        s(&frames),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    // Someone else's file in the directory: refused, nothing touched.
    std::fs::write(frames.join("notes.txt"), "mine").unwrap();
    fails(
        &[
            "interpolate",
            s(&vase),
            s(&vase),
            "--t",
            "0,1",
            "-o",
            s(&frames),
        ],
        "notes.txt, which is not an earlier `interpolate` output",
    );
    assert_eq!(
        names(&frames),
        ["frame_000.obj", "notes.txt", "report.json"]
    );

    // An input inside an earlier output directory is never deleted with it.
    std::fs::remove_file(frames.join("notes.txt")).unwrap();
    let inside = frames.join("frame_000.obj");
    fails(
        &[
            "interpolate",
            s(&inside),
            s(&vase),
            "--t",
            "0.5",
            "-o",
            s(&frames),
        ],
        "the input",
    );
    assert!(inside.exists());
    // The directory of the inputs is not replaced either.
    fails(
        &[
            "interpolate",
            s(&vase),
            s(&vase),
            "--t",
            "0.5",
            "-o",
            s(&dir),
        ],
        "holds the input",
    );
}

#[test]
fn rerunning_explore_replaces_its_modes_whole() {
    let dir = temp_dir("cli_outputs", "explore");
    let vase = generated(&dir, "revolution", "vase.obj");
    let out = dir.join("modes");
    let ok = |modes: &str, format: &str| {
        let o = run(&[
            "explore",
            s(&vase),
            "--modes",
            modes,
            "--format",
            format,
            "-o",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    ok("3", "obj");
    assert_eq!(names(&out).len(), 7, "{:?}", names(&out));
    ok("1", "off");
    assert_eq!(
        names(&out),
        ["mode_0_minus.off", "mode_0_plus.off", "modes.json"]
    );
    std::fs::write(out.join("keep.obj"), "").unwrap();
    fails(
        &["explore", s(&vase), "--modes", "1", "-o", s(&out)],
        "keep.obj, which is not an earlier `explore` output",
    );
}

#[test]
fn format_and_output_extension_never_disagree_silently() {
    let dir = temp_dir("cli_outputs", "format");
    let vase = generated(&dir, "revolution", "vase.obj");
    let pt = dir.join("pt.off");
    fails(
        &[
            "explore",
            s(&vase),
            "--pair",
            "0,1",
            "--at",
            "0.01,0",
            "--format",
            "ply",
            "-o",
            s(&pt),
        ],
        "--format ply disagrees with -o",
    );
    assert!(!pt.exists());
    // The same extension, or no --format: the extension decides.
    let o = run(&[
        "explore",
        s(&vase),
        "--pair",
        "0,1",
        "--at",
        "0.01,0",
        "--format",
        "off",
        "-o",
        s(&pt),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::read_to_string(&pt).unwrap().starts_with("OFF"));
    // A directory output named like a mesh file.
    fails(
        &[
            "interpolate",
            s(&vase),
            s(&vase),
            "--t",
            "0.5",
            "-o",
            s(&dir.join("f.ply")),
        ],
        "names the output directory",
    );
    fails(
        &["explore", s(&vase), "-o", s(&dir.join("m.obj"))],
        "names the output directory",
    );
}

#[test]
fn errors_blame_the_right_thing() {
    let dir = temp_dir("cli_outputs", "blame");
    let vase = generated(&dir, "revolution", "vase.obj");
    let torus = generated(&dir, "torus", "torus.obj");

    // A missing output directory is named as such.
    let deep = dir.join("nope").join("deep").join("x.obj");
    let stderr = fails(
        &["generate", "torus", "-o", s(&deep)],
        "the directory does not exist",
    );
    assert!(
        stderr.contains(&format!("{}:", dir.join("nope").join("deep").display())),
        "{stderr}"
    );
    let setup = dir.join("lift.json");
    std::fs::write(&setup, r#"{"handles": [{"boundary_loop": 0}]}"#).unwrap();
    fails(
        &["deform", s(&vase), "--setup", s(&setup), "-o", s(&deep)],
        "the directory does not exist",
    );

    // A short coordinate line is reported at its own line.
    let short = dir.join("short.off");
    std::fs::write(&short, "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1\n0 1 0\n4 0 1 2 3\n").unwrap();
    fails(
        &["info", s(&short)],
        "short.off:line 5: vertex 2 has 2 coordinates on this line",
    );

    // A JSON syntax error names its line once (and its column).
    let bad = dir.join("bad.json");
    std::fs::write(
        &bad,
        "{\"roi\": \"all\",\n \"handles\": [\n  {\"vertices\": [1,2,]}\n ]}\n",
    )
    .unwrap();
    let stderr = fails(
        &[
            "deform",
            s(&vase),
            "--setup",
            s(&bad),
            "-o",
            s(&dir.join("o.obj")),
        ],
        "bad.json:line 3: invalid setup JSON: trailing comma (column 21)",
    );
    assert_eq!(stderr.matches("line 3").count(), 1, "{stderr}");

    // Targets are numbered from 0 like handles, and named by file.
    fails(
        &[
            "interpolate",
            s(&vase),
            s(&vase),
            s(&torus),
            "--weights",
            "0.5,0.5",
            "-o",
            s(&dir.join("f")),
        ],
        &format!("target 1 ({})", torus.display()),
    );
}
