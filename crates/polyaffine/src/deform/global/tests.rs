//! The elimination of m_f (module docs, "Eliminating m_f of non-planar quads") checked
//! against the un-eliminated KKT system it replaces.

use super::*;
use crate::deform::{FaceWeighting, FairnessWeights};
use crate::mesh::{PolyMesh, Topology};
use nalgebra::DVector;

/// A k × k quad grid on [0, 1]², lifted to z = bend · max(x − x0, 0) · y: the faces with
/// x ≥ x0 are hyperbolic-paraboloid pieces (non-planar quads), the others are planar.
fn grid(k: usize, bend: f64, x0: f64) -> PolyMesh {
    let h = 1.0 / k as f64;
    let mut pts = Vec::new();
    for j in 0..=k {
        for i in 0..=k {
            let (x, y) = (i as f64 * h, j as f64 * h);
            pts.push(Vec3::new(x, y, bend * (x - x0).max(0.0) * y));
        }
    }
    let id = |i: usize, j: usize| j * (k + 1) + i;
    let faces: Vec<Vec<usize>> = (0..k)
        .flat_map(|j| {
            (0..k).map(move |i| vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)])
        })
        .collect();
    PolyMesh::from_faces(pts, &faces).unwrap()
}

/// Deterministic targets near the identity (not compatible with each other).
fn targets(nf: usize) -> Vec<Matrix3<f64>> {
    (0..nf)
        .map(|f| {
            Matrix3::from_fn(|r, c| {
                let t = ((f * 9 + r * 3 + c) as f64 * 1.618).sin();
                if r == c { 1.0 + 0.2 * t } else { 0.3 * t }
            })
        })
        .collect()
}

struct Case {
    mesh: PolyMesh,
    compat: CompatibilitySystem,
    polygons: Vec<Vec<usize>>,
    active: Vec<bool>,
    weights: FairnessWeights,
    held: Vec<bool>,
    held_positions: Vec<Vec3>,
}

impl Case {
    fn new(mesh: PolyMesh) -> Self {
        let nv = mesh.num_vertices();
        let topo = Topology::new(mesh.faces(), nv);
        let compat = CompatibilitySystem::new(&mesh).unwrap();
        let active = vec![true; mesh.num_faces()];
        let weights = FairnessWeights::new(
            &topo,
            &compat,
            &mesh.positions,
            &active,
            FaceWeighting::InverseArea,
        );
        // Hold the row y = 0 in place and the row y = 1 lifted and shifted.
        let held: Vec<bool> = mesh
            .positions
            .iter()
            .map(|p| p.y == 0.0 || p.y == 1.0)
            .collect();
        let held_positions = mesh
            .positions
            .iter()
            .map(|p| {
                if p.y == 1.0 {
                    p + Vec3::new(0.1, -0.05, 0.3)
                } else {
                    *p
                }
            })
            .collect();
        let polygons = mesh.faces().iter().map(|f| f.to_vec()).collect();
        Case {
            mesh,
            compat,
            polygons,
            active,
            weights,
            held,
            held_positions,
        }
    }

    fn problem(&self) -> Problem<'_> {
        Problem {
            compat: &self.compat,
            polygon_vertices: &self.polygons,
            active: &self.active,
            weights: &self.weights.faces,
            dirichlet: &self.weights.dirichlet,
            lambda: 1.0,
            deviation_dirichlet: false,
            vertex_rows: &[],
        }
    }

    /// Solves with the given elimination threshold: (system, q, m).
    fn solve(&self, threshold: f64) -> (GlobalSystem, Vec<Vec3>, Vec<Vec3>) {
        self.solve_delta(threshold, 1e-9)
    }

    fn solve_delta(&self, threshold: f64, delta: f64) -> (GlobalSystem, Vec<Vec3>, Vec<Vec3>) {
        let mut s = GlobalSystem::with_options(
            &self.problem(),
            vec![0, 1, 2],
            &self.held,
            delta,
            threshold,
        )
        .unwrap();
        let base = s.held_rhs(&self.held_positions, &[]);
        let mut q = self.held_positions.clone();
        let mut m = vec![Vec3::zeros(); self.polygons.len()];
        s.solve(
            &targets(self.polygons.len()),
            &base,
            &mut q,
            &mut m,
            Accuracy::Exact,
        );
        (s, q, m)
    }
}

