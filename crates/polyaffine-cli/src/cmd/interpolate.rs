//! `polyaffine interpolate SOURCE TARGET [TARGET2 …] (--t LIST | --weights SETS) [--lambda L]
//! -o OUTDIR`: interpolation, extrapolation and multi-pose blending (paper §4,
//! `polyaffine::interp`).
//!
//! - `--t -0.5,0,0.5,1,1.5`: one frame per t, with exactly one target (t = 0 is SOURCE,
//!   t = 1 is TARGET, outside [0, 1] extrapolates).
//! - `--weights "1,0;0.5,0.5;0.3,0.3"`: one frame per weight set, sets separated by `;` (or
//!   by repeating `--weights`), one comma-separated weight per target. Works with any number
//!   of targets; with one target, `--weights 0.5` is `--t 0.5`.
//!
//! OUTDIR receives `frame_000.EXT`, `frame_001.EXT`, … in the order given (EXT: `--format`,
//! by default the source's extension) and `report.json` (keys: docs/reports.md).
//! Every output path is checked first, every input read and every frame computed before
//! anything is written, and the frames and the report are staged in a temporary directory
//! that replaces OUTDIR whole (an earlier `interpolate` output, never a directory holding
//! other files), so an error (exit 2) leaves OUTDIR untouched and no stale frame of an
//! earlier, longer run survives; an output that would overwrite an input is refused.

use crate::common::mesh_files;
use polyaffine::deform::FaceWeighting;
use polyaffine::interp::{Endpoints, InterpOptions, Interpolator};
use polyaffine::io::{Format, read_mesh};
use polyaffine::quality::PlanaritySummary;
use polyaffine::{Error, PolyMesh, Result};
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum FormatArg {
    Obj,
    Off,
    Ply,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum EndpointsArg {
    Exact,
    Compatible,
}

#[derive(clap::Args)]
pub struct Args {
    /// Source mesh (t = 0)
    pub source: PathBuf,
    /// Target mesh(es) with the source's connectivity (t = 1, or one per weight)
    #[arg(required = true)]
    pub targets: Vec<PathBuf>,
    /// Comma-separated parameters, e.g. -0.5,0,0.25,0.5,1,1.5 (one target only)
    #[arg(long = "t", value_name = "LIST", allow_hyphen_values = true)]
    pub t: Option<String>,
    /// Weight sets, one weight per target, sets separated by ';' (e.g. "1,0;0.5,0.5")
    #[arg(long, value_name = "SETS", allow_hyphen_values = true)]
    pub weights: Vec<String>,
    /// Weight of the (deviation) Dirichlet term; the same normalization as in `deform`
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub lambda: f64,
    /// Endpoints: `exact` returns each target itself at its own weight even when it is not
    /// in the source's affine space (the residual is carried linearly); `compatible`
    /// returns its closest compatible mesh instead
    #[arg(long, value_enum, default_value = "exact")]
    pub endpoints: EndpointsArg,
    /// Output format of the frames [default: the source's format]
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Output directory (created if missing)
    #[arg(short, long, value_name = "OUTDIR")]
    pub output: PathBuf,
    /// Also draw every frame side by side with its t or weights (a PNG strip)
    #[arg(long, value_name = "STRIP.png")]
    pub render: Option<PathBuf>,
    /// Also print the report (report.json) on stdout
    #[arg(long)]
    pub json: bool,
}

/// One frame of `report.json`; the key names are a contract.
#[derive(Serialize)]
struct FrameReport {
    #[serde(skip_serializing_if = "Option::is_none")]
    t: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    weights: Option<Vec<f64>>,
    file: String,
    output_planarity: PlanaritySummary,
    max_constraint_error: f64,
    solve_ms: f64,
}

/// The keys of `report.json` beside `mesh` (the source) and `timings_ms`.
#[derive(Serialize)]
struct Report {
    targets: Vec<String>,
    lambda: f64,
    vertices: usize,
    faces: usize,
    /// "exact" or "compatible" (`--endpoints`).
    endpoints: Endpoints,
    /// Per target: largest vertex distance to its closest compatible mesh / source bbox
    /// diagonal (how far it is from the affine space).
    target_distance_from_space: Vec<f64>,
    frames: Vec<FrameReport>,
}

/// Names `interpolate` writes into its output directory (and may replace).
fn owns(name: &str) -> bool {
    name == "report.json" || crate::common::is_numbered_mesh(name, "frame_", &[])
}

/// What to compute: parameters t (one target) or weight sets.
enum Plan {
    T(Vec<f64>),
    Weights(Vec<Vec<f64>>),
}

fn parse_list(text: &str, what: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|s| {
            let s = s.trim();
            let v: f64 = s.parse().map_err(|_| {
                Error::invalid_setup(format!("{what}: '{s}' is not a number (in '{text}')"))
            })?;
            if !v.is_finite() {
                return Err(Error::invalid_setup(format!(
                    "{what}: '{s}' is not a finite number"
                )));
            }
            Ok(v)
        })
        .collect()
}

