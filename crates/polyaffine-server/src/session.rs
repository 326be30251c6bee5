//! One editing session: the state behind one browser connection, with no I/O in it, so the
//! server, `polyaffine bench drag` and the tests drive the very same code.
//!
//! All maths is the library's: [`Deformer`] (kept, with its one factorization, until the
//! ROI, the handle set, the planar loop, the energy or λ change), [`Interpolator`],
//! [`ShapeSpace`] and [`Planarizer`].

use crate::protocol::{ClientMsg, ServerMsg, Stats, encode_positions};
use nalgebra::Matrix4;
use polyaffine::deform::{DeformOptions, Deformer, Energy};
use polyaffine::info::MeshInfo;
use polyaffine::interp::{InterpOptions, Interpolator};
use polyaffine::planarize::{PlanarizeOptions, Planarizer};
use polyaffine::quality::{self, PlanaritySummary};
use polyaffine::setup::{CurveSpec, HandleSpec, RoiSpec, Selection, Setup};
use polyaffine::shape_space::{ShapeSpace, ShapeSpaceOptions};
use polyaffine::{Element, Error, PolyMesh, Result, Topology, Vec3};
use std::time::{Duration, Instant};

/// Local/global iterations per `Deformer::solve` call. The frame budget is spent in calls
/// of this size, each warm-started from the last; a call is started only if it is expected
/// to end within the budget, and every update makes at least one.
pub const ITERATIONS_PER_CALL: usize = 1;

/// Default time budget of one update (solve), ms: a 60 Hz frame minus drawing time.
pub const FRAME_BUDGET_MS: f64 = 12.0;

/// A reply to the page: JSON or a binary positions frame.
#[derive(Debug, Clone, PartialEq)]
pub enum Reply {
    /// A JSON message.
    Json(ServerMsg),
    /// A positions frame ([`crate::protocol::encode_positions`]).
    Binary(Vec<u8>),
}

/// What the deformer was built for; a change means a new factorization.
#[derive(Debug, Clone, PartialEq)]
struct DeformerKey {
    roi: Option<Vec<usize>>,
    handles: Vec<Vec<usize>>,
    planar_loop: Option<usize>,
    energy: Energy,
    lambda: f64,
}

/// One undo step.
#[derive(Debug, Clone)]
struct Snapshot {
    positions: Vec<Vec3>,
    roi: Option<Vec<usize>>,
    handles: Vec<Vec<usize>>,
    base: Vec<Vec<Vec3>>,
    targets: Vec<Vec<Vec3>>,
}

/// One editing session (one browser connection): the mesh, the handles and ROI, the factored
/// deformer and the undo stack.
pub struct Session {
    name: String,
    rest: PolyMesh,
    topo: Topology,
    /// The latest edit (what export writes).
    positions: Vec<Vec3>,
    roi: Option<Vec<usize>>,
    handles: Vec<Vec<usize>>,
    /// Per handle group: positions when the current drag began, and current targets.
    base: Vec<Vec<Vec3>>,
    targets: Vec<Vec<Vec3>>,
    planar_loop: Option<usize>,
    energy: Energy,
    lambda: f64,
    deformer: Option<(DeformerKey, Deformer)>,
    /// Targets changed and the solve has not converged yet.
    dirty: bool,
    /// A drag is running (its undo snapshot is already taken).
    dragging: bool,
    undo: Vec<Snapshot>,
    redo: Vec<Snapshot>,
    interpolator: Option<Interpolator>,
    shape_space: Option<ShapeSpace>,
    budget: Duration,
    /// Number of `Deformer::new` calls (factorizations), for tests.
    factorizations: usize,
}

