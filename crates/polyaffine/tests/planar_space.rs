//! The planar solution space of `deform` (deform::planar_space): exact planarity of every
//! face with a free vertex, exact handles, a lower rigidity energy than the affine result
//! made planar, the affine result kept bit for bit when the edit lies in the affine space,
//! and first-order optimality checked by an independent least-squares multiplier fit. Every
//! energy and gradient here is recomputed independently of the library (SVD rotations).

use nalgebra::{DMatrix, DVector, Matrix3};
use polyaffine::deform::{DeformOptions, Energy, PlanarSpaceDeformer, PlanarSpaceOptions, Space};
use polyaffine::generate::{
    MixedParams, PlanarHexParams, RevolutionParams, TorusParams, TranslationalParams,
};
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::quality::{bounding_box_diagonal, polygon_planarity};
use polyaffine::setup::{ResolvedSetup, Setup};
use polyaffine::{PolyMesh, Topology, Vec3};

fn data_mesh(name: &str) -> PolyMesh {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    polyaffine::io::read_mesh(&path).unwrap().mesh
}

fn resolve(mesh: &PolyMesh, json: &str) -> ResolvedSetup {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    Setup::from_json(json)
        .unwrap()
        .resolve(mesh, &topo)
        .unwrap()
}

const LIFT_HOLE: &str = r#"{"roi":"all","handles":[{"boundary_loop":0},
    {"boundary_loop":1,"translate":[0,0,1]}]}"#;

fn bend(degrees: f64) -> String {
    format!(
        r#"{{"relative":true,"roi":"all","handles":[{{"box":{{"min":[0,0,0],"max":[0.1,1,1]}}}},
        {{"box":{{"min":[0.9,0,0],"max":[1,1,1]}},"rotate":{{"axis":[0,1,0],"degrees":{degrees}}}}}]}}"#
    )
}

struct Run {
    positions: Vec<Vec3>,
    affine: Vec<Vec3>,
    report: polyaffine::deform::SpaceReport,
    held: Vec<bool>,
    targets: Vec<(usize, Vec3)>,
}

fn run(mesh: &PolyMesh, setup: &ResolvedSetup, energy: Energy, space: Space) -> Run {
    let options = DeformOptions {
        energy,
        ..Default::default()
    };
    let space = PlanarSpaceOptions {
        space,
        ..Default::default()
    };
    run_options(mesh, setup, &options, &space)
}

/// Solves `setup` with these options and keeps what the tests check.
fn run_options(
    mesh: &PolyMesh,
    setup: &ResolvedSetup,
    options: &DeformOptions,
    space: &PlanarSpaceOptions,
) -> Run {
    let mut d = PlanarSpaceDeformer::new(mesh, setup, options, space).unwrap();
    let targets = d.affine().targets_from_setup(setup);
    let sol = d.solve(&targets).unwrap();
    let mut held = vec![false; mesh.num_vertices()];
    for v in setup.constrained_vertices() {
        held[v] = true;
    }
    Run {
        positions: sol.positions,
        affine: sol.affine.positions,
        report: sol.report,
        held,
        targets: d.handle_vertices().iter().copied().zip(targets).collect(),
    }
}

/// Largest planarity (percent) over the faces of degree ≥ 4 with a free vertex.
fn movable_planarity(mesh: &PolyMesh, held: &[bool], x: &[Vec3]) -> f64 {
    (0..mesh.num_faces())
        .map(|f| mesh.face(f))
        .filter(|f| f.len() >= 4 && f.iter().any(|&v| !held[v]))
        .map(|f| polygon_planarity(&f.iter().map(|&v| x[v]).collect::<Vec<_>>()))
        .fold(0.0, f64::max)
}

