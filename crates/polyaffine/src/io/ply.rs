//! PLY (Stanford polygon format) reading and writing.
//!
//! Read: `ascii`, `binary_little_endian` and `binary_big_endian`; header keywords, type
//! names and element/property names are case-insensitive. The `vertex` element must have
//! scalar `x`, `y`, `z` of any numeric type; its other properties are skipped. The `face`
//! element's index list is `vertex_indices` or `vertex_index`, with any integer count and
//! index types. Other elements and properties (scalars or lists) are skipped. Counts from
//! the header are checked against the file size before anything is allocated.
//!
//! Write: binary little endian (exact doubles, compact, read by MeshLab, Blender and
//! others) or ASCII (for inspection; coordinates still round-trip), with optional per-face
//! scalar properties such as the planarity.

use super::LoadedMesh;
use super::text::{Tokens, parse_f64, parse_i64, show};
use crate::error::{Error, Location, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3, coordinate_problem};
use std::path::Path;

/// A PLY scalar type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scalar {
    /// `char`/`int8`.
    I8,
    /// `uchar`/`uint8`.
    U8,
    /// `short`/`int16`.
    I16,
    /// `ushort`/`uint16`.
    U16,
    /// `int`/`int32`.
    I32,
    /// `uint`/`uint32`.
    U32,
    /// `float`/`float32`.
    F32,
    /// `double`/`float64`.
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Scalar> {
        Some(match name.to_ascii_lowercase().as_str() {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
    fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }
    fn name(self) -> &'static str {
        match self {
            Scalar::I8 => "char",
            Scalar::U8 => "uchar",
            Scalar::I16 => "short",
            Scalar::U16 => "ushort",
            Scalar::I32 => "int",
            Scalar::U32 => "uint",
            Scalar::F32 => "float",
            Scalar::F64 => "double",
        }
    }
}

/// How a PLY body is encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    /// `ascii`.
    Ascii,
    /// `binary_little_endian`.
    BinaryLittleEndian,
    /// `binary_big_endian`.
    BinaryBigEndian,
}

#[derive(Debug, Clone, Copy)]
enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Debug)]
struct Property {
    name: String,
    kind: Kind,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

impl Element {
    /// The fewest bytes one instance can take in a binary body (lists may be empty).
    fn min_binary_size(&self) -> usize {
        self.props
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size(),
                Kind::List { count, .. } => count.size(),
            })
            .sum()
    }
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Byte offset of the body and the 1-based line it starts on.
    body_start: usize,
    body_line: usize,
}

