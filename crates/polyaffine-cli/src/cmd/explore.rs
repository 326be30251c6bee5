//! `polyaffine explore MESH ...`: shape-space exploration (paper §5). Three forms:
//! - `-o OUTDIR`: `OUTDIR/modes.json` plus meshes at −a and +a along every mode;
//! - `--pair i,j --at u,v -o OUT.obj`: one point of the plane of modes i and j;
//! - `--pair i,j --grid N -o OUTDIR`: an N×N grid over that plane (paper Figs. 12–13).
//!
//! Amplitudes are relative to the bounding-box diagonal (a mode's largest vertex
//! displacement at amplitude 1 is one diagonal). All maths is `polyaffine::shape_space`.
//! Every output path is checked before the computation, and nothing is written unless the
//! whole computation succeeded; a directory of meshes appears whole or not at all.

use crate::common::{check_outputs, mesh_files};
use polyaffine::quality::PlanaritySummary;
use polyaffine::shape_space::{
    EigenSolver, EnergyMix, ShapeSpace, ShapeSpaceOptions, ShapeSpaceReport, TrivialFilter,
};
use polyaffine::{Error, PolyMesh, Result, Vec3};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj, .off or .ply)
    pub mesh: PathBuf,
    #[command(flatten)]
    pub space: SpaceArgs,
    /// Mode amplitude relative to the bounding-box diagonal (modes.json meshes and grid
    /// extent)
    #[arg(long, default_value_t = 0.05)]
    pub amplitude: f64,
    /// Two mode indices spanning the navigation plane
    #[arg(long, value_name = "I,J")]
    pub pair: Option<String>,
    /// One point of the plane (needs --pair), amplitudes relative to the bbox diagonal
    #[arg(long, value_name = "U,V", allow_hyphen_values = true)]
    pub at: Option<String>,
    /// N×N grid over [−a, a]² of the plane (needs --pair)
    #[arg(long, value_name = "N")]
    pub grid: Option<usize>,
    /// Expand about this mesh (same connectivity, e.g. an earlier explored shape) instead
    /// of MESH itself: it is projected onto the shape space and the modes are recomputed
    /// there
    #[arg(long, value_name = "POINT")]
    pub origin: Option<PathBuf>,
    /// Mesh format of the written meshes in OUTDIR (obj, off, ply) [default: obj]; with
    /// --at the format is the output file's extension (a different --format is an error)
    #[arg(long)]
    pub format: Option<String>,
    /// Output directory, or the mesh file for --at
    #[arg(short, long)]
    pub output: PathBuf,
    /// With --grid: also draw the grid of shapes (a PNG, the paper's Figs. 10–11)
    #[arg(long, value_name = "GRID.png")]
    pub render: Option<PathBuf>,
    /// Also print the report (modes.json, grid.json, or for --at the point's report) on
    /// stdout
    #[arg(long)]
    pub json: bool,
}

/// The shape-space options shared by `explore` and `bench explore`.
#[derive(clap::Args)]
pub struct SpaceArgs {
    /// Energy mix, e.g. `similarity=1,dirichlet=1`
    #[arg(long, default_value = "similarity=1,dirichlet=1")]
    pub energy: String,
    /// Number of non-trivial modes
    #[arg(long, default_value_t = 8)]
    pub modes: usize,
    /// Null-space singular-value tolerance (default: none, the rank is taken at the largest
    /// gap of the spectrum)
    #[arg(long)]
    pub tol: Option<f64>,
    /// Trivial modes to filter: `affine` (all 12 global affine maps), `similarity`,
    /// `none`, or a list of `translations,rotations,scale`
    #[arg(long, default_value = "affine")]
    pub trivial: String,
    /// Eigensolver: auto, dense or sparse
    #[arg(long, default_value = "auto")]
    pub solver: String,
}

impl SpaceArgs {
    pub fn options(&self) -> Result<ShapeSpaceOptions> {
        Ok(ShapeSpaceOptions {
            energy: parse_energy(&self.energy)?,
            modes: self.modes,
            tol: self.tol,
            trivial: parse_trivial(&self.trivial)?,
            solver: parse_solver(&self.solver)?,
        })
    }
}

