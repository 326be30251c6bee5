//! Shape space (issue 5): null basis, App. B dimensions, modes, navigation. Generated meshes
//! only (no /work/shared).

use polyaffine::generate::{PlanarHexParams, TorusParams, TranslationalParams};
use polyaffine::quality::{face_planarity, polygon_planarity};
use polyaffine::shape_space::{
    EigenSolver, EnergyMix, ShapeSpace, ShapeSpaceOptions, TrivialFilter,
};
use polyaffine::{PolyMesh, Vec3};

fn grid(nx: usize, ny: usize) -> PolyMesh {
    TranslationalParams {
        nx,
        ny,
        ..Default::default()
    }
    .build()
    .unwrap()
}

fn max_planarity(mesh: &PolyMesh, positions: Vec<Vec3>) -> f64 {
    let m = mesh.with_positions(positions).unwrap();
    face_planarity(&m).into_iter().fold(0.0, f64::max)
}

fn c_norm(space: &ShapeSpace) -> f64 {
    // ‖C‖₂ estimate (power iteration on CᵀC) for relative residuals.
    let c = space.constraints();
    let n = c.num_cols;
    let mut x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    let mut s = 0.0;
    for _ in 0..50 {
        let nrm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        x.iter_mut().for_each(|v| *v /= nrm);
        let mut y = vec![0.0; n];
        for i in 0..c.num_rows() {
            let d: f64 = c.row(i).map(|(j, v)| v * x[j]).sum();
            for (j, v) in c.row(i) {
                y[j] += v * d;
            }
        }
        s = y.iter().map(|v| v * v).sum::<f64>().sqrt();
        x = y;
    }
    s.sqrt()
}

/// The whole spectrum of C by a dense SVD (an independent method: no block iteration, no
/// shift), ascending.
fn dense_spectrum(space: &ShapeSpace) -> Vec<f64> {
    let c = space.constraints();
    let (m, n) = (c.num_rows(), c.num_cols);
    let mut a = faer::Mat::<f64>::zeros(m.max(n), n);
    for i in 0..m {
        for (j, v) in c.row(i) {
            a[(i, j)] += v;
        }
    }
    let mut s = a.singular_values().unwrap();
    s.sort_by(|a, b| a.total_cmp(b));
    s
}

/// Checks the reported split against the dense spectrum; returns the dimension and the
/// dense ratio across the split.
fn check_against_dense(space: &ShapeSpace) -> (usize, f64) {
    let r = space.report();
    let s = dense_spectrum(space);
    let k = r.dimension;
    let below = s.iter().filter(|&&x| x <= r.tolerance).count();
    assert_eq!(below, k, "dense count below the reported threshold: {r:?}");
    // The reported first dropped value is the Ritz value of a converged block: an upper
    // bound of the dense value at the split (Courant–Fischer), within the iteration's
    // convergence test (1e-3 relative change per step).
    let hi = r.sigma_dropped_min.unwrap();
    assert!(
        hi >= s[k] * (1.0 - 1e-12) && hi <= s[k] * (1.0 + 1e-3),
        "{hi} vs dense {}",
        s[k]
    );
    assert!(r.sigma_kept_max <= s[k - 1].max(1e-12), "{r:?}");
    (k, s[k] / s[k - 1].max(1e-12))
}

#[test]
fn translational_grid_has_m_plus_n_plus_one_dimensions() {
    for (m, n) in [(3, 4), (6, 5), (10, 10)] {
        let mesh = grid(m, n);
        let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
        let r = space.report();
        assert_eq!(r.dimension, m + n + 1, "{m}x{n}: {r:?}");
        assert_eq!(r.appendix_b_bound, (m + n + 1) as i64);
        assert_eq!(r.dependent_constraints, 0);
        // A clear numerical gap between the null space and the rest.
        assert!(r.sigma_kept_max < 1e-12, "{r:?}");
        assert!(r.sigma_dropped_min.unwrap() > 1e-3, "{r:?}");
        // Every basis vector is of the form q_ij = a_i + b_j: its mixed second difference
        // vanishes.
        let row = m + 1;
        for i in 0..space.basis_dim() {
            let e = space.basis_vector(i).unwrap();
            for j in 0..n {
                for k in 0..m {
                    let v = k + j * row;
                    let d = e[v] - e[v + 1] - e[v + row] + e[v + row + 1];
                    assert!(d.abs() < 1e-12, "basis {i}: {d}");
                }
            }
        }
    }
}

#[test]
fn basis_vectors_are_orthonormal_and_compatible() {
    let meshes = [
        grid(8, 7),
        PlanarHexParams {
            nx: 6,
            ny: 5,
            ..Default::default()
        }
        .build()
        .unwrap(),
    ];
    for mesh in &meshes {
        let space = ShapeSpace::new(mesh, &ShapeSpaceOptions::default()).unwrap();
        let cn = c_norm(&space);
        assert!(cn > 0.1);
        let k = space.basis_dim();
        let basis: Vec<Vec<f64>> = (0..k).map(|i| space.basis_vector(i).unwrap()).collect();
        for i in 0..k {
            let res = space.constraints().residual_norm(&basis[i]);
            assert!(res <= 1e-12 * cn, "basis {i}: ‖Ce‖ = {res}");
            for j in 0..=i {
                let d: f64 = basis[i].iter().zip(&basis[j]).map(|(a, b)| a * b).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((d - want).abs() < 1e-10);
            }
        }
    }
}

