//! Per-handle targets: `Deformer::set_handle_transform` / `set_handle_positions` move one
//! handle group and `solve_current` solves with them, the same as `solve` with the flat
//! target list built by hand.

use nalgebra::Rotation3;
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::RevolutionParams;
use polyaffine::setup::{HandleTransform, ResolvedSetup, Setup};
use polyaffine::{Error, PolyMesh, Topology, Vec3};

/// The default vase with its bottom ring (loop 0) held and its top ring (loop 1) a handle.
fn vase() -> (PolyMesh, ResolvedSetup) {
    let vase = RevolutionParams::default().build().unwrap();
    let topo = Topology::new(vase.faces(), vase.num_vertices());
    let setup = Setup::from_json(r#"{"handles": [{"boundary_loop": 0}, {"boundary_loop": 1}]}"#)
        .unwrap()
        .resolve(&vase, &topo)
        .unwrap();
    (vase, setup)
}

fn deformer(mesh: &PolyMesh, setup: &ResolvedSetup) -> Deformer {
    let options = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    Deformer::new(mesh, setup, &options).unwrap()
}

#[test]
fn set_handle_transform_moves_one_group_like_a_hand_built_target_list() {
    let (mesh, setup) = vase();
    let mut d = deformer(&mesh, &setup);
    assert_eq!(d.num_handles(), 2);
    assert_eq!(d.handle(0), Some(setup.handles[0].vertices.as_slice()));
    assert_eq!(d.handle(1), Some(setup.handles[1].vertices.as_slice()));
    assert_eq!(d.handle(2), None);
    // At construction the targets are the setup's (both handles hold: their identity
    // transforms give the rest positions, up to round-off).
    assert_eq!(d.handle_targets(), d.targets_from_setup(&setup).as_slice());
    for (&v, t) in d.handle_vertices().iter().zip(d.handle_targets()) {
        assert!((t - mesh.positions[v]).norm() <= 1e-15);
    }

    let top = &setup.handles[1].vertices;
    let centre = top.iter().map(|&v| mesh.positions[v]).sum::<Vec3>() / top.len() as f64;
    let turn = HandleTransform {
        center: centre,
        scale: 1.1,
        rotation: Rotation3::from_axis_angle(&Vec3::z_axis(), 0.3),
        translation: Vec3::new(0.0, 0.0, 0.5),
    };
    // Set twice: the transform applies to the rest positions, it does not compound.
    d.set_handle_transform(1, &turn).unwrap();
    d.set_handle_transform(1, &turn).unwrap();
    let by_handle = d.solve_current().unwrap();

    // The same edit as one flat list in handle_vertices() order, on a fresh deformer.
    let mut fresh = deformer(&mesh, &setup);
    let mut flat = fresh.targets_from_setup(&setup);
    for (&v, t) in fresh.handle_vertices().iter().zip(&mut flat) {
        if top.contains(&v) {
            *t = turn.apply(mesh.positions[v]);
        }
    }
    let by_list = fresh.solve(&flat).unwrap();
    assert_eq!(d.handle_targets(), flat.as_slice());
    assert_eq!(by_handle.positions, by_list.positions);
    // The top ring went where the transform sends it; the bottom ring stayed.
    for &v in top {
        assert!((by_handle.positions[v] - turn.apply(mesh.positions[v])).norm() <= 1e-9);
    }
    for &v in &setup.handles[0].vertices {
        assert!((by_handle.positions[v] - mesh.positions[v]).norm() <= 1e-9);
    }
}

#[test]
fn set_handle_positions_sets_one_group_and_checks_its_size() {
    let (mesh, setup) = vase();
    let mut d = deformer(&mesh, &setup);
    let top = setup.handles[1].vertices.clone();
    let lifted: Vec<Vec3> = top
        .iter()
        .map(|&v| mesh.positions[v] + Vec3::new(0.0, 0.0, 1.0))
        .collect();
    d.set_handle_positions(1, &lifted).unwrap();
    let n0 = setup.handles[0].vertices.len();
    assert_eq!(&d.handle_targets()[n0..], lifted.as_slice());
    let s = d.solve_current().unwrap();
    // A vertical stretch of a surface of revolution stays in the affine space: exact.
    assert!(
        s.report.max_handle_error <= 1e-9,
        "{}",
        s.report.max_handle_error
    );
    assert!(s.report.output_planarity.max <= 1e-8);

    match d.set_handle_positions(1, &lifted[1..]) {
        Err(Error::InvalidSetup { message, .. }) => assert!(
            message.contains(&format!(
                "{} positions for {} vertices",
                top.len() - 1,
                top.len()
            )),
            "{message}"
        ),
        other => panic!("expected InvalidSetup, got {other:?}"),
    }
    let identity = HandleTransform::identity(Vec3::zeros());
    match d.set_handle_transform(2, &identity) {
        Err(Error::InvalidSetup { message, .. }) => {
            assert_eq!(message, "handle 2 does not exist (the setup has 2 handles)")
        }
        other => panic!("expected InvalidSetup, got {other:?}"),
    }
    // A failed call changes nothing.
    assert_eq!(&d.handle_targets()[n0..], lifted.as_slice());
}
