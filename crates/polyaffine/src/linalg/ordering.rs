//! Fill-reducing elimination orders of a symmetric pattern: faer's approximate minimum
//! degree (AMD) and METIS's nested dissection (`METIS_NodeND`, METIS 5.2.1 built from the
//! sources vendored in the `metis-sys` crate by `cc`, bindings pre-generated, so a build
//! needs a C compiler and nothing else), and the process-wide [`FillOrderingPolicy`] that
//! says which of them [`super::SparseLdlt::analyze`] uses.
//!
//! Measured (docs/performance.md, "Nested dissection (METIS) against AMD"): on the large
//! meshes METIS's factor is smaller (the generated 100k-face PQ net 31.1 M entries against
//! AMD's 42.6 M, the 200 × 200 triangle grid 9.9 M against 11.8 M, dragon_quad.off within
//! 1 %), but METIS takes 7–15 times AMD's time (2.0–2.2 s of CPU against 0.16–0.2 s on
//! the PQ net), more than the smaller factor saves in a solve of 10–20 iterations, and the
//! back-substitutions gain less than the entries (14 % and 9 %: ND's supernodes are
//! smaller). So the default is AMD; [`FillOrderingPolicy::Smaller`] is for factors kept
//! for many solves.
//!
//! Both order functions return `order` with `order[k]` the unknown eliminated k-th.

use super::SymmetricPattern;
use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use serde::{Deserialize, Serialize};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, Ordering as AtomicOrdering};

/// Which fill-reducing ordering an elimination order came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FillOrdering {
    /// faer's approximate minimum degree.
    #[default]
    Amd,
    /// METIS's nested dissection (`METIS_NodeND`).
    Metis,
    /// An order the caller gave as it is.
    Given,
}

/// Which orderings a symbolic analysis considers (process-wide: see
/// [`set_fill_ordering_policy`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FillOrderingPolicy {
    /// AMD only (the default: METIS is not called).
    #[default]
    Amd,
    /// METIS's order (AMD's below 5000 unknowns, or if METIS fails).
    Metis,
    /// Both analysed, the one whose factor stores fewer entries kept (AMD's on a tie).
    Smaller,
}

static POLICY: AtomicU8 = AtomicU8::new(0);

/// Sets the ordering policy of every later symbolic analysis in the process (every
/// solver's: deformation, planarizer, interpolation, shape space, baselines). Meant to be
/// set once, before the solvers are built (`bench deform --ordering`); an analysis reads
/// it once, so solvers built before keep their factors.
pub fn set_fill_ordering_policy(policy: FillOrderingPolicy) {
    let v = match policy {
        FillOrderingPolicy::Amd => 0,
        FillOrderingPolicy::Metis => 1,
        FillOrderingPolicy::Smaller => 2,
    };
    POLICY.store(v, AtomicOrdering::Relaxed);
}

/// The policy [`set_fill_ordering_policy`] set ([`FillOrderingPolicy::Amd`] if none).
pub fn fill_ordering_policy() -> FillOrderingPolicy {
    match POLICY.load(AtomicOrdering::Relaxed) {
        1 => FillOrderingPolicy::Metis,
        2 => FillOrderingPolicy::Smaller,
        _ => FillOrderingPolicy::Amd,
    }
}

/// Patterns of fewer unknowns than this are ordered by AMD whatever the policy: METIS is
/// not called. A set value between the measured crossovers on the deformation's KKT
/// systems (docs/performance.md): METIS's factor is larger than AMD's up to gitter.off
/// (3613 unknowns, +3.7 %; six.off +0.8 %, YasIsland.off +4.1 %, quadmesh_planar.obj
/// +0.6 %), where its call takes 3–22 times AMD's, and first smaller on dragon_quad.off
/// (24 455, −0.8 %).
pub const METIS_MIN_UNKNOWNS: usize = 5000;

