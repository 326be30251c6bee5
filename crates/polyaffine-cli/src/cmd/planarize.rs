//! `polyaffine planarize MESH -o OUT [--tol PERCENT] [--fixed SETUP.json] [--closeness W]
//! [--fairness W] [--max-iters N] [--least-movement] [--report REPORT.json]`: make every
//! face planar; with `--least-movement`, at a KKT point of the least-movement problem. Everything is validated and solved before anything is written.
//! An impossible fixed set is not an error: the best least-squares result is written, the
//! report says `"converged": false`, and the exit code is 0.

use crate::common::{check_outputs, write_mesh_and_report};
use polyaffine::io::read_mesh;
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::Setup;
use polyaffine::{Error, Result, Topology};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj, .off or .ply)
    pub mesh: PathBuf,
    /// Output mesh (.obj, .off or .ply)
    #[arg(short, long)]
    pub output: PathBuf,
    /// Target planarity of every face, in percent (the paper's measure)
    #[arg(long, default_value_t = 1e-8)]
    pub tol: f64,
    /// Setup JSON (same format as `deform`): handle vertices and vertices outside the ROI
    /// stay fixed; transformed handles move to their targets first
    #[arg(long)]
    pub fixed: Option<PathBuf>,
    /// Weight of the closeness term (vertex movement), on a unit-diagonal copy of the mesh
    #[arg(long, default_value_t = 1.0)]
    pub closeness: f64,
    /// Weight of the fairness term (smoothness of the correction; 0 disables it)
    #[arg(long, default_value_t = 0.0)]
    pub fairness: f64,
    /// Iteration limit
    #[arg(long, default_value_t = 100)]
    pub max_iters: usize,
    /// Continue to a first-order optimum of the least-movement problem (KKT point; slower)
    #[arg(long)]
    pub least_movement: bool,
    /// Write the report as JSON to this file
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Print the report as JSON on stdout
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> Result<()> {
    let mut inputs = vec![args.mesh.as_path()];
    if let Some(f) = &args.fixed {
        inputs.push(f.as_path());
    }
    check_outputs(&args.output, args.report.as_deref(), &inputs)?;
    let mesh = read_mesh(&args.mesh)?.mesh;
    let (fixed, targets) = match &args.fixed {
        None => (Vec::new(), None),
        Some(path) => {
            let topo = Topology::new(mesh.faces(), mesh.num_vertices());
            let setup = Setup::load(path)?
                .resolve(&mesh, &topo)
                .map_err(|e| in_file(path, e))?;
            let (fixed, targets) = setup.fixed_targets(&mesh.positions);
            (fixed, Some(targets))
        }
    };
    let options = PlanarizeOptions {
        tolerance: args.tol,
        closeness: args.closeness,
        fairness: args.fairness,
        fixed,
        max_iterations: args.max_iters,
        least_movement: args.least_movement,
    };
    let (setup_ms, result) = crate::common::with_spinner("planarizing", || {
        let planarizer = Planarizer::new(&mesh, &options);
        let setup_ms = crate::report::elapsed_ms();
        (
            setup_ms,
            planarizer.and_then(|mut p| p.solve(&mesh.positions, targets.as_deref())),
        )
    });
    let result = result?;
    let out = mesh.with_positions(result.positions)?;
    let r = &result.report;
    // The planarizer factors its system anew in every iteration: the factorizations are
    // inside per_iteration, there is no separate factorize phase.
    let per_iteration = (r.iterations > 0).then(|| r.time_ms / r.iterations as f64);
    let report = crate::report::Report::about(&args.mesh)
        .merge(r)?
        .without("time_ms")
        .timings(crate::report::Timings::command(
            Some(setup_ms),
            None,
            per_iteration,
        ))?;
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), &report)?;
    report.print_if(args.json)?;
    use crate::human::{converged, count, duration_ms, number, percent};
    if crate::human::planarity_applies(&mesh) {
        eprintln!(
            "planarize: {} ({}), planarity max {}, mean {} (input max {}, mean {}), vertices moved at most {} of the diagonal (mean {}), {}",
            count(r.iterations, "iteration"),
            converged(r.converged),
            percent(r.output_planarity.max),
            percent(r.output_planarity.mean),
            percent(r.input_planarity.max),
            percent(r.input_planarity.mean),
            number(r.max_displacement),
            number(r.mean_displacement),
            duration_ms(crate::report::elapsed_ms())
        );
    } else {
        eprintln!(
            "planarize: nothing to do: planarity does not apply (only triangles, which are always planar)"
        );
    }
    if let Some(m) = &r.message {
        eprintln!("warning: {m}");
    }
    Ok(())
}

/// Setup problems are reported against the setup file.
fn in_file(path: &std::path::Path, e: Error) -> Error {
    match e {
        Error::InvalidSetup { key, message } => Error::InvalidSetup {
            key,
            message: format!("{}: {message}", path.display()),
        },
        other => other,
    }
}
