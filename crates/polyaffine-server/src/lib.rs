//! The polyaffine interactive editor: `polyaffine serve`. A local web server (axum + tokio,
//! bound to 127.0.0.1 only) that serves the three.js page in `web/` and runs one editing
//! [`Session`] per browser connection. No maths lives here: every solve is the library's
//! `Deformer`, `Interpolator`, `ShapeSpace` or `Planarizer`.

#![warn(missing_docs)]

pub mod assets;
pub mod protocol;
pub mod server;
pub mod session;

pub use protocol::{ClientMsg, ServerMsg, Stats};
pub use server::{App, Config, process_batch, router, run};
pub use session::{Reply, Session};

use polyaffine::PolyMesh;
use polyaffine::generate::TranslationalParams;

/// The embedded default mesh: a planar-quad gridshell, a translational net over a shallow
/// dome (every quad an exact parallelogram, so planar to round-off), 16 × 16 quads.
pub fn default_mesh() -> PolyMesh {
    TranslationalParams {
        nx: 16,
        ny: 16,
        size_x: 2.0,
        size_y: 2.0,
        a: -0.25,
        b: -0.25,
        grading: 0.0,
    }
    .build()
    .expect("fixed valid parameters")
}
