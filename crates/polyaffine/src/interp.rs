//! Interpolation, extrapolation and multi-pose blending of polyhedral meshes (paper §4).
//!
//! Shaped as precompute + solve, like [`crate::deform::Deformer`]: [`Interpolator::new`]
//! fits one affine map per face and target, decomposes it, and factors the global matrix
//! once per (source, λ); [`Interpolator::frame`] and [`Interpolator::blend`] are then one
//! back-substitution (plus iterative refinement) each.
//!
//! Interpolation works in the paper's affine space only (there is no planar space here, as
//! [`crate::deform::planar_space`] has for `deform`): a target edited in the planar space
//! is in general not in the source's affine space (see the endpoint modes).
//!
//! # Method
//! Row vectors throughout (q = p A_f + t_f, as in the paper).
//!
//! 1. **Per-face maps.** For target Q_k and face f, A_f is the least-squares fit of the
//!    face's rest edges to its target edges, with the rest normal sent to the target face's
//!    (Newell) normal scaled by √(area ratio) — [`CompatibilitySystem::map_from`] with
//!    m = [`CompatibilitySystem::normal_image_for`].
//! 2. **Polar decomposition.** A_f = S_f R_f with R_f = U Vᵀ the closest rotation
//!    ([`closest_rotation`], det R > 0) and S_f = A_f R_fᵀ = U Σ Uᵀ symmetric. This is the
//!    paper's A_f = Q_f R_f (§4) in the row convention: the stretch acts first, in the rest
//!    frame, then the rotation. Transposed into the column convention (x' = A_fᵀ x) it is
//!    the familiar ACL00 form A = R S, so "A = R S, T(t) = R(t)((1−t)I + tS)" in the
//!    column-vector literature is the same formula as the one used here.
//! 3. **Desired maps.** T_f(t) = ((1 − t) I + t S_f) R_f(t) + t D_f, where
//!    R_f(t) = exp(t ω_f) is the rotation about R_f's axis by t times its angle (ω_f: axis ×
//!    angle). Any real t is allowed; t outside [0, 1] extrapolates (paper Figs. 10–11).
//!    D_f is zero except on non-planar rest faces whose target is an exact affine image only
//!    with a different normal image than the target's normal (typically `deform` outputs
//!    of non-planar meshes): there D_f = A_f^exact − A_f corrects the normal fibre, so that
//!    T_f(1) is the exact map (see `exact_normal_image`).
//! 4. **One solve.** The global step of §3.3 for the targets T_f(t), with the Dirichlet
//!    term applied to the *deviation* from the targets, Σ w_fg ‖(A_f − T_f) − (A_g − T_g)‖²
//!    (`Problem::deviation_dirichlet`). With the paper's plain ‖A_f − A_g‖² term, t = 1
//!    would not return Q: the term pulls neighbouring maps together even when the T_f are
//!    already compatible. With the deviation form, compatible targets are the exact
//!    minimizer (both energy terms vanish there), so t = 0 returns P and t = 1 returns Q
//!    whenever the fitted maps of Q are compatible — always for exactly planar rest faces,
//!    and for every target produced by `deform`. Weights and λ are the normalized ones of
//!    [`FairnessWeights`], on the mesh scaled to unit bounding-box diagonal, so λ means the
//!    same as in `deform`.
//!
//!    *Accuracy at the cost of one iterate.* The right-hand side is linear in (T, pinned
//!    centroids), so a frame is solved as a correction of the nearest exact reference
//!    solution: P itself at weights 0 (exact by construction), and the solution at weights
//!    e_k, solved once in `new` with refinement to round-off. The correction (for T − T_ref)
//!    is refined like a `deform` iterate, to a relative KKT residual of 1e-10, a cheaper
//!    target than round-off (fewer refinement back-substitutions). It vanishes at the
//!    references, so the endpoints are exact, while interior frames carry a compatibility
//!    residual of ~1e-12 (planarity ~1e-10 % on exactly planar meshes; tests/interp.rs
//!    asserts a constraint error ≤ 1e-10 per frame and exact endpoints). Without the
//!    references, the cheaper accuracy would leave the endpoints off by the refinement's
//!    residual.
//! 5. **Translation.** The energy only sees maps, so each connected component's position
//!    is free. We pin the rest-area-weighted centroid of each component (Σ_f a_f c_f / Σ a_f,
//!    with c_f the vertex mean of face f and a_f its rest area) to its linear interpolation
//!    (1 − t) c(P) + t c(Q), a hard linear condition of the KKT system
//!    (`Problem::vertex_rows`). It is linear in the positions, so the endpoints satisfy it
//!    exactly, and for a rigid motion it is the motion of the area centroid, which makes
//!    a rigid interpolation a rigid motion about the component's centre.
//!
//! # Blending several poses
//! With targets Q_1..Q_k and weights w_1..w_k (beyond the paper): the rotation vectors are
//! averaged in the log domain and the stretches linearly,
//! T_f = ((1 − Σ w) I + Σ_k w_k S_kf) exp(Σ_k w_k ω_kf) + Σ_k w_k D_kf, and the centroid is pinned to
//! (1 − Σ w) c(P) + Σ w_k c(Q_k). With one target and weight t this is exactly `frame(t)`;
//! weights (1, 0, …) reproduce Q_1. Weights need not sum to one (extrapolation).
//!
//! # Large rotations
//! The paper notes (§4, after \[FB11\]) that taking each face's shortest rotation fails for
//! large rotations: a face rotated by 200° is read as −160°, so its neighbours (at 170°)
//! and it would interpolate in opposite directions and the frame tears. A rotation vector
//! ω is only defined up to ω + 2πk ω̂ (k ∈ ℤ; k = −1 is the "other way round", with the
//! axis flipped). We choose the representative per face by a breadth-first traversal of the
//! dual graph (faces adjacent through interior edges), started in every connected component
//! at the face with the smallest rotation angle, taking at each face the representative
//! closest to the mean of its already-assigned neighbours. Thus a rotation field that varies
//! by less than π between neighbouring faces and contains a face rotated by less than π is
//! unwrapped continuously, and a bend or roll past 180° interpolates without flipping.
//!
//! It still fails, precisely, when:
//! - **no face of a component is rotated by less than 180°**, e.g. the whole mesh moved
//!   rigidly by 270°: P and Q alone cannot tell 270° from −90°, and the traversal takes the
//!   short way (consistently over the component, so the frames are rigid, just the other
//!   way round);
//! - **neighbouring faces differ by π or more** in rotation (a mesh far too coarse for the
//!   motion, or a tear): the nearest representative is then the wrong one;
//! - **rotations of exactly π or near-full turns** on faces whose axis is ill defined: at
//!   angle π the two senses are equally near, at angle ≈ 0 the axis is noise (we then use
//!   the neighbour's axis, which is right unless the neighbour is near a full turn);
//! - **blending** unwraps each target separately from its own least-rotated face; two
//!   targets rotated by +170° and −170° average to 0°, not 180°;
//! - **reflected faces** (det A_f < 0) have no rotation path at all: [`closest_rotation`]
//!   flips the least-stretched direction, so S_f has a negative eigenvalue and T_f(t)
//!   passes through a singular map.

