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
            return Err(Error::invalid_setup(format!(
                "--out {}: exists, is not empty and is not an earlier demo output; choose another --out",
                dir.display()
            )));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut summary = serde_json::Map::new();

    // 1. An exactly planar quad mesh: a surface of revolution (planar trapezoids).
    let vase = RevolutionParams::default().build()?;
    let info = MeshInfo::compute(&vase, false);
    eprintln!(
        "vase: {} vertices, {} planar quads, {}, planarity max {}",
        info.vertices,
        info.faces,
        crate::human::count(info.boundary_loops, "boundary loop"),
        crate::human::percent(info.planarity.max)
    );
    save(dir, "vase.obj", &vase)?;
    summary.insert("vase_info".into(), json(&info)?);

    // 2. Handle-driven ASAP: hold the bottom ring and lift the top ring. Affine maps keep
    //    the ratio of a trapezoid's parallel edges, so the radii must keep their ratios,
    //    while the heights are free: this edit lies in the exact affine shape space and
    //    the result is exactly planar (a widening of one ring alone would not be).
    let topo = Topology::new(vase.faces(), vase.num_vertices());
    let vase_setup = Setup::from_json(
        r#"{"roi":"all","handles":[{"boundary_loop":0},
            {"boundary_loop":1,"translate":[0,0,0.8]}]}"#,
    )?;
    save_setup(dir, "vase-setup.json", &vase_setup)?;
    let setup = vase_setup.resolve(&vase, &topo)?;
    let opts = DeformOptions {
        energy: Energy::Asap,
        ..Default::default()
    };
    let mut deformer = Deformer::new(&vase, &setup, &opts)?;
    let solution = deformer.solve(&deformer.targets_from_setup(&setup))?;
    let r = &solution.report;
    eprintln!(
        "deform (ASAP): {} iterations, planarity max {}, constraint error {} of the diagonal, factorize {}, {} per iteration",
        r.iterations,
        crate::human::percent(r.output_planarity.max),
        crate::human::number(r.max_constraint_error),
        crate::human::duration_ms(r.timings_ms.factorize),
        crate::human::duration_ms(r.timings_ms.per_iteration)
    );
    let deformed = vase.with_positions(solution.positions.clone())?;
    save(dir, "vase-deformed.obj", &deformed)?;
    summary.insert("deform".into(), json(r)?);
    let mut page = Page::default();
    page.picture(
        dir,
        "1-vase-edit.png",
        "ASAP edit of an exactly planar quad vase: bottom ring held, top ring lifted",
        &[(&vase, "input".into()), (&deformed, "ASAP edit".into())],
        2,
        vec![
            ("planarity max / mean (%)", stats(&r.output_planarity)),
            (
                "constraint error",
                crate::human::number(r.max_constraint_error),
            ),
            ("iterations", r.iterations.to_string()),
            (
                "factor / per iteration (ms)",
                format!(
                    "{} / {}",
                    crate::human::number(r.timings_ms.factorize),
                    crate::human::number(r.timings_ms.per_iteration)
                ),
            ),
        ],
    )?;

    // 3. Interpolation and extrapolation between the two poses (one solve per frame).
    let mut interp = Interpolator::new(
        &vase,
        std::slice::from_ref(&deformed),
        &InterpOptions::default(),
    )?;
    let mut frames = Vec::new();
    let mut strip = vec![
        (vase.clone(), "t = 0".to_string()),
        (deformed.clone(), "t = 1".into()),
    ];
    let mut strip_rows = Vec::new();
    for t in [0.5, 1.5] {
        let f = interp.frame(t)?;
        strip.insert(
            if t < 1.0 { 1 } else { 3 },
            (
                vase.with_positions(f.positions.clone())?,
                format!("t = {t}"),
            ),
        );
        strip_rows.push((
            if t < 1.0 {
                "t = 0.5: planarity max / mean (%), solve ms"
            } else {
                "t = 1.5: planarity max / mean (%), solve ms"
            },
            format!(
                "{}, {}",
                stats(&f.output_planarity),
                crate::human::number(f.solve_ms)
            ),
        ));
        let name = format!("vase-t{t}.obj");
        save(dir, &name, &vase.with_positions(f.positions.clone())?)?;
        eprintln!(
            "interpolate t = {t}: planarity max {}, {}",
            crate::human::percent(f.output_planarity.max),
            crate::human::duration_ms(f.solve_ms)
        );
        frames.push(
            serde_json::json!({"t": t, "file": name, "output_planarity": f.output_planarity}),
        );
    }
    summary.insert("interpolate".into(), serde_json::Value::Array(frames));
    let strip_refs: Vec<(&PolyMesh, String)> = strip.iter().map(|(m, c)| (m, c.clone())).collect();
    page.picture(
        dir,
        "2-interpolate.png",
        "Interpolation (t = 0.5) and extrapolation (t = 1.5) between the two poses",
        &strip_refs,
        4,
        strip_rows,
    )?;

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
    let hex_setup = Setup::slab_bend(&hex, 40.0);
    save_setup(dir, "hex-setup.json", &hex_setup)?;
    let hsetup = hex_setup.resolve(&hex, &htopo)?;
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
    eprintln!(
        "planar hexagons bent 40°: least-squares planarity max {}, after planarize {} ({} iterations, max move {} of the diagonal)",
        crate::human::percent(hsol.report.output_planarity.max),
        crate::human::percent(planar.report.output_planarity.max),
        planar.report.iterations,
        crate::human::number(planar.report.max_displacement)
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
    let bent = hex.with_positions(hsol.positions.clone())?;
    let fixed_hex = hex.with_positions(planar.positions.clone())?;
    page.picture(
        dir,
        "3-hexagons.png",
        "Planar hexagons bent by 40° (met in least squares), then planarized",
        &[
            (&hex, "input".into()),
            (&bent, "bent (least squares)".into()),
            (&fixed_hex, "planarized".into()),
        ],
        3,
        vec![
            (
                "bent: planarity max / mean (%)",
                stats(&hsol.report.output_planarity),
            ),
            (
                "bent: constraint error",
                crate::human::number(hsol.report.max_constraint_error),
            ),
            (
                "planarized: planarity max / mean (%)",
                stats(&planar.report.output_planarity),
            ),
            ("planarize iterations", planar.report.iterations.to_string()),
        ],
    )?;

    // 5. The paper's Fig. 1: one edit inside the affine space of an exactly planar
    //    translational net (row 0 held, column 0 turned by 60°), by polyaffine, by
    //    vertex-based ARAP and by a first-order tangent step.
    let net = polyaffine::generate::TranslationalParams {
        nx: 16,
        ny: 10,
        ..Default::default()
    }
    .build()?;
    save(dir, "net.obj", &net)?;
    let center: [f64; 3] = net.positions[0].into();
    let (row, col): (Vec<usize>, Vec<usize>) =
        ((0..=16).collect(), (1..=10).map(|j| j * 17).collect());
    let net_setup = Setup::from_json(
        &serde_json::json!({"roi": "all", "handles": [
            {"vertices": row},
            {"vertices": col, "rotate": {"axis": [1, 0, 0], "degrees": 60, "center": center}}]})
        .to_string(),
    )?;
    save_setup(dir, "compare-setup.json", &net_setup)?;
    let nsetup = net_setup.resolve(&net, &Topology::new(net.faces(), net.num_vertices()))?;
    let methods = crate::common::with_spinner("Fig. 1 comparison", || {
        crate::cmd::compare::run_methods(&net, &nsetup, Energy::Asap, "obj")
    })?;
    let names = [
        "(a) polyaffine ASAP",
        "(b) vertex ARAP",
        "(c) first-order step",
    ];
    let mut rows = Vec::new();
    let mut panels = Vec::new();
    for ((m, rep), name) in methods.iter().zip(names) {
        eprintln!(
            "Fig. 1 {name}: planarity max {}, mean {}",
            crate::human::percent(rep.planarity.max),
            crate::human::percent(rep.planarity.mean)
        );
        rows.push((
            name,
            format!(
                "{} ({})",
                stats(&rep.planarity),
                crate::human::duration_ms(rep.ms)
            ),
        ));
        panels.push((
            m,
            format!("{name}: max {}", crate::human::percent(rep.planarity.max)),
        ));
    }
    summary.insert(
        "compare".into(),
        serde_json::json!({
            "polyaffine": methods[0].1, "vertex_arap": methods[1].1, "first_order": methods[2].1
        }),
    );
    page.picture(
        dir,
        "4-compare.png",
        "Fig. 1: the same edit by polyaffine, vertex ARAP and a first-order step (planarity max / mean %)",
        &panels,
        3,
        rows,
    )?;
    page.write(dir)?;

    let text = serde_json::to_string_pretty(&serde_json::Value::Object(summary))
        .map_err(|e| Error::invalid_setup(format!("cannot encode the summary: {e}")))?;
    write_json(&dir.join("summary.json"), &text)?;
    eprintln!(
        "wrote the meshes, pictures, index.html and summary.json to {}",
        dir.display()
    );
    Ok(())
}

