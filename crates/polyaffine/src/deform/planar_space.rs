//! Handle edits beyond the affine space: a rigidity energy minimised over the vertex
//! positions subject to exact planarity of every face (and free-plane curve) with a free
//! vertex, handles hard.
//!
//! # Why a second space
//! The paper's handle tool (§3, App. B) works in the linear space of meshes whose faces are
//! affine images of the rest faces. On real meshes that space is small, so most natural
//! edits leave it and the affine solve meets the handles only in least squares, shearing
//! and stretching faces. The planar space drops the affine-map coupling and keeps only what
//! a designer asks for: planar faces that bend like material.
//!
//! # Problem
//! With `p` the rest positions and `x` the deformed ones (both on the copy scaled to a unit
//! bounding-box diagonal), per face f a rotation R_f (ARAP) or a similarity s_f R_f (ASAP),
//! e = x_i − x_j, d = p_i − p_j:
//!
//! ```text
//!   minimise   E(x) + B ½ (1/n) Σ_v |(L (x − p))_v|² / h̄²   (bending, below), with
//!              E(x) = Σ_f Σ_{(i,j) ∈ ∂f} w_ij [ α ½ |e − R_f d|² + (1 − α) ½ (|e| − |d|)² ]
//!   subject to every face (degree ≥ 4) and free-plane curve with a free vertex is planar,
//!              handle vertices at their targets, vertices outside the ROI at the input,
//! ```
//!
//! with w_ij = 1 / (N |p_i − p_j|²) (N the number of face edges): every edge counts by its
//! relative strain, which is what the edge-strain measures report. The first term is the
//! edge-based ARAP energy of Sorkine & Alexa ("As-rigid-as-possible surface modeling",
//! 2007) with one rotation per face instead of per vertex, the second the mass-spring
//! (edge-length) energy; α is [`PlanarSpaceOptions::face_weight`], default 0.2, chosen by
//! measurement (docs/planar-space.md): the face term alone stretches edges more (quadmesh
//! bend 1.28×, YasIsland mean strain 0.018), the length term alone leaves the faces' shear
//! free and did not converge in 100 iterations. The energy, its local step and Hessian are
//! in `deform::planar_energy`.
//!
//! The objective adds a bending term on the displacement u = x − p from the rest shape,
//! B ½ (1/n) Σ_v |(L u)_v|² / h̄² (L the umbrella Laplacian over the n interior vertices,
//! h̄ the mean rest edge length; B = [`PlanarSpaceOptions::bending`], default 0.5). It is
//! the planarizer's fairness term anchored at the rest positions (weight
//! w_f = B / (n h̄²), see `fairness_weight`), so its constant Hessian LᵀL and 2-ring
//! pattern are the planarizer's own. It is zero for translations and small for smooth
//! displacements, and penalises a vertex moving against its neighbours: on the six lift
//! (hole up by 1, rim held) without it the quad strip between hole and rim tips like a
//! lever and a vertex moves down by 1.32; with B = 0.5 the largest move is 1.10 × the
//! handle, the edge-strain bounds still met (docs/planar-space.md). The report's `energy`
//! is E alone (without the bending term).
//!
//! # Method
//! For fixed rotations E is a quadratic ½xᵀKx − bᵀx with a constant K (the edge Laplacian
//! ⊗ I₃, whose pattern lies inside the planarizer's "vertices sharing a face" pattern), and
//! by the envelope theorem ∇E(x) = Kx − b(R*(x)). So the planarizer's machinery serves
//! unchanged (`Planarizer::with_springs`: its objective is a quadratic with constant
//! Hessian and a settable linear term, the spring targets r_ij = R_f (p_i − p_j)), driven
//! by its optimality phase (`optimality_phase_with`): SQP on the planar set, each step
//! retracted onto it and kept if the true energy decreased. The retraction of a trial
//! factors once, at the trial point (`Planarizer::project_one_factorization`: a
//! Gauss–Newton projection, then chord solves with its factorization); a trial it cannot
//! retract is halved. It took two thirds to three quarters of the factorizations when it
//! refactored at every projection (docs/planar-space.md, "Cost").
//! At every accepted point the local step (`local::best_map` on the face's 3×3
//! cross-covariance; e/|e| for the length springs) sets the targets, and the exact
//! per-face Hessian of E (projected to ⪰ 0 where it is indefinite, see
//! `PlanarEnergy::hessian_correction`) replaces K_f, so the steps are (projected) Newton
//! steps. With the multipliers' constraint curvature the matrix can be indefinite (far from
//! the solution, where λ is poor); such an iteration takes the Gauss–Newton step instead
//! (the same energy Hessian, the constraints' ρJᵀJ only) and the next two skip the exact
//! matrix. That fallback gives much longer steps than projecting each face's whole block
//! (energy plus constraint curvature) to ⪰ 0: six lift 25 → 12 iterations, quadmesh bend
//! 33 → 20 (docs/planar-space.md, "Cost"). The SQP's penalty factor is the energy's (`planar_energy::PENALTY_FACTOR`, 3e-3
//! instead of the planarizer's 1e2: the large penalty capped the steps along nearly
//! dependent planarity constraints, and YasIsland's bend did not converge).
//! (Measured and dropped: trying the unprojected Hessian first, used whenever the whole
//! matrix factors, gave the same iteration counts; so did doubling the accepted step
//! while E kept falling.)
//!
//! It starts from the affine Deformer's result (handles and held vertices put exactly at
//! their targets, then retracted onto the planar set) and stops when every movable face is
//! planar to the tolerance and the relative stationarity ‖∇E + Jᵀλ‖ / ‖∇E‖ (planes and
//! positions as unknowns, ∇E by the envelope theorem) is below
//! [`PlanarSpaceOptions::stationarity`] (default 1e-3: the residual force is a thousandth
//! of the constraint forces). The reported residual
//! uses multipliers re-estimated at the final mesh (as `planarize` reports it).
//! (Measured and dropped, for the face energy and again for this one: an unconstrained
//! local-global warm start. Its faces are far from planar; on the six lift their
//! projection cost three times the constrained iterations, docs/planar-space.md.)
//!
//! # auto
//! [`Space::Auto`] keeps the affine solution when the handles are consistent with the
//! affine space (largest constraint residual ≤ 1e-9 × diagonal) and its movable faces are
//! planar to the tolerance (a near-planar input is not: its affine images stay near-planar),
//! else solves in the planar space. The report says which and why.