use crate::affine::CompatibilitySystem;
use crate::deform::global::{Accuracy, GlobalSystem, Problem};
use crate::deform::local::closest_rotation;
use crate::deform::{FaceWeighting, FairnessWeights};
use crate::error::{Element, Error, Result};
use crate::mesh::{PolyMesh, Topology, Vec3};
use crate::quality::{self, PlanaritySummary};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::f64::consts::TAU;
use std::time::Instant;

/// What the frames at the targets' own weights return when a target is not in the affine
/// space of the source (its per-face maps are not compatible, e.g. a `deform` output of a
/// near-planar mesh, met in least squares).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Endpoints {
    /// The target itself: the residual Q_k − Q̃_k between the target and its closest
    /// compatible mesh Q̃_k (the exact solve at weights e_k) is carried linearly in the
    /// weights, q(w) = q̃(w) + Σ_k w_k (Q_k − Q̃_k), so w = e_k gives Q_k and w = 0 gives P.
    /// Frames in between are then as far from the affine space as the weights say.
    #[default]
    Exact,
    /// The closest compatible mesh Q̃_k: every frame is in the affine space, and t = 1
    /// misses an incompatible target by [`Interpolator::target_distance`].
    Compatible,
}

/// Options of an [`Interpolator`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct InterpOptions {
    /// Weight of the (deviation) Dirichlet term; the same normalization as in `deform`.
    pub lambda: f64,
    /// Face weights of the rigidity term, as in `deform`.
    pub weighting: FaceWeighting,
    /// Exact endpoints (default) or the compatible projection.
    #[serde(default)]
    pub endpoints: Endpoints,
}

impl Default for InterpOptions {
    fn default() -> Self {
        InterpOptions {
            lambda: 1.0,
            weighting: FaceWeighting::InverseArea,
            endpoints: Endpoints::Exact,
        }
    }
}