/// Relative residual of the un-eliminated KKT system `full` (solved, so its scaled rhs is
/// set) at the point (q, m), with the multipliers that fit its stationarity rows best
/// (least squares, dense): ‖[b − H x − Cᵀ y; d − C x]‖ / ‖[b; d]‖ over the three columns.
fn full_kkt_residual(full: &GlobalSystem, q: &[Vec3], m: &[Vec3]) -> f64 {
    let (nx, ny) = (full.nx, full.ny);
    // K₀ as the refinement's product stores it (its construction from the factored
    // matrix is checked against a dense K₀ in `product`'s tests).
    let k0 = full.product.dense();
    let h = k0.view((0, 0), (nx, nx)).into_owned();
    let ct = k0.view((0, nx), (nx, ny)).into_owned();
    let (mut num, mut den) = (0.0, 0.0);
    for (kk, &coord) in full.coords.iter().enumerate() {
        let mut x = DVector::<f64>::zeros(nx);
        for (v, &i) in full.free.iter().enumerate() {
            if i != NONE {
                x[i] = q[v][coord] / full.scale[i];
            }
        }
        for (p, &i) in full.m_index.iter().enumerate() {
            if i != NONE {
                x[i] = m[p][coord] / full.scale[i];
            }
        }
        let b = DVector::from_fn(nx, |i, _| full.rhs[(i, kk)]);
        let d = DVector::from_fn(ny, |i, _| full.rhs[(nx + i, kk)]);
        let rx = &b - &h * &x;
        let y = ct.clone().svd(true, true).solve(&rx, 0.0).unwrap();
        num += (&rx - &ct * &y).norm_squared() + (&d - ct.transpose() * &x).norm_squared();
        den += b.norm_squared() + d.norm_squared();
    }
    (num / den).sqrt()
}

/// Largest differences of the positions and of the normal images of two solutions.
fn differences(q: &[Vec3], q0: &[Vec3], m: &[Vec3], m0: &[Vec3]) -> (f64, f64) {
    let d = |a: &[Vec3], b: &[Vec3]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max)
    };
    (d(q, q0), d(m, m0))
}

