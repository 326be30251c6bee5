//! Interpolation (paper §4): endpoints come back exactly, rigid motions interpolate and
//! extrapolate rigidly, rotations past 180° unwrap without flipping, planar inputs give
//! planar frames, blends reproduce their targets, and bad input is an error.

use nalgebra::{Rotation3, Unit};
use polyaffine::deform::{DeformOptions, Deformer};
use polyaffine::generate::{
    PlanarHexParams, PolygonMixParams, TranslationalParams, translational_net,
};
use polyaffine::interp::{Endpoints, InterpOptions, Interpolator, log_rotation};
use polyaffine::quality::bounding_box_diagonal;
use polyaffine::setup::Setup;
use polyaffine::{Error, PolyMesh, Topology, Vec3};

fn saddle() -> PolyMesh {
    TranslationalParams::default().build().unwrap()
}

/// A `deform` output that is an exactly compatible (planar) mesh, bent: the vertices nearest
/// the two low-y corners of the bounding box are held, and the two near the high-y corners are
/// rotated by `degrees` about the x axis through the held pair's midpoint (slab handles
/// would over-constrain a planar-quad net and give only a least-squares, non-planar Q).
fn deformed(mesh: &PolyMesh, degrees: f64) -> PolyMesh {
    let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
    let near = |x: f64, y: f64| {
        let d = |v: usize| (mesh.positions[v].x - x).powi(2) + (mesh.positions[v].y - y).powi(2);
        (0..mesh.num_vertices())
            .min_by(|&a, &b| d(a).total_cmp(&d(b)))
            .unwrap()
    };
    let held = [near(lo.x, lo.y), near(hi.x, lo.y)];
    let moved = [near(lo.x, hi.y), near(hi.x, hi.y)];
    let m = held.iter().map(|&v| mesh.positions[v]).sum::<Vec3>() / held.len() as f64;
    let json = serde_json::json!({"roi": "all", "handles": [
        {"vertices": held},
        {"vertices": moved, "rotate": {"axis": [1, 0, 0], "degrees": degrees,
                                        "center": [m.x, m.y, m.z]}}]});
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::from_json(&json.to_string())
        .unwrap()
        .resolve(mesh, &topo)
        .unwrap();
    let mut d = Deformer::new(mesh, &setup, &DeformOptions::default()).unwrap();
    let targets = d.targets_from_setup(&setup);
    let s = d.solve(&targets).unwrap();
    // Precondition of the endpoint tests: Q is compatible, and not merely rigid.
    assert!(
        s.report.max_constraint_error <= 1e-12,
        "{:e}",
        s.report.max_constraint_error
    );
    // ... and a real bend, not a rigid motion: the moved corners travel far.
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    let travel = moved
        .iter()
        .map(|&v| (s.positions[v] - mesh.positions[v]).norm())
        .fold(0.0, f64::max);
    assert!(travel > 0.2 * diag);
    mesh.with_positions(s.positions).unwrap()
}

