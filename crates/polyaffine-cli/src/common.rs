//! Helpers shared by subcommands: output-path safety and writing outputs.
//!
//! Every command checks all of its output paths before doing any work (they must not be an
//! input, must differ from each other, and must be writable places: an existing parent
//! directory, not a directory themselves), then writes all outputs as one atomic group.
//! Paths are compared as files, not as strings (`./o.obj` is `o.obj`, a symlink is its
//! target).

use polyaffine::{Error, Result};

/// The setup "key" of an error about the command line (an option, an output path), so
/// that `main` does not present it as an "invalid setup".
pub const USAGE: &str = "command line";

/// An error about the command's arguments (see [`USAGE`]).
pub fn usage_error(message: String) -> Error {
    Error::invalid_setup_key(USAGE, message)
}
use std::path::{Path, PathBuf};

/// What `path` names as a file: the canonical path if it exists, else the canonical parent
/// directory joined with the file name, else the absolute path as written.
pub fn file_key(path: &Path) -> PathBuf {
    if let Ok(p) = path.canonicalize() {
        return p;
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let (Ok(dir), Some(name)) = (parent.canonicalize(), path.file_name()) {
        return dir.join(name);
    }
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

/// Refuses to write `output` if it is one of the `inputs` (a command never overwrites its
/// input).
pub fn ensure_not_input(output: &Path, inputs: &[&Path]) -> Result<()> {
    let out = file_key(output);
    for input in inputs {
        if file_key(input) == out {
            return Err(usage_error(format!(
                "refusing to overwrite the input {} with the output {} (choose another output path)",
                input.display(),
                output.display()
            )));
        }
    }
    Ok(())
}

/// A file output must go into an existing directory and must not be a directory itself.
fn ensure_writable_file(path: &Path) -> Result<()> {
    if path.is_dir() {
        return Err(usage_error(format!(
            "the output {} is a directory, not a file",
            path.display()
        )));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        // Blame the missing directory, by name (the OS error would name neither).
        return Err(Error::io(
            parent,
            std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!(
                    "the directory does not exist (needed for the output {}; create it first)",
                    path.display()
                ),
            ),
        ));
    }
    Ok(())
}

/// Checks a set of file outputs before any work: each is writable, none is an input, and
/// no two are the same file.
pub fn check_files(outputs: &[&Path], inputs: &[&Path]) -> Result<()> {
    let mut keys: Vec<(PathBuf, &Path)> = Vec::with_capacity(outputs.len());
    for out in outputs {
        ensure_writable_file(out)?;
        ensure_not_input(out, inputs)?;
        let key = file_key(out);
        if let Some((_, other)) = keys.iter().find(|(k, _)| *k == key) {
            return Err(usage_error(format!(
                "two outputs are the same file: {} and {}",
                other.display(),
                out.display()
            )));
        }
        keys.push((key, out));
    }
    Ok(())
}

/// The checks every command that writes a mesh (and optionally a JSON report) makes before
/// doing any work: neither output may be an input, the two outputs must differ, both must be
/// writable, and the mesh format must be known from the extension.
pub fn check_outputs(output: &Path, report: Option<&Path>, inputs: &[&Path]) -> Result<()> {
    polyaffine::io::Format::from_path(output)?;
    let mut outputs = vec![output];
    outputs.extend(report);
    check_files(&outputs, inputs)
}

/// Checks an output directory that will receive `names` before any work: it is not an
/// existing file, and none of the files it will hold is an input or an existing directory.
pub fn check_dir_outputs(dir: &Path, names: &[String], inputs: &[&Path]) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        return Err(usage_error(format!(
            "{} exists and is not a directory",
            dir.display()
        )));
    }
    ensure_not_input(dir, inputs)?;
    for name in names {
        let path = dir.join(name);
        if path.is_dir() {
            return Err(usage_error(format!(
                "the output {} is a directory, not a file",
                path.display()
            )));
        }
        ensure_not_input(&path, inputs)?;
    }
    Ok(())
}

/// Writes a JSON text atomically (temporary file, then rename).
pub fn write_json(path: &Path, text: &str) -> Result<()> {
    let mut bytes = text.as_bytes().to_vec();
    if !text.ends_with('\n') {
        bytes.push(b'\n');
    }
    polyaffine::io::write_atomic(path, &bytes)
}

/// Writes the output mesh and, if asked, its JSON report, as one atomic group: both are
/// encoded (and the report checked for non-finite numbers) first, so any failure leaves no
/// output at all.
pub fn write_mesh_and_report(
    output: &Path,
    mesh: &polyaffine::PolyMesh,
    report_path: Option<&Path>,
    report: &crate::report::Report,
) -> Result<()> {
    let text = report.text()?;
    let mesh_bytes = polyaffine::io::mesh_bytes(output, mesh)?;
    let mut files: Vec<(&Path, &[u8])> = vec![(output, &mesh_bytes)];
    if let Some(path) = report_path {
        files.push((path, text.as_bytes()));
    }
    polyaffine::io::write_group_atomic(&files)
}

/// Encodes meshes as the files `name` in a directory (format by the name's extension).
pub fn mesh_files(meshes: &[(String, polyaffine::PolyMesh)]) -> Result<Vec<(String, Vec<u8>)>> {
    meshes
        .iter()
        .map(|(name, m)| {
            Ok((
                name.clone(),
                polyaffine::io::mesh_bytes(Path::new(name), m)?,
            ))
        })
        .collect()
}