/// The smallest |c_f| / ‖row‖ among the eliminated faces.
fn c_min(case: &Case) -> f64 {
    (0..case.polygons.len())
        .map(|f| {
            let row = case.compat.row(f, 0);
            row[4].abs() / row.iter().map(|x| x * x).sum::<f64>().sqrt()
        })
        .filter(|&c| c >= GlobalSystem::ELIMINATION_THRESHOLD)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn eliminating_every_non_planar_quad_gives_an_spd_system_with_the_kkt_solution() {
    let case = Case::new(grid(6, 0.8, -1.0));
    let nf = case.polygons.len();
    let (elim, q, m) = case.solve(GlobalSystem::ELIMINATION_THRESHOLD);
    // Every quad is bent enough: no row, no multiplier, no m unknown left.
    assert_eq!(elim.num_eliminated(), nf);
    assert_eq!(elim.num_constraints(), 0);
    let free = case.held.iter().filter(|&&h| !h).count();
    assert_eq!(elim.num_unknowns(), free);
    // No multipliers, so no δ to refine away: one back-substitution, and at most one
    // refinement step to bring the residual of the SPD system to round-off.
    assert_eq!(elim.profile.solves, 1);
    assert!(
        elim.profile.refine_steps <= 1,
        "{}",
        elim.profile.refine_steps
    );

    let (full, q0, m0) = case.solve(f64::INFINITY);
    assert_eq!(full.num_eliminated(), 0);
    assert_eq!(full.num_constraints(), nf);
    // The substitution is local to each face: the vertex-only factor is smaller than the
    // KKT one (no Schur-complement fill).
    assert!(
        elim.factor_nnz() < full.factor_nnz(),
        "{} {}",
        elim.factor_nnz(),
        full.factor_nnz()
    );
    let res = full_kkt_residual(&full, &q, &m);
    let res0 = full_kkt_residual(&full, &q0, &m0);
    let (dq, dm) = differences(&q, &q0, &m, &m0);
    let c = c_min(&case);
    eprintln!(
        "full KKT residual: eliminated {res:.1e}, KKT path {res0:.1e}; c_min {c:.2e}; q, m differ by {dq:.1e}, {dm:.1e}"
    );
    // Round-off of the eliminated system: its stiffness grows like 1/c², and so does the
    // rounding error of assembling it (ε/c²; here 4.6e-13 against 1.5e-15 for the KKT path).
    let tol = 4.0 * f64::EPSILON / (c * c);
    assert!(res <= tol, "{res:e} > {tol:e}");
    assert!(dq <= tol && dm <= tol, "q differs by {dq:e}, m by {dm:e}");
    // A wrong point fails the check: the rest pose's normal images with the solved q.
    let rest_m: Vec<Vec3> = (0..nf).map(|f| case.compat.rest_normal_image(f)).collect();
    assert!(full_kkt_residual(&full, &q, &rest_m) > 1e-3);
    // The rows hold at the eliminated solution.
    for (f, verts) in case.polygons.iter().enumerate() {
        let row = case.compat.row(f, 0);
        for c in 0..3 {
            let r: f64 = verts
                .iter()
                .zip(row)
                .map(|(&v, &rv)| rv * q[v][c])
                .sum::<f64>()
                + row[4] * m[f][c];
            assert!(r.abs() <= 1e-14, "face {f}: row residual {r:e}");
        }
    }
    // Held vertices are untouched.
    for v in 0..case.mesh.num_vertices() {
        if case.held[v] {
            assert_eq!(q[v], case.held_positions[v]);
        }
    }
}

#[test]
fn planar_quads_keep_their_rows_beside_eliminated_ones() {
    // x < 0.5: planar quads (c_f = 0), x ≥ 0.5: bent ones.
    let case = Case::new(grid(6, 0.8, 0.5));
    let nf = case.polygons.len();
    let planar = (0..nf)
        .filter(|&f| case.compat.row(f, 0)[4].abs() < 1e-14)
        .count();
    assert_eq!(planar, nf / 2);
    let (elim, q, m) = case.solve(GlobalSystem::ELIMINATION_THRESHOLD);
    assert_eq!(elim.num_eliminated(), nf - planar);
    assert_eq!(elim.num_constraints(), planar);
    let (full, q0, m0) = case.solve(f64::INFINITY);
    let res = full_kkt_residual(&full, &q, &m);
    let res0 = full_kkt_residual(&full, &q0, &m0);
    let (dq, dm) = differences(&q, &q0, &m, &m0);
    let c = c_min(&case);
    eprintln!(
        "full KKT residual: partly eliminated {res:.1e}, KKT path {res0:.1e}; c_min {c:.2e}; q, m differ by {dq:.1e}, {dm:.1e}"
    );
    let tol = 4.0 * f64::EPSILON / (c * c);
    assert!(res <= tol, "{res:e} > {tol:e}");
    assert!(dq <= tol && dm <= tol, "q differs by {dq:e}, m by {dm:e}");
}

/// The warm start of `GlobalSystem::solve` forms its residual rhs − K₀ prev as
/// (rhs − rhs_prev) + (rhs_prev − K₀ prev) from the previous solve's last residual, without
/// a product. Checked against the same sequence of solves with that residual forgotten (so
/// formed by the product): the same refinement steps and the same result to round-off, and
/// the result meets the un-eliminated KKT system. A wrong identity (a sign, a stale rhs)
/// would start the refinement from a worse residual and cost steps.
#[test]
fn the_warm_start_reuses_the_previous_residual_instead_of_a_product() {
    // Planar quads: every row kept (the KKT path, where the refinement works).
    let case = Case::new(grid(8, 0.0, 0.0));
    let nf = case.polygons.len();
    let system = || {
        let mut s = GlobalSystem::with_options(
            &case.problem(),
            vec![0, 1, 2],
            &case.held,
            1e-9,
            f64::INFINITY,
        )
        .unwrap();
        s.set_warm_start(true);
        s
    };
    let (mut reuse, mut product) = (system(), system());
    let base = reuse.held_rhs(&case.held_positions, &[]);
    // Targets that change a little from solve to solve, as between local-global iterates.
    let t0 = targets(nf);
    for step in 0..4 {
        let t: Vec<Matrix3<f64>> = t0
            .iter()
            .enumerate()
            .map(|(f, a)| a * (1.0 + 0.01 * step as f64 * ((f as f64) * 0.7).cos()))
            .collect();
        let mut out = Vec::new();
        for (s, forget) in [(&mut reuse, false), (&mut product, true)] {
            if forget {
                s.prev_resid_known = false;
            }
            let steps = s.profile.refine_steps;
            let mut q = case.held_positions.clone();
            let mut m = vec![Vec3::zeros(); nf];
            s.solve(&t, &base, &mut q, &mut m, Accuracy::Exact);
            // A consistent system refined to round-off hands its residual on.
            assert!(s.prev_resid_known, "solve {step}");
            out.push((s.profile.refine_steps - steps, q, m));
        }
        let (dq, dm) = differences(&out[0].1, &out[1].1, &out[0].2, &out[1].2);
        assert_eq!(out[0].0, out[1].0, "solve {step}: refinement steps");
        assert!(dq <= 1e-13 && dm <= 1e-13, "solve {step}: {dq:e} {dm:e}");
        let res = full_kkt_residual(&reuse, &out[0].1, &out[0].2);
        assert!(res <= 1e-13, "solve {step}: KKT residual {res:e}");
        eprintln!(
            "solve {step}: {} refinement steps, KKT residual {res:.1e}",
            out[0].0
        );
    }
}

/// A refinement that cannot lower the residual (inconsistent constraints: two copies of one
/// vertex condition with different values) is skipped once two in a row removed less than
/// 1 % of it, as long as the residual stays at that level; skipping loses nothing (the
/// skipped solve's KKT residual is within 1 % of that of the same solve refined); a
/// residual that leaves the level is refined again; a consistent system never skips.
#[test]
fn a_refinement_that_cannot_lower_the_residual_is_skipped() {
    let case = Case::new(grid(8, 0.0, 0.0));
    let nf = case.polygons.len();
    // A free interior vertex, conditioned twice with values 0.05 apart.
    let v = 4 * 9 + 4;
    assert!(!case.held[v]);
    let rows = vec![vec![(v, 1.0)], vec![(v, 1.0)]];
    let p = case.mesh.positions[v];
    let values = [p, p + Vec3::new(0.05, 0.0, 0.0)];
    let system = |rows: &[Vec<(usize, f64)>]| {
        let problem = Problem {
            vertex_rows: rows,
            ..case.problem()
        };
        let mut s =
            GlobalSystem::with_options(&problem, vec![0, 1, 2], &case.held, 1e-9, f64::INFINITY)
                .unwrap();
        s.set_warm_start(true);
        s
    };
    let t0 = targets(nf);
    let t_at = |step: usize, jump: f64| -> Vec<Matrix3<f64>> {
        t0.iter()
            .enumerate()
            .map(|(f, a)| a * (1.0 + 1e-3 * step as f64 * ((f as f64) * 0.7).cos() + jump))
            .collect()
    };
    let (mut skipping, mut refined) = (system(&rows), system(&rows));
    let base = skipping.held_rhs(&case.held_positions, &values);
    let mut skipped_solves = Vec::new();
    for step in 0..6 {
        let jump = if step == 5 { 1.0 } else { 0.0 };
        let t = t_at(step, jump);
        let mut res = [0.0; 2];
        let mut refine_steps = [0; 2];
        for (k, s) in [&mut skipping, &mut refined].into_iter().enumerate() {
            if k == 1 {
                // The twin always refines.
                s.dead_refinements = 0;
            }
            let (steps, skipped) = (s.profile.refine_steps, s.profile.skipped_refinements);
            let mut q = case.held_positions.clone();
            let mut m = vec![Vec3::zeros(); nf];
            res[k] = s.solve(&t, &base, &mut q, &mut m, Accuracy::Exact);
            refine_steps[k] = s.profile.refine_steps - steps;
            if k == 0 && s.profile.skipped_refinements > skipped {
                skipped_solves.push(step);
            }
        }
        eprintln!(
            "solve {step}: residual {:.3e} / refined twin {:.3e}, refinement steps {} / {}",
            res[0], res[1], refine_steps[0], refine_steps[1]
        );
        assert!(res[1] > 1e-6, "the rows are inconsistent: {:e}", res[1]);
        assert!(
            res[0] <= 1.01 * res[1],
            "solve {step}: {:e} > {:e}",
            res[0],
            res[1]
        );
        if skipped_solves.last() != Some(&step) {
            assert!(
                refine_steps[0] > 0,
                "solve {step}: neither refined nor skipped"
            );
        }
    }
    // The first two solves refine (and find the refinement dead), the next three skip, and
    // the jump in the targets moves the residual off that level: refined again.
    assert_eq!(skipped_solves, vec![2, 3, 4]);

    // Consistent rows (one copy): nothing is skipped, every residual at round-off.
    let mut consistent = system(&rows[..1]);
    let base = consistent.held_rhs(&case.held_positions, &values[..1]);
    for step in 0..6 {
        let mut q = case.held_positions.clone();
        let mut m = vec![Vec3::zeros(); nf];
        let res = consistent.solve(&t_at(step, 0.0), &base, &mut q, &mut m, Accuracy::Exact);
        assert!(res < 1e-13, "solve {step}: {res:e}");
    }
    assert_eq!(consistent.profile.skipped_refinements, 0);
}
