//! Load a mesh, deform it with a setup, save the result.
//!
//!     cargo run --example load_deform_save -- [IN.obj SETUP.json OUT.obj]
//!
//! Without arguments it uses a generated, exactly planar quad vase, holds its bottom ring,
//! lifts its top ring by 0.8 and writes `vase-lifted.obj` to the system's temporary
//! directory.

use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::RevolutionParams;
use polyaffine::setup::Setup;
use polyaffine::{PolyMesh, Topology};
use std::path::{Path, PathBuf};

const LIFT: &str = r#"{"roi": "all", "handles": [
    {"boundary_loop": 0}, {"boundary_loop": 1, "translate": [0, 0, 0.8]}]}"#;

/// Deforms `mesh` with `setup` (ASAP) and writes the result to `out`.
fn run(mesh: &PolyMesh, setup: &Setup, out: &Path) -> polyaffine::Result<PolyMesh> {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let resolved = setup.resolve(mesh, &topo)?;
    let options = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    let mut deformer = Deformer::new(mesh, &resolved, &options)?;
    let solution = deformer.solve(&deformer.targets_from_setup(&resolved))?;
    let r = &solution.report;
    println!(
        "{} iterations, planarity max {:.1e} %, constraint error {:.1e}",
        r.iterations, r.output_planarity.max, r.max_constraint_error
    );
    let deformed = mesh.with_positions(solution.positions)?;
    polyaffine::io::write_mesh(out, &deformed)?;
    println!("wrote {}", out.display());
    Ok(deformed)
}

fn main() -> polyaffine::Result<()> {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    match args.as_slice() {
        [input, setup, out] => {
            let mesh = polyaffine::io::read_mesh(input)?.mesh;
            run(&mesh, &Setup::load(setup)?, out)?;
        }
        [] => {
            let vase = RevolutionParams::default().build()?;
            let out = std::env::temp_dir().join("vase-lifted.obj");
            run(&vase, &Setup::from_json(LIFT)?, &out)?;
        }
        _ => {
            eprintln!("usage: load_deform_save [IN SETUP.json OUT]");
            std::process::exit(2);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The saved file holds the lifted vase: the top ring 0.8 higher, every face still
    /// planar (the lift is inside the vase's affine space).
    #[test]
    fn saves_the_lifted_vase() {
        let vase = RevolutionParams::default().build().unwrap();
        let out =
            std::env::temp_dir().join(format!("polyaffine-example-{}.obj", std::process::id()));
        run(&vase, &Setup::from_json(LIFT).unwrap(), &out).unwrap();
        let saved = polyaffine::io::read_mesh(&out).unwrap().mesh;
        std::fs::remove_file(&out).unwrap();
        let top = vase.positions.iter().map(|p| p.z).fold(f64::MIN, f64::max);
        let mut lifted = 0;
        for (p, q) in vase.positions.iter().zip(&saved.positions) {
            if p.z == top {
                assert!((q - p - polyaffine::Vec3::new(0.0, 0.0, 0.8)).norm() < 1e-9);
                lifted += 1;
            }
        }
        // The whole top ring (the default vase has 32 segments).
        assert_eq!(lifted, RevolutionParams::default().segments);
        assert!(polyaffine::quality::PlanaritySummary::of_mesh(&saved).max <= 1e-8);
    }
}
