//! The one error type of the library. Every message names what went wrong and where
//! (file, line or byte, element index), so the CLI can print it verbatim and exit 2.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where in an input a problem was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// 1-based line number of a text file.
    Line(usize),
    /// 0-based byte offset into a (binary) file.
    Byte(u64),
    /// The problem is about the file as a whole (empty, unknown format, ...).
    File,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(l) => write!(f, "line {l}"),
            Location::Byte(b) => write!(f, "byte {b}"),
            Location::File => Ok(()),
        }
    }
}

/// The mesh element an [`Error::InvalidMesh`] is about, so a caller can select or highlight it
/// without parsing the message. Indices are 0-based, as in [`crate::PolyMesh`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Element {
    /// Vertex `i` (its position, or its use by the faces).
    Vertex(usize),
    /// Face `i` (its degree, its vertex indices, its shape).
    Face(usize),
    /// The edge between vertices `a` and `b` (e.g. shared by more than two faces).
    Edge(usize, usize),
    /// The mesh as a whole (no faces, zero extent, counts that do not match another mesh).
    Mesh,
}

/// Everything that can go wrong in the library. Match on the variant to react to a class of
/// failure; the fields say where; `Display` gives the whole message for a person.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The operating system refused a read or write.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory the operation was about.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// A mesh or setup file is malformed.
    #[error("{}{}{}: {message}", path.display(), if matches!(location, Location::File) { "" } else { ":" }, location)]
    Parse {
        /// The file being read.
        path: PathBuf,
        /// Where in the file.
        location: Location,
        /// What is wrong there (control characters escaped).
        message: String,
    },
    /// A mesh violates an invariant the operation needs (index out of range, NaN, degree < 3,
    /// degenerate face, mismatched connectivity, ...). Build it with [`Error::invalid_mesh`].
    #[error("invalid mesh: {message}")]
    InvalidMesh {
        /// The offending element ([`Element::Mesh`] when it is the mesh as a whole).
        element: Element,
        /// The reason, naming the element as the user counts it (e.g. "face 3 has 2 vertices").
        message: String,
    },
    /// An impossible or inconsistent setup or option (empty ROI, missing vertex, handle
    /// outside ROI, a parameter out of range, ...). Build it with [`Error::invalid_setup`] or
    /// [`Error::invalid_setup_key`].
    #[error("invalid setup: {message}")]
    InvalidSetup {
        /// The setup key or option at fault (e.g. `"roi"`, `"handles[1].rotate"`,
        /// `"--max-iters"`), when one is to blame.
        key: Option<String>,
        /// The reason, for a person.
        message: String,
    },
    /// A numerical method could not proceed (e.g. a factorization broke down).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

impl Error {
    /// An operating-system failure on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Error::Io {
            path: path.to_path_buf(),
            source,
        }
    }
    /// A located error; control characters in `message` (which may quote the file) are
    /// escaped.
    pub fn parse(path: &Path, location: Location, message: impl Into<String>) -> Self {
        Error::Parse {
            path: path.to_path_buf(),
            location,
            message: escape_control(&message.into()),
        }
    }
    /// An [`Error::InvalidMesh`] about `element`.
    pub fn invalid_mesh(element: Element, message: impl Into<String>) -> Self {
        Error::InvalidMesh {
            element,
            message: message.into(),
        }
    }
    /// An [`Error::InvalidSetup`] that blames no single key.
    pub fn invalid_setup(message: impl Into<String>) -> Self {
        Error::InvalidSetup {
            key: None,
            message: message.into(),
        }
    }
    /// An [`Error::InvalidSetup`] about the setup key or option `key`.
    pub fn invalid_setup_key(key: impl Into<String>, message: impl Into<String>) -> Self {
        Error::InvalidSetup {
            key: Some(key.into()),
            message: message.into(),
        }
    }
    /// The message of an [`Error::InvalidMesh`] or [`Error::InvalidSetup`], or the whole
    /// `Display` text of any other error.
    pub fn message(&self) -> String {
        match self {
            Error::InvalidMesh { message, .. } | Error::InvalidSetup { message, .. } => {
                message.clone()
            }
            other => other.to_string(),
        }
    }
}

/// `text` with control characters (C0, DEL, C1) written as `\u{..}` escapes, so that bytes
/// quoted from a file or a path cannot move the cursor or recolour the terminal.
pub fn escape_control(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// `Result` with the library's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
