//! OFF (Object File Format) reading and writing.
//!
//! The reader treats the file as a token stream, because real files wrap vertex and face
//! records over several lines. `#` starts a comment. The header keyword may be followed by
//! the counts on the same line. Supported header variants: `OFF`, `NOFF` (3 normal values
//! per vertex), `COFF`/`CNOFF`/`NCOFF` (a colour after the coordinates: the rest of the
//! vertex's line is skipped), `STOFF` (2 texture values per vertex). Binary OFF and
//! 4-/n-dimensional variants get a clear error. Data after a face's indices on the same
//! line is a per-face colour and is skipped.
//!
//! Indices are 0-based by definition, but several files in the wild are 1-based. When no
//! index is 0 and the largest index equals the vertex count, the file is taken as 1-based
//! and [`LoadedMesh::one_based`] is set.

use super::text::{Tokens, parse_f64, parse_i64, show};
use super::{LoadedMesh, finish, push_point};
use crate::error::{Error, Location, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3, coordinate_problem};
use std::path::Path;

#[derive(Debug, Default)]
struct Header {
    texcoords: bool,
    colors: bool,
    normals: bool,
}

/// Parses the header keyword `[ST][C][N]OFF` (C and N in either order).
fn parse_keyword(tok: &[u8]) -> std::result::Result<Header, String> {
    let upper = tok.to_ascii_uppercase();
    let mut rest = upper.as_slice();
    let mut h = Header::default();
    if let Some(r) = rest.strip_prefix(b"ST") {
        h.texcoords = true;
        rest = r;
    }
    loop {
        if let Some(r) = rest.strip_prefix(b"C").filter(|_| !h.colors) {
            h.colors = true;
            rest = r;
        } else if let Some(r) = rest.strip_prefix(b"N").filter(|_| !h.normals) {
            h.normals = true;
            rest = r;
        } else {
            break;
        }
    }
    if rest == b"OFF" {
        if h.colors && h.texcoords {
            // The colour has a variable number of values, so with texture coordinates after
            // it the record cannot be split reliably.
            return Err(format!(
                "unsupported OFF variant '{}' (colours together with texture coordinates)",
                show(tok)
            ));
        }
        Ok(h)
    } else if rest.ends_with(b"OFF") {
        Err(format!(
            "unsupported OFF variant '{}' (only 3-D [ST][C][N]OFF is supported)",
            show(tok)
        ))
    } else {
        Err(format!(
            "not an OFF file: expected the header keyword OFF, found '{}'",
            show(tok)
        ))
    }
}

struct Reader<'a, 'p> {
    t: Tokens<'a>,
    path: &'p Path,
}

impl<'a> Reader<'a, '_> {
    fn err(&self, line: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.path, Location::Line(line), msg)
    }
    fn eof(&self, what: &str) -> Error {
        self.err(
            self.t.last_line(),
            format!("unexpected end of file: expected {what}"),
        )
    }
    fn count(&mut self, what: &str) -> Result<usize> {
        let (tok, line) = self.t.next_token().ok_or_else(|| self.eof(what))?;
        parse_i64(tok)
            .and_then(|n| usize::try_from(n).ok())
            .ok_or_else(|| {
                self.err(
                    line,
                    format!(
                        "expected {what} (a non-negative integer), found '{}'",
                        show(tok)
                    ),
                )
            })
    }
    /// The next number and its line.
    fn number(&mut self, what: impl Fn() -> String) -> Result<(f64, usize)> {
        let (tok, line) = self.t.next_token().ok_or_else(|| self.eof(&what()))?;
        let x = parse_f64(tok)
            .ok_or_else(|| self.err(line, format!("expected {}, found '{}'", what(), show(tok))))?;
        Ok((x, line))
    }
    /// Skips the remaining tokens of the current line (colours), which must be numbers.
    fn skip_rest_of_line(&mut self, what: impl Fn() -> String) -> Result<()> {
        while let Some((tok, line)) = self.t.next_on_line() {
            if parse_f64(tok).is_none() {
                return Err(self.err(
                    line,
                    format!("expected a number ({}), found '{}'", what(), show(tok)),
                ));
            }
        }
        Ok(())
    }
}

