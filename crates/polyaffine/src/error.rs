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

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The operating system refused a read or write.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A mesh or setup file is malformed.
    #[error("{}{}{}: {message}", path.display(), if matches!(location, Location::File) { "" } else { ":" }, location)]
    Parse {
        path: PathBuf,
        location: Location,
        message: String,
    },
    /// A mesh violates an invariant the operation needs (index out of range, NaN, degree < 3,
    /// degenerate face, mismatched connectivity, ...). The message names the element.
    #[error("invalid mesh: {0}")]
    InvalidMesh(String),
    /// An impossible or inconsistent setup (empty ROI, missing vertex, handle outside ROI, ...).
    #[error("invalid setup: {0}")]
    InvalidSetup(String),
    /// A numerical method could not proceed (e.g. a factorization broke down).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

impl Error {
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

pub type Result<T, E = Error> = std::result::Result<T, E>;
