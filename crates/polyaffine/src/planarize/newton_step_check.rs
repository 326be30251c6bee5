//! The optimality phase's SQP step against the exact Newton step of an independent
//! formulation of the same problem.

use super::*;
use nalgebra::DVector;

/// Gradient of the triple product t = (b − a)·((c − a) × (d − a)) of a quad's corners
/// (a, b, c, d) with respect to the 12 coordinates: zero exactly when the quad is planar.
fn triple_product_gradient(p: &[Vec3; 4]) -> [f64; 12] {
    let (e1, e2, e3) = (p[1] - p[0], p[2] - p[0], p[3] - p[0]);
    let (gb, gc, gd) = (e2.cross(&e3), e3.cross(&e1), e1.cross(&e2));
    let ga = -(gb + gc + gd);
    let mut out = [0.0; 12];
    for (i, g) in [ga, gb, gc, gd].iter().enumerate() {
        out[3 * i..3 * i + 3].copy_from_slice(g.as_slice());
    }
    out
}

/// At the least-movement result of quadmesh.obj, with the anchor moved by a smooth field
/// so that the planar mesh is no longer stationary, the step of the optimality phase
/// (closeness ½|x − x₀|², plane unknowns eliminated, augmented Lagrangian with the
/// least-squares multipliers) equals the Newton step of the KKT system written with one
/// triple-product constraint per quad, solved densely: the Lagrangian Hessian
/// I + Σ μ_f ∇²t_f (central differences of the gradient, which is quadratic, so they are
/// exact) and the least-squares multipliers μ. With the plane step's proximal term in the
/// matrix (the code before 2026-12-16 13:30 UTC, `plane_proximal`) the two differ by
/// 6.5e-2 here, and the step was 0.42 of the Newton step on eight-smoothed-quads.off.
#[test]
fn optimality_step_is_the_exact_newton_step() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/quadmesh.obj");
    let mesh = crate::io::read_mesh(&path).unwrap().mesh;
    let faces: Vec<[usize; 4]> = mesh
        .faces()
        .iter()
        .map(|f| <[usize; 4]>::try_from(f).expect("all quads"))
        .collect();
    let options = PlanarizeOptions {
        least_movement: true,
        ..Default::default()
    };
    let mut pl = Planarizer::new(&mesh, &options).unwrap();
    let planar = pl.solve(&mesh.positions, None).unwrap().positions;
    let (centre, scale) = normalization(&mesh.positions);
    let x: Vec<Vec3> = planar.iter().map(|p| (p - centre) / scale).collect();
    let x0: Vec<Vec3> = mesh
        .positions
        .iter()
        .map(|p| {
            let q = (p - centre) / scale;
            let field = Vec3::new(
                (7.0 * q.x + 3.0 * q.y).sin(),
                (5.0 * q.y + q.z).cos(),
                (3.0 * q.z + 2.0 * q.x).sin(),
            );
            q + field * 2e-3
        })
        .collect();
    let nv = x.len();
    assert_eq!(pl.free_vertices.len(), nv);

    // The optimality phase's first step at x.
    pl.penalty = pl.base_penalty * OPTIMALITY_PENALTY_FACTOR;
    let start = pl.reported_stationarity(&x, &x0).unwrap();
    assert!(start > 1e-3, "x must be far from stationary: {start:.2e}");
    pl.convexify = false;
    let mut step = vec![Vec3::zeros(); nv];
    assert!(pl.shifted_step(&x, &x0, true, 0.0, &mut step).unwrap());

    // The independent Newton step.
    let nf = faces.len();
    let n = 3 * nv;
    let corners = |f: usize, y: &[Vec3]| faces[f].map(|v| y[v]);
    let mut jac = DMatrix::<f64>::zeros(nf, n);
    let mut t = DVector::<f64>::zeros(nf);
    for f in 0..nf {
        let p = corners(f, &x);
        t[f] = (p[1] - p[0]).dot(&(p[2] - p[0]).cross(&(p[3] - p[0])));
        for (k, g) in triple_product_gradient(&p).iter().enumerate() {
            jac[(f, 3 * faces[f][k / 3] + k % 3)] += g;
        }
    }
    let grad = DVector::from_iterator(
        n,
        (0..nv).flat_map(|v| (x[v] - x0[v]).iter().copied().collect::<Vec<_>>()),
    );
    let mu = (&jac * jac.transpose())
        .lu()
        .solve(&(-(&jac * &grad)))
        .unwrap();
    let mut kkt = DMatrix::<f64>::zeros(n + nf, n + nf);
    kkt.view_mut((0, 0), (n, n)).fill_with_identity();
    for f in 0..nf {
        let p = corners(f, &x);
        for j in 0..12 {
            let (mut plus, mut minus) = (p, p);
            plus[j / 3][j % 3] += 1.0;
            minus[j / 3][j % 3] -= 1.0;
            let (gp, gm) = (
                triple_product_gradient(&plus),
                triple_product_gradient(&minus),
            );
            for i in 0..12 {
                let h = 0.5 * (gp[i] - gm[i]);
                kkt[(3 * faces[f][i / 3] + i % 3, 3 * faces[f][j / 3] + j % 3)] += mu[f] * h;
            }
        }
    }
    kkt.view_mut((n, 0), (nf, n)).copy_from(&jac);
    kkt.view_mut((0, n), (n, nf)).copy_from(&jac.transpose());
    let mut rhs = DVector::<f64>::zeros(n + nf);
    rhs.rows_mut(0, n).copy_from(&(-&grad));
    rhs.rows_mut(n, nf).copy_from(&(-&t));
    let newton = kkt.lu().solve(&rhs).unwrap();
    let ours = DVector::from_iterator(
        n,
        step.iter()
            .flat_map(|s| s.iter().copied().collect::<Vec<_>>()),
    );
    let newton = newton.rows(0, n).into_owned();
    let rel = (&ours - &newton).norm() / newton.norm();
    eprintln!(
        "stationarity {start:.2e}, |Newton step| {:.3e}, relative difference {rel:.2e}",
        newton.norm()
    );
    assert!(rel <= 1e-5, "relative difference {rel:.2e}");
}