/// Closest rotation by SVD (independent of the library's polar iteration).
fn svd_rotation(s: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = s.svd(true, true);
    let (mut u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
    if (u * vt).determinant() < 0.0 {
        let k = svd.singular_values.imin();
        u.column_mut(k).neg_mut();
    }
    u * vt
}

/// The planar space's rigidity energy on the unit-diagonal copy, recomputed here: over the
/// faces with a free vertex and their boundary edges (i, j), with d = p_i − p_j, e = x_i − x_j
/// and w = 1 / (N |d|²) (N face-edge pairs),
/// E = Σ_f Σ_{(i,j) ∈ ∂f} w [α ½ |e − R_f d|² + (1 − α) ½ (|e| − |d|)²], R_f the best rotation
/// of the face (SVD), α the default face weight; and its gradient (envelope theorem: the
/// rotations held at their optimum).
fn rigidity_energy(mesh: &PolyMesh, held: &[bool], x: &[Vec3]) -> (f64, Vec<Vec3>) {
    let alpha = PlanarSpaceOptions::default().face_weight;
    let p = &mesh.positions;
    let diag = bounding_box_diagonal(p);
    let faces: Vec<&[usize]> = (0..mesh.num_faces())
        .map(|f| mesh.face(f))
        .filter(|f| f.iter().any(|&v| !held[v]))
        .collect();
    let n_edges: usize = faces.iter().map(|f| f.len()).sum();
    let mut e = 0.0;
    let mut g = vec![Vec3::zeros(); p.len()];
    for f in faces {
        let k = f.len();
        let pairs: Vec<(usize, usize, f64, Vec3, Vec3)> = (0..k)
            .map(|a| {
                let (i, j) = (f[a], f[(a + 1) % k]);
                let d = (p[i] - p[j]) / diag;
                let w = 1.0 / (n_edges as f64 * d.norm_squared());
                (i, j, w, d, (x[i] - x[j]) / diag)
            })
            .collect();
        let s: Matrix3<f64> = pairs
            .iter()
            .map(|(_, _, w, d, q)| q * d.transpose() * *w)
            .sum();
        let r = svd_rotation(&s);
        for (i, j, w, d, q) in pairs {
            let res = q - r * d;
            let stretch = q.norm() - d.norm();
            e += 0.5 * w * (alpha * res.norm_squared() + (1.0 - alpha) * stretch * stretch);
            let force = (res * alpha + q.normalize() * ((1.0 - alpha) * stretch)) * w;
            g[i] += force;
            g[j] -= force;
        }
    }
    (e, g)
}

/// The bending term on the unit-diagonal copy, recomputed here from its definition
/// (`PlanarSpaceOptions::bending`): u = (x − p) / diag, over the interior vertices v (not on
/// a boundary edge) with their edge neighbours N(v), ½ w_f Σ_v |u_v − mean_{N(v)} u|², with
/// w_f = B / (n h̄²), n the interior vertices, h̄ the mean rest edge length / diag; and its
/// gradient with respect to x / diag.
fn bending_energy(mesh: &PolyMesh, x: &[Vec3], bending: f64) -> (f64, Vec<Vec3>) {
    let p = &mesh.positions;
    let diag = bounding_box_diagonal(p);
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let mut neighbours = vec![Vec::new(); p.len()];
    let mut boundary = vec![false; p.len()];
    let mut h = 0.0;
    for e in &topo.edges {
        let [a, b] = e.vertices;
        neighbours[a].push(b);
        neighbours[b].push(a);
        if e.is_boundary() {
            boundary[a] = true;
            boundary[b] = true;
        }
        h += (p[a] - p[b]).norm() / diag;
    }
    let h = h / topo.edges.len() as f64;
    let interior: Vec<usize> = (0..p.len())
        .filter(|&v| !boundary[v] && !neighbours[v].is_empty())
        .collect();
    let wf = bending / (interior.len() as f64 * h * h);
    let u: Vec<Vec3> = x.iter().zip(p).map(|(x, p)| (x - p) / diag).collect();
    let mut e = 0.0;
    let mut g = vec![Vec3::zeros(); p.len()];
    for &v in &interior {
        let k = neighbours[v].len() as f64;
        let lv = u[v] - neighbours[v].iter().map(|&n| u[n]).sum::<Vec3>() / k;
        e += 0.5 * wf * lv.norm_squared();
        g[v] += lv * wf;
        for &n in &neighbours[v] {
            g[n] -= lv * (wf / k);
        }
    }
    (e, g)
}

/// The whole objective's gradient (rigidity + bending at the default weight).
fn objective_gradient(mesh: &PolyMesh, held: &[bool], x: &[Vec3]) -> Vec<Vec3> {
    let (_, g) = rigidity_energy(mesh, held, x);
    let (_, gb) = bending_energy(mesh, x, PlanarSpaceOptions::default().bending);
    g.iter().zip(&gb).map(|(a, b)| a + b).collect()
}

/// Relative KKT residual ‖g − Gμ‖ / ‖g‖ at a planar `x` with least-squares multipliers μ
/// (as in tests/planarize.rs): the planes are eliminated, so each face's admissible
/// multiplier vectors are orthogonal to 1 and to the in-plane coordinates, and the force on
/// vertex i is μ_i n_f. `g` is the energy gradient (any positive scale).
fn kkt_residual(mesh: &PolyMesh, held: &[bool], x: &[Vec3], g: &[Vec3]) -> f64 {
    let nv = mesh.num_vertices();
    let mut row = vec![usize::MAX; nv];
    let mut n = 0;
    for v in 0..nv {
        if !held[v] {
            row[v] = n;
            n += 1;
        }
    }
    let mut columns: Vec<DVector<f64>> = Vec::new();
    for f in (0..mesh.num_faces()).map(|f| mesh.face(f)) {
        if f.len() < 4 || f.iter().all(|&v| held[v]) {
            continue;
        }
        let k = f.len();
        let m = f.iter().map(|&v| x[v]).sum::<Vec3>() / k as f64;
        let scatter: Matrix3<f64> = f.iter().map(|&v| (x[v] - m) * (x[v] - m).transpose()).sum();
        let eig = scatter.symmetric_eigen();
        let i = eig.eigenvalues.imin();
        let nrm: Vec3 = eig.eigenvectors.column(i).into();
        let t1: Vec3 = eig.eigenvectors.column((i + 1) % 3).into();
        let t2: Vec3 = eig.eigenvectors.column((i + 2) % 3).into();
        let a = DMatrix::from_fn(k, 3, |r, c| match c {
            0 => 1.0,
            1 => t1.dot(&(x[f[r]] - m)),
            _ => t2.dot(&(x[f[r]] - m)),
        });
        let proj = DMatrix::identity(k, k)
            - &a * (a.transpose() * &a).try_inverse().unwrap() * a.transpose();
        for c in 0..k {
            let mut col = DVector::zeros(3 * n);
            for (r, &v) in f.iter().enumerate() {
                if row[v] != usize::MAX {
                    for j in 0..3 {
                        col[3 * row[v] + j] = proj[(r, c)] * nrm[j];
                    }
                }
            }
            columns.push(col);
        }
    }
    let gm = DMatrix::from_columns(&columns);
    let mut gv = DVector::zeros(3 * n);
    for v in 0..nv {
        if row[v] != usize::MAX {
            for j in 0..3 {
                gv[3 * row[v] + j] = g[v][j];
            }
        }
    }
    let mu = gm.clone().svd(true, true).solve(&gv, 1e-12).unwrap();
    (&gv - gm * mu).norm() / gv.norm()
}

/// The existing two-step pipeline: the affine result, then `planarize` with the handles and
/// the vertices outside the ROI fixed (a feasible point of the planar problem).
fn affine_then_planarize(mesh: &PolyMesh, r: &Run) -> Vec<Vec3> {
    let fixed: Vec<usize> = (0..mesh.num_vertices()).filter(|&v| r.held[v]).collect();
    let targets: Vec<Vec3> = fixed.iter().map(|&v| r.positions[v]).collect();
    let mut p = Planarizer::new(
        mesh,
        &PlanarizeOptions {
            fixed,
            ..Default::default()
        },
    )
    .unwrap();
    let res = p.solve(&r.affine, Some(&targets)).unwrap();
    // (Faces made only of held vertices may stay non-planar; the others must be exact.)
    let planarity = movable_planarity(mesh, &r.held, &res.positions);
    assert!(planarity <= 1e-8, "{planarity:e} {:?}", res.report);
    res.positions
}

fn assert_planar_and_exact(name: &str, mesh: &PolyMesh, r: &Run) {
    assert_eq!(r.report.used, Space::Planar, "{name}: {:?}", r.report);
    let planarity = movable_planarity(mesh, &r.held, &r.positions);
    assert!(planarity <= 1e-8, "{name}: planarity {planarity:e} %");
    assert!(r.report.planarity.max <= 1e-8, "{name}: {:?}", r.report);
    // Handles are exactly at their targets, vertices outside the ROI exactly at the input.
    for &(v, t) in &r.targets {
        assert_eq!(r.positions[v], t, "{name}: handle vertex {v}");
    }
    assert_eq!(r.report.max_handle_error, 0.0, "{name}");
    for v in 0..mesh.num_vertices() {
        if r.held[v] && !r.targets.iter().any(|&(h, _)| h == v) {
            assert_eq!(r.positions[v], mesh.positions[v], "{name}: held vertex {v}");
        }
    }
}

/// The issue's first edit: exact, and far more rigid than the affine result made planar.
#[test]
fn six_lift_is_exact_and_more_rigid_than_affine_then_planarize() {
    let mesh = data_mesh("six_planarized.obj");
    let setup = resolve(&mesh, LIFT_HOLE);
    let r = run(&mesh, &setup, Energy::Arap, Space::Auto);
    assert_planar_and_exact("six lift", &mesh, &r);
    assert!(
        r.report.reason.contains("leave the affine space"),
        "{}",
        r.report.reason
    );
    let (e, _) = rigidity_energy(&mesh, &r.held, &r.positions);
    let baseline = affine_then_planarize(&mesh, &r);
    let (e_base, _) = rigidity_energy(&mesh, &r.held, &baseline);
    // The reported energy is the independent one.
    assert!(
        (r.report.energy - e).abs() <= 1e-9 * e,
        "{} vs {e}",
        r.report.energy
    );
    assert!(
        e < 0.01 * e_base,
        "planar {e:e}, affine + planarize {e_base:e}"
    );
    // No edge of the result stretches by more than 15 % (the issue's acceptance bound;
    // the affine result stretches one 2.87×).
    assert!(r.report.max_edge_strain <= 0.15, "{:?}", r.report);
}

/// A rigid motion of every handle lies in the affine space of a planar mesh: auto keeps
/// the affine solution, bit for bit.
#[test]
fn edit_inside_the_affine_space_keeps_the_affine_result() {
    let mesh = TranslationalParams::default().build().unwrap();
    let json = r#"{"relative":true,"roi":"all","handles":[
        {"box":{"min":[0,0,0],"max":[0.1,1,1]},"translate":[0.3,-0.2,0.5]},
        {"box":{"min":[0.9,0,0],"max":[1,1,1]},"translate":[0.3,-0.2,0.5]}]}"#;
    let setup = resolve(&mesh, json);
    let r = run(&mesh, &setup, Energy::Arap, Space::Auto);
    assert_eq!(r.report.used, Space::Affine, "{:?}", r.report);
    assert!(
        r.report.reason.contains("consistent"),
        "{}",
        r.report.reason
    );
    assert_eq!(r.positions, r.affine);
    // And the same edit forced into the planar space is exact too.
    let p = run(&mesh, &setup, Energy::Arap, Space::Planar);
    assert_planar_and_exact("translational, planar", &mesh, &p);
}

