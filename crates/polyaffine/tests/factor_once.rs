//! "Analysed once, refactored numerically": the README and the rustdoc say the Planarizer
//! does the sparse symbolic analysis once (in `new`) and each `solve` only refactors
//! numerically, and that the Deformer is factored once (in `new`) and its solves and
//! handle moves only back-substitute. Counted by `polyaffine::factorization_counts`, which
//! `SparseLdlt` increments on the calling thread wherever an analysis or factorization
//! happens, so a solver that rebuilt its factor inside `solve` would show here.

use nalgebra::Rotation3;
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::{PlanarHexParams, RevolutionParams};
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::{HandleTransform, ResolvedSetup, Setup};
use polyaffine::{FactorizationCounts, PolyMesh, Topology, Vec3, factorization_counts};

fn since(before: FactorizationCounts) -> FactorizationCounts {
    let now = factorization_counts();
    FactorizationCounts {
        symbolic_analyses: now.symbolic_analyses - before.symbolic_analyses,
        numeric_factorizations: now.numeric_factorizations - before.numeric_factorizations,
    }
}

/// A planar-hexagon mesh with its vertices bent by `amount` (far from planar).
fn bent(mesh: &PolyMesh, amount: f64) -> Vec<Vec3> {
    mesh.positions
        .iter()
        .map(|p| p + Vec3::new(0.0, 0.0, amount * p.x * p.y + 0.5 * amount * p.x * p.x))
        .collect()
}

/// Several solves of one Planarizer, on different inputs and with different fixed-vertex
/// targets, both for the default solver and the least-movement one.
#[test]
fn planarizer_analyses_once_and_each_solve_refactors_numerically() {
    let mesh = PlanarHexParams {
        nx: 6,
        ny: 5,
        ..Default::default()
    }
    .build()
    .unwrap();
    for least_movement in [false, true] {
        let options = PlanarizeOptions {
            fixed: vec![0, 1],
            least_movement,
            ..Default::default()
        };
        let before = factorization_counts();
        let mut p = Planarizer::new(&mesh, &options).unwrap();
        let setup = since(before);
        // The system's pattern and the multiplier fit's (planarize/multipliers.rs).
        assert_eq!(setup.symbolic_analyses, 2, "{setup:?}");
        let mut last = p.numeric_factorizations();
        assert_eq!(setup.numeric_factorizations, last);
        for (k, amount) in [0.2, -0.3, 0.45].into_iter().enumerate() {
            let input = bent(&mesh, amount);
            let targets = [
                input[0] + Vec3::new(0.0, 0.0, 0.01 * k as f64),
                input[1] - Vec3::new(0.0, 0.0, 0.01 * k as f64),
            ];
            let fixed = (k > 0).then_some(&targets[..]);
            let before = factorization_counts();
            let r = p.solve(&input, fixed).unwrap();
            assert!(r.report.converged, "{:?}", r.report);
            let work = since(before);
            assert_eq!(work.symbolic_analyses, 0, "solve {k}: {work:?}");
            assert!(work.numeric_factorizations > 0, "solve {k}: {work:?}");
            // The planarizer's own count agrees with what linalg saw.
            assert_eq!(
                p.numeric_factorizations() - last,
                work.numeric_factorizations,
                "solve {k}"
            );
            last = p.numeric_factorizations();
        }
    }
}

/// The default vase, bottom ring (loop 0) held, top ring (loop 1) a handle; with
/// `plane`, a prescribed plane for the top ring (z is then a second system).
fn vase_setup(mesh: &PolyMesh, plane: bool) -> ResolvedSetup {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let curves = if plane {
        r#", "planar_curves": [{"boundary_loop": 0, "plane": {"normal": [0, 0, 1], "point": [0, 0, 0]}}]"#
    } else {
        ""
    };
    Setup::from_json(&format!(
        r#"{{"handles": [{{"boundary_loop": 1}}]{curves}}}"#
    ))
    .unwrap()
    .resolve(mesh, &topo)
    .unwrap()
}