fn max_dist(a: &[Vec3], b: &[Vec3]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

fn centred(p: &[Vec3]) -> Vec<Vec3> {
    let c = p.iter().sum::<Vec3>() / p.len() as f64;
    p.iter().map(|x| x - c).collect()
}

/// Max distance after removing each set's vertex mean (equality up to translation).
fn max_dist_up_to_translation(a: &[Vec3], b: &[Vec3]) -> f64 {
    max_dist(&centred(a), &centred(b))
}

/// The compatible projection (`Endpoints::Compatible`): these tests check what the solve
/// itself reaches. Under the default exact endpoints a frame at a target's weight is the
/// target by construction (the residual is added back), which would hide a solver that
/// misses a compatible target; `endpoints_are_exact_for_a_target_off_the_affine_space`
/// tests the default.
fn interp(source: &PolyMesh, targets: &[PolyMesh]) -> Interpolator {
    let opts = InterpOptions {
        endpoints: Endpoints::Compatible,
        ..Default::default()
    };
    Interpolator::new(source, targets, &opts).unwrap()
}

#[test]
fn t0_returns_the_source_and_t1_a_deform_output() {
    let p = saddle();
    let q = deformed(&p, 60.0);
    let diag = bounding_box_diagonal(&p.positions);
    let mut it = interp(&p, std::slice::from_ref(&q));
    let f0 = it.frame(0.0).unwrap();
    let e0 = max_dist(&f0.positions, &p.positions) / diag;
    assert!(e0 <= 1e-10, "t = 0: {e0:e}");
    let f1 = it.frame(1.0).unwrap();
    let e1 = max_dist(&f1.positions, &q.positions) / diag;
    assert!(e1 <= 1e-8, "t = 1: {e1:e}");
    // Both frames are compatible meshes, and the report fields are filled in.
    for f in [&f0, &f1] {
        assert!(
            f.max_constraint_error <= 1e-10,
            "{:e}",
            f.max_constraint_error
        );
        assert!(f.solve_ms.is_finite() && f.solve_ms >= 0.0);
        assert_eq!(f.maps.len(), p.num_faces());
    }
}

#[test]
fn t1_returns_a_deform_output_of_a_non_planar_source() {
    // A non-planar source (the saddle with its vertices lifted by up to 0.3 % of an edge):
    // the compatibility rows then involve the normal images, and `deform`'s output is an
    // exact affine image only with the normal images it chose, not the target's normals.
    let base = saddle();
    let lifted: Vec<Vec3> = base
        .positions
        .iter()
        .enumerate()
        .map(|(i, x)| x + Vec3::z() * 3e-4 * ((i * 7919) % 13) as f64 / 13.0)
        .collect();
    let p = base.with_positions(lifted).unwrap();
    assert!(polyaffine::quality::PlanaritySummary::of_mesh(&p).max > 1e-2);
    let q = deformed(&p, 60.0);
    let diag = bounding_box_diagonal(&p.positions);
    let mut it = interp(&p, std::slice::from_ref(&q));
    let f1 = it.frame(1.0).unwrap();
    let e1 = max_dist(&f1.positions, &q.positions) / diag;
    assert!(e1 <= 1e-8, "t = 1: {e1:e}");
    assert!(it.target_distance(0).unwrap() <= 1e-8);
    let f0 = it.frame(0.0).unwrap();
    assert!(max_dist(&f0.positions, &p.positions) / diag <= 1e-10);
}

#[test]
fn t0_returns_the_source_for_any_target() {
    // Even a target whose maps are not compatible (random vertex noise): T_f(0) = I.
    let p = saddle();
    let diag = bounding_box_diagonal(&p.positions);
    let noisy: Vec<Vec3> = p
        .positions
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let s = (i as f64 * 12.9898).sin() * 43758.5453;
            x + Vec3::new(s.fract(), (s * 1.7).fract(), (s * 2.3).fract()) * 0.02
        })
        .collect();
    let q = p.with_positions(noisy).unwrap();
    let mut it = interp(&p, std::slice::from_ref(&q));
    let f0 = it.frame(0.0).unwrap();
    assert!(max_dist(&f0.positions, &p.positions) / diag <= 1e-10);
    // The compatible projection misses such a target by a lot, and says so ...
    let f1 = it.frame(1.0).unwrap();
    let miss = max_dist(&f1.positions, &q.positions) / diag;
    assert!(miss > 1e-3, "{miss:e}");
    assert!((it.target_distance(0).unwrap() - miss).abs() <= 1e-9);
    // ... while the default exact endpoints return it, and still the source at t = 0.
    let mut exact =
        Interpolator::new(&p, std::slice::from_ref(&q), &InterpOptions::default()).unwrap();
    let f1 = exact.frame(1.0).unwrap();
    assert!(max_dist(&f1.positions, &q.positions) / diag <= 1e-13);
    let f0 = exact.frame(0.0).unwrap();
    assert!(max_dist(&f0.positions, &p.positions) / diag <= 1e-10);
}

