//! Planarizer tests on small meshes built here (no files from ../shared).

use polyaffine::Vec3;
use polyaffine::mesh::PolyMesh;
use polyaffine::planarize::{PlanarizeOptions, Planarizer, diagnose};
use polyaffine::quality::{PlanaritySummary, bounding_box_diagonal};

const TOL: f64 = 1e-8;

/// Deterministic pseudo-random numbers in [-1, 1] (no dependency on a rand crate).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn vec(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
}

/// Translational net z = f(x) + g(y) on an (nx+1)×(ny+1) grid: every quad is a planar
/// parallelogram-like quad (its two x-edges are translates of each other), exactly so up
/// to the round-off of one addition per vertex.
fn translational(nx: usize, ny: usize) -> PolyMesh {
    let f = |x: f64| 0.3 * (1.3 * x).sin();
    let g = |y: f64| 0.2 * y * y;
    let mut pos = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let (x, y) = (i as f64 / nx as f64 * 2.0, j as f64 / ny as f64 * 2.0);
            pos.push(Vec3::new(x, y, f(x) + g(y)));
        }
    }
    let id = |i: usize, j: usize| j * (nx + 1) + i;
    let mut faces = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    PolyMesh::from_faces(pos, &faces).unwrap()
}

/// A patch of the regular hexagon tiling (pointy-top, axial rows), lifted onto the
/// paraboloid z = 0.3 (x² + y²): the hexagons are far from planar.
fn hex_paraboloid(rows: usize, cols: usize) -> PolyMesh {
    let s3 = 3f64.sqrt();
    let mut pos: Vec<Vec3> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut vid = |p: (i64, i64), pos: &mut Vec<Vec3>| -> usize {
        // Corners live on a lattice of half-units: key them by integers to share them.
        *index.entry(p).or_insert_with(|| {
            let (x, y) = (p.0 as f64 * s3 / 2.0, p.1 as f64 / 2.0);
            pos.push(Vec3::new(x, y, 0.0));
            pos.len() - 1
        })
    };
    let mut faces = Vec::new();
    for r in 0..rows as i64 {
        for c in 0..cols as i64 {
            // Centre in half-units: x = (2c + r%2)·(√3/2), y = 3r/2 → keys (2c + r%2, 3r).
            let (cx, cy) = (2 * c + (r % 2), 3 * r);
            let corners = [(0, 2), (-1, 1), (-1, -1), (0, -2), (1, -1), (1, 1)];
            let face: Vec<usize> = corners
                .iter()
                .map(|&(dx, dy)| vid((cx + dx, cy + dy), &mut pos))
                .collect();
            faces.push(face);
        }
    }
    let diag = bounding_box_diagonal(&pos);
    for p in &mut pos {
        *p /= diag;
        // Not a paraboloid of revolution: that would keep cyclic polygons planar.
        p.z = 0.8 * p.x * p.x + 0.3 * p.y * p.y + 0.5 * p.x * p.x * p.x;
    }
    PolyMesh::from_faces(pos, &faces).unwrap()
}

/// A quad grid on which some pairs and triples of quads in a row are merged into hexagons
/// and octagons, lifted onto a saddle: faces of degree 4, 6 and 8.
fn mixed_468(nx: usize, ny: usize) -> PolyMesh {
    let mut pos = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let (x, y) = (i as f64 / nx as f64, j as f64 / ny as f64);
            pos.push(Vec3::new(x, y, 0.4 * (x - 0.5) * (y - 0.5) + 0.1 * x * x));
        }
    }
    let id = |i: usize, j: usize| j * (nx + 1) + i;
    let mut faces = Vec::new();
    for j in 0..ny {
        let mut i = 0;
        while i < nx {
            // Row pattern: quad, hexagon (2 cells), octagon (3 cells), repeated and shifted.
            let width = [1, 2, 3][(i + j) % 3].min(nx - i);
            let mut face = Vec::new();
            for k in i..=i + width {
                face.push(id(k, j));
            }
            for k in (i..=i + width).rev() {
                face.push(id(k, j + 1));
            }
            faces.push(face);
            i += width;
        }
    }
    // A merged face has its middle vertices on rows j and j+1; neighbouring rows may use
    // them as corners of their own faces, which is fine (T-junction-free: every vertex
    // on the shared line belongs to both faces because both rows list all grid vertices).
    PolyMesh::from_faces(pos, &faces).unwrap()
}