#[test]
fn planar_hexagons_report_appendix_b_dimension() {
    let mesh = PlanarHexParams {
        nx: 6,
        ny: 5,
        ..Default::default()
    }
    .build()
    .unwrap();
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let r = space.report();
    // App. B: 3|F| + |V| − |H| = V − 3F for pure hexagons, V = 2(F + nx + ny): negative
    // here, "an even more strict null space". The affine maps (4 per coordinate: x, y, z, 1)
    // are always there and, on this generic convex surface, nothing else.
    let (nx, ny) = (6i64, 5i64);
    assert_eq!(r.appendix_b_bound, 2 * (nx + ny) - nx * ny);
    assert_eq!(r.dimension, 4, "{r:?}");
    assert!(r.dimension_exact && r.gap.unwrap() >= 1e3, "{r:?}");
    // Dependent rows from the dense rank: rows − (V − nullity).
    let s = dense_spectrum(&space);
    let nullity = s.iter().filter(|&&x| x < 1e-10).count();
    assert_eq!(nullity, 4);
    let rank = mesh.num_vertices() - nullity;
    assert_eq!(r.constraint_rows, 90);
    assert_eq!(r.dependent_constraints, (r.constraint_rows - rank) as i64);
    assert_eq!(r.dependent_constraints, 12);
    check_against_dense(&space);
}

#[test]
fn closed_torus_reports_dimension_and_dependence() {
    // A closed torus of revolution with planar trapezoids, App. B count 0. Its null space has
    // segments + minor_segments − 1 dimensions (the fields b_j + r_j·a_i; see the
    // octagonal-torus test below for why), checked here by a dense SVD (independent of the
    // block iteration).
    for (segments, minor_segments, want) in [(32, 16, 47), (24, 17, 40)] {
        let mesh = TorusParams {
            segments,
            minor_segments,
            ..Default::default()
        }
        .build()
        .unwrap();
        let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
        let r = space.report();
        assert_eq!(r.appendix_b_bound, 0);
        assert_eq!(r.dimension, want, "{r:?}");
        assert!(r.dimension_exact && r.gap.unwrap() >= 1e3, "{r:?}");
        let (k, dense_gap) = check_against_dense(&space);
        assert_eq!(k, want);
        assert!(dense_gap >= 1e3);
        // One row per quad and V = F: rank V − k, so k rows are dependent.
        assert_eq!(r.constraint_rows, mesh.num_vertices());
        assert_eq!(r.dependent_constraints, want as i64);
    }
}