fn save(dir: &Path, name: &str, mesh: &PolyMesh) -> Result<()> {
    write_mesh(&dir.join(name), mesh)
}

/// Writes a setup the demo used next to its meshes, so that the same edit can be re-run
/// with `polyaffine deform MESH --setup NAME`.
fn save_setup(dir: &Path, name: &str, setup: &Setup) -> Result<()> {
    let text = serde_json::to_string_pretty(setup)
        .map_err(|e| Error::invalid_setup(format!("cannot encode the setup: {e}")))?;
    write_json(&dir.join(name), &text)
}

fn json<T: serde::Serialize>(v: &T) -> Result<serde_json::Value> {
    serde_json::to_value(v).map_err(|e| Error::invalid_setup(format!("cannot encode: {e}")))
}

fn stats(p: &polyaffine::quality::PlanaritySummary) -> String {
    use crate::human::number;
    format!("{} / {}", number(p.max), number(p.mean))
}

/// The demo's gallery: one section per picture with its metrics, written as a single HTML
/// file next to the pictures (relative links only, no scripts, no network).
#[derive(Default)]
struct Page {
    sections: Vec<Section>,
}

/// (title, picture file, metrics as (name, value)).
type Section = (String, String, Vec<(String, String)>);

impl Page {
    /// Draws `meshes` into DIR/`file` and adds a section for it.
    fn picture(
        &mut self,
        dir: &Path,
        file: &str,
        title: &str,
        meshes: &[(&PolyMesh, String)],
        columns: usize,
        metrics: Vec<(&str, String)>,
    ) -> Result<()> {
        let png = crate::cmd::render::panels_png(meshes, columns, [420, 380])?;
        polyaffine::io::write_atomic(&dir.join(file), &png)?;
        let metrics = metrics
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        self.sections
            .push((title.to_string(), file.to_string(), metrics));
        Ok(())
    }

