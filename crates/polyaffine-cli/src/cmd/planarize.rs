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
    /// Write the report as JSON
    #[arg(long)]
    pub report: Option<PathBuf>,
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
    let result = crate::common::with_spinner("planarizing", || {
        Planarizer::new(&mesh, &options)?.solve(&mesh.positions, targets.as_deref())
    })?;
    let out = mesh.with_positions(result.positions)?;
    let r = &result.report;
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), r)?;
    eprintln!(
        "{} iterations ({}), planarity max {:.3e} % mean {:.3e} % (input {:.3e} % / {:.3e} %), displacement max {:.3e} mean {:.3e} × diagonal, {:.1} ms",
        r.iterations,
        if r.converged {
            "converged"
        } else {
            "NOT converged"
        },
        r.output_planarity.max,
        r.output_planarity.mean,
        r.input_planarity.max,
        r.input_planarity.mean,
        r.max_displacement,
        r.mean_displacement,
        r.time_ms
    );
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