/// Issue 12 §4, "octtorus → 40": a closed torus of revolution whose tube profile is a
/// regular octagon (`generate torus --segments 33 --minor-segments 8`: 264 planar
/// isosceles trapezoids, V = F = 264, no boundary, App. B count 3|F| + |V| − |H| = 0).
///
/// Why S + m − 1 (S = 33 angular segments, m = 8 profile vertices): vertex (i, j) sits at
/// radius r_j, and the unique affine dependency of face (i, j) is
/// r_{j+1}(p_{i+1,j} − p_{i,j}) = r_j(p_{i+1,j+1} − p_{i,j+1}). Per coordinate, a
/// field x is compatible iff its angular differences satisfy
/// (x_{i+1,j} − x_{i,j}) / r_j = c_i for every ring j, i.e. x_{i,j} = b_j + r_j a_i: m values
/// b_j and S values a_i, less the one combination a_i = 1, b_j = −r_j that gives zero. The
/// test checks both halves: those S + m fields are compatible and span exactly the reported
/// basis, and a dense SVD finds the same 40 zeros. Default options must find 40 at a gap,
/// call it exact, and count the 40 dependent rows (one row per quad, rank V − 40).
#[test]
fn octagonal_torus_has_segments_plus_minor_segments_minus_one_dimensions() {
    let (segments, minor_segments) = (33, 8);
    let want = segments + minor_segments - 1;
    assert_eq!(want, 40);
    let mesh = TorusParams {
        segments,
        minor_segments,
        ..Default::default()
    }
    .build()
    .unwrap();
    let (v, f) = (mesh.num_vertices(), mesh.num_faces());
    let halfedges: usize = mesh.faces().iter().map(|face| face.len()).sum();
    assert_eq!((v, f, halfedges), (264, 264, 4 * 264));
    let count = 3 * f as i64 + v as i64 - halfedges as i64;
    assert_eq!(count, 0);

    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let r = space.report();
    assert_eq!(r.appendix_b_bound, count);
    assert_eq!(r.rank_rule, "gap");
    assert_eq!(r.dimension, want, "{r:?}");
    assert!(r.dimension_exact && r.gap.unwrap() >= 1e3, "{r:?}");
    assert_eq!(r.constraint_rows, v);
    // Dependent rows from the dense rank (not from the reported dimension): rows − rank.
    let s = dense_spectrum(&space);
    let zeros = s.iter().filter(|&&x| x < 1e-10).count();
    assert_eq!(zeros, want);
    assert_eq!(
        r.dependent_constraints,
        (r.constraint_rows - (v - zeros)) as i64
    );
    let (k, dense_gap) = check_against_dense(&space);
    assert_eq!(k, want);
    assert!(dense_gap >= 1e3, "{dense_gap}");

    // The fields b_j (indicator of ring j) and r_j·a_i (radius on angular column i),
    // found from the positions, not from the generator's numbering.
    let p = &mesh.positions;
    let radius: Vec<f64> = p.iter().map(|q| q.x.hypot(q.y)).collect();
    let column = |q: &Vec3| {
        let t = q.y.atan2(q.x).rem_euclid(std::f64::consts::TAU);
        (t / std::f64::consts::TAU * segments as f64).round() as usize % segments
    };
    let profile = TorusParams {
        segments,
        minor_segments,
        ..Default::default()
    }
    .profile();
    let ring = |q: &Vec3, r: f64| {
        (0..minor_segments)
            .find(|&j| (profile[j].0 - r).abs() < 1e-9 && (profile[j].1 - q.z).abs() < 1e-9)
            .unwrap()
    };
    let mut fields = vec![vec![0.0; v]; segments + minor_segments];
    for (u, q) in p.iter().enumerate() {
        fields[column(q)][u] = radius[u];
        fields[segments + ring(q, radius[u])][u] = 1.0;
    }
    let basis: Vec<Vec<f64>> = (0..space.basis_dim())
        .map(|i| space.basis_vector(i).unwrap())
        .collect();
    let mut a = faer::Mat::<f64>::zeros(v, fields.len());
    for (c, x) in fields.iter().enumerate() {
        let norm = x.iter().map(|t| t * t).sum::<f64>().sqrt();
        // Compatible: C x = 0 …
        let res = space.constraints().residual_norm(x);
        assert!(res <= 1e-12 * norm, "field {c}: ‖Cx‖ = {res}");
        // … and inside the reported basis.
        let mut rest = x.clone();
        for e in &basis {
            let d: f64 = e.iter().zip(x).map(|(a, b)| a * b).sum();
            rest.iter_mut().zip(e).for_each(|(t, e)| *t -= d * e);
        }
        let out = rest.iter().map(|t| t * t).sum::<f64>().sqrt();
        assert!(out <= 1e-9 * norm, "field {c}: {out} outside the basis");
        for (u, t) in x.iter().enumerate() {
            a[(u, c)] = *t;
        }
    }
    // The fields span S + m − 1 dimensions: the whole reported space.
    let sv = a.singular_values().unwrap();
    let rank = sv.iter().filter(|&&x| x > 1e-9 * sv[0]).count();
    assert_eq!(rank, want);

    // A fixed threshold inside the continuum above the gap gives another count, and the
    // report must not call it exact (so the assertions above would fail with one).
    // (The spectrum comes in pairs; the threshold goes between two distinct values.)
    let j = (want + 1..s.len() - 1)
        .find(|&j| s[j + 1] > 1.01 * s[j])
        .unwrap();
    let tol = (s[j] * s[j + 1]).sqrt();
    let fixed = ShapeSpace::new(
        &mesh,
        &ShapeSpaceOptions {
            tol: Some(tol),
            ..Default::default()
        },
    )
    .unwrap();
    let rf = fixed.report();
    assert_eq!(rf.rank_rule, "tolerance");
    assert_eq!(rf.dimension, j + 1, "{rf:?}");
    assert!(rf.dimension > want);
    assert!(!rf.dimension_exact && rf.gap.unwrap() < 1e3, "{rf:?}");
}

/// Issue 12 §4, "a hexagon mesh → 32": a generated strip of planar hexagons (1 × 30 and
/// 30 × 1) has the App. B count 3|F| + |V| − |H| = V − 3F = 122 − 90 = 32, counted here
/// from the mesh, and its 90 rows are independent (the dense SVD of C has 90 non-zero
/// singular values), so its exact dimension is 32. Default options must find 32 at a gap
/// and call it exact.
#[test]
fn hexagon_strip_has_its_appendix_b_dimension_32_at_a_gap() {
    for (nx, ny) in [(1, 30), (30, 1)] {
        let mesh = PlanarHexParams {
            nx,
            ny,
            ..Default::default()
        }
        .build()
        .unwrap();
        let (v, f) = (mesh.num_vertices(), mesh.num_faces());
        let halfedges: usize = mesh.faces().iter().map(|face| face.len()).sum();
        assert_eq!((v, f, halfedges), (122, 30, 180));
        let count = 3 * f as i64 + v as i64 - halfedges as i64;
        assert_eq!(count, 32);
        let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
        let r = space.report();
        assert_eq!(r.appendix_b_bound, count);
        assert_eq!(r.rank_rule, "gap");
        assert_eq!(r.dimension, 32, "{nx}x{ny}: {r:?}");
        assert!(r.dimension_exact && r.gap.unwrap() >= 1e3, "{r:?}");
        assert_eq!(r.dependent_constraints, 0, "{r:?}");
        // Independently: the dense spectrum has 32 zeros and 90 non-zero singular values.
        let s = dense_spectrum(&space);
        let zeros = s.iter().filter(|&&x| x < 1e-10).count();
        assert_eq!(zeros, 32, "{nx}x{ny}");
        assert_eq!(s.len() - zeros, r.constraint_rows);
        let (k, dense_gap) = check_against_dense(&space);
        assert_eq!(k, 32);
        assert!(dense_gap >= 1e3);
    }
}

