//! The editor page draws the planarity scale with the same stops as `render`
//! (`colormap::VIRIDIS_STOPS`), as colormap.rs and web/src/main.js say: the hex list in the
//! page's source and in its committed build (web/dist, embedded in `serve`) must be those
//! eleven stops, in order.

use polyaffine_render::colormap::VIRIDIS_STOPS;
use std::path::Path;

/// The `#rrggbb` strings of the first list starting with viridis' first stop.
fn hex_list(text: &str, what: &str) -> Vec<[u8; 3]> {
    let start = text
        .find("'#440154'")
        .or_else(|| text.find("\"#440154\""))
        .unwrap_or_else(|| panic!("{what}: no viridis list starting at #440154"));
    let end = start + text[start..].find(']').expect("list ends");
    text[start..end]
        .split(',')
        .map(|s| {
            let h = s.trim().trim_matches(|c| c == '\'' || c == '"');
            assert!(h.len() == 7 && h.starts_with('#'), "{what}: {h:?}");
            let byte = |k: usize| u8::from_str_radix(&h[k..k + 2], 16).unwrap();
            [byte(1), byte(3), byte(5)]
        })
        .collect()
}

#[test]
fn the_editor_uses_the_render_scale_stops() {
    let web = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web");
    for file in ["src/main.js", "dist/assets/editor.js"] {
        let text = std::fs::read_to_string(web.join(file)).unwrap();
        assert_eq!(hex_list(&text, file), VIRIDIS_STOPS.to_vec(), "{file}");
    }
}