#[test]
fn deformer_factors_once_and_solves_and_handle_moves_do_not_refactor() {
    let mesh = RevolutionParams::default().build().unwrap();
    for (plane, systems) in [(false, 1), (true, 2)] {
        let setup = vase_setup(&mesh, plane);
        for energy in [Energy::Arap, Energy::Asap] {
            let options = DeformOptions {
                energy,
                ..Default::default()
            };
            let before = factorization_counts();
            let mut d = Deformer::new(&mesh, &setup, &options).unwrap();
            let setup_work = since(before);
            assert_eq!(
                setup_work,
                FactorizationCounts {
                    symbolic_analyses: systems,
                    numeric_factorizations: systems,
                },
                "plane {plane}"
            );
            assert_eq!(d.numeric_factorizations(), systems);

            let before = factorization_counts();
            let rest = d.targets_from_setup(&setup);
            let centre = rest.iter().sum::<Vec3>() / rest.len() as f64;
            for k in 1..=3 {
                // Plain solves with new targets …
                let lifted: Vec<Vec3> = rest
                    .iter()
                    .map(|p| p + Vec3::new(0.05 * k as f64, 0.0, 0.2 * k as f64))
                    .collect();
                d.solve(&lifted).unwrap();
                // … and handle moves, then a solve with them.
                let turn = HandleTransform {
                    center: centre,
                    scale: 1.0 + 0.05 * k as f64,
                    rotation: Rotation3::from_axis_angle(&Vec3::z_axis(), 0.2 * k as f64),
                    translation: Vec3::new(0.0, 0.0, 0.1 * k as f64),
                };
                d.set_handle_transform(0, &turn).unwrap();
                d.solve_current().unwrap();
                d.set_handle_positions(0, &lifted).unwrap();
                d.solve_current().unwrap();
            }
            d.reset();
            d.solve(&rest).unwrap();
            assert_eq!(
                since(before),
                FactorizationCounts::default(),
                "plane {plane}"
            );
            assert_eq!(d.numeric_factorizations(), systems);
        }
    }
}

/// docs/interp.md: the Interpolator "factors once per (source, λ)"; its frames and blends
/// only back-substitute.
#[test]
fn interpolator_factors_in_new_and_frames_do_not_refactor() {
    use polyaffine::interp::{InterpOptions, Interpolator};
    let source = RevolutionParams::default().build().unwrap();
    let twist = |s: f64| {
        let p: Vec<Vec3> = source
            .positions
            .iter()
            .map(|p| Rotation3::from_axis_angle(&Vec3::z_axis(), s * p.z) * p)
            .collect();
        source.with_positions(p).unwrap()
    };
    let targets = [twist(0.3), twist(-0.2)];
    let options = InterpOptions::default();
    // One target (frames at t), then two (blends).
    let before = factorization_counts();
    let mut one = Interpolator::new(&source, &targets[..1], &options).unwrap();
    assert_eq!(since(before).symbolic_analyses, 1);
    let before = factorization_counts();
    for t in [-0.5, 0.0, 0.25, 0.5, 1.0, 1.5] {
        one.frame(t).unwrap();
    }
    assert_eq!(since(before), FactorizationCounts::default());
    let before = factorization_counts();
    let mut two = Interpolator::new(&source, &targets, &options).unwrap();
    assert_eq!(since(before).symbolic_analyses, 1);
    let before = factorization_counts();
    for w in [[0.3, 0.4], [1.0, 0.0], [-0.5, 1.5]] {
        two.blend(&w).unwrap();
    }
    assert_eq!(since(before), FactorizationCounts::default());
}

/// README "Conventions": `ShapeSpace::new` analyses and factors, and navigating the space
/// (`point`, `at`, `along_modes`) reuses what it computed: no factorization at all.
#[test]
fn shape_space_navigation_does_not_factor() {
    use polyaffine::generate::TranslationalParams;
    use polyaffine::shape_space::{ShapeSpace, ShapeSpaceOptions};
    let mesh = TranslationalParams {
        nx: 8,
        ny: 6,
        ..Default::default()
    }
    .build()
    .unwrap();
    let before = factorization_counts();
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    assert!(since(before).symbolic_analyses >= 1);
    assert!(space.modes().len() >= 2);
    let before = factorization_counts();
    for (u, v) in [(0.1, 0.0), (-0.2, 0.3), (0.5, 0.5)] {
        space.at((0, 1), u, v).unwrap();
        space.along_modes(&[(0, u), (1, v)]).unwrap();
    }
    space.point(&vec![0.01; 3 * space.basis_dim()]).unwrap();
    assert_eq!(since(before), FactorizationCounts::default());
}
