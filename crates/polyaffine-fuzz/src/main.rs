//! `polyaffine-fuzz`: a small mutation-based fuzzer for the library, on the stable toolchain
//! (no sanitizer runtime, no nightly). See docs/fuzzing.md.
//!
//! Targets: `obj`, `off`, `ply` (the readers, then topology, `info` and a write/read round
//! trip of what was read) and `setup` (a mutated deformation setup and mutated options
//! through `deform`, `planarize`, `explore` and `interpolate` on small generated meshes).
//! Inputs are mutated from seeds: generated meshes in every format and encoding, the meshes
//! in crates/polyaffine/tests/data, and the files of `--data DIR` (e.g. ../shared/data).
//!
//! A failure is a panic, an input that takes longer than `--slow` seconds (default 5: the
//! fuzzer runs in the dev profile, several times slower than release; a watchdog ends
//! the run if one takes longer than 10 × that), a non-finite number in a result, a result
//! beyond the coordinate range, an error message with raw control characters, or a round
//! trip that changes the mesh. Each failing input is written to `--failures DIR` (with a
//! `.txt` saying why) and can be re-run with `--replay FILE`. The exit code is 1 if any
//! failure was found.

use polyaffine::deform::{DeformOptions, Deformer, Energy, FaceWeighting};
use polyaffine::interp::{InterpOptions, Interpolator};
use polyaffine::io::{Format, read_mesh_bytes};
use polyaffine::mesh::MAX_COORDINATE;
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::setup::Setup;
use polyaffine::shape_space::{EigenSolver, EnergyMix, ShapeSpace, ShapeSpaceOptions};
use polyaffine::{PolyMesh, Topology, Vec3};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// xorshift64*: deterministic for a given `--seed`, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Target {
    Obj,
    Off,
    Ply,
    Setup,
}

impl Target {
    const ALL: [Target; 4] = [Target::Obj, Target::Off, Target::Ply, Target::Setup];
    fn name(self) -> &'static str {
        match self {
            Target::Obj => "obj",
            Target::Off => "off",
            Target::Ply => "ply",
            Target::Setup => "setup",
        }
    }
    fn extension(self) -> &'static str {
        match self {
            Target::Setup => "json",
            t => t.name(),
        }
    }
    fn format(self) -> Option<Format> {
        match self {
            Target::Obj => Some(Format::Obj),
            Target::Off => Some(Format::Off),
            Target::Ply => Some(Format::Ply),
            Target::Setup => None,
        }
    }
}

struct Args {
    seconds: Option<f64>,
    failures: PathBuf,
    seed: u64,
    targets: Vec<Target>,
    data: Vec<PathBuf>,
    slow: f64,
    replay: Vec<PathBuf>,
}

const USAGE: &str = "usage: polyaffine-fuzz [--seconds S | --forever] [--failures DIR] [--seed N] \
[--target obj|off|ply|setup]... [--data DIR]... [--slow SECONDS] [--replay FILE]...";

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        seconds: Some(45.0),
        failures: PathBuf::from("fuzz-failures"),
        seed: 0x5EED,
        targets: Vec::new(),
        data: Vec::new(),
        slow: 5.0,
        replay: Vec::new(),
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value\n{USAGE}"));
        match arg.as_str() {
            "--seconds" => {
                a.seconds = Some(
                    value("--seconds")?
                        .parse()
                        .map_err(|e| format!("--seconds: {e}"))?,
                )
            }
            "--forever" => a.seconds = None,
            "--failures" => a.failures = PathBuf::from(value("--failures")?),
            "--seed" => {
                a.seed = value("--seed")?
                    .parse()
                    .map_err(|e| format!("--seed: {e}"))?
            }
            "--slow" => {
                a.slow = value("--slow")?
                    .parse()
                    .map_err(|e| format!("--slow: {e}"))?
            }
            "--data" => a.data.push(PathBuf::from(value("--data")?)),
            "--replay" => a.replay.push(PathBuf::from(value("--replay")?)),
            "--target" => {
                let t = value("--target")?;
                let t = Target::ALL
                    .into_iter()
                    .find(|x| x.name() == t)
                    .ok_or(format!("unknown target '{t}'\n{USAGE}"))?;
                a.targets.push(t);
            }
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument '{other}'\n{USAGE}")),
        }
    }
    if a.targets.is_empty() {
        a.targets = Target::ALL.to_vec();
    }
    a.seed = a.seed.max(1);
    Ok(a)
}

