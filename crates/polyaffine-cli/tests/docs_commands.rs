//! Every shell command block of README.md and docs/*.md runs as written, from a scratch
//! directory laid out like a fresh clone, and exits 0; every `-o PATH` it names exists
//! afterwards. Outputs are not compared (other tests check them).
//!
//! A command block is a fenced block tagged `sh`/`bash`/`shell`, or a group of lines of an
//! indented block (groups are separated by blank lines) whose first line starts with a command (`cargo`, `target/release/polyaffine`, `polyaffine`,
//! `python3`, `pip`, `echo`, `time`, `D=`, `./…`, `#`). Synopses with placeholders belong in
//! `text` blocks. A block is skipped only if its first line says why:
//! - `# needs ../shared/data …`: the project's shared meshes, not part of a clone;
//! - `# needs PyPI …`: third-party Python packages (network);
//! - `# slow …`: a benchmark too long for CI (the line says how long).
//!
//! An unmarked block that mentions `../shared` or `$D` fails the test.
//!
//! How commands run: blocks of one file run in order in one scratch directory (a later
//! block may use an earlier one's output, as a reader's shell would) that links the
//! repository's `examples`, `docs`, `crates` and `scripts`, with `target/release/polyaffine`
//! (and `polyaffine` on PATH) being the binary under test. `cargo` on PATH is a stand-in:
//! `cargo run [--release] -- ARGS` runs that binary with ARGS, `cargo build` is a no-op (the
//! binary is built), and `cargo test`, the fuzzer and the examples are what `.ci/run` and
//! `cargo test` run anyway, so they are skipped with a note; any other cargo command fails.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

const PROGRAMS: &[&str] = &[
    "cargo",
    "target/release/polyaffine",
    "./target/release/polyaffine",
    "target/debug/polyaffine",
    "target/debug/polyaffine-fuzz",
    "polyaffine",
    "python3",
    "pip",
    "echo",
    "time",
    "#",
];
const SKIP_MARKERS: &[&str] = &["# needs ../shared/data", "# needs PyPI", "# slow"];

#[derive(Debug)]
struct Block {
    /// 1-based line of the block's first line.
    line: usize,
    text: String,
}

/// The command blocks of a Markdown file (see the module docs).
fn command_blocks(markdown: &str) -> Vec<Block> {
    let lines: Vec<&str> = markdown.lines().collect();
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        if let Some(info) = line.trim_start().strip_prefix("```") {
            let shell = matches!(
                info.split_whitespace().next(),
                Some("sh" | "bash" | "shell")
            );
            let start = i + 1;
            i += 1;
            while i < lines.len() && !lines[i].trim_start().starts_with("```") {
                i += 1;
            }
            if shell {
                blocks.push(Block {
                    line: start + 1,
                    text: lines[start..i].join("\n"),
                });
            }
            i += 1;
            continue;
        }
        // An indented code block starts after a blank line (an indented line right after
        // text is a paragraph or list-item continuation).
        let after_blank = i > 0 && lines[i - 1].trim().is_empty();
        let in_list = (0..i)
            .rev()
            .map(|k| lines[k])
            .find(|l| !l.trim().is_empty())
            .is_some_and(|l| {
                let t = l.trim_start();
                l.starts_with("  ") && !l.starts_with("    ")
                    || t.starts_with("- ")
                    || t.starts_with("* ")
            });
        if line.starts_with("    ") && after_blank && !in_list {
            let start = i;
            while i < lines.len() && (lines[i].starts_with("    ") || lines[i].trim().is_empty()) {
                i += 1;
            }
            let body: Vec<&str> = lines[start..i]
                .iter()
                .map(|l| l.get(4..).unwrap_or(""))
                .collect();
            // One indented block may hold several commands separated by blank lines, each
            // with its own comment: each such group is a unit (run or skipped on its own).
            let mut k = 0;
            while k < body.len() {
                while k < body.len() && body[k].trim().is_empty() {
                    k += 1;
                }
                let group_start = k;
                while k < body.len() && !body[k].trim().is_empty() {
                    k += 1;
                }
                if group_start == k {
                    break;
                }
                let text = body[group_start..k].join("\n");
                let first = text.split_whitespace().next().unwrap_or("");
                if PROGRAMS.contains(&first) || first.starts_with("D=") || first.starts_with("./") {
                    blocks.push(Block {
                        line: start + group_start + 1,
                        text,
                    });
                }
            }
            continue;
        }
        i += 1;
    }
    blocks
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

