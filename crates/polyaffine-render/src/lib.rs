//! Headless pictures of polyaffine meshes.
//!
//! One or more meshes are drawn side by side on one canvas, each in a framed panel with a
//! caption, all with the same camera and the same scale so that their sizes compare. Faces
//! are flat shaded from a fixed light, back faces get a distinct warm tint, face boundaries
//! are thin dark lines (light ones on the darkest faces), and with [`ColorMode::Planarity`] each face is coloured by its
//! planarity (the library's [`polyaffine::quality::face_planarity`]) on the viridis scale from
//! 0 to 1 % ([`colormap`]), with a legend bar.
//!
//! Depth: faces go through our own z-buffer ([`raster`]) at 2 × 2 samples per pixel, which
//! resolves interpenetrating and cyclically overlapping faces per sample, and boundaries are
//! found after depth resolution, so hidden edges never show. Averaging the samples
//! anti-aliases faces and edges. tiny-skia draws the 2-D overlay (frames, legend) and
//! encodes the PNG. The output is a pure function of the input: same meshes and options,
//! same bytes.
//!
//! The camera is orthographic, z up: azimuth turns about the z axis (0° looks along +y, at
//! the xz plane), elevation lifts the eye above the xy plane.

#![warn(missing_docs)]

pub mod colormap;
pub mod raster;
pub mod text;

use colormap::{PLANARITY_SCALE_MAX_PERCENT, VIRIDIS_STOPS, planarity_color};
use polyaffine::{Element, Error, PolyMesh, Result, Vec3};
use raster::{NO_FACE, SUPERSAMPLING, SampleBuffer};
use rayon::prelude::*;
use std::path::Path;
use text::{TextSize, draw_text, fit_text, text_width};
use tiny_skia::{Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// Viewing direction in degrees (see the crate docs for the convention).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Turn about the z axis, degrees (0: looking along +y).
    pub azimuth_deg: f64,
    /// Height of the eye above the xy plane, degrees.
    pub elevation_deg: f64,
}

impl Default for View {
    /// A three-quarter view from the front left, slightly above.
    fn default() -> Self {
        View {
            azimuth_deg: -35.0,
            elevation_deg: 25.0,
        }
    }
}

/// How faces are coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorMode {
    /// Viridis by planarity percent, 0 to 1 %, saturated above.
    Planarity,
    /// One neutral colour (shading and back-face tint only).
    None,
}

/// One mesh on the canvas.
pub struct Panel<'a> {
    /// The mesh to draw.
    pub mesh: &'a PolyMesh,
    /// Drawn above the mesh; may be empty.
    pub caption: String,
    /// Per-face values (percent) to colour instead of the planarity, e.g. a precomputed
    /// measure; must have one value per face.
    pub face_values: Option<Vec<f64>>,
}

impl<'a> Panel<'a> {
    /// A panel of `mesh` with `caption`, coloured by its planarity.
    pub fn new(mesh: &'a PolyMesh, caption: impl Into<String>) -> Self {
        Panel {
            mesh,
            caption: caption.into(),
            face_values: None,
        }
    }
}

/// Canvas size, camera and colouring of a picture.
#[derive(Clone, Debug)]
pub struct RenderOptions {
    /// Canvas width, pixels.
    pub width: u32,
    /// Canvas height, pixels.
    pub height: u32,
    /// The camera direction, shared by every panel.
    pub view: View,
    /// How faces are coloured.
    pub color: ColorMode,
    /// Draw the planarity legend bar (only with [`ColorMode::Planarity`]).
    pub legend: bool,
    /// Panels per row; `None` picks the count that draws the meshes largest.
    pub columns: Option<usize>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 1024,
            height: 768,
            view: View::default(),
            color: ColorMode::Planarity,
            legend: true,
            columns: None,
        }
    }
}

/// Where a panel's mesh lands on the canvas: pixel = centre + scale · (view xy − origin),
/// y pointing down.
#[derive(Clone, Copy, Debug)]
pub struct PanelFrame {
    /// The panel's rectangle (x, y, width, height) in pixels, frame included.
    pub rect: [u32; 4],
    /// The drawing area inside the frame, below the caption.
    pub area: [u32; 4],
    center: [f64; 2],
    origin: [f64; 2],
    scale: f64,
}

/// A rendered canvas.
pub struct Picture {
    pixmap: Pixmap,
    /// Where each panel landed, in panel order.
    pub panels: Vec<PanelFrame>,
    camera: Camera,
}

