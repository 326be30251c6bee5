//! `polyaffine bench deform`: the README's deformation benchmark. For each mesh: hold the
//! 10 % slab at one end of the longest bbox axis and rotate the opposite 10 % slab by 60°
//! (`Setup::slab_bend`), then report setup/factor time, time per iteration, iterations,
//! rigidity and planarity (input vs output), the largest edge stretch, the per-iteration
//! step medians (local, rhs, solve, refine, anderson), nnz(L) and the fill-reducing
//! ordering, one JSON line per (mesh, λ).

use crate::cmd::deform::{EnergyArg, WeightArg, options};
use polyaffine::deform::{Deformer, StepProfile};
use polyaffine::generate::TranslationalParams;
use polyaffine::io::read_mesh;
use polyaffine::setup::Setup;
use polyaffine::{FillOrderingPolicy, PolyMesh, Result, Topology};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh files (at least one, or --generated-pq)
    #[arg(required_unless_present = "generated_pq")]
    pub meshes: Vec<PathBuf>,
    /// Also benchmark a generated translational planar-quad mesh with about N faces
    #[arg(long, value_name = "N")]
    pub generated_pq: Option<usize>,
    /// Bend angle of the far slab, degrees
    #[arg(long, default_value_t = 60.0)]
    pub degrees: f64,
    /// Fairness energy of the local step (as `deform --energy`)
    #[arg(long, value_enum, default_value = "arap")]
    pub energy: EnergyArg,
    /// Comma-separated λ values (one run each)
    #[arg(long, value_delimiter = ',', default_value = "1")]
    pub lambda: Vec<f64>,
    /// Face weights of the rigidity term (as `deform --weights`)
    #[arg(long, value_enum, default_value = "inverse-area")]
    pub weights: WeightArg,
    /// Stop when the largest vertex move is below TOL × bounding-box diagonal
    #[arg(long, default_value_t = 1e-4)]
    pub tol: f64,
    /// Iteration limit
    #[arg(long, default_value_t = 50)]
    pub max_iters: usize,
    /// Anderson depth (0 = plain local-global)
    #[arg(long, default_value_t = 5)]
    pub anderson: usize,
    /// Solves per configuration (cold start each time); times are medians
    #[arg(long, default_value_t = 3)]
    pub runs: usize,
    /// Regularization δ of the global step's multiplier block (docs/performance.md)
    #[arg(long, default_value_t = Deformer::KKT_DELTA)]
    pub kkt_delta: f64,
    /// Smallest |c_f| / ‖row‖ at which a non-planar quad's normal image and row are
    /// eliminated from the global step ("inf": none, the plain KKT system;
    /// docs/performance.md)
    #[arg(long, default_value_t = Deformer::ELIMINATION_THRESHOLD)]
    pub elimination: f64,
    /// Fill-reducing ordering of the factors: amd, metis (nested dissection), or smaller
    /// (both analysed, the smaller factor kept; docs/performance.md)
    #[arg(long, value_enum, default_value = "amd")]
    pub ordering: OrderingArg,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum OrderingArg {
    Amd,
    Metis,
    Smaller,
}