/// Small exactly planar and non-planar meshes the fuzzer builds itself.
fn generated_meshes() -> Vec<PolyMesh> {
    let mut out = Vec::new();
    let net = |nx: usize, ny: usize| {
        let c: Vec<Vec3> = (0..nx)
            .map(|i| Vec3::new(i as f64, 0.0, 0.1 * (i as f64).powi(2)))
            .collect();
        let d: Vec<Vec3> = (0..ny)
            .map(|j| Vec3::new(0.0, j as f64, -0.07 * (j as f64).powi(2)))
            .collect();
        polyaffine::generate::translational_net(&c, &d)
    };
    out.extend(net(4, 3).ok());
    out.extend(net(6, 5).ok());
    let profile = [(1.0, 0.0), (1.3, 0.5), (1.1, 1.0)];
    out.extend(polyaffine::generate::revolution(&profile, 6).ok());
    out.extend(PolyMesh::from_faces(
        vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        &[vec![0, 1, 2]],
    ));
    let hexagon: Vec<Vec3> = (0..6)
        .map(|k| {
            let a = k as f64 * std::f64::consts::FRAC_PI_3;
            Vec3::new(a.cos(), a.sin(), 0.01 * (k % 2) as f64)
        })
        .collect();
    out.extend(PolyMesh::from_faces(hexagon, &[vec![0, 1, 2, 3, 4, 5]]));
    out
}

/// Seeds for a reader: generated meshes in every encoding of the format, then files.
fn reader_seeds(target: Target, dirs: &[PathBuf]) -> Vec<Vec<u8>> {
    use polyaffine::io::ply;
    let mut seeds = Vec::new();
    for m in generated_meshes() {
        match target {
            Target::Obj => seeds.push(polyaffine::io::obj::to_bytes(&m)),
            Target::Off => seeds.push(polyaffine::io::off::to_bytes(&m)),
            Target::Ply => {
                for enc in [
                    ply::Encoding::Ascii,
                    ply::Encoding::BinaryLittleEndian,
                    ply::Encoding::BinaryBigEndian,
                ] {
                    seeds.extend(ply::to_bytes(&m, &[], enc).ok());
                }
            }
            Target::Setup => {}
        }
    }
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries.filter_map(|e| Some(e.ok()?.path())).collect();
        files.sort();
        for f in files {
            let ext = f
                .extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase);
            let small = std::fs::metadata(&f).is_ok_and(|m| m.len() <= 256 * 1024);
            if ext.as_deref() == Some(target.name()) && small {
                seeds.extend(std::fs::read(&f).ok());
            }
        }
    }
    seeds
}

/// Tokens that have broken readers before, or sit on a boundary.
const INTERESTING: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "3",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "9223372036854775807",
    "-9223372036854775808",
    "1e308",
    "-1.8e308",
    "1e100",
    "1.0000001e100",
    "1e-320",
    "nan",
    "inf",
    "-0",
    "0x10",
    "1e",
    ".",
    "100000",
    "\r",
    "\r\n",
    "\n",
    "\u{feff}",
    "\\",
    "#",
    "/",
    "//",
    "f",
    "v",
    "vn",
    "OFF",
    "COFF",
    "NOFF",
    "ply",
    "end_header",
    "element vertex 3",
    "element face 1",
    "element foo 18446744073709551615",
    "property float x",
    "property list uchar int vertex_indices",
    "format ascii 1.0",
    "format binary_little_endian 1.0",
    "\u{1b}[31m",
    "\0",
    "\u{7f}",
];

