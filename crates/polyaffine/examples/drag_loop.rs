//! An interactive drag loop: the deformer is factored once, then every "mouse move" sets one
//! handle's transform (`Deformer::set_handle_transform`) and solves (`solve_current`,
//! warm-started from the previous pose, no refactoring).
//!
//!     cargo run --example drag_loop

use polyaffine::Vec3;
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::RevolutionParams;
use polyaffine::setup::{HandleTransform, Setup};
use polyaffine::{PolyMesh, Topology};

/// One move's result: the positions, planarity max (%) and the largest handle error.
type Move = (Vec<Vec3>, f64, f64);

/// Drags the vase's top ring up in `steps` moves of `step` each; returns the rest vase and
/// every move's result.
fn drag(steps: usize, step: f64) -> polyaffine::Result<(PolyMesh, Vec<Move>)> {
    let vase = RevolutionParams::default().build()?;
    let topo = Topology::new(vase.faces(), vase.num_vertices());
    // Bottom ring held, top ring a handle; its transform is replaced on every move.
    let setup = Setup::from_json(r#"{"handles": [{"boundary_loop": 0}, {"boundary_loop": 1}]}"#)?
        .resolve(&vase, &topo)?;
    let options = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    let mut deformer = Deformer::new(&vase, &setup, &options)?;
    let mut frames = Vec::new();
    for k in 1..=steps {
        // Each move sets handle 1's transform (applied to its rest positions); handle 0
        // keeps its target (held at rest). `solve_current` is warm-started from the
        // previous pose and does not refactor.
        let mut lift = HandleTransform::identity(Vec3::zeros());
        lift.translation = Vec3::new(0.0, 0.0, step * k as f64);
        deformer.set_handle_transform(1, &lift)?;
        let s = deformer.solve_current()?;
        println!(
            "move {k}: {} iterations, planarity max {:.1e} %",
            s.report.iterations, s.report.output_planarity.max
        );
        frames.push((
            s.positions,
            s.report.output_planarity.max,
            s.report.max_handle_error,
        ));
    }
    Ok((vase, frames))
}

fn main() -> polyaffine::Result<()> {
    drag(10, 0.1)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every move meets its targets and stays planar; the top ring follows the drag.
    #[test]
    fn every_move_meets_its_targets() {
        let (vase, frames) = drag(5, 0.2).unwrap();
        let top = vase.positions.iter().map(|p| p.z).fold(f64::MIN, f64::max);
        assert_eq!(frames.len(), 5);
        for (k, (positions, planarity, handle_error)) in frames.iter().enumerate() {
            assert!(*planarity <= 1e-8 && *handle_error <= 1e-9, "move {k}");
            let v = vase.positions.iter().position(|p| p.z == top).unwrap();
            let want = top + 0.2 * (k + 1) as f64;
            assert!((positions[v].z - want).abs() <= 1e-9, "move {k}");
        }
    }
}