fn max_planarity(mesh: &PolyMesh, positions: &[Vec3]) -> f64 {
    PlanaritySummary::of_positions(mesh.faces(), positions).max
}

fn planarize(
    mesh: &PolyMesh,
    options: &PlanarizeOptions,
) -> polyaffine::planarize::PlanarizeResult {
    let mut p = Planarizer::new(mesh, options).unwrap();
    let res = p.solve(&mesh.positions, None).unwrap();
    assert!(
        res.positions
            .iter()
            .all(|q| q.iter().all(|c| c.is_finite()))
    );
    res
}

#[test]
fn planar_input_comes_back_unchanged() {
    let mesh = translational(10, 8);
    assert!(max_planarity(&mesh, &mesh.positions) < TOL);
    let diag = bounding_box_diagonal(&mesh.positions);
    // With fairness too (docs: it acts on the correction, so planar input is untouched),
    // and with the optimality phase.
    for (fairness, least_movement) in [(0.0, false), (1.0, false), (1.0, true)] {
        let options = PlanarizeOptions {
            fairness,
            least_movement,
            ..Default::default()
        };
        let res = planarize(&mesh, &options);
        for (a, b) in res.positions.iter().zip(&mesh.positions) {
            assert!((a - b).norm() <= 1e-12 * diag, "fairness {fairness}");
        }
        assert!(res.report.converged);
        assert_eq!(res.report.iterations, 0);
        // Nothing moved, so the gradient of the movement vanishes: exactly stationary.
        assert_eq!(res.report.stationarity_residual, Some(0.0));
    }
}

#[test]
fn noisy_planar_mesh_is_restored_with_small_displacement() {
    let mut mesh = translational(12, 10);
    let diag = bounding_box_diagonal(&mesh.positions);
    let planar = mesh.positions.clone();
    let mut rng = Lcg(7);
    for p in &mut mesh.positions {
        *p += rng.vec() * (1e-3 * diag / 3f64.sqrt());
    }
    assert!(max_planarity(&mesh, &mesh.positions) > 1e-2);
    let sum_sq = |a: &[Vec3], b: &[Vec3]| -> f64 {
        a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum()
    };
    // The noise-free mesh is planar: a feasible point Σ|noise|² away from the input, so the
    // least movement is at most that (a solver that overshoots, or lands on a far planar
    // mesh, moves more).
    let noise = sum_sq(&mesh.positions, &planar);
    for least_movement in [false, true] {
        let options = PlanarizeOptions {
            least_movement,
            ..Default::default()
        };
        let res = planarize(&mesh, &options);
        let r = &res.report;
        assert!(r.converged, "{r:?}");
        assert!(max_planarity(&mesh, &res.positions) <= TOL);
        let moved = sum_sq(&res.positions, &mesh.positions);
        eprintln!(
            "least_movement {least_movement}: Σ|d|² {:.3} × Σ|noise|²",
            moved / noise
        );
        assert!(
            moved > 0.0 && moved <= noise,
            "{moved:e} vs noise {noise:e}"
        );
        // The reported displacement is the measured one (relative to the diagonal).
        let max_d = res
            .positions
            .iter()
            .zip(&mesh.positions)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max);
        let input_diag = bounding_box_diagonal(&mesh.positions);
        assert!(
            (r.max_displacement - max_d / input_diag).abs() <= 1e-12,
            "{r:?}"
        );
        assert!(r.iterations <= 20, "{r:?}");
    }
}

