//! `polyaffine`: a thin command-line front end over the polyaffine library. Every
//! subcommand parses arguments, calls the library, and writes files/reports; all maths
//! lives in the library. Any error prints one message and exits with code 2, and no
//! output file is written.

mod cmd;
mod common;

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
    /// Make every face planar (to round-off) with the least vertex movement
    Planarize(cmd::planarize::Args),
    /// Interpolate, extrapolate or blend meshes of the same connectivity (paper §4)
    Interpolate(cmd::interpolate::Args),
    /// Explore the shape space of planar meshes: modes, planes, grids (paper §5)
    Explore(cmd::explore::Args),
    /// The interactive editor in the browser (127.0.0.1 only)
    Serve(cmd::serve::Args),
    /// Release-mode benchmarks (JSON lines)
    Bench(cmd::bench::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Info(a) => cmd::info::run(a),
        Command::Generate(a) => cmd::generate::run(a),
        Command::Demo(a) => cmd::demo::run(a),
        Command::Deform(a) => cmd::deform::run(a),
        Command::Planarize(a) => cmd::planarize::run(a),
        Command::Interpolate(a) => cmd::interpolate::run(a),
        Command::Explore(a) => cmd::explore::run(a),
        Command::Serve(a) => cmd::serve::run(a),
        Command::Bench(a) => cmd::bench::run(a),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