/// A scratch directory laid out like the repository root, with the binary under test as
/// `target/release/polyaffine`, and a `bin` directory for PATH holding `polyaffine` and the
/// `cargo` stand-in.
fn scratch(name: &str) -> (PathBuf, PathBuf) {
    let root = common::temp_dir("docs_commands", name);
    let repo = repo();
    for d in ["examples", "docs", "crates", "scripts"] {
        std::os::unix::fs::symlink(repo.join(d), root.join(d)).unwrap();
    }
    let exe = Path::new(env!("CARGO_BIN_EXE_polyaffine"));
    for t in ["target/release", "target/debug"] {
        std::fs::create_dir_all(root.join(t)).unwrap();
        std::os::unix::fs::symlink(exe, root.join(t).join("polyaffine")).unwrap();
    }
    let bin = common::temp_dir("docs_commands", &format!("{name}-bin"));
    std::os::unix::fs::symlink(exe, bin.join("polyaffine")).unwrap();
    let cargo = r#"#!/bin/sh
# The docs test's stand-in for cargo (see crates/polyaffine-cli/tests/docs_commands.rs).
skip() { echo "docs test: skipped 'cargo $ALL': $1" >&2; exit 0; }
ALL="$*"
case "$ALL" in
  "run --release -- "*) shift 3; exec polyaffine "$@" ;;
  "run -- "*) shift 2; exec polyaffine "$@" ;;
  build|"build "*) skip "the binary under test is already built" ;;
  test|"test "*) skip "the test suite itself" ;;
  "run -p polyaffine-fuzz "*) skip ".ci/run runs the fuzzer" ;;
  "run -p polyaffine --example "*) skip "cargo test runs every example" ;;
  *) echo "docs test: no rule for 'cargo $ALL'" >&2; exit 97 ;;
esac
"#;
    let path = bin.join("cargo");
    std::fs::write(&path, cargo).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    (root, bin)
}

/// The `-o` arguments of a block's lines (outputs that must exist after it ran).
fn outputs(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        for w in words.windows(2) {
            if w[0] == "-o" {
                out.push(w[1].to_string());
            }
        }
    }
    out
}

/// Runs the command blocks of `file` (relative to the repository root); returns how many ran
/// and how many were skipped by a marker.
fn run_file(file: &str) -> (usize, usize) {
    let markdown = std::fs::read_to_string(repo().join(file)).unwrap();
    let name = file.replace('/', "_");
    let (root, bin) = scratch(&name);
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let (mut ran, mut skipped) = (0, 0);
    for block in command_blocks(&markdown) {
        let first = block.text.lines().next().unwrap_or("");
        if SKIP_MARKERS.iter().any(|m| first.starts_with(m)) {
            eprintln!("{file}:{}: skipped: {first}", block.line);
            skipped += 1;
            continue;
        }
        assert!(
            !block.text.contains("../shared") && !block.text.contains("$D"),
            "{file}:{}: this block uses ../shared/data; mark it with a first line \
             '# needs ../shared/data …':\n{}",
            block.line,
            block.text
        );
        let out = Command::new("timeout")
            .arg("600")
            .arg("bash")
            .arg("-euo")
            .arg("pipefail")
            .arg("-c")
            .arg(&block.text)
            .current_dir(&root)
            .env("PATH", &path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{file}:{}: the block failed ({}):\n{}\n--- stderr:\n{}",
            block.line,
            out.status,
            block.text,
            String::from_utf8_lossy(&out.stderr)
        );
        for o in outputs(&block.text) {
            assert!(
                root.join(&o).exists(),
                "{file}:{}: '-o {o}' was not written",
                block.line
            );
        }
        eprintln!("{file}:{}: ran", block.line);
        for note in String::from_utf8_lossy(&out.stderr)
            .lines()
            .filter(|l| l.starts_with("docs test: "))
        {
            eprintln!("  {note}");
        }
        ran += 1;
    }
    (ran, skipped)
}

#[test]
fn the_extractor_finds_indented_and_fenced_blocks_but_not_prose() {
    let md = "Text\n\n    cargo build\n    target/release/polyaffine info x.obj\n\n    # c\n    echo 2\n\nMore\n\n    \
              Cargo.toml   not a command\n\n- item\n\n    continued item text\n\n```sh\necho hi\n```\n\n\
              ```text\npolyaffine MESH [--x]\n```\n\nLast\n\n    ./run.sh\n";
    let blocks = command_blocks(md);
    let texts: Vec<&str> = blocks.iter().map(|b| b.text.as_str()).collect();
    assert_eq!(
        texts,
        [
            "cargo build\ntarget/release/polyaffine info x.obj",
            "# c\necho 2",
            "echo hi",
            "./run.sh"
        ]
    );
    assert_eq!(blocks[0].line, 3);
    assert_eq!(blocks[1].line, 6);
    assert_eq!(blocks[2].line, 18);
    assert_eq!(blocks[3].line, 27);
    assert_eq!(outputs("a -o x.obj b\nc -o dir"), ["x.obj", "dir"]);
}

#[test]
fn readme_commands_run() {
    let (ran, skipped) = run_file("README.md");
    // The quick start, the setups, Fig. 1 and the Anderson example run; the benchmarks on
    // ../shared/data are skipped by their marker.
    assert!(ran >= 4 && skipped >= 2, "ran {ran}, skipped {skipped}");
}

#[test]
fn docs_commands_run() {
    let mut docs: Vec<PathBuf> = std::fs::read_dir(repo().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    assert!(docs.len() >= 5, "{docs:?}");
    for d in docs {
        let file = format!("docs/{}", d.file_name().unwrap().to_string_lossy());
        run_file(&file);
    }
}
