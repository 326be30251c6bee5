//! `polyaffine bench planarize MESH...`: planarize each mesh (default options, 1e-8 %) and
//! print one JSON line per mesh: setup (connectivity checks + symbolic analysis) and solve
//! times, iterations, input/output planarity and displacement. The solve time is the
//! median over `--runs` solves on the same Planarizer (reusing its symbolic analysis).

use polyaffine::io::read_mesh;
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh files
    #[arg(required = true)]
    pub meshes: Vec<PathBuf>,
    /// Target planarity in percent
    #[arg(long, default_value_t = 1e-8)]
    pub tol: f64,
    /// Iteration limit
    #[arg(long, default_value_t = 100)]
    pub max_iters: usize,
    /// Run the optimality phase (KKT point of least movement)
    #[arg(long)]
    pub least_movement: bool,
    /// Timed solves per mesh (median reported)
    #[arg(long, default_value_t = 3)]
    pub runs: usize,
}

pub fn run(args: Args) -> polyaffine::Result<()> {
    for path in &args.meshes {
        let mesh = read_mesh(path)?.mesh;
        let options = PlanarizeOptions {
            tolerance: args.tol,
            max_iterations: args.max_iters,
            least_movement: args.least_movement,
            ..Default::default()
        };
        let t = Instant::now();
        let mut planarizer = Planarizer::new(&mesh, &options)?;
        let setup_ms = t.elapsed().as_secs_f64() * 1e3;
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..args.runs.max(1) {
            let t = Instant::now();
            let r = planarizer.solve(&mesh.positions, None)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
            last = Some(r);
        }
        let solve_ms = super::median(times);
        let r = last.expect("at least one run").report;
        let line = serde_json::json!({
            "bench": "planarize",
            "mesh": path.display().to_string(),
            "vertices": mesh.num_vertices(),
            "faces": mesh.num_faces(),
            "unknowns": planarizer.num_unknowns(),
            "timings_ms": {
                "setup": setup_ms,
                // Refactored in every iteration: inside per_iteration.
                "factorize": null,
                "per_iteration": (r.iterations > 0).then(|| solve_ms / r.iterations as f64),
                "total": setup_ms + solve_ms,
            },
            "solve_ms": solve_ms,
            "iterations": r.iterations,
            "converged": r.converged,
            "input_planarity": r.input_planarity,
            "output_planarity": r.output_planarity,
            "max_displacement": r.max_displacement,
            "stationarity_residual": r.stationarity_residual,
            "mean_displacement": r.mean_displacement,
        });
        println!("{line}");
    }
    Ok(())
}
