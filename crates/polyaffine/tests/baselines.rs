//! The Fig. 1 baselines: vertex-based ARAP (Sorkine–Alexa 2007) and the first-order
//! tangent-space step, each checked against its own defining property.

use nalgebra::{Rotation3, Unit};
use polyaffine::baselines::first_order::{self, FirstOrderOptions, planarity_jacobian};
use polyaffine::baselines::triangulate;
use polyaffine::baselines::vertex_arap::{self, VertexArapOptions, arap_energy, arap_weights};
use polyaffine::generate::TranslationalParams;
use polyaffine::quality::{PlanaritySummary, bounding_box_diagonal};
use polyaffine::setup::{ResolvedSetup, Setup};
use polyaffine::{PolyMesh, Topology, Vec3};

const NX: usize = 8;
const NY: usize = 6;

fn net() -> PolyMesh {
    TranslationalParams {
        nx: NX,
        ny: NY,
        ..Default::default()
    }
    .build()
    .unwrap()
}

fn resolve(mesh: &PolyMesh, json: serde_json::Value) -> ResolvedSetup {
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    Setup::from_json(&json.to_string())
        .unwrap()
        .resolve(mesh, &topo)
        .unwrap()
}

fn row(j: usize) -> Vec<usize> {
    (0..=NX).map(|i| j * (NX + 1) + i).collect()
}

/// Row 0 held, the last row turned by `degrees` about the x axis through its centroid.
fn bend(mesh: &PolyMesh, degrees: f64) -> ResolvedSetup {
    resolve(
        mesh,
        serde_json::json!({"roi": "all", "handles": [
            {"vertices": row(0)},
            {"vertices": row(NY), "rotate": {"axis": [1, 0, 0], "degrees": degrees}}]}),
    )
}

#[test]
fn vertex_arap_converges_to_a_common_rigid_motion_of_the_handles() {
    let mesh = net();
    let c = [0.3, -0.2, 0.1];
    let motion = serde_json::json!({"axis": [1, 2, 3], "degrees": 50, "center": c});
    let setup = resolve(
        &mesh,
        serde_json::json!({"roi": "all", "handles": [
            {"vertices": row(0), "rotate": motion, "translate": [0.5, 0, -1]},
            {"vertices": row(NY), "rotate": motion, "translate": [0.5, 0, -1]}]}),
    );
    let opts = VertexArapOptions {
        max_iterations: 5000,
        tol: 1e-12,
    };
    let out = vertex_arap::deform(&mesh, &setup, &opts).unwrap();
    let r = Rotation3::from_axis_angle(
        &Unit::new_normalize(Vec3::new(1.0, 2.0, 3.0)),
        50f64.to_radians(),
    );
    let (c, t) = (Vec3::from(c), Vec3::new(0.5, 0.0, -1.0));
    let diag = bounding_box_diagonal(&mesh.positions);
    for (p, q) in mesh.positions.iter().zip(&out.positions) {
        assert!((r * (p - c) + c + t - q).norm() < 1e-6 * diag);
    }
    assert!(*out.energy_history.last().unwrap() < 1e-12 * diag * diag);
}

#[test]
fn vertex_arap_energy_never_increases_and_ends_stationary() {
    let mesh = net();
    let setup = bend(&mesh, 60.0);
    let opts = VertexArapOptions {
        max_iterations: 3000,
        tol: 1e-13,
    };
    let out = vertex_arap::deform(&mesh, &setup, &opts).unwrap();
    assert!(out.energy_history.len() >= 3, "{:?}", out.energy_history);
    for w in out.energy_history.windows(2) {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-12),
            "energy rose {} -> {}",
            w[0],
            w[1]
        );
    }
    // First-order optimality, checked by central differences of the energy evaluated
    // independently (best rotations recomputed at every probe), over the free vertices.
    let weights = arap_weights(&mesh.positions, &triangulate(&mesh));
    let held: Vec<usize> = setup.constrained_vertices();
    let grad_norm = |q: &[Vec3]| {
        let h = 1e-6;
        let mut sum = 0.0;
        let mut probe = q.to_vec();
        for v in (0..q.len()).filter(|v| !held.contains(v)) {
            for k in 0..3 {
                probe[v][k] = q[v][k] + h;
                let ep = arap_energy(&mesh.positions, &probe, &weights);
                probe[v][k] = q[v][k] - h;
                let em = arap_energy(&mesh.positions, &probe, &weights);
                probe[v][k] = q[v][k];
                sum += ((ep - em) / (2.0 * h)).powi(2);
            }
        }
        sum.sqrt()
    };
    let start: Vec<Vec3> = {
        let targets = setup.handle_targets(&mesh.positions);
        let mut p = mesh.positions.clone();
        for (h, t) in setup.handles.iter().zip(targets) {
            for (&v, q) in h.vertices.iter().zip(t) {
                p[v] = q;
            }
        }
        p
    };
    let (g0, g) = (grad_norm(&start), grad_norm(&out.positions));
    assert!(
        g < 1e-4 * g0,
        "gradient {g} at the result vs {g0} at the start"
    );
    // Triangles of the triangulation stay flat, but the quads bend out of plane.
    let planarity = PlanaritySummary::of_mesh(&mesh.with_positions(out.positions).unwrap());
    assert!(
        planarity.max > 0.5,
        "quads stayed planar: {} %",
        planarity.max
    );
}

