//! The local/global iteration of [`Deformer::solve`] (paper §3): the local step and energy
//! at an iterate (`evaluate`, warm-started rotations), the global step, Anderson
//! acceleration guarded by the energy.

use super::anderson::Anderson;
use super::global::{Accuracy, NONE};
use super::local::{self, Energy, Quat};
use super::{Deformer, Solution, StepProfile, Timings};
use crate::error::{Error, Result};
use crate::mesh::Vec3;
use nalgebra::Matrix3;
use std::time::Instant;

/// The local step's outputs at one iterate: per polygon its target and the rotation it came
/// from (the next local step's start).
#[derive(Default)]
struct LocalFits {
    targets: Vec<Matrix3<f64>>,
    rotations: Vec<Quat>,
}

/// Buffers of [`Deformer::evaluate`], reused from one evaluation to the next (fresh vectors
/// of this size cost page faults on every call).
#[derive(Default)]
struct Scratch {
    maps: Vec<Matrix3<f64>>,
    energies: Vec<f64>,
    dirichlet: Vec<f64>,
}

impl Deformer {
    /// [`Deformer::solve`], calling `progress(iteration, energy)` after every iteration
    /// (for progress bars and editors).
    pub fn solve_with_progress(
        &mut self,
        targets: &[Vec3],
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Solution> {
        let t0 = Instant::now();
        if targets.len() != self.handle_vertices.len() {
            return Err(Error::invalid_setup(format!(
                "expected {} handle targets, got {}",
                self.handle_vertices.len(),
                targets.len()
            )));
        }
        if let Some(k) = targets
            .iter()
            .position(|t| !t.iter().all(|c| c.is_finite()))
        {
            return Err(Error::invalid_setup(format!(
                "handle target {k} (vertex {}) is not finite",
                self.handle_vertices[k]
            )));
        }
        let np = self.polygon_vertices.len();
        // Held positions: rest everywhere, then plane values, then handle targets (handles
        // take precedence).
        let mut held = self.rest_n.clone();
        for &(v, z) in &self.plane_held {
            held[v].z = z;
        }
        for (&v, &t) in self.handle_vertices.iter().zip(targets) {
            held[v] = self.to_internal(t);
        }
        let bases: Vec<_> = self
            .systems
            .iter()
            .map(|s| s.held_rhs(&held, &[]))
            .collect();

        // Start: the warm start (with the new held values) or the rest pose with identity
        // targets for the first global step.
        let (mut q, m, cold) = match self.warm.take() {
            Some((q, m)) => (q, m, false),
            None => (
                self.rest_n.clone(),
                (0..np).map(|p| self.compat.rest_normal_image(p)).collect(),
                true,
            ),
        };
        self.apply_held(&mut q, &held);
        let energy_kind = self.options.energy;
        // The local step's targets and rotations at the current iterate (`cur`), and the
        // buffers of the next evaluation (`next`, swapped in when it is accepted).
        let mut scratch = Scratch::default();
        let mut cur = LocalFits {
            targets: Vec::new(),
            rotations: std::mem::take(&mut self.rotations),
        };
        let mut next = LocalFits::default();
        let mut energy = if cold {
            cur.targets = vec![Matrix3::identity(); np];
            cur.rotations.clear();
            f64::INFINITY
        } else {
            let e = self.evaluate(&q, &m, energy_kind, &cur.rotations, &mut next, &mut scratch);
            std::mem::swap(&mut cur, &mut next);
            e
        };

        let mut history = Vec::new();
        let mut aa = Anderson::new(self.options.anderson_depth);
        let mut accelerated = 0;
        let mut iterations = 0;
        let mut converged = false;
        let iter_start = Instant::now();
        let mut x = self.pack(&q, &m);
        let mut gq = q.clone();
        let mut gm = m.clone();
        // The Anderson candidate's buffers, reused from iteration to iteration.
        let (mut cq, mut cm, mut spare) = (q.clone(), m.clone(), Vec::new());
        let global_before: Vec<_> = self.systems.iter().map(|s| s.profile).collect();
        let (mut local_ms, mut anderson_ms) = (0.0, 0.0);
        let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
        while iterations < self.options.max_iters {
            iterations += 1;
            // Plain local-global step: g = G(x) = argmin E(·, T(x)), the global step, solved
            // to the accuracy of the result (refinement to round-off or to the
            // least-squares violation of inconsistent constraints). So every iterate is as
            // feasible as the result, the energies in the history and the convergence test
            // are measured on feasible points, and no final step is needed (issue 12 §3:
            // a cheaper iterate followed by an exact polish raised the energy by ~1 %).
            let accuracy = if self.lazy_polish {
                Accuracy::Iterate
            } else {
                Accuracy::Exact
            };
            for (s, base) in self.systems.iter_mut().zip(&bases) {
                s.solve(&cur.targets, base, &mut gq, &mut gm, accuracy);
            }
            let g = self.pack(&gq, &gm);
            // Anderson candidate, accepted only if its energy does not exceed the current
            // energy E(x); otherwise fall back to g, for which E(g) ≤ E(g, T(x)) ≤ E(x)
            // holds by construction when the global step is exact (consistent
            // constraints), so the energy never increases. (Inconsistent ones make g a
            // least-squares compromise and break the first inequality: README, "Local step
            // and stopping".) The candidate is an affine combination of feasible iterates
            // (coefficients summing to 1), hence feasible itself.
            // Both evaluations start their rotations from the current iterate's.
            let mut accepted = None;
            if self.options.anderson_depth > 0 && energy.is_finite() {
                let ta = Instant::now();
                let cand = aa.step_into(&x, &g, std::mem::take(&mut spare));
                self.unpack_into(&cand, &held, &mut cq, &mut cm);
                anderson_ms += ms(ta);
                let tl = Instant::now();
                let e_c = self.evaluate(
                    &cq,
                    &cm,
                    energy_kind,
                    &cur.rotations,
                    &mut next,
                    &mut scratch,
                );
                local_ms += ms(tl);
                if e_c <= energy {
                    accelerated += 1;
                    accepted = Some((cand, e_c));
                } else {
                    spare = cand;
                }
            }
            let (nx, ne) = match accepted {
                Some(n) => {
                    spare = g;
                    n
                }
                None => {
                    let tl = Instant::now();
                    let e_g = self.evaluate(
                        &gq,
                        &gm,
                        energy_kind,
                        &cur.rotations,
                        &mut next,
                        &mut scratch,
                    );
                    local_ms += ms(tl);
                    (g, e_g)
                }
            };
            std::mem::swap(&mut cur, &mut next);
            let moved = self.max_vertex_move(&x, &nx);
            // The replaced iterate's storage is the next candidate's (no page faults).
            let old = std::mem::replace(&mut x, nx);
            if spare.is_empty() {
                spare = old;
            }
            energy = ne;
            history.push(energy);
            progress(iterations, energy);
            if moved < self.options.tol {
                converged = true;
                break;
            }
        }
        // Lazy mode (editors): iterates were only refined once, so a converged slice ends
        // with one exact global step; an unconverged slice returns the cheap iterate.
        let (mut q, mut m) = self.unpack(&x, &held);
        if converged && self.lazy_polish {
            for (s, base) in self.systems.iter_mut().zip(&bases) {
                s.solve(&cur.targets, base, &mut q, &mut m, Accuracy::Exact);
            }
            energy = self.evaluate(&q, &m, energy_kind, &cur.rotations, &mut next, &mut scratch);
            std::mem::swap(&mut cur, &mut next);
            history.push(energy);
        }
        let per_iteration = iter_start.elapsed().as_secs_f64() * 1e3 / iterations.max(1) as f64;
        let solution = self.finish(&q, &m, &cur.targets, targets, energy, iterations, converged);
        self.warm = Some((q, m));
        self.rotations = cur.rotations;
        let mut solution = solution?;
        solution.report.energy_history = history;
        solution.report.accelerated_iterations = accelerated;
        let its = iterations.max(1) as f64;
        let mut profile = StepProfile {
            local_ms: local_ms / its,
            anderson_ms: anderson_ms / its,
            ..Default::default()
        };
        for (s, before) in self.systems.iter().zip(&global_before) {
            let p = s.profile;
            profile.rhs_ms += (p.rhs_ms - before.rhs_ms) / its;
            profile.solve_ms += (p.solve_ms - before.solve_ms) / its;
            profile.refine_ms += (p.refine_ms - before.refine_ms) / its;
            profile.refine_steps += (p.refine_steps - before.refine_steps) as f64 / its;
            profile.skipped_refinements +=
                (p.skipped_refinements - before.skipped_refinements) as f64 / its;
            s.add_factor_profile(&mut profile);
        }
        solution.report.profile = profile;
        solution.report.timings_ms = Timings {
            setup: self.setup_ms,
            factorize: self.factorize_ms,
            per_iteration,
            total: t0.elapsed().as_secs_f64() * 1e3,
        };
        Ok(solution)
    }

    /// Local step (§3.1) and energy at (q, m): writes the targets T_p = best_map(A_p) and
    /// their rotations into `out` (each polygon's rotation started from `start`, when it
    /// has one per polygon: `local::closest_rotation_from`) and returns the objective of
    /// eq. 6 with those targets (normalized weights).
    fn evaluate(
        &self,
        q: &[Vec3],
        m: &[Vec3],
        kind: Energy,
        start: &[Quat],
        out: &mut LocalFits,
        scratch: &mut Scratch,
    ) -> f64 {
        use rayon::prelude::*;
        let np = self.polygon_vertices.len();
        let warm = start.len() == np;
        out.targets.resize(np, Matrix3::identity());
        out.rotations.resize(np, local::IDENTITY);
        scratch.maps.resize(np, Matrix3::identity());
        scratch.energies.resize(np, 0.0);
        // Per polygon: its map, its target, its rotation and its weighted face term (on
        // both cores for large meshes: `local::fit_polygons`).
        let fits = local::Fits {
            maps: &mut scratch.maps,
            targets: &mut out.targets,
            rotations: &mut out.rotations,
            energies: &mut scratch.energies,
        };
        local::fit_polygons(fits, |p| {
            if !self.active[p] {
                return (
                    Matrix3::identity(),
                    Matrix3::identity(),
                    local::IDENTITY,
                    0.0,
                );
            }
            let a = self.polygon_map(p, q, m);
            let (t, r) = local::best_map_from(kind, &a, warm.then(|| &start[p]));
            (a, t, r, self.weights[p] * (a - t).norm_squared())
        });
        let mut e: f64 = scratch.energies.iter().sum();
        // The Dirichlet terms each alone (on both cores for large meshes), then summed in
        // order: the same bits as one sequential loop.
        let maps = &scratch.maps;
        let lambda = self.options.lambda;
        let term = |(t, &(f, g, w)): (&mut f64, &(usize, usize, f64))| {
            let ag = if g == NONE {
                Matrix3::identity()
            } else {
                maps[g]
            };
            *t = lambda * w * (maps[f] - ag).norm_squared();
        };
        scratch.dirichlet.resize(self.dirichlet.len(), 0.0);
        if self.dirichlet.len() < local::PARALLEL_MIN_POLYGONS {
            scratch
                .dirichlet
                .iter_mut()
                .zip(&self.dirichlet)
                .for_each(term);
        } else {
            scratch
                .dirichlet
                .par_iter_mut()
                .zip(&self.dirichlet)
                .with_min_len(2048)
                .for_each(term);
        }
        for &t in &scratch.dirichlet {
            e += t;
        }
        if e.is_finite() { e } else { f64::INFINITY }
    }
}
