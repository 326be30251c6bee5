//! `polyaffine bench drag MESH`: a scripted drag through the editor's session code (the
//! same `process_batch` the server's worker runs, no browser). Handles: the 10 % slab at
//! the low end of the longest bbox axis (held) and the 10 % slab at the high end, lifted in
//! 60 updates along the shortest axis to 20 % of the diagonal. Prints one JSON line:
//! `median_ms`, `max_ms` (per update: solve within the frame budget plus encoding),
//! `first_update_ms` (includes the one factorization), the refinement to convergence after
//! the hand stops, and the final `planarity {max, mean, p95, over_1_percent}`.

use polyaffine::io::read_mesh;
use polyaffine::quality::bounding_box;
use polyaffine::{Error, Result};
use polyaffine_server::protocol::{ClientMsg, ServerMsg};
use polyaffine_server::{Reply, Session, process_batch};
use std::path::PathBuf;
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    pub mesh: PathBuf,
    /// Drag updates
    #[arg(long, default_value_t = 60)]
    pub updates: usize,
    /// Solve time budget of one update, ms (the server's default)
    #[arg(long, default_value_t = polyaffine_server::session::FRAME_BUDGET_MS)]
    pub frame_budget_ms: f64,
}

fn check_errors(replies: &[Reply]) -> Result<()> {
    for r in replies {
        if let Reply::Json(ServerMsg::Error { message }) = r {
            return Err(Error::invalid_setup(message.clone()));
        }
    }
    Ok(())
}

fn last_stats(replies: &[Reply]) -> Option<polyaffine_server::Stats> {
    replies.iter().rev().find_map(|r| match r {
        Reply::Json(ServerMsg::Stats(s)) => Some(s.clone()),
        _ => None,
    })
}

pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?.mesh;
    let name = args.mesh.display().to_string();
    let (lo, hi) = bounding_box(&mesh.positions);
    let ext = hi - lo;
    let long = ext.imax();
    let short = ext.imin();
    let diag = ext.norm();
    let slab = |low: bool| -> Vec<usize> {
        (0..mesh.num_vertices())
            .filter(|&v| {
                let x = (mesh.positions[v][long] - lo[long]) / ext[long];
                if low { x <= 0.1 } else { x >= 0.9 }
            })
            .collect()
    };
    let (held, moved) = (slab(true), slab(false));
    let mut session = Session::new(&name, mesh)?;
    session.set_budget(Duration::from_secs_f64(args.frame_budget_ms / 1e3));
    let replies = process_batch(
        &mut session,
        vec![ClientMsg::SetHandles {
            groups: vec![held, moved],
        }],
    );
    check_errors(&replies)?;
    let drag = |k: usize| {
        let mut m = [0.0; 16];
        for i in 0..4 {
            m[5 * i] = 1.0;
        }
        m[12 + short] = 0.2 * diag * k as f64 / args.updates.max(1) as f64;
        vec![ClientMsg::Drag {
            handle: 1,
            matrix: m,
        }]
    };
    // First update: builds the deformer (the one factorization), reported on its own.
    let t = Instant::now();
    let r = process_batch(&mut session, drag(0));
    let first_update_ms = t.elapsed().as_secs_f64() * 1e3;
    check_errors(&r)?;
    let mut times = Vec::with_capacity(args.updates);
    let mut iterations = 0;
    let mut stats = last_stats(&r);
    for k in 1..=args.updates {
        let t = Instant::now();
        let r = process_batch(&mut session, drag(k));
        times.push(t.elapsed().as_secs_f64() * 1e3);
        check_errors(&r)?;
        if let Some(s) = last_stats(&r) {
            iterations += s.iterations;
            stats = Some(s);
        }
    }
    // The hand stops: refine to convergence.
    let t = Instant::now();
    check_errors(&process_batch(&mut session, vec![ClientMsg::DragEnd]))?;
    let mut refine_updates = 0;
    while session.needs_refinement() {
        let r = process_batch(&mut session, vec![]);
        check_errors(&r)?;
        stats = last_stats(&r).or(stats);
        refine_updates += 1;
    }
    let refine_ms = t.elapsed().as_secs_f64() * 1e3;
    let stats =
        stats.ok_or_else(|| Error::Numerical("bench drag: no solve produced positions".into()))?;
    let max_ms = times.iter().copied().fold(0.0, f64::max);
    let median_ms = super::median(times.clone());
    let line = serde_json::json!({
        "bench": "drag",
        "mesh": name,
        "vertices": session.rest().num_vertices(),
        "faces": session.rest().num_faces(),
        "updates": args.updates,
        "frame_budget_ms": args.frame_budget_ms,
        "median_ms": median_ms,
        "max_ms": max_ms,
        "first_update_ms": first_update_ms,
        // The session's setup and factorization happen in the first update; a drag update
        // is one step of the loop.
        "timings_ms": {
            "setup": null,
            "factorize": null,
            "per_iteration": median_ms,
            "total": first_update_ms + times.iter().sum::<f64>() + refine_ms,
        },
        "drag_iterations": iterations,
        "refine_ms": refine_ms,
        "refine_updates": refine_updates,
        "converged": stats.converged,
        "planarity": stats.planarity,
        "max_constraint_error": stats.max_constraint_error,
    });
    println!("{line}");
    Ok(())
}