/// Near-planar input (0.15 %): its affine images are not planar, so auto solves in the
/// planar space and every movable face becomes exact; the result is a first-order point,
/// checked by an independent least-squares multiplier fit, which the feasible
/// affine-then-planarize point is not.
#[test]
fn near_planar_bend_becomes_exact_and_is_a_kkt_point() {
    let mesh = data_mesh("quadmesh_planar.obj");
    let setup = resolve(&mesh, &bend(45.0));
    let r = run(&mesh, &setup, Energy::Arap, Space::Auto);
    assert_planar_and_exact("quadmesh bend", &mesh, &r);
    assert!(r.report.converged, "{:?}", r.report);
    // The objective is the rigidity energy plus the default bending term.
    let g = objective_gradient(&mesh, &r.held, &r.positions);
    let kkt = kkt_residual(&mesh, &r.held, &r.positions, &g);
    let reported = r.report.stationarity_residual.unwrap();
    assert!(
        kkt <= 2e-3,
        "independent stationarity {kkt:e} (reported {reported:e})"
    );
    let baseline = affine_then_planarize(&mesh, &r);
    let g0 = objective_gradient(&mesh, &r.held, &baseline);
    let kkt0 = kkt_residual(&mesh, &r.held, &baseline, &g0);
    assert!(kkt0 > 0.1, "affine then planarize: {kkt0:e}");
    // One face is made only of held vertices: it is kept and reported.
    assert!(r.report.held_faces >= 1, "{:?}", r.report);
}