impl Session {
    /// A session on `mesh`, named `name`; fails if the mesh has no faces.
    pub fn new(name: &str, mesh: PolyMesh) -> Result<Session> {
        if mesh.num_faces() == 0 {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                format!("{name}: the mesh has no faces"),
            ));
        }
        let topo = Topology::new(mesh.faces(), mesh.num_vertices());
        Ok(Session {
            name: name.to_string(),
            positions: mesh.positions.clone(),
            rest: mesh,
            topo,
            roi: None,
            handles: Vec::new(),
            base: Vec::new(),
            targets: Vec::new(),
            planar_loop: None,
            energy: Energy::Arap,
            lambda: 1.0,
            deformer: None,
            dirty: false,
            dragging: false,
            undo: Vec::new(),
            redo: Vec::new(),
            interpolator: None,
            shape_space: None,
            budget: Duration::from_secs_f64(FRAME_BUDGET_MS / 1e3),
            factorizations: 0,
        })
    }

    /// Sets the solve time budget of one update (default [`FRAME_BUDGET_MS`]).
    pub fn set_budget(&mut self, budget: Duration) {
        self.budget = budget;
    }
    /// The mesh's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The rest mesh.
    pub fn rest(&self) -> &PolyMesh {
        &self.rest
    }
    /// The current edit, as a mesh.
    pub fn current_mesh(&self) -> PolyMesh {
        self.rest
            .with_positions(self.positions.clone())
            .expect("positions always match the rest mesh")
    }
    /// The current edit's positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }
    /// True while a drag is not yet solved to convergence.
    pub fn needs_refinement(&self) -> bool {
        self.dirty
    }
    /// How many times the deformer was built and factored (a test of factorization reuse).
    pub fn factorizations(&self) -> usize {
        self.factorizations
    }

    /// The greeting: the mesh, its positions and the state.
    pub fn hello(&self) -> Vec<Reply> {
        let info = serde_json::to_value(MeshInfo::compute(&self.rest, false))
            .unwrap_or(serde_json::Value::Null);
        let mut out = vec![Reply::Json(ServerMsg::Mesh {
            name: self.name.clone(),
            faces: self.rest.faces().iter().map(|f| f.to_vec()).collect(),
            boundary_loops: self.topo.boundary_loops.clone(),
            info,
        })];
        out.extend(self.frame(&self.positions.clone(), 0, 0.0, true, 0.0, "load"));
        out.push(self.state());
        out
    }

    fn state(&self) -> Reply {
        Reply::Json(ServerMsg::State {
            can_undo: !self.undo.is_empty(),
            can_redo: !self.redo.is_empty(),
            energy: match self.energy {
                Energy::Arap => "arap".into(),
                Energy::Asap => "asap".into(),
            },
            lambda: self.lambda,
            handles: self.handles.clone(),
            roi: self.roi.clone(),
            planar_loop: self.planar_loop,
        })
    }

    /// Binary positions and face planarity, then the stats.
    fn frame(
        &self,
        positions: &[Vec3],
        iterations: usize,
        solve_ms: f64,
        converged: bool,
        max_constraint_error: f64,
        source: &str,
    ) -> Vec<Reply> {
        let mesh = self
            .rest
            .with_positions(positions.to_vec())
            .expect("positions match the rest mesh");
        let per_face = quality::face_planarity(&mesh);
        let stats = PlanaritySummary::of_mesh(&mesh);
        vec![
            Reply::Binary(encode_positions(positions, &per_face)),
            Reply::Json(ServerMsg::Stats(Stats {
                planarity: stats,
                iterations,
                solve_ms,
                converged,
                max_constraint_error,
                source: source.into(),
            })),
        ]
    }

    fn snapshot(&self) -> Snapshot {
        Snapshot {
            positions: self.positions.clone(),
            roi: self.roi.clone(),
            handles: self.handles.clone(),
            base: self.base.clone(),
            targets: self.targets.clone(),
        }
    }

    fn push_undo(&mut self) {
        self.undo.push(self.snapshot());
        self.redo.clear();
    }

    fn restore(&mut self, s: Snapshot) -> Result<()> {
        self.positions = s.positions;
        self.roi = s.roi;
        self.handles = s.handles;
        self.base = s.base;
        self.targets = s.targets;
        self.dirty = false;
        self.dragging = false;
        self.edited();
        self.warm_start_from_current()
    }

    /// The edit changed: cached interpolation/shape space no longer describe it.
    fn edited(&mut self) {
        self.interpolator = None;
    }

    fn warm_start_from_current(&mut self) -> Result<()> {
        let current = self.key();
        if let Some((key, d)) = &mut self.deformer {
            if *key == current {
                d.set_initial_positions(&self.positions)?;
            } else {
                self.deformer = None;
            }
        }
        Ok(())
    }

    fn key(&self) -> DeformerKey {
        DeformerKey {
            roi: self.roi.clone(),
            handles: self.handles.clone(),
            planar_loop: self.planar_loop,
            energy: self.energy,
            lambda: self.lambda,
        }
    }

    fn check_vertices(&self, what: &str, vs: &[usize]) -> Result<()> {
        let nv = self.rest.num_vertices();
        if let Some(&v) = vs.iter().find(|&&v| v >= nv) {
            return Err(Error::invalid_setup(format!(
                "{what}: vertex {v} does not exist (the mesh has {nv} vertices)"
            )));
        }
        Ok(())
    }

    /// The deformer for the current key, built (one factorization) if needed.
    fn deformer(&mut self) -> Result<&mut Deformer> {
        let key = self.key();
        let stale = match &self.deformer {
            Some((k, _)) => *k != key,
            None => true,
        };
        if stale {
            self.deformer = None;
            let setup = Setup {
                roi: match &self.roi {
                    None => RoiSpec::All,
                    Some(v) => RoiSpec::Select(Selection {
                        vertices: Some(v.clone()),
                        ..Default::default()
                    }),
                },
                handles: self
                    .handles
                    .iter()
                    .map(|g| HandleSpec {
                        select: Selection {
                            vertices: Some(g.clone()),
                            ..Default::default()
                        },
                        ..Default::default()
                    })
                    .collect(),
                planar_curves: self
                    .planar_loop
                    .map(|k| CurveSpec {
                        boundary_loop: Some(k),
                        ..Default::default()
                    })
                    .into_iter()
                    .collect(),
                relative: false,
            };
            let resolved = setup.resolve(&self.rest, &self.topo)?;
            let options = DeformOptions {
                energy: self.energy,
                lambda: self.lambda,
                max_iters: ITERATIONS_PER_CALL,
                ..Default::default()
            };
            let mut d = Deformer::new(&self.rest, &resolved, &options)?;
            self.factorizations += 1;
            // Budgeted slices: polish (exact constraints) only once converged.
            d.set_lazy_polish(true);
            d.set_initial_positions(&self.positions)?;
            self.deformer = Some((key, d));
        }
        Ok(&mut self.deformer.as_mut().expect("just built").1)
    }

    /// Applies one message; returns the replies. An error leaves the session as it was
    /// (the caller sends it as an `error` message).
    pub fn apply(&mut self, msg: ClientMsg) -> Result<Vec<Reply>> {
        match msg {
            ClientMsg::SetRoi { vertices } => {
                if let Some(v) = &vertices {
                    self.check_vertices("ROI", v)?;
                    if v.is_empty() {
                        return Err(Error::invalid_setup("ROI: no vertices selected"));
                    }
                }
                self.push_undo();
                self.roi = vertices;
                self.deformer = None;
                Ok(vec![self.state()])
            }
            ClientMsg::SetHandles { groups } => {
                for (k, g) in groups.iter().enumerate() {
                    self.check_vertices(&format!("handle {k}"), g)?;
                    if g.is_empty() {
                        return Err(Error::invalid_setup(format!("handle {k} has no vertices")));
                    }
                }
                self.push_undo();
                self.base = groups
                    .iter()
                    .map(|g| g.iter().map(|&v| self.positions[v]).collect())
                    .collect();
                self.targets = self.base.clone();
                self.handles = groups;
                self.deformer = None;
                Ok(vec![self.state()])
            }
            ClientMsg::SetPlanarLoop { boundary_loop } => {
                if boundary_loop.is_some_and(|k| k >= self.topo.boundary_loops.len()) {
                    let k = boundary_loop.unwrap_or_default();
                    return Err(Error::invalid_setup(format!(
                        "boundary loop {k} does not exist (the mesh has {})",
                        self.topo.boundary_loops.len()
                    )));
                }
                self.planar_loop = boundary_loop;
                self.deformer = None;
                self.dirty = !self.handles.is_empty();
                Ok(vec![self.state()])
            }
            ClientMsg::SetEnergy { energy } => {
                self.energy = match energy.as_str() {
                    "arap" => Energy::Arap,
                    "asap" => Energy::Asap,
                    other => {
                        return Err(Error::invalid_setup(format!(
                            "energy must be \"arap\" or \"asap\", got \"{other}\""
                        )));
                    }
                };
                self.deformer = None;
                self.dirty = !self.handles.is_empty();
                Ok(vec![self.state()])
            }
            ClientMsg::SetLambda { lambda } => {
                if !(lambda.is_finite() && lambda >= 0.0) {
                    return Err(Error::invalid_setup(format!(
                        "lambda must be a non-negative number, got {lambda}"
                    )));
                }
                self.lambda = lambda;
                self.deformer = None;
                self.dirty = !self.handles.is_empty();
                Ok(vec![self.state()])
            }
            ClientMsg::Drag { handle, matrix } => {
                if handle >= self.handles.len() {
                    return Err(Error::invalid_setup(format!(
                        "drag: handle {handle} does not exist ({} handle groups)",
                        self.handles.len()
                    )));
                }
                if !matrix.iter().all(|x| x.is_finite()) {
                    return Err(Error::invalid_setup(
                        "drag: the transform has a non-finite entry",
                    ));
                }
                if !self.dragging {
                    self.push_undo();
                    self.dragging = true;
                }
                let m = Matrix4::from_column_slice(&matrix);
                self.targets[handle] = self.base[handle]
                    .iter()
                    .map(|p| m.transform_point(&(*p).into()).coords)
                    .collect();
                self.dirty = true;
                self.edited();
                Ok(vec![])
            }
            ClientMsg::DragEnd => {
                self.dragging = false;
                // The next drag of a group starts from where its targets are now.
                self.base = self.targets.clone();
                Ok(vec![self.state()])
            }
            ClientMsg::Undo => {
                let s = self
                    .undo
                    .pop()
                    .ok_or_else(|| Error::invalid_setup("nothing to undo"))?;
                self.redo.push(self.snapshot());
                self.restore(s)?;
                self.after_jump("undo")
            }
            ClientMsg::Redo => {
                let s = self
                    .redo
                    .pop()
                    .ok_or_else(|| Error::invalid_setup("nothing to redo"))?;
                self.undo.push(self.snapshot());
                self.restore(s)?;
                self.after_jump("redo")
            }
            ClientMsg::Reset => {
                self.push_undo();
                self.positions = self.rest.positions.clone();
                self.base = self
                    .handles
                    .iter()
                    .map(|g| g.iter().map(|&v| self.positions[v]).collect())
                    .collect();
                self.targets = self.base.clone();
                self.dirty = false;
                self.edited();
                self.warm_start_from_current()?;
                self.after_jump("reset")
            }
            ClientMsg::Planarize => {
                let t0 = Instant::now();
                let fixed: Vec<usize> = self.handles.iter().flatten().copied().collect();
                let current = self.current_mesh();
                let mut p = Planarizer::new(
                    &current,
                    &PlanarizeOptions {
                        fixed,
                        ..Default::default()
                    },
                )?;
                let result = p.solve(&self.positions, None)?;
                self.push_undo();
                self.positions = result.positions;
                self.dirty = false;
                self.edited();
                self.warm_start_from_current()?;
                let ms = t0.elapsed().as_secs_f64() * 1e3;
                let mut out = self.frame(
                    &self.positions.clone(),
                    result.report.iterations,
                    ms,
                    true,
                    0.0,
                    "planarize",
                );
                out.push(self.state());
                Ok(out)
            }
            ClientMsg::Interpolate { t } => {
                if !(t.is_finite() && (-1.0..=2.0).contains(&t)) {
                    return Err(Error::invalid_setup(format!(
                        "interpolation t must be in [-1, 2], got {t}"
                    )));
                }
                let t0 = Instant::now();
                if self.interpolator.is_none() {
                    let target = self.current_mesh();
                    self.interpolator = Some(Interpolator::new(
                        &self.rest,
                        &[target],
                        &InterpOptions::default(),
                    )?);
                }
                let frame = self.interpolator.as_mut().expect("built").frame(t)?;
                let ms = t0.elapsed().as_secs_f64() * 1e3;
                Ok(self.frame(
                    &frame.positions,
                    0,
                    ms,
                    true,
                    frame.max_constraint_error,
                    "interpolate",
                ))
            }
            ClientMsg::ShapeSpace { modes } => {
                let space = ShapeSpace::new(
                    &self.current_mesh(),
                    &ShapeSpaceOptions {
                        modes,
                        ..Default::default()
                    },
                )?;
                let reply = modes_msg(&space);
                self.shape_space = Some(space);
                Ok(vec![reply])
            }
            ClientMsg::ShapeSpacePoint { pair, u, v } => {
                let t0 = Instant::now();
                let space = self.space()?;
                let positions = space.at((pair[0], pair[1]), u, v)?;
                let ms = t0.elapsed().as_secs_f64() * 1e3;
                Ok(self.frame(&positions, 0, ms, true, 0.0, "shape_space"))
            }
            ClientMsg::Recentre { pair, u, v } => {
                let t0 = Instant::now();
                let space = self
                    .shape_space
                    .as_mut()
                    .ok_or_else(|| Error::invalid_setup("compute the shape space first"))?;
                space.recenter(&[(pair[0], u), (pair[1], v)])?;
                let positions = space.origin();
                let reply = modes_msg(space);
                let ms = t0.elapsed().as_secs_f64() * 1e3;
                let mut out = vec![reply];
                out.extend(self.frame(&positions, 0, ms, true, 0.0, "shape_space"));
                Ok(out)
            }
            ClientMsg::Reload => Err(Error::invalid_setup(
                "reload is handled by the server, not the session",
            )),
        }
    }

    fn space(&self) -> Result<&ShapeSpace> {
        self.shape_space
            .as_ref()
            .ok_or_else(|| Error::invalid_setup("compute the shape space first"))
    }

    fn after_jump(&mut self, source: &str) -> Result<Vec<Reply>> {
        let mut out = self.frame(&self.positions.clone(), 0, 0.0, true, 0.0, source);
        out.push(self.state());
        Ok(out)
    }

    /// One update: if the targets changed, solve within the frame budget (at least one
    /// call), warm-started from the last solution, and return the positions and stats.
    /// `None` when there is nothing to solve. Call again while
    /// [`Session::needs_refinement`] to refine to convergence once the hand stops.
    pub fn step(&mut self) -> Result<Option<Vec<Reply>>> {
        if !self.dirty || self.handles.is_empty() {
            self.dirty = false;
            return Ok(None);
        }
        let t0 = Instant::now();
        let targets: Vec<Vec3> = self.targets.iter().flatten().copied().collect();
        let budget = self.budget;
        let mut iterations = 0;
        let solved = self.deformer().and_then(|d| {
            let start = Instant::now();
            loop {
                let call = Instant::now();
                let s = d.solve(&targets)?;
                iterations += s.report.iterations;
                // Stop before a call that would end past the budget (calls take about the
                // same time each), so an update overruns only when one call alone does.
                if s.report.converged || start.elapsed() + call.elapsed() > budget {
                    break Ok(s);
                }
            }
        });
        let solution = match solved {
            Ok(s) => s,
            Err(e) => {
                // Not retried on every idle tick: the page gets the error once.
                self.dirty = false;
                return Err(e);
            }
        };
        self.positions = solution.positions;
        self.dirty = !solution.report.converged;
        let positions = self.positions.clone();
        let mut out = self.frame(
            &positions,
            iterations,
            0.0,
            solution.report.converged,
            solution.report.max_constraint_error,
            "deform",
        );
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        if let Some(Reply::Json(ServerMsg::Stats(s))) = out.last_mut() {
            s.solve_ms = ms;
        }
        Ok(Some(out))
    }
}

fn modes_msg(space: &ShapeSpace) -> Reply {
    Reply::Json(ServerMsg::Modes {
        eigenvalues: space.modes().iter().map(|m| m.eigenvalue).collect(),
        dimension: space.report().dimension,
    })
}
