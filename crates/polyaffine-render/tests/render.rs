//! Golden-free checks of the renderer: coverage of a known square, occlusion of two
//! interpenetrating faces, determinism, and the colour of faces of known planarity.

use polyaffine::{PolyMesh, Vec3};
use polyaffine_render::colormap::viridis;
use polyaffine_render::{BACKGROUND, ColorMode, Panel, RenderOptions, View, render};

/// Looking along +y at the xz plane: world x is screen right, world z is screen up.
const FRONT: View = View {
    azimuth_deg: 0.0,
    elevation_deg: 0.0,
};

fn options(color: ColorMode) -> RenderOptions {
    RenderOptions {
        width: 200,
        height: 160,
        view: FRONT,
        color,
        legend: false,
        columns: None,
    }
}

fn mesh(points: &[[f64; 3]], faces: &[Vec<usize>]) -> PolyMesh {
    PolyMesh::from_faces(points.iter().map(|&p| Vec3::from(p)).collect(), faces).unwrap()
}

fn luma(c: [u8; 3]) -> f64 {
    0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64
}

#[test]
fn a_square_covers_exactly_its_projection_with_dark_edges() {
    let square = mesh(
        &[
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 0.0, 2.0],
            [0.0, 0.0, 2.0],
        ],
        &[vec![0, 1, 2, 3]],
    );
    let pic = render(&[Panel::new(&square, "")], &options(ColorMode::None)).unwrap();
    let lo = pic.project(0, Vec3::new(0.0, 0.0, 2.0)); // top-left on screen
    let hi = pic.project(0, Vec3::new(2.0, 0.0, 0.0)); // bottom-right
    assert!(hi[0] - lo[0] > 100.0 && (hi[0] - lo[0] - (hi[1] - lo[1])).abs() < 1e-9);
    let (mut inside, mut outside) = (0, 0);
    // Everything in the panel's drawing area (the frame line lies outside it).
    let [ax, ay, aw, ah] = pic.panels[0].area;
    for y in ay..ay + ah {
        for x in ax..ax + aw {
            let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
            let depth_in = (cx - lo[0]).min(hi[0] - cx).min(cy - lo[1]).min(hi[1] - cy);
            let c = pic.pixel(x, y);
            if depth_in > 1.5 {
                assert_ne!(c, BACKGROUND, "hole at pixel {x},{y}");
                inside += 1;
            } else if depth_in < -1.5 {
                assert_eq!(c, BACKGROUND, "paint outside the square at {x},{y}");
                outside += 1;
            }
        }
    }
    assert!(inside > 10_000 && outside > 5_000);
    // The boundary is drawn darker than the face's interior (thin dark edges).
    let mid_y = ((lo[1] + hi[1]) / 2.0) as u32;
    let interior = pic.pixel(((lo[0] + hi[0]) / 2.0) as u32, mid_y);
    let edge = pic.pixel(lo[0].round() as u32, mid_y);
    assert!(
        luma(edge) < 0.8 * luma(interior),
        "edge {edge:?} vs face {interior:?}"
    );
}

#[test]
fn interpenetrating_faces_occlude_each_other_per_pixel() {
    // Two squares crossing at x = 0: A is nearer on the right, B on the left. Ordering whole
    // faces by depth (both centroids are at depth 0) would show one face on both sides.
    let h = 0.3;
    let crossing = mesh(
        &[
            [-1.0, h, 0.0],
            [1.0, -h, 0.0],
            [1.0, -h, 1.0],
            [-1.0, h, 1.0],
            [-1.0, -h, 0.0],
            [1.0, h, 0.0],
            [1.0, h, 1.0],
            [-1.0, -h, 1.0],
        ],
        &[vec![0, 1, 2, 3], vec![4, 5, 6, 7]],
    );
    let mut panel = Panel::new(&crossing, "");
    panel.face_values = Some(vec![0.0, 1.0]); // A violet, B yellow
    let pic = render(&[panel], &options(ColorMode::Planarity)).unwrap();
    let at = |x: f64| {
        let p = pic.project(0, Vec3::new(x, 0.0, 0.5));
        pic.pixel(p[0] as u32, p[1] as u32)
    };
    for x in [-0.8, -0.5, -0.2] {
        let c = at(x);
        assert!(
            c[1] > c[2] + 40,
            "left of the crossing B (yellow) is in front: {c:?}"
        );
    }
    for x in [0.2, 0.5, 0.8] {
        let c = at(x);
        assert!(
            c[2] > c[1] + 20,
            "right of the crossing A (violet) is in front: {c:?}"
        );
    }
}

