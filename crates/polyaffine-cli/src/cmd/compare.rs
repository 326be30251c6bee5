//! `polyaffine compare MESH --setup S.json -o OUTDIR [--energy asap|arap] [picture options]`:
//! the paper's Fig. 1. One handle setup run three ways: (a) polyaffine (per-face affine maps,
//! exactly planar), (b) vertex-based ARAP of the triangulated mesh (Sorkine–Alexa 2007) and
//! (c) one first-order step in the tangent space of the planarity constraints
//! (`polyaffine::baselines`).
//!
//! OUTDIR receives `polyaffine.EXT`, `vertex_arap.EXT`, `first_order.EXT` (EXT: the input's),
//! `compare.png` (the three side by side, planarity colours) and `compare.json`:
//! `{ "mesh", "setup", "energy", "polyaffine" | "vertex_arap" | "first_order": { "file",
//! "planarity": {"max", "mean"}, "max_handle_error", "ms", … } }`. Everything is computed
//! before anything is written.

use crate::cmd::render::{PictureArgs, file_name};
use crate::common::{ensure_not_input, write_json};
use polyaffine::baselines::{first_order, vertex_arap};
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::io::{Format, read_mesh, write_mesh};
use polyaffine::quality::PlanaritySummary;
use polyaffine::setup::{ResolvedSetup, Setup};
use polyaffine::{Error, PolyMesh, Result, Topology, Vec3};
use polyaffine_render::Panel;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum EnergyArg {
    Asap,
    Arap,
}

#[derive(clap::Args)]
pub struct Args {
    /// Exactly planar input mesh (.obj, .off or .ply)
    pub mesh: PathBuf,
    /// Handle setup (the JSON of `deform`)
    #[arg(long)]
    pub setup: PathBuf,
    /// Output directory (created if missing)
    #[arg(short, long, value_name = "OUTDIR")]
    pub output: PathBuf,
    /// polyaffine's energy for (a)
    #[arg(long, value_enum, default_value = "asap")]
    pub energy: EnergyArg,
    #[command(flatten)]
    pub picture: PictureArgs,
    /// Also print the report (compare.json) on stdout
    #[arg(long)]
    pub json: bool,
}

/// The three results as they appear in compare.json.
#[derive(serde::Serialize)]
pub struct MethodReport {
    pub file: String,
    pub planarity: PlanaritySummary,
    pub max_handle_error: f64,
    pub ms: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iterations: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_constraint_error: Option<f64>,
}

#[derive(serde::Serialize)]
struct Report {
    mesh: String,
    setup: String,
    energy: &'static str,
    input_planarity: PlanaritySummary,
    polyaffine: MethodReport,
    vertex_arap: MethodReport,
    first_order: MethodReport,
    picture: String,
}

fn max_handle_error(setup: &ResolvedSetup, rest: &[Vec3], positions: &[Vec3]) -> f64 {
    let mut worst: f64 = 0.0;
    for (h, targets) in setup.handles.iter().zip(setup.handle_targets(rest)) {
        for (&v, t) in h.vertices.iter().zip(targets) {
            worst = worst.max((positions[v] - t).norm());
        }
    }
    worst
}

