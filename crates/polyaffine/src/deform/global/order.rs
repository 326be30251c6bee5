//! The global system's elimination order (`defer_stiff_multipliers`, applied to each
//! candidate fill-reducing order) and the report of the factor it gave.

use super::GlobalSystem;
use crate::linalg::FillOrdering;

impl GlobalSystem {
    /// Adds this system's factor to a solve's profile: its size, each candidate
    /// ordering's size, and its ordering if it is at least as large as the factors added
    /// before it together (a deformation has one system, or two: x/y and z, where this
    /// is the larger one's).
    pub(in crate::deform) fn add_factor_profile(&self, profile: &mut crate::deform::StepProfile) {
        let nnz = self.ldlt.factor_nnz();
        if nnz >= profile.factor_nnz {
            profile.ordering = self.ldlt.ordering();
        }
        profile.factor_nnz += nnz;
        for &(ordering, nnz) in self.ldlt.candidate_nnz() {
            match ordering {
                FillOrdering::Amd => profile.factor_nnz_amd += nnz,
                FillOrdering::Metis => profile.factor_nnz_metis += nnz,
                FillOrdering::Given => {}
            }
        }
    }
}

/// A fill-reducing elimination order of the KKT pattern (AMD's or METIS's), with every
/// multiplier whose row has a stiff unknown (a vertex of an eliminated face) moved to just
/// after the last of its row's unknowns; everything else keeps its relative order.
///
/// Why: with a fill-reducing order (AMD's; METIS's alike) a multiplier is often pivoted
/// before its unknowns, with pivot −δ; its update adds CᵀC/δ to them, so the factor
/// behaves like a penalty method with penalty 1/δ. An eliminated face adds stiffness of
/// order 1/c_f² to its vertices as well, and the two together made the factor useless on
/// dragon_quad.off (at threshold 0.01 and δ = 1e-9: non-finite values in the
/// factorization; at 0.02: GMRES stalls and the deformation diverges). Pivoting such a multiplier after its unknowns gives it a Schur
/// complement pivot −δ − C H⁻¹ Cᵀ instead, and no 1/δ update. Only these rows are moved:
/// moving all of them costs much fill (dragon 5.87 M → 15.8 M entries without elimination,
/// docs/performance.md), moving the few rows kept next to eliminated faces little.
pub(super) fn defer_stiff_multipliers(
    order: &[usize],
    entries: &[(usize, usize)],
    nx: usize,
    stiff: &[bool],
) -> Vec<usize> {
    let n = order.len();
    let mut pos = vec![0usize; n];
    for (k, &i) in order.iter().enumerate() {
        pos[i] = k;
    }
    let mut deferred = vec![false; n];
    for &(i, j) in entries {
        if i >= nx && j < nx && stiff[j] {
            deferred[i] = true;
        }
    }
    // Sort key: (position, multipliers after the unknown they wait for, index).
    let mut key: Vec<(usize, bool, usize)> = (0..n).map(|i| (pos[i], false, i)).collect();
    for &(i, j) in entries {
        if i >= nx && j < nx && deferred[i] && pos[j] > key[i].0 {
            key[i].0 = pos[j];
            key[i].1 = true;
        }
    }
    key.sort_unstable();
    key.into_iter().map(|(_, _, i)| i).collect()
}
