//! `polyaffine demo [--out DIR]`: the main job on embedded, generated meshes, end to end.
//! Every step is a library call; the meshes and a summary (`summary.json`) are written into
//! DIR (default `polyaffine-demo`), which must be new, empty, or an earlier demo output, so
//! nothing of the user's is overwritten.

use crate::common::write_json;
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::generate::{PlanarHexParams, RevolutionParams};
use polyaffine::info::MeshInfo;
use polyaffine::interp::{InterpOptions, Interpolator};
use polyaffine::io::write_mesh;
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::Setup;
use polyaffine::{Error, PolyMesh, Result, Topology};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created; must be new, empty, or an earlier demo output)
    #[arg(long, default_value = "polyaffine-demo")]
    pub out: PathBuf,
}

pub fn run(args: Args) -> Result<()> {
    let dir = &args.out;
    if dir.exists() {
        // Re-running the demo replaces its own earlier output (marked by summary.json);
        // any other non-empty directory is left alone.
        let mut entries = std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?;
        let empty = entries.next().is_none();
        if !empty && !dir.join("summary.json").is_file() {
            return Err(Error::InvalidSetup(format!(
                "{} exists, is not empty and is not an earlier demo output; choose another --out",
                dir.display()
            )));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut summary = serde_json::Map::new();

    // 1. An exactly planar quad mesh: a surface of revolution (planar trapezoids).
    let vase = RevolutionParams::default().build()?;
    let info = MeshInfo::compute(&vase, false);
    println!(
        "vase: {} vertices, {} planar quads, {} boundary loops, planarity max {:.1e} %, App. B dimension >= {}",
        info.vertices,
        info.faces,
        info.boundary_loops,
        info.planarity.max,
        info.affine_dof_lower_bound
    );
    save(dir, "vase.obj", &vase)?;
    summary.insert("vase_info".into(), json(&info)?);

    // 2. Handle-driven ASAP: hold the bottom ring and lift the top ring. Affine maps keep
    //    the ratio of a trapezoid's parallel edges, so the radii must keep their ratios,
    //    while the heights are free: this edit lies in the exact affine shape space and
    //    the result is exactly planar (a widening of one ring alone would not be).
    let topo = Topology::new(vase.faces(), vase.num_vertices());
    let setup = Setup::from_json(
        r#"{"roi":"all","handles":[{"boundary_loop":0},
            {"boundary_loop":1,"translate":[0,0,0.8]}]}"#,
    )?
    .resolve(&vase, &topo)?;
    let opts = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    let mut deformer = Deformer::new(&vase, &setup, &opts)?;
    let solution = deformer.solve(&deformer.targets_from_setup(&setup))?;
    let r = &solution.report;
    println!(
        "deform (ASAP): {} iterations, planarity max {:.1e} %, constraint error {:.1e}, factor {:.1} ms, {:.2} ms/iteration",
        r.iterations,
        r.output_planarity.max,
        r.max_constraint_error,
        r.timings_ms.factorize,
        r.timings_ms.per_iteration
    );
    let deformed = vase.with_positions(solution.positions.clone())?;
    save(dir, "vase-deformed.obj", &deformed)?;
    summary.insert("deform".into(), json(r)?);

    // 3. Interpolation and extrapolation between the two poses (one solve per frame).
    let mut interp = Interpolator::new(
        &vase,
        std::slice::from_ref(&deformed),
        &InterpOptions::default(),
    )?;
    let mut frames = Vec::new();
    for t in [0.5, 1.5] {
        let f = interp.frame(t)?;
        let name = format!("vase-t{t}.obj");
        save(dir, &name, &vase.with_positions(f.positions.clone())?)?;
        println!(
            "interpolate t = {t}: planarity max {:.1e} %, {:.2} ms",
            f.output_planarity.max, f.solve_ms
        );
        frames.push(
            serde_json::json!({"t": t, "file": name, "output_planarity": f.output_planarity}),
        );
    }
    summary.insert("interpolate".into(), serde_json::Value::Array(frames));

    // 4. A planar-hexagon mesh is affinely rigid (App. B): a bend can only be met in least
    //    squares. Planarize restores exact planarity with the handles kept fixed.
    let hex = PlanarHexParams {
        nx: 12,
        ny: 12,
        ..Default::default()
    }
    .build()?;
    save(dir, "hex.obj", &hex)?;
    let htopo = Topology::new(hex.faces(), hex.num_vertices());
    let hsetup = Setup::slab_bend(&hex, 40.0).resolve(&hex, &htopo)?;
    let mut hdef = Deformer::new(&hex, &hsetup, &DeformOptions::default())?;
    let hsol = hdef.solve(&hdef.targets_from_setup(&hsetup))?;
    let fixed = hsetup.constrained_vertices();
    let fixed_targets: Vec<_> = fixed.iter().map(|&v| hsol.positions[v]).collect();
    let mut planarizer = Planarizer::new(
        &hex,
        &PlanarizeOptions {
            fixed,
            ..Default::default()
        },
    )?;
    let planar = planarizer.solve(&hsol.positions, Some(&fixed_targets))?;
    println!(
        "planar hexagons bent 40°: least-squares planarity max {:.2} %, after planarize {:.1e} % ({} iterations, max move {:.1e} of the diagonal)",
        hsol.report.output_planarity.max,
        planar.report.output_planarity.max,
        planar.report.iterations,
        planar.report.max_displacement
    );
    save(
        dir,
        "hex-bent.obj",
        &hex.with_positions(hsol.positions.clone())?,
    )?;
    save(
        dir,
        "hex-bent-planarized.obj",
        &hex.with_positions(planar.positions.clone())?,
    )?;
    summary.insert("hex_deform".into(), json(&hsol.report)?);
    summary.insert("hex_planarize".into(), json(&planar.report)?);

    let text = serde_json::to_string_pretty(&serde_json::Value::Object(summary))
        .map_err(|e| Error::InvalidSetup(format!("cannot encode the summary: {e}")))?;
    write_json(&dir.join("summary.json"), &text)?;
    println!("wrote the meshes and summary.json to {}", dir.display());
    Ok(())
}

fn save(dir: &Path, name: &str, mesh: &PolyMesh) -> Result<()> {
    write_mesh(&dir.join(name), mesh)
}

fn json<T: serde::Serialize>(v: &T) -> Result<serde_json::Value> {
    serde_json::to_value(v).map_err(|e| Error::InvalidSetup(format!("cannot encode: {e}")))
}
