//! Handle-driven deformation (issue 3): exact identities the solver must reproduce.

use nalgebra::{Matrix3, Rotation3, Unit};
use polyaffine::deform::{DeformOptions, Deformer, Energy, Solution};
use polyaffine::generate::{MixedParams, PlanarHexParams, TorusParams, TranslationalParams};
use polyaffine::quality::{bounding_box_diagonal, face_planarity};
use polyaffine::setup::{ResolvedSetup, Setup};
use polyaffine::{PolyMesh, Topology, Vec3};

fn resolve(mesh: &PolyMesh, json: &str) -> ResolvedSetup {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    Setup::from_json(json)
        .unwrap()
        .resolve(mesh, &topo)
        .unwrap()
}

/// On an (nx + 1) × (ny + 1) grid of vertices numbered row by row: row 0 held, row ny
/// translated by `t`, ROI all.
fn first_row_held_last_row_moved(mesh: &PolyMesh, nx: usize, ny: usize, t: Vec3) -> ResolvedSetup {
    let json = serde_json::json!({"roi": "all", "handles": [
        {"vertices": (0..=nx).collect::<Vec<_>>()},
        {"vertices": (0..=nx).map(|i| ny * (nx + 1) + i).collect::<Vec<_>>(),
         "translate": [t.x, t.y, t.z]}]});
    resolve(mesh, &json.to_string())
}

fn solve(mesh: &PolyMesh, setup: &ResolvedSetup, opts: &DeformOptions) -> Solution {
    let mut d = Deformer::new(mesh, setup, opts).unwrap();
    let t = d.targets_from_setup(setup);
    d.solve(&t).unwrap()
}

fn pq_grid() -> PolyMesh {
    TranslationalParams {
        nx: 16,
        ny: 10,
        ..Default::default()
    }
    .build()
    .unwrap()
}

/// The PQ grid with every quad split in two: no compatibility rows, every vertex free.
fn triangulated_grid() -> PolyMesh {
    let grid = pq_grid();
    let mut tris = Vec::new();
    for f in grid.faces().iter() {
        tris.push(vec![f[0], f[1], f[2]]);
        tris.push(vec![f[0], f[2], f[3]]);
    }
    PolyMesh::from_faces(grid.positions.clone(), &tris).unwrap()
}

fn max_dist(a: &[Vec3], b: &[Vec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

/// Two slabs, both moved by q = c + s R (p − c) + t, with explicit positions (so both
/// handles get exactly the same similarity).
fn similarity_setup(mesh: &PolyMesh, s: f64) -> (String, Vec<Vec3>) {
    let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vec3::new(1.0, 2.0, 0.5)), 1.1);
    let c = Vec3::new(0.3, -0.2, 0.1);
    let t = Vec3::new(0.5, 1.0, -0.7);
    let f = |p: Vec3| c + r * ((p - c) * s) + t;
    let moved: Vec<Vec3> = mesh.positions.iter().map(|&p| f(p)).collect();
    let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
    let left: Vec<usize> = (0..mesh.num_vertices())
        .filter(|&v| mesh.positions[v].x < lo.x + 0.1 * (hi.x - lo.x))
        .collect();
    let right: Vec<usize> = (0..mesh.num_vertices())
        .filter(|&v| mesh.positions[v].x > hi.x - 0.1 * (hi.x - lo.x))
        .collect();
    let group = |vs: &[usize]| {
        let pos: Vec<[f64; 3]> = vs.iter().map(|&v| moved[v].into()).collect();
        serde_json::json!({"vertices": vs, "positions": pos})
    };
    let json = serde_json::json!({"roi": "all", "handles": [group(&left), group(&right)]});
    (json.to_string(), moved)
}

#[test]
fn handles_started_at_their_common_motion_stay_there() {
    // ARAP with a rigid motion, ASAP with a similarity: one iteration from the answer.
    for (energy, scale) in [(Energy::Arap, 1.0), (Energy::Asap, 1.5)] {
        let mesh = pq_grid();
        let diag = bounding_box_diagonal(&mesh.positions);
        let (json, moved) = similarity_setup(&mesh, scale);
        let setup = resolve(&mesh, &json);
        let opts = DeformOptions {
            energy,
            max_iters: 1,
            ..Default::default()
        };
        let mut d = Deformer::new(&mesh, &setup, &opts).unwrap();
        d.set_initial_positions(&moved).unwrap();
        let s = d.solve(&d.targets_from_setup(&setup)).unwrap();
        assert_eq!(s.report.iterations, 1);
        let err = max_dist(&s.positions, &moved);
        assert!(err <= 1e-12 * diag, "{energy:?}: {err}");
    }
}

fn assert_monotone(history: &[f64]) {
    assert!(history.len() >= 2, "{history:?}");
    for w in history.windows(2) {
        // Round-off only: the energies are sums of O(1) terms in f64.
        assert!(
            w[1] <= w[0] + 1e-14 * history[0].abs().max(1e-300),
            "{history:?}"
        );
    }
}

fn check_reaches_similarity(energy: Energy, scale: f64) {
    let mesh = pq_grid();
    let diag = bounding_box_diagonal(&mesh.positions);
    let (json, moved) = similarity_setup(&mesh, scale);
    let setup = resolve(&mesh, &json);
    let opts = DeformOptions {
        energy,
        tol: 1e-11,
        max_iters: 500,
        ..Default::default()
    };
    let s = solve(&mesh, &setup, &opts);
    assert_monotone(&s.report.energy_history);
    assert!(s.report.converged, "{:?}", s.report.energy_history);
    let err = max_dist(&s.positions, &moved) / diag;
    assert!(
        err <= 1e-6,
        "{energy:?}: distance to the common motion {err}"
    );
}

#[test]
fn arap_reaches_the_common_rigid_motion_with_monotone_energy() {
    check_reaches_similarity(Energy::Arap, 1.0);
}

#[test]
fn asap_reaches_the_common_similarity_with_monotone_energy() {
    check_reaches_similarity(Energy::Asap, 1.5);
}