/// Planar hexagons, a triangle/quad mesh with ASAP, a closed torus, and a free-plane curve.
#[test]
fn hexagons_mixed_closed_asap_and_planar_curves() {
    let hex = PlanarHexParams::default().build().unwrap();
    let r = run(
        &hex,
        &resolve(&hex, &bend(30.0)),
        Energy::Arap,
        Space::Planar,
    );
    assert_planar_and_exact("planar hexagons", &hex, &r);
    // hex_mesh.obj is 4.9 % non-planar: some hexagons have ≥ 4 held vertices that are not
    // coplanar, so exact planarity is impossible; the report says so instead of failing.
    let far = data_mesh("hex_mesh.obj");
    let r = run(
        &far,
        &resolve(&far, &bend(30.0)),
        Energy::Arap,
        Space::Planar,
    );
    assert!(!r.report.converged);
    let m = r.report.message.as_deref().unwrap();
    assert!(m.contains("not coplanar"), "{m}");
    assert!(r.positions.iter().all(|p| p.iter().all(|c| c.is_finite())));

    let mixed = MixedParams::default().build().unwrap();
    let r = run(
        &mixed,
        &resolve(&mixed, &bend(30.0)),
        Energy::Asap,
        Space::Planar,
    );
    assert_planar_and_exact("triangles and quads, asap", &mixed, &r);

    let torus = TorusParams::default().build().unwrap();
    let r = run(
        &torus,
        &resolve(&torus, &bend(30.0)),
        Energy::Arap,
        Space::Planar,
    );
    assert_planar_and_exact("torus", &torus, &r);

    // Vase: hold the bottom ring, push two top vertices sideways and keep the whole top ring
    // (boundary loop 1) in one free plane.
    let vase = RevolutionParams::default().build().unwrap();
    let json = r#"{"roi":"all","handles":[{"boundary_loop":0},
        {"nearest":[[1,0,2]],"translate":[0.2,0,0.3]}],
        "planar_curves":[{"boundary_loop":1}]}"#;
    let setup = resolve(&vase, json);
    let r = run(&vase, &setup, Energy::Arap, Space::Planar);
    assert_planar_and_exact("vase with curve", &vase, &r);
    let ring: Vec<Vec3> = setup.planar_curves[0]
        .vertices
        .iter()
        .map(|&v| r.positions[v])
        .collect();
    let curve = polygon_planarity(&ring);
    assert!(curve <= 1e-8, "top ring planarity {curve:e} %");
    // Without the curve constraint the ring bends out of its plane.
    let free = resolve(
        &vase,
        r#"{"roi":"all","handles":[{"boundary_loop":0},
        {"nearest":[[1,0,2]],"translate":[0.2,0,0.3]}]}"#,
    );
    let r = run(&vase, &free, Energy::Arap, Space::Planar);
    let ring: Vec<Vec3> = setup.planar_curves[0]
        .vertices
        .iter()
        .map(|&v| r.positions[v])
        .collect();
    assert!(
        polygon_planarity(&ring) > 1e-3,
        "{}",
        polygon_planarity(&ring)
    );
}