#[test]
fn rigid_rotation_interpolates_and_extrapolates_rigidly() {
    for p in [saddle(), PolygonMixParams::default().build().unwrap()] {
        let diag = bounding_box_diagonal(&p.positions);
        let axis = Unit::new_normalize(Vec3::new(1.0, 2.0, 3.0));
        let centre = Vec3::new(0.3, -0.2, 0.5);
        let rot = |deg: f64| Rotation3::from_axis_angle(&axis, deg.to_radians());
        let moved: Vec<Vec3> = p
            .positions
            .iter()
            .map(|x| centre + rot(60.0) * (x - centre) + Vec3::new(1.0, 0.0, -2.0))
            .collect();
        let q = p.with_positions(moved).unwrap();
        let mut it = interp(&p, &[q]);
        for t in [-0.5, 0.5, 1.5] {
            let f = it.frame(t).unwrap();
            let want: Vec<Vec3> = p.positions.iter().map(|x| rot(60.0 * t) * x).collect();
            let e = max_dist_up_to_translation(&f.positions, &want) / diag;
            assert!(e <= 1e-8, "t = {t}: {e:e}");
        }
    }
}

/// A flat strip of `n` × 2 unit-width quads along x, and the same strip rolled about the
/// y axis into a polygonal arc that turns by `turn_deg` per segment: segment i points along
/// angle (i + ½)·turn in the xz plane. Every face of the rolled strip is a rigid image of
/// its flat face (a translational net of the arc and a straight y profile).
fn rolled_strip(n: usize, turn_deg: f64) -> PolyMesh {
    let mut c = vec![Vec3::zeros()];
    for i in 0..n {
        let phi = (i as f64 + 0.5) * turn_deg.to_radians();
        let last = c[c.len() - 1];
        c.push(last + Vec3::new(phi.cos(), 0.0, phi.sin()) * 0.25);
    }
    let d: Vec<Vec3> = (0..=2)
        .map(|j| Vec3::new(0.0, j as f64 * 0.25, 0.0))
        .collect();
    translational_net(&c, &d).unwrap()
}

#[test]
fn rolling_past_180_degrees_interpolates_without_flipping() {
    // Rolled by 270° in total: the far faces are rotated by more than 180°, which the
    // shortest rotation would read as the other way round (a tear in the middle frames).
    let n = 36;
    let turn = 270.0 / n as f64;
    let p = rolled_strip(n, 0.0);
    let q = rolled_strip(n, turn);
    let diag = bounding_box_diagonal(&p.positions);
    let mut it = interp(&p, std::slice::from_ref(&q));
    assert!(it.max_rotation_angle(0).unwrap() > 260f64.to_radians());
    for t in [0.25, 0.5, 0.75, 1.0, 1.2] {
        let f = it.frame(t).unwrap();
        let want = rolled_strip(n, t * turn);
        let e = max_dist_up_to_translation(&f.positions, &want.positions) / diag;
        assert!(e <= 1e-8, "t = {t}: {e:e}");
        assert!(f.output_planarity.max <= 1e-8);
    }
    // The t = 0.5 frame: the last face is rotated by half of its 266.25°, i.e. 133.125°
    // (the strip's end by 135°), not by half of −93.75°.
    let f = it.frame(0.5).unwrap();
    let last = p.num_faces() - 1;
    let r = polyaffine::deform::local::closest_rotation(&f.maps[last]);
    let angle = log_rotation(&r).norm().to_degrees();
    assert!((angle - 133.125).abs() < 1e-6, "{angle}");
}

#[test]
fn a_rigid_rotation_past_180_takes_the_short_way_consistently() {
    // The documented limit: P and Q alone cannot tell 270° from −90°. The frames then turn
    // the short way round, but all faces agree, so every frame is still rigid.
    let p = saddle();
    let diag = bounding_box_diagonal(&p.positions);
    let axis = Unit::new_normalize(Vec3::z());
    let rot = |deg: f64| Rotation3::from_axis_angle(&axis, deg.to_radians());
    let q = p
        .with_positions(p.positions.iter().map(|x| rot(270.0) * x).collect())
        .unwrap();
    let mut it = interp(&p, &[q]);
    let f = it.frame(0.5).unwrap();
    let want: Vec<Vec3> = p.positions.iter().map(|x| rot(-45.0) * x).collect();
    let e = max_dist_up_to_translation(&f.positions, &want) / diag;
    assert!(e <= 1e-8, "{e:e}");
}

