//! `polyaffine deform MESH --setup SETUP.json [...] -o OUT [--report REPORT.json]`:
//! handle-driven ARAP/ASAP deformation (paper §3). Everything is validated and solved
//! before anything is written; outputs are written atomically.

use crate::common::{check_outputs, write_mesh_and_report};
use polyaffine::deform::{
    DeformOptions, Deformer, Energy, FaceWeighting, PlanarSpaceDeformer, PlanarSpaceOptions, Space,
    planar_curve_residuals,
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
    /// Write the solve report as JSON to this file
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Print the solve report as JSON on stdout
    #[arg(long)]
    pub json: bool,
    /// After the affine solve, planarize every face exactly (to 1e-8 %), keeping handles
    /// and vertices outside the ROI fixed: hexagon-heavy and closed meshes, whose handle
    /// edits the affine space can only meet in least squares, then end exactly planar too
    /// (implies --space affine; the planar and auto spaces return planar faces already)
    #[arg(long)]
    pub planarize: bool,
    /// Solution space: affine (the paper's affine maps), planar (rigidity energy subject to
    /// exact planarity of every face with a free vertex, handles exact), or auto (affine
    /// when the handles are consistent with it and its faces are planar, else planar)
    /// [default: auto; affine with --planarize]
    #[arg(long, value_enum)]
    pub space: Option<SpaceArg>,
    /// Iteration limit of the planar-space solve (--space planar|auto)
    #[arg(long, default_value_t = PlanarSpaceOptions::default().max_iterations)]
    pub planar_iters: usize,
    /// Planar space: share of the face-rotation (edge ARAP/ASAP) term in the rigidity
    /// energy, in [0, 1]; the rest is the edge-length (mass-spring) term
    #[arg(long, default_value_t = PlanarSpaceOptions::default().face_weight)]
    pub face_weight: f64,
    /// Planar space: weight (≥ 0) of the bending term, the squared Laplacian of the
    /// displacement from the rest shape (0: off)
    #[arg(long, default_value_t = PlanarSpaceOptions::default().bending)]
    pub bending: f64,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpaceArg {
    Affine,
    Planar,
    Auto,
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
    let opts = options(
        args.energy,
        args.lambda,
        args.tol,
        args.max_iters,
        args.weights,
        args.anderson,
    );
    // Option errors name the option, not the setup file.
    polyaffine::deform::check_options(&opts).map_err(as_option_error)?;
    if args.planar_iters == 0 {
        // Zero iterations would return the retracted warm start as if it were a solve.
        return Err(as_option_error(Error::invalid_setup(
            "planar-iters must be at least 1",
        )));
    }
    if !(0.0..=1.0).contains(&args.face_weight) {
        return Err(crate::common::usage_error(format!(
            "--face-weight must be in [0, 1], got {}",
            args.face_weight
        )));
    }
    if !(args.bending.is_finite() && args.bending >= 0.0) {
        return Err(crate::common::usage_error(format!(
            "--bending must be a non-negative number, got {}",
            args.bending
        )));
    }
    let mesh = read_mesh(&args.mesh)?.mesh;
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::load(&args.setup)?
        .resolve(&mesh, &topo)
        .map_err(|e| in_file(&args.setup, e))?;
    match (args.space, args.planarize) {
        (Some(SpaceArg::Planar | SpaceArg::Auto), true) => {
            return Err(crate::common::usage_error(
                "--planarize applies to the affine space only (--space affine): the planar \
                 and auto spaces return exactly planar faces already"
                    .into(),
            ));
        }
        (Some(SpaceArg::Affine), _) | (None, true) => {}
        (Some(space), false) => return run_in_space(&args, space, &mesh, &setup, &opts),
        (None, false) => return run_in_space(&args, SpaceArg::Auto, &mesh, &setup, &opts),
    }
    let mut deformer = Deformer::new(&mesh, &setup, &opts).map_err(|e| in_file(&args.setup, e))?;
    let built_ms = crate::report::elapsed_ms();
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
        bar.set_message(format!("energy {}", crate::human::number(energy)));
    });
    bar.finish_and_clear();
    let solution = solution?;
    let mut report_of_solve = solution.report.clone();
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
    // The curve residuals describe the written mesh (after --planarize, if given).
    report_of_solve.set_planar_curves(planar_curve_residuals(&setup, &mesh, &positions));
    let r = &report_of_solve;
    let out = mesh.with_positions(positions)?;
    // The final planarity: the deform solve's, or planarize's after --planarize.
    let final_planarity = planarized
        .as_ref()
        .map_or(r.output_planarity, |p| p.output_planarity);
    let reason = if args.planarize && args.space.is_none() {
        "--planarize (affine solve, then planarize)"
    } else {
        "requested (--space affine)"
    };
    let mut report = crate::report::Report::about(&args.mesh).merge(r)?.with(
        "space",
        serde_json::json!({ "used": "affine", "reason": reason }),
    )?;
    if let Some(p) = &planarized {
        // Its time is inside the command's timings_ms.total.
        let nested = crate::report::Report::default()
            .merge(p)?
            .without("time_ms");
        report = report.nested("planarize", nested);
    }
    let report = with_timings(report, r, built_ms)?;
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), &report)?;
    report.print_if(args.json)?;
    for line in summary(
        r,
        planarized.as_ref(),
        &final_planarity,
        crate::human::planarity_applies(&mesh),
    ) {
        eprintln!("{line}");
    }
    Ok(())
}