/// One interpolated, extrapolated or blended mesh.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Vertex positions, in the source's units.
    pub positions: Vec<Vec3>,
    /// Per-face affine maps of the frame (row convention, q = p A_f + t_f).
    pub maps: Vec<Matrix3<f64>>,
    /// Planarity (percent) of the faces of degree ≥ 4.
    pub output_planarity: PlanaritySummary,
    /// Largest |(p_i − p_j) A_f − (q_i − q_j)| over all halfedges / bbox diagonal of the
    /// source.
    pub max_constraint_error: f64,
    /// Wall-clock time to build the targets T_f and solve (not the metrics above).
    pub solve_ms: f64,
}

/// The decomposed per-face maps of one target.
struct TargetMaps {
    /// Consistent rotation vectors ω_f (axis × angle, unwrapped across faces).
    omega: Vec<Vec3>,
    /// Stretches S_f (A_f = S_f R_f).
    stretch: Vec<Matrix3<f64>>,
    /// Normal-fibre corrections D_f = A_f^exact − A_f (see `exact_normal_image`), if any
    /// face needed one.
    fibre: Option<Vec<Matrix3<f64>>>,
    /// Pinned-centroid value of each component (internal units).
    centroids: Vec<Vec3>,
    /// Positions (internal units), for vertices no face uses.
    positions: Vec<Vec3>,
}

/// Precomputed interpolation between a source mesh and one or more targets of the same
/// connectivity.
pub struct Interpolator {
    rest: PolyMesh,
    /// Normalization: internal = (p − centre) / scale (scale = bbox diagonal).
    centre: Vec3,
    scale: f64,
    rest_n: Vec<Vec3>,
    compat: CompatibilitySystem,
    system: GlobalSystem,
    source_centroids: Vec<Vec3>,
    targets: Vec<TargetMaps>,
    /// Exact solutions (q, m), internal units, at weights 0 (the source) and e_k (target k):
    /// every frame is solved as a correction of the nearest one.
    references: Vec<(Vec<Vec3>, Vec<Vec3>)>,
    used: Vec<bool>,
    endpoints: Endpoints,
    /// Per target, Q_k − Q̃_k (internal units) on the used vertices.
    residuals: Vec<Vec<Vec3>>,
    setup_ms: f64,
    factorize_ms: f64,
}

