//! Planarizer tests on small meshes built here (no files from ../shared).

use polyaffine::Vec3;
use polyaffine::mesh::PolyMesh;
use polyaffine::planarize::{PlanarityStats, PlanarizeOptions, Planarizer, diagnose};
use polyaffine::quality::bounding_box_diagonal;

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
    PlanarityStats::of_positions(mesh.faces(), positions).max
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
    let res = planarize(&mesh, &PlanarizeOptions::default());
    let diag = bounding_box_diagonal(&mesh.positions);
    for (a, b) in res.positions.iter().zip(&mesh.positions) {
        assert!((a - b).norm() <= 1e-12 * diag);
    }
    assert!(res.report.converged);
    assert_eq!(res.report.iterations, 0);
}

#[test]
fn noisy_planar_mesh_is_restored_with_small_displacement() {
    let mut mesh = translational(12, 10);
    let diag = bounding_box_diagonal(&mesh.positions);
    let mut rng = Lcg(7);
    for p in &mut mesh.positions {
        *p += rng.vec() * (1e-3 * diag / 3f64.sqrt());
    }
    assert!(max_planarity(&mesh, &mesh.positions) > 1e-2);
    let res = planarize(&mesh, &PlanarizeOptions::default());
    let r = &res.report;
    assert!(r.converged, "{r:?}");
    assert!(max_planarity(&mesh, &res.positions) <= TOL);
    // Projecting onto the nearest planar mesh moves vertices by about the noise, not more.
    assert!(r.max_displacement <= 2e-3, "{r:?}");
    assert!(r.max_displacement > 0.0 && r.mean_displacement < 1e-3);
    assert!(r.iterations <= 20, "{r:?}");
}

#[test]
fn quads_hexagons_and_mixed_meshes_reach_tolerance() {
    let mut quads = translational(9, 9);
    let mut rng = Lcg(3);
    for p in &mut quads.positions {
        p.z += 0.05 * rng.next();
    }
    for (name, mesh) in [
        ("quads", quads),
        ("hexagons", hex_paraboloid(6, 7)),
        ("mixed 4/6/8", mixed_468(9, 6)),
    ] {
        let degrees: std::collections::BTreeSet<usize> =
            mesh.faces().iter().map(|f| f.len()).collect();
        assert!(
            max_planarity(&mesh, &mesh.positions) > 0.5,
            "{name} starts non-planar"
        );
        let res = planarize(&mesh, &PlanarizeOptions::default());
        assert!(res.report.converged, "{name}: {:?}", res.report);
        assert!(max_planarity(&mesh, &res.positions) <= TOL, "{name}");
        eprintln!("{name} {degrees:?}: {:?}", res.report);
    }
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
fn second_solve_reuses_the_symbolic_analysis() {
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
