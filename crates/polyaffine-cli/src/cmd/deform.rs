//! `polyaffine deform MESH --setup SETUP.json [...] -o OUT [--report REPORT.json]`:
//! handle-driven ARAP/ASAP deformation (paper §3). Everything is validated and solved
//! before anything is written; outputs are written atomically.

use crate::common::{check_outputs, write_mesh_and_report};
use polyaffine::deform::{
    DeformOptions, Deformer, Energy, FaceWeighting, PlanarSpaceDeformer, PlanarSpaceOptions, Space,
    SpaceReport,
};
use polyaffine::io::read_mesh;
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::Setup;
use polyaffine::{Error, Result, Topology};
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum EnergyArg {
    Arap,
    Asap,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum WeightArg {
    InverseArea,
    Area,
    Uniform,
}

#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj, .off or .ply)
    pub mesh: PathBuf,
    /// Setup JSON: ROI, handles, planar curves (see README)
    #[arg(long)]
    pub setup: PathBuf,
    /// Fairness energy of the local step
    #[arg(long, value_enum, default_value = "arap")]
    pub energy: EnergyArg,
    /// Weight of the Dirichlet (bending) term; normalized so it means the same on any mesh
    #[arg(long, default_value_t = 1.0)]
    pub lambda: f64,
    /// Stop when the largest vertex move is below TOL × bounding-box diagonal
    #[arg(long, default_value_t = 1e-4)]
    pub tol: f64,
    /// Iteration limit
    #[arg(long, default_value_t = 50)]
    pub max_iters: usize,
    /// Face weights of the rigidity term
    #[arg(long, value_enum, default_value = "inverse-area")]
    pub weights: WeightArg,
    /// Anderson acceleration depth (0 disables it)
    #[arg(long, default_value_t = 5)]
    pub anderson: usize,
    /// Output mesh (.obj, .off or .ply)
    #[arg(short, long)]
    pub output: PathBuf,
    /// Write the solve report as JSON
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// After the affine solve, planarize every face exactly (to 1e-8 %), keeping handles
    /// and vertices outside the ROI fixed: hexagon-heavy and closed meshes, whose handle
    /// edits the affine space can only meet in least squares, then end exactly planar too
    /// (with --space affine; the planar and auto spaces return planar faces already)
    #[arg(long)]
    pub planarize: bool,
    /// Solution space: affine (the paper's affine maps), planar (rigidity energy subject to
    /// exact planarity of every face with a free vertex, handles exact), or auto (affine
    /// when the handles are consistent with it and its faces are planar, else planar)
    #[arg(long, value_enum, default_value = "auto")]
    pub space: SpaceArg,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpaceArg {
    Affine,
    Planar,
    Auto,
}

/// The deform report, plus the planarize report when `--planarize` is given.
#[derive(serde::Serialize)]
struct Report<'a> {
    #[serde(flatten)]
    deform: &'a polyaffine::deform::DeformReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    planarize: Option<&'a polyaffine::planarize::PlanarizeReport>,
    /// With `--space planar|auto`: which space was used and why, and the planar solve.
    #[serde(skip_serializing_if = "Option::is_none")]
    space: Option<&'a SpaceReport>,
}

pub fn options(
    energy: EnergyArg,
    lambda: f64,
    tol: f64,
    max_iters: usize,
    weights: WeightArg,
    anderson: usize,
) -> DeformOptions {
    DeformOptions {
        energy: match energy {
            EnergyArg::Arap => Energy::Arap,
            EnergyArg::Asap => Energy::Asap,
        },
        lambda,
        weighting: match weights {
            WeightArg::InverseArea => FaceWeighting::InverseArea,
            WeightArg::Area => FaceWeighting::Area,
            WeightArg::Uniform => FaceWeighting::Uniform,
        },
        tol,
        max_iters,
        anderson_depth: anderson,
    }
}