/// Largest and smallest |e| / |e₀| over the mesh edges, computed here.
fn edge_ratio_range(mesh: &PolyMesh, x: &[Vec3]) -> (f64, f64) {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let p = &mesh.positions;
    topo.edges
        .iter()
        .map(|e| {
            let [a, b] = e.vertices;
            (x[a] - x[b]).norm() / (p[a] - p[b]).norm()
        })
        .fold((0.0f64, f64::INFINITY), |(hi, lo), r| {
            (hi.max(r), lo.min(r))
        })
}

fn run_with(mesh: &PolyMesh, setup: &ResolvedSetup, face_weight: f64, bending: f64) -> Run {
    let space = PlanarSpaceOptions {
        space: Space::Planar,
        face_weight,
        bending,
        ..Default::default()
    };
    run_options(mesh, setup, &DeformOptions::default(), &space)
}

/// The issue's edge-ratio bounds on the two edits in tests/data, met by the default energy
/// (face weight 0.2: mostly edge lengths, default bending) and converged; the
/// face-rotation term alone (face weight 1, no bending: the energy before) stretches a
/// quadmesh edge beyond 1.25, so the bound tells the energies apart.
#[test]
fn default_energy_meets_the_edge_ratio_bounds() {
    let six = data_mesh("six_planarized.obj");
    let r = run_with(&six, &resolve(&six, LIFT_HOLE), 0.2, default_bending());
    assert_planar_and_exact("six lift", &six, &r);
    assert!(r.report.converged, "{:?}", r.report);
    let (hi, lo) = edge_ratio_range(&six, &r.positions);
    assert!(
        hi <= 1.15 && lo >= 1.0 / 1.15,
        "six lift: edge ratio {lo} .. {hi}"
    );

    let quad = data_mesh("quadmesh_planar.obj");
    let setup = resolve(&quad, &bend(45.0));
    let r = run_with(&quad, &setup, 0.2, default_bending());
    assert_planar_and_exact("quadmesh bend", &quad, &r);
    assert!(r.report.converged, "{:?}", r.report);
    let (hi, _) = edge_ratio_range(&quad, &r.positions);
    assert!(hi <= 1.25, "quadmesh bend: max edge ratio {hi}");
    let face_only = run_with(&quad, &setup, 1.0, 0.0);
    let (hi_face, _) = edge_ratio_range(&quad, &face_only.positions);
    assert!(hi_face > 1.25, "face term only: max edge ratio {hi_face}");
}

