//! `polyaffine generate KIND [params] -o FILE`: writes one of the library's exactly planar
//! meshes (`polyaffine::generate`). Size parameters default to the library's defaults;
//! `--faces N` instead picks the smallest size with at least N faces (for benchmarks).
//! The mesh is built completely before anything is written, and the write is atomic, so
//! an error never leaves a partial file.

use polyaffine::generate::{
    ConvexSurface, MixedParams, PlanarHexParams, PolygonMixParams, RevolutionParams, TorusParams,
    TranslationalParams, revolution, revolution_closed, revolution_with_poles,
};
use polyaffine::quality::PlanaritySummary;
use polyaffine::{Error, PolyMesh, Result};
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    kind: Kind,
}

#[derive(clap::Subcommand)]
enum Kind {
    /// z = a·x² + b·y² as a grid of planar parallelograms (a translational surface); disk
    Translational(TranslationalArgs),
    /// A surface of revolution: planar trapezoids; open tube (2 boundary loops)
    Revolution(RevolutionArgs),
    /// A torus: closed planar-quad mesh of genus 1
    Torus(TorusArgs),
    /// Planar convex hexagons from tangent planes of a paraboloid or sphere; disk
    PlanarHex(PlanarHexArgs),
    /// Triangles + planar trapezoids: a dome (disk) or, with --closed, a sphere
    Mixed(MixedArgs),
    /// Octagons, squares and hexagons (truncated square tiling), tilted flat patch; disk
    PolygonMix(PolygonMixArgs),
}

/// An option's help line with the library default it takes when it is not given.
fn with_default(text: &str, value: impl std::fmt::Display) -> String {
    format!("{text} [default: {value}]")
}

/// The default paraboloid curvatures (a, b) of `generate planar-hex`.
fn paraboloid_default() -> (f64, f64) {
    match PlanarHexParams::default().surface {
        ConvexSurface::Paraboloid { a, b } => (a, b),
        ConvexSurface::Sphere { .. } => (1.0, 1.0),
    }
}

/// The sphere radius of `generate planar-hex --surface sphere` when `--radius` is not given.
const SPHERE_RADIUS: f64 = 1.0;