impl Picture {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }
    /// sRGB of pixel (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let p = self.pixmap.pixel(x, y).expect("pixel inside the picture");
        [p.red(), p.green(), p.blue()]
    }
    /// Pixel position (x right, y down, continuous) of the world point `p` in panel `panel`.
    pub fn project(&self, panel: usize, p: Vec3) -> [f64; 2] {
        let f = &self.panels[panel];
        let v = self.camera.view_coords(p);
        [
            f.center[0] + f.scale * (v[0] - f.origin[0]),
            f.center[1] - f.scale * (v[1] - f.origin[1]),
        ]
    }
    /// The picture as PNG bytes (every pixel opaque).
    pub fn png(&self) -> Result<Vec<u8>> {
        self.pixmap
            .encode_png()
            .map_err(|e| Error::Numerical(format!("cannot encode the PNG: {e}")))
    }
    /// Writes the PNG atomically (temporary file, then rename).
    pub fn write_png(&self, path: &Path) -> Result<()> {
        polyaffine::io::write_atomic(path, &self.png()?)
    }
}

/// Background of the canvas and of empty panel space.
pub const BACKGROUND: [u8; 3] = [255, 255, 255];
/// Base colour of faces with [`ColorMode::None`].
const NEUTRAL: [f32; 3] = [0.78, 0.81, 0.86];
/// Back faces are mixed toward this warm tint, so a flipped or inside-out face shows: strongly
/// with neutral faces, lightly with planarity colours so that their value stays readable.
const BACK_TINT: [f32; 3] = [0.90, 0.36, 0.28];
const BACK_TINT_NEUTRAL: f32 = 0.6;
const BACK_TINT_PLANARITY: f32 = 0.3;
/// Face boundaries: the face colour darkened to this fraction; on faces darker than
/// [`DARK_FACE_LUMA`] (the bottom of viridis, shaded) a dark line would not show, so their
/// boundaries are lightened by [`DARK_FACE_EDGE_LIFT`] instead.
const EDGE_DARKNESS: f32 = 0.3;
const DARK_FACE_LUMA: f32 = 0.12;
const DARK_FACE_EDGE_LIFT: f32 = 0.22;

fn edge_color(c: [f32; 3]) -> [f32; 3] {
    let luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    if luma < DARK_FACE_LUMA {
        c.map(|x| x + DARK_FACE_EDGE_LIFT)
    } else {
        c.map(|x| x * EDGE_DARKNESS)
    }
}
/// Direction toward the light in view coordinates (upper left, in front).
const LIGHT: [f64; 3] = [-0.35, 0.45, 0.82];
const AMBIENT: f64 = 0.3;

/// Largest canvas (pixels): the sample buffers take about 36 bytes per pixel.
pub const MAX_PIXELS: u64 = 16_000_000;

const CAPTION_HEIGHT: u32 = 26;
const LEGEND_HEIGHT: u32 = 46;
const MARGIN: u32 = 10;

/// Orthographic camera: an orthonormal (right, up, toward-eye) basis.
#[derive(Clone, Copy)]
struct Camera {
    right: Vec3,
    up: Vec3,
    toward_eye: Vec3,
}

impl Camera {
    fn new(view: View) -> Self {
        let (az, el) = (
            view.azimuth_deg.to_radians(),
            view.elevation_deg.to_radians(),
        );
        let d = Vec3::new(az.sin() * el.cos(), -az.cos() * el.cos(), el.sin());
        let z = Vec3::new(0.0, 0.0, 1.0);
        let mut right = z.cross(&d);
        if right.norm() < 1e-9 {
            right = Vec3::new(az.cos(), az.sin(), 0.0); // looking straight down or up
        }
        let right = right.normalize();
        let up = d.cross(&right).normalize();
        Camera {
            right,
            up,
            toward_eye: d,
        }
    }
    fn view_coords(&self, p: Vec3) -> [f64; 3] {
        [p.dot(&self.right), p.dot(&self.up), p.dot(&self.toward_eye)]
    }
}

