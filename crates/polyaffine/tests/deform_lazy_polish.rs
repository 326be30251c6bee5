//! `Deformer::set_lazy_polish` (for the editor's budgeted solves): iterates are refined once
//! only and a solve that stops before converging returns such a cheap iterate; a converged
//! one ends with an exact global step, so the end result meets the constraints to round-off,
//! and it is the fixed point a plain solve reaches.

use polyaffine::Topology;
use polyaffine::deform::{DeformOptions, Deformer};
use polyaffine::generate::TranslationalParams;
use polyaffine::quality::bounding_box_diagonal;
use polyaffine::setup::Setup;

#[test]
fn lazy_polish_skips_only_unconverged_polishes_and_ends_exact() {
    let mesh = TranslationalParams {
        nx: 16,
        ny: 10,
        ..Default::default()
    }
    .build()
    .unwrap();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    // A corner held and an interior vertex lifted: inside the affine space of the
    // translational net, so the constraints can be met exactly.
    let json = r#"{"roi": "all", "handles": [{"vertices": [0]},
        {"vertices": [93], "translate": [0.1, 0.0, 0.5]}]}"#;
    let setup = Setup::from_json(json)
        .unwrap()
        .resolve(&mesh, &topo)
        .unwrap();
    let one = DeformOptions {
        max_iters: 1,
        ..Default::default()
    };

    // Eager (default): every iterate is refined to the result's accuracy, no extra step.
    let mut eager = Deformer::new(&mesh, &setup, &one).unwrap();
    let targets = eager.targets_from_setup(&setup);
    let r = eager.solve(&targets).unwrap().report;
    assert!(!r.converged);
    assert_eq!(r.energy_history.len(), r.iterations);
    assert!(r.max_constraint_error < 1e-12, "{}", r.max_constraint_error);

    // Lazy: an unconverged slice returns the iterate (no polish entry), constraints to the
    // iterative accuracy.
    let mut lazy = Deformer::new(&mesh, &setup, &one).unwrap();
    lazy.set_lazy_polish(true);
    let r = lazy.solve(&targets).unwrap().report;
    assert!(!r.converged);
    assert_eq!(r.energy_history.len(), r.iterations);
    assert!(r.max_constraint_error < 1e-8, "{}", r.max_constraint_error);
    let mut slices = 1;
    let last = loop {
        let s = lazy.solve(&targets).unwrap();
        slices += 1;
        assert!(slices < 200, "lazy slices do not converge");
        if s.report.converged {
            break s;
        }
    };
    assert_eq!(last.report.energy_history.len(), last.report.iterations + 1);
    assert!(
        last.report.max_constraint_error < 1e-12,
        "{}",
        last.report.max_constraint_error
    );

    // The same answer as one plain solve, to the stopping tolerance (1e-4 diagonals per
    // iteration) times a small factor.
    let mut plain = Deformer::new(&mesh, &setup, &DeformOptions::default()).unwrap();
    let full = plain.solve(&targets).unwrap();
    assert!(full.report.converged);
    let diag = bounding_box_diagonal(&mesh.positions);
    let dev = full
        .positions
        .iter()
        .zip(&last.positions)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(dev < 2e-3 * diag, "deviation {dev} of diagonal {diag}");
}

/// `Deformer::reset` forgets every warm start (the iterate and the global systems' last
/// solutions), so a used, reset Deformer solves bit for bit as a fresh one.
#[test]
fn reset_deformer_solves_exactly_as_a_fresh_one() {
    let mesh = TranslationalParams {
        nx: 12,
        ny: 8,
        ..Default::default()
    }
    .build()
    .unwrap();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let json = r#"{"roi": "all", "relative": true, "handles": [
        {"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
        {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]}, "rotate": {"axis": [0, 1, 0], "degrees": 40}}]}"#;
    let setup = Setup::from_json(json)
        .unwrap()
        .resolve(&mesh, &topo)
        .unwrap();
    let opts = DeformOptions::default();
    let mut used = Deformer::new(&mesh, &setup, &opts).unwrap();
    let targets = used.targets_from_setup(&setup);
    // A different pose first, so the warm starts hold something else.
    let other: Vec<_> = targets
        .iter()
        .map(|p| p + polyaffine::Vec3::new(0.0, 0.0, 0.3))
        .collect();
    used.solve(&other).unwrap();
    used.reset();
    let again = used.solve(&targets).unwrap().positions;
    let fresh = Deformer::new(&mesh, &setup, &opts)
        .unwrap()
        .solve(&targets)
        .unwrap()
        .positions;
    assert_eq!(again, fresh);
}
