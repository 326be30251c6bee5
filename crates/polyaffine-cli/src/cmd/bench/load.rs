//! `polyaffine bench load MESH [--runs N]`: time reading a mesh and building its topology
//! (the acceptance figure for dragon_quad.off is <= 100 ms). Prints one JSON line.

use polyaffine::{Error, Result, Topology};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj, .off or .ply)
    pub mesh: PathBuf,
    /// Timed runs per measurement (the median is reported, after one warm-up run)
    #[arg(long, default_value_t = 10)]
    pub runs: usize,
}

pub fn run(args: Args) -> Result<()> {
    let runs = args.runs.max(1);
    let path = args.mesh.as_path();
    // Fail on a bad file before timing anything.
    let loaded = polyaffine::io::read_mesh(path)?;
    let (read_ms, _) = super::median_ms(runs, || polyaffine::io::read_mesh(path));
    let (topology_ms, topo) = super::median_ms(runs, || {
        Topology::new(loaded.mesh.faces(), loaded.mesh.num_vertices())
    });
    // The end-to-end figure is timed as one unit rather than summed from two medians.
    let (total_ms, _) = super::median_ms(runs, || -> Result<Topology> {
        let m = polyaffine::io::read_mesh(path)?.mesh;
        Ok(Topology::new(m.faces(), m.num_vertices()))
    });
    let report = serde_json::json!({
        "bench": "load",
        "mesh": path.display().to_string(),
        "runs": runs,
        "read_ms": read_ms,
        "topology_ms": topology_ms,
        // Reading and the topology, timed as one unit.
        "timings_ms": {"setup": total_ms, "factorize": null, "per_iteration": null, "total": total_ms},
        "vertices": loaded.mesh.num_vertices(),
        "faces": loaded.mesh.num_faces(),
        "corners": loaded.mesh.faces().num_corners(),
        "edges": topo.num_edges(),
    });
    let text = serde_json::to_string(&report)
        .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))?;
    println!("{text}");
    Ok(())
}
