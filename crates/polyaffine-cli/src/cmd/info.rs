//! `polyaffine info MESH [--json] [--weld TOL]`: counts, topology, orientation/manifold
//! checks and planarity. All analysis is `polyaffine::info::MeshInfo`; this only presents.

use polyaffine::info::{MeshInfo, WeldInfo};
use polyaffine::{Error, Result};
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Mesh file (.obj, .off or .ply)
    pub mesh: PathBuf,
    /// Print the report as JSON (stable key names)
    #[arg(long)]
    pub json: bool,
    /// Weld duplicate positions before the analysis: snap coordinates to a grid of
    /// TOL × bounding-box diagonal and merge vertices that coincide (e.g. 1e-7)
    #[arg(long, value_name = "TOL")]
    pub weld: Option<f64>,
}

pub fn run(args: Args) -> Result<()> {
    let info = analyse(&args)?;
    if args.json {
        let text = serde_json::to_string_pretty(&info)
            .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))?;
        println!("{text}");
    } else {
        print!("{}", human(&args.mesh.display().to_string(), &info));
    }
    Ok(())
}

fn analyse(args: &Args) -> Result<MeshInfo> {
    if let Some(tol) = args.weld
        && !(tol.is_finite() && tol >= 0.0)
    {
        return Err(Error::invalid_setup(format!(
            "--weld needs a finite, non-negative fraction of the diagonal, got {tol}"
        )));
    }
    let loaded = polyaffine::io::read_mesh(&args.mesh)?;
    let mut mesh = loaded.mesh;
    let weld = args.weld.map(|tol| {
        let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
        let r = mesh.weld(tol * diag);
        WeldInfo {
            tolerance: tol,
            vertices_before: r.vertices_before,
            vertices_after: r.vertices_after,
        }
    });
    let mut info = MeshInfo::compute(&mesh, loaded.one_based);
    info.weld = weld;
    Ok(info)
}

fn human(name: &str, i: &MeshInfo) -> String {
    let mut s = String::new();
    let degrees: Vec<String> = i
        .face_degrees
        .iter()
        .map(|(d, n)| format!("{d}:{n}"))
        .collect();
    let _ = writeln!(s, "{name}");
    if let Some(w) = &i.weld {
        let _ = writeln!(
            s,
            "  welded (tol {}): {} -> {} vertices",
            w.tolerance, w.vertices_before, w.vertices_after
        );
    }
    let _ = writeln!(
        s,
        "  vertices {} ({} unused), faces {}, edges {}{}",
        i.vertices,
        i.unused_vertices,
        i.faces,
        i.edges,
        if i.one_based {
            "  [1-based indices in file]"
        } else {
            ""
        }
    );
    let _ = writeln!(s, "  face degrees   {}", degrees.join(", "));
    let _ = writeln!(
        s,
        "  topology       {}, {} boundary loops ({} boundary edges), {} components ({} edge-connected), chi {}, genus {}",
        if i.boundary_loops == 0 {
            "closed"
        } else {
            "open"
        },
        i.boundary_loops,
        i.boundary_edges,
        i.components,
        i.edge_components,
        i.euler_characteristic,
        i.genus
    );
    let _ = writeln!(
        s,
        "  problems       {} non-manifold edges, {} non-manifold vertices, {} inconsistently oriented edges{}, {} degenerate faces",
        i.non_manifold_edges,
        i.non_manifold_vertices,
        i.inconsistent_edges,
        if i.inconsistent_edges > 0 {
            if i.orientable {
                " (orientable: fixable)"
            } else {
                " (not orientable)"
            }
        } else {
            ""
        },
        i.degenerate_faces
    );
    if i.planarity_faces == 0 {
        let _ = writeln!(s, "  planarity      n/a (no faces of degree >= 4)");
    } else {
        let p = &i.planarity;
        let _ = writeln!(
            s,
            "  planarity (%)  max {:.4e}, mean {:.4e}, p95 {:.4e}; {} of {} faces over 1 %",
            p.max, p.mean, p.p95, p.over_1_percent, i.planarity_faces
        );
    }
    // Round-off below 1e-9 of the diagonal prints as 0, not as "-0.000000".
    let tidy = |x: f64| {
        if x.abs() < 1e-9 * i.bbox_diagonal {
            0.0
        } else {
            x
        }
    };
    for l in &i.loops {
        let [cx, cy, cz] = l.centroid.map(tidy);
        let (lo, hi) = (l.bbox.min.map(tidy), l.bbox.max.map(tidy));
        let _ = writeln!(
            s,
            "  boundary loop {}: {} vertices, length {:.6}, centroid ({cx:.6}, {cy:.6}, {cz:.6}), bbox ({:.6}, {:.6}, {:.6}) to ({:.6}, {:.6}, {:.6})  [\"boundary_loop\": {}]",
            l.index, l.vertex_count, l.length, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], l.index
        );
    }
    let d = &i.planarize;
    let verdict = match (&d.reason, d.non_planar_faces) {
        (Some(why), _) => format!("planarize cannot run: {why}"),
        (None, 0) => "all faces planar to 1e-8 %".to_string(),
        (None, n) => format!("{n} faces above 1e-8 %; `polyaffine planarize` makes them exact"),
    };
    let _ = writeln!(s, "  planarize      {verdict}");
    let _ = writeln!(
        s,
        "  affine shape-space dimension >= {} per coordinate (3F + V - H)",
        i.affine_dof_lower_bound
    );
    let _ = writeln!(s, "  bounding-box diagonal {}", i.bbox_diagonal);
    s
}
