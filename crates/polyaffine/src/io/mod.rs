//! Mesh readers and writers (OBJ, OFF, PLY).
//!
//! Readers take the whole file into memory and parse it in one pass; every error names the
//! file, the line (text) or byte offset (binary PLY) and the reason, and no input makes them
//! panic. They validate what [`PolyMesh::new`] requires (finite coordinates, faces of degree
//! >= 3, indices in range) themselves, so that those errors carry a location too.
//!
//! Writers keep full f64 precision: text formats print each coordinate with Rust's
//! shortest round-trip formatting (`{:?}`), and PLY is written as binary little endian with
//! `double` coordinates, so a write followed by a read reproduces the positions bit for bit.
//! Every write is atomic ([`write_atomic`]).

mod atomic;
pub mod obj;
pub mod off;
pub mod ply;
mod text;

pub use atomic::{remove_temporaries_and_exit, write_atomic, write_dir_atomic, write_group_atomic};

use crate::error::{Error, Location, Result};
use crate::mesh::PolyMesh;
use std::path::Path;

/// A mesh file format, chosen by file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// Object File Format (`.off`).
    Off,
    /// Stanford polygon format (`.ply`).
    Ply,
}

impl Format {
    /// The format named by the extension of `path` (case-insensitive).
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("obj") => Ok(Format::Obj),
            Some("off") => Ok(Format::Off),
            Some("ply") => Ok(Format::Ply),
            Some(other) => Err(Error::parse(
                path,
                Location::File,
                format!("unknown mesh format '.{other}' (supported: .obj, .off, .ply)"),
            )),
            None => Err(Error::parse(
                path,
                Location::File,
                "unknown mesh format: the file name has no extension (supported: .obj, .off, .ply)",
            )),
        }
    }
}

/// A mesh as read from a file.
#[derive(Debug, Clone)]
pub struct LoadedMesh {
    /// The mesh.
    pub mesh: PolyMesh,
    /// True when a format whose indices are 0-based by convention (OFF) was found to use
    /// 1-based indices (no index 0 and the largest index equals the vertex count); the
    /// indices have been shifted down by one. OBJ is 1-based by definition and reports false.
    pub one_based: bool,
}

/// Reads a mesh; the format comes from the extension (obj, off, ply; case-insensitive).
pub fn read_mesh(path: &Path) -> Result<LoadedMesh> {
    let format = Format::from_path(path)?;
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.is_dir() {
        return Err(Error::parse(
            path,
            Location::File,
            "is a directory, not a mesh file",
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    read_mesh_bytes(&bytes, format, path)
}

/// Parses an in-memory file; `path` is only used in error messages.
///
/// A leading UTF-8 byte-order mark is skipped, and text is accepted with LF, CRLF or CR-only
/// line endings (a lone CR is read as a line break; in binary PLY only within the header).
pub fn read_mesh_bytes(bytes: &[u8], format: Format, path: &Path) -> Result<LoadedMesh> {
    match format {
        Format::Obj | Format::Off => {
            let text = bytes.strip_prefix(BOM).unwrap_or(bytes);
            let text = lone_cr_to_lf(text, text.len());
            match format {
                Format::Obj => obj::parse(&text, path),
                _ => off::parse(&text, path),
            }
        }
        // PLY reports byte offsets: the mark becomes blanks instead, so offsets stay those
        // of the file.
        Format::Ply => match bytes.strip_prefix(BOM) {
            Some(rest) => ply::parse(&[b"   ", rest].concat(), path),
            None => ply::parse(bytes, path),
        },
    }
}

/// The UTF-8 byte-order mark some editors put in front of text files.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// `bytes` with every CR in `bytes[..end]` that is not followed by LF replaced by LF (old
/// Mac line endings), so that the line-based readers count lines right. CRLF stays as it
/// is (CR is whitespace to every reader); the length never changes, so byte offsets hold.
pub(crate) fn lone_cr_to_lf(bytes: &[u8], end: usize) -> std::borrow::Cow<'_, [u8]> {
    let lone = |i: usize| bytes[i] == b'\r' && bytes.get(i + 1) != Some(&b'\n');
    if !(0..end).any(lone) {
        return std::borrow::Cow::Borrowed(bytes);
    }
    let mut out = bytes.to_vec();
    for (i, b) in out[..end].iter_mut().enumerate() {
        if *b == b'\r' && bytes.get(i + 1) != Some(&b'\n') {
            *b = b'\n';
        }
    }
    std::borrow::Cow::Owned(out)
}

/// Reserves room for `additional` more items of a vector whose size comes from a file,
/// reporting an allocation failure as an error on the file instead of aborting.
pub(crate) fn try_reserve<T>(v: &mut Vec<T>, additional: usize, path: &Path) -> Result<()> {
    v.try_reserve(additional).map_err(|_| {
        Error::parse(
            path,
            Location::File,
            format!("not enough memory for {additional} elements"),
        )
    })
}

/// Writes a mesh atomically; the format comes from the extension. PLY files carry each
/// face's planarity (percent) as face properties `planarity` (double) and `quality` (float,
/// the name MeshLab colours by).
pub fn write_mesh(path: &Path, mesh: &PolyMesh) -> Result<()> {
    write_atomic(path, &mesh_bytes(path, mesh)?)
}

/// The file contents [`write_mesh`] would write to `path` (format by extension), for
/// writing several outputs as one group ([`write_group_atomic`], [`write_dir_atomic`]).
pub fn mesh_bytes(path: &Path, mesh: &PolyMesh) -> Result<Vec<u8>> {
    Ok(match Format::from_path(path)? {
        Format::Obj => obj::to_bytes(mesh),
        Format::Off => off::to_bytes(mesh),
        Format::Ply => ply::to_bytes_with_planarity(mesh, ply::Encoding::BinaryLittleEndian),
    })
}

/// Writes a PLY file with the given per-face scalar properties (see [`ply::FaceScalar`]).
pub fn write_ply_with_face_scalars(
    path: &Path,
    mesh: &PolyMesh,
    scalars: &[ply::FaceScalar<'_>],
) -> Result<()> {
    let bytes = ply::to_bytes(mesh, scalars, ply::Encoding::BinaryLittleEndian)?;
    write_atomic(path, &bytes)
}

/// Builds the mesh from validated parts; a failure here would be a reader bug, but it is
/// still reported as an error on the file rather than a panic.
pub(crate) fn finish(
    path: &Path,
    positions: Vec<crate::mesh::Vec3>,
    faces: crate::mesh::FaceList,
    one_based: bool,
) -> Result<LoadedMesh> {
    let mesh = PolyMesh::new(positions, faces)
        .map_err(|e| Error::parse(path, Location::File, e.to_string()))?;
    Ok(LoadedMesh { mesh, one_based })
}

/// Formats an f64 so that parsing it back gives the same bits (shortest round trip; `-0.0`
/// keeps its sign). `{:?}` switches to exponent notation for very small or large
/// magnitudes, which every OBJ/OFF reader accepts, instead of printing hundreds of digits.
pub(crate) fn push_f64(out: &mut Vec<u8>, x: f64) {
    use std::io::Write;
    // Writing into a Vec cannot fail.
    let _ = write!(out, "{x:?}");
}

/// Appends "x y z\n" with shortest round-trip formatting (every text writer's vertex line).
pub(crate) fn push_point(out: &mut Vec<u8>, p: &crate::mesh::Vec3) {
    push_f64(out, p.x);
    out.push(b' ');
    push_f64(out, p.y);
    out.push(b' ');
    push_f64(out, p.z);
    out.push(b'\n');
}