/// The planar solve's cost: an SQP iteration factors its step's matrix (twice when the
/// exact curvature is indefinite) and retracts each line-search trial with one
/// factorization at the trial point (`Planarizer::project_one_factorization`). Before, the
/// retraction refactored at every Gauss–Newton projection and these edits took 5.9 and 8.0
/// factorizations per iteration (165 in 28, 336 in 42; docs/planar-space.md, "Cost").
/// And the iterations: with the per-face projection as the fallback of an indefinite exact
/// matrix they took 25 and 33 iterations (75 and 117 factorizations); with the
/// Gauss–Newton fallback and the exact matrix skipped for two iterations after a failure,
/// 12 and 20 (33 and 75); with the penalty factor 3e-3 instead of 1e-2 and a single start
/// multiplier estimate, 12 and 17 (32 and 49: the quadmesh bound of 60 rejects the 75 of
/// before). The bounds leave room for round-off changes of the warm start.
#[test]
fn sqp_iterations_cost_few_factorizations() {
    let six = data_mesh("six_planarized.obj");
    let quad = data_mesh("quadmesh_planar.obj");
    for (name, mesh, setup) in [
        ("six lift", &six, resolve(&six, LIFT_HOLE)),
        ("quadmesh bend", &quad, resolve(&quad, &bend(45.0))),
    ] {
        let r = run_with(mesh, &setup, 0.2, default_bending());
        assert!(r.report.converged, "{name}: {:?}", r.report);
        let (it, fact) = (r.report.iterations, r.report.factorizations);
        eprintln!("{name}: {it} iterations, {fact} factorizations");
        assert!(
            fact <= 4 * it + 8,
            "{name}: {fact} factorizations in {it} iterations"
        );
        let (max_it, max_fact) = if name == "six lift" {
            (18, 50)
        } else {
            (20, 60)
        };
        assert!(
            it <= max_it && fact <= max_fact,
            "{name}: {it} iterations, {fact} factorizations"
        );
    }
}