fn plan(args: &Args) -> Result<Plan> {
    let k = args.targets.len();
    match (&args.t, args.weights.is_empty()) {
        (Some(_), false) => Err(Error::invalid_setup(
            "--t and --weights: give one of them, not both",
        )),
        (None, true) => Err(Error::invalid_setup(
            "--t or --weights: give the frames to compute, --t LIST (one target) or --weights SETS",
        )),
        (Some(t), true) => {
            if k != 1 {
                return Err(Error::invalid_setup(format!(
                    "--t interpolates between the source and one target, but {k} targets \
                     were given; use --weights with one weight per target"
                )));
            }
            Ok(Plan::T(parse_list(t, "--t")?))
        }
        (None, false) => {
            let mut sets = Vec::new();
            for arg in &args.weights {
                for set in arg.split(';').filter(|s| !s.trim().is_empty()) {
                    let w = parse_list(set, "--weights")?;
                    if w.len() != k {
                        return Err(Error::invalid_setup(format!(
                            "--weights: the set '{}' has {} weights, but there {} {k} \
                             target{}",
                            set.trim(),
                            w.len(),
                            if k == 1 { "is" } else { "are" },
                            if k == 1 { "" } else { "s" }
                        )));
                    }
                    sets.push(w);
                }
            }
            if sets.is_empty() {
                return Err(Error::invalid_setup("--weights: no weight set given"));
            }
            Ok(Plan::Weights(sets))
        }
    }
}

fn extension(args: &Args) -> Result<&'static str> {
    let format = match args.format {
        Some(FormatArg::Obj) => Format::Obj,
        Some(FormatArg::Off) => Format::Off,
        Some(FormatArg::Ply) => Format::Ply,
        None => Format::from_path(&args.source)?,
    };
    Ok(match format {
        Format::Obj => "obj",
        Format::Off => "off",
        Format::Ply => "ply",
    })
}