/// `--space planar|auto`: the affine solve, then (if chosen) the planar one
/// (`deform::planar_space`). The report's top-level keys describe the affine solve, except
/// `output_planarity` and `max_handle_error`, which describe the written mesh; `space` says
/// which space was used and why, with the planar solve's figures.
fn run_in_space(
    args: &Args,
    space: SpaceArg,
    mesh: &polyaffine::PolyMesh,
    setup: &polyaffine::setup::ResolvedSetup,
    opts: &DeformOptions,
) -> Result<()> {
    let space = PlanarSpaceOptions {
        space: if space == SpaceArg::Planar {
            Space::Planar
        } else {
            Space::Auto
        },
        max_iterations: args.planar_iters,
        face_weight: args.face_weight,
        bending: args.bending,
        ..Default::default()
    };
    let mut deformer =
        PlanarSpaceDeformer::new(mesh, setup, opts, &space).map_err(|e| in_file(&args.setup, e))?;
    let built_ms = crate::report::elapsed_ms();
    let targets = deformer.affine().targets_from_setup(setup);
    let solution = deformer
        .solve(&targets)
        .map_err(|e| in_file(&args.setup, e))?;
    let s = &solution.report;
    let mut r = solution.affine.report.clone();
    let out = mesh.with_positions(solution.positions.clone())?;
    r.output_planarity = polyaffine::quality::PlanaritySummary::of_mesh(&out);
    r.max_handle_error = s.max_handle_error;
    r.set_planar_curves(planar_curve_residuals(setup, mesh, &solution.positions));
    // The planar solve's time is inside the command's timings_ms.total.
    let nested = crate::report::Report::default()
        .merge(s)?
        .without("time_ms");
    let report = crate::report::Report::about(&args.mesh)
        .merge(&r)?
        .nested("space", nested);
    let report = with_timings(report, &r, built_ms)?;
    write_mesh_and_report(&args.output, &out, args.report.as_deref(), &report)?;
    report.print_if(args.json)?;
    let applies = crate::human::planarity_applies(mesh);
    if s.used == Space::Affine {
        eprintln!("space affine: {}", s.reason);
        for line in summary(&r, None, &r.output_planarity, applies) {
            eprintln!("{line}");
        }
        return Ok(());
    }
    use crate::human::{converged, count, duration_ms, number, percent};
    eprintln!("space planar: {}", s.reason);
    eprintln!(
        "deform: {} ({}), planarity max {} over the faces with a free vertex ({} kept as \
         they are), handle error {} of the diagonal, stationarity {}, edge strain mean {} \
         max {}, energy {} (affine result {}), {}",
        count(s.iterations, "iteration"),
        converged(s.converged),
        percent(s.planarity.max),
        count(s.held_faces, "held face"),
        number(s.max_handle_error),
        s.stationarity_residual
            .map(number)
            .unwrap_or_else(|| "not measured".into()),
        number(s.mean_edge_strain),
        number(s.max_edge_strain),
        number(s.energy),
        number(s.affine_energy),
        duration_ms(crate::report::elapsed_ms())
    );
    if let Some(m) = &s.message {
        eprintln!("warning: {m}");
    }
    Ok(())
}

/// The command's `timings_ms` every deform report ends with (setup up to the end of the
/// affine setup, the affine factorization and per-iteration times, total = the whole
/// command).
fn with_timings(
    report: crate::report::Report,
    r: &polyaffine::deform::DeformReport,
    built_ms: f64,
) -> Result<crate::report::Report> {
    report.timings(crate::report::Timings::command(
        Some(built_ms - r.timings_ms.factorize),
        Some(r.timings_ms.factorize),
        Some(r.timings_ms.per_iteration),
    ))
}