#[test]
fn plain_local_global_is_also_monotone_and_anderson_needs_fewer_iterations() {
    let mesh = pq_grid();
    let (json, _) = similarity_setup(&mesh, 1.0);
    let setup = resolve(&mesh, &json);
    let base = DeformOptions {
        tol: 1e-8,
        max_iters: 2000,
        ..Default::default()
    };
    let plain = solve(
        &mesh,
        &setup,
        &DeformOptions {
            anderson_depth: 0,
            ..base.clone()
        },
    );
    let fast = solve(&mesh, &setup, &base);
    assert_monotone(&plain.report.energy_history);
    assert!(plain.report.converged && fast.report.converged);
    assert!(
        fast.report.iterations < plain.report.iterations,
        "anderson {} vs plain {}",
        fast.report.iterations,
        plain.report.iterations
    );
}

fn assert_exactly_planar(s: &Solution, mesh: &PolyMesh) {
    let out = mesh.with_positions(s.positions.clone()).unwrap();
    let worst = face_planarity(&out).into_iter().fold(0.0, f64::max);
    assert!(worst <= 1e-8, "planarity {worst} %");
    assert!(s.report.output_planarity.max <= 1e-8);
    assert!(
        s.report.max_constraint_error <= 1e-10,
        "constraint error {}",
        s.report.max_constraint_error
    );
}

#[test]
fn translational_net_under_a_large_deformation_stays_exactly_planar() {
    // Row j = 0 held, column i = 0 rotated by 90° about the x axis through vertex (0, 0):
    // the unique compatible answer is q_ij = p_i0 + R (p_0j − p_00), a new translational
    // net, far from the input.
    let mesh = pq_grid();
    let nx = 16;
    let row: Vec<usize> = (0..=nx).collect();
    let col: Vec<usize> = (1..=10).map(|j| j * (nx + 1)).collect();
    let c: [f64; 3] = mesh.positions[0].into();
    let json = serde_json::json!({"roi": "all", "handles": [
        {"vertices": row},
        {"vertices": col, "rotate": {"axis": [1, 0, 0], "degrees": 90, "center": c}}]});
    let setup = resolve(&mesh, &json.to_string());
    let s = solve(&mesh, &setup, &DeformOptions::default());
    assert_exactly_planar(&s, &mesh);
    let r = Rotation3::from_axis_angle(&Vec3::x_axis(), std::f64::consts::FRAC_PI_2);
    let diag = bounding_box_diagonal(&mesh.positions);
    for j in 0..=10 {
        for i in 0..=nx {
            let v = j * (nx + 1) + i;
            let expect = mesh.positions[i] + r * (mesh.positions[j * (nx + 1)] - mesh.positions[0]);
            assert!((s.positions[v] - expect).norm() <= 1e-9 * diag);
        }
    }
}

#[test]
fn planar_hexagons_and_mixed_meshes_rotated_by_90_degrees_stay_exactly_planar() {
    let hex = PlanarHexParams {
        nx: 8,
        ny: 8,
        ..Default::default()
    }
    .build()
    .unwrap();
    let mixed = MixedParams::default().build().unwrap();
    for mesh in [hex, mixed, pq_grid()] {
        let setup = resolve(
            &mesh,
            r#"{"roi":"all","relative":true,"handles":[
                {"box":{"min":[0,0,0],"max":[0.25,1,1]},"rotate":{"axis":[0,1,1],"degrees":90}}]}"#,
        );
        let s = solve(&mesh, &setup, &DeformOptions::default());
        assert_exactly_planar(&s, &mesh);
        assert!(s.report.converged);
    }
}

#[test]
fn triangle_meshes_work_as_face_based_arap() {
    // Split every quad of the grid: no compatibility rows remain, every vertex is free.
    let mesh = triangulated_grid();
    let setup = resolve(
        &mesh,
        &serde_json::to_string(&Setup::slab_bend(&mesh, 60.0)).unwrap(),
    );
    let mut rigidity = Vec::new();
    for lambda in [0.1, 1.0, 10.0] {
        let opts = DeformOptions {
            lambda,
            ..Default::default()
        };
        let s = solve(&mesh, &setup, &opts);
        assert_eq!(s.report.constraints, 0);
        assert!(s.report.converged, "λ = {lambda}");
        assert_monotone(&s.report.energy_history);
        assert!(s.report.max_constraint_error <= 1e-12);
        assert!(s.report.max_handle_error <= 1e-14);
        rigidity.push(s.report.rigidity_error);
    }
    // Less bending regularization means more rigid faces; at λ = 0.1 a 60° bend of a free
    // plate is close to isometric.
    assert!(
        rigidity[0] < rigidity[1] && rigidity[1] < rigidity[2],
        "{rigidity:?}"
    );
    assert!(rigidity[0] < 0.1, "{rigidity:?}");
    // The README quotes these (0.06 at λ = 0.1, 0.15 at λ = 1).
    eprintln!("free triangle plate, 60° bend: rigidity error at λ = 0.1, 1, 10: {rigidity:?}");
}

#[test]
fn inconsistent_handles_on_a_closed_quad_mesh_give_finite_least_squares() {
    let torus = TorusParams::default().build().unwrap();
    let setup = resolve(
        &torus,
        r#"{"roi":"all","relative":true,"handles":[
            {"box":{"min":[0,0,0],"max":[0.2,1,1]}},
            {"box":{"min":[0.8,0,0],"max":[1,1,1]},"translate":[0.7,0.3,0.5],"scale":1.3}]}"#,
    );
    let s = solve(&torus, &setup, &DeformOptions::default());
    assert!(s.positions.iter().all(|p| p.iter().all(|c| c.is_finite())));
    assert!(s.maps.iter().all(|a| a.iter().all(|c| c.is_finite())));
    assert!(
        s.report.max_constraint_error > 1e-6,
        "{}",
        s.report.max_constraint_error
    );
    assert!(s.report.max_constraint_error.is_finite());
    // The reported violation is the measured one (eq. 2, assembled here).
    let measured = eq2_violation(&torus, &s);
    assert!(
        (measured - s.report.max_constraint_error).abs() <= 1e-9 * measured,
        "measured {measured:e}, reported {:e}",
        s.report.max_constraint_error
    );
}