use super::planar_energy::PlanarEnergy;
use super::{DeformOptions, Deformer, Solution};
use crate::error::{Error, Result};
use crate::mesh::{PolyMesh, Vec3};
use crate::planarize::{LocalStep, PlanarizeOptions, Planarizer};
use crate::quality::{PlanaritySummary, bounding_box};
use crate::setup::ResolvedSetup;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Retractions (of up to 8 projections each) tried to make the warm start planar.
const INITIAL_RETRACTIONS: usize = 6;

/// The planarizer's fairness weight w_f = B / (n h̄²) for the bending weight B: n interior
/// (non-boundary) vertices and h̄ the mean rest edge length (normalized units), so the term
/// is B ½ mean_v (|(L u)_v| / h̄)², dimensionless like E and independent of the resolution.
fn fairness_weight(bending: f64, topo: &crate::mesh::Topology, rest_n: &[Vec3]) -> f64 {
    if bending == 0.0 || topo.edges.is_empty() {
        return 0.0;
    }
    let on_boundary = topo.boundary_vertex_mask();
    let mut used = vec![false; rest_n.len()];
    let mut h = 0.0;
    for e in &topo.edges {
        let [a, b] = e.vertices;
        used[a] = true;
        used[b] = true;
        h += (rest_n[a] - rest_n[b]).norm();
    }
    let h = h / topo.edges.len() as f64;
    let interior = (0..rest_n.len())
        .filter(|&v| used[v] && !on_boundary[v])
        .count()
        .max(1);
    bending / (interior as f64 * h * h)
}

/// Which solution space a deformation is solved in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Space {
    /// The paper's affine space (§3): always the affine Deformer's result.
    Affine,
    /// Rigidity energy subject to exact planarity (this module).
    Planar,
    /// Affine when the edit lies in the affine space (and its faces are planar), else
    /// planar.
    #[default]
    Auto,
}

/// Largest affine constraint residual (fraction of the diagonal) for which `auto` keeps the
/// affine solution.
pub const AFFINE_RESIDUAL_LIMIT: f64 = 1e-9;

