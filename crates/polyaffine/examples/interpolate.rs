//! Interpolation and extrapolation between two poses of one mesh (paper §4).
//!
//!     cargo run --example interpolate

use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::RevolutionParams;
use polyaffine::interp::{Frame, InterpOptions, Interpolator};
use polyaffine::setup::Setup;
use polyaffine::{PolyMesh, Topology};

/// The vase and a pose of it, and the frames at each `t` (0 = the vase, 1 = the pose,
/// outside [0, 1] extrapolated). The pose (the top ring lifted by 1, an ASAP edit
/// inside the affine space) is itself exactly planar, so the endpoints are exact; a pose
/// that is not (e.g. a twist met in least squares) is met only as closely as a planar mesh
/// can.
fn frames(ts: &[f64]) -> polyaffine::Result<(PolyMesh, PolyMesh, Vec<Frame>)> {
    let vase = RevolutionParams::default().build()?;
    let topo = Topology::new(vase.faces(), vase.num_vertices());
    let setup = Setup::from_json(
        r#"{"handles": [{"boundary_loop": 0},
            {"boundary_loop": 1, "translate": [0, 0, 1]}]}"#,
    )?
    .resolve(&vase, &topo)?;
    let options = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    let mut deformer = Deformer::new(&vase, &setup, &options)?;
    let pose = vase.with_positions(
        deformer
            .solve(&deformer.targets_from_setup(&setup))?
            .positions,
    )?;
    let mut interp = Interpolator::new(
        &vase,
        std::slice::from_ref(&pose),
        &InterpOptions::default(),
    )?;
    let frames = ts
        .iter()
        .map(|&t| interp.frame(t))
        .collect::<polyaffine::Result<_>>()?;
    Ok((vase, pose, frames))
}

fn main() -> polyaffine::Result<()> {
    let ts = [-0.5, 0.0, 0.5, 1.0, 1.5];
    let (_, _, frames) = frames(&ts)?;
    for (t, f) in ts.iter().zip(&frames) {
        println!(
            "t = {t}: planarity max {:.2e} %, constraint error {:.1e}",
            f.output_planarity.max, f.max_constraint_error
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_dist(a: &[polyaffine::Vec3], b: &[polyaffine::Vec3]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max)
    }

    /// t = 0 gives the vase and t = 1 the pose (the endpoints are exact); t = 0.5 lies
    /// strictly between.
    #[test]
    fn endpoints_are_the_two_poses() {
        let (vase, pose, f) = frames(&[0.0, 0.5, 1.0]).unwrap();
        let diag = polyaffine::quality::bounding_box_diagonal(&vase.positions);
        assert!(max_dist(&f[0].positions, &vase.positions) <= 1e-10 * diag);
        assert!(max_dist(&f[2].positions, &pose.positions) <= 1e-8 * diag);
        let (to_vase, to_pose) = (
            max_dist(&f[1].positions, &vase.positions),
            max_dist(&f[1].positions, &pose.positions),
        );
        assert!(to_vase > 1e-3 * diag && to_pose > 1e-3 * diag);
    }
}