fn mutate_bytes(rng: &mut Rng, input: &mut Vec<u8>, seeds: &[Vec<u8>]) {
    let rounds = 1 + rng.below(8);
    for _ in 0..rounds {
        let len = input.len();
        match rng.below(10) {
            0 if len > 0 => {
                let i = rng.below(len);
                input[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                input[i] = rng.next() as u8;
            }
            2 => {
                let i = rng.below(len + 1);
                let n = 1 + rng.below(8);
                let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
                input.splice(i..i, bytes);
            }
            3 if len > 0 => {
                let i = rng.below(len);
                let n = 1 + rng.below((len - i).min(64));
                input.drain(i..i + n);
            }
            4 if len > 0 => {
                // Duplicate a range (repeated records, e.g. 50,000 identical faces).
                let i = rng.below(len);
                let n = 1 + rng.below((len - i).min(256));
                let copy = input[i..i + n].to_vec();
                let times = if rng.chance(0.1) {
                    1 + rng.below(200)
                } else {
                    1
                };
                for _ in 0..times {
                    input.splice(i..i, copy.iter().copied());
                }
            }
            5 | 6 => {
                // Replace a token (a run of non-space bytes) with an interesting one.
                if len == 0 {
                    input.extend_from_slice(rng.pick(INTERESTING).as_bytes());
                    continue;
                }
                let mut i = rng.below(len);
                while i > 0 && !input[i - 1].is_ascii_whitespace() {
                    i -= 1;
                }
                let mut j = i;
                while j < len && !input[j].is_ascii_whitespace() {
                    j += 1;
                }
                input.splice(i..j, rng.pick(INTERESTING).bytes());
            }
            7 => {
                let i = rng.below(len + 1);
                input.splice(i..i, rng.pick(INTERESTING).bytes());
            }
            8 if !seeds.is_empty() => {
                // Splice in part of another seed.
                let other = rng.pick(seeds);
                if !other.is_empty() {
                    let a = rng.below(other.len());
                    let b = a + rng.below((other.len() - a).min(512)) + 1;
                    let i = rng.below(len + 1);
                    input.splice(i..i, other[a..b.min(other.len())].iter().copied());
                }
            }
            _ => {
                // Line endings: all LF to CR or CRLF, or a byte-order mark in front.
                match rng.below(3) {
                    0 => input
                        .iter_mut()
                        .filter(|b| **b == b'\n')
                        .for_each(|b| *b = b'\r'),
                    1 => {
                        let mut out = Vec::with_capacity(input.len() * 2);
                        for &b in input.iter() {
                            if b == b'\n' {
                                out.push(b'\r');
                            }
                            out.push(b);
                        }
                        *input = out;
                    }
                    _ => {
                        input.splice(0..0, [0xEF, 0xBB, 0xBF]);
                    }
                }
            }
        }
        input.truncate(4 << 20);
    }
}

/// An error message must not carry raw control characters (they would drive the terminal).
fn check_message(e: &polyaffine::Error) -> Result<(), String> {
    let msg = e.to_string();
    if msg.is_empty() {
        return Err("an empty error message".into());
    }
    if msg.chars().any(|c| c.is_control()) {
        return Err(format!(
            "error message with raw control characters: {msg:?}"
        ));
    }
    Ok(())
}

fn check_positions(what: &str, p: &[Vec3]) -> Result<(), String> {
    match p
        .iter()
        .position(|q| q.iter().any(|c| !c.is_finite() || c.abs() > MAX_COORDINATE))
    {
        Some(v) => Err(format!("{what}: vertex {v} is out of range: {:?}", p[v])),
        None => Ok(()),
    }
}

fn finite(what: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(format!("{what} is not finite: {v}")),
        None => Ok(()),
    }
}