impl Interpolator {
    /// Checks the inputs, fits and decomposes the per-face maps of every target, and factors
    /// the global matrix (once).
    pub fn new(source: &PolyMesh, targets: &[PolyMesh], options: &InterpOptions) -> Result<Self> {
        let t0 = Instant::now();
        if !(options.lambda.is_finite() && options.lambda >= 0.0) {
            return Err(Error::invalid_setup(format!(
                "lambda must be a non-negative number, got {}",
                options.lambda
            )));
        }
        if targets.is_empty() {
            return Err(Error::invalid_setup(
                "interpolation needs at least one target mesh",
            ));
        }
        for (k, q) in targets.iter().enumerate() {
            check_same_connectivity(source, q, k)?;
        }
        let nv = source.num_vertices();
        let nf = source.num_faces();
        if nf == 0 {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                "the source mesh has no faces",
            ));
        }
        let topo = Topology::new(source.faces(), nv);
        if let Some(&e) = topo.non_manifold_edges.first() {
            let [a, b] = topo.edges[e].vertices;
            return Err(Error::invalid_mesh(
                Element::Edge(a, b),
                format!("edge {a}-{b} is shared by more than two faces (non-manifold)"),
            ));
        }
        let (lo, hi) = quality::bounding_box(&source.positions);
        let centre = (lo + hi) * 0.5;
        let scale = (hi - lo).norm();
        if !(scale > 0.0) {
            return Err(Error::invalid_mesh(
                Element::Mesh,
                "the source mesh has zero extent",
            ));
        }
        let to_internal = |p: &Vec3| (p - centre) / scale;
        let rest_n: Vec<Vec3> = source.positions.iter().map(to_internal).collect();
        let compat = CompatibilitySystem::new(&source.with_positions(rest_n.clone())?)?;
        let polygon_vertices: Vec<Vec<usize>> = source.faces().iter().map(|f| f.to_vec()).collect();
        let active = vec![true; nf];
        let fairness = FairnessWeights::new(&topo, &compat, &rest_n, &active, options.weighting);

        // Centroid rows: per component, coefficient Σ_{f∋v} a_f / (n_f Σ a) per vertex.
        let nc = topo.num_components;
        let mut comp_area = vec![0.0; nc];
        for f in 0..nf {
            comp_area[topo.face_component[f]] += compat.areas[f];
        }
        let mut coef = vec![0.0; nv];
        let mut vertex_comp = vec![usize::MAX; nv];
        for (f, face) in polygon_vertices.iter().enumerate() {
            let c = topo.face_component[f];
            let w = compat.areas[f] / (face.len() as f64 * comp_area[c]);
            for &v in face {
                coef[v] += w;
                vertex_comp[v] = c;
            }
        }
        let mut vertex_rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nc];
        for v in 0..nv {
            if vertex_comp[v] != usize::MAX {
                vertex_rows[vertex_comp[v]].push((v, coef[v]));
            }
        }
        let centroid_of = |pos: &[Vec3]| -> Vec<Vec3> {
            vertex_rows
                .iter()
                .map(|row| row.iter().map(|&(v, c)| pos[v] * c).sum())
                .collect()
        };
        let source_centroids = centroid_of(&rest_n);

        // Dual graph (faces adjacent through interior edges), for unwrapping rotations.
        let mut adjacency = vec![Vec::new(); nf];
        for &(f, g, _) in &fairness.dirichlet {
            if g < nf {
                adjacency[f].push(g);
                adjacency[g].push(f);
            }
        }

        let mut decomposed = Vec::with_capacity(targets.len());
        let mut pts = Vec::new();
        for q in targets {
            let q_n: Vec<Vec3> = q.positions.iter().map(to_internal).collect();
            let mut omega = Vec::with_capacity(nf);
            let mut stretch = Vec::with_capacity(nf);
            let mut fibre: Option<Vec<Matrix3<f64>>> = None;
            for (f, face) in polygon_vertices.iter().enumerate() {
                pts.clear();
                pts.extend(face.iter().map(|&v| q_n[v]));
                let m_n = compat.normal_image_for(f, &pts);
                let a = compat.map_from(f, pts.iter().copied(), m_n);
                let r = closest_rotation(&a);
                // A = S R with S = A Rᵀ (row convention; see the module docs).
                stretch.push(a * r.transpose());
                omega.push(log_rotation(&r));
                if let Some(m) = exact_normal_image(&compat, f, &pts, m_n) {
                    let d = compat.map_from(f, pts.iter().copied(), m) - a;
                    fibre.get_or_insert_with(|| vec![Matrix3::zeros(); nf])[f] = d;
                }
            }
            unwrap_rotations(&mut omega, &adjacency);
            decomposed.push(TargetMaps {
                omega,
                stretch,
                fibre,
                centroids: centroid_of(&q_n),
                positions: q_n,
            });
        }

        let problem = Problem {
            compat: &compat,
            polygon_vertices: &polygon_vertices,
            active: &active,
            weights: &fairness.faces,
            dirichlet: &fairness.dirichlet,
            lambda: options.lambda,
            deviation_dirichlet: true,
            vertex_rows: &vertex_rows,
        };
        let system = GlobalSystem::new(&problem, vec![0, 1, 2], &vec![false; nv])?;
        let factorize_ms = system.factorize_ms;
        let rest_m: Vec<Vec3> = (0..nf).map(|f| compat.rest_normal_image(f)).collect();
        let mut interp = Interpolator {
            used: source.used_vertices(),
            rest: source.clone(),
            centre,
            scale,
            references: vec![(rest_n.clone(), rest_m)],
            rest_n,
            compat,
            system,
            source_centroids,
            targets: decomposed,
            endpoints: options.endpoints,
            residuals: Vec::new(),
            setup_ms: 0.0,
            factorize_ms,
        };
        // Exact solutions at the targets' own weights e_k (T_f = I at t = 0 has the exact
        // solution P itself, with zero energy).
        let k = interp.targets.len();
        for j in 0..k {
            let mut e = vec![0.0; k];
            e[j] = 1.0;
            let (t_maps, centroids) = interp.desired(&e);
            let base = interp.system.held_rhs(&interp.rest_n, &centroids);
            let mut q = interp.rest_n.clone();
            let mut m = vec![Vec3::zeros(); nf];
            interp
                .system
                .solve(&t_maps, &base, &mut q, &mut m, Accuracy::Exact);
            let residual = q
                .iter()
                .zip(&interp.targets[j].positions)
                .zip(&interp.used)
                .map(|((a, b), &u)| if u { b - a } else { Vec3::zeros() })
                .collect();
            interp.residuals.push(residual);
            interp.references.push((q, m));
        }
        interp.setup_ms = t0.elapsed().as_secs_f64() * 1e3 - factorize_ms;
        Ok(interp)
    }

    /// Number of target poses.
    pub fn num_targets(&self) -> usize {
        self.targets.len()
    }

    /// Time of the numeric factorization in `new`, ms.
    pub fn factorize_ms(&self) -> f64 {
        self.factorize_ms
    }

    /// Time of everything else in `new` (fitting, decomposition, assembly), ms.
    pub fn setup_ms(&self) -> f64 {
        self.setup_ms
    }

    /// Which endpoints the frames use.
    pub fn endpoints(&self) -> Endpoints {
        self.endpoints
    }

    /// How far target k is from the affine space of the source: the largest vertex distance
    /// between the target and its closest compatible mesh (the frame at weights e_k under
    /// [`Endpoints::Compatible`]), over the source's bounding-box diagonal. Round-off for a
    /// target whose maps are compatible (every `deform` output of an exactly planar mesh).
    pub fn target_distance(&self, k: usize) -> Option<f64> {
        self.residuals
            .get(k)
            .map(|r| r.iter().map(|d| d.norm()).fold(0.0, f64::max))
    }

    /// Largest rotation angle (radians, after unwrapping) over the faces of target k: above
    /// π the unwrapping of large rotations was needed.
    pub fn max_rotation_angle(&self, k: usize) -> Option<f64> {
        self.targets
            .get(k)
            .map(|t| t.omega.iter().map(|w| w.norm()).fold(0.0, f64::max))
    }

    /// The frame at `t` between the source (t = 0) and the single target (t = 1); any finite
    /// t, outside [0, 1] it extrapolates.
    pub fn frame(&mut self, t: f64) -> Result<Frame> {
        if self.targets.len() != 1 {
            return Err(Error::invalid_setup(format!(
                "a frame at t needs exactly one target, this interpolator has {}; \
                 use blend with one weight per target",
                self.targets.len()
            )));
        }
        if !t.is_finite() {
            return Err(Error::invalid_setup(format!(
                "t must be a finite number, got {t}"
            )));
        }
        self.solve_weights(&[t])
    }

    /// A blend of the targets with one weight per target (see the module docs): weights
    /// (1, 0, …) give target 1, all zeros the source.
    pub fn blend(&mut self, weights: &[f64]) -> Result<Frame> {
        if weights.len() != self.targets.len() {
            return Err(Error::invalid_setup(format!(
                "expected {} weights (one per target), got {}",
                self.targets.len(),
                weights.len()
            )));
        }
        if let Some((k, w)) = weights.iter().enumerate().find(|(_, w)| !w.is_finite()) {
            return Err(Error::invalid_setup(format!(
                "weight {k} (0-based, like handles and targets) must be a finite number, \
                 got {w}"
            )));
        }
        self.solve_weights(weights)
    }

    /// The desired maps T_f and pinned centroids for `weights` (see the module docs):
    /// T_f = ((1 − Σw) I + Σ w_k S_kf) exp(Σ w_k ω_kf) + Σ w_k D_kf (row convention: stretch,
    /// then rotate).
    fn desired(&self, weights: &[f64]) -> (Vec<Matrix3<f64>>, Vec<Vec3>) {
        let nf = self.rest.num_faces();
        let w0 = 1.0 - weights.iter().sum::<f64>();
        let t_maps = (0..nf)
            .map(|f| {
                let mut s = Matrix3::identity() * w0;
                let mut w = Vec3::zeros();
                for (tk, &wk) in self.targets.iter().zip(weights) {
                    s += tk.stretch[f] * wk;
                    w += tk.omega[f] * wk;
                }
                let mut t = s * exp_rotation(w);
                for (tk, &wk) in self.targets.iter().zip(weights) {
                    if let Some(d) = &tk.fibre {
                        t += d[f] * wk;
                    }
                }
                t
            })
            .collect();
        let centroids = (0..self.source_centroids.len())
            .map(|c| {
                let mut v = self.source_centroids[c] * w0;
                for (tk, &wk) in self.targets.iter().zip(weights) {
                    v += tk.centroids[c] * wk;
                }
                v
            })
            .collect();
        (t_maps, centroids)
    }

    /// Solves the global step for the weights `weights` as a correction of the exact
    /// reference solution nearest in weight space (see `references`); returns (q, m) in
    /// internal units (vertices no face uses are left at the reference).
    fn solve_from_reference(&mut self, weights: &[f64]) -> (Vec<Vec3>, Vec<Vec3>) {
        let dist = |r: usize| -> f64 {
            (0..weights.len())
                .map(|k| {
                    let wr = if r == k + 1 { 1.0 } else { 0.0 };
                    (weights[k] - wr).powi(2)
                })
                .sum()
        };
        let r = (0..self.references.len())
            .min_by(|&a, &b| dist(a).total_cmp(&dist(b)))
            .unwrap_or(0);
        let mut ref_weights = vec![0.0; weights.len()];
        if r > 0 {
            ref_weights[r - 1] = 1.0;
        }
        let (t_maps, centroids) = self.desired(weights);
        let (t_ref, c_ref) = self.desired(&ref_weights);
        // The right-hand side is linear and homogeneous in (T, centroids) (no vertex is held,
        // every face is active), so the correction solves for the differences.
        let dt: Vec<Matrix3<f64>> = t_maps.iter().zip(&t_ref).map(|(a, b)| a - b).collect();
        let dc: Vec<Vec3> = centroids.iter().zip(&c_ref).map(|(a, b)| a - b).collect();
        let base = self.system.held_rhs(&self.rest_n, &dc);
        let (q_ref, m_ref) = &self.references[r];
        let mut dq = vec![Vec3::zeros(); q_ref.len()];
        let mut dm = vec![Vec3::zeros(); m_ref.len()];
        // Refined like a deformation iterate (relative residual 1e-10): the correction is
        // zero at the references themselves, so the endpoints stay exact.
        self.system
            .solve(&dt, &base, &mut dq, &mut dm, Accuracy::Iterate);
        let q = q_ref.iter().zip(&dq).map(|(a, d)| a + d).collect();
        let m = m_ref.iter().zip(&dm).map(|(a, d)| a + d).collect();
        (q, m)
    }

    fn solve_weights(&mut self, weights: &[f64]) -> Result<Frame> {
        let t0 = Instant::now();
        let nf = self.rest.num_faces();
        let w0 = 1.0 - weights.iter().sum::<f64>();
        let (mut q, m) = self.solve_from_reference(weights);
        if self.endpoints == Endpoints::Exact {
            for (r, &wk) in self.residuals.iter().zip(weights) {
                for (p, d) in q.iter_mut().zip(r) {
                    *p += d * wk;
                }
            }
        }
        // Vertices no face uses carry no map: interpolate them linearly.
        for v in 0..q.len() {
            if !self.used[v] {
                let mut p = self.rest_n[v] * w0;
                for (tk, &wk) in self.targets.iter().zip(weights) {
                    p += tk.positions[v] * wk;
                }
                q[v] = p;
            }
        }
        let maps: Vec<Matrix3<f64>> = (0..nf)
            .map(|f| {
                self.compat
                    .map_from(f, self.rest.face(f).iter().map(|&v| q[v]), m[f])
            })
            .collect();
        let positions: Vec<Vec3> = q.iter().map(|p| p * self.scale + self.centre).collect();
        let solve_ms = t0.elapsed().as_secs_f64() * 1e3;
        if positions.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(Error::Numerical(
                "the interpolation produced non-finite positions".into(),
            ));
        }
        // The maps are invariant under the normalization (a translation and a uniform
        // scale), so they are also the maps in the source's units.
        let max_constraint_error =
            quality::max_constraint_error(&self.rest, &positions, &maps) / self.scale;
        let out = self.rest.with_positions(positions)?;
        let output_planarity = PlanaritySummary::of_mesh(&out);
        Ok(Frame {
            positions: out.positions,
            maps,
            output_planarity,
            max_constraint_error,
            solve_ms,
        })
    }
}

