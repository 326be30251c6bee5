//! `polyaffine completions SHELL` and `polyaffine man [--dir DIR]`.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn completions_know_every_subcommand_and_option() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let out = run(&["completions", shell]);
        assert!(
            out.status.success(),
            "{shell}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let script = String::from_utf8(out.stdout).unwrap();
        for word in [
            "deform",
            "planarize",
            "interpolate",
            "explore",
            "setup",
            "max-iters",
        ] {
            assert!(script.contains(word), "{shell} script lacks {word}");
        }
    }
    // An unknown shell is a usage error naming the accepted ones.
    let out = run(&["completions", "tcsh"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("tcsh") && err.contains("bash"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn bash_completion_script_is_valid_bash() {
    let out = run(&["completions", "bash"]);
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-completions");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("polyaffine.bash");
    std::fs::write(&path, &out.stdout).unwrap();
    // `bash -n` parses without running.
    let check = Command::new("bash").arg("-n").arg(&path).output().unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
}

#[test]
fn man_prints_the_page_and_writes_one_per_command() {
    let out = run(&["man"]);
    assert!(out.status.success());
    let page = String::from_utf8(out.stdout).unwrap();
    assert!(page.contains(".TH polyaffine 1"), "{page}");
    assert!(page.contains(".SH SYNOPSIS") && page.contains("deform"));

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-man/pages");
    let _ = std::fs::remove_dir_all(&dir);
    let out = run(&["man", "--dir", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "polyaffine.1",
        "polyaffine-deform.1",
        "polyaffine-generate-revolution.1",
    ] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.starts_with(".ie") && text.contains(".TH"), "{name}");
    }
    let deform = std::fs::read_to_string(dir.join("polyaffine-deform.1")).unwrap();
    // Options with their defaults, as --help shows them.
    assert!(
        deform.contains("max\\-iters") && deform.contains("[default: 50]"),
        "{deform}"
    );

    // A --dir that cannot be created (a file is in the way): exit 2, nothing written.
    let blocker = dir.join("polyaffine.1");
    let out = run(&["man", "--dir", blocker.join("sub").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("polyaffine.1"));
}