fn test_mesh(name: &str) -> PolyMesh {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    polyaffine::io::read_mesh(&path).unwrap().mesh
}

#[test]
fn near_planar_real_mesh_has_its_appendix_b_dimension_at_a_clear_gap() {
    // six_planarized.obj (0.006 % planar): the App. B count is χ + |B|/2 = 64, the rows are
    // independent, and the spectrum jumps from round-off to 2.2e-4. (The old
    // planarity-tied threshold 2ρ sat inside the continuum above the gap: 71 on six.off.)
    let mesh = test_mesh("six_planarized.obj");
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let r = space.report();
    assert_eq!(r.rank_rule, "gap");
    assert_eq!(r.appendix_b_bound, 64);
    assert_eq!(r.dimension, 64, "{r:?}");
    assert_eq!(r.dependent_constraints, 0, "{r:?}");
    assert!(r.dimension_exact);
    assert!(r.gap.unwrap() >= 1e3, "{r:?}");
    assert_eq!(r.sigma_below_gap.len(), 3);
    assert_eq!(r.sigma_above_gap.len(), 3);
    assert_eq!(r.sigma_above_gap[0], r.sigma_dropped_min.unwrap());
    // Ascending, and the kept side ends at sigma_kept_max.
    let both: Vec<f64> = r
        .sigma_below_gap
        .iter()
        .chain(&r.sigma_above_gap)
        .copied()
        .collect();
    assert!(both.windows(2).all(|w| w[0] <= w[1]), "{both:?}");
    assert_eq!(r.sigma_below_gap[2], r.sigma_kept_max);
    let (k, dense_gap) = check_against_dense(&space);
    assert_eq!(k, 64);
    assert!(dense_gap >= 1e3);
    // The dense spectrum's own largest ratio below 1e-2 is at the same place.
    let sd = dense_spectrum(&space);
    let ratio = |i: usize| sd[i] / sd[i - 1].max(1e-12);
    let best = (1..sd.len())
        .take_while(|&i| sd[i - 1] <= 1e-2)
        .max_by(|&i, &j| ratio(i).total_cmp(&ratio(j)))
        .unwrap();
    assert_eq!(best, 64);
}

#[test]
fn a_threshold_inside_a_continuum_is_not_called_exact() {
    // With --tol inside the continuum above the gap (2.2e-4, 2.7e-4, 6.7e-4, …) the count
    // depends on the threshold, and the report must say it is not exact.
    let mesh = test_mesh("six_planarized.obj");
    let opts = ShapeSpaceOptions {
        tol: Some(5e-4),
        ..Default::default()
    };
    let space = ShapeSpace::new(&mesh, &opts).unwrap();
    let r = space.report();
    assert_eq!(r.rank_rule, "tolerance");
    assert_eq!(r.dimension, 66, "{r:?}");
    assert!(r.gap.unwrap() < 1e3, "{r:?}");
    assert!(!r.dimension_exact, "{r:?}");
    // Two directions more than the rows leave: rows − rank = 656 − (720 − 66).
    assert_eq!(r.dependent_constraints, 2);
}

#[test]
fn non_planar_hexagons_keep_only_the_directions_at_the_gap() {
    // hex_mesh.obj (4.9 % planar): only the translations are compatible to round-off; the
    // next singular value is 4.2e-4 and the affine maps sit near 1.8e-2, in a continuum.
    let mesh = test_mesh("hex_mesh.obj");
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let r = space.report();
    assert_eq!(r.dimension, 1, "{r:?}");
    assert!(r.dimension_exact);
    let (k, _) = check_against_dense(&space);
    assert_eq!(k, 1);
    let rank = mesh.num_vertices() - 1;
    assert_eq!(r.dependent_constraints, (r.constraint_rows - rank) as i64);
}

#[test]
fn rank_at_gap_picks_the_largest_ratio_in_the_window() {
    use polyaffine::shape_space::null_space::rank_at_gap;
    // Ratios between round-off values (below the floor) are not gaps.
    let s = [1e-17, 1e-15, 2e-15, 1e-5, 2e-5, 1e-1, 2e-1];
    assert_eq!(rank_at_gap(&s, 6, 1e-12, 1e-2).unwrap().0, 3);
    // A larger ratio further up is not taken when its kept side is above the ceiling.
    let s = [0.0, 1e-9, 1e-6, 5e-2, 1e5];
    assert_eq!(rank_at_gap(&s, 4, 1e-12, 1e-2).unwrap().0, 3);
    // Below the ceiling, the largest ratio wins even if it is not the first.
    let s = [0.0, 1e-9, 1e-8, 5e-3, 1e4];
    assert_eq!(rank_at_gap(&s, 4, 1e-12, 1e-2).unwrap().0, 4);
    // A continuum has only small ratios.
    let s = [0.0, 1.0e-4, 1.5e-4, 2.2e-4, 3.0e-4];
    let (_, r) = rank_at_gap(&s, 4, 1e-4, 1e-2).unwrap();
    assert!(r < 2.0);
    // All round-off: no split.
    assert!(rank_at_gap(&[0.0, 1e-16, 1e-15], 2, 1e-12, 1e-2).is_none());
}