/// An exact fit may move the normal image by at most this multiple of the face's normal
/// scale h_f (≈ its edge length) away from the target's normal: room above the changes
/// that `deform` outputs of YasIsland.off needed (their normal fibre is only weakly
/// determined; measured once during development, with no command kept, so no figure).
const EXACT_FIT_MAX_NORMAL_CHANGE: f64 = 4.0;
/// Compatibility-row residual (× h_f) below which a fit counts as exact.
const EXACT_FIT_TOL: f64 = 1e-9;

/// The normal image that makes the fit of face f to `pts` exact, when the default one,
/// `m_n` = [`CompatibilitySystem::normal_image_for`], does not; None if `m_n` is already
/// exact or no plausible exact fit exists.
///
/// Why: for an exactly planar rest face the compatibility rows do not involve m_f, so the
/// default fit is exact whenever the target is an affine image of the face. For a
/// *non-planar* rest face they do, with a small coefficient c_r (≈ the face's
/// non-planarity): a `deform` output is an exact affine image only with the normal image
/// the solver chose, which can differ from the target's Newell normal by ~h_f (the energies
/// barely see the normal fibre, paper §5.1). Without this, t = 1 missed Q by 2e-3 ×
/// diagonal on YasIsland.off (0.13 % non-planar). We solve the rows for m in least squares
/// (per coordinate: min Σ_r (c_r m + b_r)², b_r the row's vertex part) and accept the result
/// if it is exact and within `EXACT_FIT_MAX_NORMAL_CHANGE` · h_f of `m_n`; a target that is
/// not an affine image of the face, or would need an absurd normal, keeps the default.
///
/// The caller uses the difference only as a linearly blended correction t (A^exact − A):
/// the rotation and stretch still come from the default fit, so the weakly determined
/// normal fibre never tilts the interpolated rotations, while t = 1 gets the exact map.
fn exact_normal_image(
    compat: &CompatibilitySystem,
    f: usize,
    pts: &[Vec3],
    m_n: Vec3,
) -> Option<Vec3> {
    let rows = compat.num_rows(f);
    let n = pts.len();
    let h = compat.normal_scale[f];
    let mut c2 = 0.0;
    let mut cb = Vec3::zeros();
    let mut worst_at_target: f64 = 0.0;
    let mut parts = Vec::with_capacity(rows);
    for r in 0..rows {
        let row = compat.row(f, r);
        let b: Vec3 = (0..n).map(|j| pts[j] * row[j]).sum();
        let c = row[n];
        worst_at_target = worst_at_target.max((b + m_n * c).amax());
        c2 += c * c;
        cb += b * c;
        parts.push((c, b));
    }
    if rows == 0 || worst_at_target <= EXACT_FIT_TOL * h || !(c2 > 0.0) {
        return None;
    }
    let m = -cb / c2;
    let worst_at_fit = parts
        .iter()
        .map(|(c, b)| (b + m * *c).amax())
        .fold(0.0, f64::max);
    let plausible = (m - m_n).norm() <= EXACT_FIT_MAX_NORMAL_CHANGE * h;
    (worst_at_fit <= EXACT_FIT_TOL * h && plausible && m.iter().all(|x| x.is_finite())).then_some(m)
}

