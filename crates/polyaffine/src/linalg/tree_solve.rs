//! The triangular solves of a supernodal LDLᵀ factor on two threads, split over the
//! elimination tree.
//!
//! A back-substitution reads the whole factor twice (forward and backward) and does little
//! arithmetic per entry; on one core faer's solve reads it at about 3.5 GB/s, well below
//! what two cores can stream. Splitting the right-hand-side columns between threads would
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
//! the order of the sums, i.e. in round-off only (unit test
//! `tree_solve_matches_faer_and_does_not_depend_on_the_thread_count` in `linalg.rs`).
//! On the 200 × 200 triangle grid's factor (11.8 M entries) two threads take the global
//! step's solve from 42–48 to 27–34 ms on a quiet machine (docs/performance.md, "Both
//! cores").

use faer::MatMut;
use faer::prelude::ReborrowMut;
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
    scratch: [Vec<f64>; 2],
    acc: [Vec<f64>; 2],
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

    /// Solves L D Lᵀ x = b in place for every column of `x` (already permuted to the
    /// factor's order), three columns at a time.
    pub fn solve(&mut self, factor: SupernodalLdltRef<'_, usize, f64>, mut x: MatMut<'_, f64>) {
        let mut j = 0;
        while j < x.ncols() {
            let k = (x.ncols() - j).min(3);
            let cols = x.rb_mut().subcols_mut(j, k);
            match k {
                1 => self.solve_cols::<1>(factor, cols),
                2 => self.solve_cols::<2>(factor, cols),
                _ => self.solve_cols::<3>(factor, cols),
            }
            j += k;
        }
    }

    fn solve_cols<const K: usize>(
        &mut self,
        factor: SupernodalLdltRef<'_, usize, f64>,
        x: MatMut<'_, f64>,
    ) {
        assert_eq!(x.nrows(), self.top_pos.len());
        assert_eq!(x.row_stride(), 1, "column-major right-hand side");
        let nt = self.top_rows.len();
        for b in 0..2 {
            self.scratch[b].clear();
            self.scratch[b].resize(self.max_pattern * K, 0.0);
            self.acc[b].clear();
            self.acc[b].resize(nt * K, 0.0);
        }
        let x = Columns::<K> {
            ptr: x.as_ptr_mut(),
            col_stride: x.col_stride() as usize,
        };
        let (bins, split, top_pos) = (&self.bins, &self.split, &self.top_pos);
        {
            let [s0, s1] = &mut self.scratch;
            let [a0, a1] = &mut self.acc;
            // Each bin writes only its own subtrees' rows and its accumulator (`Columns`).
            rayon::join(
                || forward(factor, x, &bins[0], split, top_pos, s0, a0),
                || forward(factor, x, &bins[1], split, top_pos, s1, a1),
            );
        }
        for (j, c) in (0..K).map(|j| (j, x.col(j))) {
            for (p, &r) in self.top_rows.iter().enumerate() {
                // SAFETY: one thread here; r < nrows.
                unsafe {
                    *c.add(r) -= self.acc[0][j * nt + p];
                    *c.add(r) -= self.acc[1][j * nt + p];
                }
            }
        }
        for &s in &self.top {
            forward_node(factor, x, s, usize::MAX, &[], &mut self.scratch[0], &mut []);
        }
        for &s in self.top.iter().rev() {
            backward_node(factor, x, s, &mut self.scratch[0]);
        }
        let [s0, s1] = &mut self.scratch;
        // T's rows are only read in this phase.
        rayon::join(
            || backward(factor, x, &bins[0], s0),
            || backward(factor, x, &bins[1], s1),
        );
    }
}

/// K columns of a column-major block, shared by the two threads of a solve: each thread
/// writes only the rows of its own subtrees and reads those and T's, which no thread
/// writes meanwhile (module docs), so no element is written by one thread while another
/// accesses it.
#[derive(Clone, Copy)]
struct Columns<const K: usize> {
    ptr: *mut f64,
    col_stride: usize,
}
// SAFETY: see the type's comment.
unsafe impl<const K: usize> Send for Columns<K> {}
unsafe impl<const K: usize> Sync for Columns<K> {}

impl<const K: usize> Columns<K> {
    fn col(&self, j: usize) -> *mut f64 {
        // SAFETY: j < K columns of the block.
        unsafe { self.ptr.add(j * self.col_stride) }
    }

    /// Rows start..start + len of every column.
    ///
    /// SAFETY: the caller's thread owns these rows (see the type) and holds no other view of
    /// them.
    #[allow(clippy::mut_from_ref)]
    unsafe fn rows(&self, start: usize, len: usize) -> [&mut [f64]; K] {
        std::array::from_fn(|j| unsafe {
            std::slice::from_raw_parts_mut(self.col(j).add(start), len)
        })
    }
}

fn forward<const K: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Columns<K>,
    nodes: &[usize],
    split: &[usize],
    top_pos: &[usize],
    scratch: &mut [f64],
    acc: &mut [f64],
) {
    for &s in nodes {
        forward_node(factor, x, s, split[s], top_pos, scratch, acc);
    }
}

