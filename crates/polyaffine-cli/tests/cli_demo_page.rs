//! The demo's gallery page: every picture the demo writes is on the page, and the page
//! references only files that exist next to it (no network, nothing missing).

mod common;
use common::{run, temp_dir};

/// The values of every `src="…"` and `href="…"` attribute of `html`.
fn references(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attr in ["src=\"", "href=\""] {
        let mut rest = html;
        while let Some(i) = rest.find(attr) {
            rest = &rest[i + attr.len()..];
            let end = rest.find('"').expect("attribute closed");
            out.push(rest[..end].to_string());
            rest = &rest[end..];
        }
    }
    out
}

#[test]
fn demo_page_references_only_existing_files_and_shows_every_picture() {
    let dir = temp_dir("cli_demo_page", "run").join("demo");
    let r = run(&["demo", "--out", dir.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let refs = references(&html);
    assert!(refs.len() >= 5, "{refs:?}");
    for r in &refs {
        assert!(
            !r.contains("://") && !r.starts_with('/'),
            "{r} is not a local file"
        );
        assert!(
            dir.join(r).is_file(),
            "the page links {r}, which does not exist"
        );
    }
    let pictures: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    assert!(pictures.len() >= 4, "{pictures:?}");
    for p in &pictures {
        assert!(refs.contains(p), "{p} is not on the page");
    }
    // The page carries the metrics with the pictures.
    for needle in [
        "planarity max / mean",
        "constraint error",
        "iterations",
        "vertex ARAP",
    ] {
        assert!(html.contains(needle), "no {needle:?} on the page");
    }
}