#[derive(Serialize)]
struct ModeFiles {
    index: usize,
    eigenvalue: f64,
    minus: String,
    plus: String,
    planarity_minus: PlanaritySummary,
    planarity_plus: PlanaritySummary,
}

#[derive(Serialize)]
struct ModesJson {
    /// Why there are no modes and what to try (only when there are none).
    #[serde(skip_serializing_if = "Option::is_none")]
    note: Option<String>,
    /// `--origin`: the mesh expanded about, and its distance from the space (before the
    /// projection) over the bbox diagonal.
    #[serde(skip_serializing_if = "Option::is_none")]
    origin: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    origin_distance: Option<f64>,
    vertices: usize,
    faces: usize,
    energy: EnergyMix,
    amplitude: f64,
    input_planarity: PlanaritySummary,
    modes: Vec<ModeFiles>,
}

#[derive(Serialize)]
struct GridJson {
    pair: [usize; 2],
    amplitude: f64,
    n: usize,
    points: Vec<GridPoint>,
}

#[derive(Serialize)]
struct GridPoint {
    u: f64,
    v: f64,
    file: String,
    planarity: PlanaritySummary,
}

/// Advice when the space has (too) few modes: a non-planar input first needs `planarize`
/// (its affine maps are not in the space); a planar one is rigid up to affine maps (App. B:
/// pure hexagons, closed meshes), whose non-similarity part `--trivial similarity` keeps.
fn what_to_try(report: &ShapeSpaceReport, mesh: &PolyMesh) -> String {
    let planarity = PlanaritySummary::of_mesh(mesh).max;
    if report.dimension < 4 && planarity > 1e-6 {
        format!(
            "The input is {} non-planar, so not even its affine maps are in the \
             space (only directions with a clear gap in the compatibility spectrum are kept): \
             planarize it first (polyaffine planarize MESH -o PLANAR) and explore that.",
            crate::human::percent(planarity)
        )
    } else if report.trivial_modes > 7 {
        "This mesh moves only by global affine maps (App. B: pure hexagon and closed meshes \
         are this rigid); --trivial similarity keeps the 5 affine shears and stretches as \
         modes, or edit it with polyaffine deform and then planarize."
            .into()
    } else {
        "This mesh has no compatible shape change beyond its global motions; edit it with \
         polyaffine deform and then planarize."
            .into()
    }
}

fn parse_energy(s: &str) -> Result<EnergyMix> {
    let mut mix = EnergyMix {
        similarity: 0.0,
        dirichlet: 0.0,
    };
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (name, value) = part.split_once('=').unwrap_or((part, "1"));
        let w: f64 = value.trim().parse().map_err(|_| {
            Error::invalid_setup(format!("--energy: '{value}' is not a number (in '{part}')"))
        })?;
        match name.trim() {
            "similarity" | "asap" => mix.similarity = w,
            "dirichlet" => mix.dirichlet = w,
            other => {
                return Err(Error::invalid_setup(format!(
                    "--energy: unknown energy '{other}' (use similarity and/or dirichlet)"
                )));
            }
        }
    }
    Ok(mix)
}

fn parse_trivial(s: &str) -> Result<TrivialFilter> {
    let mut f = TrivialFilter::NONE;
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        match part {
            "none" => {}
            "affine" => f = TrivialFilter::AFFINE,
            "similarity" => {
                f.translations = true;
                f.rotations = true;
                f.scale = true;
            }
            "translations" => f.translations = true,
            "rotations" => f.rotations = true,
            "scale" => f.scale = true,
            other => {
                return Err(Error::invalid_setup(format!(
                    "--trivial: unknown '{other}' (affine, similarity, none, translations, \
                     rotations, scale)"
                )));
            }
        }
    }
    Ok(f)
}

fn parse_solver(s: &str) -> Result<EigenSolver> {
    match s {
        "auto" => Ok(EigenSolver::Auto),
        "dense" => Ok(EigenSolver::Dense),
        "sparse" => Ok(EigenSolver::Sparse),
        other => Err(Error::invalid_setup(format!(
            "--solver: unknown '{other}' (auto, dense, sparse)"
        ))),
    }
}