/// Renders `panels` side by side on one canvas.
pub fn render(panels: &[Panel], options: &RenderOptions) -> Result<Picture> {
    if panels.is_empty() {
        return Err(Error::invalid_setup("nothing to render: no mesh given"));
    }
    if options.width < 16
        || options.height < 16
        || options.width > 16384
        || options.height > 16384
        || options.width as u64 * options.height as u64 > MAX_PIXELS
    {
        return Err(Error::invalid_setup(format!(
            "picture size {}x{}: each side must be 16 to 16384 pixels and the whole at most {} \
             megapixels",
            options.width,
            options.height,
            MAX_PIXELS / 1_000_000
        )));
    }
    for (i, p) in panels.iter().enumerate() {
        if let Some(v) = &p.face_values
            && v.len() != p.mesh.num_faces()
        {
            return Err(Error::invalid_setup(format!(
                "panel {i}: {} face values for {} faces",
                v.len(),
                p.mesh.num_faces()
            )));
        }
        if p.mesh
            .positions
            .iter()
            .any(|q| !q.iter().all(|c| c.is_finite()))
        {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                format!("panel {i} ({}): a vertex position is not finite", p.caption),
            ));
        }
    }
    let camera = Camera::new(options.view);
    let views: Vec<Vec<[f64; 3]>> = panels
        .iter()
        .map(|p| {
            p.mesh
                .positions
                .iter()
                .map(|&q| camera.view_coords(q))
                .collect()
        })
        .collect();

    // One scale for every panel: the largest that fits the widest and the tallest mesh.
    let mut origins = Vec::with_capacity(panels.len());
    let (mut extent_x, mut extent_y) = (0.0f64, 0.0f64);
    for (panel, view) in panels.iter().zip(&views) {
        let used = panel.mesh.used_vertices();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (v, _) in view.iter().zip(&used).filter(|(_, u)| **u) {
            for k in 0..2 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        if !lo[0].is_finite() {
            (lo, hi) = ([0.0; 2], [0.0; 2]);
        }
        origins.push([(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0]);
        extent_x = extent_x.max(hi[0] - lo[0]);
        extent_y = extent_y.max(hi[1] - lo[1]);
    }
    let extent_x = if extent_x > 0.0 { extent_x } else { 1.0 };
    let extent_y = if extent_y > 0.0 { extent_y } else { 1.0 };

    let n = panels.len();
    let legend = options.legend && options.color == ColorMode::Planarity;
    let caption_h = if panels.iter().any(|p| !p.caption.is_empty()) {
        CAPTION_HEIGHT
    } else {
        0
    };
    let legend_h = if legend { LEGEND_HEIGHT } else { 0 };
    let layout = |cols: usize| {
        let rows = n.div_ceil(cols);
        let pw = options.width / cols as u32;
        let ph = options.height.saturating_sub(legend_h) / rows as u32;
        let aw = pw.saturating_sub(2 * MARGIN) as f64;
        let ah = ph.saturating_sub(caption_h + 2 * MARGIN) as f64;
        (pw, ph, (aw / extent_x).min(ah / extent_y))
    };
    let cols = match options.columns {
        Some(c) => c.clamp(1, n),
        None => (1..=n)
            .max_by(|&a, &b| layout(a).2.total_cmp(&layout(b).2).then(b.cmp(&a)))
            .expect("n >= 1"),
    };
    let (pw, ph, scale) = layout(cols);
    if scale.is_nan() || scale <= 0.0 || pw <= 2 * MARGIN || ph <= caption_h + 2 * MARGIN {
        return Err(Error::invalid_setup(format!(
            "picture size {}x{} is too small for {n} panels",
            options.width, options.height
        )));
    }

    let mut pixmap = Pixmap::new(options.width, options.height).expect("size checked above");
    pixmap.fill(tiny_skia::Color::from_rgba8(
        BACKGROUND[0],
        BACKGROUND[1],
        BACKGROUND[2],
        255,
    ));
    let mut frames = Vec::with_capacity(n);
    for (i, panel) in panels.iter().enumerate() {
        let (col, row) = ((i % cols) as u32, (i / cols) as u32);
        let rect = [col * pw, row * ph, pw, ph];
        let area = [
            rect[0] + MARGIN,
            rect[1] + caption_h + MARGIN,
            pw - 2 * MARGIN,
            ph - caption_h - 2 * MARGIN,
        ];
        let frame = PanelFrame {
            rect,
            area,
            center: [
                area[0] as f64 + area[2] as f64 / 2.0,
                area[1] as f64 + area[3] as f64 / 2.0,
            ],
            origin: origins[i],
            scale,
        };
        draw_mesh(&mut pixmap, panel, &views[i], &frame, options.color);
        draw_frame(&mut pixmap, &frame, &panel.caption);
        frames.push(frame);
    }
    if legend {
        draw_legend(&mut pixmap, legend_h);
    }
    Ok(Picture {
        pixmap,
        panels: frames,
        camera,
    })
}

/// Renders and writes a PNG atomically.
pub fn render_to_file(panels: &[Panel], options: &RenderOptions, path: &Path) -> Result<()> {
    render(panels, options)?.write_png(path)
}

/// Shaded colour of every face (view-space Newell normal; back faces tinted).
fn face_colors(panel: &Panel, view: &[[f64; 3]], mode: ColorMode) -> Vec<[f32; 3]> {
    let mesh = panel.mesh;
    let planarity = match (&panel.face_values, mode) {
        (Some(v), _) => Some(v.clone()),
        (None, ColorMode::Planarity) => Some(polyaffine::quality::face_planarity(mesh)),
        (None, ColorMode::None) => None,
    };
    let light = Vec3::from(LIGHT).normalize();
    (0..mesh.num_faces())
        .map(|f| {
            let face = mesh.face(f);
            let mut normal = Vec3::zeros();
            for i in 0..face.len() {
                let (p, q) = (view[face[i]], view[face[(i + 1) % face.len()]]);
                normal += Vec3::new(
                    (p[1] - q[1]) * (p[2] + q[2]),
                    (p[2] - q[2]) * (p[0] + q[0]),
                    (p[0] - q[0]) * (p[1] + q[1]),
                );
            }
            let front = normal[2] >= 0.0;
            let toward_viewer = if front { normal } else { -normal };
            let lambert = toward_viewer
                .try_normalize(1e-300)
                .map_or(0.0, |n| n.dot(&light).max(0.0));
            let shade = (AMBIENT + (1.0 - AMBIENT) * lambert) as f32;
            let mut base = match &planarity {
                Some(v) => planarity_color(v[f]),
                None => NEUTRAL,
            };
            if !front {
                let amount = if planarity.is_some() {
                    BACK_TINT_PLANARITY
                } else {
                    BACK_TINT_NEUTRAL
                };
                for k in 0..3 {
                    base[k] = base[k] * (1.0 - amount) + BACK_TINT[k] * amount;
                }
            }
            base.map(|c| c * shade)
        })
        .collect()
}

fn draw_mesh(
    pixmap: &mut Pixmap,
    panel: &Panel,
    view: &[[f64; 3]],
    frame: &PanelFrame,
    mode: ColorMode,
) {
    let colors = face_colors(panel, view, mode);
    let [ax, ay, aw, ah] = frame.area;
    let ss = SUPERSAMPLING;
    let mut buffer = SampleBuffer::new(aw as usize * ss, ah as usize * ss);
    let mut points = Vec::new();
    for f in 0..panel.mesh.num_faces() {
        points.clear();
        for &v in panel.mesh.face(f) {
            let p = view[v];
            let px = frame.center[0] + frame.scale * (p[0] - frame.origin[0]) - ax as f64;
            let py = frame.center[1] - frame.scale * (p[1] - frame.origin[1]) - ay as f64;
            points.push([px * ss as f64, py * ss as f64, p[2]]);
        }
        buffer.polygon(&points, f as u32);
    }
    let bg = BACKGROUND.map(|c| c as f32 / 255.0);
    let edges = buffer.edge_mask();
    let width = pixmap.width() as usize;
    let weight = 1.0 / (ss * ss) as f32;
    let to_u8 = |x: f32| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    // Rows are independent: resolve them in parallel (each pixel averages its own samples,
    // so the result does not depend on the thread count).
    let rows = pixmap.pixels_mut()[ay as usize * width..(ay + ah) as usize * width]
        .par_chunks_mut(width)
        .enumerate();
    rows.for_each(|(py, row)| {
        for px in 0..aw as usize {
            let mut sum = [0.0f32; 3];
            let mut any = false;
            for sy in py * ss..(py + 1) * ss {
                for sx in px * ss..(px + 1) * ss {
                    let i = sy * buffer.width + sx;
                    let id = buffer.ids[i];
                    let c = if id == NO_FACE {
                        bg
                    } else {
                        any = true;
                        let c = colors[id as usize];
                        if edges[i] { edge_color(c) } else { c }
                    };
                    for k in 0..3 {
                        sum[k] += c[k] * weight;
                    }
                }
            }
            if any {
                row[ax as usize + px] = tiny_skia::PremultipliedColorU8::from_rgba(
                    to_u8(sum[0]),
                    to_u8(sum[1]),
                    to_u8(sum[2]),
                    255,
                )
                .expect("opaque colours are valid premultiplied colours");
            }
        }
    });
}

fn paint_rgb(rgb: [u8; 3]) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color_rgba8(rgb[0], rgb[1], rgb[2], 255);
    paint.anti_alias = true;
    paint
}

