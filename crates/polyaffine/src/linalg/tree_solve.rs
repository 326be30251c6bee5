//! The triangular solves of a supernodal LDLᵀ factor, on one thread (`SequentialSolve`)
//! or on two, split over the elimination tree (`TreeSolve`), with the kernels of
//! `supernode_kernels` (one pass over each supernode, rows of right-hand sides side by side).
//!
//! A back-substitution reads the whole factor twice (forward and backward) and does little
//! arithmetic per entry. Splitting the right-hand-side columns between threads would
//! make each thread read the whole factor; splitting the *tree* makes each read half of it.
//!
//! The supernodal elimination tree is cut into a top part T (closed under ancestors: the
//! last separators) and the subtrees hanging below it, which are packed into two bins of
//! about equal weight (entries of L). Subtrees of different bins share no unknowns, and a
//! supernode's row pattern lists only its ancestors, so
//! - forward (L y = b, then y ← D⁻¹y): both bins run at once; a bin writes the rows of its
//!   own subtrees directly and its updates of T's rows into a private accumulator; the two
//!   accumulators are then subtracted in a fixed order (bin 0, bin 1) and T is solved on
//!   one thread;
//! - backward (Lᵀ x = y): T first on one thread, then both bins at once, each reading T's
//!   rows and its own and writing only its own.
//!
//! The arithmetic is fixed by the partition, which depends only on the symbolic structure,
//! so the result is the same bit for bit on one thread or two (rayon runs the two halves
//! one after the other when it has one thread). It differs from faer's sequential solve in
//! the order of the sums, i.e. in round-off only (unit tests
//! `tree_solve_matches_faer_and_does_not_depend_on_the_thread_count` and
//! `supernodal_kernels_match_faer_for_any_column_count` in `linalg.rs`). Measured in
//! docs/performance.md ("Both cores", "SIMD rows for the supernodal solve").

use super::simd::{Kernel, Row};
use super::supernode_kernels::{Rows, backward, forward};
use faer::sparse::linalg::cholesky::supernodal::{SupernodalLdltRef, SymbolicSupernodalCholesky};

const TOP: u32 = u32::MAX;

/// The partition of a supernodal factor's elimination tree and the scratch of its solves.
pub(crate) struct TreeSolve {
    /// Supernodes of each bin and of the top part, ascending (children before parents).
    bins: [Vec<usize>; 2],
    top: Vec<usize>,
    /// Per supernode of a bin: where in its row pattern the rows of T begin (they come
    /// last: T is closed under ancestors and ancestors have larger indices).
    split: Vec<usize>,
    /// Per row: its index among T's rows, or `usize::MAX`.
    top_pos: Vec<usize>,
    top_rows: Vec<usize>,
    /// Longest row pattern of a supernode (scratch size per column).
    max_pattern: usize,
    /// Entries of L in each bin and in T (for the tests).
    #[cfg_attr(not(test), allow(dead_code))]
    pub weights: [usize; 3],
    scratch: [Vec<Row>; 2],
    acc: [Vec<Row>; 2],
}

