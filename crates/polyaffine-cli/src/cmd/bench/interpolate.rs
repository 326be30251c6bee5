//! `polyaffine bench interpolate MESH…`: the cost of an interpolation frame against one
//! deformation iteration on the same mesh. Each mesh is bent with the README's benchmark
//! setup (hold the 10 % slab at one end of the longest bbox axis, rotate the opposite slab
//! by 60°: `Setup::slab_bend`) by `deform`; the result is the target Q of an interpolator
//! P → Q, whose frames at `--t` are then timed. Prints one JSON line per mesh.

use polyaffine::deform::{DeformOptions, Deformer};
use polyaffine::interp::{InterpOptions, Interpolator};
use polyaffine::io::read_mesh;
use polyaffine::quality::bounding_box_diagonal;
use polyaffine::setup::Setup;
use polyaffine::{Result, Topology, Vec3};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh files
    #[arg(required = true)]
    pub meshes: Vec<PathBuf>,
    /// Bend angle of the far slab, degrees
    #[arg(long, default_value_t = 60.0)]
    pub degrees: f64,
    /// λ of both the deformation and the interpolation
    #[arg(long, default_value_t = 1.0)]
    pub lambda: f64,
    /// Frame parameters (timed)
    #[arg(
        long = "t",
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_value = "-0.5,0,0.25,0.5,0.75,1,1.5"
    )]
    pub t: Vec<f64>,
    /// Passes over the frame list (the median frame time is reported)
    #[arg(long, default_value_t = 5)]
    pub runs: usize,
}

fn max_dist(a: &[Vec3], b: &[Vec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

pub fn run(args: Args) -> Result<()> {
    for path in &args.meshes {
        let mesh = read_mesh(path)?.mesh;
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        let setup = Setup::slab_bend(&mesh, args.degrees).resolve(&mesh, &topo)?;
        let dopts = DeformOptions {
            lambda: args.lambda,
            ..Default::default()
        };
        let mut deformer = Deformer::new(&mesh, &setup, &dopts)?;
        let handle_targets = deformer.targets_from_setup(&setup);
        let solution = deformer.solve(&handle_targets)?;
        let dr = &solution.report;
        let target = mesh.with_positions(solution.positions.clone())?;

        let t0 = Instant::now();
        let iopts = InterpOptions {
            lambda: args.lambda,
            ..Default::default()
        };
        let mut interp = Interpolator::new(&mesh, std::slice::from_ref(&target), &iopts)?;
        let new_ms = t0.elapsed().as_secs_f64() * 1e3;

        let diag = bounding_box_diagonal(&mesh.positions);
        let (mut solve, mut frame_total) = (Vec::new(), Vec::new());
        let (mut planarity, mut constraint): (f64, f64) = (0.0, 0.0);
        // None (JSON null) when --t has no 0 or no 1.
        let (mut err0, mut err1) = (None, None);
        for _ in 0..args.runs.max(1) {
            for &t in &args.t {
                let s = Instant::now();
                let f = interp.frame(t)?;
                frame_total.push(s.elapsed().as_secs_f64() * 1e3);
                solve.push(f.solve_ms);
                planarity = planarity.max(f.output_planarity.max);
                constraint = constraint.max(f.max_constraint_error);
                if t == 0.0 {
                    err0 = Some(max_dist(&f.positions, &mesh.positions) / diag);
                }
                if t == 1.0 {
                    err1 = Some(max_dist(&f.positions, &target.positions) / diag);
                }
            }
        }
        let solve_ms = super::median(solve);
        let line = serde_json::json!({
            "bench": "interpolate",
            "mesh": path.display().to_string(),
            "vertices": mesh.num_vertices(),
            "faces": mesh.num_faces(),
            "lambda": args.lambda,
            "deform_iterations": dr.iterations,
            "deform_timings_ms": dr.timings_ms,
            // The interpolator: built once (setup + factorize), then one solve per frame.
            "timings_ms": {
                "setup": interp.setup_ms(),
                "factorize": interp.factorize_ms(),
                "per_iteration": solve_ms,
                "total": new_ms,
            },
            "frame_solve_ms": solve_ms,
            "frame_total_ms": super::median(frame_total),
            "frame_vs_iteration": solve_ms / dr.timings_ms.per_iteration,
            "input_planarity": dr.input_planarity,
            "target_planarity": dr.output_planarity,
            "frames_planarity_max": planarity,
            "frames_max_constraint_error": constraint,
            "t0_error": err0,
            "t1_error": err1,
            "max_rotation_deg": interp.max_rotation_angle(0).unwrap_or(0.0).to_degrees(),
        });
        println!("{line}");
    }
    Ok(())
}
