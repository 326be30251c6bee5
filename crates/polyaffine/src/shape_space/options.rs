//! The options of [`ShapeSpace`](super::ShapeSpace)(super::ShapeSpace), its report and its modes.

use super::EnergyMix;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Which global affine fields count as trivial modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TrivialFilter {
    /// The three global translations.
    pub translations: bool,
    /// The three infinitesimal global rotations.
    pub rotations: bool,
    /// Uniform global scaling.
    pub scale: bool,
    /// All 12 global affine maps (implies the three above).
    pub affine: bool,
}

impl TrivialFilter {
    /// Filter nothing.
    pub const NONE: TrivialFilter = TrivialFilter {
        translations: false,
        rotations: false,
        scale: false,
        affine: false,
    };
    /// Translations, rotations and scale (7 fields).
    pub const SIMILARITY: TrivialFilter = TrivialFilter {
        translations: true,
        rotations: true,
        scale: true,
        affine: false,
    };
    /// All 12 global affine fields (the default).
    pub const AFFINE: TrivialFilter = TrivialFilter {
        translations: true,
        rotations: true,
        scale: true,
        affine: true,
    };
}

impl Default for TrivialFilter {
    fn default() -> Self {
        TrivialFilter::AFFINE
    }
}

/// Dense or sparse eigensolver (see the module docs); `Auto` picks dense when the compressed
/// intrinsic Hessian and the basis products fit comfortably in memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EigenSolver {
    /// Dense when it fits, else sparse.
    #[default]
    Auto,
    /// Dense eigensolver on the compressed intrinsic Hessian.
    Dense,
    /// Sparse shift-invert subspace iteration.
    Sparse,
}

/// Options of a [`ShapeSpace`](super::ShapeSpace).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ShapeSpaceOptions {
    /// The fairness energy whose Hessian gives the modes.
    pub energy: EnergyMix,
    /// Number of non-trivial modes to compute.
    pub modes: usize,
    /// Singular-value threshold τ of the null space: keep directions e with ‖C e‖ ≤ τ
    /// (‖e‖ = 1, C with orthonormal face rows, mesh at unit bbox diagonal). `None` (the
    /// default): the numerical rank at the largest gap of the spectrum
    /// ([`super::null_space::RankRule::Gap`]), so the dimension does not depend on a threshold.
    pub tol: Option<f64>,
    /// Which global affine fields are filtered as trivial modes.
    pub trivial: TrivialFilter,
    /// Dense or sparse eigensolver.
    pub solver: EigenSolver,
}

impl Default for ShapeSpaceOptions {
    fn default() -> Self {
        ShapeSpaceOptions {
            energy: EnergyMix::default(),
            modes: 8,
            tol: None,
            trivial: TrivialFilter::default(),
            solver: EigenSolver::Auto,
        }
    }
}

/// Wall-clock times of [`ShapeSpace::new`](super::ShapeSpace::new), milliseconds.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct ShapeSpaceTimings {
    /// Null space of the compatibility rows.
    pub null_space: f64,
    /// Intrinsic Hessian assembly.
    pub hessian: f64,
    /// Eigen-decomposition.
    pub eigen: f64,
    /// The whole precomputation.
    pub total: f64,
}

/// The report; its JSON keys are a contract (`explore`'s modes.json).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ShapeSpaceReport {
    /// Per-coordinate dimension of the (approximate) null space.
    pub dimension: usize,
    /// True only when the numerical rank sits at a gap of at least 1e3 between the kept
    /// and the dropped singular values (or there are no constraint rows). False in the
    /// sparse solver with constraint rows: `dimension` is then the App. B count (a lower
    /// bound), not a computed rank.
    pub dimension_exact: bool,
    /// App. B count 3|F| + |V| − |H| per coordinate (χ + |B|/2 for pure quad meshes): the
    /// reference the computed dimension is compared with.
    pub appendix_b_bound: i64,
    /// Compatibility rows minus the rank of C (rank = |V| − dimension): 0 when the rows are
    /// independent.
    pub dependent_constraints: i64,
    /// How the rank was chosen: "gap" (default) or "tolerance" (`--tol`).
    pub rank_rule: String,
    /// Up to three kept singular values just below the gap, and up to three dropped ones
    /// just above it, ascending.
    pub sigma_below_gap: Vec<f64>,
    /// Up to three dropped singular values just above the gap, ascending.
    pub sigma_above_gap: Vec<f64>,
    /// Trivial fields filtered (ambient, all coordinates together).
    pub trivial_modes: usize,
    /// Lowest non-trivial eigenvalues of H^I, ascending.
    pub eigenvalues: Vec<f64>,
    /// The eigensolver used: "dense" or "sparse".
    pub solver: String,
    /// Set when the requested solver could not be used (e.g. the sparse factorization broke
    /// down and the dense solver was used instead): what happened.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver_note: Option<String>,
    /// The singular-value threshold: `--tol` under the tolerance rule; under the gap rule
    /// the geometric mean of the two sides of the gap (any threshold inside the gap gives
    /// the same dimension).
    pub tolerance: f64,
    /// ρ = ‖C T‖₂ over the affine fields: the input's own incompatibility.
    pub input_incompatibility: f64,
    /// Largest kept and smallest dropped singular value, and their ratio (the gap, with
    /// the kept side floored at the round-off level 1e-12 × C's largest column norm).
    pub sigma_kept_max: f64,
    /// Smallest dropped singular value (None when nothing was dropped).
    pub sigma_dropped_min: Option<f64>,
    /// `sigma_dropped_min` / max(`sigma_kept_max`, round-off floor).
    pub gap: Option<f64>,
    /// Compatibility rows per coordinate (incl. pins of unused vertices).
    pub constraint_rows: usize,
    /// Subspace iterations of the null-space computation.
    pub null_space_iterations: usize,
    /// Faces whose similarity Hessian block was PSD-projected at the expansion point.
    pub projected_faces: usize,
    /// Where the time went.
    pub timings_ms: ShapeSpaceTimings,
}

/// One mode: an ambient displacement (mesh-independent units: max vertex move = 1 bbox
/// diagonal) and its coordinates in the basis.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue of the intrinsic Hessian H^I for this mode.
    pub eigenvalue: f64,
    /// Coordinate-major displacement, `3 |V|` (x block, y block, z block), internal units.
    pub displacement: Vec<f64>,
    /// Coordinates u in the basis (`3k`, coordinate-major), empty in the sparse solver.
    pub coefficients: Vec<f64>,
}

pub(super) fn check_options(o: &ShapeSpaceOptions) -> Result<()> {
    let e = o.energy;
    let ok = |w: f64| w.is_finite() && w >= 0.0;
    if !ok(e.similarity) || !ok(e.dirichlet) {
        return Err(Error::invalid_setup(format!(
            "energy weights must be finite and non-negative, got similarity={} dirichlet={}",
            e.similarity, e.dirichlet
        )));
    }
    if e.similarity + e.dirichlet == 0.0 {
        return Err(Error::invalid_setup(
            "the energy mix is zero: give similarity and/or dirichlet a positive weight",
        ));
    }
    if o.modes == 0 {
        return Err(Error::invalid_setup("modes must be at least 1"));
    }
    if let Some(t) = o.tol
        && !(t.is_finite() && t > 0.0)
    {
        return Err(Error::invalid_setup(format!(
            "the null-space tolerance must be a positive number, got {t}"
        )));
    }
    Ok(())
}
