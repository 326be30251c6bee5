use polyaffine::deform::{DeformOptions, Deformer};
use polyaffine::setup::Setup;
use polyaffine::{PolyMesh, Topology, Vec3};

fn grid(nx: usize, ny: usize) -> PolyMesh {
    let mut pos = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let x = i as f64 / nx as f64 * 2.0;
            let y = j as f64 / ny as f64;
            pos.push(Vec3::new(x, y, 0.3 * x * x - 0.2 * y * y));
        }
    }
    let mut faces = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let a = j * (nx + 1) + i;
            faces.push(vec![a, a + 1, a + nx + 2, a + nx + 1]);
        }
    }
    PolyMesh::from_faces(pos, &faces).unwrap()
}

#[test]
fn smoke() {
    let mesh = grid(20, 10);
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::from_json(
        r#"{"roi":"all","relative":true,"handles":[
            {"box":{"min":[0,0,0],"max":[0.1,1,1]}},
            {"box":{"min":[0.9,0,0],"max":[1,1,1]},"rotate":{"axis":[0,1,0],"degrees":60}}]}"#,
    )
    .unwrap()
    .resolve(&mesh, &topo)
    .unwrap();
    let mut d = Deformer::new(&mesh, &setup, &DeformOptions::default()).unwrap();
    let t = d.targets_from_setup(&setup);
    let s = d.solve(&t).unwrap();
    eprintln!("{}", serde_json::to_string_pretty(&s.report).unwrap());
    assert!(s.report.output_planarity.max < 1e-8);
}

#[test]
fn smoke_single_handle() {
    let mesh = grid(20, 10);
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = Setup::from_json(
        r#"{"roi":"all","relative":true,"handles":[
            {"box":{"min":[0.9,0,0],"max":[1,1,1]},"rotate":{"axis":[0,1,1],"degrees":90}}]}"#,
    )
    .unwrap()
    .resolve(&mesh, &topo)
    .unwrap();
    let opts = DeformOptions {
        tol: 1e-10,
        max_iters: 200,
        ..Default::default()
    };
    let mut d = Deformer::new(&mesh, &setup, &opts).unwrap();
    let t = d.targets_from_setup(&setup);
    let s = d.solve(&t).unwrap();
    let mut r = s.report.clone();
    r.energy_history.truncate(20);
    eprintln!("{}", serde_json::to_string_pretty(&r).unwrap());
    assert!(s.report.output_planarity.max < 1e-8);
}
