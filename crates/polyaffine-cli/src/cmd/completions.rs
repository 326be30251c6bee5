//! `polyaffine completions SHELL`: the shell completion script (clap_complete) on stdout,
//! e.g. `polyaffine completions bash > ~/.local/share/bash-completion/completions/polyaffine`.

use polyaffine::{Error, Result};
use std::io::Write as _;

#[derive(clap::Args)]
pub struct Args {
    /// The shell to write a completion script for
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// `cli` is the whole command tree (`Cli::command()`), so the script knows every option.
pub fn run(args: Args, mut cli: clap::Command) -> Result<()> {
    let name = cli.get_name().to_string();
    // Into a buffer first: clap_complete panics on a write error (e.g. a closed pipe),
    // and a command reports errors instead.
    let mut script = Vec::new();
    clap_complete::generate(args.shell, &mut cli, name, &mut script);
    std::io::stdout()
        .write_all(&script)
        .map_err(|e| Error::io(std::path::Path::new("<stdout>"), e))
}