#[test]
fn same_input_gives_the_same_bytes_and_the_view_matters() {
    let vase = polyaffine::generate::RevolutionParams::default()
        .build()
        .unwrap();
    let opts = RenderOptions {
        width: 320,
        height: 240,
        ..RenderOptions::default()
    };
    let panels = [Panel::new(&vase, "vase"), Panel::new(&vase, "again")];
    let a = render(&panels, &opts).unwrap().png().unwrap();
    let b = render(&panels, &opts).unwrap().png().unwrap();
    assert_eq!(a, b);
    let turned = RenderOptions {
        view: View {
            azimuth_deg: 60.0,
            elevation_deg: 10.0,
        },
        ..opts
    };
    assert_ne!(a, render(&panels, &turned).unwrap().png().unwrap());
}

/// The unit quad in the xz plane with its diagonal ac pushed toward the viewer by `h`: the
/// diagonals are then `h` apart and both √2 long, so its planarity is h / √2 × 100 %.
fn quad_of_planarity(percent: f64) -> PolyMesh {
    let h = percent / 100.0 * 2f64.sqrt();
    mesh(
        &[
            [0.0, -h, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, -h, 1.0],
            [0.0, 0.0, 1.0],
        ],
        &[vec![0, 1, 2, 3]],
    )
}

/// Residual of the best fit c ≈ k · v (shading scales the colour by k).
fn shade_fit_residual(c: [u8; 3], v: [f32; 3]) -> f64 {
    let c = c.map(|x| x as f64 / 255.0);
    let v = v.map(|x| x as f64);
    let k = (c[0] * v[0] + c[1] * v[1] + c[2] * v[2]) / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    (0..3)
        .map(|i| (c[i] - k * v[i]).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[test]
fn a_face_of_known_planarity_gets_its_viridis_colour() {
    for percent in [0.3, 0.5, 0.8] {
        let quad = quad_of_planarity(percent);
        let measured = polyaffine::quality::face_planarity(&quad)[0];
        assert!(
            (measured - percent).abs() < 1e-9 * percent,
            "{measured} vs {percent}"
        );
        let pic = render(&[Panel::new(&quad, "")], &options(ColorMode::Planarity)).unwrap();
        let p = pic.project(0, Vec3::new(0.5, 0.0, 0.5));
        let c = pic.pixel(p[0] as u32, p[1] as u32);
        let own = shade_fit_residual(c, viridis(percent));
        assert!(
            own < 0.01,
            "{percent} %: {c:?} is not a shade of viridis({percent})"
        );
        for other in [percent - 0.2, percent + 0.2] {
            assert!(shade_fit_residual(c, viridis(other)) > 3.0 * own + 0.02);
        }
    }
    // Above 1 % the colour saturates at the top of the scale.
    let quad = quad_of_planarity(3.0);
    let pic = render(&[Panel::new(&quad, "")], &options(ColorMode::Planarity)).unwrap();
    let p = pic.project(0, Vec3::new(0.5, 0.0, 0.5));
    assert!(shade_fit_residual(pic.pixel(p[0] as u32, p[1] as u32), viridis(1.0)) < 0.01);
}

#[test]
fn back_faces_are_tinted_and_several_meshes_share_one_scale() {
    let front = mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 0.0, 1.0],
            [0.0, 0.0, 1.0],
        ],
        &[vec![0, 1, 2, 3]],
    );
    let back = mesh(
        &[
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 0.0, 2.0],
            [0.0, 0.0, 2.0],
        ],
        &[vec![3, 2, 1, 0]],
    );
    let mut opts = options(ColorMode::None);
    opts.width = 400;
    let pic = render(&[Panel::new(&front, "a"), Panel::new(&back, "b")], &opts).unwrap();
    let centre = |i: usize, s: f64| {
        let p = pic.project(i, Vec3::new(s / 2.0, 0.0, s / 2.0));
        pic.pixel(p[0] as u32, p[1] as u32)
    };
    let (f, b) = (centre(0, 1.0), centre(1, 2.0));
    assert!(f[2] > f[0], "front faces are neutral blue-grey: {f:?}");
    assert!(b[0] > b[2] + 40, "back faces are tinted warm: {b:?}");
    // Same camera and scale: the 2-unit square projects twice as wide as the 1-unit one.
    let w = |i: usize, s: f64| {
        pic.project(i, Vec3::new(s, 0.0, 0.0))[0] - pic.project(i, Vec3::zeros())[0]
    };
    assert!((w(1, 2.0) - 2.0 * w(0, 1.0)).abs() < 1e-9);
}