#[test]
fn quads_hexagons_and_mixed_meshes_reach_tolerance() {
    let mut quads = translational(9, 9);
    let mut rng = Lcg(3);
    for p in &mut quads.positions {
        p.z += 0.05 * rng.next();
    }
    for (name, mesh, want_degrees) in [
        ("quads", quads, vec![4]),
        ("hexagons", hex_paraboloid(6, 7), vec![6]),
        ("mixed 4/6/8", mixed_468(9, 6), vec![4, 6, 8]),
    ] {
        let degrees: Vec<usize> = mesh
            .faces()
            .iter()
            .map(|f| f.len())
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        assert_eq!(degrees, want_degrees, "{name}");
        assert!(
            max_planarity(&mesh, &mesh.positions) > 0.5,
            "{name} starts non-planar"
        );
        let res = planarize(&mesh, &PlanarizeOptions::default());
        assert!(res.report.converged, "{name}: {:?}", res.report);
        assert!(max_planarity(&mesh, &res.positions) <= TOL, "{name}");
        // The default report measures first-order optimality too (finite, never null).
        let s = res.report.stationarity_residual.unwrap();
        assert!(s.is_finite() && s >= 0.0, "{name}: {s}");
        eprintln!("{name} {degrees:?}: {:?}", res.report);
    }
}

/// README: planarize fixes what the affine space can only meet in least squares, closed
/// meshes included. A closed torus of planar quads with its vertices moved off their planes.
#[test]
fn a_noisy_closed_torus_is_planarized() {
    let mut mesh = polyaffine::generate::TorusParams {
        segments: 16,
        minor_segments: 10,
        ..Default::default()
    }
    .build()
    .unwrap();
    let topo = polyaffine::Topology::new(mesh.faces(), mesh.num_vertices());
    assert!(topo.boundary_loops.is_empty());
    let diag = bounding_box_diagonal(&mesh.positions);
    let mut rng = Lcg(5);
    for p in &mut mesh.positions {
        *p += rng.vec() * (0.01 * diag);
    }
    assert!(max_planarity(&mesh, &mesh.positions) > 1.0);
    let res = planarize(&mesh, &PlanarizeOptions::default());
    assert!(res.report.converged, "{:?}", res.report);
    assert!(max_planarity(&mesh, &res.positions) <= TOL);
}

#[test]
fn mixed_mesh_has_degrees_4_6_8() {
    let mesh = mixed_468(9, 6);
    let degrees: std::collections::BTreeSet<usize> = mesh.faces().iter().map(|f| f.len()).collect();
    assert_eq!(degrees, [4, 6, 8].into_iter().collect());
}

#[test]
fn fixed_vertices_stay_put_exactly() {
    let mesh = hex_paraboloid(5, 5);
    let fixed: Vec<usize> = (0..mesh.num_vertices()).step_by(7).collect();
    let options = PlanarizeOptions {
        fixed: fixed.clone(),
        ..Default::default()
    };
    let res = planarize(&mesh, &options);
    assert!(res.report.converged, "{:?}", res.report);
    for &v in &fixed {
        assert_eq!(res.positions[v], mesh.positions[v]);
    }
    // With targets: the fixed vertices go exactly there.
    let mut p = Planarizer::new(&mesh, &options).unwrap();
    let targets: Vec<Vec3> = fixed
        .iter()
        .map(|&v| mesh.positions[v] + Vec3::new(0.0, 0.0, 0.01))
        .collect();
    let res = p.solve(&mesh.positions, Some(&targets)).unwrap();
    assert!(res.report.converged, "{:?}", res.report);
    for (&v, t) in fixed.iter().zip(&targets) {
        assert_eq!(res.positions[v], *t);
    }
}