/// faer's AMD elimination order of `pattern`: `order[k]` is the unknown eliminated k-th.
pub fn amd_order(pattern: &SymmetricPattern) -> Result<Vec<usize>> {
    use faer::sparse::linalg::amd;
    let n = pattern.n;
    let nnz = pattern.symbolic.row_idx().len();
    let mut perm = vec![0usize; n];
    let mut inv = vec![0usize; n];
    let mut mem = MemBuffer::new(amd::order_maybe_unsorted_scratch::<usize>(n, nnz));
    amd::order_maybe_unsorted(
        &mut perm,
        &mut inv,
        pattern.symbolic.as_ref(),
        amd::Control::default(),
        MemStack::new(&mut mem),
    )
    .map_err(|e| Error::Numerical(format!("AMD ordering failed: {e:?}")))?;
    Ok(perm)
}

/// METIS draws its random numbers from the C library's `rand()`, one state for the whole
/// process, seeded by each call: two calls at once (rayon, the server's sessions, the test
/// harness's threads) would interleave their draws and give orders that depend on timing.
/// One call at a time keeps every order a function of the pattern.
static METIS_LOCK: Mutex<()> = Mutex::new(());

/// The seed METIS is called with (its own default, written out so the order is fixed by
/// this file, not by METIS's defaults).
const METIS_SEED: i32 = 4321;

/// METIS's nested-dissection elimination order of `pattern` (`METIS_NodeND` on the graph
/// of its off-diagonal entries, default options, fixed seed): `order[k]` is the unknown
/// eliminated k-th. An error (never a panic) if METIS fails or the graph does not fit its
/// 32-bit indices; callers fall back to AMD.
pub fn metis_order(pattern: &SymmetricPattern) -> Result<Vec<usize>> {
    let n = pattern.n;
    if n == 0 {
        return Ok(Vec::new());
    }
    let too_large = || Error::Numerical("graph too large for METIS's 32-bit indices".into());
    // The adjacency graph: both directions of every stored off-diagonal entry of the
    // lower triangle (no self loops, which METIS rejects; the pattern has no duplicates).
    let col_ptr = pattern.symbolic.col_ptr();
    let row_idx = pattern.symbolic.row_idx();
    let mut degree = vec![0usize; n + 1];
    for c in 0..n {
        for &r in &row_idx[col_ptr[c]..col_ptr[c + 1]] {
            if r != c {
                degree[r + 1] += 1;
                degree[c + 1] += 1;
            }
        }
    }
    for i in 0..n {
        degree[i + 1] += degree[i];
    }
    let edges = degree[n];
    if i32::try_from(edges).is_err() || i32::try_from(n).is_err() {
        return Err(too_large());
    }
    let mut next = degree[..n].to_vec();
    let mut adjncy = vec![0i32; edges];
    for c in 0..n {
        for &r in &row_idx[col_ptr[c]..col_ptr[c + 1]] {
            if r != c {
                adjncy[next[r]] = c as i32;
                next[r] += 1;
                adjncy[next[c]] = r as i32;
                next[c] += 1;
            }
        }
    }
    node_nd(&degree, adjncy)
}

