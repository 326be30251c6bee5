//! Helpers shared by subcommands: output-path safety.

use polyaffine::{Error, Result};
use std::path::Path;

/// Refuses to write `output` if it is one of the `inputs` (a command never overwrites its
/// input unless asked).
#[allow(dead_code)]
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
