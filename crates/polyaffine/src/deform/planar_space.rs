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
//! bounding-box diagonal), per face f a rotation R_f (ARAP) or a similarity s_f R_f (ASAP):
//!
//! ```text
//!   minimise   E(x) = min_{R_f} ½ Σ_f Σ_{(i,j) ∈ ∂f} w_ij |(x_i − x_j) − R_f (p_i − p_j)|²
//!   subject to every face (degree ≥ 4) and free-plane curve with a free vertex is planar,
//!              handle vertices at their targets, vertices outside the ROI at the input,
//! ```
//!
//! with w_ij = 1 / (N |p_i − p_j|²) (N the number of face edges): every edge counts by its
//! relative strain, which is what the edge-strain measures report. This is the edge-based
//! ARAP energy of Sorkine & Alexa ("As-rigid-as-possible surface modeling", 2007) with one
//! rotation per face instead of per vertex.
//!
//! # Method
//! For fixed rotations E is a quadratic ½xᵀKx − bᵀx with a constant K (the edge Laplacian
//! ⊗ I₃, whose pattern lies inside the planarizer's "vertices sharing a face" pattern), and
//! by the envelope theorem ∇E(x) = Kx − b(R*(x)). So the planarizer's machinery serves
//! unchanged (`Planarizer::with_springs`: its objective is a quadratic with constant
//! Hessian and a settable linear term, the spring targets r_ij = R_f (p_i − p_j)), driven
//! by its optimality phase (`optimality_phase_with`): SQP on the planar set, each step
//! retracted onto it by the planarizer's projection and kept if the true energy decreased.
//! At every accepted point the local step (`local::best_map` on the face's 3×3
//! cross-covariance) sets the targets, and for ARAP the exact per-face Hessian of E
//! (K_f − BᵀG⁻¹B, see `arap_hessian_correction`, projected to ⪰ 0) replaces K_f, so the
//! steps are (projected) Newton steps. ASAP keeps K (local-global steps).
//!
//! It starts from the affine Deformer's result (handles and held vertices put exactly at
//! their targets, then retracted onto the planar set) and stops when every movable face is
//! planar to the tolerance and the relative stationarity ‖∇E + Jᵀλ‖ / ‖∇E‖ (planes and
//! positions as unknowns, ∇E by the envelope theorem) is below
//! [`PlanarSpaceOptions::stationarity`] (default 1e-3: the residual force is a thousandth
//! of the constraint forces). The reported residual
//! uses multipliers re-estimated at the final mesh (as `planarize` reports it).
//! (Measured and dropped: an unconstrained local-global warm start. Its faces are far from
//! planar, and their projection cost more constrained iterations than it saved.)
//!
//! # auto
//! [`Space::Auto`] keeps the affine solution when the handles are consistent with the
//! affine space (largest constraint residual ≤ 1e-9 × diagonal) and its movable faces are
//! planar to the tolerance (a near-planar input is not: its affine images stay near-planar),
//! else solves in the planar space. The report says which and why.

use super::local::{Energy, best_map};
use super::{DeformOptions, Deformer, Solution};
use crate::error::{Error, Result};
use crate::mesh::{PolyMesh, Vec3};
use crate::planarize::{LocalStep, PlanarizeOptions, Planarizer};
use crate::quality::{PlanarityStats, bounding_box};
use crate::setup::ResolvedSetup;
use nalgebra::{DMatrix, Matrix3};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Retractions (of up to 8 projections each) tried to make the warm start planar.
const INITIAL_RETRACTIONS: usize = 6;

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
}