fn default_bending() -> f64 {
    PlanarSpaceOptions::default().bending
}

/// Largest vertex move over the largest handle move, computed here.
fn move_over_handle(mesh: &PolyMesh, r: &Run) -> f64 {
    let p = &mesh.positions;
    let handle = r
        .targets
        .iter()
        .map(|&(v, t)| (t - p[v]).norm())
        .fold(0.0, f64::max);
    let moved = r
        .positions
        .iter()
        .zip(p)
        .map(|(x, p)| (x - p).norm())
        .fold(0.0, f64::max);
    moved / handle
}

/// The six lift's largest vertex move is within the issue's 1.15 × the handle move with
/// the default bending term; without it (bending 0) the quad strip between hole and rim
/// tips like a lever and a vertex moves more than 1.15 × (1.32 measured), so the bound
/// tells the two apart. Both exact and converged, with the edge ratio bounds.
#[test]
fn bending_term_keeps_the_six_lift_within_the_move_bound() {
    let six = data_mesh("six_planarized.obj");
    let setup = resolve(&six, LIFT_HOLE);
    let with = run_with(&six, &setup, 0.2, default_bending());
    assert!(default_bending() > 0.0);
    assert_planar_and_exact("six lift, bending", &six, &with);
    assert!(with.report.converged, "{:?}", with.report);
    let m = move_over_handle(&six, &with);
    assert!(
        m <= 1.15,
        "six lift with bending: max move {m} × the handle"
    );
    let (hi, lo) = edge_ratio_range(&six, &with.positions);
    assert!(hi <= 1.15 && lo >= 1.0 / 1.15, "edge ratio {lo} .. {hi}");
    let without = run_with(&six, &setup, 0.2, 0.0);
    assert_planar_and_exact("six lift, no bending", &six, &without);
    let m0 = move_over_handle(&six, &without);
    assert!(
        m0 > 1.15,
        "six lift without bending: max move {m0} × the handle"
    );
}

/// Invalid planar-space options are errors naming the option: a negative or non-finite
/// bending weight, a face weight outside [0, 1], and zero iterations (which would return
/// the retracted warm start as if it were a solve).
#[test]
fn invalid_options_are_errors_naming_them() {
    let mesh = data_mesh("quadmesh_planar.obj");
    let setup = resolve(&mesh, &bend(45.0));
    let with = |edit: &dyn Fn(&mut PlanarSpaceOptions)| {
        let mut space = PlanarSpaceOptions::default();
        edit(&mut space);
        space
    };
    let mut cases = Vec::new();
    for b in [-0.1, f64::NAN, f64::INFINITY] {
        cases.push((with(&|s| s.bending = b), "bending weight"));
    }
    for w in [-0.1, 1.5, f64::NAN] {
        cases.push((with(&|s| s.face_weight = w), "face weight"));
    }
    cases.push((
        with(&|s| s.max_iterations = 0),
        "max_iterations must be at least 1",
    ));
    for (space, want) in cases {
        let err = PlanarSpaceDeformer::new(&mesh, &setup, &DeformOptions::default(), &space)
            .err()
            .unwrap_or_else(|| panic!("{space:?} accepted"));
        assert!(err.to_string().contains(want), "{err}");
    }
}