#[test]
fn first_order_step_meets_the_handles_and_is_tangent_to_the_planarity_conditions() {
    let mesh = net();
    let setup = bend(&mesh, 30.0);
    let out = first_order::deform(&mesh, &setup, &FirstOrderOptions::default()).unwrap();
    let targets = setup.handle_targets(&mesh.positions);
    for (h, t) in setup.handles.iter().zip(&targets) {
        for (&v, q) in h.vertices.iter().zip(t) {
            assert_eq!(out[v], *q);
        }
    }
    // J δ: every linearised planarity row is met to within 1e-5 of the step size.
    let step: Vec<Vec3> = out
        .iter()
        .zip(&mesh.positions)
        .map(|(q, p)| q - p)
        .collect();
    let largest = step.iter().map(|d| d.norm()).fold(0.0, f64::max);
    for r in planarity_jacobian(&mesh, &mesh.positions) {
        let value: f64 = r.iter().map(|(v, g)| g.dot(&step[*v])).sum();
        assert!(value.abs() < 1e-5 * largest, "row residual {value}");
    }
}

#[test]
fn first_order_planarity_error_grows_quadratically_with_the_edit() {
    let mesh = net();
    let worst = |degrees: f64| {
        let out = first_order::deform(&mesh, &bend(&mesh, degrees), &Default::default()).unwrap();
        PlanaritySummary::of_mesh(&mesh.with_positions(out).unwrap()).max
    };
    let (a, b) = (worst(4.0), worst(2.0));
    assert!(a > 1e-6, "no planarity error at all: {a}");
    let ratio = a / b;
    assert!(
        (3.5..4.5).contains(&ratio),
        "halving the edit divides the error by {ratio}"
    );
    assert!(worst(90.0) > 0.5);
}

#[test]
fn planarity_jacobian_matches_finite_differences_of_the_volumes() {
    let mesh = net();
    let p = &mesh.positions;
    let rows = planarity_jacobian(&mesh, p);
    assert_eq!(rows.len(), mesh.num_faces(), "one row per quad");
    // A fixed, non-symmetric perturbation direction.
    let d: Vec<Vec3> = (0..p.len())
        .map(|v| {
            let t = v as f64;
            Vec3::new((1.3 * t).sin(), (0.7 * t).cos(), (2.1 * t + 0.4).sin())
        })
        .collect();
    let volume = |q: &[Vec3], f: usize| {
        let c = mesh.face(f);
        let (a, b, cc, dd) = (q[c[0]], q[c[1]], q[c[2]], q[c[3]]);
        (b - a).dot(&(cc - a).cross(&(dd - a)))
    };
    let h = 1e-6;
    let plus: Vec<Vec3> = p.iter().zip(&d).map(|(x, y)| x + h * y).collect();
    let minus: Vec<Vec3> = p.iter().zip(&d).map(|(x, y)| x - h * y).collect();
    for (f, row) in rows.iter().enumerate() {
        let c = mesh.face(f);
        let ell =
            ((p[c[1]] - p[c[0]]).norm() + (p[c[2]] - p[c[1]]).norm() + (p[c[3]] - p[c[2]]).norm())
                / 3.0;
        let fd = (volume(&plus, f) - volume(&minus, f)) / (2.0 * h) / (ell * ell);
        let analytic: f64 = row.iter().map(|(v, g)| g.dot(&d[*v])).sum();
        assert!(
            (fd - analytic).abs() < 1e-6 * (1.0 + analytic.abs()),
            "face {f}: {fd} vs {analytic}"
        );
    }
}
