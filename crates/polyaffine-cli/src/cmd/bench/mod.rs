//! `polyaffine bench ...`: release-mode benchmarks that print one JSON line per run, so the
//! README figures can be reproduced with a single command. Speed is measured here, never in
//! unit tests.

pub mod deform;
pub mod drag;
pub mod explore;
pub mod interpolate;
pub mod load;
pub mod planarize;
pub mod render;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub which: Which,
}

#[derive(clap::Subcommand)]
pub enum Which {
    /// Bend benchmark of the deformation solver
    Deform(deform::Args),
    /// Scripted handle drag through the editor's session code
    Drag(drag::Args),
    /// Shape-space precomputation (null space, Hessian, modes)
    Explore(explore::Args),
    /// Time per interpolation frame vs one deformation iteration
    Interpolate(interpolate::Args),
    /// Read a mesh and build its topology
    Load(load::Args),
    /// Planarize meshes to 1e-8 %
    Planarize(planarize::Args),
    /// Draw a mesh to a picture (planarity colours, 1024x768)
    Render(render::Args),
}

pub fn run(args: Args) -> polyaffine::Result<()> {
    match args.which {
        Which::Deform(a) => deform::run(a),
        Which::Drag(a) => drag::run(a),
        Which::Explore(a) => explore::run(a),
        Which::Interpolate(a) => interpolate::run(a),
        Which::Load(a) => load::run(a),
        Which::Planarize(a) => planarize::run(a),
        Which::Render(a) => render::run(a),
    }
}

/// Median wall-clock milliseconds of `runs` calls of `f` (after one warm-up call).
pub fn median_ms<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut last = f();
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs.max(1) {
        let t = std::time::Instant::now();
        last = f();
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    (median(times), last)
}

/// The (upper) median of `values`; NaN for none.
pub fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}
