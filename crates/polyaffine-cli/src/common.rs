//! Helpers shared by subcommands: output-path safety.

use polyaffine::{Error, Result};
use std::path::Path;

/// Refuses to write `output` if it is one of the `inputs` (a command never overwrites its
/// input unless asked).
pub fn ensure_not_input(output: &Path, inputs: &[&Path]) -> Result<()> {
    let out = output.canonicalize().ok();
    for input in inputs {
        let same = match (&out, input.canonicalize().ok()) {
            (Some(a), Some(b)) => *a == b,
            _ => output == *input,
        };
        if same {
            return Err(Error::InvalidSetup(format!(
                "refusing to overwrite the input {} (choose another output path)",
                input.display()
            )));
        }
    }
    Ok(())
}

/// Writes a JSON text atomically (temporary file, then rename).
pub fn write_json(path: &Path, text: &str) -> Result<()> {
    let mut bytes = text.as_bytes().to_vec();
    bytes.push(b'\n');
    polyaffine::io::write_atomic(path, &bytes)
}

/// The checks every command that writes a mesh (and optionally a JSON report) makes before
/// doing any work: neither output may be an input, the two outputs must differ, and the
/// mesh format must be known from the extension.
pub fn check_outputs(output: &Path, report: Option<&Path>, inputs: &[&Path]) -> Result<()> {
    ensure_not_input(output, inputs)?;
    if let Some(r) = report {
        ensure_not_input(r, inputs)?;
        if r == output {
            return Err(Error::InvalidSetup(
                "the report and the output mesh must be different files".into(),
            ));
        }
    }
    polyaffine::io::Format::from_path(output)?;
    Ok(())
}

/// Writes the output mesh and, if asked, its JSON report. The report is encoded first, so an
/// encoding failure leaves no output at all.
pub fn write_mesh_and_report<R: serde::Serialize>(
    output: &Path,
    mesh: &polyaffine::PolyMesh,
    report_path: Option<&Path>,
    report: &R,
) -> Result<()> {
    let text = report_path
        .map(|_| serde_json::to_string_pretty(report))
        .transpose()
        .map_err(|e| Error::InvalidSetup(format!("cannot encode the report: {e}")))?;
    polyaffine::io::write_mesh(output, mesh)?;
    if let (Some(path), Some(text)) = (report_path, text) {
        write_json(path, &text)?;
    }
    Ok(())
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