#[test]
fn exactly_planar_inputs_give_planar_frames() {
    let meshes = [
        saddle(),
        PlanarHexParams::default().build().unwrap(),
        PolygonMixParams::default().build().unwrap(),
    ];
    for p in meshes {
        let q = deformed(&p, 90.0);
        assert!(polyaffine::quality::PlanaritySummary::of_mesh(&q).max <= 1e-8);
        let mut it = interp(&p, &[q]);
        for t in [-0.5, 0.0, 0.25, 0.5, 1.0, 1.5, 2.0] {
            let f = it.frame(t).unwrap();
            assert!(
                f.output_planarity.max <= 1e-8,
                "t = {t}: {:e} %",
                f.output_planarity.max
            );
            assert!(f.max_constraint_error <= 1e-10, "t = {t}");
        }
    }
}

#[test]
fn blending_reproduces_each_target_and_stays_planar() {
    let p = saddle();
    let diag = bounding_box_diagonal(&p.positions);
    let q1 = deformed(&p, 60.0);
    let axis = Unit::new_normalize(Vec3::new(0.0, 1.0, 1.0));
    let q2 = p
        .with_positions(
            p.positions
                .iter()
                .map(|x| Rotation3::from_axis_angle(&axis, 0.7) * x)
                .collect(),
        )
        .unwrap();
    let mut it = interp(&p, &[q1.clone(), q2.clone()]);
    let f = it.blend(&[1.0, 0.0]).unwrap();
    assert!(max_dist(&f.positions, &q1.positions) / diag <= 1e-8);
    let f = it.blend(&[0.0, 1.0]).unwrap();
    assert!(max_dist(&f.positions, &q2.positions) / diag <= 1e-8);
    let f = it.blend(&[0.0, 0.0]).unwrap();
    assert!(max_dist(&f.positions, &p.positions) / diag <= 1e-10);
    for w in [[0.5, 0.5], [0.3, 0.2], [1.2, -0.4]] {
        let f = it.blend(&w).unwrap();
        assert!(f.output_planarity.max <= 1e-8, "{w:?}");
    }
    // With one target, blend([t]) is frame(t).
    let mut single = interp(&p, std::slice::from_ref(&q1));
    let a = single.frame(0.4).unwrap();
    let b = single.blend(&[0.4]).unwrap();
    assert_eq!(a.positions, b.positions);
}

#[test]
fn larger_lambda_still_returns_the_endpoints() {
    // The deviation form of the Dirichlet term vanishes at compatible targets, so λ does
    // not pull t = 1 away from Q (the plain ‖A_f − A_g‖² term would).
    let p = saddle();
    let q = deformed(&p, 60.0);
    let diag = bounding_box_diagonal(&p.positions);
    for lambda in [0.0, 3.0, 100.0] {
        let opts = InterpOptions {
            lambda,
            endpoints: Endpoints::Compatible,
            ..Default::default()
        };
        let mut it = Interpolator::new(&p, std::slice::from_ref(&q), &opts).unwrap();
        let f1 = it.frame(1.0).unwrap();
        assert!(
            max_dist(&f1.positions, &q.positions) / diag <= 1e-8,
            "λ = {lambda}"
        );
    }
}

fn message(e: Error) -> String {
    e.to_string()
}

