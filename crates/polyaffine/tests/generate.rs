//! The exactly planar generators: planarity (the paper's measure, in percent) at round-off
//! level, the documented counts and topology, consistent orientation, and errors (not
//! panics) for bad parameters.

use polyaffine::generate::{
    ConvexSurface, MixedParams, PlanarHexParams, PolygonMixParams, RevolutionParams, TorusParams,
    TranslationalParams, revolution, revolution_closed, revolution_with_poles, translational_net,
};
use polyaffine::quality::{face_normal, face_planarity};
use polyaffine::{Error, PolyMesh, Topology, Vec3};
use std::collections::BTreeMap;

/// The brief's bound: every face at most 1e-10 % (the paper's planarity).
const PLANARITY_BOUND: f64 = 1e-10;

/// What a generated mesh must look like.
struct Expect {
    vertices: usize,
    faces: usize,
    /// degree -> number of faces
    degrees: Vec<(usize, usize)>,
    boundary_loops: usize,
    chi: i64,
}

fn degrees(mesh: &PolyMesh) -> BTreeMap<usize, usize> {
    let mut h = BTreeMap::new();
    for f in 0..mesh.num_faces() {
        *h.entry(mesh.faces().degree(f)).or_insert(0) += 1;
    }
    h
}

/// Checks everything common to all generators and returns the maximal planarity.
fn check(name: &str, mesh: &PolyMesh, e: &Expect) -> f64 {
    assert_eq!(mesh.num_vertices(), e.vertices, "{name}: vertex count");
    assert_eq!(mesh.num_faces(), e.faces, "{name}: face count");
    let want: BTreeMap<usize, usize> = e.degrees.iter().copied().collect();
    assert_eq!(degrees(mesh), want, "{name}: face degrees");

    let planarity = face_planarity(mesh);
    let max = planarity.iter().copied().fold(0.0, f64::max);
    assert!(
        max <= PLANARITY_BOUND,
        "{name}: planarity max {max:e} % exceeds {PLANARITY_BOUND:e} %"
    );

    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    assert_eq!(topo.num_components, 1, "{name}: components");
    assert_eq!(
        topo.boundary_loops.len(),
        e.boundary_loops,
        "{name}: boundary loops"
    );
    assert_eq!(
        topo.euler_characteristic(),
        e.chi,
        "{name}: Euler characteristic"
    );
    assert!(
        topo.non_manifold_edges.is_empty(),
        "{name}: non-manifold edges"
    );
    assert!(
        topo.non_manifold_vertices.is_empty(),
        "{name}: non-manifold vertices"
    );
    assert!(
        topo.inconsistent_edges.is_empty(),
        "{name}: inconsistent edges"
    );
    assert!(mesh.unused_vertices().is_empty(), "{name}: unused vertices");
    assert!(
        mesh.degenerate_faces().is_empty(),
        "{name}: degenerate faces"
    );
    max
}

/// Every face normal has a positive component along `dir(face centroid)`.
fn assert_normals(name: &str, mesh: &PolyMesh, dir: impl Fn(Vec3) -> Vec3) {
    for f in 0..mesh.num_faces() {
        let c = polyaffine::quality::face_centroid(mesh, f);
        let n = face_normal(mesh, f);
        assert!(
            n.dot(&dir(c)) > 0.0,
            "{name}: face {f} normal {n:?} points the wrong way at {c:?}"
        );
    }
}

fn assert_setup_error<T: std::fmt::Debug>(what: &str, r: polyaffine::Result<T>) {
    match r {
        Err(Error::InvalidSetup { message, .. }) => {
            assert!(!message.is_empty(), "{what}: empty message")
        }
        other => panic!("{what}: expected InvalidSetup, got {other:?}"),
    }
}

// ---------------------------------------------------------------- translational

