//! Helpers shared by subcommands: output-path safety and writing outputs.
//!
//! Every command checks all of its output paths before doing any work (they must not be an
//! input, must differ from each other, and must be writable places: an existing parent
//! directory, not a directory themselves), then writes all outputs as one atomic group.
//! Paths are compared as files, not as strings (`./o.obj` is `o.obj`, a symlink is its
//! target).

use polyaffine::{Error, Result};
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
            return Err(Error::invalid_setup(format!(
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
        return Err(Error::invalid_setup(format!(
            "the output {} is a directory, not a file",
            path.display()
        )));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(Error::invalid_setup(format!(
            "cannot write {}: the directory {} does not exist",
            path.display(),
            parent.display()
        )));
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
            return Err(Error::invalid_setup(format!(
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
        return Err(Error::invalid_setup(format!(
            "{} exists and is not a directory",
            dir.display()
        )));
    }
    ensure_not_input(dir, inputs)?;
    for name in names {
        let path = dir.join(name);
        if path.is_dir() {
            return Err(Error::invalid_setup(format!(
                "the output {} is a directory, not a file",
                path.display()
            )));
        }
        ensure_not_input(&path, inputs)?;
    }
    Ok(())
}

/// A report as pretty JSON, refusing non-finite numbers (serde_json would write `null`).
pub fn report_json<R: serde::Serialize + ?Sized>(report: &R) -> Result<String> {
    crate::finite::check(report).map_err(|e| {
        Error::Numerical(format!(
            "the result is not finite ({e}); nothing was written"
        ))
    })?;
    let mut text = serde_json::to_string_pretty(report)
        .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))?;
    text.push('\n');
    Ok(text)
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
pub fn write_mesh_and_report<R: serde::Serialize>(
    output: &Path,
    mesh: &polyaffine::PolyMesh,
    report_path: Option<&Path>,
    report: &R,
) -> Result<()> {
    let text = report_json(report)?;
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