const FRAME_GREY: [u8; 3] = [190, 190, 190];
const TEXT_DARK: [u8; 3] = [30, 30, 30];

fn draw_frame(pixmap: &mut Pixmap, frame: &PanelFrame, caption: &str) {
    let [x, y, w, h] = frame.rect.map(|v| v as f32);
    if let Some(r) = Rect::from_xywh(x + 3.5, y + 3.5, w - 7.0, h - 7.0) {
        let stroke = Stroke {
            width: 1.0,
            ..Stroke::default()
        };
        pixmap.stroke_path(
            &PathBuilder::from_rect(r),
            &paint_rgb(FRAME_GREY),
            &stroke,
            Transform::identity(),
            None,
        );
    }
    if !caption.is_empty() {
        let size = TextSize::Caption;
        let text = fit_text(caption, size, frame.rect[2].saturating_sub(16) as usize);
        let tx = frame.rect[0] as i64 + (frame.rect[2] as i64 - text_width(&text, size) as i64) / 2;
        draw_text(pixmap, tx, frame.rect[1] as i64 + 6, &text, size, TEXT_DARK);
    }
}

fn draw_legend(pixmap: &mut Pixmap, legend_h: u32) {
    let (w, h) = (pixmap.width(), pixmap.height());
    let size = TextSize::Small;
    let title = "planarity %";
    let note = "above 1: saturated";
    let side = (text_width(title, size).max(text_width(note, size)) + 24) as u32;
    let bar_w = w.saturating_sub(2 * side).clamp(40, 480);
    let bar_x = (w - bar_w) / 2;
    let bar_y = h - legend_h + 6;
    let bar_h = 14;
    // One column per pixel, each the colour a face of that planarity gets.
    for i in 0..bar_w {
        let t = (i as f64 + 0.5) / bar_w as f64;
        let c = planarity_color(t * PLANARITY_SCALE_MAX_PERCENT);
        let rgb = c.map(|x| (x * 255.0).round() as u8);
        if let Some(r) = Rect::from_xywh((bar_x + i) as f32, bar_y as f32, 1.0, bar_h as f32) {
            let mut paint = paint_rgb(rgb);
            paint.anti_alias = false;
            pixmap.fill_rect(r, &paint, Transform::identity(), None);
        }
    }
    let dark = paint_rgb(TEXT_DARK);
    let stroke = Stroke {
        width: 1.0,
        ..Stroke::default()
    };
    if let Some(r) = Rect::from_xywh(
        bar_x as f32 - 0.5,
        bar_y as f32 - 0.5,
        bar_w as f32 + 1.0,
        bar_h as f32 + 1.0,
    ) {
        pixmap.stroke_path(
            &PathBuilder::from_rect(r),
            &dark,
            &stroke,
            Transform::identity(),
            None,
        );
    }
    let ticks = VIRIDIS_STOPS.len() / 2; // 0, 0.2, …, 1
    for k in 0..=ticks {
        let t = k as f64 / ticks as f64;
        let x = bar_x as f32 + t as f32 * bar_w as f32;
        let mut pb = PathBuilder::new();
        pb.move_to(x, (bar_y + bar_h) as f32);
        pb.line_to(x, (bar_y + bar_h + 4) as f32);
        if let Some(path) = pb.finish() {
            pixmap.stroke_path(&path, &dark, &stroke, Transform::identity(), None);
        }
        let label = format!("{:.1}", t * PLANARITY_SCALE_MAX_PERCENT);
        let lx = x as i64 - text_width(&label, size) as i64 / 2;
        draw_text(
            pixmap,
            lx,
            (bar_y + bar_h + 5) as i64,
            &label,
            size,
            TEXT_DARK,
        );
    }
    let ty = bar_y as i64 - 1;
    let title_x = bar_x as i64 - 12 - text_width(title, size) as i64;
    draw_text(pixmap, title_x, ty, title, size, TEXT_DARK);
    draw_text(
        pixmap,
        (bar_x + bar_w) as i64 + 12,
        ty,
        note,
        size,
        TEXT_DARK,
    );
}