#[test]
fn impossible_fixed_set_is_reported_without_nan() {
    // An interior face and a corner face (whose neighbours are few, so a stalled worst
    // face must not stop the others from converging).
    for frozen in [14, 0] {
        let mut mesh = translational(6, 6);
        let mut rng = Lcg(11);
        for p in &mut mesh.positions {
            p.z += 0.01 * rng.next();
        }
        // Twist one quad and fix its four corners: it cannot become planar.
        let face = mesh.face(frozen).to_vec();
        mesh.positions[face[0]].z += 0.05;
        let options = PlanarizeOptions {
            fixed: face.clone(),
            ..Default::default()
        };
        let res = planarize(&mesh, &options);
        let r = &res.report;
        assert!(!r.converged);
        assert!(
            r.message.as_deref().unwrap_or("").contains("impossible"),
            "{r:?}"
        );
        assert!(r.output_planarity.max.is_finite() && r.max_displacement.is_finite());
        // `converged` is false exactly because a face stays above the tolerance, and the
        // reported planarity is that of the returned positions.
        let measured = max_planarity(&mesh, &res.positions);
        assert!(measured > TOL, "{measured}");
        assert_eq!(r.output_planarity.max, measured);
        for &v in &face {
            assert_eq!(res.positions[v], mesh.positions[v]);
        }
        // Every other face is planar: the impossibility stays local.
        let mut buf = Vec::new();
        for f in (0..mesh.num_faces()).filter(|&f| f != frozen) {
            buf.clear();
            buf.extend(mesh.face(f).iter().map(|&v| res.positions[v]));
            assert!(
                polyaffine::quality::polygon_planarity(&buf) <= TOL,
                "face {f} (frozen {frozen})"
            );
        }
    }
}

#[test]
fn second_solve_refactors_and_matches_a_fresh_planarizer() {
    let mesh = hex_paraboloid(5, 6);
    let mut p = Planarizer::new(&mesh, &PlanarizeOptions::default()).unwrap();
    let first = p.solve(&mesh.positions, None).unwrap();
    assert!(first.report.converged);
    let n1 = p.numeric_factorizations();
    // A new pose ("after a drag"): bend the planarized mesh and planarize again.
    let moved: Vec<Vec3> = first
        .positions
        .iter()
        .map(|q| q + Vec3::new(0.0, 0.0, 0.3 * q.x * q.y))
        .collect();
    let second = p.solve(&moved, None).unwrap();
    assert!(second.report.converged, "{:?}", second.report);
    assert!(max_planarity(&mesh, &second.positions) <= TOL);
    assert!(p.numeric_factorizations() > n1);
    // Nothing of the first solve (multipliers, penalty, planes) leaks into the second: a
    // fresh planarizer gives the same result.
    let fresh = Planarizer::new(&mesh, &PlanarizeOptions::default())
        .unwrap()
        .solve(&moved, None)
        .unwrap();
    assert_eq!(fresh.report.iterations, second.report.iterations);
    for (a, b) in fresh.positions.iter().zip(&second.positions) {
        assert!((a - b).norm() <= 1e-12, "{a:?} vs {b:?}");
    }
}

#[test]
fn fairness_term_works_and_reaches_tolerance() {
    let mesh = hex_paraboloid(6, 6);
    let options = PlanarizeOptions {
        fairness: 1.0,
        ..Default::default()
    };
    let res = planarize(&mesh, &options);
    assert!(res.report.converged, "{:?}", res.report);
    // Measured here, not taken from the report.
    assert!(max_planarity(&mesh, &res.positions) <= TOL);
    assert!(max_planarity(&mesh, &mesh.positions) > 0.5);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let mesh = translational(3, 3);
    for options in [
        PlanarizeOptions {
            tolerance: 0.0,
            ..Default::default()
        },
        PlanarizeOptions {
            closeness: f64::NAN,
            ..Default::default()
        },
        PlanarizeOptions {
            fairness: -1.0,
            ..Default::default()
        },
        PlanarizeOptions {
            fixed: vec![999],
            ..Default::default()
        },
    ] {
        assert!(Planarizer::new(&mesh, &options).is_err());
    }
    // Wrong number of positions or targets, NaN positions.
    let mut p = Planarizer::new(&mesh, &PlanarizeOptions::default()).unwrap();
    assert!(p.solve(&mesh.positions[1..], None).is_err());
    let mut bad = mesh.positions.clone();
    bad[3].x = f64::NAN;
    assert!(p.solve(&bad, None).is_err());
    assert!(p.solve(&mesh.positions, Some(&[Vec3::zeros()])).is_err());
    // A collinear quad has no plane; a repeated vertex is not a polygon.
    let line = PolyMesh::from_faces(
        (0..4).map(|i| Vec3::new(i as f64, 0.0, 0.0)).collect(),
        &[vec![0, 1, 2, 3]],
    )
    .unwrap();
    assert!(Planarizer::new(&line, &PlanarizeOptions::default()).is_err());
    let rep = PolyMesh::from_faces(
        vec![Vec3::zeros(), Vec3::x(), Vec3::y(), Vec3::z()],
        &[vec![0, 1, 2, 1]],
    )
    .unwrap();
    assert!(Planarizer::new(&rep, &PlanarizeOptions::default()).is_err());
    // Three faces on one edge.
    let nm = PolyMesh::from_faces(
        vec![Vec3::zeros(), Vec3::x(), Vec3::y(), Vec3::z(), -Vec3::y()],
        &[vec![0, 1, 2], vec![0, 1, 3], vec![0, 1, 4]],
    )
    .unwrap();
    assert!(Planarizer::new(&nm, &PlanarizeOptions::default()).is_err());
    assert!(!diagnose(&nm).planarizable);
}

