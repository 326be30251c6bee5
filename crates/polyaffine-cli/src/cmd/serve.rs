//! `polyaffine serve [MESH] [--port 8080] [--open]`: the interactive editor in the browser.
//! Binds 127.0.0.1 only; without MESH it opens the embedded planar-quad gridshell.

use polyaffine::io::read_mesh;
use polyaffine::{Error, Result};
use polyaffine_server::Config;
use std::path::PathBuf;
use std::time::Duration;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh to open (.obj, .off, .ply); default: a generated planar-quad gridshell
    pub mesh: Option<PathBuf>,
    /// Port on 127.0.0.1 (0: any free port)
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Open the page in the default browser (xdg-open)
    #[arg(long)]
    pub open: bool,
    /// Largest accepted upload in bytes (larger: HTTP 413)
    #[arg(long, default_value_t = 64 << 20)]
    pub max_upload_bytes: usize,
    /// Largest accepted mesh in faces (larger: HTTP 422)
    #[arg(long, default_value_t = 200_000)]
    pub max_faces: usize,
    /// Solve time budget of one drag update, ms
    #[arg(long, default_value_t = polyaffine_server::session::FRAME_BUDGET_MS)]
    pub frame_budget_ms: f64,
}

pub fn run(args: Args) -> Result<()> {
    if !(args.frame_budget_ms.is_finite() && args.frame_budget_ms > 0.0) {
        return Err(Error::invalid_setup(format!(
            "--frame-budget-ms must be a positive number, got {}",
            args.frame_budget_ms
        )));
    }
    let (name, mesh) = match &args.mesh {
        Some(p) => (
            p.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| p.display().to_string()),
            read_mesh(p)?.mesh,
        ),
        None => (
            "gridshell.obj".to_string(),
            polyaffine_server::default_mesh(),
        ),
    };
    let config = Config {
        max_upload_bytes: args.max_upload_bytes,
        max_faces: args.max_faces,
        frame_budget: Duration::from_secs_f64(args.frame_budget_ms / 1e3),
        ..Default::default()
    };
    let open = args.open;
    polyaffine_server::run(config, &name, mesh, args.port, |url| {
        eprintln!("polyaffine editor: {url}  (Ctrl-C stops it)");
        if open
            && std::process::Command::new("xdg-open")
                .arg(url)
                .spawn()
                .is_err()
        {
            eprintln!("could not start a browser (xdg-open); open {url} by hand");
        }
    })
    .or_else(|message| {
        // Not a setup error (a busy port, say): the message says what it is.
        eprintln!("error: {message}");
        std::process::exit(2)
    })
}