#[test]
fn bad_requests_are_errors() {
    let quad = quad_of_planarity(0.1);
    assert!(render(&[], &RenderOptions::default()).is_err());
    let mut p = Panel::new(&quad, "");
    p.face_values = Some(vec![0.0, 1.0]);
    assert!(render(&[p], &RenderOptions::default()).is_err());
    let tiny = RenderOptions {
        width: 4,
        ..RenderOptions::default()
    };
    assert!(render(&[Panel::new(&quad, "")], &tiny).is_err());
}

#[test]
fn edges_of_a_hidden_face_do_not_show_through() {
    // A small square right behind a big one: the big one's interior is one flat colour.
    let two = mesh(
        &[
            [0.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [4.0, 0.0, 4.0],
            [0.0, 0.0, 4.0],
            [1.0, 0.5, 1.0],
            [3.0, 0.5, 1.0],
            [3.0, 0.5, 3.0],
            [1.0, 0.5, 3.0],
        ],
        &[vec![0, 1, 2, 3], vec![4, 5, 6, 7]],
    );
    let pic = render(&[Panel::new(&two, "")], &options(ColorMode::None)).unwrap();
    let lo = pic.project(0, Vec3::new(0.0, 0.0, 4.0));
    let hi = pic.project(0, Vec3::new(4.0, 0.0, 0.0));
    let centre = pic.pixel(
        ((lo[0] + hi[0]) / 2.0) as u32,
        ((lo[1] + hi[1]) / 2.0) as u32,
    );
    for y in (lo[1] + 2.0) as u32..(hi[1] - 2.0) as u32 {
        for x in (lo[0] + 2.0) as u32..(hi[0] - 2.0) as u32 {
            assert_eq!(
                pic.pixel(x, y),
                centre,
                "something shows through at {x},{y}"
            );
        }
    }
}

#[test]
fn edges_stay_visible_on_the_darkest_faces() {
    // Two exactly planar (0 %, darkest viridis) quads side by side: the shared edge between
    // them must differ clearly from both interiors.
    let pair = mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [0.0, 0.0, 1.0],
        ],
        &[vec![0, 1, 4, 5], vec![1, 2, 3, 4]],
    );
    let pic = render(&[Panel::new(&pair, "")], &options(ColorMode::Planarity)).unwrap();
    let mid = pic.project(0, Vec3::new(1.0, 0.0, 0.5));
    let y = mid[1] as u32;
    let inside = pic.pixel((mid[0] - 10.0) as u32, y);
    let line = (mid[0] as u32 - 1..=mid[0] as u32 + 1)
        .map(|x| luma(pic.pixel(x, y)))
        .fold(0.0, f64::max);
    assert!(
        line > luma(inside) + 15.0,
        "edge {line} vs face {}",
        luma(inside)
    );
}