#[test]
fn diagnose_reports_distance_from_planar() {
    let mesh = hex_paraboloid(4, 4);
    let d = diagnose(&mesh);
    assert!(d.planarizable);
    assert_eq!(d.non_planar_faces, mesh.num_faces());
    assert!(d.planarity.max > 0.5);
    let flat = diagnose(&translational(4, 4));
    assert_eq!(flat.non_planar_faces, 0);
}

/// Relative first-order optimality residual of `x` for min ½ w_c Σ|x − x₀|² + ½ w_f Σ|L(x −
/// x₀)|² over the planar meshes, computed independently of the solver: the least-squares
/// multipliers μ of min ‖g − G μ‖, with g the objective gradient on the free vertices and G
/// spanning the constraint normals at the (planar) result. A face with unit normal n and
/// vertices x_i lies in a plane iff n·x_i = d for all i; eliminating (n, d) leaves the
/// multiplier vectors orthogonal to 1 and to the in-plane coordinates (u_i, v_i), and the
/// force on vertex i is μ_i n. Returns ‖g − G μ‖ / ‖g‖, the unexplained fraction of the
/// displacement force (0 at a KKT point).
fn stationarity_residual(
    mesh: &PolyMesh,
    x0: &[Vec3],
    x: &[Vec3],
    options: &PlanarizeOptions,
) -> f64 {
    use nalgebra::{DMatrix, DVector};
    let nv = mesh.num_vertices();
    let fixed: std::collections::HashSet<usize> = options.fixed.iter().copied().collect();
    let mut row = vec![usize::MAX; nv];
    let mut nrows = 0;
    for (v, r) in row.iter_mut().enumerate() {
        if !fixed.contains(&v) && mesh.faces().iter().any(|f| f.contains(&v)) {
            *r = nrows;
            nrows += 1;
        }
    }
    // Objective gradient: closeness, plus the uniform Laplacian of the displacement over
    // interior vertices (LᵀL d).
    let d: Vec<Vec3> = x.iter().zip(x0).map(|(a, b)| a - b).collect();
    let mut g = vec![Vec3::zeros(); nv];
    for v in 0..nv {
        g[v] = d[v] * options.closeness;
    }
    if options.fairness > 0.0 {
        let mut nb: Vec<std::collections::BTreeSet<usize>> = vec![Default::default(); nv];
        let mut edge_faces: std::collections::HashMap<(usize, usize), usize> = Default::default();
        for f in mesh.faces().iter() {
            for k in 0..f.len() {
                let (a, b) = (f[k], f[(k + 1) % f.len()]);
                nb[a].insert(b);
                nb[b].insert(a);
                *edge_faces.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        let mut boundary = vec![false; nv];
        for (&(a, b), &c) in &edge_faces {
            if c == 1 {
                boundary[a] = true;
                boundary[b] = true;
            }
        }
        for v in 0..nv {
            if boundary[v] || nb[v].is_empty() {
                continue;
            }
            let w = 1.0 / nb[v].len() as f64;
            let lv = d[v] - nb[v].iter().map(|&u| d[u]).sum::<Vec3>() * w;
            g[v] += lv * options.fairness;
            for &u in &nb[v] {
                g[u] -= lv * (options.fairness * w);
            }
        }
    }
    let mut columns: Vec<DVector<f64>> = Vec::new();
    for face in mesh.faces().iter().filter(|f| f.len() >= 4) {
        let k = face.len();
        let m = face.iter().map(|&v| x[v]).sum::<Vec3>() / k as f64;
        let mut scatter = nalgebra::Matrix3::zeros();
        for &v in face {
            scatter += (x[v] - m) * (x[v] - m).transpose();
        }
        let eig = scatter.symmetric_eigen();
        let i = eig.eigenvalues.imin();
        let n: Vec3 = eig.eigenvectors.column(i).into();
        let (t1, t2) = (
            eig.eigenvectors.column((i + 1) % 3).into_owned(),
            eig.eigenvectors.column((i + 2) % 3).into_owned(),
        );
        let a = DMatrix::from_fn(k, 3, |r, c| match c {
            0 => 1.0,
            1 => t1.dot(&(x[face[r]] - m)),
            _ => t2.dot(&(x[face[r]] - m)),
        });
        // Projector onto the complement of span{1, u, v}: its columns generate the
        // admissible multiplier vectors of this face.
        let ata_inv = (a.transpose() * &a).try_inverse().unwrap();
        let p = DMatrix::identity(k, k) - &a * ata_inv * a.transpose();
        for c in 0..k {
            let mut col = DVector::zeros(3 * nrows);
            for (r, &v) in face.iter().enumerate() {
                if row[v] != usize::MAX {
                    for j in 0..3 {
                        col[3 * row[v] + j] = p[(r, c)] * n[j];
                    }
                }
            }
            columns.push(col);
        }
    }
    // The residual of the least-squares fit is the part of g outside range(G): project
    // g onto the left singular vectors of the numerically non-zero singular values.
    let gmat = faer::Mat::<f64>::from_fn(3 * nrows, columns.len(), |r, c| columns[c][r]);
    let mut rhs = vec![0.0; 3 * nrows];
    for v in 0..nv {
        if row[v] != usize::MAX {
            for j in 0..3 {
                rhs[3 * row[v] + j] = g[v][j];
            }
        }
    }
    let svd = gmat.thin_svd().unwrap();
    let (u, sigma) = (svd.U(), svd.S().column_vector());
    let smax = (0..sigma.nrows()).fold(0.0f64, |a, i| a.max(sigma[i]));
    let mut residual = rhs.clone();
    for k in 0..sigma.nrows() {
        if sigma[k] > 1e-10 * smax {
            let c: f64 = (0..rhs.len()).map(|r| u[(r, k)] * rhs[r]).sum();
            for (r, value) in residual.iter_mut().enumerate() {
                *value -= c * u[(r, k)];
            }
        }
    }
    let norm = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>().sqrt();
    norm(&residual) / norm(&rhs)
}

fn data_mesh(name: &str) -> PolyMesh {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    polyaffine::io::read_mesh(&dir.join(name)).unwrap().mesh
}

/// Planarizes and checks first-order optimality independently (see
/// `stationarity_residual`).
fn assert_kkt_point(name: &str, mesh: &PolyMesh, options: &PlanarizeOptions) {
    let res = planarize(mesh, options);
    assert!(res.report.converged, "{name}: {:?}", res.report);
    let r = stationarity_residual(mesh, &mesh.positions, &res.positions, options);
    let reported = res.report.stationarity_residual.unwrap();
    eprintln!("{name}: stationarity residual {r:.3e} (reported {reported:.3e})");
    assert!(r <= 1e-6, "{name}: stationarity residual {r:.3e}");
    // The optimality phase stops on the residual it reports (1e-7, planarize/mod.rs); on
    // quadmesh.obj the step's own residual (planes as unknowns) stopped it at 3.5e-7.
    assert!(reported <= 1e-7, "{name}: reported {reported:.3e}");
    // The reported residual (the solver's own fit, sparse normal equations with planes
    // eliminated) is the same quantity as the independent dense fit: within 1 %. Below
    // 1e-10 both are round-off (quadmesh_planar.obj ends at 3.6e-14 against 1.0e-13,
    // six_planarized.obj at 4.7e-12 against 1.3e-11, with exact Newton steps): there only
    // both being that small is asserted.
    assert!(
        (reported - r).abs() <= 0.01 * r || (r <= 1e-10 && reported <= 1e-10),
        "{name}: reported {reported:.3e} vs independent {r:.3e}"
    );
}

/// Issue 12 §1: planarize returns a KKT point of the least-movement problem, checked by an
/// independent multiplier fit, on a hexagon-dominant mesh, a quad mesh and a near-planar
/// quad mesh.
#[test]
fn result_is_a_kkt_point_of_least_movement() {
    let default = PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    };
    assert_kkt_point("hex_mesh.obj", &data_mesh("hex_mesh.obj"), &default);
    assert_kkt_point("quadmesh.obj", &data_mesh("quadmesh.obj"), &default);
    assert_kkt_point(
        "quadmesh_planar.obj",
        &data_mesh("quadmesh_planar.obj"),
        &default,
    );
}

/// A near-planar mesh (0.006 %) whose least-movement result moves by only 1e-5 of the
/// diagonal: near the solution the decrease of E per Newton step falls below the rounding
/// noise of E, so only a line search that looks past round-off (the optimality phase's
/// Lagrangian merit and its noise rule) reaches the 1e-6 target (with a plain E comparison
/// the reported residual was 1.9e-6, `bench planarize --least-movement` on main 994a370).
#[test]
fn tiny_movement_result_is_a_kkt_point() {
    let options = PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    };
    assert_kkt_point(
        "six_planarized.obj",
        &data_mesh("six_planarized.obj"),
        &options,
    );
}

