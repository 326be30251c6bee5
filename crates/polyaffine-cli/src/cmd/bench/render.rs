//! `polyaffine bench render MESH [MESH …] [--size WxH] [--runs N]`: time drawing each mesh
//! alone with the default camera and planarity colours (the acceptance figure: dragon_quad.off
//! at 1024x768 in <= 500 ms), and the PNG encoding separately. One JSON line per mesh.

use polyaffine::{Error, Result};
use polyaffine_render::{Panel, RenderOptions};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh files (.obj, .off or .ply)
    #[arg(required = true)]
    pub meshes: Vec<PathBuf>,
    /// Picture size in pixels, WxH
    #[arg(long, default_value = "1024x768")]
    pub size: String,
    /// Timed runs per measurement (the median is reported, after one warm-up run)
    #[arg(long, default_value_t = 5)]
    pub runs: usize,
}

pub fn run(args: Args) -> Result<()> {
    let picture = crate::cmd::render::PictureArgs {
        color: crate::cmd::render::ColorArg::Planarity,
        view: None,
        size: args.size.clone(),
        legend: true,
        no_legend: false,
    };
    let options: RenderOptions = picture.options()?;
    for path in &args.meshes {
        let mesh = polyaffine::io::read_mesh(path)?.mesh;
        let panels = [Panel::new(&mesh, crate::cmd::render::file_name(path))];
        // Planarity, shading, z-buffer, overlay: everything up to the pixels.
        let (render_ms, picture) =
            super::median_ms(args.runs, || polyaffine_render::render(&panels, &options));
        let picture = picture?;
        let (png_ms, png) = super::median_ms(args.runs, || picture.png());
        let report = serde_json::json!({
            "bench": "render",
            "mesh": path.display().to_string(),
            "vertices": mesh.num_vertices(),
            "faces": mesh.num_faces(),
            "width": options.width,
            "height": options.height,
            "runs": args.runs.max(1),
            "render_ms": render_ms,
            "png_ms": png_ms,
            "png_bytes": png?.len(),
            "timings_ms": {
                "setup": null,
                "factorize": null,
                "per_iteration": null,
                "total": render_ms + png_ms,
            },
        });
        let text = serde_json::to_string(&report)
            .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))?;
        println!("{text}");
    }
    Ok(())
}