/// `METIS_NodeND` on the graph (xadj, adjncy) (CSR, both directions, no self loops).
fn node_nd(degree: &[usize], mut adjncy: Vec<i32>) -> Result<Vec<usize>> {
    use metis_sys as m;
    let n = degree.len() - 1;
    let mut xadj: Vec<i32> = degree.iter().map(|&d| d as i32).collect();
    let mut nvtxs = n as i32;
    let mut options = [0i32; m::METIS_NOPTIONS as usize];
    let mut perm = vec![0i32; n];
    let mut iperm = vec![0i32; n];
    let status = {
        let _one_at_a_time = METIS_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: `options` has METIS_NOPTIONS entries; xadj has n + 1 entries, the last
        // the length of adjncy, whose entries are in 0..n; perm and iperm have n entries
        // each. METIS reads the graph (it does not keep pointers to it) and writes perm
        // and iperm only.
        unsafe {
            m::METIS_SetDefaultOptions(options.as_mut_ptr());
            options[m::moptions_et_METIS_OPTION_SEED as usize] = METIS_SEED;
            options[m::moptions_et_METIS_OPTION_NUMBERING as usize] = 0;
            m::METIS_NodeND(
                &mut nvtxs,
                xadj.as_mut_ptr(),
                adjncy.as_mut_ptr(),
                std::ptr::null_mut(),
                options.as_mut_ptr(),
                perm.as_mut_ptr(),
                iperm.as_mut_ptr(),
            )
        }
    };
    if status != m::rstatus_et_METIS_OK {
        return Err(Error::Numerical(format!(
            "METIS ordering failed (status {status})"
        )));
    }
    // METIS's `perm[k]` is the vertex placed at position k (row k of the permuted matrix
    // is row perm[k] of the original; `iperm` is its inverse): our `order`. Check that it
    // is a permutation rather than trust foreign code with the solves' indexing.
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for (&p, &ip) in perm.iter().zip(&iperm) {
        let p = usize::try_from(p).ok().filter(|&p| p < n && !seen[p]);
        let (Some(p), true) = (p, usize::try_from(ip).is_ok_and(|ip| ip < n)) else {
            return Err(Error::Numerical(
                "METIS returned an invalid permutation".into(),
            ));
        };
        seen[p] = true;
        order.push(p);
    }
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::SparseLdlt;

    /// The 5-point Laplacian of a g × g grid plus a shift (SPD), lower triangle.
    fn grid(g: usize) -> (SymmetricPattern, Vec<f64>) {
        let mut entries = Vec::new();
        let mut values = Vec::new();
        for j in 0..g {
            for i in 0..g {
                let v = j * g + i;
                entries.push((v, v));
                values.push(4.01);
                if i + 1 < g {
                    entries.push((v + 1, v));
                    values.push(-1.0);
                }
                if j + 1 < g {
                    entries.push((v + g, v));
                    values.push(-1.0);
                }
            }
        }
        (SymmetricPattern::new(g * g, &entries).unwrap(), values)
    }

    fn is_permutation(order: &[usize], n: usize) -> bool {
        let mut seen = vec![false; n];
        order.len() == n
            && order
                .iter()
                .all(|&i| i < n && !std::mem::replace(&mut seen[i], true))
    }

    /// METIS's order of a grid is a permutation, the same on every call, and nested
    /// dissection's: the unknowns eliminated last are the top separator, so removing the
    /// last k of them, for a k of about the grid's side, cuts the grid into two large
    /// halves. (With `perm` and `iperm` swapped the last unknowns would be scattered, and
    /// no such k up to twice the side would exist.)
    #[test]
    fn metis_order_is_a_deterministic_nested_dissection_permutation() {
        let g = 101;
        let n = g * g;
        let (pattern, _) = grid(g);
        let order = metis_order(&pattern).unwrap();
        assert!(is_permutation(&order, n));
        assert_eq!(order, metis_order(&pattern).unwrap());
        // Sizes of the connected components of the grid without the last k unknowns.
        let components = |k: usize| -> Vec<usize> {
            let mut removed = vec![false; n];
            for &v in &order[n - k..] {
                removed[v] = true;
            }
            let mut seen = removed.clone();
            let mut sizes = Vec::new();
            for start in 0..n {
                if seen[start] {
                    continue;
                }
                seen[start] = true;
                let mut stack = vec![start];
                let mut size = 0;
                while let Some(v) = stack.pop() {
                    size += 1;
                    let (i, j) = (v % g, v / g);
                    for (ok, u) in [
                        (i > 0, v.wrapping_sub(1)),
                        (i + 1 < g, v + 1),
                        (j > 0, v.wrapping_sub(g)),
                        (j + 1 < g, v + g),
                    ] {
                        if ok && !seen[u] {
                            seen[u] = true;
                            stack.push(u);
                        }
                    }
                }
                sizes.push(size);
            }
            sizes.sort_unstable();
            sizes
        };
        let cut = (g..=2 * g).find(|&k| {
            let sizes = components(k);
            sizes.len() >= 2 && sizes[sizes.len() - 2] as f64 > 0.3 * n as f64
        });
        assert!(
            cut.is_some(),
            "the last 2g unknowns do not separate the grid"
        );
        // A straight line (g unknowns) is the least; measured: 101 (with perm and iperm
        // swapped: no cut up to 2g).
        assert!(cut.unwrap() <= g + g / 2, "separator of {cut:?} unknowns");
    }

    /// On a 2-D grid Laplacian nested dissection beats AMD on fill: the analysis keeps
    /// METIS's order, its factor is no larger than either candidate's, and it solves.
    #[test]
    fn the_smaller_factor_is_chosen_and_solves() {
        let g = 150;
        let (pattern, values) = grid(g);
        let a = pattern.matrix(&values).unwrap();
        let n = g * g;
        let amd = SparseLdlt::analyze_ordered(&pattern, vec![1; n], &amd_order(&pattern).unwrap())
            .unwrap()
            .factor_nnz();
        let nd = SparseLdlt::analyze_ordered(&pattern, vec![1; n], &metis_order(&pattern).unwrap())
            .unwrap()
            .factor_nnz();
        let candidates =
            crate::linalg::candidate_orders_with(&pattern, FillOrderingPolicy::Smaller).unwrap();
        let mut chosen = SparseLdlt::analyze_candidates(&pattern, vec![1; n], candidates).unwrap();
        assert!(nd < amd, "METIS {nd} against AMD {amd}");
        assert_eq!(chosen.ordering(), FillOrdering::Metis);
        assert!(chosen.factor_nnz() <= amd.min(nd));
        assert_eq!(
            chosen.candidate_nnz(),
            &[(FillOrdering::Amd, amd), (FillOrdering::Metis, nd)]
        );
        chosen.factorize(&a).unwrap();
        let b = faer::Mat::from_fn(n, 3, |i, j| ((i * 7 + j) as f64 * 0.31).sin());
        let mut x = b.clone();
        chosen.solve_in_place(x.as_mut());
        // A x from the stencil itself, not from the stored pattern.
        let mut worst: f64 = 0.0;
        for j in 0..3 {
            for v in 0..n {
                let (i, k) = (v % g, v / g);
                let mut ax = 4.01 * x[(v, j)];
                for (ok, u) in [
                    (i > 0, v.wrapping_sub(1)),
                    (i + 1 < g, v + 1),
                    (k > 0, v.wrapping_sub(g)),
                    (k + 1 < g, v + g),
                ] {
                    if ok {
                        ax -= x[(u, j)];
                    }
                }
                worst = worst.max((ax - b[(v, j)]).abs());
            }
        }
        let r = worst / b.norm_max();
        assert!(r <= 1e-12, "relative residual {r:e}");
    }

    /// The policies' candidates: AMD alone by default, METIS's order only from
    /// METIS_MIN_UNKNOWNS unknowns on (AMD's stands in below), both for `Smaller`.
    #[test]
    fn each_policy_gives_its_candidates() {
        use crate::linalg::candidate_orders_with as candidates;
        let kinds = |c: Vec<(FillOrdering, Vec<usize>)>| -> Vec<FillOrdering> {
            c.into_iter().map(|(k, _)| k).collect()
        };
        assert_eq!(FillOrderingPolicy::default(), FillOrderingPolicy::Amd);
        let (small, _) = grid(60);
        assert!(small.dim() < METIS_MIN_UNKNOWNS);
        let (large, _) = grid(80);
        assert!(large.dim() >= METIS_MIN_UNKNOWNS);
        for (pattern, metis) in [(&small, false), (&large, true)] {
            let c = |p| kinds(candidates(pattern, p).unwrap());
            assert_eq!(c(FillOrderingPolicy::Amd), [FillOrdering::Amd]);
            let m = if metis {
                FillOrdering::Metis
            } else {
                FillOrdering::Amd
            };
            assert_eq!(c(FillOrderingPolicy::Metis), [m]);
            let both: &[FillOrdering] = if metis {
                &[FillOrdering::Amd, FillOrdering::Metis]
            } else {
                &[FillOrdering::Amd]
            };
            assert_eq!(c(FillOrderingPolicy::Smaller), both);
        }
    }
}