fn parse_pair<T: std::str::FromStr>(s: &str, what: &str) -> Result<(T, T)> {
    let bad = || {
        Error::invalid_setup(format!(
            "{what}: expected two comma-separated numbers, got '{s}'"
        ))
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}

/// Names `explore` writes into its output directory (and may replace).
fn owns(name: &str) -> bool {
    matches!(name, "modes.json" | "grid.json")
        || crate::common::is_numbered_mesh(name, "mode_", &["_minus", "_plus"])
        || crate::common::is_numbered_mesh(name, "grid_", &[])
}

/// The shape space's report in the shared vocabulary: its stage times move to `stages_ms`
/// and `timings_ms` is the command's (`null_space` and `hessian` are the setup, there is
/// no factorization or iteration to report).
fn space_report(
    mesh: &std::path::Path,
    report: &ShapeSpaceReport,
) -> Result<crate::report::Report> {
    let stages = report.timings_ms;
    crate::report::Report::about(mesh)
        .merge(report)?
        .with("stages_ms", stages)?
        .timings(crate::report::Timings::command(
            Some(stages.null_space + stages.hessian),
            None,
            None,
        ))
}

fn check_format(f: &str) -> Result<&str> {
    match f {
        "obj" | "off" | "ply" => Ok(f),
        other => Err(Error::invalid_setup(format!(
            "--format: unknown '{other}' (obj, off, ply)"
        ))),
    }
}

/// The files of the modes form: two meshes per mode, then `modes.json` (written last).
fn mode_names(modes: usize, format: &str) -> Vec<String> {
    (0..modes)
        .flat_map(|i| {
            [
                format!("mode_{i}_minus.{format}"),
                format!("mode_{i}_plus.{format}"),
            ]
        })
        .chain(["modes.json".to_string()])
        .collect()
}

/// The files of the grid form, row by row, then `grid.json`.
fn grid_names(n: usize, format: &str) -> Vec<String> {
    (0..n * n)
        .map(|k| format!("grid_{}_{}.{format}", k / n, k % n))
        .chain(["grid.json".to_string()])
        .collect()
}

pub fn run(args: Args) -> Result<()> {
    if let Some(path) = &args.render {
        if args.grid.is_none() {
            return Err(Error::invalid_setup(
                "--render draws a grid: it needs --grid N",
            ));
        }
        crate::cmd::render::check_png_output(path, &[args.mesh.as_path()])?;
    }
    // Validate everything cheap before the computation.
    let opts = args.space.options()?;
    let format = check_format(args.format.as_deref().unwrap_or("obj"))?.to_string();
    crate::common::check_format_agrees(args.format.as_deref(), &args.output, args.at.is_none())?;
    if !(args.amplitude.is_finite() && args.amplitude > 0.0) {
        return Err(Error::invalid_setup(format!(
            "--amplitude must be a positive number, got {}",
            args.amplitude
        )));
    }
    let pair: Option<(usize, usize)> = args
        .pair
        .as_deref()
        .map(|p| parse_pair(p, "--pair"))
        .transpose()?;
    let at: Option<(f64, f64)> = args
        .at
        .as_deref()
        .map(|p| parse_pair(p, "--at"))
        .transpose()?;
    if let Some((u, v)) = at
        && !(u.is_finite() && v.is_finite())
    {
        return Err(Error::invalid_setup("--at: u and v must be finite"));
    }
    match (pair, at, args.grid) {
        (None, Some(_), _) | (None, _, Some(_)) => {
            return Err(Error::invalid_setup("--at and --grid need --pair i,j"));
        }
        (Some(_), Some(_), Some(_)) => {
            return Err(Error::invalid_setup(
                "--at and --grid: give one of them, not both",
            ));
        }
        (Some(_), None, None) => {
            return Err(Error::invalid_setup("--pair needs --at u,v or --grid N"));
        }
        (_, _, Some(n)) if !(2..=50).contains(&n) => {
            return Err(Error::invalid_setup(format!(
                "--grid must be between 2 and 50, got {n}"
            )));
        }
        _ => {}
    }
    if let Some((i, j)) = pair {
        let need = i.max(j) + 1;
        if need > opts.modes {
            return Err(Error::invalid_setup(format!(
                "--pair {i},{j} needs at least {need} modes (--modes {})",
                opts.modes
            )));
        }
    }
    // Every output path is checked before the (possibly long) computation.
    let mut inputs = vec![args.mesh.as_path()];
    inputs.extend(args.origin.as_deref());
    let out_dir = crate::common::OwnedDir {
        dir: &args.output,
        command: "explore",
        owns,
    };
    match (at, args.grid) {
        (Some(_), _) => check_outputs(&args.output, None, &inputs)?,
        (None, Some(n)) => out_dir.check(&grid_names(n, &format), &inputs)?,
        // At most `modes` modes are computed: check every name they could take.
        (None, None) => out_dir.check(&mode_names(opts.modes, &format), &inputs)?,
    }
    let mesh = polyaffine::io::read_mesh(&args.mesh)?.mesh;
    let origin_mesh = match &args.origin {
        Some(path) => {
            let o = polyaffine::io::read_mesh(path)?.mesh;
            if o.num_vertices() != mesh.num_vertices() || o.faces() != mesh.faces() {
                return Err(Error::invalid_setup(format!(
                    "--origin {}: not the connectivity of {} ({} vertices, {} faces against \
                     {} and {}, or different faces)",
                    path.display(),
                    args.mesh.display(),
                    o.num_vertices(),
                    o.num_faces(),
                    mesh.num_vertices(),
                    mesh.num_faces()
                )));
            }
            Some(o)
        }
        None => None,
    };
    let mut space = crate::common::with_spinner("computing the shape space", || {
        ShapeSpace::new(&mesh, &opts)
    })?;
    let origin_distance = match &origin_mesh {
        Some(o) => {
            let d = space.recenter_at(&o.positions)?;
            eprintln!(
                "expanding about {} ({} of the diagonal from the shape space before \
                 projection)",
                args.origin
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
                crate::human::number(d)
            );
            Some(d)
        }
        None => None,
    };
    let space = space;
    let report = space.report();
    if let Some(note) = &report.solver_note {
        eprintln!("note: {note}");
    }
    if let Some(pair) = pair
        && space.modes().len() <= pair.0.max(pair.1)
    {
        return Err(Error::invalid_setup(format!(
            "the shape space has only {} non-trivial modes (dimension {} per coordinate, \
             {} trivial fields filtered). {}",
            space.modes().len(),
            report.dimension,
            report.trivial_modes,
            what_to_try(report, &mesh)
        )));
    }
    let with = |p: Vec<Vec3>| -> Result<PolyMesh> { mesh.with_positions(p) };

    match (pair, at, args.grid) {
        (Some(pair), Some((u, v)), None) => {
            let out = with(space.at(pair, u, v)?)?;
            crate::finite::check(report)
                .map_err(|e| Error::Numerical(format!("the shape space is not finite ({e})")))?;
            let p = PlanaritySummary::of_mesh(&out);
            let json = space_report(&args.mesh, report)?
                .with("output", args.output.display().to_string())?
                .with("pair", [pair.0, pair.1])?
                .with("at", [u, v])?
                .with("output_planarity", p)?;
            polyaffine::io::write_mesh(&args.output, &out)?;
            json.print_if(args.json)?;
            eprintln!(
                "explore: wrote {} (modes {} and {} at {u}, {v}; {}; the space has {} per \
                 coordinate)",
                args.output.display(),
                pair.0,
                pair.1,
                crate::human::planarity(&p, crate::human::planarity_applies(&out)),
                crate::human::count(report.dimension, "dimension")
            );
        }
        (Some(pair), None, Some(n)) => {
            // Build every mesh first, then write: an error leaves nothing behind.
            let a = args.amplitude;
            let names = grid_names(n, &format);
            let mut meshes = Vec::new();
            let mut points = Vec::new();
            for r in 0..n {
                for c in 0..n {
                    let u = -a + 2.0 * a * c as f64 / (n - 1) as f64;
                    let v = -a + 2.0 * a * r as f64 / (n - 1) as f64;
                    let m = with(space.at(pair, u, v)?)?;
                    let name = names[r * n + c].clone();
                    points.push(GridPoint {
                        u,
                        v,
                        file: name.clone(),
                        planarity: PlanaritySummary::of_mesh(&m),
                    });
                    meshes.push((name, m));
                }
            }
            let captions: Vec<String> = points
                .iter()
                .map(|p| {
                    format!(
                        "u {}, v {}",
                        crate::human::number(p.u),
                        crate::human::number(p.v)
                    )
                })
                .collect();
            let json = space_report(&args.mesh, report)?.merge(&GridJson {
                pair: [pair.0, pair.1],
                amplitude: a,
                n,
                points,
            })?;
            let picture = match &args.render {
                Some(path) => {
                    let panels: Vec<(&PolyMesh, String)> = meshes
                        .iter()
                        .zip(captions)
                        .map(|((_, m), c)| (m, c))
                        .collect();
                    Some((
                        path,
                        crate::cmd::render::panels_png(&panels, n, [240, 240])?,
                    ))
                }
                None => None,
            };
            let mut files = mesh_files(&meshes)?;
            files.push(("grid.json".to_string(), json.text()?.into_bytes()));
            out_dir.replace(&files)?;
            if let Some((path, png)) = picture {
                polyaffine::io::write_atomic(path, &png)?;
            }
            json.print_if(args.json)?;
            eprintln!("explore: wrote a {n}×{n} grid to {}", args.output.display());
        }
        _ => {
            let a = args.amplitude;
            let names = mode_names(space.modes().len(), &format);
            let mut meshes = Vec::new();
            let mut files = Vec::new();
            for (i, mode) in space.modes().iter().enumerate() {
                let minus = with(space.along_modes(&[(i, -a)])?)?;
                let plus = with(space.along_modes(&[(i, a)])?)?;
                let (nm, np) = (names[2 * i].clone(), names[2 * i + 1].clone());
                files.push(ModeFiles {
                    index: i,
                    eigenvalue: mode.eigenvalue,
                    minus: nm.clone(),
                    plus: np.clone(),
                    planarity_minus: PlanaritySummary::of_mesh(&minus),
                    planarity_plus: PlanaritySummary::of_mesh(&plus),
                });
                meshes.push((nm, minus));
                meshes.push((np, plus));
            }
            let note = space.modes().is_empty().then(|| {
                format!(
                    "no non-trivial modes: the shape space has {} per coordinate ({} in all) \
                     and the {} filtered trivial fields take all of it. {}",
                    crate::human::count(report.dimension, "dimension"),
                    3 * report.dimension,
                    report.trivial_modes,
                    what_to_try(report, &mesh)
                )
            });
            if let Some(n) = &note {
                eprintln!("{n}");
            }
            let json = space_report(&args.mesh, report)?.merge(&ModesJson {
                note,
                origin: args.origin.as_ref().map(|p| p.display().to_string()),
                origin_distance,
                vertices: mesh.num_vertices(),
                faces: mesh.num_faces(),
                energy: opts.energy,
                amplitude: a,
                input_planarity: PlanaritySummary::of_mesh(&mesh),
                modes: files,
            })?;
            let mut files = mesh_files(&meshes)?;
            files.push(("modes.json".to_string(), json.text()?.into_bytes()));
            out_dir.replace(&files)?;
            json.print_if(args.json)?;
            if !space.modes().is_empty() {
                let lowest: Vec<String> = report
                    .eigenvalues
                    .iter()
                    .take(4)
                    .map(|&e| crate::human::number(e))
                    .collect();
                eprintln!(
                    "explore: {} in {} (the shape space has {} per coordinate{}; lowest \
                     eigenvalues {}{})",
                    crate::human::count(space.modes().len(), "mode"),
                    args.output.display(),
                    crate::human::count(report.dimension, "dimension"),
                    if report.dimension_exact {
                        ""
                    } else {
                        ", at least: the sparse solver counts, it does not compute the rank"
                    },
                    lowest.join(", "),
                    if report.eigenvalues.len() > 4 {
                        ", ..."
                    } else {
                        ""
                    }
                );
            }
        }
    }
    Ok(())
}