impl TreeSolve {
    /// The partition of `symbolic`'s tree, or None when no cut puts less than 70 % of the
    /// entries of L on the busier thread (a tree that is nearly a chain).
    pub fn new(symbolic: &SymbolicSupernodalCholesky<usize>) -> Option<Self> {
        let ns = symbolic.n_supernodes();
        let n = symbolic.nrows();
        if ns < 2 {
            return None;
        }
        let begin = symbolic.supernode_begin();
        let end = symbolic.supernode_end();
        let mut node_of = vec![0u32; n];
        for s in 0..ns {
            node_of[begin[s]..end[s]].fill(s as u32);
        }
        // Parent: the supernode of the first row below the diagonal block. Weight: the
        // entries of L the supernode holds (what its solve reads), plus a fixed cost.
        let mut parent = vec![usize::MAX; ns];
        let mut subtree = vec![0usize; ns];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); ns];
        let mut max_pattern = 0;
        for s in 0..ns {
            let pat = symbolic.supernode(s).pattern();
            let cols = end[s] - begin[s];
            max_pattern = max_pattern.max(pat.len());
            subtree[s] += (pat.len() + cols) * cols + 64;
            if let Some(&r) = pat.first() {
                let p = node_of[r] as usize;
                debug_assert!(p > s, "a parent comes after its children");
                parent[s] = p;
                subtree[p] += subtree[s];
                children[p].push(s);
            }
        }
        let own = |s: usize| -> usize {
            subtree[s] - children[s].iter().map(|&c| subtree[c]).sum::<usize>()
        };
        let total: usize = (0..ns)
            .filter(|&s| parent[s] == usize::MAX)
            .map(|s| subtree[s])
            .sum();
        // Greedy cut: starting from the roots, repeatedly move the heaviest subtree's root
        // into T; after each move pack the hanging subtrees into two bins (largest first,
        // into the lighter bin) and keep the cut with the least W(T) + max(bins).
        let mut frontier: Vec<usize> = (0..ns).filter(|&s| parent[s] == usize::MAX).collect();
        let mut top_weight = 0usize;
        let mut top_nodes: Vec<usize> = Vec::new();
        // (cost, nodes of T, (subtree root, bin) of the hanging subtrees)
        type Cut = (usize, usize, Vec<(usize, u32)>);
        let mut best: Option<Cut> = None;
        for _ in 0..4096 {
            frontier.sort_unstable_by(|&a, &b| subtree[b].cmp(&subtree[a]).then(a.cmp(&b)));
            let mut load = [0usize; 2];
            let mut assign = Vec::with_capacity(frontier.len());
            for &r in &frontier {
                let b = usize::from(load[1] < load[0]);
                load[b] += subtree[r];
                assign.push((r, b as u32));
            }
            let cost = top_weight + load[0].max(load[1]);
            if best.as_ref().is_none_or(|(c, _, _)| cost < *c) {
                best = Some((cost, top_nodes.len(), assign));
            }
            if frontier.is_empty() || top_weight >= best.as_ref().map_or(usize::MAX, |b| b.0) {
                break;
            }
            let heavy = frontier.remove(0);
            top_weight += own(heavy);
            top_nodes.push(heavy);
            frontier.extend(children[heavy].iter().copied());
        }
        let (cost, ntop, assign) = best?;
        if cost as f64 > 0.7 * total as f64 {
            return None;
        }
        // Labels, parents before children (descending index): T, a bin root, or the parent's.
        let mut label = vec![0u32; ns];
        let mut is_root = vec![u32::MAX; ns];
        for &(r, b) in &assign {
            is_root[r] = b;
        }
        let mut in_top = vec![false; ns];
        for &t in &top_nodes[..ntop] {
            in_top[t] = true;
        }
        for s in (0..ns).rev() {
            label[s] = if in_top[s] {
                TOP
            } else if is_root[s] != u32::MAX {
                is_root[s]
            } else {
                label[parent[s]]
            };
        }
        let mut bins = [Vec::new(), Vec::new()];
        let mut top = Vec::new();
        let mut weights = [0usize; 3];
        let mut split = vec![0usize; ns];
        let mut top_pos = vec![usize::MAX; n];
        let mut top_rows = Vec::new();
        for s in 0..ns {
            let w = own(s) - 64;
            match label[s] {
                TOP => {
                    top.push(s);
                    weights[2] += w;
                    for r in begin[s]..end[s] {
                        top_pos[r] = top_rows.len();
                        top_rows.push(r);
                    }
                }
                b => {
                    bins[b as usize].push(s);
                    weights[b as usize] += w;
                    let pat = symbolic.supernode(s).pattern();
                    split[s] = pat
                        .iter()
                        .position(|&r| label[node_of[r] as usize] == TOP)
                        .unwrap_or(pat.len());
                    debug_assert!(
                        pat[split[s]..]
                            .iter()
                            .all(|&r| label[node_of[r] as usize] == TOP)
                    );
                    debug_assert!(
                        pat[..split[s]]
                            .iter()
                            .all(|&r| label[node_of[r] as usize] == b)
                    );
                }
            }
        }
        Some(TreeSolve {
            bins,
            top,
            split,
            top_pos,
            top_rows,
            max_pattern,
            weights,
            scratch: [Vec::new(), Vec::new()],
            acc: [Vec::new(), Vec::new()],
        })
    }

    /// Solves L D Lᵀ x = b in place on two threads for the right-hand sides `x` (rows in the
    /// factor's order, W side by side: [`Row`]) with the kernels `kernel`.
    pub fn solve(
        &mut self,
        kernel: Kernel,
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: &mut [Row],
    ) {
        assert_eq!(x.len(), self.top_pos.len());
        let nt = self.top_rows.len();
        for b in 0..2 {
            self.scratch[b].clear();
            self.scratch[b].resize(self.max_pattern, Row::default());
            self.acc[b].clear();
            self.acc[b].resize(nt, Row::default());
        }
        let rows = Rows {
            ptr: x.as_mut_ptr(),
        };
        let (bins, split, top_pos) = (&self.bins, &self.split, &self.top_pos);
        {
            let [s0, s1] = &mut self.scratch;
            let [a0, a1] = &mut self.acc;
            let (s0, s1) = (s0.as_mut_slice(), s1.as_mut_slice());
            let (a0, a1) = (a0.as_mut_slice(), a1.as_mut_slice());
            // Each bin writes only its own subtrees' rows and its accumulator (`Rows`).
            rayon::join(
                || forward(kernel, factor, rows, &bins[0], split, top_pos, s0, a0),
                || forward(kernel, factor, rows, &bins[1], split, top_pos, s1, a1),
            );
        }
        let (a0, a1) = (self.acc[0].as_slice(), self.acc[1].as_slice());
        for (p, &r) in self.top_rows.iter().enumerate() {
            // SAFETY: one thread here; r < nrows.
            let xr = unsafe { rows.row(r) };
            for i in 0..4 {
                xr.0[i] -= a0[p].0[i];
                xr.0[i] -= a1[p].0[i];
            }
        }
        let s0 = self.scratch[0].as_mut_slice();
        forward(kernel, factor, rows, &self.top, &[], &[], s0, &mut []);
        backward(kernel, factor, rows, &self.top, s0);
        let [s0, s1] = &mut self.scratch;
        let (s0, s1) = (s0.as_mut_slice(), s1.as_mut_slice());
        // T's rows are only read in this phase.
        rayon::join(
            || backward(kernel, factor, rows, &bins[0], s0),
            || backward(kernel, factor, rows, &bins[1], s1),
        );
    }
}

/// The one-thread supernodal solve with the same kernels: every supernode in order.
pub(crate) struct SequentialSolve {
    nodes: Vec<usize>,
    max_pattern: usize,
    scratch: Vec<Row>,
}

impl SequentialSolve {
    pub fn new(symbolic: &SymbolicSupernodalCholesky<usize>) -> Self {
        let ns = symbolic.n_supernodes();
        let max_pattern = (0..ns)
            .map(|s| symbolic.supernode(s).pattern().len())
            .max()
            .unwrap_or(0);
        SequentialSolve {
            nodes: (0..ns).collect(),
            max_pattern,
            scratch: Vec::new(),
        }
    }

    /// Solves L D Lᵀ x = b in place for `x` (rows in the factor's order).
    pub fn solve(
        &mut self,
        kernel: Kernel,
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: &mut [Row],
    ) {
        self.scratch.clear();
        self.scratch.resize(self.max_pattern, Row::default());
        let tmp = self.scratch.as_mut_slice();
        let rows = Rows {
            ptr: x.as_mut_ptr(),
        };
        forward(kernel, factor, rows, &self.nodes, &[], &[], tmp, &mut []);
        backward(kernel, factor, rows, &self.nodes, tmp);
    }
}
