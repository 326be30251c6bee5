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
    /// and merge vertices that coincide (e.g. 1e-7)
    #[arg(long, value_name = "TOL")]
    pub weld: Option<f64>,
    /// Remove vertices that no face uses
    #[arg(long)]
    pub drop_unused: bool,
    /// Orient every connected component consistently (keeps each component's first face)
    #[arg(long)]
    pub orient: bool,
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
    if let Some(tol) = args.weld {
        let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
        let r = mesh.weld(tol * diag);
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
        done.push(format!("dropped {dropped} unused vertices"));
    }
    if args.orient {
        let r = mesh.orient_consistently();
        done.push(format!("flipped {} faces", r.flipped_faces));
        if r.remaining_inconsistent_edges > 0 {
            done.push(format!(
                "{} edges still disagree (a component is not orientable)",
                r.remaining_inconsistent_edges
            ));
        }
    }
    polyaffine::io::write_mesh(&args.output, &mesh)?;
    eprintln!(
        "wrote {}: {} vertices, {} faces{}{}",
        args.output.display(),
        mesh.num_vertices(),
        mesh.num_faces(),
        if done.is_empty() { "" } else { "; " },
        done.join("; ")
    );
    Ok(())
}