fn check_same_connectivity(source: &PolyMesh, target: &PolyMesh, k: usize) -> Result<()> {
    // 0-based, as handles, loops and vertices are everywhere.
    let which = format!("target {k}");
    if target.num_vertices() != source.num_vertices() {
        return Err(Error::invalid_mesh(
            Element::Mesh,
            format!(
                "{which} has {} vertices, the source has {}; interpolation needs the same \
             connectivity",
                target.num_vertices(),
                source.num_vertices()
            ),
        ));
    }
    if target.num_faces() != source.num_faces() {
        return Err(Error::invalid_mesh(
            Element::Mesh,
            format!(
                "{which} has {} faces, the source has {}; interpolation needs the same \
             connectivity",
                target.num_faces(),
                source.num_faces()
            ),
        ));
    }
    if let Some(f) = (0..source.num_faces()).find(|&f| source.face(f) != target.face(f)) {
        return Err(Error::invalid_mesh(
            Element::Face(f),
            format!(
                "{which}: face {f} is {:?} in the source but {:?} in the target; interpolation \
             needs the same connectivity",
                source.face(f),
                target.face(f)
            ),
        ));
    }
    Ok(())
}

/// Rotation vector ω = angle × axis, angle in [0, π], of the rotation matrix `r`: the
/// inverse of [`exp_rotation`]. Accurate to round-off at every angle, including near π
/// where the skew part alone loses the axis.
pub fn log_rotation(r: &Matrix3<f64>) -> Vec3 {
    // r − rᵀ = 2 sin θ [a]×, so v = 2 sin θ a.
    let v = Vec3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    );
    let c = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let s = 0.5 * v.norm();
    let theta = s.atan2(c);
    if c > -0.5 {
        // θ < 120°: the skew part is well conditioned. θ / (2 sin θ) → ½ (1 + θ²/6).
        if theta < 1e-6 {
            return v * (0.5 * (1.0 + theta * theta / 6.0));
        }
        return v * (theta / (2.0 * s));
    }
    // Near π: (r + rᵀ)/2 − c I = (1 − c) a aᵀ; take its largest column, then orient the
    // axis by the skew part (either sign is right at exactly π).
    let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
    let i = (0..3)
        .max_by(|&i, &j| b[(i, i)].total_cmp(&b[(j, j)]))
        .unwrap_or(0);
    let mut a: Vec3 = b.column(i).into_owned();
    let n = a.norm();
    if !(n > 0.0) {
        return Vec3::zeros();
    }
    a /= n;
    if a.dot(&v) < 0.0 {
        a = -a;
    }
    a * theta
}

