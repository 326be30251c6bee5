//! `polyaffine convert`: a small polygon soup becomes one welded, consistently oriented
//! mesh; plain conversion keeps everything; bad input exits 2 and writes nothing.

use polyaffine::info::MeshInfo;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli-convert")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyaffine"))
        .args(args)
        .output()
        .unwrap()
}

/// A 2 × 2 grid of unit quads in z = 0 as a soup: each quad has its own four vertices
/// (16 in all), quad 3 is wound the other way, and a 17th vertex is unused.
fn soup_off() -> String {
    let mut s = String::from("OFF\n17 4 0\n");
    let mut faces = String::new();
    for (k, (i, j)) in [(0, 0), (1, 0), (0, 1), (1, 1)].into_iter().enumerate() {
        for (dx, dy) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            s += &format!("{} {} 0\n", i + dx, j + dy);
        }
        let v = 4 * k;
        if k == 3 {
            faces += &format!("4 {} {} {} {}\n", v + 3, v + 2, v + 1, v);
        } else {
            faces += &format!("4 {} {} {} {}\n", v, v + 1, v + 2, v + 3);
        }
    }
    s += "5 5 5\n";
    s + &faces
}

fn info(path: &Path) -> MeshInfo {
    let m = polyaffine::io::read_mesh(path).unwrap();
    MeshInfo::compute(&m.mesh, m.one_based)
}

#[test]
fn a_soup_becomes_one_oriented_mesh() {
    let dir = temp_dir("soup");
    let input = dir.join("soup.off");
    std::fs::write(&input, soup_off()).unwrap();
    let before = info(&input);
    assert_eq!(
        (before.vertices, before.components, before.boundary_loops),
        (17, 4, 4)
    );

    let out = dir.join("grid.ply");
    let o = run(&[
        "convert".as_ref(),
        input.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
        "--weld".as_ref(),
        "1e-9".as_ref(),
        "--drop-unused".as_ref(),
        "--orient".as_ref(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("welded 17 -> 10 vertices"), "{err}");
    assert!(
        err.contains("dropped 1 unused") && err.contains("flipped 1 faces"),
        "{err}"
    );
    let after = info(&out);
    // The 3 × 3 grid of points, one disc: 9 vertices, 12 edges, χ = 1, one boundary loop
    // of 8 edges, every interior edge wound consistently.
    assert_eq!(
        (
            after.vertices,
            after.faces,
            after.edges,
            after.euler_characteristic
        ),
        (9, 4, 12, 1)
    );
    assert_eq!(
        (after.components, after.boundary_loops, after.boundary_edges),
        (1, 1, 8)
    );
    assert_eq!((after.inconsistent_edges, after.unused_vertices), (0, 0));
    let mesh = polyaffine::io::read_mesh(&out).unwrap().mesh;
    let mut points: Vec<[i64; 3]> = mesh
        .positions
        .iter()
        .map(|p| [p.x as i64, p.y as i64, p.z as i64])
        .collect();
    points.sort();
    let mut want: Vec<[i64; 3]> = (0..3)
        .flat_map(|x| (0..3).map(move |y| [x, y, 0]))
        .collect();
    want.sort();
    assert_eq!(points, want);
    // Welding alone leaves the winding as it was (one face still disagrees: 2 edges).
    let welded = dir.join("welded.obj");
    let o = run(&[
        "convert".as_ref(),
        input.as_os_str(),
        "-o".as_ref(),
        welded.as_os_str(),
        "--weld".as_ref(),
        "1e-9".as_ref(),
    ]);
    assert!(o.status.success());
    let w = info(&welded);
    assert_eq!(
        (w.vertices, w.unused_vertices, w.inconsistent_edges),
        (10, 1, 2)
    );
}

#[test]
fn plain_conversion_keeps_every_vertex_and_face() {
    let dir = temp_dir("plain");
    let input = dir.join("soup.off");
    std::fs::write(&input, soup_off()).unwrap();
    let out = dir.join("soup.obj");
    let o = run(&[
        "convert".as_ref(),
        input.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = polyaffine::io::read_mesh(&input).unwrap().mesh;
    let b = polyaffine::io::read_mesh(&out).unwrap().mesh;
    assert_eq!(a.positions, b.positions);
    let faces = |m: &polyaffine::PolyMesh| m.faces().iter().map(|f| f.to_vec()).collect::<Vec<_>>();
    assert_eq!(faces(&a), faces(&b));
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = temp_dir("bad");
    let input = dir.join("soup.off");
    let text = soup_off();
    std::fs::write(&input, &text).unwrap();
    let out = dir.join("out.obj");
    let stl = dir.join("out.stl");
    let cases: Vec<(Vec<&std::ffi::OsStr>, &str)> = vec![
        // The input as the output: refused, input untouched.
        (
            vec![input.as_os_str(), "-o".as_ref(), input.as_os_str()],
            "refusing to overwrite",
        ),
        (
            vec!["missing.off".as_ref(), "-o".as_ref(), out.as_os_str()],
            "missing.off",
        ),
        (
            vec![input.as_os_str(), "-o".as_ref(), stl.as_os_str()],
            ".stl",
        ),
        (
            vec![
                input.as_os_str(),
                "-o".as_ref(),
                out.as_os_str(),
                "--weld=-1".as_ref(),
            ],
            "--weld",
        ),
    ];
    for (args, says) in cases {
        let mut a: Vec<&std::ffi::OsStr> = vec!["convert".as_ref()];
        a.extend(args);
        let o = run(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(says), "{a:?}: {err}");
    }
    // A malformed file: a face naming vertex 99.
    let broken = dir.join("broken.off");
    std::fs::write(&broken, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n").unwrap();
    let o = run(&[
        "convert".as_ref(),
        broken.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("broken.off"));
    assert!(!out.exists() && !stl.exists());
    assert_eq!(std::fs::read_to_string(&input).unwrap(), text);
    // Only the two inputs are in the directory: no temporary files left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
}
