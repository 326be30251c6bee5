//! `polyaffine`: a thin command-line front end over the polyaffine library. Every
//! subcommand parses arguments, calls the library, and writes files/reports; all maths
//! lives in the library. Any error prints one message and exits with code 2, and no
//! output file is written.

mod cmd;
mod common;
mod finite;
mod human;
mod report;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "polyaffine", version, about = "Design polyhedral (planar-face) meshes with per-face affine maps", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Counts, topology, orientation/manifold checks and planarity of a mesh
    Info(cmd::info::Args),
    /// Write an exactly planar generated mesh
    Generate(cmd::generate::Args),
    /// Run the main job on an embedded default mesh
    Demo(cmd::demo::Args),
    /// Handle-driven ARAP/ASAP deformation with exact planarity (paper §3)
    Deform(cmd::deform::Args),
    /// Make every face planar (to --tol, default 1e-8 %); with --least-movement, at a KKT point of least vertex movement
    Planarize(cmd::planarize::Args),
    /// Interpolate, extrapolate or blend meshes of the same connectivity (paper §4)
    Interpolate(cmd::interpolate::Args),
    /// Explore the shape space of planar meshes: modes, planes, grids (paper §5)
    Explore(cmd::explore::Args),
    /// The paper's Fig. 1: one edit by polyaffine, vertex ARAP and a first-order step
    Compare(cmd::compare::Args),
    /// Draw meshes side by side to a PNG, faces coloured by planarity
    Render(cmd::render::Args),
    /// The interactive editor in the browser (127.0.0.1 only)
    Serve(cmd::serve::Args),
    /// Release-mode benchmarks (JSON lines)
    Bench(cmd::bench::Args),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell)
    Completions(cmd::completions::Args),
    /// Print the manual page, or write one per command with --dir
    Man(cmd::man::Args),
    /// Convert between formats, optionally welding, dropping unused vertices, orienting
    Convert(cmd::convert::Args),
}

/// Unix conventions the Rust runtime does not follow by default: a closed stdout pipe
/// (`polyaffine info m.obj --json | head -1`) ends the process quietly through SIGPIPE
/// instead of a panic, and SIGINT/SIGTERM remove the temporary files of writes in progress
/// before exiting with 128 + the signal number.
fn install_signal_handling() {
    // SAFETY: restoring the default disposition of SIGPIPE before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    use signal_hook::consts::{SIGINT, SIGTERM};
    if let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) {
        std::thread::spawn(move || {
            if let Some(sig) = signals.forever().next() {
                polyaffine::io::remove_temporaries_and_exit(128 + sig);
            }
        });
    }
}

fn main() {
    report::start_clock();
    install_signal_handling();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Info(a) => cmd::info::run(a),
        Command::Generate(a) => cmd::generate::run(a),
        Command::Demo(a) => cmd::demo::run(a),
        Command::Deform(a) => cmd::deform::run(a),
        Command::Planarize(a) => cmd::planarize::run(a),
        Command::Interpolate(a) => cmd::interpolate::run(a),
        Command::Explore(a) => cmd::explore::run(a),
        Command::Compare(a) => cmd::compare::run(a),
        Command::Render(a) => cmd::render::run(a),
        Command::Serve(a) => cmd::serve::run(a),
        Command::Bench(a) => cmd::bench::run(a),
        Command::Completions(a) => {
            cmd::completions::run(a, <Cli as clap::CommandFactory>::command())
        }
        Command::Convert(a) => cmd::convert::run(a),
        Command::Man(a) => cmd::man::run(a, <Cli as clap::CommandFactory>::command()),
    };
    if let Err(e) = result {
        // Messages may quote paths and file contents: never pass control bytes through.
        eprintln!("error: {}", polyaffine::error::escape_control(&blamed(&e)));
        std::process::exit(2);
    }
}

/// The message of a failed command, blaming the right thing: an invalid option or output
/// path (the key `common::USAGE`, or a message that starts with the option,
/// `--max-iters …`) is not an "invalid setup", whatever library variant carried it.
fn blamed(e: &polyaffine::Error) -> String {
    match e {
        polyaffine::Error::InvalidSetup { key, message }
            if key.as_deref() == Some(common::USAGE)
                || message.starts_with("--")
                || message.starts_with("-o ") =>
        {
            message.clone()
        }
        other => other.to_string(),
    }
}