fn run_reader(format: Format, bytes: &[u8]) -> Result<(), String> {
    let ext = match format {
        Format::Obj => "obj",
        Format::Off => "off",
        Format::Ply => "ply",
    };
    let path = PathBuf::from(format!("fuzz.{ext}"));
    let loaded = match read_mesh_bytes(bytes, format, &path) {
        Ok(l) => l,
        Err(e) => return check_message(&e),
    };
    let mesh = &loaded.mesh;
    check_positions("read", &mesh.positions)?;
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let _ = topo.genus(mesh.faces());
    let info = polyaffine::info::MeshInfo::compute(mesh, loaded.one_based);
    let json = serde_json::to_value(&info).map_err(|e| format!("info does not encode: {e}"))?;
    if json
        .get("planarity")
        .is_some_and(|p| p.to_string().contains("null"))
    {
        return Err(format!(
            "info has a non-finite planarity: {}",
            json["planarity"]
        ));
    }
    // What was read writes and reads back as the same mesh, bit for bit.
    let again_path = PathBuf::from("roundtrip.ply");
    let written = polyaffine::io::mesh_bytes(&again_path, mesh).map_err(|e| e.to_string())?;
    let again = read_mesh_bytes(&written, Format::Ply, &again_path)
        .map_err(|e| format!("the written mesh does not read back: {e}"))?;
    if again.mesh != *mesh {
        return Err("the write/read round trip changed the mesh".into());
    }
    Ok(())
}

/// One setup-target input: which mesh, which command, the setup text and the options.
fn setup_input(rng: &mut Rng, meshes: &[PolyMesh], seeds: &[Vec<u8>]) -> Vec<u8> {
    let num = |rng: &mut Rng| -> serde_json::Value {
        let choices = [
            "0", "1", "-1", "0.5", "2", "1e-16", "1e-300", "1e16", "1e100", "1e300", "-1e300", "3",
            "8", "20",
        ];
        let choice: &&str = rng.pick(&choices);
        serde_json::from_str(choice).expect("valid numbers")
    };
    let mut setup = rng.pick(seeds).clone();
    if rng.chance(0.7) {
        mutate_bytes(rng, &mut setup, seeds);
    }
    let command = *rng.pick(&["deform", "planarize", "explore", "interpolate"]);
    let options = serde_json::json!({
        "energy": rng.below(2), "lambda": num(rng), "tol": num(rng), "max_iters": rng.below(25),
        "anderson": rng.below(8), "weights": rng.below(3), "closeness": num(rng),
        "fairness": num(rng), "modes": rng.below(12), "space_tol": if rng.chance(0.5) { num(rng) } else { serde_json::Value::Null },
        "trivial": rng.below(16), "solver": rng.below(3), "similarity": num(rng), "dirichlet": num(rng),
        "t": num(rng), "perturb": num(rng), "planarize": rng.chance(0.2),
    });
    let doc = serde_json::json!({
        "mesh": rng.below(meshes.len()),
        "command": command,
        "setup": String::from_utf8_lossy(&setup),
        "options": options,
    });
    serde_json::to_vec_pretty(&doc).expect("encodes")
}