/// six.off (local use only: no licence to copy it into the repository), default options:
/// `cargo test -p polyaffine --test shape_space -- --ignored`.
#[test]
#[ignore = "reads /work/shared/data/six.off, which CI does not have"]
fn six_off_has_64_dimensions() {
    let path = std::path::Path::new("/work/shared/data/six.off");
    let mesh = polyaffine::io::read_mesh(path).unwrap().mesh;
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let r = space.report();
    assert_eq!(r.dimension, 64, "{r:?}");
    assert_eq!(r.dependent_constraints, 0);
    assert!(r.dimension_exact && r.gap.unwrap() >= 1e3);
    check_against_dense(&space);
}

#[test]
fn explored_plane_stays_planar_far_from_the_origin() {
    let mesh = grid(10, 8);
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    assert!(space.modes().len() >= 2);
    for &(u, v) in &[
        (0.0, 0.0),
        (0.1, -0.05),
        (1.0, 1.0),
        (-3.0, 2.0),
        (10.0, -10.0),
    ] {
        let p = space.at((0, 1), u, v).unwrap();
        let worst = max_planarity(&mesh, p);
        assert!(worst < 1e-8, "({u}, {v}): planarity {worst} %");
    }
    // Arbitrary basis coordinates too.
    let k = space.basis_dim();
    let u: Vec<f64> = (0..3 * k).map(|i| ((i % 7) as f64 - 3.0) * 0.7).collect();
    let worst = max_planarity(&mesh, space.point(&u).unwrap());
    assert!(worst < 1e-8, "{worst}");
}

#[test]
fn hexagon_plane_stays_planar() {
    let mesh = PlanarHexParams {
        nx: 5,
        ny: 4,
        ..Default::default()
    }
    .build()
    .unwrap();
    // A pure hexagon mesh has few dimensions beyond the affine maps (App. B), so keep the
    // non-similarity affine maps as modes here.
    let opts = ShapeSpaceOptions {
        trivial: TrivialFilter::SIMILARITY,
        ..Default::default()
    };
    let space = ShapeSpace::new(&mesh, &opts).unwrap();
    assert!(space.modes().len() >= 2);
    for &(u, v) in &[(0.5, 0.5), (-4.0, 3.0)] {
        let p = space.at((0, 1), u, v).unwrap();
        let m = mesh.with_positions(p).unwrap();
        for f in 0..m.num_faces() {
            let pts: Vec<Vec3> = m.face_points(f).collect();
            assert!(polygon_planarity(&pts) < 1e-8);
        }
    }
}

fn check_modes(space: &ShapeSpace) {
    assert!(!space.modes().is_empty(), "no modes to check");
    let t = space.trivial_fields();
    let scale: f64 = space
        .report()
        .eigenvalues
        .iter()
        .fold(0.0f64, |a, b| a.max(b.abs()))
        .max(1e-300);
    let mut prev = f64::NEG_INFINITY;
    for (i, mode) in space.modes().iter().enumerate() {
        assert!(
            mode.eigenvalue >= -1e-9 * scale,
            "mode {i}: {}",
            mode.eigenvalue
        );
        assert!(mode.eigenvalue >= prev - 1e-9 * scale);
        prev = mode.eigenvalue;
        let d = &mode.displacement;
        let nrm = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        for j in 0..t.ncols() {
            let col = t.col(j);
            let dot: f64 = (0..d.len()).map(|r| d[r] * col[r]).sum();
            assert!(dot.abs() < 1e-9 * nrm, "mode {i} vs trivial {j}: {dot}");
        }
    }
}

#[test]
fn modes_are_orthogonal_to_trivial_modes_and_non_negative() {
    let mesh = grid(9, 7);
    for trivial in [
        TrivialFilter::AFFINE,
        TrivialFilter::SIMILARITY,
        TrivialFilter {
            translations: true,
            rotations: false,
            scale: false,
            affine: false,
        },
    ] {
        for energy in [
            EnergyMix::default(),
            EnergyMix {
                similarity: 1.0,
                dirichlet: 0.0,
            },
            EnergyMix {
                similarity: 0.0,
                dirichlet: 1.0,
            },
        ] {
            let opts = ShapeSpaceOptions {
                energy,
                trivial,
                ..Default::default()
            };
            let space = ShapeSpace::new(&mesh, &opts).unwrap();
            let expected = if trivial.affine {
                12
            } else if trivial.rotations {
                7
            } else {
                3
            };
            assert_eq!(space.report().trivial_modes, expected);
            check_modes(&space);
        }
    }
}

