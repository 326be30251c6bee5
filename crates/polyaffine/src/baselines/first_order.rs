//! One first-order step in the tangent space of the planarity constraints, in the spirit of
//! Yang et al., "Shape Space Exploration of Constrained Meshes" (SIGGRAPH Asia 2011):
//! linearise the planarity conditions at the (planar) rest shape and move, within their null
//! space, as smoothly as possible toward the handles.
//!
//! Planarity conditions: for every run of four consecutive corners (a, b, c, d) of a face,
//! k = 3..n (n − 3 per n-gon), the volume V = (b − a) · ((c − a) × (d − a)) vanishes. At the
//! rest shape p their gradients form the rows of J (each scaled by 1/ℓ², ℓ the run's mean
//! edge length, so every row measures a length). The step δ minimises
//!
//!   Σ_edges ‖δ_i − δ_j‖² + μ ‖J δ‖²,
//!
//! with δ prescribed at handle vertices (target − rest) and zero outside the ROI. The penalty
//! μ (default 1e6) enforces J δ = 0 to about 1/μ of the step wherever the handles allow it,
//! and gives the least-squares compromise where they do not. The result p + δ is planar to
//! first order only: the volumes grow like ‖δ‖², which is what the comparison shows.

use super::{free_index, prescribed_positions};
use crate::error::{Error, Result};
use crate::linalg::{SparseLdlt, SymmetricPattern};
use crate::mesh::{PolyMesh, Vec3};
use crate::setup::ResolvedSetup;

/// Options of [`deform`], the first-order planarity baseline of Fig. 1 (c).
#[derive(Debug, Clone)]
pub struct FirstOrderOptions {
    /// Penalty weight μ of the linearised planarity rows.
    pub penalty: f64,
}

impl Default for FirstOrderOptions {
    fn default() -> Self {
        FirstOrderOptions { penalty: 1e6 }
    }
}

/// One linearised planarity row: (vertex, gradient) for the four corners of a run.
pub type PlanarityRow = [(usize, Vec3); 4];

/// The rows of J at `positions` (see the module docs).
pub fn planarity_jacobian(mesh: &PolyMesh, positions: &[Vec3]) -> Vec<PlanarityRow> {
    let mut rows = Vec::new();
    for face in mesh.faces().iter() {
        for k in 3..face.len() {
            let v = [face[k - 3], face[k - 2], face[k - 1], face[k]];
            let [a, b, c, d] = v.map(|i| positions[i]);
            let ell = ((b - a).norm() + (c - b).norm() + (d - c).norm()) / 3.0;
            if !(ell > 0.0) {
                continue;
            }
            let s = 1.0 / (ell * ell);
            let gb = (c - a).cross(&(d - a));
            let gc = (d - a).cross(&(b - a));
            let gd = (b - a).cross(&(c - a));
            let ga = -(gb + gc + gd);
            rows.push([
                (v[0], ga * s),
                (v[1], gb * s),
                (v[2], gc * s),
                (v[3], gd * s),
            ]);
        }
    }
    rows
}

/// The first-order step toward the handles and ROI of `setup`; returns the new positions.
pub fn deform(
    mesh: &PolyMesh,
    setup: &ResolvedSetup,
    options: &FirstOrderOptions,
) -> Result<Vec<Vec3>> {
    let rest = &mesh.positions;
    let fixed = prescribed_positions(mesh, setup)?;
    let (index, n) = free_index(&fixed);
    let step: Vec<Vec3> = (0..rest.len())
        .map(|v| fixed[v].map_or(Vec3::zeros(), |t| t - rest[v]))
        .collect();
    // Free unknowns are the 3 coordinates of each free vertex.
    let dof = |v: usize, k: usize| index[v].map(|a| 3 * a + k);
    let mut entries = Vec::new();
    let mut values = Vec::new();
    let mut rhs = faer::Mat::<f64>::zeros(3 * n, 1);
    // A symmetric contribution `val` to H[(v, k), (u, l)] (and its mirror).
    let mut add = |v: usize, k: usize, u: usize, l: usize, val: f64| match (dof(v, k), dof(u, l)) {
        (Some(r), Some(c)) => {
            entries.push((r, c));
            values.push(val);
        }
        (Some(r), None) => rhs[(r, 0)] -= val * step[u][l],
        (None, Some(c)) => {
            if (v, k) != (u, l) {
                rhs[(c, 0)] -= val * step[v][k];
            }
        }
        (None, None) => {}
    };
    let topo = crate::mesh::Topology::new(mesh.faces(), mesh.num_vertices());
    for edge in &topo.edges {
        let [i, j] = edge.vertices;
        for k in 0..3 {
            add(i, k, i, k, 1.0);
            add(j, k, j, k, 1.0);
            add(i, k, j, k, -1.0);
        }
    }
    let mu = options.penalty;
    for row in planarity_jacobian(mesh, rest) {
        for a in 0..4 {
            for b in a..4 {
                for k in 0..3 {
                    for l in 0..3 {
                        if a == b && l < k {
                            continue; // the diagonal block once: (k, l) with l >= k
                        }
                        let (va, ga) = row[a];
                        let (vb, gb) = row[b];
                        add(va, k, vb, l, mu * ga[k] * gb[l]);
                    }
                }
            }
        }
    }
    let mut positions: Vec<Vec3> = (0..rest.len()).map(|v| rest[v] + step[v]).collect();
    if n == 0 {
        return Ok(positions);
    }
    let pattern = SymmetricPattern::new(3 * n, &entries)?;
    let mut ldlt = SparseLdlt::analyze(&pattern, vec![1; 3 * n])?;
    ldlt.factorize(&pattern.matrix(&values)?)?;
    ldlt.solve_in_place(rhs.as_mut());
    for v in 0..rest.len() {
        if let Some(a) = index[v] {
            positions[v] =
                rest[v] + Vec3::new(rhs[(3 * a, 0)], rhs[(3 * a + 1, 0)], rhs[(3 * a + 2, 0)]);
        }
    }
    if positions.iter().any(|p| !p.iter().all(|c| c.is_finite())) {
        return Err(Error::Numerical(
            "first-order step: non-finite positions (a free part without any handle?)".into(),
        ));
    }
    Ok(positions)
}