/// Issue 12 §1 on a mixed 4/6/8 mesh whose hexagons and octagons have collinear runs of
/// vertices (weakly constrained directions, strongly indefinite Lagrangian Hessian).
#[test]
fn mixed_mesh_result_is_a_kkt_point() {
    let options = PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    };
    assert_kkt_point("mixed_468", &mixed_468(9, 7), &options);
}

/// Sum over interior vertices of |(L d)_v|² (uniform Laplacian of the displacement).
fn second_differences(mesh: &PolyMesh, d: &[Vec3]) -> f64 {
    let nv = mesh.num_vertices();
    let mut nb: Vec<std::collections::BTreeSet<usize>> = vec![Default::default(); nv];
    let mut edge_count: std::collections::HashMap<(usize, usize), usize> = Default::default();
    for f in mesh.faces().iter() {
        for k in 0..f.len() {
            let (a, b) = (f[k], f[(k + 1) % f.len()]);
            nb[a].insert(b);
            nb[b].insert(a);
            *edge_count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let mut boundary = vec![false; nv];
    for (&(a, b), &c) in &edge_count {
        if c == 1 {
            boundary[a] = true;
            boundary[b] = true;
        }
    }
    (0..nv)
        .filter(|&v| !boundary[v] && !nb[v].is_empty())
        .map(|v| {
            let mean = nb[v].iter().map(|&u| d[u]).sum::<Vec3>() / nb[v].len() as f64;
            (d[v] - mean).norm_squared()
        })
        .sum()
}

/// Issue 12 §8: the fairness term makes the correction smoother (smaller second
/// differences of the displacement) than closeness alone.
#[test]
fn fairness_gives_a_smoother_correction() {
    let mesh = hex_paraboloid(6, 6);
    let displacement = |options: &PlanarizeOptions| {
        let res = planarize(&mesh, options);
        assert!(res.report.converged, "{:?}", res.report);
        let d: Vec<Vec3> = res
            .positions
            .iter()
            .zip(&mesh.positions)
            .map(|(a, b)| a - b)
            .collect();
        second_differences(&mesh, &d)
    };
    let plain = displacement(&PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    });
    let fair = displacement(&PlanarizeOptions {
        fairness: 1.0,
        least_movement: true,
        ..Default::default()
    });
    eprintln!("second differences: without fairness {plain:.4e}, with {fair:.4e}");
    assert!(fair < 0.9 * plain, "{fair:.4e} vs {plain:.4e}");
}

/// Σ|d|² / diag² of a planarize result.
fn movement(mesh: &PolyMesh, options: &PlanarizeOptions) -> f64 {
    let res = planarize(mesh, options);
    assert!(res.report.converged, "{:?}", res.report);
    assert!(max_planarity(mesh, &res.positions) <= TOL);
    let diag = bounding_box_diagonal(&mesh.positions);
    res.positions
        .iter()
        .zip(&mesh.positions)
        .map(|(a, b)| (a - b).norm_squared())
        .sum::<f64>()
        / (diag * diag)
}

/// Issue 12 §1 and docs/planarize.md: the optimality phase keeps a step only if the movement
/// decreases, so it never ends farther from the input than the default (snap) result; on
/// hex_mesh.obj the docs quote Σ|d|² 1.41e-2 → 8.66e-3 (units of the squared diagonal).
#[test]
fn least_movement_moves_less_than_the_default() {
    let least = PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    };
    let mut quads = translational(9, 9);
    let mut rng = Lcg(3);
    for p in &mut quads.positions {
        p.z += 0.05 * rng.next();
    }
    for (name, mesh) in [
        ("quads", quads),
        ("hexagons", hex_paraboloid(6, 7)),
        ("mixed 4/6/8", mixed_468(9, 6)),
        ("hex_mesh.obj", data_mesh("hex_mesh.obj")),
    ] {
        let snap = movement(&mesh, &PlanarizeOptions::default());
        let opt = movement(&mesh, &least);
        eprintln!("{name}: Σ|d|² default {snap:.4e}, least movement {opt:.4e}");
        assert!(opt <= snap * (1.0 + 1e-12), "{name}: {opt:e} vs {snap:e}");
        if name == "hex_mesh.obj" {
            assert!((snap - 1.41e-2).abs() <= 0.01e-2, "{snap:e}");
            assert!((opt - 8.66e-3).abs() <= 0.01e-3, "{opt:e}");
        }
    }
}

