//! `polyaffine convert IN -o OUT [--weld TOL] [--drop-unused] [--orient]`: reads any mesh
//! format, applies the library's opt-in repairs (mesh/repair.rs) in that order, and writes
//! the format OUT's extension names. A polygon soup (every face with its own vertices, as
//! catenoid3.off) becomes an editable mesh with `--weld 1e-7 --drop-unused --orient`.

use crate::common::check_outputs;
use polyaffine::{Error, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Input mesh (.obj, .off or .ply)
    pub input: PathBuf,
    /// Output mesh; the format comes from the extension (.obj, .off or .ply)
    #[arg(short, long)]
    pub output: PathBuf,
    /// Merge duplicate positions: snap coordinates to a grid of TOL × bounding-box diagonal
    /// and merge vertices that coincide (e.g. 1e-7) [default: no welding]
    #[arg(long, value_name = "TOL")]
    pub weld: Option<f64>,
    /// Remove vertices that no face uses
    #[arg(long)]
    pub drop_unused: bool,
    /// Orient every connected component consistently (keeps each component's first face)
    #[arg(long)]
    pub orient: bool,
    /// Print a report (what was repaired, counts) as JSON on stdout
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> Result<()> {
    if let Some(tol) = args.weld
        && !(tol.is_finite() && tol >= 0.0)
    {
        return Err(Error::invalid_setup(format!(
            "--weld needs a finite, non-negative fraction of the diagonal, got {tol}"
        )));
    }
    check_outputs(&args.output, None, &[args.input.as_path()])?;
    let mut mesh = polyaffine::io::read_mesh(&args.input)?.mesh;
    let mut done = Vec::new();
    let mut report = crate::report::Report::about(&args.input)
        .with("output", args.output.display().to_string())?;
    if let Some(tol) = args.weld {
        let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
        let r = mesh.weld(tol * diag);
        report = report.with(
            "weld",
            polyaffine::info::WeldInfo {
                tolerance: tol * diag,
                vertices_before: r.vertices_before,
                vertices_after: r.vertices_after,
            },
        )?;
        done.push(format!(
            "welded {} -> {} vertices",
            r.vertices_before, r.vertices_after
        ));
        let degenerate = mesh.degenerate_faces().len();
        if degenerate > 0 {
            done.push(format!(
                "{degenerate} faces collapsed by welding (repeated vertices; a smaller TOL keeps them)"
            ));
        }
    }
    if args.drop_unused {
        let map = mesh.drop_unused_vertices();
        let dropped = map.iter().filter(|m| m.is_none()).count();
        report = report.with("dropped_vertices", dropped)?;
        done.push(format!("dropped {dropped} unused vertices"));
    }
    if args.orient {
        let r = mesh.orient_consistently();
        report = report.with("flipped_faces", r.flipped_faces)?.with(
            "remaining_inconsistent_edges",
            r.remaining_inconsistent_edges,
        )?;
        done.push(format!("flipped {} faces", r.flipped_faces));
        if r.remaining_inconsistent_edges > 0 {
            done.push(format!(
                "{} edges still disagree (a component is not orientable)",
                r.remaining_inconsistent_edges
            ));
        }
    }
    let report = report
        .with("vertices", mesh.num_vertices())?
        .with("faces", mesh.num_faces())?
        .with(
            "planarity",
            polyaffine::quality::PlanaritySummary::of_mesh(&mesh),
        )?
        .timings(crate::report::Timings::command(None, None, None))?;
    polyaffine::io::write_mesh(&args.output, &mesh)?;
    report.print_if(args.json)?;
    eprintln!(
        "convert: wrote {}: {}, {}{}{}",
        args.output.display(),
        crate::human::count_of(mesh.num_vertices(), "vertex", "vertices"),
        crate::human::count(mesh.num_faces(), "face"),
        if done.is_empty() { "" } else { "; " },
        done.join("; ")
    );
    Ok(())
}