#[test]
fn handles_that_stay_put_return_the_input() {
    for mesh in [pq_grid(), TorusParams::default().build().unwrap()] {
        let setup = resolve(
            &mesh,
            r#"{"roi":"all","relative":true,"handles":[
                {"box":{"min":[0,0,0],"max":[0.2,1,1]}},
                {"box":{"min":[0.8,0,0],"max":[1,1,1]}}]}"#,
        );
        let s = solve(&mesh, &setup, &DeformOptions::default());
        let diag = bounding_box_diagonal(&mesh.positions);
        assert!(max_dist(&s.positions, &mesh.positions) <= 1e-12 * diag);
        for a in &s.maps {
            assert!((a - Matrix3::identity()).norm() <= 1e-10);
        }
    }
}

/// Largest distance of the points from their best-fit plane, relative to `diag`.
fn off_plane(points: &[Vec3], diag: f64) -> f64 {
    let n = polyaffine::affine::best_fit_normal(points).unwrap();
    let c = points.iter().sum::<Vec3>() / points.len() as f64;
    points
        .iter()
        .map(|p| (p - c).dot(&n).abs())
        .fold(0.0, f64::max)
        / diag
}

#[test]
fn planar_curves_stay_planar_while_a_neighbouring_handle_leaves_their_plane() {
    // A free triangle mesh, so only the curve condition keeps the curve planar.
    let mesh = triangulated_grid();
    let diag = bounding_box_diagonal(&mesh.positions);
    let nx = 16;
    // Row j = 5 lies in the plane y = y5; row j = 7 is pushed out of (and along) it.
    let curve: Vec<usize> = (0..=nx).map(|i| 5 * (nx + 1) + i).collect();
    let pushed: Vec<usize> = (6..=10).map(|i| 7 * (nx + 1) + i).collect();
    let y5 = mesh.positions[curve[0]].y;
    let base = off_plane(
        &curve.iter().map(|&v| mesh.positions[v]).collect::<Vec<_>>(),
        diag,
    );
    assert!(base < 1e-14);
    for plane in [None, Some(y5)] {
        let mut c = serde_json::json!({"vertices": curve});
        if let Some(y) = plane {
            c["plane"] = serde_json::json!({"normal": [0, 1, 0], "point": [0, y, 0]});
        }
        let json = serde_json::json!({"roi": "all", "handles": [
            {"vertices": (0..=nx).collect::<Vec<_>>()},
            {"vertices": pushed, "translate": [0.1, 0.4, 0.3]}],
            "planar_curves": [c]});
        let setup = resolve(&mesh, &json.to_string());
        let s = solve(&mesh, &setup, &DeformOptions::default());
        let pts: Vec<Vec3> = curve.iter().map(|&v| s.positions[v]).collect();
        assert!(
            off_plane(&pts, diag) <= 1e-10,
            "{plane:?}: {}",
            off_plane(&pts, diag)
        );
        if let Some(y) = plane {
            for p in &pts {
                assert!((p.y - y).abs() <= 1e-10 * diag);
            }
        }
        // The curve did move (it is not simply held).
        assert!(
            max_dist(
                &pts,
                &curve.iter().map(|&v| mesh.positions[v]).collect::<Vec<_>>()
            ) > 1e-3 * diag
        );
    }
}