#[test]
fn filtering_similarities_removes_exactly_seven_zero_modes() {
    // Unfiltered, the 7 infinitesimal similarities have zero similarity energy; the
    // explicit filter is what removes them (and nothing else of the zero-energy space).
    let mesh = grid(6, 6);
    let zeros = |trivial| {
        let opts = ShapeSpaceOptions {
            energy: EnergyMix {
                similarity: 1.0,
                dirichlet: 0.0,
            },
            trivial,
            modes: 14,
            ..Default::default()
        };
        let space = ShapeSpace::new(&mesh, &opts).unwrap();
        let ev = space.report().eigenvalues.clone();
        let top = ev.iter().fold(0.0f64, |a, &b| a.max(b));
        assert!(top > 0.0);
        (ev.iter().filter(|&&l| l.abs() < 1e-8 * top).count(), ev)
    };
    let (all, ev_all) = zeros(TrivialFilter::NONE);
    let (rest, ev_rest) = zeros(TrivialFilter::SIMILARITY);
    assert!(all >= 7, "{ev_all:?}");
    assert_eq!(all - rest, 7, "{ev_all:?} vs {ev_rest:?}");
}

#[test]
fn dense_and_sparse_solvers_agree() {
    for mesh in [
        grid(6, 5),
        PlanarHexParams {
            nx: 4,
            ny: 4,
            ..Default::default()
        }
        .build()
        .unwrap(),
    ] {
        let base = ShapeSpaceOptions {
            modes: 5,
            trivial: TrivialFilter::SIMILARITY,
            ..Default::default()
        };
        let dense = ShapeSpace::new(
            &mesh,
            &ShapeSpaceOptions {
                solver: EigenSolver::Dense,
                ..base.clone()
            },
        )
        .unwrap();
        let sparse = ShapeSpace::new(
            &mesh,
            &ShapeSpaceOptions {
                solver: EigenSolver::Sparse,
                ..base
            },
        )
        .unwrap();
        check_modes(&sparse);
        // The sparse solver really ran (no fallback to the dense one), and both found all
        // five modes: otherwise the comparison below would be vacuous.
        assert_eq!(sparse.report().solver, "sparse");
        assert!(sparse.report().solver_note.is_none());
        // The sparse solver computes no rank: its dimension is the App. B count, and the
        // report must not call it exact (the ShapeSpaceReport docs).
        let r = sparse.report();
        assert!(r.constraint_rows > 0);
        assert_eq!(r.dimension as i64, r.appendix_b_bound.max(0));
        assert!(!r.dimension_exact, "{r:?}");
        let (a, b) = (&dense.report().eigenvalues, &sparse.report().eigenvalues);
        assert_eq!(a.len(), 5);
        assert_eq!(b.len(), 5);
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-6 * x.abs().max(1e-12), "{a:?} vs {b:?}");
        }
    }
}

#[test]
fn triangle_mesh_uses_the_full_space() {
    // Split every quad of a grid: all vertex displacements are compatible.
    let quads = grid(5, 4);
    let mut tris = Vec::new();
    for f in quads.faces().iter() {
        tris.push(vec![f[0], f[1], f[2]]);
        tris.push(vec![f[0], f[2], f[3]]);
    }
    let mesh = PolyMesh::from_faces(quads.positions.clone(), &tris).unwrap();
    let nv = mesh.num_vertices();
    for solver in [EigenSolver::Dense, EigenSolver::Sparse] {
        let space = ShapeSpace::new(
            &mesh,
            &ShapeSpaceOptions {
                solver,
                ..Default::default()
            },
        )
        .unwrap();
        let r = space.report();
        assert_eq!(r.dimension, nv);
        assert_eq!(r.appendix_b_bound, nv as i64);
        assert_eq!(r.constraint_rows, 0);
        assert_eq!(r.dependent_constraints, 0);
        assert!(r.solver_note.is_none(), "{r:?}");
        assert_eq!(r.eigenvalues.len(), 8);
        check_modes(&space);
    }
}

#[test]
fn recentering_keeps_the_basis_and_recomputes_modes() {
    let mesh = grid(8, 6);
    let mut space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let k = space.basis_dim();
    let e0 = space.basis_vector(0).unwrap();
    let before = space.report().eigenvalues.clone();
    // ∂F/∂q at the expansion point (m is at its optimum there, so this is the gradient of
    // the shape energy F(q) = min_m F(q, m)).
    let nq = 3 * mesh.num_vertices();
    let grad_q = |space: &ShapeSpace| {
        let g = space.energy().gradient(&space.expansion_point());
        g[..nq].iter().map(|v| v * v).sum::<f64>().sqrt()
    };
    let g_rest = grad_q(&space);
    space.recenter(&[(0, 0.3), (1, -0.2)]).unwrap();
    assert_eq!(space.basis_dim(), k);
    assert_eq!(space.basis_vector(0).unwrap(), e0);
    let after = space.report().eigenvalues.clone();
    assert_ne!(before, after);
    check_modes(&space);
    let worst = max_planarity(&mesh, space.at((0, 1), 0.5, 0.5).unwrap());
    assert!(worst < 1e-8);
    // The rest mesh is a minimum (every map the identity): zero gradient. The new point is
    // not, so the expansion really moved.
    let g_new = grad_q(&space);
    assert!(g_rest < 1e-10, "{g_rest}");
    assert!(g_new > 1e-3, "{g_new}");
}