/// Issue 12 §6: a run that stops names its reason, and blames fixed vertices only when there
/// are some. Here the iteration limit stops it, with and without fixed vertices.
#[test]
fn an_unconverged_run_names_the_iteration_limit_and_blames_no_vertex() {
    let mesh = hex_paraboloid(6, 6);
    for fixed in [vec![], vec![0, 1]] {
        let options = PlanarizeOptions {
            max_iterations: 1,
            fixed: fixed.clone(),
            ..Default::default()
        };
        let res = planarize(&mesh, &options);
        let r = &res.report;
        assert!(!r.converged, "{r:?}");
        assert!(max_planarity(&mesh, &res.positions) > TOL);
        let m = r.message.as_deref().unwrap_or("");
        assert!(
            m.contains("within 1 iterations") && m.contains("--max-iters"),
            "{m}"
        );
        assert!(!m.contains("fixed"), "fixed {fixed:?}: {m}");
    }
}

/// docs/planarize.md: without the optimality phase, the snap result on hex_mesh.obj leaves
/// about half of the displacement force unexplained by the constraints (not a KKT point),
/// which the default report's `stationarity_residual` says. It also shows that the
/// independent check above can fail.
#[test]
fn default_result_on_hex_mesh_is_not_first_order_optimal() {
    let mesh = data_mesh("hex_mesh.obj");
    let options = PlanarizeOptions::default();
    let res = planarize(&mesh, &options);
    assert!(res.report.converged);
    let r = stationarity_residual(&mesh, &mesh.positions, &res.positions, &options);
    let reported = res.report.stationarity_residual.unwrap();
    eprintln!("hex_mesh.obj default: independent {r:.3}, reported {reported:.3}");
    assert!((0.3..0.7).contains(&r), "{r}");
    assert!((reported - r).abs() <= 0.01 * r, "{reported} vs {r}");
}