impl Default for PlanarSpaceOptions {
    fn default() -> Self {
        PlanarSpaceOptions {
            space: Space::Auto,
            tolerance: 1e-8,
            stationarity: 1e-3,
            max_iterations: 100,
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
    pub planarity: PlanarityStats,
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
    /// The pair-ARAP (or ASAP) energy E of the result and of the affine result.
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

/// One face's vertex pairs: the springs `first..first + count`, with the pairs' positions
/// in the face (local vertex indices).
struct FacePairs {
    first: usize,
    count: usize,
    degree: usize,
    local: Vec<(usize, usize)>,
}

/// The pair springs of the rigidity energy and its local step.
struct FaceRotations {
    energy: Energy,
    springs: Vec<(usize, usize, f64)>,
    /// Per spring: normalized rest difference p_i − p_j.
    spring_rest: Vec<Vec3>,
    groups: Vec<FacePairs>,
}

/// A deformation setup solved in the affine or the planar space.
pub struct PlanarSpaceDeformer {
    affine: Deformer,
    options: PlanarSpaceOptions,
    local: FaceRotations,
    planarizer: Option<Planarizer>,
    rest: Vec<Vec3>,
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
        // Polygons whose pairs carry springs: faces, then free-plane curves (their vertex
        // pairs are not coupled by a rotation of their own: curves only constrain).
        let mut springs = Vec::new();
        let mut spring_rest = Vec::new();
        let mut groups = Vec::new();
        for face in mesh.faces().iter() {
            let first = springs.len();
            let mut local = Vec::new();
            if face.iter().any(|&v| !held[v]) {
                let k = face.len();
                for a in 0..k {
                    let b = (a + 1) % k;
                    {
                        let (i, j) = (face[a], face[b]);
                        let d = rest_n[i] - rest_n[j];
                        springs.push((i, j, 1.0 / d.norm_squared()));
                        spring_rest.push(d);
                        local.push((a, b));
                    }
                }
            }
            groups.push(FacePairs {
                first,
                count: springs.len() - first,
                degree: face.len(),
                local,
            });
        }
        let total = springs.len().max(1) as f64;
        for s in &mut springs {
            s.2 /= total;
        }
        let curves: Vec<Vec<usize>> = setup
            .planar_curves
            .iter()
            .filter(|c| c.plane.is_none())
            .map(|c| c.vertices.clone())
            .collect();
        let held_faces: Vec<usize> = (0..mesh.num_faces())
            .filter(|&f| mesh.faces().degree(f) >= 4 && mesh.face(f).iter().all(|&v| held[v]))
            .collect();
        let planarizer = if space.space == Space::Affine || unsupported.is_some() {
            None
        } else {
            let fixed: Vec<usize> = (0..nv).filter(|&v| held[v]).collect();
            let popts = PlanarizeOptions {
                tolerance: space.tolerance,
                closeness: 0.0,
                fairness: 0.0,
                fixed,
                max_iterations: space.max_iterations,
                least_movement: false,
            };
            Some(Planarizer::with_springs(
                mesh,
                &curves,
                &popts,
                springs.clone(),
            )?)
        };
        let edges = crate::mesh::Topology::new(mesh.faces(), nv)
            .edges
            .iter()
            .map(|e| (e.vertices[0], e.vertices[1]))
            .collect();
        Ok(PlanarSpaceDeformer {
            handle_vertices: affine.handle_vertices().to_vec(),
            affine,
            options: space.clone(),
            local: FaceRotations {
                energy: options.energy,
                springs,
                spring_rest,
                groups,
            },
            planarizer,
            rest: mesh.positions.clone(),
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
    fn movable_planarity(&self, p: &[Vec3]) -> PlanarityStats {
        let faces = (0..self.faces.len())
            .filter(|&f| self.faces.degree(f) >= 4)
            .map(|f| self.faces.face(f))
            .filter(|face| face.iter().any(|&v| !self.held[v]));
        PlanarityStats::of_faces(faces, p)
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
        // Far from planar (hexagons, whose affine space is smallest), one retraction (8
        // Gauss–Newton projections) may not reach the tolerance; a few more finish it.
        for _ in 0..INITIAL_RETRACTIONS {
            if planarizer.retract(&mut x, tol)? {
                break;
            }
        }
        let anchor = x.clone();
        let (constrained, stationarity) = planarizer.optimality_phase_with(
            &mut x,
            &anchor,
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

impl FaceRotations {
    /// The local step at normalized x: the spring targets r_ij = T_f (p_i − p_j) with T_f
    /// the best rotation (ARAP) or similarity (ASAP) of each face, and the energy E(x) with
    /// those maps (the true energy: the local step minimises over them exactly).
    fn targets(&self, x: &[Vec3]) -> (Vec<Vec3>, f64) {
        let mut targets = vec![Vec3::zeros(); self.springs.len()];
        let mut e = 0.0;
        for g in &self.groups {
            let range = g.first..g.first + g.count;
            if g.count == 0 {
                continue;
            }
            // T maximising Σ w (x_i − x_j)·T d_ij: the cross-covariance S = Σ w e dᵀ. For
            // ARAP the closest rotation to S (polar factor); for ASAP, min Σ w |e − sRd|²
            // gives the same R and s = tr(RᵀS) / Σ w |d|².
            let mut s = Matrix3::zeros();
            let mut wd2 = 0.0;
            for k in range.clone() {
                let (i, j, w) = self.springs[k];
                let d = self.spring_rest[k];
                s += (x[i] - x[j]) * d.transpose() * w;
                wd2 += w * d.norm_squared();
            }
            let r = best_map(Energy::Arap, &s);
            let t = match self.energy {
                Energy::Arap => r,
                Energy::Asap => r * ((r.transpose() * s).trace().max(0.0) / wd2),
            };
            for k in range {
                let (i, j, w) = self.springs[k];
                targets[k] = t * self.spring_rest[k];
                e += 0.5 * w * (x[i] - x[j] - targets[k]).norm_squared();
            }
        }
        (targets, e)
    }
}

impl FaceRotations {
    /// The exact Hessian of face f's ARAP energy E_f(x) = min_R ½ Σ w |e − R d|² at x, minus
    /// the springs' part K_f, projected so that K_f + correction ⪰ 0 (projected Newton).
    ///
    /// With S = Σ w e dᵀ, R its polar factor and P = RᵀS (symmetric), E_f = ½ Σ w (|e|² +
    /// |d|²) − φ(S), φ(S) = max_R tr(RᵀS), ∇φ = R. Differentiating S = RP with Rᵀ dR =
    /// [ω]×: the skew part of RᵀdS is [ω]×P + P[ω]× = [Gω]× with G = tr(P) I − P, so
    /// d²φ = ⟨dR, dS⟩ = aᵀ G⁻¹ a with a = axial(RᵀdS − dSᵀR) = Σ w [d]× Rᵀ de. Hence the
    /// Hessian is K_f − Bᵀ G⁻¹ B with B de = a (checked against finite differences of the
    /// gradient in the tests below).
    fn arap_hessian_correction(&self, g: &FacePairs, x: &[Vec3]) -> Option<DMatrix<f64>> {
        if g.count == 0 {
            return None;
        }
        let range = g.first..g.first + g.count;
        let mut s = Matrix3::zeros();
        for k in range.clone() {
            let (i, j, w) = self.springs[k];
            s += (x[i] - x[j]) * self.spring_rest[k].transpose() * w;
        }
        let r = best_map(Energy::Arap, &s);
        let p = r.transpose() * s;
        let p = (p + p.transpose()) * 0.5;
        let gm = Matrix3::identity() * p.trace() - p;
        let ginv = gm.cholesky()?.inverse();
        let n = 3 * g.degree;
        let mut b = DMatrix::<f64>::zeros(3, n);
        let mut kf = DMatrix::<f64>::zeros(n, n);
        for (k, &(la, lb)) in range.zip(&g.local) {
            let (_, _, w) = self.springs[k];
            let d = self.spring_rest[k];
            let block = d.cross_matrix() * r.transpose() * w;
            for (l, sign) in [(la, 1.0), (lb, -1.0)] {
                let mut dst = b.fixed_view_mut::<3, 3>(0, 3 * l);
                dst += block * sign;
            }
            for c in 0..3 {
                kf[(3 * la + c, 3 * la + c)] += w;
                kf[(3 * lb + c, 3 * lb + c)] += w;
                kf[(3 * la + c, 3 * lb + c)] -= w;
                kf[(3 * lb + c, 3 * la + c)] -= w;
            }
        }
        let ginv = DMatrix::from_column_slice(3, 3, ginv.as_slice());
        let h = &kf - b.transpose() * ginv * &b;
        // Nothing to project when H + εI has a Cholesky factorization (H ⪰ −εI; H is at
        // best semi-definite, the translations are in its null space): this skips the eigen
        // decomposition where it would change nothing. ε = 1e-12 ×
        // the mean diagonal, far below the scale of the step's matrix.
        let eps = 1e-12 * kf.trace() / n as f64;
        let shifted = &h + DMatrix::<f64>::identity(n, n) * eps;
        if shifted.cholesky().is_some() {
            return Some(h - kf);
        }
        let eig = h.symmetric_eigen();
        let clamped = eig.eigenvalues.map(|l| l.max(0.0));
        let hc =
            &eig.eigenvectors * DMatrix::from_diagonal(&clamped) * eig.eigenvectors.transpose();
        Some(hc - kf)
    }
}

impl LocalStep for FaceRotations {
    fn targets(&self, x: &[Vec3]) -> Vec<Vec3> {
        FaceRotations::targets(self, x).0
    }

    /// ARAP: the exact per-face Hessian (projected); ASAP: none (the springs' matrix, a
    /// majoriser, so the steps are local-global steps).
    fn hessian_corrections(&self, x: &[Vec3], _targets: &[Vec3]) -> Vec<Option<DMatrix<f64>>> {
        match self.energy {
            Energy::Arap => self
                .groups
                .iter()
                .map(|g| self.arap_hessian_correction(g, x))
                .collect(),
            Energy::Asap => Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The springs' gradient at x with the best rotations there (envelope theorem).
    fn gradient(local: &FaceRotations, x: &[Vec3]) -> Vec<Vec3> {
        let (targets, _) = local.targets(x);
        let mut g = vec![Vec3::zeros(); x.len()];
        for (&(i, j, w), r) in local.springs.iter().zip(&targets) {
            let f = (x[i] - x[j] - r) * w;
            g[i] += f;
            g[j] -= f;
        }
        g
    }

    /// K_f − BᵀG⁻¹B is the Hessian of the face's ARAP energy: compared with central
    /// differences of the gradient on a deformed pentagon, along several directions, where
    /// the projection to ⪰ 0 is inactive (the pentagon is only mildly deformed).
    #[test]
    fn arap_hessian_matches_finite_differences_of_the_gradient() {
        let rest: Vec<Vec3> = (0..5)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 5.0;
                Vec3::new(t.cos(), 0.8 * t.sin(), 0.05 * (2.0 * t).sin())
            })
            .collect();
        let mut springs = Vec::new();
        let mut spring_rest = Vec::new();
        let mut local = Vec::new();
        for a in 0..5 {
            let b = (a + 1) % 5;
            let d = rest[a] - rest[b];
            springs.push((a, b, 1.0 / d.norm_squared()));
            spring_rest.push(d);
            local.push((a, b));
        }
        let faces = FaceRotations {
            energy: Energy::Arap,
            springs,
            spring_rest,
            groups: vec![FacePairs {
                first: 0,
                count: 5,
                degree: 5,
                local,
            }],
        };
        let rot = *nalgebra::Rotation3::from_euler_angles(0.4, -0.3, 0.9).matrix();
        let x: Vec<Vec3> = rest
            .iter()
            .enumerate()
            .map(|(k, p)| rot * p * 1.1 + Vec3::new(0.03 * k as f64, -0.02, 0.04 * (k % 2) as f64))
            .collect();
        let correction = faces.arap_hessian_correction(&faces.groups[0], &x).unwrap();
        let mut kf = DMatrix::<f64>::zeros(15, 15);
        for &(i, j, w) in &faces.springs {
            for c in 0..3 {
                kf[(3 * i + c, 3 * i + c)] += w;
                kf[(3 * j + c, 3 * j + c)] += w;
                kf[(3 * i + c, 3 * j + c)] -= w;
                kf[(3 * j + c, 3 * i + c)] -= w;
            }
        }
        let h = &kf + &correction;
        // The exact Hessian differs from K_f (else this test could not fail).
        assert!(
            correction.norm() > 1e-2 * kf.norm(),
            "{}",
            correction.norm()
        );
        let eps = 1e-6;
        for dir in 0..6 {
            let v: Vec<Vec3> = (0..5)
                .map(|k| {
                    let s = (dir * 5 + k) as f64;
                    Vec3::new((1.3 * s).sin(), (0.7 * s).cos(), (2.1 * s).sin())
                })
                .collect();
            let shifted = |sign: f64| -> Vec<Vec3> {
                x.iter()
                    .zip(&v)
                    .map(|(p, d)| p + d * (sign * eps))
                    .collect()
            };
            let (gp, gm) = (
                gradient(&faces, &shifted(1.0)),
                gradient(&faces, &shifted(-1.0)),
            );
            let vv = nalgebra::DVector::from_iterator(15, v.iter().flat_map(|p| [p.x, p.y, p.z]));
            let hv = &h * &vv;
            let mut err = 0.0f64;
            let mut scale = 0.0f64;
            for k in 0..5 {
                let fd = (gp[k] - gm[k]) / (2.0 * eps);
                for c in 0..3 {
                    err = err.max((fd[c] - hv[3 * k + c]).abs());
                    scale = scale.max(fd[c].abs());
                }
            }
            assert!(
                err <= 1e-6 * scale.max(1.0),
                "direction {dir}: {err:e} (scale {scale:e})"
            );
        }
    }
}