pub fn run(args: Args) -> Result<()> {
    let inputs = [args.mesh.as_path(), args.setup.as_path()];
    check_outputs(&args.output, args.report.as_deref(), &inputs)?;
    let mesh = read_mesh(&args.mesh)?.mesh;
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::load(&args.setup)?
        .resolve(&mesh, &topo)
        .map_err(|e| in_file(&args.setup, e))?;
    let opts = options(
        args.energy,
        args.lambda,
        args.tol,
        args.max_iters,
        args.weights,
        args.anderson,
    );
    if args.space != SpaceArg::Affine {
        return run_in_space(&args, &mesh, &setup, &opts);
    }
    let mut deformer = Deformer::new(&mesh, &setup, &opts).map_err(|e| in_file(&args.setup, e))?;
    let targets = deformer.targets_from_setup(&setup);
    // A progress bar on stderr (drawn only on a terminal): large meshes take seconds.
    let bar = indicatif::ProgressBar::new(args.max_iters as u64).with_style(
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} iterations {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix("deform");
    let solution = deformer.solve_with_progress(&targets, &mut |it, energy| {
        bar.set_position(it as u64);
        bar.set_message(format!("energy {energy:.4e}"));
    });
    bar.finish_and_clear();
    let solution = solution?;
    let r = &solution.report;
    let mut positions = solution.positions.clone();
    let mut planarized = None;
    if args.planarize {
        let fixed = setup.constrained_vertices();
        let fixed_targets: Vec<_> = fixed.iter().map(|&v| positions[v]).collect();
        let mut planarizer = Planarizer::new(
            &mesh,
            &PlanarizeOptions {
                fixed,
                ..Default::default()
            },
        )?;
        let result = planarizer.solve(&positions, Some(&fixed_targets))?;
        positions = result.positions;
        planarized = Some(result.report);
    }
    let out = mesh.with_positions(positions)?;
    let report = Report {
        deform: r,
        planarize: planarized.as_ref(),
        space: None,
    };
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), &report)?;
    eprintln!(
        "{} iterations ({}), planarity max {:.3e} % (input {:.3e} %), constraint error {:.2e}, rigidity error {:.3e}, {:.1} ms",
        r.iterations,
        if r.converged {
            "converged"
        } else {
            "not converged"
        },
        r.output_planarity.max,
        r.input_planarity.max,
        r.max_constraint_error,
        r.rigidity_error,
        r.timings_ms.total
    );
    if let Some(p) = &planarized {
        eprintln!(
            "planarize: {} iterations ({}), planarity max {:.3e} %, max displacement {:.2e} of the diagonal, {:.1} ms{}",
            p.iterations,
            if p.converged {
                "converged"
            } else {
                "not converged"
            },
            p.output_planarity.max,
            p.max_displacement,
            p.time_ms,
            p.message
                .as_deref()
                .map(|m| format!(" ({m})"))
                .unwrap_or_default()
        );
    }
    Ok(())
}

/// `--space planar|auto`: the affine solve, then (if chosen) the planar one. The report's
/// top-level keys describe the affine solve, except `output_planarity` and
/// `max_handle_error`, which describe the written mesh; `space` says which space was used.
fn run_in_space(
    args: &Args,
    mesh: &polyaffine::PolyMesh,
    setup: &polyaffine::setup::ResolvedSetup,
    opts: &DeformOptions,
) -> Result<()> {
    let space = PlanarSpaceOptions {
        space: if args.space == SpaceArg::Planar {
            Space::Planar
        } else {
            Space::Auto
        },
        ..Default::default()
    };
    let mut deformer =
        PlanarSpaceDeformer::new(mesh, setup, opts, &space).map_err(|e| in_file(&args.setup, e))?;
    let targets = deformer.affine().targets_from_setup(setup);
    let solution = deformer
        .solve(&targets)
        .map_err(|e| in_file(&args.setup, e))?;
    let mut r = solution.affine.report.clone();
    let s = &solution.report;
    let out = mesh.with_positions(solution.positions.clone())?;
    r.output_planarity = polyaffine::quality::PlanarityStats::of_mesh(&out);
    r.max_handle_error = s.max_handle_error;
    let report = Report {
        deform: &r,
        planarize: None,
        space: Some(s),
    };
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), &report)?;
    eprintln!(
        "space {}: {}",
        if s.used == Space::Planar {
            "planar"
        } else {
            "affine"
        },
        s.reason
    );
    eprintln!(
        "{} iterations ({}), planarity max {:.3e} % over faces with a free vertex ({} held faces kept), handle error {:.2e}, stationarity {}, edge strain mean {:.4} max {:.4}, energy {:.4e} (affine {:.4e}), {:.1} ms",
        s.iterations,
        if s.converged {
            "converged"
        } else {
            "not converged"
        },
        s.planarity.max,
        s.held_faces,
        s.max_handle_error,
        s.stationarity_residual
            .map(|v| format!("{v:.2e}"))
            .unwrap_or_else(|| "-".into()),
        s.mean_edge_strain,
        s.max_edge_strain,
        s.energy,
        s.affine_energy,
        s.time_ms
    );
    Ok(())
}

/// Setup problems are reported against the setup file.
fn in_file(path: &std::path::Path, e: Error) -> Error {
    match e {
        Error::InvalidSetup(msg) => Error::InvalidSetup(format!("{}: {msg}", path.display())),
        other => other,
    }
}