/// The three deformed meshes with their reports, in the order (a), (b), (c).
pub fn run_methods(
    mesh: &PolyMesh,
    setup: &ResolvedSetup,
    energy: Energy,
    ext: &str,
) -> Result<Vec<(PolyMesh, MethodReport)>> {
    let report = |name: &str, positions: &[Vec3], ms: f64| MethodReport {
        file: format!("{name}.{ext}"),
        planarity: PlanaritySummary::of_positions(mesh.faces(), positions),
        max_handle_error: max_handle_error(setup, &mesh.positions, positions),
        ms,
        iterations: None,
        max_constraint_error: None,
    };
    let t = Instant::now();
    let options = DeformOptions {
        energy,
        ..DeformOptions::default()
    };
    let mut deformer = Deformer::new(mesh, setup, &options)?;
    let targets = deformer.targets_from_setup(setup);
    let ours = deformer.solve(&targets)?;
    let mut a = report("polyaffine", &ours.positions, ms(t));
    a.iterations = Some(ours.report.iterations);
    a.max_constraint_error = Some(ours.report.max_constraint_error);

    let t = Instant::now();
    let arap = vertex_arap::deform(mesh, setup, &vertex_arap::VertexArapOptions::default())?;
    let mut b = report("vertex_arap", &arap.positions, ms(t));
    b.iterations = Some(arap.iterations);

    let t = Instant::now();
    let step = first_order::deform(mesh, setup, &first_order::FirstOrderOptions::default())?;
    let c = report("first_order", &step, ms(t));
    Ok(vec![
        (mesh.with_positions(ours.positions)?, a),
        (mesh.with_positions(arap.positions)?, b),
        (mesh.with_positions(step)?, c),
    ])
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

pub fn run(args: Args) -> Result<()> {
    let options = args.picture.options()?;
    let mesh = read_mesh(&args.mesh)?.mesh;
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::load(&args.setup)?.resolve(&mesh, &topo)?;
    Format::from_path(&args.mesh)?;
    let ext = args
        .mesh
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let (energy, energy_name) = match args.energy {
        EnergyArg::Asap => (Energy::Asap, "asap"),
        EnergyArg::Arap => (Energy::Arap, "arap"),
    };
    let results = crate::common::with_spinner("comparing three methods", || {
        run_methods(&mesh, &setup, energy, &ext)
    })?;
    let labels = [
        format!("(a) polyaffine {}", energy_name.to_uppercase()),
        "(b) vertex ARAP".to_string(),
        "(c) first-order step".to_string(),
    ];
    let panels: Vec<Panel> = results
        .iter()
        .zip(&labels)
        .map(|((m, r), label)| {
            Panel::new(
                m,
                format!("{label}: max {}", crate::human::percent(r.planarity.max)),
            )
        })
        .collect();
    let picture = polyaffine_render::render(
        &panels,
        &polyaffine_render::RenderOptions {
            columns: Some(3),
            ..options
        },
    )?;
    let png = picture.png()?;
    let mut results = results.into_iter();
    let mut next = || results.next().expect("three results");
    let ((ma, a), (mb, b), (mc, c)) = (next(), next(), next());
    let report = Report {
        mesh: file_name(&args.mesh),
        setup: file_name(&args.setup),
        energy: energy_name,
        input_planarity: PlanaritySummary::of_mesh(&mesh),
        picture: "compare.png".into(),
        polyaffine: a,
        vertex_arap: b,
        first_order: c,
    };
    let json = crate::report::Report::default()
        .merge(&report)?
        .timings(crate::report::Timings::command(None, None, None))?;
    let text = json.text()?;

    let inputs = [args.mesh.as_path(), args.setup.as_path()];
    let outputs: Vec<(PathBuf, &PolyMesh)> =
        [(&report.polyaffine, &ma), (&report.vertex_arap, &mb)]
            .into_iter()
            .chain([(&report.first_order, &mc)])
            .map(|(r, m)| (args.output.join(&r.file), m))
            .collect();
    for path in outputs.iter().map(|(p, _)| p.clone()).chain([
        args.output.join("compare.png"),
        args.output.join("compare.json"),
    ]) {
        ensure_not_input(&path, &inputs)?;
    }
    std::fs::create_dir_all(&args.output).map_err(|e| Error::io(&args.output, e))?;
    for (path, m) in &outputs {
        write_mesh(path, m)?;
    }
    polyaffine::io::write_atomic(&args.output.join("compare.png"), &png)?;
    write_json(&args.output.join("compare.json"), &text)?;
    json.print_if(args.json)?;
    use crate::human::percent;
    eprintln!(
        "compare: wrote {}: planarity max (a) {}, (b) {}, (c) {}",
        args.output.display(),
        percent(report.polyaffine.planarity.max),
        percent(report.vertex_arap.planarity.max),
        percent(report.first_order.planarity.max)
    );
    Ok(())
}