#[test]
fn translational_small_and_medium() {
    for (nx, ny) in [(1, 1), (3, 2), (40, 30), (150, 120)] {
        let p = TranslationalParams {
            nx,
            ny,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        let e = Expect {
            vertices: (nx + 1) * (ny + 1),
            faces: nx * ny,
            degrees: vec![(4, nx * ny)],
            boundary_loops: 1,
            chi: 1,
        };
        check(&format!("translational {nx}x{ny}"), &mesh, &e);
        assert_eq!(p.num_faces(), mesh.num_faces());
        assert_eq!(p.num_vertices(), mesh.num_vertices());
        assert_normals("translational", &mesh, |_| Vec3::z());
        // It really is curved (a saddle), not a flat grid.
        let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
        if nx >= 2 && ny >= 2 {
            assert!(hi.z - lo.z > 0.2, "the default surface is not flat");
        }
    }
}

#[test]
fn translational_vertices_are_f_plus_g() {
    // The height is exactly a·x² + b·y² as one rounded sum of precomputed terms.
    let p = TranslationalParams {
        nx: 7,
        ny: 5,
        a: 0.7,
        b: 0.3,
        ..Default::default()
    };
    let mesh = p.build().unwrap();
    for q in &mesh.positions {
        assert_eq!(q.z, p.a * q.x * q.x + p.b * q.y * q.y);
    }
    let (lo, hi) = polyaffine::quality::bounding_box(&mesh.positions);
    assert_eq!((lo.x, hi.x, lo.y, hi.y), (-1.0, 1.0, -1.0, 1.0));
}

#[test]
fn translational_non_uniform_spacing() {
    for grading in [3.0, -2.5, 20.0] {
        let p = TranslationalParams {
            nx: 30,
            ny: 25,
            grading,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        check(
            &format!("graded translational k={grading}"),
            &mesh,
            &Expect {
                vertices: 31 * 26,
                faces: 750,
                degrees: vec![(4, 750)],
                boundary_loops: 1,
                chi: 1,
            },
        );
        // The spacing really varies: the first and the middle x-steps differ.
        let x: Vec<f64> = (0..=30).map(|i| mesh.positions[i].x).collect();
        let (first, mid) = (x[1] - x[0], x[16] - x[15]);
        if grading > 0.0 {
            assert!(first > 2.0 * mid, "k={grading}: {first} vs {mid}");
        } else {
            assert!(mid > 2.0 * first, "k={grading}: {first} vs {mid}");
        }
        assert!(x.windows(2).all(|w| w[1] > w[0]));
    }
}

#[test]
fn translational_net_of_space_curves() {
    // Two arbitrary space curves: every quad is still a parallelogram.
    let c: Vec<Vec3> = (0..25)
        .map(|i| {
            let t = i as f64 * 0.1;
            Vec3::new(t, 0.3 * t.sin(), 0.2 * (2.0 * t).cos())
        })
        .collect();
    let d: Vec<Vec3> = (0..17)
        .map(|j| {
            let t = j as f64 * 0.12;
            Vec3::new(0.1 * t * t, t, 0.4 * t.sin())
        })
        .collect();
    let mesh = translational_net(&c, &d).unwrap();
    check(
        "translational net",
        &mesh,
        &Expect {
            vertices: 25 * 17,
            faces: 24 * 16,
            degrees: vec![(4, 384)],
            boundary_loops: 1,
            chi: 1,
        },
    );
    // Parallelograms: opposite edges are equal vectors up to round-off.
    for f in 0..mesh.num_faces() {
        let q: Vec<Vec3> = mesh.face_points(f).collect();
        assert!(((q[1] - q[0]) - (q[2] - q[3])).norm() < 1e-14);
    }
}

#[test]
fn translational_bad_parameters() {
    let ok = TranslationalParams::default();
    for (what, p) in [
        (
            "nx = 0",
            TranslationalParams {
                nx: 0,
                ..ok.clone()
            },
        ),
        (
            "ny = 0",
            TranslationalParams {
                ny: 0,
                ..ok.clone()
            },
        ),
        (
            "size_x = 0",
            TranslationalParams {
                size_x: 0.0,
                ..ok.clone()
            },
        ),
        (
            "size_y < 0",
            TranslationalParams {
                size_y: -1.0,
                ..ok.clone()
            },
        ),
        (
            "size_x NaN",
            TranslationalParams {
                size_x: f64::NAN,
                ..ok.clone()
            },
        ),
        (
            "a NaN",
            TranslationalParams {
                a: f64::NAN,
                ..ok.clone()
            },
        ),
        (
            "b inf",
            TranslationalParams {
                b: f64::INFINITY,
                ..ok.clone()
            },
        ),
        (
            "grading 1000",
            TranslationalParams {
                grading: 1000.0,
                ..ok.clone()
            },
        ),
        (
            "grading NaN",
            TranslationalParams {
                grading: f64::NAN,
                ..ok.clone()
            },
        ),
        (
            "huge",
            TranslationalParams {
                nx: usize::MAX,
                ny: 3,
                ..ok.clone()
            },
        ),
        (
            "over the limit",
            TranslationalParams {
                nx: 100_000,
                ny: 100_000,
                ..ok.clone()
            },
        ),
    ] {
        assert_setup_error(what, p.build());
    }
    let line = [Vec3::zeros(), Vec3::x()];
    assert_setup_error("one point", translational_net(&line[..1], &line));
    assert_setup_error(
        "parallel curves",
        translational_net(&line, &[Vec3::zeros(), 2.0 * Vec3::x()]),
    );
    assert_setup_error(
        "repeated point",
        translational_net(&[Vec3::zeros(), Vec3::zeros()], &[Vec3::zeros(), Vec3::y()]),
    );
    assert_setup_error(
        "NaN point",
        translational_net(&[Vec3::zeros(), Vec3::new(f64::NAN, 0.0, 0.0)], &line),
    );
}

// ---------------------------------------------------------------- revolution

#[test]
fn revolution_small_and_medium() {
    for (rings, segments) in [(1, 3), (4, 7), (30, 64), (200, 400)] {
        let p = RevolutionParams {
            rings,
            segments,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        let f = rings * segments;
        check(
            &format!("revolution {rings}x{segments}"),
            &mesh,
            &Expect {
                vertices: (rings + 1) * segments,
                faces: f,
                degrees: vec![(4, f)],
                boundary_loops: 2,
                chi: 0,
            },
        );
        assert_eq!((p.num_faces(), p.num_vertices()), (f, mesh.num_vertices()));
        // Outward: away from the axis (the profile runs upward).
        assert_normals("revolution", &mesh, |c| Vec3::new(c.x, c.y, 0.0));
    }
}

#[test]
fn revolution_trapezoids_are_isosceles() {
    let profile = [(1.0, 0.0), (1.5, 0.4), (0.7, 1.1), (0.9, 2.0)];
    let mesh = revolution(&profile, 9).unwrap();
    for f in 0..mesh.num_faces() {
        let q: Vec<Vec3> = mesh.face_points(f).collect();
        // The legs (meridian edges) have equal length; the horizontal edges are parallel.
        assert!(((q[2] - q[1]).norm() - (q[3] - q[0]).norm()).abs() < 1e-14);
        assert!((q[1] - q[0]).cross(&(q[2] - q[3])).norm() < 1e-14);
    }
}

#[test]
fn torus_is_a_closed_pq_mesh_of_genus_one() {
    for (segments, minor) in [(3, 3), (12, 8), (96, 48)] {
        let p = TorusParams {
            segments,
            minor_segments: minor,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        let f = segments * minor;
        check(
            &format!("torus {segments}x{minor}"),
            &mesh,
            &Expect {
                vertices: f,
                faces: f,
                degrees: vec![(4, f)],
                boundary_loops: 0,
                chi: 0,
            },
        );
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        assert_eq!(topo.genus(mesh.faces()), 1);
        assert_eq!(topo.num_edges(), 2 * f);
        // Outward: away from the core circle of radius R.
        // Outward: away from the core polygon. A face's centroid lies at radius
        // r̄·cos(π/n) in its symmetry plane, so the matching core point is at R·cos(π/n);
        // then (centroid − core point) · normal = cos(π/n)·ρ²·sin(Δφ)/… > 0.
        let r = p.major_radius * (std::f64::consts::PI / segments as f64).cos();
        assert_normals("torus", &mesh, |c| {
            let rho = (c.x * c.x + c.y * c.y).sqrt();
            Vec3::new(c.x - r * c.x / rho, c.y - r * c.y / rho, c.z)
        });
    }
}

#[test]
fn revolution_closed_with_any_meridian_polygon() {
    // A closed, non-convex meridian (a "bean"); trapezoids stay planar.
    let profile: Vec<(f64, f64)> = (0..11)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 11.0;
            (2.0 + (0.5 + 0.2 * (3.0 * a).cos()) * a.cos(), 0.8 * a.sin())
        })
        .collect();
    let mesh = revolution_closed(&profile, 20).unwrap();
    check(
        "closed bean",
        &mesh,
        &Expect {
            vertices: 220,
            faces: 220,
            degrees: vec![(4, 220)],
            boundary_loops: 0,
            chi: 0,
        },
    );
}

#[test]
fn revolution_bad_parameters() {
    let p = [(1.0, 0.0), (1.0, 1.0)];
    assert_setup_error("2 segments", revolution(&p, 2));
    assert_setup_error("one point", revolution(&p[..1], 8));
    assert_setup_error("empty", revolution(&[], 8));
    assert_setup_error("negative radius", revolution(&[(-1.0, 0.0), (1.0, 1.0)], 8));
    assert_setup_error(
        "pole without poles",
        revolution(&[(0.0, 0.0), (1.0, 1.0)], 8),
    );
    assert_setup_error("NaN", revolution(&[(f64::NAN, 0.0), (1.0, 1.0)], 8));
    assert_setup_error("inf z", revolution(&[(1.0, f64::INFINITY), (1.0, 1.0)], 8));
    assert_setup_error(
        "repeat",
        revolution(&[(1.0, 0.0), (1.0, 0.0), (1.0, 1.0)], 8),
    );
    assert_setup_error("closed with 2 points", revolution_closed(&p, 8));
    assert_setup_error(
        "closed with a pole",
        revolution_closed(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], 8),
    );
    assert_setup_error(
        "closed wrap repeat",
        revolution_closed(&[(1.0, 0.0), (2.0, 0.0), (1.0, 1.0), (1.0, 0.0)], 8),
    );
    assert_setup_error(
        "interior pole",
        revolution_with_poles(&[(1.0, 0.0), (0.0, 1.0), (1.0, 2.0)], 8),
    );
    assert_setup_error(
        "all on the axis",
        revolution_with_poles(&[(0.0, 0.0), (0.0, 1.0)], 8),
    );
    let ok = RevolutionParams::default();
    assert_setup_error(
        "rings 0",
        RevolutionParams {
            rings: 0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "segments 2",
        RevolutionParams {
            segments: 2,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "radius 0",
        RevolutionParams {
            radius: 0.0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "height NaN",
        RevolutionParams {
            height: f64::NAN,
            ..ok
        }
        .build(),
    );
    let t = TorusParams::default();
    assert_setup_error(
        "self-intersecting torus",
        TorusParams {
            minor_radius: 1.0,
            ..t.clone()
        }
        .build(),
    );
    assert_setup_error(
        "minor 2",
        TorusParams {
            minor_segments: 2,
            ..t.clone()
        }
        .build(),
    );
    assert_setup_error(
        "R NaN",
        TorusParams {
            major_radius: f64::NAN,
            ..t
        }
        .build(),
    );
}

// ---------------------------------------------------------------- mixed

#[test]
fn mixed_dome_and_sphere() {
    for (rings, segments) in [(2, 3), (5, 12), (60, 200)] {
        let n = segments;
        let dome = MixedParams {
            rings,
            segments,
            ..Default::default()
        };
        let mesh = dome.build().unwrap();
        check(
            &format!("dome {rings}x{segments}"),
            &mesh,
            &Expect {
                vertices: rings * n + 1,
                faces: rings * n,
                degrees: vec![(3, n), (4, (rings - 1) * n)],
                boundary_loops: 1,
                chi: 1,
            },
        );
        assert_eq!(dome.num_vertices(), mesh.num_vertices());
        assert_normals("dome", &mesh, |c| c);

        let sphere = MixedParams {
            rings: rings + 1,
            closed: true,
            ..dome
        };
        let mesh = sphere.build().unwrap();
        check(
            &format!("sphere {}x{segments}", rings + 1),
            &mesh,
            &Expect {
                vertices: rings * n + 2,
                faces: (rings + 1) * n,
                degrees: vec![(3, 2 * n), (4, (rings - 1) * n)],
                boundary_loops: 0,
                chi: 2,
            },
        );
        assert_eq!(sphere.num_vertices(), mesh.num_vertices());
        assert_eq!(sphere.num_triangles(), 2 * n);
        assert_normals("sphere", &mesh, |c| c);
        // All vertices on the sphere.
        for p in &mesh.positions {
            assert!((p.norm() - sphere.radius).abs() < 1e-14);
        }
    }
}

#[test]
fn mixed_bad_parameters() {
    let ok = MixedParams::default();
    assert_setup_error(
        "dome rings 1",
        MixedParams {
            rings: 1,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "sphere rings 2",
        MixedParams {
            rings: 2,
            closed: true,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "segments 0",
        MixedParams {
            segments: 0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error("radius -1", MixedParams { radius: -1.0, ..ok }.build());
}

// ---------------------------------------------------------------- planar hexagons

fn hex_counts(nx: usize, ny: usize) -> (usize, usize) {
    let p = PlanarHexParams {
        nx,
        ny,
        ..Default::default()
    };
    (p.num_vertices(), p.num_faces())
}

#[test]
fn planar_hex_on_paraboloid_and_sphere() {
    let surfaces = [
        ConvexSurface::Paraboloid { a: 1.0, b: 0.6 },
        ConvexSurface::Paraboloid { a: 4.0, b: 0.25 },
        ConvexSurface::Sphere { radius: 1.0 },
    ];
    for surface in surfaces {
        for (nx, ny) in [(1, 1), (1, 4), (4, 1), (3, 2), (20, 17), (120, 110)] {
            let p = PlanarHexParams {
                nx,
                ny,
                size: 2.0,
                surface,
            };
            let mesh = p.build().unwrap();
            let (v, f) = hex_counts(nx, ny);
            let name = format!("planar hex {nx}x{ny} on {surface:?}");
            let max = check(
                &name,
                &mesh,
                &Expect {
                    vertices: v,
                    faces: f,
                    degrees: vec![(6, f)],
                    boundary_loops: 1,
                    chi: 1,
                },
            );
            assert!(max.is_finite());
            // Faces are convex, and wound counter-clockwise seen from +z (into the bowl).
            for f in 0..mesh.num_faces() {
                let q: Vec<Vec3> = mesh.face_points(f).collect();
                let n = face_normal(&mesh, f);
                assert!(n.z > 0.0, "{name}: face {f} faces down");
                for k in 0..q.len() {
                    let (a, b, c) = (q[k], q[(k + 1) % 6], q[(k + 2) % 6]);
                    assert!(
                        (b - a).cross(&(c - b)).dot(&n) > 0.0,
                        "{name}: face {f} not convex"
                    );
                }
            }
            // The mesh hugs the surface: dual vertices sit just below it (tangent planes
            // of a convex surface lie under it). On the paraboloid the gap is exact: in
            // the lattice metric w = K^{1/2}u it is ½|w − w_i|² for the dual vertex w of a
            // lattice triangle with corner w_i, i.e. ½ (s/√3)² = s²/6 (s = lattice step).
            let s = p.size / (nx as f64 + 1.5);
            for q in &mesh.positions {
                let below = match surface {
                    ConvexSurface::Paraboloid { a, b } => {
                        0.5 * (a * q.x * q.x + b * q.y * q.y) - q.z
                    }
                    ConvexSurface::Sphere { radius } => {
                        (q - Vec3::new(0.0, 0.0, radius)).norm() - radius
                    }
                };
                match surface {
                    ConvexSurface::Paraboloid { .. } => assert!(
                        (below - s * s / 6.0).abs() < 1e-12,
                        "{name}: gap {below} instead of s²/6 = {}",
                        s * s / 6.0
                    ),
                    // The stereographic lift shrinks the lattice, so the gap is smaller.
                    ConvexSurface::Sphere { radius } => assert!(
                        below > 0.0 && below < s * s / radius,
                        "{name}: gap {below} for s = {s}"
                    ),
                }
            }
        }
    }
}

#[test]
fn planar_hex_vertex_formula() {
    // Euler: a disk of F hexagons with V vertices has E = V + F − 1 edges.
    for (nx, ny) in [(1, 1), (2, 1), (1, 2), (5, 3), (7, 8)] {
        let p = PlanarHexParams {
            nx,
            ny,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        assert_eq!(mesh.num_vertices(), p.num_vertices(), "{nx}x{ny}");
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        assert_eq!(topo.num_edges(), p.num_vertices() + p.num_faces() - 1);
        assert_eq!(p.num_vertices(), 2 * (nx * ny + nx + ny));
        assert_eq!(topo.num_boundary_edges(), 4 * (nx + ny) - 2);
    }
}

#[test]
fn planar_hex_bad_parameters() {
    let ok = PlanarHexParams::default();
    assert_setup_error(
        "nx 0",
        PlanarHexParams {
            nx: 0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "ny 0",
        PlanarHexParams {
            ny: 0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "size 0",
        PlanarHexParams {
            size: 0.0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "size NaN",
        PlanarHexParams {
            size: f64::NAN,
            ..ok.clone()
        }
        .build(),
    );
    for surface in [
        ConvexSurface::Paraboloid { a: 0.0, b: 1.0 },
        ConvexSurface::Paraboloid { a: 1.0, b: -1.0 },
        ConvexSurface::Paraboloid {
            a: f64::NAN,
            b: 1.0,
        },
        ConvexSurface::Sphere { radius: 0.0 },
        ConvexSurface::Sphere {
            radius: f64::INFINITY,
        },
        // Too small for the lattice: it would leave the lower hemisphere.
        ConvexSurface::Sphere { radius: 0.3 },
    ] {
        assert_setup_error(
            &format!("{surface:?}"),
            PlanarHexParams {
                surface,
                ..ok.clone()
            }
            .build(),
        );
    }
}

// ---------------------------------------------------------------- polygon mix

#[test]
fn polygon_mix_quads_hexagons_octagons() {
    for (nx, ny) in [(2, 2), (2, 5), (6, 5), (60, 40)] {
        let p = PolygonMixParams {
            nx,
            ny,
            ..Default::default()
        };
        let mesh = p.build().unwrap();
        let (oct, hex, sq) = ((nx - 1) * (ny - 1), 2 * (nx - 1) + 2 * (ny - 1), nx * ny);
        let name = format!("polygon mix {nx}x{ny}");
        check(
            &name,
            &mesh,
            &Expect {
                vertices: 4 * nx * ny + 2 * (nx + ny),
                faces: oct + hex + sq,
                degrees: vec![(4, sq), (6, hex), (8, oct)],
                boundary_loops: 1,
                chi: 1,
            },
        );
        assert_eq!(p.num_faces(), mesh.num_faces());
        assert_eq!(p.num_vertices(), mesh.num_vertices());
        // One plane, tilted out of every coordinate plane; all normals alike.
        let n0 = face_normal(&mesh, 0);
        assert!(n0.iter().all(|c| c.abs() > 0.1), "{name}: normal {n0:?}");
        assert_normals(&name, &mesh, |_| n0);
        // Regular polygons: every edge has the same length.
        for f in 0..mesh.num_faces() {
            let q: Vec<Vec3> = mesh.face_points(f).collect();
            let d = q.len();
            for k in 0..d {
                let len = (q[(k + 1) % d] - q[k]).norm();
                // Hexagons have one long cut edge (the octagon's width) and two half edges.
                let ok = (len - p.edge).abs() < 1e-13
                    || (d == 6
                        && ((len - p.edge / 2.0).abs() < 1e-13
                            || (len - p.edge * (1.0 + 2f64.sqrt())).abs() < 1e-13));
                assert!(ok, "{name}: face {f} edge {k} has length {len}");
            }
        }
    }
}

#[test]
fn polygon_mix_flat_and_bad_parameters() {
    let flat = PolygonMixParams {
        rotation: [0.0; 3],
        ..Default::default()
    }
    .build()
    .unwrap();
    assert!(flat.positions.iter().all(|p| p.z == 0.0));
    let ok = PolygonMixParams::default();
    assert_setup_error(
        "nx 1",
        PolygonMixParams {
            nx: 1,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "ny 0",
        PolygonMixParams {
            ny: 0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "edge 0",
        PolygonMixParams {
            edge: 0.0,
            ..ok.clone()
        }
        .build(),
    );
    assert_setup_error(
        "rotation NaN",
        PolygonMixParams {
            rotation: [0.0, f64::NAN, 0.0],
            ..ok
        }
        .build(),
    );
}

// ---------------------------------------------------------------- target face counts

#[test]
fn target_face_counts() {
    for target in [1, 7, 1000, 100_000, 1_000_000] {
        let t = TranslationalParams::default().with_target_faces(target);
        let r = RevolutionParams::default().with_target_faces(target);
        let o = TorusParams::default().with_target_faces(target);
        let d = MixedParams::default().with_target_faces(target);
        let s = MixedParams {
            closed: true,
            ..Default::default()
        }
        .with_target_faces(target);
        let h = PlanarHexParams::default().with_target_faces(target);
        let m = PolygonMixParams::default().with_target_faces(target);
        let counts = [
            t.num_faces(),
            r.num_faces(),
            o.num_faces(),
            d.num_faces(),
            s.num_faces(),
            h.num_faces(),
            m.num_faces(),
        ];
        for (k, &c) in counts.iter().enumerate() {
            assert!(c >= target, "generator {k}: {c} faces < {target}");
            // Not wildly over: within 5 % (plus the minimum sizes for tiny targets).
            assert!(
                c as f64 <= 1.05 * target as f64 + 30.0,
                "generator {k}: {c} faces for target {target}"
            );
        }
    }
}

#[test]
fn hundred_thousand_faces() {
    // Cheap enough in the test profile (well under a second each): build and check them.
    let t = TranslationalParams::default().with_target_faces(100_000);
    let mesh = t.build().unwrap();
    assert!(mesh.num_faces() >= 100_000);
    let max = face_planarity(&mesh).into_iter().fold(0.0, f64::max);
    assert!(max <= PLANARITY_BOUND, "translational 100k: {max:e}");

    let h = PlanarHexParams::default().with_target_faces(100_000);
    let mesh = h.build().unwrap();
    assert_eq!(mesh.num_faces(), h.num_faces());
    assert!(mesh.num_faces() >= 100_000);
    let max = face_planarity(&mesh).into_iter().fold(0.0, f64::max);
    assert!(max <= PLANARITY_BOUND, "planar hex 100k: {max:e}");

    let o = TorusParams::default().with_target_faces(100_000);
    let mesh = o.build().unwrap();
    assert!(mesh.num_faces() >= 100_000);
    let max = face_planarity(&mesh).into_iter().fold(0.0, f64::max);
    assert!(max <= PLANARITY_BOUND, "torus 100k: {max:e}");
}