fn parse_header(bytes: &[u8], path: &Path) -> Result<Header> {
    let err = |line: usize, msg: String| Error::parse(path, Location::Line(line), msg);
    if bytes.is_empty() {
        return Err(Error::parse(path, Location::File, "empty file"));
    }
    let first_line = bytes.split(|&b| b == b'\n').next().unwrap_or_default();
    if !first_line.trim_ascii().eq_ignore_ascii_case(b"ply") {
        return Err(err(
            1,
            "not a PLY file: the first line must be 'ply'".into(),
        ));
    }
    // Check for the end of the header next, so that a file cut inside its header is reported
    // as truncated rather than by whatever its last, partial line looks like.
    let has_end = bytes
        .split(|&b| b == b'\n')
        .any(|l| l.trim_ascii().eq_ignore_ascii_case(b"end_header"));
    if !has_end {
        return Err(Error::parse(
            path,
            Location::File,
            "the header has no end_header line (truncated, or not a PLY file)",
        ));
    }
    let mut pos = 0;
    let mut line_no = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        if pos >= bytes.len() {
            // Unreachable after the check above, kept so the loop cannot run past the end.
            return Err(Error::parse(
                path,
                Location::File,
                "the header has no end_header line",
            ));
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |i| pos + i);
        let raw = &bytes[pos..end];
        pos = (end + 1).min(bytes.len());
        line_no += 1;
        let text = String::from_utf8_lossy(raw);
        let words: Vec<&str> = text.split_ascii_whitespace().collect();
        let keyword = words.first().map(|w| w.to_ascii_lowercase());
        if line_no == 1 {
            if keyword.as_deref() != Some("ply") || words.len() != 1 {
                return Err(err(
                    1,
                    "not a PLY file: the first line must be 'ply'".into(),
                ));
            }
            continue;
        }
        match keyword.as_deref() {
            None | Some("comment") | Some("obj_info") => {}
            Some("format") => {
                encoding = Some(
                    match words.get(1).map(|w| w.to_ascii_lowercase()).as_deref() {
                        Some("ascii") => Encoding::Ascii,
                        Some("binary_little_endian") => Encoding::BinaryLittleEndian,
                        Some("binary_big_endian") => Encoding::BinaryBigEndian,
                        other => {
                            return Err(err(
                                line_no,
                                format!("unknown PLY format '{}'", other.unwrap_or("")),
                            ));
                        }
                    },
                );
            }
            Some("element") => {
                let (Some(name), Some(count)) = (words.get(1), words.get(2)) else {
                    return Err(err(line_no, "expected 'element NAME COUNT'".into()));
                };
                let count = count
                    .parse::<usize>()
                    .map_err(|_| err(line_no, format!("element {name}: bad count '{count}'")))?;
                elements.push(Element {
                    name: name.to_ascii_lowercase(),
                    count,
                    props: Vec::new(),
                });
            }
            Some("property") => {
                let Some(el) = elements.last_mut() else {
                    return Err(err(line_no, "a property before any element".into()));
                };
                let bad_type = |t: &str| err(line_no, format!("unknown property type '{t}'"));
                let (kind, name) = if words.get(1).is_some_and(|w| w.eq_ignore_ascii_case("list")) {
                    let (Some(c), Some(i), Some(n)) = (words.get(2), words.get(3), words.get(4))
                    else {
                        return Err(err(
                            line_no,
                            "expected 'property list COUNT_TYPE ITEM_TYPE NAME'".into(),
                        ));
                    };
                    let count = Scalar::parse(c).ok_or_else(|| bad_type(c))?;
                    let item = Scalar::parse(i).ok_or_else(|| bad_type(i))?;
                    if !count.is_integer() {
                        return Err(err(
                            line_no,
                            format!("list count type must be an integer type, not '{c}'"),
                        ));
                    }
                    (Kind::List { count, item }, n)
                } else {
                    let (Some(t), Some(n)) = (words.get(1), words.get(2)) else {
                        return Err(err(line_no, "expected 'property TYPE NAME'".into()));
                    };
                    (
                        Kind::Scalar(Scalar::parse(t).ok_or_else(|| bad_type(t))?),
                        n,
                    )
                };
                el.props.push(Property {
                    name: name.to_ascii_lowercase(),
                    kind,
                });
            }
            Some("end_header") => break,
            Some(other) => {
                return Err(err(line_no, format!("unknown header keyword '{other}'")));
            }
        }
    }
    let encoding = encoding
        .ok_or_else(|| Error::parse(path, Location::File, "the header has no 'format' line"))?;
    Ok(Header {
        encoding,
        elements,
        body_start: pos,
        body_line: line_no + 1,
    })
}

/// A PLY body: a stream of scalars, ASCII tokens or binary values.
trait Body {
    /// Reads one value of type `ty` and returns it with where it starts; integers are exact
    /// in f64 (all are at most 32 bits). Errors carry the location too.
    fn read(&mut self, ty: Scalar) -> std::result::Result<(f64, Location), (String, Location)>;
}

struct AsciiBody<'a>(Tokens<'a>);

impl Body for AsciiBody<'_> {
    fn read(&mut self, ty: Scalar) -> std::result::Result<(f64, Location), (String, Location)> {
        let Some((tok, line)) = self.0.next_token() else {
            return Err((
                "unexpected end of file".into(),
                Location::Line(self.0.last_line()),
            ));
        };
        let loc = Location::Line(line);
        if ty.is_integer() {
            let v = parse_i64(tok).ok_or_else(|| {
                (
                    format!("expected an integer ({}), found '{}'", ty.name(), show(tok)),
                    loc,
                )
            })?;
            let (lo, hi) = match ty {
                Scalar::I8 => (i8::MIN as i64, i8::MAX as i64),
                Scalar::U8 => (0, u8::MAX as i64),
                Scalar::I16 => (i16::MIN as i64, i16::MAX as i64),
                Scalar::U16 => (0, u16::MAX as i64),
                Scalar::I32 => (i32::MIN as i64, i32::MAX as i64),
                _ => (0, u32::MAX as i64),
            };
            if v < lo || v > hi {
                return Err((
                    format!("{v} does not fit the declared type {}", ty.name()),
                    loc,
                ));
            }
            Ok((v as f64, loc))
        } else {
            parse_f64(tok)
                .map(|v| (v, loc))
                .ok_or_else(|| (format!("expected a number, found '{}'", show(tok)), loc))
        }
    }
}

