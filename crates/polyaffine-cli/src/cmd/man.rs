//! `polyaffine man [--dir DIR]`: manual pages (clap_mangen) from the same definitions as
//! `--help`. Without `--dir`, polyaffine(1) on stdout; with it, one page per command
//! (polyaffine.1, polyaffine-deform.1, ...) written atomically into DIR.

use polyaffine::{Error, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Write polyaffine.1 and one page per subcommand into this directory (created if
    /// missing) instead of printing polyaffine.1 on stdout
    #[arg(long, value_name = "DIR")]
    pub dir: Option<PathBuf>,
}

pub fn run(args: Args, cli: clap::Command) -> Result<()> {
    let mut cli = cli.disable_help_subcommand(true);
    // Building propagates the display names ("polyaffine-deform") the page names use.
    cli.build();
    let Some(dir) = args.dir else {
        let page = render(&cli)?;
        use std::io::Write as _;
        return std::io::stdout()
            .write_all(&page)
            .map_err(|e| Error::io(std::path::Path::new("<stdout>"), e));
    };
    // Render every page first, so that nothing is written if one fails.
    let mut pages = Vec::new();
    collect(&cli, &mut pages)?;
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    for (name, page) in &pages {
        polyaffine::io::write_atomic(&dir.join(name), page)?;
    }
    eprintln!("wrote {} manual pages to {}", pages.len(), dir.display());
    Ok(())
}

fn render(cmd: &clap::Command) -> Result<Vec<u8>> {
    let mut page = Vec::new();
    clap_mangen::Man::new(cmd.clone())
        .render(&mut page)
        .map_err(|e| Error::invalid_setup(format!("cannot render the manual page: {e}")))?;
    Ok(page)
}

fn collect(cmd: &clap::Command, pages: &mut Vec<(String, Vec<u8>)>) -> Result<()> {
    let name = clap_mangen::Man::new(cmd.clone()).get_filename();
    pages.push((name, render(cmd)?));
    for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
        collect(sub, pages)?;
    }
    Ok(())
}