/// The rotation matrix exp(\[ω\]×) (Rodrigues), for any angle |ω|.
pub fn exp_rotation(w: Vec3) -> Matrix3<f64> {
    let th2 = w.norm_squared();
    let k = w.cross_matrix();
    let (a, b) = if th2 < 1e-8 {
        // sin θ / θ and (1 − cos θ) / θ² by their series (cancellation otherwise).
        (
            1.0 - th2 / 6.0 + th2 * th2 / 120.0,
            0.5 - th2 / 24.0 + th2 * th2 / 720.0,
        )
    } else {
        let th = th2.sqrt();
        (th.sin() / th, (1.0 - th.cos()) / th2)
    };
    Matrix3::identity() + k * a + k * k * b
}

/// The representative ω + 2πk ω̂ of the rotation `w` closest to `reference`. For a
/// (numerically) zero rotation the axis is undefined; the reference's axis is used.
pub fn nearest_representative(w: Vec3, reference: Vec3) -> Vec3 {
    let th = w.norm();
    let axis = if th > 1e-9 {
        w / th
    } else {
        let r = reference.norm();
        if r > 1e-9 {
            reference / r
        } else {
            return w;
        }
    };
    // ‖w + 2πk â − ref‖² is minimal at k = round((ref − w)·â / 2π).
    let k = ((reference - w).dot(&axis) / TAU).round();
    w + axis * (TAU * k)
}