struct BinaryBody<'a> {
    data: &'a [u8],
    pos: usize,
    big_endian: bool,
}

impl Body for BinaryBody<'_> {
    fn read(&mut self, ty: Scalar) -> std::result::Result<(f64, Location), (String, Location)> {
        let loc = Location::Byte(self.pos as u64);
        let n = ty.size();
        let left = self.data.len() - self.pos;
        if left < n {
            return Err((
                format!(
                    "unexpected end of file (truncated): a {} needs {n} bytes, {left} left",
                    ty.name()
                ),
                loc,
            ));
        }
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(&self.data[self.pos..self.pos + n]);
        self.pos += n;
        if self.big_endian {
            b[..n].reverse();
        }
        // `b` now holds the value in little-endian order.
        let v = match ty {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(b),
        };
        Ok((v, loc))
    }
}

/// The most instances of one element a file may declare: indices are at most 32 bits in
/// every PLY writer, and more is not a mesh but a way to make the reader loop forever.
const MAX_ELEMENT_COUNT: usize = u32::MAX as usize;

/// Where the body starts if the header ends with an `end_header` line: just after its line
/// break (CRLF, LF or a lone CR). Used only to limit line-ending repair to the header of a
/// binary file; the header parser does the real checks.
fn header_end(bytes: &[u8]) -> usize {
    const KEY: &[u8] = b"end_header";
    let Some(i) = bytes
        .windows(KEY.len())
        .position(|w| w.eq_ignore_ascii_case(KEY))
    else {
        return bytes.len();
    };
    let after = i + KEY.len();
    match &bytes[after.min(bytes.len())..] {
        [b'\r', b'\n', ..] => after + 2,
        [b'\r', ..] | [b'\n', ..] => after + 1,
        _ => after,
    }
}

/// Parses PLY bytes (any encoding); `path` only names the file in errors.
pub fn parse(bytes: &[u8], path: &Path) -> Result<LoadedMesh> {
    let repaired = super::lone_cr_to_lf(bytes, header_end(bytes));
    let header = parse_header(&repaired, path)?;
    // An ASCII body may use lone CRs too; a binary body must stay byte for byte.
    let bytes = match header.encoding {
        Encoding::Ascii => super::lone_cr_to_lf(bytes, bytes.len()),
        _ => repaired,
    };
    let bytes: &[u8] = &bytes;
    let body = &bytes[header.body_start..];
    for el in &header.elements {
        // Instances of an element with properties consume data, so the file bounds the work
        // (checked below and while reading); instances without properties take no data and
        // are skipped in O(1), but their count is bounded too.
        if el.props.is_empty() && el.count > MAX_ELEMENT_COUNT {
            return Err(Error::parse(
                path,
                Location::File,
                format!(
                    "element '{}' declares {} instances (at most {MAX_ELEMENT_COUNT} per element)",
                    el.name, el.count
                ),
            ));
        }
    }
    match header.encoding {
        Encoding::Ascii => {
            let mut b = AsciiBody(Tokens::new(body, header.body_line, false));
            read_body(&header, &mut b, path, body.len())
        }
        enc => {
            let big_endian = enc == Encoding::BinaryBigEndian;
            // Refuse impossible counts before allocating anything for them.
            let mut needed: u128 = 0;
            for el in &header.elements {
                needed += el.count as u128 * el.min_binary_size() as u128;
            }
            if needed > body.len() as u128 {
                return Err(Error::parse(
                    path,
                    Location::Byte(bytes.len() as u64),
                    format!(
                        "unexpected end of file (truncated): the header's element counts need at least {needed} bytes of data, the file has {}",
                        body.len()
                    ),
                ));
            }
            let mut b = BinaryBody {
                data: bytes,
                pos: header.body_start,
                big_endian,
            };
            read_body(&header, &mut b, path, body.len())
        }
    }
}