/// Runs `work` with a spinner on stderr (drawn only on a terminal): for steps that take
/// seconds on large meshes and report no progress of their own.
pub fn with_spinner<T>(message: &str, work: impl FnOnce() -> T) -> T {
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_message(message.to_string());
    spinner.enable_steady_tick(std::time::Duration::from_millis(120));
    let out = work();
    spinner.finish_and_clear();
    out
}

/// A directory output that a command owns whole: `interpolate`'s frames and `explore`'s
/// modes or grid. Before any work, [`OwnedDir::check`] accepts a new or empty directory or
/// one that holds only this command's own earlier output (every entry's name is one the
/// command writes) and no input; anything else is refused. [`OwnedDir::replace`] then
/// replaces the earlier output whole, so no stale frame or mode of a longer earlier run
/// survives next to a report that no longer lists it.
pub struct OwnedDir<'a> {
    pub dir: &'a Path,
    /// The command, for the message.
    pub command: &'a str,
    /// Whether a file name is one the command writes.
    pub owns: fn(&str) -> bool,
}

impl OwnedDir<'_> {
    pub fn check(&self, names: &[String], inputs: &[&Path]) -> Result<()> {
        check_dir_outputs(self.dir, names, inputs)?;
        if !self.dir.is_dir() {
            return Ok(());
        }
        let key = file_key(self.dir);
        if let Some(input) = inputs.iter().find(|i| file_key(i).starts_with(&key)) {
            return Err(usage_error(format!(
                "the output directory {} holds the input {}: {} replaces the directory whole, \
                 choose another output directory",
                self.dir.display(),
                input.display(),
                self.command
            )));
        }
        let entries = std::fs::read_dir(self.dir).map_err(|e| Error::io(self.dir, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| Error::io(self.dir, e))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let is_file = entry.file_type().is_ok_and(|t| t.is_file());
            if !(is_file && (self.owns)(&name)) {
                return Err(usage_error(format!(
                    "-o {}: exists and holds {name}, which is not an earlier `{}` output; choose \
                     a new or empty output directory ({} replaces its own earlier output whole)",
                    self.dir.display(),
                    self.command,
                    self.command
                )));
            }
        }
        Ok(())
    }

    /// Writes `files` as the directory's whole content: staged in a sibling directory,
    /// then swapped in for the earlier output, which is removed.
    pub fn replace(&self, files: &[(String, Vec<u8>)]) -> Result<()> {
        if !self.dir.exists() {
            return polyaffine::io::write_dir_atomic(self.dir, files);
        }
        // The canonical path: `-o .` or `-o out/` still has a name and a parent.
        let dir = file_key(self.dir);
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let sibling = |what: &str| {
            dir.with_file_name(format!(".{name}.polyaffine-{what}-{}", std::process::id()))
        };
        let (new, old) = (sibling("new"), sibling("old"));
        polyaffine::io::write_dir_atomic(&new, files)?;
        std::fs::rename(&dir, &old).map_err(|e| {
            let _ = std::fs::remove_dir_all(&new);
            Error::io(self.dir, e)
        })?;
        if let Err(e) = std::fs::rename(&new, &dir) {
            let _ = std::fs::rename(&old, &dir);
            let _ = std::fs::remove_dir_all(&new);
            return Err(Error::io(self.dir, e));
        }
        std::fs::remove_dir_all(&old).map_err(|e| Error::io(&old, e))
    }
}

/// `name` is `prefix` + digits/underscores + `.obj|.off|.ply`.
pub fn is_numbered_mesh(name: &str, prefix: &str, suffixes: &[&str]) -> bool {
    let Some(rest) = name.strip_prefix(prefix) else {
        return false;
    };
    let Some((stem, ext)) = rest.rsplit_once('.') else {
        return false;
    };
    let stem = suffixes
        .iter()
        .find_map(|s| stem.strip_suffix(s))
        .unwrap_or(stem);
    matches!(ext, "obj" | "off" | "ply")
        && !stem.is_empty()
        && stem.chars().all(|c| c.is_ascii_digit() || c == '_')
}

/// `--format` and the output path must agree, in every command: a file output takes its
/// format from its extension, so a different `--format` is an error; a directory output
/// whose name ends in a mesh extension is refused too (`-o pt.off` where a directory is
/// meant).
pub fn check_format_agrees(format: Option<&str>, output: &Path, output_is_dir: bool) -> Result<()> {
    let ext = output
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let mesh_ext = ext
        .as_deref()
        .filter(|e| matches!(*e, "obj" | "off" | "ply"));
    match (output_is_dir, format, mesh_ext) {
        (true, _, Some(e)) => Err(usage_error(format!(
            "-o {} names the output directory, but ends in .{e} like a mesh file; give a \
             directory name (the meshes' format is --format)",
            output.display()
        ))),
        (false, Some(f), Some(e)) if f != e => Err(usage_error(format!(
            "--format {f} disagrees with -o {}: a mesh file's format is its extension; drop \
             --format or name the file .{f}",
            output.display()
        ))),
        _ => Ok(()),
    }
}
