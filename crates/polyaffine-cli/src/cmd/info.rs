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
    /// TOL × bounding-box diagonal and merge vertices that coincide (e.g. 1e-7) [default: no
    /// welding]
    #[arg(long, value_name = "TOL")]
    pub weld: Option<f64>,
}

pub fn run(args: Args) -> Result<()> {
    let info = analyse(&args)?;
    if args.json {
        crate::report::Report::about(&args.mesh)
            .merge(&info)?
            .timings(crate::report::Timings::command(
                Some(crate::report::elapsed_ms()),
                None,
                None,
            ))?
            .print_if(true)?;
    } else {
        eprint!("{}", human(&args.mesh.display().to_string(), &info));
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
    use crate::human::{count, count_of, number, percent};
    let mut s = String::new();
    let degrees: Vec<String> = i
        .face_degrees
        .iter()
        .map(|(&d, &n)| polygons(d, n))
        .collect();
    let _ = writeln!(s, "{name}");
    if let Some(w) = &i.weld {
        let _ = writeln!(
            s,
            "  welded (tolerance {}): {} -> {}",
            number(w.tolerance),
            w.vertices_before,
            count_of(w.vertices_after, "vertex", "vertices")
        );
    }
    let _ = writeln!(
        s,
        "  {} ({} unused), {}, {}{}",
        count_of(i.vertices, "vertex", "vertices"),
        i.unused_vertices,
        count(i.faces, "face"),
        count(i.edges, "edge"),
        if i.one_based {
            "  [1-based indices in file]"
        } else {
            ""
        }
    );
    let _ = writeln!(s, "  faces          {}", degrees.join(", "));
    let _ = writeln!(
        s,
        "  topology       {}, {} ({}), {} ({} edge-connected), Euler characteristic {}, genus {}",
        if i.boundary_loops == 0 {
            "closed"
        } else {
            "open"
        },
        count(i.boundary_loops, "boundary loop"),
        count(i.boundary_edges, "boundary edge"),
        count(i.components, "component"),
        i.edge_components,
        i.euler_characteristic,
        i.genus
    );
    let _ = writeln!(
        s,
        "  problems       {}, {}, {}{}, {}",
        count(i.non_manifold_edges, "non-manifold edge"),
        count_of(
            i.non_manifold_vertices,
            "non-manifold vertex",
            "non-manifold vertices"
        ),
        count(i.inconsistent_edges, "inconsistently oriented edge"),
        if i.inconsistent_edges > 0 {
            if i.orientable {
                " (orientable: fixable)"
            } else {
                " (not orientable)"
            }
        } else {
            ""
        },
        count(i.degenerate_faces, "degenerate face")
    );
    if i.planarity_faces == 0 {
        let _ = writeln!(
            s,
            "  planarity      does not apply (only triangles, which are always planar)"
        );
    } else {
        let p = &i.planarity;
        let _ = writeln!(
            s,
            "  planarity      max {}, mean {}, p95 {}; {} of {} over 1 %",
            percent(p.max),
            percent(p.mean),
            percent(p.p95),
            p.over_1_percent,
            count(i.planarity_faces, "face")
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
    let point = |p: [f64; 3]| {
        let [x, y, z] = p.map(|c| number(tidy(c)));
        format!("({x}, {y}, {z})")
    };
    for l in &i.loops {
        let _ = writeln!(
            s,
            "  boundary loop {}: {}, length {}, centroid {}, bbox {} to {}  [\"boundary_loop\": {}]",
            l.index,
            count_of(l.vertex_count, "vertex", "vertices"),
            number(l.length),
            point(l.centroid),
            point(l.bbox.min),
            point(l.bbox.max),
            l.index
        );
    }
    let d = &i.planarize;
    let verdict = match (&d.reason, d.non_planar_faces) {
        (Some(why), _) => format!("cannot run: {why}"),
        (None, 0) => "not needed: every face is planar to 1e-8 %".to_string(),
        (None, n) => format!(
            "{} above 1e-8 %; `polyaffine planarize` makes them exact",
            count(n, "face")
        ),
    };
    let _ = writeln!(s, "  planarize      {verdict}");
    let _ = writeln!(s, "  shape space    {}", shape_space_line(i));
    let _ = writeln!(s, "  bounding-box diagonal {}", number(i.bbox_diagonal));
    s
}

/// "8 triangles", "1 quad", "2 7-gons".
fn polygons(degree: usize, n: usize) -> String {
    let name = match degree {
        3 => "triangle".to_string(),
        4 => "quad".to_string(),
        5 => "pentagon".to_string(),
        6 => "hexagon".to_string(),
        d => format!("{d}-gon"),
    };
    crate::human::count(n, &name)
}

/// The Appendix B count in words: 3 unknowns per face and 1 per vertex, minus 1 constraint
/// per half-edge, per coordinate. It bounds the dimension of the space of compatible
/// shapes from below when it exceeds 4, the dimension global affine maps always give.
fn shape_space_line(i: &MeshInfo) -> String {
    let b = i.affine_dof_lower_bound;
    if i.planarity_faces == 0 {
        "every vertex moves freely (a triangle mesh stays planar under any motion)".into()
    } else if b > 4 {
        format!(
            "at least {b} dimensions per coordinate (Appendix B: 3 per face + 1 per vertex \
             - 1 per half-edge); `polyaffine explore` computes them"
        )
    } else {
        format!(
            "the Appendix B count (3 per face + 1 per vertex - 1 per half-edge) is {b}, not \
             above the 4 dimensions of global affine maps: it gives no lower bound, and \
             meshes like this (pure hexagons, closed meshes) often move only by affine maps; \
             `polyaffine explore` computes the dimension"
        )
    }
}