fn read_body(
    header: &Header,
    b: &mut dyn Body,
    path: &Path,
    body_len: usize,
) -> Result<LoadedMesh> {
    let nv = header
        .elements
        .iter()
        .find(|e| e.name == "vertex")
        .map_or(0, |e| e.count);
    let mut positions: Vec<Vec3> = Vec::new();
    let mut faces = FaceList::new();
    let mut buf = Vec::new();
    for el in &header.elements {
        let is_vertex = el.name == "vertex";
        let is_face = el.name == "face";
        // Which property is x, y, z (vertex) or the index list (face).
        let mut xyz = [usize::MAX; 3];
        let mut list = usize::MAX;
        if is_vertex {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                let Some(i) = el.props.iter().position(|p| p.name == *axis) else {
                    return Err(Error::parse(
                        path,
                        Location::File,
                        format!("the vertex element has no '{axis}' property"),
                    ));
                };
                if matches!(el.props[i].kind, Kind::List { .. }) {
                    return Err(Error::parse(
                        path,
                        Location::File,
                        format!("vertex property '{axis}' is a list, expected a number"),
                    ));
                }
                xyz[k] = i;
            }
            super::try_reserve(&mut positions, el.count.min(body_len), path)?;
        }
        if el.props.is_empty() {
            // Nothing to read, however many instances (a vertex or face element without
            // properties has failed the checks above).
            continue;
        }
        if is_face {
            let Some(i) = el
                .props
                .iter()
                .position(|p| p.name == "vertex_indices" || p.name == "vertex_index")
            else {
                return Err(Error::parse(
                    path,
                    Location::File,
                    "the face element has no 'vertex_indices' (or 'vertex_index') list property",
                ));
            };
            match el.props[i].kind {
                Kind::List { item, .. } if item.is_integer() => list = i,
                _ => {
                    return Err(Error::parse(
                        path,
                        Location::File,
                        format!(
                            "face property '{}' must be a list of integers",
                            el.props[i].name
                        ),
                    ));
                }
            }
        }
        for n in 0..el.count {
            let mut p = [0.0; 3];
            if is_face {
                buf.clear();
            }
            for (pi, prop) in el.props.iter().enumerate() {
                let mut read = |ty: Scalar, what: &dyn Fn() -> String| -> Result<(f64, Location)> {
                    b.read(ty).map_err(|(m, loc)| {
                        Error::parse(path, loc, format!("{m} (reading {})", what()))
                    })
                };
                let what = || format!("property '{}' of {} {n}", prop.name, el.name);
                match prop.kind {
                    Kind::Scalar(ty) => {
                        let (v, loc) = read(ty, &what)?;
                        if let Some(k) = xyz.iter().position(|&i| i == pi) {
                            if let Some(problem) = coordinate_problem(v) {
                                return Err(Error::parse(
                                    path,
                                    loc,
                                    format!("vertex {n} has {problem}"),
                                ));
                            }
                            p[k] = v;
                        }
                    }
                    Kind::List { count, item } => {
                        let (c, loc) = read(count, &what)?;
                        if c < 0.0 {
                            return Err(Error::parse(
                                path,
                                loc,
                                format!("negative list length {c} ({})", what()),
                            ));
                        }
                        let c = c as usize;
                        if pi == list && c < 3 {
                            return Err(Error::parse(
                                path,
                                loc,
                                format!("face {n} has {c} vertices; a face needs at least 3"),
                            ));
                        }
                        for _ in 0..c {
                            let (v, loc) = read(item, &what)?;
                            if pi == list {
                                if v < 0.0 || v >= nv as f64 {
                                    return Err(Error::parse(
                                        path,
                                        loc,
                                        format!(
                                            "face {n} refers to vertex {v}, but the file has {nv} vertices"
                                        ),
                                    ));
                                }
                                buf.push(v as usize);
                            }
                        }
                    }
                }
            }
            if is_vertex {
                positions.push(Vec3::new(p[0], p[1], p[2]));
            }
            if is_face {
                faces.push(&buf);
            }
        }
    }
    super::finish(path, positions, faces, false)
}

/// A per-face scalar property to write: `values[f]` for face `f`, stored as `double`, or as
/// `float` with `single_precision`.
#[derive(Debug, Clone, Copy)]
pub struct FaceScalar<'a> {
    /// Property name (ASCII, no spaces).
    pub name: &'a str,
    /// One value per face.
    pub values: &'a [f64],
    /// Store as `float` instead of `double`.
    pub single_precision: bool,
}

/// The mesh as PLY with each face's planarity (percent) as `planarity` (double) and as
/// `quality` (float, the face property MeshLab maps to colour).
pub fn to_bytes_with_planarity(mesh: &PolyMesh, encoding: Encoding) -> Vec<u8> {
    let planarity = crate::quality::face_planarity(mesh);
    let scalars = [
        FaceScalar {
            name: "planarity",
            values: &planarity,
            single_precision: false,
        },
        FaceScalar {
            name: "quality",
            values: &planarity,
            single_precision: true,
        },
    ];
    // Cannot fail: the names are valid and there is one value per face.
    to_bytes(mesh, &scalars, encoding).unwrap_or_default()
}

