//! The normalized weights of the fairness energy (eqs. 4–6), shared by deformation,
//! interpolation and shape-space exploration so that λ means the same everywhere.
//! See the `deform` module docs for why they are normalized this way.

use super::global::NONE;
use crate::affine::CompatibilitySystem;
use crate::mesh::{Topology, Vec3};
use serde::{Deserialize, Serialize};

/// Face weights w_f of the rigidity term (eq. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FaceWeighting {
    /// 1 / area (the paper's choice).
    #[default]
    InverseArea,
    /// Area: large faces count more.
    Area,
    /// The same weight for every face.
    Uniform,
}

/// Reference bending stiffness: the Dirichlet term is (κ L² / Area) Σ (|e|/|e*|) ‖A_f − A_g‖²
/// with L the bbox diagonal (1 internally) and κ = 0.01, i.e. the stiffness of a plate whose
/// thickness is a tenth of the diagonal (thin-shell bending scales with thickness²). The
/// continuum limit is κ (L²/Area) ∫ ‖∇A‖², so λ means the same at every resolution and in
/// any units; with κ = 0.01, λ = 1 bends a free triangle plate by 60° in about a dozen
/// iterations with a rigidity error of ~0.15, and λ → 0 approaches the pure ARAP optimum.
pub const DIRICHLET_STIFFNESS: f64 = 0.01;

/// Face weights w_f (summing to 1 over all faces, 0 for inactive ones) and Dirichlet pairs
/// (f, g, w_fg) with w_fg = (|e| / |e*|) / total area; g = NONE when the neighbour is
/// inactive (its map is the identity).
#[derive(Debug, Clone)]
pub struct FairnessWeights {
    /// w_f per mesh face (summing to 1; 0 for inactive faces).
    pub faces: Vec<f64>,
    /// Dirichlet pairs (f, g, w_fg); g = NONE for an inactive neighbour.
    pub dirichlet: Vec<(usize, usize, f64)>,
}

impl FairnessWeights {
    /// `rest` are the rest positions the `compat` system was built from; `active` has one
    /// flag per mesh face.
    pub fn new(
        topo: &Topology,
        compat: &CompatibilitySystem,
        rest: &[Vec3],
        active: &[bool],
        weighting: FaceWeighting,
    ) -> Self {
        let nf = active.len();
        let areas = &compat.areas;
        // Degenerate faces (zero area: placeholders outside the ROI) carry no weight.
        let raw: Vec<f64> = (0..nf)
            .map(|f| {
                if !(areas[f] > 0.0) {
                    0.0
                } else {
                    match weighting {
                        FaceWeighting::InverseArea => 1.0 / areas[f],
                        FaceWeighting::Area => areas[f],
                        FaceWeighting::Uniform => 1.0,
                    }
                }
            })
            .collect();
        let total: f64 = raw.iter().sum();
        let faces: Vec<f64> = (0..nf)
            .map(|f| if active[f] { raw[f] / total } else { 0.0 })
            .collect();
        let total_area: f64 = areas[..nf].iter().sum();
        let mut dirichlet = Vec::new();
        for e in &topo.edges {
            if e.is_boundary() {
                continue;
            }
            let (f, g) = (
                topo.corner_face[e.halfedges[0]],
                topo.corner_face[e.halfedges[1]],
            );
            if f == g || (!active[f] && !active[g]) || !(areas[f] > 0.0 && areas[g] > 0.0) {
                continue;
            }
            let len = (rest[e.vertices[0]] - rest[e.vertices[1]]).norm();
            let dual = (compat.centroids[f] - compat.centroids[g]).norm();
            if !(dual > 0.0) {
                continue;
            }
            let w = DIRICHLET_STIFFNESS * len / dual / total_area;
            if active[f] && active[g] {
                dirichlet.push((f, g, w));
            } else if active[f] {
                dirichlet.push((f, NONE, w));
            } else {
                dirichlet.push((g, NONE, w));
            }
        }
        FairnessWeights { faces, dirichlet }
    }
}