/// What a stop at the iteration limit suggests (the library option and the CLI's).
const RAISE_ITERATIONS: &str =
    "(raise PlanarSpaceOptions::max_iterations, `deform --planar-iters` in the CLI)";

/// Options of the planar space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarSpaceOptions {
    /// Which space to solve in (auto: affine when the handles are consistent with it and
    /// its movable faces are planar, else planar).
    pub space: Space,
    /// Planarity tolerance of every movable face, percent.
    pub tolerance: f64,
    /// Relative stationarity ‖∇E + Jᵀλ‖ / ‖∇E‖ at which the iteration stops.
    pub stationarity: f64,
    /// Outer iteration limit.
    pub max_iterations: usize,
    /// Share α ∈ [0, 1] of the face-map (edge ARAP/ASAP) term in the rigidity energy; the
    /// rest is the edge-length (mass-spring) term (`deform::planar_energy`).
    #[serde(default = "default_face_weight")]
    pub face_weight: f64,
    /// Weight B ≥ 0 of the bending term: the planarizer's fairness ½ w_f Σ_v |(L u)_v|² on
    /// the displacement u = x − p from the rest shape (umbrella Laplacian over interior
    /// vertices), with w_f = B / (n h̄²) (n interior vertices, h̄ the mean rest edge length),
    /// so B weighs the mean squared |L u| / h̄ like E weighs the mean squared strain.
    #[serde(default = "default_bending")]
    pub bending: f64,
}

fn default_bending() -> f64 {
    PlanarSpaceOptions::default().bending
}

fn default_face_weight() -> f64 {
    PlanarSpaceOptions::default().face_weight
}

impl Default for PlanarSpaceOptions {
    fn default() -> Self {
        PlanarSpaceOptions {
            space: Space::Auto,
            tolerance: 1e-8,
            stationarity: 1e-3,
            max_iterations: 100,
            face_weight: 0.2,
            bending: 0.5,
        }
    }
}

/// What a [`PlanarSpaceDeformer::solve`] did. JSON keys are a contract (`deform --report`,
/// key `space`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpaceReport {
    /// "affine" or "planar": the space of the returned positions.
    pub used: Space,
    /// Why that space (the request, or auto's test with its numbers).
    pub reason: String,
    /// True iff the planar solve met both stopping tests (always true for affine).
    pub converged: bool,
    /// Outer (SQP) iterations of the planar solve (0 for affine).
    pub iterations: usize,
    /// Planarity of the faces with at least one free vertex (percent).
    pub planarity: PlanaritySummary,
    /// Largest |x_v − target_v| over the handle vertices / bounding-box diagonal.
    pub max_handle_error: f64,
    /// Relative KKT stationarity residual of the planar solve (None for affine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stationarity_residual: Option<f64>,
    /// Faces of degree ≥ 4 made only of held vertices (kept as they are; nothing can make
    /// them planar): count and indices.
    pub held_faces: usize,
    /// Their face indices.
    pub held_face_list: Vec<usize>,
    /// The rigidity energy E (`deform::planar_energy`) of the result, without the bending
    /// term.
    pub energy: f64,
    /// The same energy at the affine result.
    pub affine_energy: f64,
    /// Mean and max edge strain | |e| / |e₀| − 1 | of the result.
    pub mean_edge_strain: f64,
    /// Largest edge strain of the result.
    pub max_edge_strain: f64,
    /// Wall-clock time of the affine and planar solves, milliseconds (the CLI folds it into
    /// the command's `timings_ms.total`).
    pub time_ms: f64,
    /// Numeric factorizations of the planar solve (its main cost).
    #[serde(default)]
    pub factorizations: usize,
    /// Why the planar solve did not converge (None when it did, or for affine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

/// The result of [`PlanarSpaceDeformer::solve`].
#[derive(Debug, Clone)]
pub struct SpaceSolution {
    /// The returned positions, one per mesh vertex.
    pub positions: Vec<Vec3>,
    /// The affine solve (always run: it is the warm start and auto's test).
    pub affine: Solution,
    /// What the solve did and which space it used.
    pub report: SpaceReport,
}