/// The report's `planar_curves` / `planar_curve_residual` (deform --report's keys): each
/// curve's distance from its plane, measured here from the positions, and the count of
/// its held vertices.
#[test]
fn the_report_gives_each_planar_curve_its_distance_from_its_plane() {
    use polyaffine::deform::planar_curve_residuals;
    let mesh = triangulated_grid();
    let diag = bounding_box_diagonal(&mesh.positions);
    let nx = 16;
    let row = |j: usize| (0..=nx).map(|i| j * (nx + 1) + i).collect::<Vec<usize>>();
    let (held_row, free_row, pushed) = (row(0), row(5), row(7));
    let y0 = mesh.positions[held_row[0]].y;
    let json = serde_json::json!({"roi": "all", "handles": [
        {"vertices": held_row},
        {"vertices": pushed[6..=10], "translate": [0.1, 0.4, 0.3]}],
        "planar_curves": [
            // Free, own plane: met.
            {"vertices": free_row},
            // Held, prescribed plane 0.05 beside it: cannot be met.
            {"vertices": held_row, "plane": {"normal": [0, 1, 0], "point": [0, y0 + 0.05, 0]}},
            // Free, a prescribed plane (parallel to the other: the Deformer asks that)
            // 0.02 beside its rest position.
            {"vertices": row(3), "plane": {"normal": [0, 1, 0],
                "point": [0, mesh.positions[row(3)[0]].y + 0.02, 0]}}]});
    let setup = resolve(&mesh, &json.to_string());
    let s = solve(&mesh, &setup, &DeformOptions::default());
    let r = &s.report;
    assert_eq!(r.planar_curves.len(), 3);
    let pts = |c: &[usize]| c.iter().map(|&v| s.positions[v]).collect::<Vec<Vec3>>();
    // Curve 0: its best-fit plane (independently: affine::best_fit_normal).
    let c0 = &r.planar_curves[0];
    assert_eq!((c0.index, c0.vertices, c0.held_vertices), (0, nx + 1, 0));
    let want0 = off_plane(&pts(&free_row), diag);
    assert!((c0.residual - want0).abs() <= 1e-12, "{c0:?} vs {want0}");
    assert!(c0.residual <= 1e-10, "{c0:?}");
    // Curve 1: all held, so 0.05 off its plane.
    let c1 = &r.planar_curves[1];
    assert_eq!(
        (c1.index, c1.vertices, c1.held_vertices),
        (1, nx + 1, nx + 1)
    );
    let want1 = pts(&held_row)
        .iter()
        .map(|p| (p.y - (y0 + 0.05)).abs())
        .fold(0.0, f64::max)
        / diag;
    assert!((want1 - 0.05 / diag).abs() <= 1e-12);
    assert!((c1.residual - want1).abs() <= 1e-12, "{c1:?} vs {want1}");
    // Curve 2: free, in its prescribed plane.
    let c2 = &r.planar_curves[2];
    let y3 = mesh.positions[row(3)[0]].y + 0.02;
    let want2 = pts(&row(3))
        .iter()
        .map(|p| (p.y - y3).abs())
        .fold(0.0, f64::max)
        / diag;
    assert_eq!(c2.held_vertices, 0);
    assert!((c2.residual - want2).abs() <= 1e-12, "{c2:?} vs {want2}");
    assert!(c2.residual <= 1e-10, "{c2:?}");
    // The largest of the three, and the same residuals from the public function.
    assert_eq!(r.planar_curve_residual, c1.residual);
    assert_eq!(
        planar_curve_residuals(&setup, &mesh, &s.positions),
        r.planar_curves
    );
    // At the rest positions curve 2 is 0.02 from its plane.
    let rest = planar_curve_residuals(&setup, &mesh, &mesh.positions);
    assert!(rest[0].residual <= 1e-14);
    assert!((rest[1].residual - 0.05 / diag).abs() <= 1e-12);
    assert!((rest[2].residual - 0.02 / diag).abs() <= 1e-12);
    // No curves: 0 and an empty list.
    let plain = resolve(&mesh, r#"{"handles": [{"vertices": [0, 1, 2]}]}"#);
    let s = solve(&mesh, &plain, &DeformOptions::default());
    assert!(s.report.planar_curves.is_empty());
    assert_eq!(s.report.planar_curve_residual, 0.0);
}

#[test]
fn bad_setups_are_rejected_with_clear_messages() {
    let mesh = pq_grid();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let err = |json: &str| {
        Setup::from_json(json)
            .and_then(|s| s.resolve(&mesh, &topo))
            .and_then(|s| Deformer::new(&mesh, &s, &DeformOptions::default()).map(|_| ()))
            .unwrap_err()
            .to_string()
    };
    assert!(err(r#"{"handles":[{"vertices":[100000]}]}"#).contains("vertex 100000 does not exist"));
    assert!(err(r#"{"roi":{"vertices":[]}}"#).contains("region of interest is empty"));
    assert!(
        err(r#"{"roi":{"vertices":[1,2,3]},"handles":[{"vertices":[50]}]}"#)
            .contains("outside the region of interest")
    );
    assert!(err(r#"{"roi":"all"}"#).contains("no handle"));
    // A degenerate face inside the ROI.
    let mut bad = mesh.positions.clone();
    bad[1] = bad[0];
    let degenerate = mesh.with_positions(bad).unwrap();
    let s = Setup::from_json(r#"{"handles":[{"vertices":[100]}]}"#)
        .unwrap()
        .resolve(&degenerate, &topo)
        .unwrap();
    let e = Deformer::new(&degenerate, &s, &DeformOptions::default())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("face 0") && e.contains("degenerate"), "{e}");
    // ... but outside the ROI it is harmless: it keeps the identity map.
    let far = Setup::from_json(r#"{"roi":{"box":{"min":[0.5,0,0],"max":[1,1,1]}},"relative":true,"handles":[{"box":{"min":[0.9,0,0],"max":[1,1,1]},"translate":[0,0,0.1]}]}"#)
        .unwrap()
        .resolve(&degenerate, &topo)
        .unwrap();
    let mut d = Deformer::new(&degenerate, &far, &DeformOptions::default()).unwrap();
    let s = d.solve(&d.targets_from_setup(&far)).unwrap();
    assert!(s.positions.iter().all(|p| p.iter().all(|c| c.is_finite())));
    // NaN-free options.
    let s = Setup::from_json(r#"{"handles":[{"vertices":[0]}]}"#)
        .unwrap()
        .resolve(&mesh, &topo)
        .unwrap();
    let opts = DeformOptions {
        lambda: f64::NAN,
        ..Default::default()
    };
    assert!(Deformer::new(&mesh, &s, &opts).is_err());
}

/// A flat grid of nx × ny quads, each split into two triangles, over [0, 2] × [0, 1] × s.
fn plate(nx: usize, ny: usize, s: f64) -> PolyMesh {
    let grid = TranslationalParams {
        nx,
        ny,
        size_x: 2.0 * s,
        size_y: 1.0 * s,
        a: 0.0,
        b: 0.0,
        ..Default::default()
    }
    .build()
    .unwrap();
    let mut tris = Vec::new();
    for f in grid.faces().iter() {
        tris.push(vec![f[0], f[1], f[2]]);
        tris.push(vec![f[0], f[2], f[3]]);
    }
    PolyMesh::from_faces(grid.positions.clone(), &tris).unwrap()
}

#[test]
fn lambda_means_the_same_in_any_units_and_at_any_resolution() {
    let bend = |mesh: &PolyMesh| {
        let setup = resolve(
            mesh,
            &serde_json::to_string(&Setup::slab_bend(mesh, 60.0)).unwrap(),
        );
        let opts = DeformOptions {
            tol: 1e-8,
            max_iters: 500,
            ..Default::default()
        };
        solve(mesh, &setup, &opts).report
    };
    // Units: millimetres instead of metres give the same energy and shape (to round-off).
    let m = bend(&plate(12, 6, 1.0));
    let mm = bend(&plate(12, 6, 1000.0));
    assert!(
        (m.energy - mm.energy).abs() <= 1e-8 * m.energy,
        "{} vs {}",
        m.energy,
        mm.energy
    );
    assert!((m.rigidity_error - mm.rigidity_error).abs() <= 1e-8);
    // Resolution: doubling it changes the normalized energy only by discretization error,
    // not by the factor 2–4 a raw sum would give.
    let fine = bend(&plate(24, 12, 1.0));
    let ratio = fine.energy / m.energy;
    assert!(
        (0.8..1.25).contains(&ratio),
        "energy ratio fine/coarse {ratio}"
    );
    let r = fine.rigidity_error / m.rigidity_error;
    assert!((0.8..1.25).contains(&r), "rigidity ratio fine/coarse {r}");
}

/// Closest similarity s R (ASAP) or rotation R (ARAP) to `a`, computed here from an SVD
/// (independently of the solver's local step).
fn fit(energy: Energy, a: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = a.svd(true, true);
    let (mut u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    if (u * v_t).determinant() < 0.0 {
        let k = svd.singular_values.imin();
        u.column_mut(k).neg_mut();
    }
    let r = u * v_t;
    match energy {
        Energy::Arap => r,
        Energy::Asap => r * ((r.transpose() * a).trace() / 3.0),
    }
}

/// The stated energy (eq. 6 with the README's normalization) of the solution's maps and its
/// gradient with respect to the maps (nine entries per face), assembled here from the rest
/// mesh: inverse-area face weights divided by their sum, Dirichlet weights
/// λ · 0.01 · |e| / |e*| / total area, all on the unit-diagonal mesh.
fn stated_energy(
    mesh: &PolyMesh,
    maps: &[Matrix3<f64>],
    energy: Energy,
    lambda: f64,
) -> (f64, Vec<Matrix3<f64>>) {
    use polyaffine::quality::{face_centroid, face_vector_area};
    use std::collections::HashMap;
    let diag = bounding_box_diagonal(&mesh.positions);
    let nf = mesh.num_faces();
    // Unit-diagonal units: maps are unchanged, areas scale by 1/diag².
    let area: Vec<f64> = (0..nf)
        .map(|f| face_vector_area(mesh, f).norm() / (diag * diag))
        .collect();
    let inv_sum: f64 = area.iter().map(|a| 1.0 / a).sum();
    let total_area: f64 = area.iter().sum();
    let w: Vec<f64> = area.iter().map(|a| 1.0 / a / inv_sum).collect();
    let mut edge_faces: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for f in 0..nf {
        let fv = mesh.face(f);
        for k in 0..fv.len() {
            let (a, b) = (fv[k], fv[(k + 1) % fv.len()]);
            edge_faces.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    let a = maps;
    let t: Vec<Matrix3<f64>> = a.iter().map(|m| fit(energy, m)).collect();
    // Gradient with respect to A_f (by the envelope theorem, T fixed at its minimizer).
    let mut grad: Vec<Matrix3<f64>> = (0..nf).map(|f| (a[f] - t[f]) * (2.0 * w[f])).collect();
    let mut e: f64 = (0..nf).map(|f| w[f] * (a[f] - t[f]).norm_squared()).sum();
    for (&(u, v), fs) in &edge_faces {
        if let [f, g] = fs[..] {
            let len = (mesh.positions[u] - mesh.positions[v]).norm();
            let dual = (face_centroid(mesh, f) - face_centroid(mesh, g)).norm();
            let wfg = lambda * 0.01 * len / dual / total_area;
            let d = a[f] - a[g];
            e += wfg * d.norm_squared();
            grad[f] += d * (2.0 * wfg);
            grad[g] -= d * (2.0 * wfg);
        }
    }
    (e, grad)
}

/// Every halfedge (f, i → j) of the mesh.
fn halfedges(mesh: &PolyMesh) -> Vec<(usize, usize, usize)> {
    (0..mesh.num_faces())
        .flat_map(|f| {
            let fv = mesh.face(f).to_vec();
            (0..fv.len()).map(move |k| (f, fv[k], fv[(k + 1) % fv.len()]))
        })
        .collect()
}

/// Largest violation of eq. 2, the length |(p_j − p_i) A_f − (q_j − q_i)| over every
/// halfedge, divided by the diagonal.
fn eq2_violation(mesh: &PolyMesh, s: &Solution) -> f64 {
    let diag = bounding_box_diagonal(&mesh.positions);
    let mut viol = 0.0f64;
    for (f, i, j) in halfedges(mesh) {
        let mapped = Vec3::from_fn(|c, _| {
            (mesh.positions[j] - mesh.positions[i]).dot(&s.maps[f].column(c).into_owned())
        });
        viol = viol.max((mapped - (s.positions[j] - s.positions[i])).norm() / diag);
    }
    viol
}

/// The stated energy, its first-order conditions and eq. 2, all assembled here in the
/// paper's own (q, A) parametrization (nine map entries per face) from the solution's maps
/// and positions. Returns (energy, relative norm of the stationarity residual
/// min_μ ‖∇E − Jᵀμ‖ / ‖∇E‖ over the free unknowns, max violation of eq. 2 / diagonal).
fn first_order_check(
    mesh: &PolyMesh,
    s: &Solution,
    energy: Energy,
    lambda: f64,
    held: &[usize],
) -> (f64, f64, f64) {
    use nalgebra::{DMatrix, DVector};
    let diag = bounding_box_diagonal(&mesh.positions);
    let nf = mesh.num_faces();
    let (e, grad) = stated_energy(mesh, &s.maps, energy, lambda);
    // Unknowns per coordinate c: column c of every A_f (3 nf), then free q_v[c].
    let nv = mesh.num_vertices();
    let mut qi = vec![usize::MAX; nv];
    let mut n = 3 * nf;
    for (v, slot) in qi.iter_mut().enumerate() {
        if !held.contains(&v) {
            *slot = n;
            n += 1;
        }
    }
    let halfedges = halfedges(mesh);
    let (mut num, mut den) = (0.0, 0.0);
    for c in 0..3 {
        // Row (f, i → j): (p_j − p_i) · A_f[:, c] − (q_j[c] − q_i[c]) = 0.
        let mut jt = DMatrix::<f64>::zeros(n, halfedges.len());
        for (r, &(f, i, j)) in halfedges.iter().enumerate() {
            let dp = (mesh.positions[j] - mesh.positions[i]) / diag;
            for k in 0..3 {
                jt[(3 * f + k, r)] = dp[k];
            }
            if qi[j] != usize::MAX {
                jt[(qi[j], r)] -= 1.0;
            }
            if qi[i] != usize::MAX {
                jt[(qi[i], r)] += 1.0;
            }
        }
        let mut g = DVector::<f64>::zeros(n);
        for f in 0..nf {
            for k in 0..3 {
                g[3 * f + k] = grad[f][(k, c)];
            }
        }
        let mu = jt.clone().svd(true, true).solve(&g, 1e-12).unwrap();
        num += (&jt * mu - &g).norm_squared();
        den += g.norm_squared();
    }
    (e, (num / den).sqrt(), eq2_violation(mesh, s))
}

#[test]
fn asap_and_arap_descend_monotonically_to_a_local_minimum_of_the_stated_energy() {
    // Issue 12 §2: a problem whose optimum has non-zero energy, inside the affine space (so
    // the constraints are consistent and the stated problem is the constrained one): a
    // translational net q_ij = a_i + b_j with row j = 0 held and row j = ny translated
    // sideways and up; the cross curve b_j must stretch and bend to follow. Solved to
    // tol 1e-10, the energy history must be monotone to round-off and the result must meet
    // the first-order conditions of the stated energy, checked in the paper's (q, A)
    // parametrization.
    let (nx, ny) = (8, 6);
    let mesh = TranslationalParams {
        nx,
        ny,
        ..Default::default()
    }
    .build()
    .unwrap();
    let diag = bounding_box_diagonal(&mesh.positions);
    let t = Vec3::new(0.25, 0.1, 0.2) * diag;
    let setup = first_row_held_last_row_moved(&mesh, nx, ny, t);
    for energy in [Energy::Asap, Energy::Arap] {
        let opts = DeformOptions {
            energy,
            tol: 1e-10,
            max_iters: 2000,
            ..Default::default()
        };
        let mut d = Deformer::new(&mesh, &setup, &opts).unwrap();
        let held = d.handle_vertices().to_vec();
        let s = d.solve(&d.targets_from_setup(&setup)).unwrap();
        let h = &s.report.energy_history;
        assert!(s.report.converged, "{energy:?}: {h:?}");
        // Enough iterations for the monotonicity check below to mean something.
        assert!(h.len() >= 5, "{energy:?}: {h:?}");
        assert!(
            s.report.energy > 1e-3,
            "{energy:?}: optimum {}",
            s.report.energy
        );
        for w in h.windows(2) {
            assert!(w[1] <= w[0] + 1e-13 * w[0], "{energy:?}: {h:?}");
        }
        let (e, stationarity, viol) = first_order_check(&mesh, &s, energy, opts.lambda, &held);
        eprintln!(
            "{energy:?}: {} iterations, E {e:.6e}, stationarity {stationarity:.1e}, eq. 2 {viol:.1e}",
            s.report.iterations
        );
        assert!(
            (e - s.report.energy).abs() <= 1e-10 * e,
            "{energy:?}: energy {e} here, {} reported",
            s.report.energy
        );
        assert!(
            viol <= 1e-12,
            "{energy:?}: eq. 2 violated by {viol}, reported {}",
            s.report.max_constraint_error
        );
        assert!(
            stationarity <= 1e-8,
            "{energy:?}: stationarity residual {stationarity:e} after {} iterations",
            s.report.iterations
        );
        // The check can fail: two iterations from the rest pose are far from stationary.
        let mut early = Deformer::new(
            &mesh,
            &setup,
            &DeformOptions {
                max_iters: 2,
                ..opts.clone()
            },
        )
        .unwrap();
        let s2 = early.solve(&early.targets_from_setup(&setup)).unwrap();
        let (_, early_stationarity, _) = first_order_check(&mesh, &s2, energy, opts.lambda, &held);
        assert!(
            early_stationarity > 1e-4,
            "{energy:?}: {early_stationarity:e}"
        );
    }
}

fn shipped(name: &str) -> PolyMesh {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    polyaffine::io::read_mesh(&dir.join(name)).unwrap().mesh
}

#[test]
fn near_planar_meshes_have_feasible_iterates_and_a_monotone_history() {
    // Issue 12 §3: the reported energies are those of iterates as feasible as the result,
    // so no final step raises the energy (it rose by 1.3 % on six_planarized before).
    for name in ["six_planarized.obj", "quadmesh_planar.obj"] {
        let mesh = shipped(name);
        let setup = resolve(
            &mesh,
            &serde_json::to_string(&Setup::slab_bend(&mesh, 60.0)).unwrap(),
        );
        for energy in [Energy::Arap, Energy::Asap] {
            let opts = DeformOptions {
                energy,
                ..Default::default()
            };
            let s = solve(&mesh, &setup, &opts);
            let h = &s.report.energy_history;
            assert_eq!(h.len(), s.report.iterations, "{name} {energy:?}");
            assert!(h.len() >= 3, "{name} {energy:?}: {h:?}");
            assert_eq!(*h.last().unwrap(), s.report.energy);
            for w in h.windows(2) {
                assert!(
                    w[1] <= w[0] + 1e-12 * w[0].abs(),
                    "{name} {energy:?}: {h:?}"
                );
            }
            // Each entry is the stated energy of a feasible point: the solve stopped after k
            // iterations returns iterate k, whose energy (assembled here from its maps) is
            // history[k − 1] and which meets eq. 2 to round-off (measured here too).
            for k in 1..h.len() {
                let mut d = Deformer::new(
                    &mesh,
                    &setup,
                    &DeformOptions {
                        max_iters: k,
                        ..opts.clone()
                    },
                )
                .unwrap();
                let sk = d.solve(&d.targets_from_setup(&setup)).unwrap();
                assert_eq!(
                    sk.report.energy_history[..],
                    h[..k],
                    "{name} {energy:?} {k}"
                );
                let (e, _) = stated_energy(&mesh, &sk.maps, energy, opts.lambda);
                assert!(
                    (e - h[k - 1]).abs() <= 1e-10 * e,
                    "{name} {energy:?} iterate {k}: energy {e} here, {} reported",
                    h[k - 1]
                );
                let viol = eq2_violation(&mesh, &sk);
                assert!(
                    viol <= 1e-12,
                    "{name} {energy:?} iterate {k}: eq. 2 off by {viol:e}"
                );
            }
            eprintln!(
                "{name} {energy:?}: {} its, E {:.6e}, constraint error {:.2e}, refine {:.1}/it, {h:?}",
                s.report.iterations,
                s.report.energy,
                s.report.max_constraint_error,
                s.report.profile.refine_steps
            );
        }
    }
}

#[test]
fn near_planar_quad_mesh_bend_is_a_minimum_that_amplifies_non_planarity() {
    // Issue 12 §5, the README's measured case: the slab bend of quadmesh_planar.obj
    // (0.150 % planar) ends at 6.08 % planarity, rigidity error 21.9 and one edge stretched
    // 18.2×, and this is a stationary point of the stated problem, not a solver failure.
    let mesh = shipped("quadmesh_planar.obj");
    let setup = resolve(
        &mesh,
        &serde_json::to_string(&Setup::slab_bend(&mesh, 60.0)).unwrap(),
    );
    let opts = DeformOptions {
        tol: 1e-10,
        max_iters: 2000,
        ..Default::default()
    };
    let mut d = Deformer::new(&mesh, &setup, &opts).unwrap();
    let held = d.handle_vertices().to_vec();
    let s = d.solve(&d.targets_from_setup(&setup)).unwrap();
    assert!(s.report.converged);
    let (_, stationarity, viol) = first_order_check(&mesh, &s, Energy::Arap, 1.0, &held);
    assert!(viol <= 1e-12, "eq. 2 violated by {viol}");
    assert!(stationarity <= 1e-8, "stationarity {stationarity:e}");
    let r = &s.report;
    assert!((r.input_planarity.max - 0.150).abs() < 0.001);
    assert!(
        (6.0..6.2).contains(&r.output_planarity.max),
        "{}",
        r.output_planarity.max
    );
    assert!(
        (21.5..22.3).contains(&r.rigidity_error),
        "{}",
        r.rigidity_error
    );
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let stretch = topo
        .edges
        .iter()
        .map(|e| {
            let [a, b] = e.vertices;
            (s.positions[a] - s.positions[b]).norm()
                / (mesh.positions[a] - mesh.positions[b]).norm()
        })
        .fold(0.0, f64::max);
    assert!((18.0..18.4).contains(&stretch), "{stretch}");
    eprintln!(
        "quadmesh_planar bend: planarity {:.3} %, rigidity {:.2}, stretch {stretch:.2}, stationarity {stationarity:.1e}",
        r.output_planarity.max, r.rigidity_error
    );
}

/// README ("Local step and stopping"): iterations stop at the first iterate whose largest
/// vertex move is below `tol` × the diagonal. The iterates are reproduced by stopping the
/// solve after k iterations; their moves are measured here.
#[test]
fn stops_at_the_first_iterate_that_moves_less_than_tol() {
    for name in ["six_planarized.obj", "quadmesh_planar.obj"] {
        let mesh = shipped(name);
        let diag = bounding_box_diagonal(&mesh.positions);
        let setup = resolve(
            &mesh,
            &serde_json::to_string(&Setup::slab_bend(&mesh, 60.0)).unwrap(),
        );
        let opts = DeformOptions::default();
        let full = solve(&mesh, &setup, &opts);
        assert!(full.report.converged, "{name}");
        let n = full.report.iterations;
        assert!(n >= 3, "{name}: {n}");
        let iterate = |k: usize| {
            solve(
                &mesh,
                &setup,
                &DeformOptions {
                    max_iters: k,
                    ..opts.clone()
                },
            )
        };
        let (a, b) = (iterate(n - 2), iterate(n - 1));
        assert!(
            !b.report.converged,
            "{name}: converged before iteration {n}"
        );
        assert_eq!(b.report.iterations, n - 1);
        let last_move = max_dist(&full.positions, &b.positions) / diag;
        let previous_move = max_dist(&b.positions, &a.positions) / diag;
        assert!(last_move < opts.tol, "{name}: {last_move:e}");
        assert!(previous_move >= opts.tol, "{name}: {previous_move:e}");
    }
}

/// `Deformer::with_kkt_delta` (for `bench deform --kkt-delta`): `new` is it at
/// `Deformer::KKT_DELTA`, bit for bit, and δ must be a positive number.
#[test]
fn kkt_delta_is_checked_and_new_uses_the_documented_one() {
    let mesh = pq_grid();
    let setup = resolve(
        &mesh,
        r#"{"relative": true, "handles": [{"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
            {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]}, "translate": [0, 0, 0.3]}]}"#,
    );
    let opts = DeformOptions::default();
    let a = solve(&mesh, &setup, &opts);
    let mut d = Deformer::with_kkt_delta(&mesh, &setup, &opts, Deformer::KKT_DELTA).unwrap();
    let t = d.targets_from_setup(&setup);
    let b = d.solve(&t).unwrap();
    assert_eq!(a.positions, b.positions);
    for bad in [0.0, -1e-9, f64::NAN, f64::INFINITY] {
        let e = Deformer::with_kkt_delta(&mesh, &setup, &opts, bad)
            .err()
            .unwrap();
        assert!(
            e.to_string()
                .contains("kkt-delta must be a positive number"),
            "{e}"
        );
    }
}

/// README "Parametrization": per coordinate the global step has one unknown per free vertex
/// and one normal image m_f per face, and n_f − 3 rows per face (the paper's eq. 2 has
/// 3 map entries per face and coordinate, and one row per halfedge plus the phantom one).
/// Faces with no free vertex keep their m_f unknown but lose their rows.
#[test]
fn the_global_step_has_one_m_per_face_and_n_minus_3_rows_per_face() {
    let hex = PlanarHexParams {
        nx: 6,
        ny: 5,
        ..Default::default()
    }
    .build()
    .unwrap();
    for mesh in [pq_grid(), hex] {
        let setup = resolve(
            &mesh,
            r#"{"relative": true, "handles": [{"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
                {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]}, "translate": [0, 0, 0.1]}]}"#,
        );
        let mut is_held = vec![false; mesh.num_vertices()];
        for h in &setup.handles {
            for &v in &h.vertices {
                is_held[v] = true;
            }
        }
        let held = is_held.iter().filter(|&&h| h).count();
        assert!(held > 0);
        let s = solve(&mesh, &setup, &DeformOptions::default());
        let (v, f) = (mesh.num_vertices(), mesh.num_faces());
        // A face whose vertices are all held has nothing to solve for: no rows.
        let rows: usize = mesh
            .faces()
            .iter()
            .filter(|face| face.iter().any(|&v| !is_held[v]))
            .map(|face| face.len() - 3)
            .sum();
        // One system for x, y and z together.
        assert_eq!(s.report.unknowns, v - held + f);
        assert_eq!(s.report.constraints, rows);
    }
}

/// A (nx × ny)-quad grid on the saddle z = bend · x · y: every quad is non-planar (its
/// twist is bend · hx · hy), so the global step eliminates every normal image.
fn saddle(nx: usize, ny: usize, bend: f64) -> PolyMesh {
    let mut pts = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let (x, y) = (i as f64 / nx as f64, j as f64 / ny as f64 * 0.8);
            pts.push(Vec3::new(x, y, bend * x * y));
        }
    }
    let id = |i: usize, j: usize| j * (nx + 1) + i;
    let faces: Vec<Vec<usize>> = (0..ny)
        .flat_map(|j| {
            (0..nx).map(move |i| vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)])
        })
        .collect();
    PolyMesh::from_faces(pts, &faces).unwrap()
}

#[test]
fn eliminated_normal_images_give_the_kkt_result_and_a_stationary_point() {
    // deform/global.rs, "Eliminating m_f of non-planar quads": the SPD system over the
    // vertices is an exact reformulation. Checked against the KKT form of the same
    // deformer (elimination off) and, independently, by the first-order conditions of the
    // stated energy in the paper's (q, A) parametrization.
    let (nx, ny) = (8, 6);
    let mesh = saddle(nx, ny, 1.5);
    let nf = mesh.num_faces();
    let setup = first_row_held_last_row_moved(&mesh, nx, ny, Vec3::new(0.2, 0.1, 0.3));
    let opts = DeformOptions {
        tol: 1e-10,
        max_iters: 2000,
        ..Default::default()
    };
    let mut d = Deformer::new(&mesh, &setup, &opts).unwrap();
    let held = d.handle_vertices().to_vec();
    let s = d.solve(&d.targets_from_setup(&setup)).unwrap();
    assert_eq!(s.report.eliminated_faces, nf);
    assert_eq!(s.report.constraints, 0);
    assert_eq!(s.report.unknowns, mesh.num_vertices() - held.len());
    assert!(s.report.converged);
    assert_monotone(&s.report.energy_history);

    // The same iterates as the KKT form, compared after a fixed number of iterations. (Not
    // at `tol`: by the tenth iterate the energy is converged to 1e-16, so the Anderson
    // test E(candidate) ≤ E compares equal energies and its outcome, and with it the
    // iterate, which moves the vertices by about 1e-10, is set by rounding. The two forms
    // took 14 and 14 iterations at effa30b, 15 and 13 once the warm start took its
    // residual from the previous solve; after 12 iterations they then differed by 2.2e-10
    // of the diagonal (one acceptance more), after 4 to 11 by 3.7e-13 to 8.2e-13.)
    let fixed = DeformOptions {
        tol: 1e-300,
        max_iters: 10,
        ..opts.clone()
    };
    let mut elim = Deformer::new(&mesh, &setup, &fixed).unwrap();
    let s1 = elim.solve(&elim.targets_from_setup(&setup)).unwrap();
    let mut kkt =
        Deformer::with_global_options(&mesh, &setup, &fixed, Deformer::KKT_DELTA, f64::INFINITY)
            .unwrap();
    let s0 = kkt.solve(&kkt.targets_from_setup(&setup)).unwrap();
    assert_eq!((s0.report.eliminated_faces, s0.report.constraints), (0, nf));
    assert_eq!((s1.report.iterations, s0.report.iterations), (10, 10));
    assert!(s.report.iterations > 10, "{}", s.report.iterations);
    let (h, h0) = (&s1.report.energy_history, &s0.report.energy_history);
    for k in 0..10 {
        assert!(
            (h[k] - h0[k]).abs() <= 1e-12 * h0[k],
            "iterate {}: {} against {}",
            k + 1,
            h[k],
            h0[k]
        );
    }
    let diag = bounding_box_diagonal(&mesh.positions);
    let dq = max_dist(&s1.positions, &s0.positions) / diag;
    let de = (s1.report.energy - s0.report.energy).abs() / s0.report.energy;
    eprintln!(
        "{} iterations to tol; after 10, positions differ by {dq:.1e} of the diagonal, energies \
         by {de:.1e}",
        s.report.iterations
    );
    assert!(dq <= 1e-10 && de <= 1e-12, "{dq:e} {de:e}");

    let (e, stationarity, viol) = first_order_check(&mesh, &s, Energy::Arap, opts.lambda, &held);
    assert!(
        (e - s.report.energy).abs() <= 1e-10 * e,
        "{e} {}",
        s.report.energy
    );
    assert!(viol <= 1e-12, "eq. 2 violated by {viol:e}");
    assert!(
        stationarity <= 1e-8,
        "stationarity residual {stationarity:e}"
    );
}

/// Faces outside the ROI and the vertices it holds cost nothing (issue 11, "Triangles and
/// the ROI"): the same 5 × 5-vertex ROI with one lifted handle on a 9 × 9 and on a 31 × 31
/// vertex grid gives a global step of the same size (unknowns, rows, stored entries of the
/// factor) and the same iteration count, however much mesh lies around it.
#[test]
fn faces_and_vertices_outside_the_roi_cost_nothing() {
    let run = |n: usize| {
        let mesh = TranslationalParams {
            nx: n,
            ny: n,
            ..Default::default()
        }
        .build()
        .unwrap();
        let id = |i: usize, j: usize| j * (n + 1) + i;
        let roi: Vec<usize> = (2..7).flat_map(|j| (2..7).map(move |i| id(i, j))).collect();
        let json = serde_json::json!({"roi": {"vertices": roi},
            "handles": [{"vertices": [id(4, 4)], "translate": [0.0, 0.0, 0.05]}]});
        let setup = resolve(&mesh, &json.to_string());
        let s = solve(&mesh, &setup, &DeformOptions::default());
        let moved: Vec<Vec3> = roi
            .iter()
            .map(|&v| s.positions[v] - mesh.positions[v])
            .collect();
        (s.report, moved, mesh.num_faces())
    };
    let (small, small_moves, small_faces) = run(8);
    let (large, large_moves, large_faces) = run(30);
    assert!(large_faces > 10 * small_faces);
    assert!(small.converged && large.converged);
    assert_eq!(small.unknowns, large.unknowns);
    assert_eq!(small.constraints, large.constraints);
    assert_eq!(small.profile.factor_nnz, large.profile.factor_nnz);
    assert_eq!(small.iterations, large.iterations);
    // (The grids' spacings differ, so the shapes are not compared.) The ROI does move.
    let lift = |m: &[Vec3]| m.iter().map(|d| d.norm()).fold(0.0, f64::max);
    assert!(lift(&small_moves) > 0.01 && lift(&large_moves) > 0.01);
}