/// The mesh as PLY: `double` x, y, z; the face list as `uchar`/`uint` count (uchar when every
/// face has at most 255 vertices, which all common readers accept) and `int`/`uint` indices;
/// then the given face scalars.
pub fn to_bytes(
    mesh: &PolyMesh,
    scalars: &[FaceScalar<'_>],
    encoding: Encoding,
) -> Result<Vec<u8>> {
    use std::io::Write;
    for s in scalars {
        if s.name.is_empty()
            || s.name
                .bytes()
                .any(|c| c.is_ascii_whitespace() || !c.is_ascii())
        {
            return Err(Error::invalid_setup(format!(
                "PLY property name '{}' must be non-empty ASCII without spaces",
                s.name
            )));
        }
        if s.values.len() != mesh.num_faces() {
            return Err(Error::invalid_setup(format!(
                "face property '{}' has {} values for {} faces",
                s.name,
                s.values.len(),
                mesh.num_faces()
            )));
        }
    }
    let max_degree = mesh.faces().iter().map(|f| f.len()).max().unwrap_or(0);
    let count_ty = if max_degree <= u8::MAX as usize {
        Scalar::U8
    } else {
        Scalar::U32
    };
    let index_ty = if mesh.num_vertices() <= i32::MAX as usize {
        Scalar::I32
    } else {
        Scalar::U32
    };
    if mesh.num_vertices() > u32::MAX as usize {
        return Err(Error::invalid_setup("PLY indices are at most 32 bits"));
    }
    let mut out = Vec::with_capacity(64 * mesh.num_vertices() + 32 * mesh.num_faces() + 512);
    let format = match encoding {
        Encoding::Ascii => "ascii",
        Encoding::BinaryLittleEndian => "binary_little_endian",
        Encoding::BinaryBigEndian => "binary_big_endian",
    };
    let _ = write!(
        out,
        "ply\nformat {format} 1.0\ncomment written by polyaffine\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nelement face {}\nproperty list {} {} vertex_indices\n",
        mesh.num_vertices(),
        mesh.num_faces(),
        count_ty.name(),
        index_ty.name()
    );
    for s in scalars {
        let ty = if s.single_precision {
            "float"
        } else {
            "double"
        };
        let _ = writeln!(out, "property {ty} {}", s.name);
    }
    out.extend_from_slice(b"end_header\n");
    let be = encoding == Encoding::BinaryBigEndian;
    // Integers are written in the declared type; the range checks above make `as` exact.
    let put_u32 = |out: &mut Vec<u8>, v: u32| {
        out.extend_from_slice(&if be { v.to_be_bytes() } else { v.to_le_bytes() })
    };
    let put_f64 = |out: &mut Vec<u8>, v: f64| {
        out.extend_from_slice(&if be { v.to_be_bytes() } else { v.to_le_bytes() })
    };
    let put_f32 = |out: &mut Vec<u8>, v: f32| {
        out.extend_from_slice(&if be { v.to_be_bytes() } else { v.to_le_bytes() })
    };
    match encoding {
        Encoding::Ascii => {
            for p in &mesh.positions {
                super::push_point(&mut out, p);
            }
            for (f, face) in mesh.faces().iter().enumerate() {
                let _ = write!(out, "{}", face.len());
                for v in face {
                    let _ = write!(out, " {v}");
                }
                for s in scalars {
                    out.push(b' ');
                    if s.single_precision {
                        let _ = write!(out, "{:?}", s.values[f] as f32);
                    } else {
                        super::push_f64(&mut out, s.values[f]);
                    }
                }
                out.push(b'\n');
            }
        }
        _ => {
            for p in &mesh.positions {
                put_f64(&mut out, p.x);
                put_f64(&mut out, p.y);
                put_f64(&mut out, p.z);
            }
            for (f, face) in mesh.faces().iter().enumerate() {
                if count_ty == Scalar::U8 {
                    out.push(face.len() as u8);
                } else {
                    put_u32(&mut out, face.len() as u32);
                }
                for &v in face {
                    // i32 and u32 share the bit pattern for values below 2^31.
                    put_u32(&mut out, v as u32);
                }
                for s in scalars {
                    if s.single_precision {
                        put_f32(&mut out, s.values[f] as f32);
                    } else {
                        put_f64(&mut out, s.values[f]);
                    }
                }
            }
        }
    }
    Ok(out)
}