#[derive(clap::Args)]
struct Output {
    /// Output mesh (.obj, .off or .ply)
    #[arg(short, long, value_name = "FILE")]
    output: PathBuf,
    /// Choose the size parameters to get at least N faces (instead of giving them)
    #[arg(long, value_name = "N")]
    faces: Option<usize>,
    /// Print a report (the mesh written, counts, planarity) as JSON on stdout
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct TranslationalArgs {
    #[arg(long, conflicts_with = "faces", help = with_default("Quads along x", TranslationalParams::default().nx))]
    nx: Option<usize>,
    #[arg(long, conflicts_with = "faces", help = with_default("Quads along y", TranslationalParams::default().ny))]
    ny: Option<usize>,
    #[arg(long, help = with_default("Extent in x", TranslationalParams::default().size_x))]
    size_x: Option<f64>,
    #[arg(long, help = with_default("Extent in y", TranslationalParams::default().size_y))]
    size_y: Option<f64>,
    #[arg(long, help = with_default("f(x) = a·x²", TranslationalParams::default().a))]
    a: Option<f64>,
    #[arg(long, help = with_default("g(y) = b·y²", TranslationalParams::default().b))]
    b: Option<f64>,
    #[arg(long, help = with_default("Non-uniform spacing: > 0 denser at the centre, < 0 denser at the rim, 0 uniform", TranslationalParams::default().grading))]
    grading: Option<f64>,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct RevolutionArgs {
    #[arg(long, conflicts_with_all = ["faces", "profile"], help = with_default("Bands along the meridian (built-in vase profile)", RevolutionParams::default().rings))]
    rings: Option<usize>,
    #[arg(long, help = with_default("Angular segments", RevolutionParams::default().segments))]
    segments: Option<usize>,
    #[arg(long, conflicts_with = "profile", help = with_default("Radius of the built-in profile", RevolutionParams::default().radius))]
    radius: Option<f64>,
    #[arg(long, conflicts_with = "profile", help = with_default("Height of the built-in profile", RevolutionParams::default().height))]
    height: Option<f64>,
    /// Own meridian polyline "r,z r,z ...": an end with r = 0 is a pole (triangle fan)
    #[arg(long, value_name = "POINTS", allow_hyphen_values = true)]
    profile: Option<String>,
    /// With --profile: the profile is a closed polygon (a torus-like closed mesh)
    #[arg(long, requires = "profile")]
    closed: bool,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct TorusArgs {
    #[arg(long, conflicts_with = "faces", help = with_default("Segments around the axis", TorusParams::default().segments))]
    segments: Option<usize>,
    #[arg(long, conflicts_with = "faces", help = with_default("Segments around the tube", TorusParams::default().minor_segments))]
    minor_segments: Option<usize>,
    #[arg(long, help = with_default("Distance from the axis to the tube centre", TorusParams::default().major_radius))]
    major_radius: Option<f64>,
    #[arg(long, help = with_default("Tube radius", TorusParams::default().minor_radius))]
    minor_radius: Option<f64>,
    #[command(flatten)]
    out: Output,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SurfaceKind {
    Paraboloid,
    Sphere,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct PlanarHexArgs {
    #[arg(long, conflicts_with = "faces", help = with_default("Hexagons per row", PlanarHexParams::default().nx))]
    nx: Option<usize>,
    #[arg(long, conflicts_with = "faces", help = with_default("Rows of hexagons", PlanarHexParams::default().ny))]
    ny: Option<usize>,
    #[arg(long, help = with_default("Width of the sample lattice", PlanarHexParams::default().size))]
    size: Option<f64>,
    /// The convex surface whose tangent planes are intersected
    #[arg(long, value_enum, default_value = "paraboloid")]
    surface: SurfaceKind,
    #[arg(long, conflicts_with = "radius", help = with_default("Paraboloid curvature along x", paraboloid_default().0))]
    a: Option<f64>,
    #[arg(long, conflicts_with = "radius", help = with_default("Paraboloid curvature along y", paraboloid_default().1))]
    b: Option<f64>,
    #[arg(long, help = with_default("Sphere radius (with --surface sphere)", SPHERE_RADIUS))]
    radius: Option<f64>,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct MixedArgs {
    #[arg(long, conflicts_with = "faces", help = with_default("Latitude bands", MixedParams::default().rings))]
    rings: Option<usize>,
    #[arg(long, conflicts_with = "faces", help = with_default("Angular segments", MixedParams::default().segments))]
    segments: Option<usize>,
    #[arg(long, help = with_default("Sphere radius", MixedParams::default().radius))]
    radius: Option<f64>,
    /// The whole sphere (two poles, closed) instead of a dome
    #[arg(long)]
    closed: bool,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct PolygonMixArgs {
    #[arg(long, conflicts_with = "faces", help = with_default("Octagon columns", PolygonMixParams::default().nx))]
    nx: Option<usize>,
    #[arg(long, conflicts_with = "faces", help = with_default("Octagon rows", PolygonMixParams::default().ny))]
    ny: Option<usize>,
    #[arg(long, help = with_default("Edge length", PolygonMixParams::default().edge))]
    edge: Option<f64>,
    /// Leave the patch in the xy plane (no tilt)
    #[arg(long)]
    flat: bool,
    #[command(flatten)]
    out: Output,
}

pub fn run(args: Args) -> Result<()> {
    // The output path is checked before any work (a missing directory is named).
    crate::common::check_outputs(&output_of(&args.kind).output, None, &[])?;
    let (name, mesh, out) = build(args.kind)?;
    let summary = PlanaritySummary::of_mesh(&mesh);
    let mut degrees = BTreeMap::new();
    for f in 0..mesh.num_faces() {
        *degrees.entry(mesh.faces().degree(f)).or_insert(0usize) += 1;
    }
    let report = crate::report::Report::about(&out.output)
        .with("kind", name)?
        .with("vertices", mesh.num_vertices())?
        .with("faces", mesh.num_faces())?
        .with("face_degrees", &degrees)?
        .with("planarity", summary)?
        .timings(crate::report::Timings::command(None, None, None))?;
    polyaffine::io::write_mesh(&out.output, &mesh)?;
    report.print_if(out.json)?;
    let degrees: Vec<String> = degrees.iter().map(|(d, n)| format!("{n}×{d}")).collect();
    use crate::human::{count, count_of, planarity};
    eprintln!(
        "generate: wrote {}: {name}, {}, {} ({} vertices each), {}",
        out.output.display(),
        count_of(mesh.num_vertices(), "vertex", "vertices"),
        count(mesh.num_faces(), "face"),
        degrees.join(", "),
        planarity(&summary, crate::human::planarity_applies(&mesh))
    );
    Ok(())
}

fn output_of(kind: &Kind) -> &Output {
    match kind {
        Kind::Translational(a) => &a.out,
        Kind::Revolution(a) => &a.out,
        Kind::Torus(a) => &a.out,
        Kind::PlanarHex(a) => &a.out,
        Kind::Mixed(a) => &a.out,
        Kind::PolygonMix(a) => &a.out,
    }
}

fn build(kind: Kind) -> Result<(&'static str, PolyMesh, Output)> {
    Ok(match kind {
        Kind::Translational(a) => {
            let d = TranslationalParams::default();
            let mut p = TranslationalParams {
                nx: a.nx.unwrap_or(d.nx),
                ny: a.ny.unwrap_or(d.ny),
                size_x: a.size_x.unwrap_or(d.size_x),
                size_y: a.size_y.unwrap_or(d.size_y),
                a: a.a.unwrap_or(d.a),
                b: a.b.unwrap_or(d.b),
                grading: a.grading.unwrap_or(d.grading),
            };
            if let Some(n) = a.out.faces {
                p = p.with_target_faces(positive_target(n)?);
            }
            ("translational surface", p.build()?, a.out)
        }
        Kind::Revolution(a) => {
            let mesh = match &a.profile {
                Some(text) => {
                    let profile = parse_profile(text)?;
                    let spans = if a.closed {
                        profile.len()
                    } else {
                        profile.len().saturating_sub(1)
                    };
                    let segments = match (a.out.faces, a.segments) {
                        (Some(_), Some(_)) => {
                            return Err(Error::invalid_setup(
                                "--faces and --segments: give one of them, not both",
                            ));
                        }
                        (Some(n), None) => positive_target(n)?.div_ceil(spans.max(1)).max(3),
                        (None, s) => s.unwrap_or(RevolutionParams::default().segments),
                    };
                    let has_pole = profile.first().is_some_and(|p| p.0 == 0.0)
                        || profile.last().is_some_and(|p| p.0 == 0.0);
                    if a.closed {
                        revolution_closed(&profile, segments)?
                    } else if has_pole {
                        revolution_with_poles(&profile, segments)?
                    } else {
                        revolution(&profile, segments)?
                    }
                }
                None => {
                    let d = RevolutionParams::default();
                    let mut p = RevolutionParams {
                        rings: a.rings.unwrap_or(d.rings),
                        segments: a.segments.unwrap_or(d.segments),
                        radius: a.radius.unwrap_or(d.radius),
                        height: a.height.unwrap_or(d.height),
                    };
                    if let Some(n) = a.out.faces {
                        if a.segments.is_some() {
                            return Err(Error::invalid_setup(
                                "--faces and --segments: give one of them, not both",
                            ));
                        }
                        p = p.with_target_faces(positive_target(n)?);
                    }
                    p.build()?
                }
            };
            ("surface of revolution", mesh, a.out)
        }
        Kind::Torus(a) => {
            let d = TorusParams::default();
            let mut p = TorusParams {
                segments: a.segments.unwrap_or(d.segments),
                minor_segments: a.minor_segments.unwrap_or(d.minor_segments),
                major_radius: a.major_radius.unwrap_or(d.major_radius),
                minor_radius: a.minor_radius.unwrap_or(d.minor_radius),
            };
            if let Some(n) = a.out.faces {
                p = p.with_target_faces(positive_target(n)?);
            }
            ("torus", p.build()?, a.out)
        }
        Kind::PlanarHex(a) => {
            let d = PlanarHexParams::default();
            let surface = match a.surface {
                SurfaceKind::Paraboloid => {
                    let (da, db) = paraboloid_default();
                    if a.radius.is_some() {
                        return Err(Error::invalid_setup("--radius needs --surface sphere"));
                    }
                    ConvexSurface::Paraboloid {
                        a: a.a.unwrap_or(da),
                        b: a.b.unwrap_or(db),
                    }
                }
                SurfaceKind::Sphere => {
                    if a.a.is_some() || a.b.is_some() {
                        return Err(Error::invalid_setup(
                            "--a and --b need --surface paraboloid",
                        ));
                    }
                    ConvexSurface::Sphere {
                        radius: a.radius.unwrap_or(SPHERE_RADIUS),
                    }
                }
            };
            let mut p = PlanarHexParams {
                nx: a.nx.unwrap_or(d.nx),
                ny: a.ny.unwrap_or(d.ny),
                size: a.size.unwrap_or(d.size),
                surface,
            };
            if let Some(n) = a.out.faces {
                p = p.with_target_faces(positive_target(n)?);
            }
            ("planar-hexagon mesh", p.build()?, a.out)
        }
        Kind::Mixed(a) => {
            let d = MixedParams {
                closed: a.closed,
                ..MixedParams::default()
            };
            let mut p = MixedParams {
                rings: a.rings.unwrap_or(d.rings),
                segments: a.segments.unwrap_or(d.segments),
                radius: a.radius.unwrap_or(d.radius),
                closed: a.closed,
            };
            if let Some(n) = a.out.faces {
                p = p.with_target_faces(positive_target(n)?);
            }
            let name = if a.closed {
                "triangle/quad sphere"
            } else {
                "triangle/quad dome"
            };
            (name, p.build()?, a.out)
        }
        Kind::PolygonMix(a) => {
            let d = PolygonMixParams::default();
            let mut p = PolygonMixParams {
                nx: a.nx.unwrap_or(d.nx),
                ny: a.ny.unwrap_or(d.ny),
                edge: a.edge.unwrap_or(d.edge),
                rotation: if a.flat { [0.0; 3] } else { d.rotation },
            };
            if let Some(n) = a.out.faces {
                p = p.with_target_faces(positive_target(n)?);
            }
            ("4/6/8-gon tiling", p.build()?, a.out)
        }
    })
}

fn positive_target(n: usize) -> Result<usize> {
    if n == 0 {
        return Err(Error::invalid_setup("--faces must be at least 1"));
    }
    if n > polyaffine::generate::MAX_FACES {
        return Err(Error::invalid_setup(format!(
            "--faces {n} is more than the limit of {} faces",
            polyaffine::generate::MAX_FACES
        )));
    }
    Ok(n)
}

/// Parses "r,z r,z ..." (whitespace or ';' between points).
fn parse_profile(text: &str) -> Result<Vec<(f64, f64)>> {
    text.split(|c: char| c.is_whitespace() || c == ';')
        .filter(|s| !s.is_empty())
        .enumerate()
        .map(|(k, pt)| {
            let bad = || {
                Error::invalid_setup(format!(
                    "--profile: point {k} '{pt}' is not of the form r,z (two numbers)"
                ))
            };
            let (r, z) = pt.split_once(',').ok_or_else(bad)?;
            let r: f64 = r.trim().parse().map_err(|_| bad())?;
            let z: f64 = z.trim().parse().map_err(|_| bad())?;
            Ok((r, z))
        })
        .collect()
}