fn backward<const K: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Columns<K>,
    nodes: &[usize],
    scratch: &mut [f64],
) {
    for &s in nodes.iter().rev() {
        backward_node(factor, x, s, scratch);
    }
}

/// Supernode s: its first column, its width, its row pattern (below the diagonal block)
/// and its values, column-major with leading dimension width + pattern length.
fn node(factor: SupernodalLdltRef<'_, usize, f64>, s: usize) -> (usize, usize, &[usize], &[f64]) {
    let sym = factor.symbolic();
    let (start, end) = (sym.supernode_begin()[s], sym.supernode_end()[s]);
    let pattern = sym.supernode(s).pattern();
    let vals = &factor.values()[sym.col_ptr_for_val()[s]..sym.col_ptr_for_val()[s + 1]];
    (start, end - start, pattern, vals)
}

/// Forward step of supernode s in one pass over its values (faer's solve instead calls a
/// triangular solve and a matrix product, whose packing reads the block once more): for
/// each column c in turn, x_c is final; the rows below it in the diagonal block are
/// updated in x, the pattern rows in `tmp`, which is then scattered (rows from `split` on,
/// T's, into `acc`, indexed by `top_pos`, column-major). Then y_s ← D_s⁻¹ y_s, which no
/// later forward step reads.
fn forward_node<const K: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Columns<K>,
    s: usize,
    split: usize,
    top_pos: &[usize],
    scratch: &mut [f64],
    acc: &mut [f64],
) {
    let (start, size, pattern, vals) = node(factor, s);
    let np = pattern.len();
    let ld = size + np;
    let tmp = &mut scratch[..np * K];
    tmp.fill(0.0);
    {
        // SAFETY: supernode s's own rows belong to the calling thread (Columns).
        let mut xs = unsafe { x.rows(start, size) };
        let t: [&mut [f64]; K] = {
            let mut rest = &mut tmp[..];
            std::array::from_fn(|_| {
                let (head, tail) = std::mem::take(&mut rest).split_at_mut(np);
                rest = tail;
                head
            })
        };
        for c in 0..size {
            let col = &vals[c * ld..(c + 1) * ld];
            let (top, bot) = col.split_at(size);
            let xc: [f64; K] = std::array::from_fn(|j| xs[j][c]);
            for r in c + 1..size {
                let l = top[r];
                for j in 0..K {
                    xs[j][r] -= l * xc[j];
                }
            }
            for (r, &l) in bot.iter().enumerate() {
                for j in 0..K {
                    t[j][r] += l * xc[j];
                }
            }
        }
        for c in 0..size {
            let d_inv = vals[c * ld + c].recip();
            for xj in xs.iter_mut() {
                xj[c] *= d_inv;
            }
        }
    }
    let cut = split.min(np);
    let nt = acc.len() / K;
    for j in 0..K {
        let t = &tmp[j * np..(j + 1) * np];
        let c = x.col(j);
        for (idx, &i) in pattern[..cut].iter().enumerate() {
            // SAFETY: rows before `cut` are in the calling thread's subtree (or, for T's
            // nodes, `split` is MAX and one thread runs).
            unsafe { *c.add(i) -= t[idx] };
        }
        for (idx, &i) in pattern.iter().enumerate().skip(cut) {
            acc[j * nt + top_pos[i]] += t[idx];
        }
    }
}

/// Backward step of supernode s in one pass over its values: for each column c from the
/// last, x_c ← x_c − Σ_{r>c} L_rc x_r over the diagonal block (rows already final) and
/// the pattern rows (gathered first).
fn backward_node<const K: usize>(
    factor: SupernodalLdltRef<'_, usize, f64>,
    x: Columns<K>,
    s: usize,
    scratch: &mut [f64],
) {
    let (start, size, pattern, vals) = node(factor, s);
    let np = pattern.len();
    let ld = size + np;
    let tmp = &mut scratch[..np * K];
    for j in 0..K {
        let c = x.col(j);
        for (idx, &i) in pattern.iter().enumerate() {
            // SAFETY: reads of ancestors' rows, which no thread writes in this phase.
            tmp[j * np + idx] = unsafe { *c.add(i) };
        }
    }
    let t: [&[f64]; K] = std::array::from_fn(|j| &tmp[j * np..(j + 1) * np]);
    // SAFETY: supernode s's own rows belong to the calling thread.
    let xs = unsafe { x.rows(start, size) };
    for c in (0..size).rev() {
        let col = &vals[c * ld..(c + 1) * ld];
        let (top, bot) = col.split_at(size);
        let mut sum = [0.0; K];
        for r in c + 1..size {
            let l = top[r];
            for j in 0..K {
                sum[j] += l * xs[j][r];
            }
        }
        for (r, &l) in bot.iter().enumerate() {
            for j in 0..K {
                sum[j] += l * t[j][r];
            }
        }
        for j in 0..K {
            xs[j][c] -= sum[j];
        }
    }
}
