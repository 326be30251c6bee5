//! Vertex-based as-rigid-as-possible surface editing (Sorkine and Alexa, "As-Rigid-As-Possible
//! Surface Modeling", SGP 2007) on the triangulated mesh.
//!
//! Energy (their eq. 3, summed over vertices i and their triangulation neighbours j):
//!
//!   E(p') = Σ_i Σ_j w_ij ‖(p'_i − p'_j) − R_i (p_i − p_j)‖²,
//!
//! with cotangent weights w_ij = ½ (cot α_ij + cot β_ij) and one rotation R_i per vertex
//! (column vectors in this module). Local step: R_i = V Uᵀ from the SVD U Σ Vᵀ of
//! S_i = Σ_j w_ij (p_i − p_j)(p'_i − p'_j)ᵀ, with the sign fix for reflections. Global step
//! (their eq. 9): L p' = b, b_i = Σ_j ½ w_ij (R_i + R_j)(p_i − p_j), with the prescribed
//! vertices moved to the right-hand side; L is the same at every iteration, so it is factored
//! once (sparse LDLᵀ of faer through `crate::linalg`; L is symmetric positive definite, so
//! this is a Cholesky factorization with the diagonal kept apart). The energy never
//! increases: each step minimises it over one block of unknowns.

use super::{free_index, prescribed_positions, triangulate};
use crate::error::{Element, Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::{PolyMesh, Vec3};
use crate::setup::ResolvedSetup;
use nalgebra::Matrix3;

/// Options of [`deform`] (vertex ARAP, Sorkine–Alexa 2007), the baseline of Fig. 1 (b).
#[derive(Debug, Clone)]
pub struct VertexArapOptions {
    /// Largest number of local-global iterations.
    pub max_iterations: usize,
    /// Stop when no vertex moves more than `tol` × the bounding-box diagonal.
    pub tol: f64,
}

impl Default for VertexArapOptions {
    fn default() -> Self {
        VertexArapOptions {
            max_iterations: 1000,
            tol: 1e-7,
        }
    }
}

/// The result of [`deform`].
#[derive(Debug, Clone)]
pub struct VertexArapResult {
    /// Deformed positions, one per mesh vertex.
    pub positions: Vec<Vec3>,
    /// Local-global iterations run.
    pub iterations: usize,
    /// E after each iteration (the first entry: the initial guess, after its rotations).
    pub energy_history: Vec<f64>,
}

/// Cotangent weights of the triangulation, one per undirected edge (i < j).
pub fn cotan_weights(positions: &[Vec3], tris: &[[usize; 3]]) -> Vec<((usize, usize), f64)> {
    let mut w: std::collections::BTreeMap<(usize, usize), f64> = Default::default();
    for t in tris {
        for k in 0..3 {
            let (o, a, b) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let (u, v) = (positions[a] - positions[o], positions[b] - positions[o]);
            let cross = u.cross(&v).norm();
            let cot = if cross > 0.0 { u.dot(&v) / cross } else { 0.0 };
            *w.entry((a.min(b), a.max(b))).or_insert(0.0) += 0.5 * cot;
        }
    }
    w.into_iter().collect()
}

/// The edge weights the solver uses: the cotangent weights, with non-positive ones (pairs of
/// obtuse angles) clamped to 1e-6 × the mean |weight|, the usual remedy that keeps L
/// positive definite.
pub fn arap_weights(positions: &[Vec3], tris: &[[usize; 3]]) -> Vec<((usize, usize), f64)> {
    let raw = cotan_weights(positions, tris);
    let mean = raw.iter().map(|(_, w)| w.abs()).sum::<f64>() / raw.len().max(1) as f64;
    raw.into_iter()
        .map(|(e, w)| (e, w.max(1e-6 * mean)))
        .collect()
}

/// The ARAP energy of `deformed` against `rest`, with each vertex's best rotation (so an
/// independent evaluation of the quantity the solver minimises).
pub fn arap_energy(rest: &[Vec3], deformed: &[Vec3], weights: &[((usize, usize), f64)]) -> f64 {
    let rotations = best_rotations(rest, deformed, weights);
    energy_with(rest, deformed, weights, &rotations)
}

fn energy_with(
    rest: &[Vec3],
    deformed: &[Vec3],
    weights: &[((usize, usize), f64)],
    rotations: &[Matrix3<f64>],
) -> f64 {
    let mut e = 0.0;
    for &((i, j), w) in weights {
        let (e0, e1) = (rest[i] - rest[j], deformed[i] - deformed[j]);
        e +=
            w * ((e1 - rotations[i] * e0).norm_squared() + (e1 - rotations[j] * e0).norm_squared());
    }
    e
}

fn best_rotations(
    rest: &[Vec3],
    deformed: &[Vec3],
    weights: &[((usize, usize), f64)],
) -> Vec<Matrix3<f64>> {
    let mut cov = vec![Matrix3::zeros(); rest.len()];
    for &((i, j), w) in weights {
        let (e0, e1) = (rest[i] - rest[j], deformed[i] - deformed[j]);
        let s = w * e0 * e1.transpose();
        cov[i] += s;
        cov[j] += s; // (−e0)(−e1)ᵀ is the same outer product
    }
    cov.iter()
        .map(|s| {
            let svd = s.svd(true, true);
            let (mut u, v_t) = (svd.u.expect("u"), svd.v_t.expect("v_t"));
            let mut r = v_t.transpose() * u.transpose();
            if r.determinant() < 0.0 {
                let k = (0..3)
                    .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
                    .expect("3 values");
                u.column_mut(k).neg_mut();
                r = v_t.transpose() * u.transpose();
            }
            r
        })
        .collect()
}

/// Deforms `mesh` by vertex-based ARAP with the handles and ROI of `setup`.
pub fn deform(
    mesh: &PolyMesh,
    setup: &ResolvedSetup,
    options: &VertexArapOptions,
) -> Result<VertexArapResult> {
    let rest = &mesh.positions;
    let fixed = prescribed_positions(mesh, setup)?;
    let (index, n) = free_index(&fixed);
    let tris = triangulate(mesh);
    let weights = arap_weights(rest, &tris);

    let mut entries = Vec::new();
    let mut values = Vec::new();
    let mut diag = vec![0.0; n];
    for &((i, j), w) in &weights {
        if let Some(a) = index[i] {
            diag[a] += w;
        }
        if let Some(b) = index[j] {
            diag[b] += w;
        }
        if let (Some(a), Some(b)) = (index[i], index[j]) {
            entries.push((a, b));
            values.push(-w);
        }
    }
    for (a, &d) in diag.iter().enumerate() {
        entries.push((a, a));
        values.push(d);
    }
    let mut positions: Vec<Vec3> = (0..rest.len())
        .map(|v| fixed[v].unwrap_or(rest[v]))
        .collect();
    if n == 0 {
        return Ok(VertexArapResult {
            positions,
            iterations: 0,
            energy_history: vec![],
        });
    }
    if diag.iter().any(|&d| !(d > 0.0)) {
        return Err(Error::invalid_mesh(
            Element::Mesh,
            "vertex ARAP: a free vertex has no edge (isolated vertex)",
        ));
    }
    let pattern = SymmetricPattern::new(n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; n])?;
    ldlt.factorize(&pattern.matrix(&values)?)?;

    let diagonal = crate::quality::bounding_box_diagonal(rest);
    let mut rotations = best_rotations(rest, &positions, &weights);
    let mut history = vec![energy_with(rest, &positions, &weights, &rotations)];
    let mut iterations = 0;
    let mut rhs = faer::Mat::<f64>::zeros(n, 3);
    while iterations < options.max_iterations {
        iterations += 1;
        rhs.fill(0.0);
        for &((i, j), w) in &weights {
            let b = 0.5 * w * (rotations[i] + rotations[j]) * (rest[i] - rest[j]);
            match (index[i], index[j]) {
                (Some(a), Some(c)) => {
                    for k in 0..3 {
                        rhs[(a, k)] += b[k];
                        rhs[(c, k)] -= b[k];
                    }
                }
                (Some(a), None) => {
                    for k in 0..3 {
                        rhs[(a, k)] += b[k] + w * positions[j][k];
                    }
                }
                (None, Some(c)) => {
                    for k in 0..3 {
                        rhs[(c, k)] += -b[k] + w * positions[i][k];
                    }
                }
                (None, None) => {}
            }
        }
        ldlt.solve_in_place(rhs.as_mut());
        let mut moved: f64 = 0.0;
        for v in 0..rest.len() {
            if let Some(a) = index[v] {
                let q = Vec3::new(rhs[(a, 0)], rhs[(a, 1)], rhs[(a, 2)]);
                moved = moved.max((q - positions[v]).norm());
                positions[v] = q;
            }
        }
        if positions.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(Error::Numerical("vertex ARAP: non-finite positions".into()));
        }
        rotations = best_rotations(rest, &positions, &weights);
        history.push(energy_with(rest, &positions, &weights, &rotations));
        if moved <= options.tol * diagonal {
            break;
        }
    }
    Ok(VertexArapResult {
        positions,
        iterations,
        energy_history: history,
    })
}