fn run_setup(input: &[u8], meshes: &[PolyMesh]) -> Result<(), String> {
    let doc: serde_json::Value =
        serde_json::from_slice(input).map_err(|e| format!("not a setup-target input: {e}"))?;
    let o = &doc["options"];
    let f = |k: &str| o[k].as_f64().unwrap_or(0.0);
    let u = |k: &str| o[k].as_u64().unwrap_or(0) as usize;
    let mesh = meshes
        .get(doc["mesh"].as_u64().unwrap_or(0) as usize)
        .ok_or("no such mesh")?;
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let text = doc["setup"].as_str().unwrap_or("");
    let resolved = Setup::from_json(text).and_then(|s| s.resolve(mesh, &topo));
    let ok_or_message = |r: polyaffine::Result<()>| match r {
        Ok(()) => Ok(()),
        Err(e) => check_message(&e),
    };
    match doc["command"].as_str().unwrap_or("") {
        "deform" => {
            let setup = match resolved {
                Ok(s) => s,
                Err(e) => return check_message(&e),
            };
            let opts = DeformOptions {
                energy: if u("energy") == 0 {
                    Energy::Arap
                } else {
                    Energy::Asap
                },
                lambda: f("lambda"),
                weighting: [
                    FaceWeighting::InverseArea,
                    FaceWeighting::Area,
                    FaceWeighting::Uniform,
                ][u("weights") % 3],
                tol: f("tol"),
                max_iters: u("max_iters"),
                anderson_depth: u("anderson"),
            };
            let mut d = match Deformer::new(mesh, &setup, &opts) {
                Ok(d) => d,
                Err(e) => return check_message(&e),
            };
            let targets = d.targets_from_setup(&setup);
            match d.solve(&targets) {
                Ok(s) => {
                    check_positions("deform", &s.positions)?;
                    let r = &s.report;
                    finite(
                        "a deform report number",
                        &[
                            r.energy,
                            r.rigidity_error,
                            r.max_constraint_error,
                            r.max_handle_error,
                        ],
                    )?;
                    if o["planarize"].as_bool().unwrap_or(false) {
                        let fixed = setup.constrained_vertices();
                        let ft: Vec<Vec3> = fixed.iter().map(|&v| s.positions[v]).collect();
                        let popts = PlanarizeOptions {
                            fixed,
                            ..Default::default()
                        };
                        let r = Planarizer::new(mesh, &popts)
                            .and_then(|mut p| p.solve(&s.positions, Some(&ft)));
                        if let Ok(r) = &r {
                            check_positions("deform --planarize", &r.positions)?;
                        }
                        ok_or_message(r.map(|_| ()))?;
                    }
                    Ok(())
                }
                Err(e) => check_message(&e),
            }
        }
        "planarize" => {
            let fixed = resolved
                .map(|s| s.constrained_vertices())
                .unwrap_or_default();
            let opts = PlanarizeOptions {
                tolerance: f("tol"),
                closeness: f("closeness"),
                fairness: f("fairness"),
                fixed,
                max_iterations: u("max_iters"),
                least_movement: false,
            };
            let r = Planarizer::new(mesh, &opts).and_then(|mut p| p.solve(&mesh.positions, None));
            if let Ok(r) = &r {
                check_positions("planarize", &r.positions)?;
                finite(
                    "a planarize report number",
                    &[r.report.output_planarity.max, r.report.max_displacement],
                )?;
            }
            ok_or_message(r.map(|_| ()))
        }
        "explore" => {
            let t = u("trivial");
            let opts = ShapeSpaceOptions {
                energy: EnergyMix {
                    similarity: f("similarity"),
                    dirichlet: f("dirichlet"),
                },
                modes: u("modes"),
                tol: o["space_tol"].as_f64(),
                trivial: polyaffine::shape_space::TrivialFilter {
                    translations: t & 1 != 0,
                    rotations: t & 2 != 0,
                    scale: t & 4 != 0,
                    affine: t & 8 != 0,
                },
                solver: [EigenSolver::Auto, EigenSolver::Dense, EigenSolver::Sparse]
                    [u("solver") % 3],
            };
            let r = ShapeSpace::new(mesh, &opts).and_then(|s| {
                for m in s.modes() {
                    finite("an eigenvalue", &[m.eigenvalue])
                        .map_err(polyaffine::Error::Numerical)?;
                }
                if s.modes().len() >= 2 {
                    let p = s.at((0, 1), f("t"), f("lambda"))?;
                    check_positions("explore --at", &p).map_err(polyaffine::Error::Numerical)?;
                }
                Ok(())
            });
            if let Err(polyaffine::Error::Numerical(m)) = &r
                && (m.starts_with("an eigenvalue") || m.starts_with("explore --at"))
            {
                return Err(m.clone());
            }
            ok_or_message(r)
        }
        _ => {
            // interpolate: the target is the mesh with every vertex moved by `perturb`.
            let a = f("perturb");
            let moved: Vec<Vec3> = mesh
                .positions
                .iter()
                .enumerate()
                .map(|(i, p)| p + Vec3::new((i % 3) as f64, (i % 5) as f64, 1.0) * a)
                .collect();
            let target = match mesh.with_positions(moved) {
                Ok(t) => t,
                Err(e) => return check_message(&e),
            };
            let opts = InterpOptions {
                lambda: f("lambda"),
                weighting: FaceWeighting::InverseArea,
                ..InterpOptions::default()
            };
            let r = Interpolator::new(mesh, &[target], &opts).and_then(|mut i| i.frame(f("t")));
            if let Ok(fr) = &r {
                check_positions("interpolate", &fr.positions)?;
                finite("a frame's constraint error", &[fr.max_constraint_error])?;
            }
            ok_or_message(r.map(|_| ()))
        }
    }
}

