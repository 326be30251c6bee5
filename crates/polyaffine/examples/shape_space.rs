//! Shape-space navigation (paper §5): the modes of an exactly planar mesh and shapes on the
//! plane of two of them, every one exactly planar.
//!
//!     cargo run --example shape_space

use polyaffine::generate::TranslationalParams;
use polyaffine::quality::PlanaritySummary;
use polyaffine::shape_space::{ShapeSpace, ShapeSpaceOptions};

/// The max planarity (%) of the shapes at (u, v) on the plane of modes 0 and 1, on a
/// 10 × 6 translational net, and how far each moved from the rest mesh (mesh units).
fn walk(points: &[(f64, f64)]) -> polyaffine::Result<Vec<(f64, f64)>> {
    let net = TranslationalParams {
        nx: 10,
        ny: 6,
        ..Default::default()
    }
    .build()?;
    let space = ShapeSpace::new(&net, &ShapeSpaceOptions::default())?;
    println!(
        "shape space: {} dimensions, {} modes",
        space.basis_dim(),
        space.modes().len()
    );
    points
        .iter()
        .map(|&(u, v)| {
            let shape = net.with_positions(space.at((0, 1), u, v)?)?;
            let moved = shape
                .positions
                .iter()
                .zip(&net.positions)
                .map(|(p, q)| (p - q).norm())
                .fold(0.0, f64::max);
            Ok((PlanaritySummary::of_mesh(&shape).max, moved))
        })
        .collect()
}

fn main() -> polyaffine::Result<()> {
    let points = [(0.0, 0.0), (0.1, 0.0), (0.0, 0.1), (0.1, -0.1)];
    for ((u, v), (planarity, moved)) in points.iter().zip(walk(&points)?) {
        println!("({u}, {v}): moved {moved:.3}, planarity max {planarity:.1e} %");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Moving along the modes changes the shape and keeps every face planar.
    #[test]
    fn shapes_on_the_mode_plane_are_planar() {
        let r = walk(&[(0.1, 0.0), (0.0, 0.1), (0.1, -0.1)]).unwrap();
        assert_eq!(r.len(), 3);
        for (planarity, moved) in r {
            assert!(planarity <= 1e-8, "{planarity}");
            assert!(moved > 1e-3, "{moved}");
        }
    }
}
