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
