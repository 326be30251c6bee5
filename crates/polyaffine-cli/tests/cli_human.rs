//! Human lines read as people write numbers: no "2.896e1 %" or "5.0806e0", counts with the
//! right plural, the Appendix B count explained in words (never a bare "dimension >= -6"),
//! and planarity on triangle meshes said not to apply instead of "0 %".

mod common;
use common::{run, temp_dir};
use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr_of(args: &[&str]) -> String {
    let o = run(args);
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "{args:?}: {stderr}");
    assert!(
        o.stdout.is_empty(),
        "{args:?}: human text must not go to stdout"
    );
    stderr
}

/// Scientific notation with a non-negative exponent ("2.9e1", "5.08e0") is never how a
/// person writes 29 or 5.08.
fn has_positive_exponent(text: &str) -> Option<String> {
    text.split(|c: char| c.is_whitespace() || c == ',' || c == '(' || c == ')')
        .find(|w| {
            w.split_once('e').is_some_and(|(m, e)| {
                !m.is_empty()
                    && m.chars()
                        .all(|c| c.is_ascii_digit() || c == '.' || c == '-')
                    && m.chars().any(|c| c.is_ascii_digit())
                    && !e.is_empty()
                    && e.chars().all(|c| c.is_ascii_digit())
            })
        })
        .map(str::to_string)
}

#[test]
fn info_prints_numbers_counts_and_the_appendix_b_count_in_words() {
    let dir = temp_dir("cli_human", "info");
    let torus = dir.join("torus.obj");
    stderr_of(&["generate", "torus", "-o", s(&torus)]);
    let text = stderr_of(&["info", s(&torus)]);
    assert!(text.contains("1 component (1 edge-connected)"), "{text}");
    assert!(text.contains("0 boundary loops"), "{text}");
    assert!(!text.contains("components (1"), "{text}");
    // A closed quad torus: 3F + V - 2E = 0, which bounds nothing; said so in words.
    assert!(
        text.contains("the Appendix B count (3 per face + 1 per vertex - 1 per half-edge) is 0"),
        "{text}"
    );
    assert!(
        !text.contains(">= 0") && !text.contains("3F + V - H"),
        "{text}"
    );
    assert_eq!(has_positive_exponent(&text), None, "{text}");

    // A planar-quad disk with room to move: the count is a lower bound, said as such.
    let grid = dir.join("grid.obj");
    stderr_of(&[
        "generate",
        "translational",
        "--nx",
        "6",
        "--ny",
        "4",
        "-o",
        s(&grid),
    ]);
    let text = stderr_of(&["info", s(&grid)]);
    // 3 · 24 + 35 − (2 · 58 − 20) = 11 per coordinate.
    assert!(
        text.contains("at least 11 dimensions per coordinate"),
        "{text}"
    );
    assert!(text.contains("1 boundary loop ("), "{text}");
}

#[test]
fn planarity_on_triangles_is_said_not_to_apply() {
    let dir = temp_dir("cli_human", "triangles");
    let tri = dir.join("tri.off");
    std::fs::write(
        &tri,
        "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0.3\n0 1 0\n3 0 1 2\n3 0 2 3\n",
    )
    .unwrap();
    let text = stderr_of(&["info", s(&tri)]);
    assert!(text.contains("planarity      does not apply"), "{text}");
    assert!(!text.contains("max 0 %"), "{text}");
    let out = dir.join("flat.off");
    let text = stderr_of(&["planarize", s(&tri), "-o", s(&out)]);
    assert!(text.contains("planarity does not apply"), "{text}");
}

#[test]
fn a_non_planar_mesh_reads_in_plain_percent() {
    let dir = temp_dir("cli_human", "percent");
    // One quad with a corner lifted: planarity in the tens of percent.
    let quad = dir.join("quad.off");
    std::fs::write(
        &quad,
        "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n4 0 1 2 3\n",
    )
    .unwrap();
    let text = stderr_of(&["info", s(&quad)]);
    let line = text.lines().find(|l| l.contains("planarity ")).unwrap();
    assert_eq!(has_positive_exponent(line), None, "{line}");
    // "max 25.3 %": digits, a point, a space and the sign.
    let max = line
        .split("max ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap();
    let value: f64 = max.parse().unwrap_or_else(|_| panic!("{line}"));
    assert!(value > 1.0 && max.len() <= 4, "{line}");
    assert!(text.contains("1 of 1 face over 1 %"), "{text}");
}