#[test]
fn ambient_gradient_and_hessian_match_finite_differences() {
    let mesh = grid(3, 3);
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    let e = space.energy();
    let n = e.num_vars();
    // A generic point near the origin: rest (internal units) plus a smooth perturbation.
    let space_origin = space.origin();
    let nv = mesh.num_vertices();
    let mut x = vec![0.0; n];
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
    let centre = (lo + hi) * 0.5;
    for v in 0..nv {
        let p = (space_origin[v] - centre) / diag;
        for c in 0..3 {
            x[c * nv + v] = p[c] + 0.03 * ((v * 3 + c) as f64 * 0.7).sin();
        }
    }
    let nf = mesh.num_faces();
    for f in 0..nf {
        for c in 0..3 {
            x[3 * nv + c * nf + f] = if c == 2 { 0.1 } else { 0.01 * c as f64 };
        }
    }
    let g = e.gradient(&x);
    let eps = 1e-6;
    for i in (0..n).step_by(5) {
        let mut xp = x.clone();
        let mut xm = x.clone();
        xp[i] += eps;
        xm[i] -= eps;
        let fd = (e.value(&xp) - e.value(&xm)) / (2.0 * eps);
        assert!((fd - g[i]).abs() < 1e-6 * (1.0 + g[i].abs()), "grad {i}");
    }
    // The Hessian is the exact second derivative where no face block is PSD-projected: at
    // the expansion point itself (every map a similarity), which is where the modes use it.
    let x0 = space.expansion_point();
    let h = e.hessian(&x0);
    assert_eq!(h.projected_faces, 0);
    let mut dense = vec![0.0; n * n];
    for t in &h.triplets {
        dense[t.row * n + t.col] += t.val;
    }
    let scale = dense.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(scale > 0.0);
    let mut checked = 0;
    for i in 0..n {
        let mut xp = x0.clone();
        let mut xm = x0.clone();
        xp[i] += eps;
        xm[i] -= eps;
        let (gp, gm) = (e.gradient(&xp), e.gradient(&xm));
        for j in 0..n {
            let fd = (gp[j] - gm[j]) / (2.0 * eps);
            let an = dense[j * n + i];
            assert!(
                (fd - an).abs() < 1e-6 * scale,
                "H[{j},{i}]: {an} vs fd {fd}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, n * n);
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let mesh = grid(3, 3);
    let bad = [
        ShapeSpaceOptions {
            modes: 0,
            ..Default::default()
        },
        ShapeSpaceOptions {
            tol: Some(-1.0),
            ..Default::default()
        },
        ShapeSpaceOptions {
            energy: EnergyMix {
                similarity: 0.0,
                dirichlet: 0.0,
            },
            ..Default::default()
        },
        ShapeSpaceOptions {
            energy: EnergyMix {
                similarity: f64::NAN,
                dirichlet: 1.0,
            },
            ..Default::default()
        },
    ];
    for o in &bad {
        assert!(ShapeSpace::new(&mesh, o).is_err());
    }
    let space = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default()).unwrap();
    assert!(space.at((0, 99), 1.0, 1.0).is_err());
    assert!(space.at((0, 1), f64::NAN, 1.0).is_err());
    assert!(space.point(&[1.0]).is_err());
    // Degenerate face.
    let deg = PolyMesh::from_faces(
        vec![Vec3::zeros(), Vec3::x(), Vec3::x() * 2.0, Vec3::y()],
        &[vec![0, 1, 2, 3], vec![0, 1, 2]],
    )
    .unwrap();
    assert!(ShapeSpace::new(&deg, &ShapeSpaceOptions::default()).is_err());
}

#[test]
fn sparse_breakdown_falls_back_to_the_dense_solver_and_says_so() {
    // Under the similarity energy alone the sparse (q, m, λ) factorization of a planar grid
    // breaks down (non-finite values); the dense solver has no such factorization. Either
    // way the modes must be the dense ones, and a fallback must be reported.
    let mesh = grid(14, 14);
    let base = ShapeSpaceOptions {
        energy: EnergyMix {
            similarity: 1.0,
            dirichlet: 0.0,
        },
        modes: 5,
        ..Default::default()
    };
    let dense = ShapeSpace::new(
        &mesh,
        &ShapeSpaceOptions {
            solver: EigenSolver::Dense,
            ..base.clone()
        },
    )
    .unwrap();
    let sparse = ShapeSpace::new(
        &mesh,
        &ShapeSpaceOptions {
            solver: EigenSolver::Sparse,
            ..base
        },
    )
    .unwrap();
    let r = sparse.report();
    let note = r
        .solver_note
        .as_deref()
        .expect("this case falls back today");
    assert!(note.contains("sparse eigensolver failed"), "{note}");
    assert_eq!(r.solver, "dense");
    assert_eq!(r.dimension, 14 + 14 + 1);
    assert_eq!(r.dependent_constraints, 0);
    let (a, b) = (&dense.report().eigenvalues, &r.eigenvalues);
    assert_eq!(a.len(), 5);
    assert_eq!(a, b);
    check_modes(&sparse);
}

#[test]
fn recentering_at_a_mesh_projects_it_onto_the_space() {
    let mesh = grid(8, 6);
    let opts = ShapeSpaceOptions::default();
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    // A point of the space: recentring there is recentring along the modes.
    let mut by_modes = ShapeSpace::new(&mesh, &opts).unwrap();
    let point = by_modes.along_modes(&[(0, 0.3), (1, -0.2)]).unwrap();
    by_modes.recenter(&[(0, 0.3), (1, -0.2)]).unwrap();
    let mut by_mesh = ShapeSpace::new(&mesh, &opts).unwrap();
    let d = by_mesh.recenter_at(&point).unwrap();
    assert!(d < 1e-12, "{d:e}");
    let o = by_mesh.origin();
    for v in 0..mesh.num_vertices() {
        assert!((o[v] - point[v]).norm() <= 1e-12 * diag);
    }
    let (a, b) = (
        &by_modes.report().eigenvalues,
        &by_mesh.report().eigenvalues,
    );
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-12), "{a:?} vs {b:?}");
    }
    // A point off the space (a non-affine bump on one vertex): its projection is a planar
    // point of the space, nearer than the bump, and the distance is reported.
    let mut off = point.clone();
    let v = 3 + 9 * 3;
    off[v].z += 0.01 * diag;
    let mut space = ShapeSpace::new(&mesh, &opts).unwrap();
    let d = space.recenter_at(&off).unwrap();
    assert!(d > 1e-4 && d <= 0.01 + 1e-12, "{d:e}");
    let o = space.origin();
    assert!(max_planarity(&mesh, o.clone()) < 1e-8);
    let moved = (0..mesh.num_vertices())
        .map(|u| (o[u] - off[u]).norm())
        .fold(0.0, f64::max);
    assert!((moved / diag - d).abs() <= 1e-9, "{moved} vs {d}");
    // Wrong size: an error, not a panic.
    assert!(space.recenter_at(&off[1..]).is_err());
}