#[test]
fn bad_input_is_a_clear_error() {
    let p = saddle();
    let q = deformed(&p, 30.0);
    let opts = InterpOptions::default();

    // Different vertex count.
    let other = TranslationalParams {
        nx: 10,
        ..Default::default()
    }
    .build()
    .unwrap();
    let e = Interpolator::new(&p, &[other], &opts).err().unwrap();
    assert!(message(e).contains("vertices"));

    // Same counts, different connectivity (one face's winding reversed).
    let mut faces: Vec<Vec<usize>> = p.faces().iter().map(|f| f.to_vec()).collect();
    faces[7].reverse();
    let rewired = PolyMesh::from_faces(q.positions.clone(), &faces).unwrap();
    let e = Interpolator::new(&p, &[rewired], &opts).err().unwrap();
    let m = message(e);
    assert!(m.contains("face 7") && m.contains("connectivity"), "{m}");

    // No target, bad λ.
    assert!(Interpolator::new(&p, &[], &opts).is_err());
    let bad = InterpOptions {
        lambda: f64::NAN,
        ..Default::default()
    };
    assert!(Interpolator::new(&p, std::slice::from_ref(&q), &bad).is_err());

    // Non-finite t and weights, wrong weight count, frame with two targets.
    let mut it = interp(&p, std::slice::from_ref(&q));
    for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(it.frame(t), Err(Error::InvalidSetup { .. })));
    }
    assert!(matches!(
        it.blend(&[f64::NAN]),
        Err(Error::InvalidSetup { .. })
    ));
    let e = it.blend(&[0.5, 0.5]).err().unwrap();
    assert!(message(e).contains("expected 1 weights"));
    let mut two = interp(&p, &[q.clone(), q.clone()]);
    assert!(two.frame(0.5).is_err());
    assert!(two.blend(&[0.5]).is_err());
    assert!(two.blend(&[0.5, f64::INFINITY]).is_err());
    // A valid call still works after the errors.
    assert!(two.blend(&[0.5, 0.25]).is_ok());
}

/// A bent, compatible target moved off the affine space by a non-affine wiggle of 1e-6 ×
/// the diagonal (the size of the least-squares residual of a `deform` output of a
/// near-planar mesh).
fn near_compatible_target(p: &PolyMesh) -> PolyMesh {
    let q = deformed(p, 30.0);
    let diag = bounding_box_diagonal(&p.positions);
    let wiggled = q
        .positions
        .iter()
        .enumerate()
        .map(|(v, x)| {
            let s = |k: f64| (v as f64 * k).sin();
            x + Vec3::new(s(1.3), s(2.1), s(0.7)) * 1e-6 * diag
        })
        .collect();
    q.with_positions(wiggled).unwrap()
}

#[test]
fn endpoints_are_exact_for_a_target_off_the_affine_space() {
    let p = saddle();
    let q = near_compatible_target(&p);
    let diag = bounding_box_diagonal(&p.positions);
    let mut exact =
        Interpolator::new(&p, std::slice::from_ref(&q), &InterpOptions::default()).unwrap();
    assert_eq!(exact.endpoints(), Endpoints::Exact);
    let mut compat = Interpolator::new(
        &p,
        std::slice::from_ref(&q),
        &InterpOptions {
            endpoints: Endpoints::Compatible,
            ..Default::default()
        },
    )
    .unwrap();
    // The compatible projection misses the target by about the wiggle, and says so.
    let c1 = compat.frame(1.0).unwrap();
    let miss = max_dist(&c1.positions, &q.positions) / diag;
    assert!(miss > 1e-7 && miss < 1e-5, "{miss:e}");
    assert!(
        c1.max_constraint_error <= 1e-10,
        "{:e}",
        c1.max_constraint_error
    );
    let reported = compat.target_distance(0).unwrap();
    assert!(
        (reported - miss).abs() <= 1e-3 * miss,
        "{reported:e} vs {miss:e}"
    );
    assert_eq!(exact.target_distance(0).unwrap(), reported);
    // Exact endpoints: t = 1 is the target to round-off, t = 0 the source.
    let e1 = exact.frame(1.0).unwrap();
    let err1 = max_dist(&e1.positions, &q.positions) / diag;
    assert!(err1 <= 1e-13, "t = 1: {err1:e}");
    // ... and it carries the target's own incompatibility, which is reported.
    assert!(
        e1.max_constraint_error > 1e-8,
        "{:e}",
        e1.max_constraint_error
    );
    let e0 = exact.frame(0.0).unwrap();
    let err0 = max_dist(&e0.positions, &p.positions) / diag;
    assert!(err0 <= 1e-10, "t = 0: {err0:e}");
    // In between (and beyond) the residual is carried linearly in t.
    for t in [0.5, 1.5, -0.5] {
        let e = exact.frame(t).unwrap();
        let c = compat.frame(t).unwrap();
        for v in 0..p.num_vertices() {
            let want = c.positions[v] + (q.positions[v] - c1.positions[v]) * t;
            let d = (e.positions[v] - want).norm() / diag;
            assert!(d <= 1e-10, "t = {t}, vertex {v}: {d:e}");
        }
    }
}
