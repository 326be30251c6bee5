//! Regression tests for issue 16 at the command line: every output path is checked before
//! the first write (a failing command leaves nothing new behind), paths are compared as
//! files, inputs are never overwritten, a closed stdout pipe is not a panic, and values
//! that would overflow are refused with exit code 2.

mod common;

use common::run;
use std::path::{Path, PathBuf};

fn setup_dir(name: &str) -> (PathBuf, PathBuf, PathBuf) {
    let dir = common::temp_dir("cli-robust", name);
    let mesh = dir.join("m.obj");
    let out = run(&[
        "generate",
        "translational",
        "--nx",
        "6",
        "--ny",
        "5",
        "-o",
        mesh.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let setup = dir.join("s.json");
    std::fs::write(
        &setup,
        r#"{"roi":"all","relative":true,"handles":[{"box":{"min":[0,0,0],"max":[0.2,1,1]}},
           {"box":{"min":[0.8,0,0],"max":[1,1,1]},"translate":[0,0,0.1]}]}"#,
    )
    .unwrap();
    (dir, mesh, setup)
}

/// Every entry of `dir` (recursively), sorted: to compare before and after a command.
fn listing(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                out.push((p.clone(), Vec::new()));
                stack.push(p);
            } else {
                out.push((p.clone(), std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

/// Runs `args` in `dir` (as the working directory), expects exit 2 with `needle` in the
/// message, and that nothing in `dir` changed.
fn fails_without_trace(dir: &Path, args: &[&str], needle: &str) {
    let before = listing(dir);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected '{needle}' in: {err}"
    );
    assert_eq!(listing(dir), before, "{args:?} changed the directory");
}

#[test]
fn deform_and_planarize_check_every_output_before_writing() {
    let (dir, _, _) = setup_dir("outputs");
    std::fs::create_dir(dir.join("rdir")).unwrap();
    let deform = [
        "deform", "m.obj", "--setup", "s.json", "-o", "o.obj", "--report",
    ];
    for (report, needle) in [
        ("nodir/r.json", "does not exist"),
        ("rdir", "is a directory"),
        ("./o.obj", "same file"),
        ("m.obj", "refusing to overwrite the input"),
        ("./s.json", "refusing to overwrite the input"),
    ] {
        let mut args = deform.to_vec();
        args.push(report);
        fails_without_trace(&dir, &args, needle);
        // planarize reads no setup here, so s.json is not one of its inputs.
        if !report.ends_with("s.json") {
            let planarize = ["planarize", "m.obj", "-o", "o.obj", "--report", report];
            fails_without_trace(&dir, &planarize, needle);
        }
    }
    // The mesh output compared as a file too.
    fails_without_trace(
        &dir,
        &["planarize", "m.obj", "-o", "./m.obj"],
        "refusing to overwrite the input",
    );
    // A symlink is its target (common.rs): writing through a link to the input is refused,
    // and the link and the input stay as they were.
    std::os::unix::fs::symlink(dir.join("m.obj"), dir.join("link.obj")).unwrap();
    fails_without_trace(
        &dir,
        &["planarize", "m.obj", "-o", "link.obj"],
        "refusing to overwrite the input",
    );
    fails_without_trace(
        &dir,
        &["planarize", "link.obj", "-o", "m.obj"],
        "refusing to overwrite the input",
    );
    std::fs::remove_file(dir.join("link.obj")).unwrap();
    // And with good paths both files appear.
    let mut args = deform.to_vec();
    args.push("r.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(&args)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("o.obj").is_file() && dir.join("r.json").is_file());
}

#[test]
fn interpolate_and_explore_write_whole_directories_or_nothing() {
    let (dir, _, _) = setup_dir("dirs");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(["deform", "m.obj", "--setup", "s.json", "-o", "t.obj"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A later frame path that is a directory: refused before any frame is written.
    std::fs::create_dir_all(dir.join("fr/frame_002.obj")).unwrap();
    fails_without_trace(
        &dir,
        &[
            "interpolate",
            "m.obj",
            "t.obj",
            "--t",
            "0,0.5,1",
            "-o",
            "fr",
        ],
        "is a directory",
    );
    // An input inside the output directory under an output name is never overwritten.
    std::fs::create_dir(dir.join("d")).unwrap();
    std::fs::copy(dir.join("m.obj"), dir.join("d/mode_0_minus.obj")).unwrap();
    fails_without_trace(
        &dir,
        &["explore", "d/mode_0_minus.obj", "-o", "d"],
        "refusing to overwrite the input",
    );
    std::fs::copy(dir.join("m.obj"), dir.join("d/frame_000.obj")).unwrap();
    fails_without_trace(
        &dir,
        &[
            "interpolate",
            "./d/frame_000.obj",
            "t.obj",
            "--t",
            "0",
            "-o",
            "d/",
        ],
        "refusing to overwrite the input",
    );
    // A successful sequence appears with its report and no temporary entries.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args([
            "interpolate",
            "m.obj",
            "t.obj",
            "--t",
            "0,0.5,1",
            "-o",
            "seq/a",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut names: Vec<String> = std::fs::read_dir(dir.join("seq/a"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "frame_000.obj",
            "frame_001.obj",
            "frame_002.obj",
            "report.json"
        ]
    );
    assert_eq!(std::fs::read_dir(dir.join("seq")).unwrap().count(), 1);
}

#[test]
fn a_closed_stdout_pipe_ends_info_quietly() {
    let (_, mesh, _) = setup_dir("pipe");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(["info", mesh.to_str().unwrap(), "--json"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Close the read end before the child writes (like `| true`).
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(out.status.code(), Some(101), "{err}");
}

#[test]
fn overflowing_inputs_and_setups_exit_2_with_a_message() {
    let (dir, _, _) = setup_dir("overflow");
    std::fs::write(
        dir.join("big.obj"),
        "v 1e308 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n",
    )
    .unwrap();
    fails_without_trace(&dir, &["info", "big.obj"], "big.obj:line 1: vertex 0");
    std::fs::write(
        dir.join("t.json"),
        r#"{"roi":"all","handles":[{"vertices":[0],"translate":[1e308,0,0]}]}"#,
    )
    .unwrap();
    fails_without_trace(
        &dir,
        &["deform", "m.obj", "--setup", "t.json", "-o", "o.obj"],
        "overflow",
    );
    // Control bytes in the file are escaped in the message.
    std::fs::write(dir.join("c.obj"), b"v 0 0 \x1b[2Jx\nf 1 2 3\n").unwrap();
    let out = run(&["info", dir.join("c.obj").to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(!err.trim_end().chars().any(char::is_control), "{err:?}");
}

#[test]
fn an_interrupted_write_leaves_no_temporary_file() {
    let dir = common::temp_dir("cli-robust", "interrupt");
    let out = dir.join("big.obj");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(["generate", "translational", "--faces", "1000000", "-o"])
        .arg(&out)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait for the temporary file of the 78 MB write to appear, then interrupt.
    let temp_exists = || {
        std::fs::read_dir(&dir)
            .unwrap()
            .any(|e| e.unwrap().file_name().to_string_lossy().contains(".tmp-"))
    };
    let start = std::time::Instant::now();
    while !temp_exists() && start.elapsed().as_secs() < 60 {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_micros(200));
    }
    assert!(
        temp_exists(),
        "the write finished before it could be interrupted"
    );
    let kill = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "exit 128 + SIGINT");
    // Nothing temporary is left (the rename may just have won the race: then the output is
    // whole, which is allowed).
    assert!(!temp_exists(), "a temporary file was left behind");
}