/// A deformation setup solved in the affine or the planar space.
pub struct PlanarSpaceDeformer {
    affine: Deformer,
    options: PlanarSpaceOptions,
    local: PlanarEnergy,
    planarizer: Option<Planarizer>,
    rest: Vec<Vec3>,
    /// The rest positions on the normalized copy: the bending term's displacement origin.
    rest_n: Vec<Vec3>,
    faces: crate::mesh::FaceList,
    edges: Vec<(usize, usize)>,
    centre: Vec3,
    scale: f64,
    held: Vec<bool>,
    handle_vertices: Vec<usize>,
    held_faces: Vec<usize>,
    /// Why the planar space cannot be used with this setup (prescribed curve planes).
    unsupported: Option<String>,
}

impl PlanarSpaceDeformer {
    /// Sets up the affine [`Deformer`] (the warm start and auto's test) and, unless the
    /// space is affine, the planarizer with the edge springs over the ROI. Errors: those of
    /// [`Deformer::new`] and [`Planarizer`], invalid options.
    pub fn new(
        mesh: &PolyMesh,
        setup: &ResolvedSetup,
        options: &DeformOptions,
        space: &PlanarSpaceOptions,
    ) -> Result<Self> {
        if !(space.tolerance.is_finite() && space.tolerance > 0.0) {
            return Err(Error::invalid_setup(format!(
                "planar space: tolerance must be a positive number of percent, got {}",
                space.tolerance
            )));
        }
        if !(space.stationarity.is_finite() && space.stationarity > 0.0) {
            return Err(Error::invalid_setup(format!(
                "planar space: stationarity tolerance must be positive, got {}",
                space.stationarity
            )));
        }
        if space.max_iterations == 0 {
            // Zero iterations would return the retracted warm start as if it were a solve.
            return Err(Error::invalid_setup(
                "planar space: max_iterations must be at least 1",
            ));
        }
        if !(0.0..=1.0).contains(&space.face_weight) {
            return Err(Error::invalid_setup(format!(
                "planar space: face weight must be in [0, 1], got {}",
                space.face_weight
            )));
        }
        if !(space.bending.is_finite() && space.bending >= 0.0) {
            return Err(Error::invalid_setup(format!(
                "planar space: bending weight must be non-negative and finite, got {}",
                space.bending
            )));
        }
        let affine = Deformer::new(mesh, setup, options)?;
        let nv = mesh.num_vertices();
        let mut held = vec![false; nv];
        for v in setup.constrained_vertices() {
            held[v] = true;
        }
        let (lo, hi) = bounding_box(&mesh.positions);
        let centre = (lo + hi) * 0.5;
        let scale = (hi - lo).norm();
        let rest_n: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|p| (p - centre) / scale)
            .collect();
        let unsupported = setup
            .planar_curves
            .iter()
            .position(|c| c.plane.is_some())
            .map(|k| {
                format!(
                    "planar curve {k} has a prescribed plane, which only the affine space supports"
                )
            });
        let local = PlanarEnergy::new(
            options.energy,
            mesh.faces(),
            &held,
            &rest_n,
            space.face_weight,
        );
        let curves: Vec<Vec<usize>> = setup
            .planar_curves
            .iter()
            .filter(|c| c.plane.is_none())
            .map(|c| c.vertices.clone())
            .collect();
        let held_faces: Vec<usize> = (0..mesh.num_faces())
            .filter(|&f| mesh.faces().degree(f) >= 4 && mesh.face(f).iter().all(|&v| held[v]))
            .collect();
        let topo = crate::mesh::Topology::new(mesh.faces(), nv);
        let planarizer = if space.space == Space::Affine || unsupported.is_some() {
            None
        } else {
            let fixed: Vec<usize> = (0..nv).filter(|&v| held[v]).collect();
            let popts = PlanarizeOptions {
                tolerance: space.tolerance,
                closeness: 0.0,
                fairness: fairness_weight(space.bending, &topo, &rest_n),
                fixed,
                max_iterations: space.max_iterations,
                least_movement: false,
            };
            Some(Planarizer::with_springs(
                mesh,
                &curves,
                &popts,
                local.springs.clone(),
            )?)
        };
        let edges = topo
            .edges
            .iter()
            .map(|e| (e.vertices[0], e.vertices[1]))
            .collect();
        Ok(PlanarSpaceDeformer {
            handle_vertices: affine.handle_vertices().to_vec(),
            affine,
            options: space.clone(),
            local,
            planarizer,
            rest: mesh.positions.clone(),
            rest_n,
            faces: mesh.faces().clone(),
            edges,
            centre,
            scale,
            held,
            held_faces,
            unsupported,
        })
    }

    /// The affine Deformer (its handle order is the one `solve` expects).
    pub fn affine(&self) -> &Deformer {
        &self.affine
    }

    /// The handle vertices, in the order `solve` expects their targets.
    pub fn handle_vertices(&self) -> &[usize] {
        &self.handle_vertices
    }

    /// Solves for the handle targets (mesh units, ordered as `handle_vertices`).
    pub fn solve(&mut self, targets: &[Vec3]) -> Result<SpaceSolution> {
        let t0 = Instant::now();
        let affine = self.affine.solve(targets)?;
        let factorizations_before = self
            .planarizer
            .as_ref()
            .map_or(0, |p| p.numeric_factorizations());
        let tol = self.options.tolerance;
        let affine_planarity = self.movable_planarity(&affine.positions);
        let residual = affine.report.max_constraint_error;
        let (planar, reason) = match self.options.space {
            Space::Affine => (false, "requested".to_string()),
            Space::Planar => match &self.unsupported {
                Some(why) => return Err(Error::invalid_setup(format!("--space planar: {why}"))),
                None => (true, "requested".to_string()),
            },
            Space::Auto => {
                if let Some(why) = &self.unsupported {
                    (false, format!("auto: {why}"))
                } else if !(residual <= AFFINE_RESIDUAL_LIMIT) {
                    (
                        true,
                        format!(
                            "auto: the handles leave the affine space (constraint residual \
                             {residual:.2e} of the diagonal > {AFFINE_RESIDUAL_LIMIT:e})"
                        ),
                    )
                } else if !(affine_planarity.max <= tol) {
                    (
                        true,
                        format!(
                            "auto: the affine result is consistent (residual {residual:.2e}) \
                             but not planar (max {:.3e} % > {tol:e} %)",
                            affine_planarity.max
                        ),
                    )
                } else {
                    (
                        false,
                        format!(
                            "auto: the handles are consistent with the affine space (constraint \
                             residual {residual:.2e} of the diagonal <= {AFFINE_RESIDUAL_LIMIT:e}) \
                             and its faces are planar (max {:.3e} %)",
                            affine_planarity.max
                        ),
                    )
                }
            }
        };
        let affine_energy = self.local.targets(&self.normalize(&affine.positions)).1;
        let (positions, iterations, converged, stationarity) = if planar {
            let (p, it, conv, st) = self.solve_planar(&affine.positions, targets)?;
            (p, it, conv, Some(st))
        } else {
            (affine.positions.clone(), 0, true, None)
        };
        let energy = self.local.targets(&self.normalize(&positions)).1;
        let (mean_s, max_s) = self.edge_strain(&positions);
        let max_handle_error = self
            .handle_vertices
            .iter()
            .zip(targets)
            .map(|(&v, t)| (positions[v] - t).norm())
            .fold(0.0, f64::max)
            / self.scale;
        let planarity = self.movable_planarity(&positions);
        let message = (planar && !converged).then(|| {
            if planarity.max > tol {
                // A face with ≥ 4 held vertices that are not coplanar cannot become planar.
                let stuck = (0..self.faces.len()).find(|&f| {
                    let held: Vec<Vec3> = self
                        .faces
                        .face(f)
                        .iter()
                        .filter(|&&v| self.held[v])
                        .map(|&v| positions[v])
                        .collect();
                    held.len() >= 4 && crate::quality::polygon_planarity(&held) > tol
                });
                match stuck {
                    Some(f) => format!(
                        "planarity {:.3e} % > {tol:e} %: face {f} has held vertices (handles or \
                         outside the ROI) that are not coplanar, so exact planarity is impossible \
                         with this setup; returned the best compromise found",
                        planarity.max
                    ),
                    None => format!(
                        "planarity {:.3e} % > {tol:e} % after {iterations} iterations \
                         {RAISE_ITERATIONS}",
                        planarity.max
                    ),
                }
            } else {
                format!(
                    "planar to the tolerance, but the stationarity {:.2e} is above {:e} after \
                     {iterations} iterations {RAISE_ITERATIONS}",
                    stationarity.unwrap_or(f64::NAN),
                    self.options.stationarity
                )
            }
        });
        let factorizations = self
            .planarizer
            .as_ref()
            .map_or(0, |p| p.numeric_factorizations())
            - factorizations_before;
        let report = SpaceReport {
            factorizations,
            message,
            used: if planar { Space::Planar } else { Space::Affine },
            reason,
            converged,
            iterations,
            planarity,
            max_handle_error,
            stationarity_residual: stationarity.filter(|s| s.is_finite()),
            held_faces: self.held_faces.len(),
            held_face_list: self.held_faces.clone(),
            energy,
            affine_energy,
            mean_edge_strain: mean_s,
            max_edge_strain: max_s,
            time_ms: t0.elapsed().as_secs_f64() * 1e3,
        };
        Ok(SpaceSolution {
            positions,
            affine,
            report,
        })
    }

    fn normalize(&self, p: &[Vec3]) -> Vec<Vec3> {
        p.iter().map(|q| (q - self.centre) / self.scale).collect()
    }

    /// Planarity of the faces of degree ≥ 4 with a free vertex.
    fn movable_planarity(&self, p: &[Vec3]) -> PlanaritySummary {
        let faces = (0..self.faces.len())
            .filter(|&f| self.faces.degree(f) >= 4)
            .map(|f| self.faces.face(f))
            .filter(|face| face.iter().any(|&v| !self.held[v]));
        PlanaritySummary::of_faces(faces, p)
    }

    /// Mean and max | |e| / |e₀| − 1 | over the mesh edges.
    fn edge_strain(&self, p: &[Vec3]) -> (f64, f64) {
        let (mut sum, mut max) = (0.0, 0.0f64);
        for ratio in crate::quality::edge_length_ratios(self.edges.iter().copied(), &self.rest, p) {
            let s = (ratio - 1.0).abs();
            sum += s;
            max = max.max(s);
        }
        (sum / self.edges.len().max(1) as f64, max)
    }

    /// The planar solve from the affine result: returns mesh-unit positions, iterations,
    /// convergence and the final stationarity residual.
    fn solve_planar(
        &mut self,
        affine: &[Vec3],
        targets: &[Vec3],
    ) -> Result<(Vec<Vec3>, usize, bool, f64)> {
        let tol = self.options.tolerance;
        let stat_tol = self.options.stationarity;
        let max_it = self.options.max_iterations;
        // Held vertices exactly at their targets (mesh units), the rest from the affine
        // result.
        let mut exact = affine.to_vec();
        for v in 0..exact.len() {
            if self.held[v] {
                exact[v] = self.rest[v];
            }
        }
        for (&v, &t) in self.handle_vertices.iter().zip(targets) {
            exact[v] = t;
        }
        let mut x = self.normalize(&exact);
        let trace = std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some();
        let local = &self.local;
        let planarizer = self.planarizer.as_mut().expect("planar space set up");
        planarizer.set_spring_targets(&local.targets(&x).0);
        // A feasible start: the affine result retracted onto the planar set (it moves the
        // vertices by the order of the affine result's planarity error).
        planarizer.start_at(&x)?;
        let f_warm = planarizer.numeric_factorizations();
        // Far from planar (hexagons, whose affine space is smallest), one retraction (8
        // Gauss–Newton projections) may not reach the tolerance; a few more finish it.
        for _ in 0..INITIAL_RETRACTIONS {
            if planarizer.retract(&mut x, tol)? {
                break;
            }
        }
        if trace {
            eprintln!(
                "planar space warm-start retraction: {} factorizations",
                planarizer.numeric_factorizations() - f_warm
            );
        }
        // The planarizer's objective reads x − x0 only in its fairness term (closeness is
        // 0): anchored at the rest shape it is the bending term on the displacement.
        let (constrained, stationarity) = planarizer.optimality_phase_with(
            &mut x,
            &self.rest_n,
            tol,
            (stat_tol, max_it),
            Some(local as &dyn LocalStep),
            trace,
        )?;
        let converged = planarizer.movable_planarity_of(&x).max <= tol && stationarity <= stat_tol;
        let iterations = constrained;
        let out: Vec<Vec3> = (0..x.len())
            .map(|v| {
                if self.held[v] {
                    exact[v]
                } else {
                    x[v] * self.scale + self.centre
                }
            })
            .collect();
        Ok((out, iterations, converged, stationarity))
    }
}