fn setup_seeds() -> Vec<Vec<u8>> {
    [
        r#"{"roi":"all","relative":true,"handles":[{"box":{"min":[0,0,0],"max":[0.3,1,1]}},{"box":{"min":[0.7,0,0],"max":[1,1,1]},"rotate":{"axis":[0,1,0],"degrees":40},"translate":[0,0,0.2]}]}"#,
        r#"{"roi":"all","handles":[{"vertices":[0,1],"translate":[0,0,1]},{"vertices":[2],"scale":2}]}"#,
        r#"{"roi":{"vertices":[0,1,2,3,4,5]},"handles":[{"vertices":[0],"positions":[[0,0,1]]}],"planar_curves":[{"vertices":[0,1,2]}]}"#,
        r#"{"roi":"all","handles":[{"boundary_loop":0,"rotate":{"axis":[1,0,0],"degrees":30,"center":[0,0,0]}}],"planar_curves":[{"boundary_loop":0,"plane":{"normal":[0,0,1],"point":[0,0,0]}}]}"#,
        r#"{"roi":"all","handles":[]}"#,
    ]
    .iter()
    .map(|s| s.as_bytes().to_vec())
    .collect()
}

/// The input being run now, for the watchdog.
static CURRENT: Mutex<Option<(Instant, Target, Vec<u8>)>> = Mutex::new(None);
/// The message of the last panic (the hook keeps the terminal quiet).
static PANIC: Mutex<String> = Mutex::new(String::new());

fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

fn save_failure(dir: &Path, target: Target, input: &[u8], why: &str) -> PathBuf {
    let _ = std::fs::create_dir_all(dir);
    let stem = format!("{}-{:016x}", target.name(), fnv(input));
    let path = dir.join(format!("{stem}.{}", target.extension()));
    let _ = std::fs::write(&path, input);
    let _ = std::fs::write(dir.join(format!("{stem}.txt")), format!("{why}\n"));
    path
}

fn run_one(target: Target, input: &[u8], meshes: &[PolyMesh]) -> Result<(), String> {
    let outcome = std::panic::catch_unwind(|| match target.format() {
        Some(format) => run_reader(format, input),
        None => run_setup(input, meshes),
    });
    match outcome {
        Ok(r) => r,
        Err(_) => Err(format!(
            "panic: {}",
            PANIC.lock().map(|p| p.clone()).unwrap_or_default()
        )),
    }
}