/// Unwraps per-face rotation vectors over the dual graph (see the module docs): breadth
/// first from the least-rotated face of each component, each face taking the representative
/// closest to the mean of its already-assigned neighbours.
fn unwrap_rotations(omega: &mut [Vec3], adjacency: &[Vec<usize>]) {
    let nf = omega.len();
    let mut order: Vec<usize> = (0..nf).collect();
    order.sort_by(|&a, &b| omega[a].norm_squared().total_cmp(&omega[b].norm_squared()));
    let mut assigned = vec![false; nf];
    let mut queued = vec![false; nf];
    let mut queue = VecDeque::new();
    for &root in &order {
        if queued[root] {
            continue;
        }
        queued[root] = true;
        queue.push_back(root);
        while let Some(f) = queue.pop_front() {
            let (mut sum, mut count) = (Vec3::zeros(), 0usize);
            for &g in &adjacency[f] {
                if assigned[g] {
                    sum += omega[g];
                    count += 1;
                }
            }
            if count > 0 {
                omega[f] = nearest_representative(omega[f], sum / count as f64);
            }
            assigned[f] = true;
            for &g in &adjacency[f] {
                if !queued[g] {
                    queued[g] = true;
                    queue.push_back(g);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn log_and_exp_are_inverse_at_every_angle() {
        let axis = Unit::new_normalize(Vec3::new(0.3, -0.8, 0.5));
        for deg in [
            0.0, 1e-9, 1e-3, 30.0, 119.0, 121.0, 179.0, 179.999999, 180.0,
        ] {
            let th: f64 = deg * std::f64::consts::PI / 180.0;
            let r = *Rotation3::from_axis_angle(&axis, th).matrix();
            let w = log_rotation(&r);
            assert!((w.norm() - th).abs() < 1e-12, "{deg}: {}", w.norm());
            assert!((exp_rotation(w) - r).norm() < 1e-14, "{deg}");
            if deg > 0.0 && deg < 180.0 {
                assert!((w - axis.into_inner() * th).norm() < 1e-12, "{deg}");
            }
        }
    }

    #[test]
    fn nearest_representative_unwraps_past_pi() {
        let z = Vec3::z();
        // 200° read as −160° is brought back next to a 170° neighbour.
        let w = -z * 160f64.to_radians();
        let got = nearest_representative(w, z * 170f64.to_radians());
        assert!((got - z * 200f64.to_radians()).norm() < 1e-12);
        // A small rotation stays itself.
        let small = z * 0.1;
        assert_eq!(nearest_representative(small, z * 0.2), small);
    }
}
