//! The page, built by Vite into `web/dist` (committed; `cd web && npm ci && npm run build`
//! rebuilds it, and CI checks the committed build is up to date) and embedded here, so the
//! binary serves the editor on a fresh clone with no npm step.

/// The editor page (`web/dist/index.html`), served at `/`.
pub const INDEX_HTML: &str = include_str!("../../../web/dist/index.html");
const EDITOR_JS: &str = include_str!("../../../web/dist/assets/editor.js");
const EDITOR_CSS: &str = include_str!("../../../web/dist/assets/editor.css");

/// (MIME type, body) of a file under `/assets/`.
pub fn asset(name: &str) -> Option<(&'static str, &'static str)> {
    match name {
        "editor.js" => Some(("text/javascript; charset=utf-8", EDITOR_JS)),
        "editor.css" => Some(("text/css; charset=utf-8", EDITOR_CSS)),
        _ => None,
    }
}