fn main() {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut p) = PANIC.lock() {
            *p = info.to_string();
        }
    }));
    let meshes = generated_meshes();

    if !args.replay.is_empty() {
        let mut failed = 0;
        for file in &args.replay {
            let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
            let Some(target) = Target::ALL.into_iter().find(|t| t.extension() == ext) else {
                eprintln!("{}: unknown extension", file.display());
                std::process::exit(2);
            };
            let input = std::fs::read(file).unwrap_or_else(|e| {
                eprintln!("{}: {e}", file.display());
                std::process::exit(2)
            });
            let t0 = Instant::now();
            let r = run_one(target, &input, &meshes);
            let secs = t0.elapsed().as_secs_f64();
            match r {
                Ok(()) => println!("{}: ok ({secs:.3} s)", file.display()),
                Err(e) => {
                    failed += 1;
                    println!("{}: FAILED ({secs:.3} s): {e}", file.display());
                }
            }
        }
        std::process::exit(i32::from(failed > 0));
    }

    // Seeds: the MIT meshes of the test suite and, when present, the shared data.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    // (CI passes no --data: its tests must not depend on ../shared, which a clone lacks.)
    let mut dirs = vec![root.join("crates/polyaffine/tests/data")];
    dirs.extend(args.data.iter().cloned());
    let seeds: Vec<(Target, Vec<Vec<u8>>)> = args
        .targets
        .iter()
        .map(|&t| {
            let s = if t == Target::Setup {
                setup_seeds()
            } else {
                reader_seeds(t, &dirs)
            };
            (t, s)
        })
        .collect();

    // Watchdog: an input that runs for 10 × --slow is a hang; record it and stop.
    let hang = Duration::from_secs_f64(args.slow * 10.0);
    let failures_dir = args.failures.clone();
    std::thread::spawn(move || {
        loop {
            std::thread::sleep(Duration::from_millis(100));
            let guard = CURRENT.lock().unwrap_or_else(|e| e.into_inner());
            if let Some((start, target, input)) = guard.as_ref()
                && start.elapsed() > hang
            {
                let p = save_failure(
                    &failures_dir,
                    *target,
                    input,
                    "hang: still running after the watchdog limit",
                );
                eprintln!("HANG: {} (input saved to {})", target.name(), p.display());
                std::process::exit(1);
            }
        }
    });

    let mut rng = Rng(args.seed);
    let start = Instant::now();
    let mut tried = [0u64; 4];
    let mut found = 0u64;
    let mut last_print = Instant::now();
    let budget = args.seconds.map(Duration::from_secs_f64);
    while budget.is_none_or(|b| start.elapsed() < b) {
        let (target, pool) = &seeds[rng.below(seeds.len())];
        let input = if *target == Target::Setup {
            setup_input(&mut rng, &meshes, pool)
        } else {
            let mut input = if pool.is_empty() || rng.chance(0.02) {
                Vec::new()
            } else {
                rng.pick(pool).clone()
            };
            mutate_bytes(&mut rng, &mut input, pool);
            input
        };
        *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) =
            Some((Instant::now(), *target, input.clone()));
        let t0 = Instant::now();
        let mut result = run_one(*target, &input, &meshes);
        let secs = t0.elapsed().as_secs_f64();
        *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = None;
        if result.is_ok() && secs > args.slow {
            result = Err(format!("slow: {secs:.2} s (limit {} s)", args.slow));
        }
        let k = Target::ALL.iter().position(|t| t == target).unwrap_or(0);
        tried[k] += 1;
        if let Err(why) = result {
            found += 1;
            let p = save_failure(&args.failures, *target, &input, &why);
            eprintln!(
                "FAILURE ({}): {why}\n  input: {}",
                target.name(),
                p.display()
            );
        }
        if last_print.elapsed() > Duration::from_secs(30) {
            last_print = Instant::now();
            eprintln!(
                "{:.0} s: {} inputs, {found} failures",
                start.elapsed().as_secs_f64(),
                tried.iter().sum::<u64>()
            );
        }
    }
    let total: u64 = tried.iter().sum();
    let per: Vec<String> = Target::ALL
        .iter()
        .zip(tried)
        .filter(|(t, _)| args.targets.contains(t))
        .map(|(t, n)| format!("{} {n}", t.name()))
        .collect();
    println!(
        "polyaffine-fuzz: {total} inputs in {:.1} s ({}), {found} failures{}",
        start.elapsed().as_secs_f64(),
        per.join(", "),
        if found > 0 {
            format!(" (inputs in {})", args.failures.display())
        } else {
            String::new()
        }
    );
    // The plain closing line CI logs are read for.
    println!("fuzz: {} passed, {found} failed", total - found);
    std::process::exit(i32::from(found > 0));
}
