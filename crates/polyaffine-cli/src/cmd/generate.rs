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

#[derive(clap::Args)]
struct Output {
    /// Output mesh (.obj, .off or .ply)
    #[arg(short, long, value_name = "FILE")]
    output: PathBuf,
    /// Choose the size parameters to get at least N faces (instead of giving them)
    #[arg(long, value_name = "N")]
    faces: Option<usize>,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct TranslationalArgs {
    /// Quads along x
    #[arg(long, conflicts_with = "faces")]
    nx: Option<usize>,
    /// Quads along y
    #[arg(long, conflicts_with = "faces")]
    ny: Option<usize>,
    /// Extent in x
    #[arg(long)]
    size_x: Option<f64>,
    /// Extent in y
    #[arg(long)]
    size_y: Option<f64>,
    /// f(x) = a·x²
    #[arg(long)]
    a: Option<f64>,
    /// g(y) = b·y²
    #[arg(long)]
    b: Option<f64>,
    /// Non-uniform spacing: > 0 denser at the centre, < 0 denser at the rim, 0 uniform
    #[arg(long)]
    grading: Option<f64>,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct RevolutionArgs {
    /// Bands along the meridian (built-in vase profile)
    #[arg(long, conflicts_with_all = ["faces", "profile"])]
    rings: Option<usize>,
    /// Angular segments
    #[arg(long)]
    segments: Option<usize>,
    /// Radius of the built-in profile
    #[arg(long, conflicts_with = "profile")]
    radius: Option<f64>,
    /// Height of the built-in profile
    #[arg(long, conflicts_with = "profile")]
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
    /// Segments around the axis
    #[arg(long, conflicts_with = "faces")]
    segments: Option<usize>,
    /// Segments around the tube
    #[arg(long, conflicts_with = "faces")]
    minor_segments: Option<usize>,
    #[arg(long)]
    major_radius: Option<f64>,
    #[arg(long)]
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
    /// Hexagons per row
    #[arg(long, conflicts_with = "faces")]
    nx: Option<usize>,
    /// Rows of hexagons
    #[arg(long, conflicts_with = "faces")]
    ny: Option<usize>,
    /// Width of the sample lattice
    #[arg(long)]
    size: Option<f64>,
    /// The convex surface whose tangent planes are intersected
    #[arg(long, value_enum, default_value = "paraboloid")]
    surface: SurfaceKind,
    /// Paraboloid curvature along x
    #[arg(long, conflicts_with = "radius")]
    a: Option<f64>,
    /// Paraboloid curvature along y
    #[arg(long, conflicts_with = "radius")]
    b: Option<f64>,
    /// Sphere radius (with --surface sphere)
    #[arg(long)]
    radius: Option<f64>,
    #[command(flatten)]
    out: Output,
}

#[derive(clap::Args)]
// Negative numbers are values (a saddle has a < 0), and bad ones reach our own checks.
#[command(allow_negative_numbers = true)]
struct MixedArgs {
    /// Latitude bands
    #[arg(long, conflicts_with = "faces")]
    rings: Option<usize>,
    /// Angular segments
    #[arg(long, conflicts_with = "faces")]
    segments: Option<usize>,
    #[arg(long)]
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
    /// Octagon columns
    #[arg(long, conflicts_with = "faces")]
    nx: Option<usize>,
    /// Octagon rows
    #[arg(long, conflicts_with = "faces")]
    ny: Option<usize>,
    /// Edge length
    #[arg(long)]
    edge: Option<f64>,
    /// Leave the patch in the xy plane (no tilt)
    #[arg(long)]
    flat: bool,
    #[command(flatten)]
    out: Output,
}

pub fn run(args: Args) -> Result<()> {
    let (name, mesh, out) = build(args.kind)?;
    polyaffine::io::write_mesh(&out, &mesh)?;
    let summary = PlanaritySummary::of_mesh(&mesh);
    let mut degrees = BTreeMap::new();
    for f in 0..mesh.num_faces() {
        *degrees.entry(mesh.faces().degree(f)).or_insert(0usize) += 1;
    }
    let degrees: Vec<String> = degrees.iter().map(|(d, n)| format!("{n}×{d}")).collect();
    println!(
        "wrote {}: {name}, {} vertices, {} faces ({}), planarity max {:.3e} %",
        out.display(),
        mesh.num_vertices(),
        mesh.num_faces(),
        degrees.join(", "),
        summary.max
    );
    Ok(())
}

fn build(kind: Kind) -> Result<(&'static str, PolyMesh, PathBuf)> {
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
            ("translational surface", p.build()?, a.out.output)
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
                                "give either --faces or --segments, not both",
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
                                "give either --faces or --segments, not both",
                            ));
                        }
                        p = p.with_target_faces(positive_target(n)?);
                    }
                    p.build()?
                }
            };
            ("surface of revolution", mesh, a.out.output)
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
            ("torus", p.build()?, a.out.output)
        }
        Kind::PlanarHex(a) => {
            let d = PlanarHexParams::default();
            let surface = match a.surface {
                SurfaceKind::Paraboloid => {
                    let (da, db) = match d.surface {
                        ConvexSurface::Paraboloid { a, b } => (a, b),
                        ConvexSurface::Sphere { .. } => (1.0, 1.0),
                    };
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
                        radius: a.radius.unwrap_or(1.0),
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
            ("planar-hexagon mesh", p.build()?, a.out.output)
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
            (name, p.build()?, a.out.output)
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
            ("4/6/8-gon tiling", p.build()?, a.out.output)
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