/// Above this (× bbox diagonal) a constraint or curve residual is "not met": the paper's
/// exact affine space is met to round-off, about 1e-12 here.
const EXACT: f64 = 1e-9;
/// Above this RMS ‖A_f − T_f‖_F the faces are visibly sheared or stretched: 0 is a rigid
/// (ARAP) or similar (ASAP) motion of every face; 0.1 is a 10 % distortion.
const LARGE_RIGIDITY_ERROR: f64 = 0.1;

/// The human lines after a solve: what happened, and in plain words what went wrong and
/// what helps when the result left the exact affine space, planarity got worse, the faces
/// are far from rigid, or a planar curve could not be made planar.
fn summary(
    r: &polyaffine::deform::DeformReport,
    planarized: Option<&polyaffine::planarize::PlanarizeReport>,
    final_planarity: &polyaffine::quality::PlanaritySummary,
    planarity_applies: bool,
) -> Vec<String> {
    use crate::human::{converged, count, duration_ms, number, percent, planarity};
    let mut lines = vec![format!(
        "deform: {} ({}), {}{}, constraint error {} of the diagonal, rigidity error {}, {}",
        count(r.iterations, "iteration"),
        converged(r.converged),
        planarity(&r.output_planarity, planarity_applies),
        if planarity_applies {
            format!(" (input max {})", percent(r.input_planarity.max))
        } else {
            String::new()
        },
        number(r.max_constraint_error),
        number(r.rigidity_error),
        duration_ms(crate::report::elapsed_ms())
    )];
    if let Some(p) = planarized {
        lines.push(format!(
            "planarize: {} ({}), planarity max {}, vertices moved at most {} of the diagonal, {}{}",
            count(p.iterations, "iteration"),
            converged(p.converged),
            percent(p.output_planarity.max),
            number(p.max_displacement),
            duration_ms(p.time_ms),
            p.message
                .as_deref()
                .map(|m| format!(" ({m})"))
                .unwrap_or_default()
        ));
    }
    if !r.converged {
        lines.push(format!(
            "note: stopped at the iteration limit ({}) while vertices still moved more than \
             --tol × the diagonal; a larger --max-iters continues, a larger --tol stops sooner",
            r.iterations
        ));
    }
    // After --planarize the output is planar whatever the affine solve met.
    let left_space = planarized.is_none() && r.max_constraint_error > EXACT;
    // "Well above": ten times the input's worst face and above 1e-6 %.
    let worse = planarity_applies
        && final_planarity.max > 10.0 * r.input_planarity.max
        && final_planarity.max > 1e-6;
    if left_space || worse {
        let mut what = Vec::new();
        if left_space {
            what.push(format!(
                "the faces' affine maps disagree by up to {} of the diagonal",
                number(r.max_constraint_error)
            ));
        }
        if worse {
            what.push(format!(
                "the worst face is {} non-planar against {} in the input",
                percent(final_planarity.max),
                percent(r.input_planarity.max)
            ));
        }
        lines.push(format!(
            "warning: the handles ask for a shape outside the space of planar meshes this mesh \
             can reach, so the result only meets it in least squares ({}). What helps: {}a \
             softer setup (smaller handle moves, a larger region of interest) or fewer fixed \
             vertices.",
            what.join("; "),
            if planarized.is_none() {
                "--planarize (makes every face planar afterwards, keeping the handles), "
            } else {
                ""
            }
        ));
    }
    if r.rigidity_error > LARGE_RIGIDITY_ERROR {
        lines.push(format!(
            "warning: the rigidity error is {} (0 = every face moved rigidly, 0.1 = faces \
             sheared or stretched by about 10 %): the faces had to distort to follow the \
             handles. A larger region of interest, fewer or closer handles, or --energy asap \
             (which allows scaling) distort less.",
            number(r.rigidity_error)
        ));
    }
    for c in r.planar_curves.iter().filter(|c| c.residual > EXACT) {
        let why = if c.held_vertices == c.vertices {
            format!(
                "all {} of its vertices are held (handles or outside the region of interest), \
                 so the constraint cannot move them",
                c.vertices
            )
        } else if c.held_vertices > 0 {
            format!(
                "{} of its {} vertices are held (handles or outside the region of interest) \
                 and are not on one plane with the rest",
                c.held_vertices, c.vertices
            )
        } else {
            "the handles pull it off its plane".to_string()
        };
        lines.push(format!(
            "warning: planar curve {} is off its plane by {} of the diagonal: {why}. Release \
             its vertices from the handles, or move the plane through the held ones.",
            c.index,
            number(c.residual)
        ));
    }
    lines
}

/// An invalid option (checked before the setup is read) is named as the option.
pub(crate) fn as_option_error(e: Error) -> Error {
    match e {
        Error::InvalidSetup { key, message } => Error::InvalidSetup {
            key,
            message: format!("--{message}"),
        },
        other => other,
    }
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