#[test]
fn a_unit_mode_amplitude_moves_the_farthest_vertex_one_diagonal() {
    // `ShapeSpace::at`'s doc: u, v are in bounding-box diagonals, each mode's largest
    // vertex displacement being one diagonal. Checked in mesh units on a mesh that is not
    // unit-sized, for both solvers.
    let mesh = TranslationalParams {
        nx: 7,
        ny: 5,
        size_x: 3.0,
        size_y: 2.0,
        ..Default::default()
    }
    .build()
    .unwrap();
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    for solver in [EigenSolver::Dense, EigenSolver::Sparse] {
        let space = ShapeSpace::new(
            &mesh,
            &ShapeSpaceOptions {
                solver,
                ..Default::default()
            },
        )
        .unwrap();
        let origin = space.origin();
        for i in 0..space.modes().len().min(4) {
            for u in [1.0, -0.25] {
                let moved = space.at((i, i), u, 0.0).unwrap();
                let largest = moved
                    .iter()
                    .zip(&origin)
                    .map(|(a, b)| (a - b).norm())
                    .fold(0.0, f64::max);
                assert!(
                    (largest - u.abs() * diag).abs() <= 1e-9 * diag,
                    "{solver:?} mode {i}, u = {u}: largest move {largest}, diagonal {diag}"
                );
            }
        }
    }
}

#[test]
fn any_threshold_inside_the_gap_gives_the_gap_dimension() {
    // ShapeSpaceReport::tolerance's doc: under the gap rule it is the geometric mean of the
    // two sides of the gap, and any threshold inside the gap gives the same dimension.
    let mesh = test_mesh("six_planarized.obj");
    let r = ShapeSpace::new(&mesh, &ShapeSpaceOptions::default())
        .unwrap()
        .report()
        .clone();
    assert_eq!(r.rank_rule, "gap");
    let dropped = r.sigma_dropped_min.unwrap();
    let kept_side = dropped / r.gap.unwrap();
    assert!(
        kept_side >= r.sigma_kept_max && kept_side < dropped,
        "{r:?}"
    );
    assert!(
        (r.tolerance - (kept_side * dropped).sqrt()).abs() <= 1e-9 * r.tolerance,
        "{r:?}"
    );
    for tol in [2.0 * kept_side, r.tolerance, 0.5 * dropped] {
        let t = ShapeSpace::new(
            &mesh,
            &ShapeSpaceOptions {
                tol: Some(tol),
                ..Default::default()
            },
        )
        .unwrap()
        .report()
        .clone();
        assert_eq!(t.rank_rule, "tolerance");
        assert_eq!(t.dimension, r.dimension, "tol {tol:e}: {t:?}");
    }
    // Just above the smallest dropped value, the count changes: the gap is where it ends.
    let t = ShapeSpace::new(
        &mesh,
        &ShapeSpaceOptions {
            tol: Some(1.01 * dropped),
            ..Default::default()
        },
    )
    .unwrap()
    .report()
    .clone();
    assert!(t.dimension > r.dimension, "{t:?}");
}