/// Parses OFF bytes; `path` only names the file in errors.
pub fn parse(bytes: &[u8], path: &Path) -> Result<LoadedMesh> {
    let mut r = Reader {
        t: Tokens::new(bytes, 1, true),
        path,
    };
    let Some((kw, kw_line)) = r.t.next_token() else {
        return Err(Error::parse(
            path,
            Location::File,
            "empty file (no OFF header)",
        ));
    };
    let header = parse_keyword(kw).map_err(|m| r.err(kw_line, m))?;
    if let Some((tok, line)) = r.t.clone().next_token()
        && tok.eq_ignore_ascii_case(b"BINARY")
    {
        return Err(r.err(line, "binary OFF is not supported"));
    }
    let nv = r.count("the vertex count")?;
    let nf = r.count("the face count")?;
    let _ne = r.count("the edge count")?;

    // Counts come from the file: bound the allocations by what the file could hold (a
    // vertex needs at least 6 bytes, "0 0 0 ", a face at least 8, "3 0 1 2 ").
    let mut positions = Vec::new();
    super::try_reserve(&mut positions, nv.min(bytes.len() / 6 + 1), path)?;
    let mut one_per_line = false;
    for v in 0..nv {
        let mut p = [0.0; 3];
        let mut vertex_line = 0;
        for (k, c) in p.iter_mut().enumerate() {
            let what = || format!("coordinate {} of vertex {v}", ["x", "y", "z"][k]);
            let (x, line) = if k == 0 || !one_per_line {
                r.number(what)?
            } else {
                // A file with one vertex per line: a short line is reported where it is,
                // not as a confusing face error where the tokens ran out later.
                let (tok, line) = r.t.next_on_line().ok_or_else(|| {
                    r.err(
                        vertex_line,
                        format!(
                            "vertex {v} has {k} coordinate{} on this line; x, y and z are needed",
                            if k == 1 { "" } else { "s" }
                        ),
                    )
                })?;
                let x = parse_f64(tok).ok_or_else(|| {
                    r.err(line, format!("expected {}, found '{}'", what(), show(tok)))
                })?;
                (x, line)
            };
            vertex_line = line;
            *c = x;
            if let Some(problem) = coordinate_problem(x) {
                return Err(r.err(line, format!("vertex {v} has {problem}")));
            }
        }
        let extra = 3 * usize::from(header.normals) + 2 * usize::from(header.texcoords);
        for _ in 0..extra {
            r.number(|| format!("a normal/texture value of vertex {v}"))?;
        }
        if header.colors {
            r.skip_rest_of_line(|| format!("colour of vertex {v}"))?;
        }
        if v == 0 {
            // The layout is the first vertex's: alone on its line, or wrapped records
            // (several vertices per line, or one spread over lines; both are valid OFF).
            one_per_line = r.t.clone().next_on_line().is_none();
        }
        positions.push(Vec3::new(p[0], p[1], p[2]));
    }

    let mut faces = FaceList::with_capacity(nf.min(bytes.len() / 8 + 1), 0);
    let mut buf = Vec::new();
    let (mut min_idx, mut max_idx) = (usize::MAX, 0usize);
    // First index >= nv: an error unless the file turns out to be 1-based.
    let mut first_too_big: Option<(usize, usize, usize)> = None; // (line, face, index)
    for f in 0..nf {
        let (tok, line) =
            r.t.next_token()
                .ok_or_else(|| r.eof(&format!("face {f} (the header declares {nf} faces)")))?;
        let degree = parse_i64(tok).ok_or_else(|| {
            r.err(
                line,
                format!(
                    "expected the vertex count of face {f} (an integer), found '{}'",
                    show(tok)
                ),
            )
        })?;
        if degree < 3 {
            return Err(r.err(
                line,
                format!("face {f} has {degree} vertices; a face needs at least 3"),
            ));
        }
        buf.clear();
        for k in 0..degree {
            let (tok, line) =
                r.t.next_token()
                    .ok_or_else(|| r.eof(&format!("index {k} of face {f}")))?;
            let idx = parse_i64(tok)
                .ok_or_else(|| {
                    r.err(
                        line,
                        format!("expected a vertex index of face {f}, found '{}'", show(tok)),
                    )
                })
                .and_then(|i| {
                    usize::try_from(i).map_err(|_| {
                        r.err(line, format!("face {f} has a negative vertex index {i}"))
                    })
                })?;
            min_idx = min_idx.min(idx);
            max_idx = max_idx.max(idx);
            if idx >= nv && first_too_big.is_none() {
                first_too_big = Some((line, f, idx));
            }
            buf.push(idx);
        }
        r.skip_rest_of_line(|| format!("colour of face {f}"))?;
        faces.push(&buf);
    }
    if let Some((tok, line)) = r.t.next_token() {
        return Err(r.err(
            line,
            format!(
                "unexpected data '{}' after the last of the {nf} faces the header declares",
                show(tok)
            ),
        ));
    }

    let one_based = nf > 0 && min_idx >= 1 && max_idx == nv;
    if one_based {
        for i in faces.indices_mut() {
            *i -= 1;
        }
    } else if let Some((line, f, idx)) = first_too_big {
        return Err(r.err(
            line,
            format!("face {f} refers to vertex {idx}, but the file has {nv} vertices (0-based)"),
        ));
    }
    finish(path, positions, faces, one_based)
}

/// The mesh as OFF text with 0-based indices and shortest round-trip coordinates.
pub fn to_bytes(mesh: &PolyMesh) -> Vec<u8> {
    use std::io::Write;
    let mut out = Vec::with_capacity(32 * mesh.num_vertices() + 16 * mesh.num_faces() + 32);
    // The edge count is informational in OFF; 0 is the customary "not given".
    let _ = writeln!(out, "OFF\n{} {} 0", mesh.num_vertices(), mesh.num_faces());
    for p in &mesh.positions {
        push_point(&mut out, p);
    }
    for face in mesh.faces().iter() {
        let _ = write!(out, "{}", face.len());
        for v in face {
            let _ = write!(out, " {v}");
        }
        out.push(b'\n');
    }
    out
}
