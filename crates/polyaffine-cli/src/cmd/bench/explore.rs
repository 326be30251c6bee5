//! `polyaffine bench explore MESH... [--generated N...]`: time the full shape-space
//! precomputation (null space, Hessian, modes) and print one JSON line per mesh.

use crate::cmd::explore::SpaceArgs;
use polyaffine::generate::TranslationalParams;
use polyaffine::shape_space::ShapeSpace;
use polyaffine::{Error, PolyMesh, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh files (.obj, .off or .ply; at least one, or --generated)
    #[arg(required_unless_present = "generated")]
    pub meshes: Vec<PathBuf>,
    /// Also benchmark generated translational quad grids with about this many faces
    #[arg(long, value_delimiter = ',')]
    pub generated: Vec<usize>,
    #[command(flatten)]
    pub space: SpaceArgs,
    /// Timed runs per mesh (median reported, after one warm-up run)
    #[arg(long, default_value_t = 3)]
    pub runs: usize,
}

pub fn run(args: Args) -> Result<()> {
    let opts = args.space.options()?;
    let mut inputs: Vec<(String, PolyMesh)> = Vec::new();
    for p in &args.meshes {
        inputs.push((p.display().to_string(), polyaffine::io::read_mesh(p)?.mesh));
    }
    for &n in &args.generated {
        let m = TranslationalParams::default()
            .with_target_faces(n)
            .build()?;
        inputs.push((
            format!("generated translational {} quads", m.num_faces()),
            m,
        ));
    }
    if inputs.is_empty() {
        return Err(Error::invalid_setup(
            "--generated: give at least one mesh or --generated N",
        ));
    }
    for (name, mesh) in &inputs {
        let (total_ms, space) = super::median_ms(args.runs.max(1), || ShapeSpace::new(mesh, &opts));
        let space = space?;
        let r = space.report();
        let line = serde_json::json!({
            "bench": "explore",
            "mesh": name,
            "runs": args.runs.max(1),
            "vertices": mesh.num_vertices(),
            "faces": mesh.num_faces(),
            "solver": r.solver,
            "dimension": r.dimension,
            "appendix_b_bound": r.appendix_b_bound,
            "tolerance": r.tolerance,
            "sigma_kept_max": r.sigma_kept_max,
            "sigma_dropped_min": r.sigma_dropped_min,
            "gap": r.gap,
            "dimension_exact": r.dimension_exact,
            "dependent_constraints": r.dependent_constraints,
            "modes": r.eigenvalues.len(),
            "eigenvalues": r.eigenvalues,
            "stages_ms": r.timings_ms,
            "timings_ms": {
                "setup": r.timings_ms.null_space + r.timings_ms.hessian,
                "factorize": null,
                "per_iteration": null,
                "total": total_ms,
            },
            "peak_rss_mb": peak_rss_mb(),
        });
        println!("{line}");
    }
    Ok(())
}

/// Peak resident memory of this process (Linux), for the memory column of the README.
fn peak_rss_mb() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}
