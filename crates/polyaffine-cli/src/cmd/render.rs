//! `polyaffine render MESH [MESH …] -o OUT.png [--color planarity|none] [--view AZ,EL]
//! [--size WxH] [--captions "a;b;…"] [--legend|--no-legend]`: a picture of one or more meshes
//! side by side, same camera and scale, faces coloured by planarity (`polyaffine_render`).
//! Every mesh is read before anything is drawn; the PNG is written atomically and never over
//! an input.

use polyaffine::{Error, PolyMesh, Result};
use polyaffine_render::{ColorMode, Panel, RenderOptions, View};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum ColorArg {
    Planarity,
    None,
}

/// The picture options shared by `render` and `compare`.
#[derive(clap::Args)]
pub struct PictureArgs {
    /// Face colours: viridis by planarity (0 to 1 %) or one neutral colour
    #[arg(long, value_enum, default_value = "planarity")]
    pub color: ColorArg,
    /// Viewing direction AZ,EL in degrees (z up; 0,0 looks along +y)
    #[arg(long, value_name = "AZ,EL", allow_hyphen_values = true)]
    pub view: Option<String>,
    /// Picture size in pixels
    #[arg(long, value_name = "WxH", default_value = "1024x768")]
    pub size: String,
    /// Draw the planarity legend bar (the default with --color planarity)
    #[arg(long, overrides_with = "no_legend")]
    pub legend: bool,
    /// Leave the legend out
    #[arg(long = "no-legend", overrides_with = "legend")]
    pub no_legend: bool,
}

impl PictureArgs {
    pub fn options(&self) -> Result<RenderOptions> {
        let (width, height) = parse_size(&self.size)?;
        let view = match &self.view {
            Some(v) => parse_view(v)?,
            None => View::default(),
        };
        let color = match self.color {
            ColorArg::Planarity => ColorMode::Planarity,
            ColorArg::None => ColorMode::None,
        };
        Ok(RenderOptions {
            width,
            height,
            view,
            color,
            legend: !self.no_legend,
            columns: None,
        })
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// Meshes to draw side by side (.obj, .off or .ply)
    #[arg(required = true)]
    pub meshes: Vec<PathBuf>,
    /// Output picture (.png)
    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
    /// Captions separated by ';', one per mesh (default: the file names)
    #[arg(long, value_name = "A;B;…")]
    pub captions: Option<String>,
    #[command(flatten)]
    pub picture: PictureArgs,
}

pub fn run(args: Args) -> Result<()> {
    check_png_output(
        &args.output,
        &args.meshes.iter().map(PathBuf::as_path).collect::<Vec<_>>(),
    )?;
    let options = args.picture.options()?;
    let captions: Vec<String> = match &args.captions {
        Some(c) => {
            let list: Vec<String> = c.split(';').map(|s| s.trim().to_string()).collect();
            if list.len() != args.meshes.len() {
                return Err(Error::invalid_setup(format!(
                    "--captions: {} captions for {} meshes (separate them with ';')",
                    list.len(),
                    args.meshes.len()
                )));
            }
            list
        }
        None => args.meshes.iter().map(|p| file_name(p)).collect(),
    };
    let meshes: Vec<PolyMesh> = args
        .meshes
        .iter()
        .map(|p| polyaffine::io::read_mesh(p).map(|l| l.mesh))
        .collect::<Result<_>>()?;
    let panels: Vec<Panel> = meshes
        .iter()
        .zip(captions)
        .map(|(m, c)| Panel::new(m, c))
        .collect();
    polyaffine_render::render_to_file(&panels, &options, &args.output)?;
    eprintln!("wrote {}", args.output.display());
    Ok(())
}

pub fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// A picture output must end in .png, must not be an input, and must be writable (the
/// checks every file output gets, `check_files`).
pub fn check_png_output(output: &Path, inputs: &[&Path]) -> Result<()> {
    let is_png = output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(crate::common::usage_error(format!(
            "{}: a picture is written as PNG, give a .png file name",
            output.display()
        )));
    }
    crate::common::check_files(&[output], inputs)
}

fn parse_size(s: &str) -> Result<(u32, u32)> {
    let bad = || {
        Error::invalid_setup(format!(
            "--size {s:?}: expected WIDTHxHEIGHT in pixels, e.g. 1024x768"
        ))
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(16..=16384).contains(&w)
        || !(16..=16384).contains(&h)
        || w as u64 * h as u64 > polyaffine_render::MAX_PIXELS
    {
        return Err(Error::invalid_setup(format!(
            "--size {s}: each side must be 16 to 16384 pixels, and the picture at most {} \
             megapixels",
            polyaffine_render::MAX_PIXELS / 1_000_000
        )));
    }
    Ok((w, h))
}

fn parse_view(s: &str) -> Result<View> {
    let bad = || {
        Error::invalid_setup(format!(
            "--view {s:?}: expected AZ,EL in degrees, e.g. -35,25 (elevation within ±90)"
        ))
    };
    let (a, e) = s.split_once(',').ok_or_else(bad)?;
    let azimuth_deg: f64 = a.trim().parse().map_err(|_| bad())?;
    let elevation_deg: f64 = e.trim().parse().map_err(|_| bad())?;
    if !azimuth_deg.is_finite() || !(-90.0..=90.0).contains(&elevation_deg) {
        return Err(bad());
    }
    Ok(View {
        azimuth_deg,
        elevation_deg,
    })
}

/// PNG bytes of `meshes` in a grid of `columns` panels of about `panel` pixels each (default
/// camera, planarity colours, legend): the `--render` pictures of `interpolate` (a strip of
/// frames) and `explore --grid` (the grid of shapes). Returned, not written, so that callers
/// write it with their other outputs, after every check.
pub fn panels_png(
    meshes: &[(&PolyMesh, String)],
    columns: usize,
    panel: [u32; 2],
) -> Result<Vec<u8>> {
    let columns = columns.clamp(1, meshes.len().max(1));
    let rows = meshes.len().div_ceil(columns) as u32;
    // Shrink the panels of a large grid so that the canvas stays within the renderer's limit.
    let full = (columns as u32 * panel[0]) as f64 * (rows * panel[1] + 46) as f64;
    let shrink = (polyaffine_render::MAX_PIXELS as f64 / full)
        .sqrt()
        .min(1.0);
    let (pw, ph) = (
        (panel[0] as f64 * shrink) as u32,
        (panel[1] as f64 * shrink) as u32,
    );
    let width = (columns as u32 * pw).clamp(320, 16384);
    let height = (rows * ph + 46).clamp(200, 16384);
    let panels: Vec<Panel> = meshes
        .iter()
        .map(|(m, c)| Panel::new(m, c.clone()))
        .collect();
    let options = RenderOptions {
        width,
        height,
        columns: Some(columns),
        ..RenderOptions::default()
    };
    polyaffine_render::render(&panels, &options)?.png()
}