pub fn run(args: Args) -> Result<()> {
    polyaffine::set_fill_ordering_policy(match args.ordering {
        OrderingArg::Amd => FillOrderingPolicy::Amd,
        OrderingArg::Metis => FillOrderingPolicy::Metis,
        OrderingArg::Smaller => FillOrderingPolicy::Smaller,
    });
    let mut meshes: Vec<(String, PolyMesh)> = Vec::new();
    for p in &args.meshes {
        meshes.push((p.display().to_string(), read_mesh(p)?.mesh));
    }
    if let Some(n) = args.generated_pq {
        let m = TranslationalParams::default()
            .with_target_faces(n)
            .build()?;
        meshes.push((
            format!("generated translational PQ ({} faces)", m.num_faces()),
            m,
        ));
    }
    for (name, mesh) in &meshes {
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        let setup = Setup::slab_bend(mesh, args.degrees).resolve(mesh, &topo)?;
        for &lambda in &args.lambda {
            let opts = options(
                args.energy,
                lambda,
                args.tol,
                args.max_iters,
                args.weights,
                args.anderson,
            );
            let mut d = Deformer::with_global_options(
                mesh,
                &setup,
                &opts,
                args.kkt_delta,
                args.elimination,
            )
            .map_err(crate::cmd::deform::as_option_error)?;
            let targets = d.targets_from_setup(&setup);
            let mut per_iter = Vec::with_capacity(args.runs);
            let mut totals = Vec::with_capacity(args.runs);
            let mut steps: Vec<StepProfile> = Vec::with_capacity(args.runs);
            let mut s = None;
            for _ in 0..args.runs.max(1) {
                d.reset();
                let sol = d.solve(&targets)?;
                per_iter.push(sol.report.timings_ms.per_iteration);
                totals.push(sol.report.timings_ms.total);
                steps.push(sol.report.profile);
                s = Some(sol);
            }
            let s = s.expect("at least one run");
            let r = &s.report;
            let step = |f: fn(&StepProfile) -> f64| super::median(steps.iter().map(f).collect());
            // Largest edge stretch |q_i − q_j| / |p_i − p_j| (how far from rigid the worst
            // edge went).
            let max_edge_stretch = polyaffine::quality::edge_length_ratios(
                topo.edges.iter().map(|e| (e.vertices[0], e.vertices[1])),
                &mesh.positions,
                &s.positions,
            )
            .fold(0.0, f64::max);
            let solve_ms = super::median(totals);
            let line = serde_json::json!({
                "bench": "deform",
                "mesh": name,
                "vertices": mesh.num_vertices(),
                "faces": mesh.num_faces(),
                "lambda": lambda,
                "anderson": args.anderson,
                "kkt_delta": args.kkt_delta,
                "unknowns": r.unknowns,
                "constraints": r.constraints,
                // JSON has no infinity (serde would write null): "inf" keeps every row.
                "elimination": if args.elimination.is_finite() {
                    serde_json::json!(args.elimination)
                } else {
                    serde_json::json!("inf")
                },
                "eliminated_faces": r.eliminated_faces,
                // "spd": every row eliminated (or none to begin with), one Cholesky
                // back-substitution per iteration; "kkt": multipliers and refinement.
                "global_path": if r.constraints == 0 { "spd" } else { "kkt" },
                "timings_ms": {
                    "setup": r.timings_ms.setup,
                    "factorize": r.timings_ms.factorize,
                    "per_iteration": super::median(per_iter),
                    "total": r.timings_ms.setup + r.timings_ms.factorize + solve_ms,
                },
                "iterations": r.iterations,
                "converged": r.converged,
                // The largest rise of the energy history from one iterate to the next,
                // relative to the energy before it (0: non-increasing). Round-off with
                // consistent constraints; with inconsistent ones the iterates are
                // least-squares compromises and the energy may rise (README, "Local step
                // and stopping").
                "largest_energy_rise": largest_rise(&r.energy_history),
                "rigidity_error": r.rigidity_error,
                "input_planarity": r.input_planarity,
                "output_planarity": r.output_planarity,
                "max_constraint_error": r.max_constraint_error,
                "solve_ms": solve_ms,
                "max_edge_stretch": max_edge_stretch,
                "step_ms": {
                    "local": step(|p| p.local_ms),
                    "rhs": step(|p| p.rhs_ms),
                    "solve": step(|p| p.solve_ms),
                    "refine": step(|p| p.refine_ms),
                    "anderson": step(|p| p.anderson_ms),
                },
                "refine_steps_per_iteration": step(|p| p.refine_steps),
                "skipped_refinements_per_iteration": step(|p| p.skipped_refinements),
                "factor_nnz": r.profile.factor_nnz,
                // The fill-reducing ordering kept and each candidate's factor size (0: not
                // analysed, by the --ordering policy or, METIS, below its size threshold).
                "ordering": r.profile.ordering,
                "factor_nnz_amd": r.profile.factor_nnz_amd,
                "factor_nnz_metis": r.profile.factor_nnz_metis,
            });
            println!("{line}");
        }
    }
    Ok(())
}

/// max_k (h[k + 1] − h[k]) / |h[k]|, at least 0.
fn largest_rise(history: &[f64]) -> f64 {
    history
        .windows(2)
        .map(|w| (w[1] - w[0]) / w[0].abs().max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    #[test]
    fn largest_rise_is_relative_to_the_energy_before_and_zero_when_non_increasing() {
        assert_eq!(super::largest_rise(&[3.0, 2.0, 2.0, 1.0]), 0.0);
        assert_eq!(super::largest_rise(&[4.0, 2.0, 2.5, 1.0, 1.1]), 0.25);
        assert_eq!(super::largest_rise(&[1.0]), 0.0);
    }
}