pub fn run(args: Args) -> Result<()> {
    let plan = plan(&args)?;
    let ext = extension(&args)?;
    let count = match &plan {
        Plan::T(ts) => ts.len(),
        Plan::Weights(ws) => ws.len(),
    };
    let frame_name = |i: usize| format!("frame_{i:03}.{ext}");
    // Never overwrite an input (e.g. OUTDIR is the inputs' directory): checked before work.
    let inputs: Vec<&Path> = std::iter::once(args.source.as_path())
        .chain(args.targets.iter().map(|p| p.as_path()))
        .collect();
    let names: Vec<String> = (0..count)
        .map(frame_name)
        .chain(["report.json".to_string()])
        .collect();
    crate::common::check_format_agrees(None, &args.output, true)?;
    let out_dir = crate::common::OwnedDir {
        dir: &args.output,
        command: "interpolate",
        owns,
    };
    out_dir.check(&names, &inputs)?;
    if let Some(png) = &args.render {
        crate::cmd::render::check_png_output(png, &inputs)?;
    }
    let source = read_mesh(&args.source)?.mesh;
    let targets: Vec<PolyMesh> = args
        .targets
        .iter()
        .map(|p| read_mesh(p).map(|l| l.mesh))
        .collect::<Result<_>>()?;
    let options = InterpOptions {
        lambda: args.lambda,
        weighting: FaceWeighting::InverseArea,
        endpoints: match args.endpoints {
            EndpointsArg::Exact => Endpoints::Exact,
            EndpointsArg::Compatible => Endpoints::Compatible,
        },
    };
    let mut interp = Interpolator::new(&source, &targets, &options)
        .map_err(|e| name_targets(e, &args.targets))?;
    let built_ms = crate::report::elapsed_ms();

    let mut meshes = Vec::with_capacity(count);
    let mut frames = Vec::with_capacity(count);
    for i in 0..count {
        let (frame, t, weights) = match &plan {
            Plan::T(ts) => (interp.frame(ts[i])?, Some(ts[i]), None),
            Plan::Weights(ws) => (interp.blend(&ws[i])?, None, Some(ws[i].clone())),
        };
        let file = frame_name(i);
        frames.push(FrameReport {
            t,
            weights,
            file: file.clone(),
            output_planarity: frame.output_planarity,
            max_constraint_error: frame.max_constraint_error,
            solve_ms: frame.solve_ms,
        });
        meshes.push((file, source.with_positions(frame.positions)?));
    }
    let report = Report {
        targets: args
            .targets
            .iter()
            .map(|p| p.display().to_string())
            .collect(),
        lambda: args.lambda,
        vertices: source.num_vertices(),
        faces: source.num_faces(),
        endpoints: interp.endpoints(),
        target_distance_from_space: (0..interp.num_targets())
            .map(|k| interp.target_distance(k).unwrap_or(0.0))
            .collect(),
        frames,
    };
    let per_frame = report.frames.iter().map(|f| f.solve_ms).sum::<f64>() / count.max(1) as f64;
    let factorize_ms = interp.factorize_ms();
    let json = crate::report::Report::about(&args.source)
        .merge(&report)?
        .timings(crate::report::Timings::command(
            // Reading the inputs and building the interpolator, without its factorization.
            Some(built_ms - factorize_ms),
            Some(factorize_ms),
            Some(per_frame),
        ))?;
    let text = json.text()?;
    let strip = match &args.render {
        Some(path) => Some((path, strip_png(&meshes, &report)?)),
        None => None,
    };
    let mut files = mesh_files(&meshes)?;
    files.push(("report.json".to_string(), text.into_bytes()));
    out_dir.replace(&files)?;
    if let Some((path, png)) = strip {
        polyaffine::io::write_atomic(path, &png)?;
    }
    json.print_if(args.json)?;
    let worst = report
        .frames
        .iter()
        .map(|f| f.output_planarity.max)
        .fold(0.0, f64::max);
    use crate::human::{duration_ms, number, percent};
    eprintln!(
        "interpolate: {} in {}, factorize {}, solve {} per frame, {}",
        crate::human::count(count, "frame"),
        args.output.display(),
        duration_ms(factorize_ms),
        duration_ms(per_frame),
        if crate::human::planarity_applies(&source) {
            format!("planarity max {} over all frames", percent(worst))
        } else {
            "planarity does not apply (only triangles, which are always planar)".into()
        }
    );
    let far = report
        .target_distance_from_space
        .iter()
        .fold(0.0f64, |a, &b| a.max(b));
    if far > 1e-9 {
        eprintln!(
            "a target is {} of the diagonal away from the source's affine space: {}",
            number(far),
            match report.endpoints {
                Endpoints::Exact => {
                    "the frames at its weight return it exactly, with the residual carried \
                     linearly (--endpoints compatible returns its closest compatible mesh)"
                }
                Endpoints::Compatible => {
                    "the frames at its weight return its closest compatible mesh \
                     (--endpoints exact returns the target itself)"
                }
            }
        );
    }
    Ok(())
}

/// The `--render` strip: one panel per frame, captioned with its t or weights.
/// The path was checked (`check_png_output`) before any work.
fn strip_png(meshes: &[(String, PolyMesh)], report: &Report) -> Result<Vec<u8>> {
    let panels: Vec<(&PolyMesh, String)> = meshes
        .iter()
        .zip(&report.frames)
        .map(|((_, m), f)| {
            let caption = match (&f.t, &f.weights) {
                (Some(t), _) => format!("t = {t}"),
                (None, Some(w)) => format!("w = {w:?}"),
                (None, None) => String::new(),
            };
            (m, caption)
        })
        .collect();
    crate::cmd::render::panels_png(&panels, panels.len(), [260, 300])
}

/// The library numbers targets from 0 (like handles); name the file too.
fn name_targets(e: Error, paths: &[PathBuf]) -> Error {
    let name = |msg: String| {
        for (k, p) in paths.iter().enumerate() {
            let which = format!("target {k} ");
            if let Some(rest) = msg.strip_prefix(&which) {
                return format!("target {k} ({}) {rest}", p.display());
            }
        }
        msg
    };
    match e {
        Error::InvalidMesh { element, message } => Error::InvalidMesh {
            element,
            message: name(message),
        },
        Error::InvalidSetup { key, message } => Error::InvalidSetup {
            key,
            message: name(message),
        },
        other => other,
    }
}