    fn write(&self, dir: &Path) -> Result<()> {
        let esc = |s: &str| {
            s.replace('&', "&amp;")
                .replace('<', "&lt;")
                .replace('>', "&gt;")
                .replace('"', "&quot;")
        };
        let mut html = String::from(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n\
             <title>polyaffine demo</title>\n<style>body{font-family:sans-serif;max-width:1300px;\
             margin:2em auto;color:#222}img{max-width:100%;border:1px solid #ccc}\
             td{padding:2px 12px 2px 0}</style></head><body>\n<h1>polyaffine demo</h1>\n\
             <p>Faces are coloured by planarity on the viridis scale from 0 to 1 % (above: \
             saturated); back faces are tinted red. Made by <code>cargo run --release -- demo\
             </code>; the meshes and <a href=\"summary.json\">summary.json</a> are in this \
             directory.</p>\n",
        );
        for (title, file, metrics) in &self.sections {
            html.push_str(&format!(
                "<h2>{}</h2>\n<img src=\"{}\" alt=\"{}\">\n<table>\n",
                esc(title),
                esc(file),
                esc(title)
            ));
            for (k, v) in metrics {
                html.push_str(&format!(
                    "<tr><td>{}</td><td>{}</td></tr>\n",
                    esc(k),
                    esc(v)
                ));
            }
            html.push_str("</table>\n");
        }
        html.push_str("</body></html>\n");
        polyaffine::io::write_atomic(&dir.join("index.html"), html.as_bytes())
    }
}
