//! Wavefront OBJ reading and writing (geometry only).
//!
//! Read: `v x y z [w | r g b]` (extra values ignored), `f` with `i`, `i/t`, `i/t/n` or
//! `i//n` corners, negative (relative) indices, `#` comments, and `\` line continuations.
//! Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) is ignored. OBJ
//! indices are 1-based; positive indices may refer forward to vertices defined later.

use super::text::{parse_f64, parse_i64, show};
use super::{LoadedMesh, finish, push_point};
use crate::error::{Error, Location, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3, coordinate_problem};
use std::path::Path;

/// Yields (1-based line number of the first physical line, logical line) with `\`
/// continuations joined and comments removed.
fn logical_lines(bytes: &[u8]) -> impl Iterator<Item = (usize, std::borrow::Cow<'_, [u8]>)> {
    let mut physical = bytes.split(|&b| b == b'\n').enumerate();
    std::iter::from_fn(move || {
        let (i, first) = physical.next()?;
        let strip = |l: &[u8]| -> usize {
            // Length without a comment and trailing whitespace.
            let l = &l[..l.iter().position(|&b| b == b'#').unwrap_or(l.len())];
            l.len()
                - l.iter()
                    .rev()
                    .take_while(|b| b.is_ascii_whitespace())
                    .count()
        };
        let mut len = strip(first);
        if len == 0 || first[len - 1] != b'\\' {
            return Some((i + 1, std::borrow::Cow::Borrowed(&first[..len])));
        }
        let mut joined = first[..len - 1].to_vec();
        for (_, next) in physical.by_ref() {
            joined.push(b' ');
            len = strip(next);
            if len > 0 && next[len - 1] == b'\\' {
                joined.extend_from_slice(&next[..len - 1]);
            } else {
                joined.extend_from_slice(&next[..len]);
                break;
            }
        }
        Some((i + 1, std::borrow::Cow::Owned(joined)))
    })
}

/// Parses OBJ bytes; `path` only names the file in errors.
pub fn parse(bytes: &[u8], path: &Path) -> Result<LoadedMesh> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(Error::parse(path, Location::File, "empty file"));
    }
    let err = |line: usize, msg: String| Error::parse(path, Location::Line(line), msg);
    let mut positions: Vec<Vec3> = Vec::new();
    let mut faces = FaceList::new();
    let mut buf: Vec<usize> = Vec::new();
    // Largest 0-based index used and the line it is on: checked once all vertices are known.
    let mut max_index: Option<(usize, usize)> = None;
    let mut saw_statement = false;

    for (line, text) in logical_lines(bytes) {
        let mut toks = text
            .split(|b| b.is_ascii_whitespace())
            .filter(|t| !t.is_empty());
        let Some(keyword) = toks.next() else { continue };
        match keyword {
            b"v" => {
                saw_statement = true;
                let v = positions.len();
                let mut p = [0.0; 3];
                for (k, c) in p.iter_mut().enumerate() {
                    let axis = ["x", "y", "z"][k];
                    let tok = toks.next().ok_or_else(|| {
                        err(
                            line,
                            format!("vertex {v} has no {axis} coordinate (needs x y z)"),
                        )
                    })?;
                    *c = parse_f64(tok).ok_or_else(|| {
                        err(
                            line,
                            format!(
                                "expected the {axis} coordinate of vertex {v}, found '{}'",
                                show(tok)
                            ),
                        )
                    })?;
                    if let Some(problem) = coordinate_problem(*c) {
                        return Err(err(line, format!("vertex {v} has {problem}")));
                    }
                }
                positions.push(Vec3::new(p[0], p[1], p[2]));
            }
            b"f" | b"fo" => {
                saw_statement = true;
                let f = faces.len();
                buf.clear();
                for tok in toks {
                    let vtok = &tok[..tok.iter().position(|&b| b == b'/').unwrap_or(tok.len())];
                    let i = parse_i64(vtok).ok_or_else(|| {
                        err(
                            line,
                            format!("expected a vertex index in face {f}, found '{}'", show(tok)),
                        )
                    })?;
                    let idx = if i > 0 {
                        let idx = (i - 1) as usize;
                        if max_index.is_none_or(|(m, _)| idx > m) {
                            max_index = Some((idx, line));
                        }
                        idx
                    } else if i < 0 {
                        // Relative to the vertices defined so far: -1 is the latest one.
                        let back = i.unsigned_abs();
                        usize::try_from(back)
                            .ok()
                            .and_then(|b| positions.len().checked_sub(b))
                            .ok_or_else(|| {
                                err(
                                    line,
                                    format!(
                                        "face {f}: relative index {i} points before the first vertex (only {} defined so far)",
                                        positions.len()
                                    ),
                                )
                            })?
                    } else {
                        return Err(err(
                            line,
                            format!("face {f} uses index 0; OBJ indices start at 1"),
                        ));
                    };
                    buf.push(idx);
                }
                if buf.len() < 3 {
                    return Err(err(
                        line,
                        format!(
                            "face {f} has {} vertices; a face needs at least 3",
                            buf.len()
                        ),
                    ));
                }
                faces.push(&buf);
            }
            _ => {}
        }
    }
    if !saw_statement {
        return Err(Error::parse(
            path,
            Location::File,
            "no vertex (v) or face (f) statements: not an OBJ mesh",
        ));
    }
    if let Some((idx, line)) = max_index
        && idx >= positions.len()
    {
        return Err(err(
            line,
            format!(
                "vertex index {} is out of range: the file has {} vertices",
                idx + 1,
                positions.len()
            ),
        ));
    }
    finish(path, positions, faces, false)
}

/// The mesh as OBJ text (1-based indices, shortest round-trip coordinates).
pub fn to_bytes(mesh: &PolyMesh) -> Vec<u8> {
    use std::io::Write;
    let mut out = Vec::with_capacity(32 * mesh.num_vertices() + 20 * mesh.num_faces() + 32);
    let _ = writeln!(
        out,
        "# polyaffine: {} vertices, {} faces",
        mesh.num_vertices(),
        mesh.num_faces()
    );
    for p in &mesh.positions {
        out.extend_from_slice(b"v ");
        push_point(&mut out, p);
    }
    for face in mesh.faces().iter() {
        out.push(b'f');
        for v in face {
            let _ = write!(out, " {}", v + 1);
        }
        out.push(b'\n');
    }
    out
}
