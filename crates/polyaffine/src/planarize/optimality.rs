//! The optimality phase of the planarizer ([`PlanarizeOptions::least_movement`]): multiplier
//! estimates, the KKT stationarity residual, and SQP on the constraint manifold.

use super::*;

impl Planarizer {
    /// Sets λ to multiplier estimates at the (planar) `x` (planes refitted): the λ⁺ of a
    /// Gauss–Newton step, (J H⁻¹ Jᵀ + I/ρ)⁻¹ (c − J H⁻¹ ∇E). For closeness alone (H = w_c I)
    /// and c = 0 these are the least-squares multipliers argmin ‖∇E + Jᵀλ‖, up to a
    /// relative w_c/(ρσ²) for a constraint direction of singular value σ; with fairness
    /// they are a consistent estimate that vanishes with ∇E. A large proximal shift μ
    /// gives another estimate of the same limit (better conditioned where a constraint
    /// direction is weak, σ small); the one with the lower stationarity residual is kept
    /// (any λ bounds the least-squares residual from above). `x` is not changed.
    pub(super) fn least_squares_multipliers(
        &mut self,
        x: &[Vec3],
        x0: &[Vec3],
        shifts: &[f64],
        step: &mut [Vec3],
    ) -> Result<()> {
        self.fit_planes(x)?;
        let mut best: Option<(f64, Vec<f64>)> = None;
        for &shift in shifts {
            self.lambda.iter_mut().for_each(|l| *l = 0.0);
            if self.shifted_step(x, x0, false, shift, step)? {
                let rho = self.penalty;
                for h in 0..self.lambda.len() {
                    self.lambda[h] = rho * self.lin_residual[h];
                }
                let r = self.stationarity(x, x0);
                if best.as_ref().is_none_or(|(b, _)| r < *b) {
                    best = Some((r, self.lambda.clone()));
                }
            }
        }
        match best {
            Some((_, l)) => self.lambda = l,
            None => self.lambda.iter_mut().for_each(|l| *l = 0.0),
        }
        Ok(())
    }

    /// The optimality phase (see `solve`): SQP from the feasible `x` towards a KKT point
    /// of min E(x − x0) subject to planarity. It starts from least-squares multipliers and
    /// takes SQP steps with the exact Lagrangian curvature (where that matrix is
    /// indefinite, shifted, then with each face's block clamped to positive
    /// semi-definite, see the loop and `linearize`), with a backtracking line search on the
    /// augmented-Lagrangian merit and the proximal multiplier update, one factorization per
    /// iteration. It stops when the relative stationarity residual is ≤
    /// `STATIONARITY_TOLERANCE` and every movable face is within `tol`, then polishes
    /// feasibility by the snap projection if needed. Returns (iterations, final relative
    /// stationarity residual with the solver's multipliers).
    pub(super) fn optimality_phase(
        &mut self,
        x: &mut Vec<Vec3>,
        x0: &[Vec3],
        tol: f64,
        trace: bool,
    ) -> Result<(usize, f64)> {
        let limits = (STATIONARITY_TOLERANCE, OPTIMALITY_MAX_ITERATIONS);
        self.optimality_phase_with(x, x0, tol, limits, None, trace)
    }

    /// Sets the spring targets and Hessian corrections of `local` at `x`.
    fn apply_local_step(&mut self, local: Option<&dyn LocalStep>, x: &[Vec3]) {
        if let Some(l) = local {
            let t = l.targets(x);
            self.face_hessian = l.hessian_corrections(x, &t);
            self.set_spring_targets(&t);
        }
    }

    /// [`Self::optimality_phase`] with a stationarity tolerance and an iteration limit, and
    /// optionally a [`LocalStep`]: the true objective is then E(x) = min over the local
    /// variables, whose minimiser sets the spring targets (the linear term) at every
    /// accepted point. Its gradient there is the springs' gradient with those targets
    /// (envelope theorem), so the stationarity residual is the true one; steps are accepted
    /// on the true E (targets re-evaluated at the trial point), and the Hessian is the
    /// springs' matrix plus the local step's per-face corrections.
    pub(crate) fn optimality_phase_with(
        &mut self,
        x: &mut Vec<Vec3>,
        x0: &[Vec3],
        tol: f64,
        (stationarity_tolerance, max_iterations): (f64, usize),
        local: Option<&dyn LocalStep>,
        trace: bool,
    ) -> Result<(usize, f64)> {
        let nv = self.num_vertices;
        self.apply_local_step(local, x);
        let factor = local
            .and_then(|l| l.penalty_factor())
            .unwrap_or(OPTIMALITY_PENALTY_FACTOR);
        self.penalty = self.base_penalty * factor;
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        self.fit_planes(x)?;
        let mut step = vec![Vec3::zeros(); nv];
        let w = self.scale;
        // Least-squares multipliers first, so the SQP steps start with the right curvature.
        let f_start = self.factorizations;
        // With a local step (the planar space) the shifted estimate had the lower residual
        // on all three edits of docs/planar-space.md, so the unshifted one is not computed
        // (one factorization less, the same path).
        let start_shifts = if local.is_some() {
            vec![1e4 * w]
        } else {
            vec![0.0, 1e4 * w]
        };
        self.least_squares_multipliers(x, x0, &start_shifts, &mut step)?;
        // Numeric factorizations per cause, for the trace (in the order printed at the end).
        let mut by_cause = [0usize; 8];
        by_cause[0] = self.factorizations - f_start;
        let mut kkt = self.stationarity(x, x0);
        // The exact fit's residual at the current x, if it was computed there (the plain
        // planarizer refits after every accepted step); the report then reuses it.
        let mut fitted_kkt = None;
        if trace {
            eprintln!("planarize optimality start: stationarity {kkt:.3e}");
        }
        let mut trial = x.clone();
        let mut iterations = 0;
        let mut shift = 0.0f64;
        // Iterations left before the exact curvature (the shifted one) is tried again after
        // it failed.
        let mut skip_exact = 0usize;
        let mut skip_shift = 0usize;
        while iterations < max_iterations
            && !(kkt <= stationarity_tolerance && self.movable_planarity(x).max <= tol)
        {
            iterations += 1;
            // A quarter of the last shift, or the exact matrix below a threshold. The plain
            // planarizer returns to the exact matrix as soon as the quarter would fall below
            // the smallest shift tried, 1e-2 w (so below 4e-2 w before the quarter), so its
            // last steps are Newton steps. (Starting at the last shift itself after a
            // smaller one had failed saved a factorization per iteration on hex_mesh.obj,
            // but left the 4/6/8 mixed mesh of the tests at 1.9e-4.)
            let exact_below = if self.springs.is_empty() { 4e-2 } else { 1e-2 };
            let mut trial_shift = if shift < exact_below * w {
                0.0
            } else {
                shift / 4.0
            };
            // Exact Lagrangian curvature first; where it is indefinite, the fallbacks below.
            // An indefinite matrix tends to stay indefinite for a while, so after a failure
            // the doomed factorization is skipped for `EXACT_RETRY_INTERVAL` − 1 iterations
            // (with springs `SPRINGS_EXACT_RETRY_INTERVAL` − 1: measured with the
            // Gauss–Newton fallback below; with the per-face projection as the fallback,
            // skipping cost iterations, six_planarized lift 45 instead of 35).
            let try_exact = trial_shift == 0.0 && skip_exact == 0;
            skip_exact = skip_exact.saturating_sub(1);
            self.convexify = false;
            let mut ok = try_exact && self.shifted_step(x, x0, true, 0.0, &mut step)?;
            if try_exact {
                by_cause[if ok { 1 } else { 2 }] += 1;
            }
            if try_exact && !ok {
                skip_exact = if self.springs.is_empty() {
                    EXACT_RETRY_INTERVAL
                } else {
                    SPRINGS_EXACT_RETRY_INTERVAL
                } - 1;
            }
            let f_conv = self.factorizations;
            // With springs (the planar space) an indefinite (or skipped) exact matrix falls
            // back to the Gauss–Newton constraint part first: the energy's own Hessian
            // (per face ⪰ 0) and the constraints' ρJᵀJ, without the multipliers' curvature,
            // which is what made the matrix indefinite. The per-face projection of the whole
            // block (energy plus constraint curvature) clamps that curvature face by face and
            // gave much shorter steps: six lift 25 → 15 iterations, quadmesh bend 33 → 19
            // with this fallback (docs/planar-space.md, "Cost"). Only if it does not factor
            // the projection (and then a proximal shift) follows.
            if !ok && trial_shift == 0.0 && !self.springs.is_empty() {
                ok = self.shifted_step(x, x0, false, 0.0, &mut step)?;
            }
            // Plain planarizer: where the exact matrix is indefinite (the problem is not
            // convex, and the path from the snap result to a minimum can cross such a
            // region), the exact curvature plus a proximal shift μI on the positions
            // (Levenberg–Marquardt): μ starts at a quarter of the last iteration's and grows
            // 4× per failed factorization, so the step stays the Newton step in every
            // direction of positive curvature above μ. Up to μ = `SHIFT_LIMIT` w only (a
            // larger shift outweighs the closeness term and leaves short steps; after it
            // failed, it waits as the exact matrix does). Then the exact matrix with the
            // plane step's proximal term (see `linearize`), which is positive definite more
            // often, and last the per-face projection with a growing shift. (The projection
            // first, as before, is much stiffer where many faces are indefinite:
            // eight-smoothed-quads.off took 36 projected steps near 1e-2 stationarity,
            // against 4 shifted ones.)
            let try_shift = skip_shift == 0;
            skip_shift = skip_shift.saturating_sub(1);
            if !ok && self.springs.is_empty() {
                if try_shift {
                    let mut mu = trial_shift.max(1e-2 * w);
                    while !ok && mu <= SHIFT_LIMIT * w {
                        ok = self.shifted_step(x, x0, true, mu, &mut step)?;
                        if !ok {
                            mu *= 4.0;
                        }
                    }
                    if ok {
                        trial_shift = mu;
                    } else {
                        skip_shift = EXACT_RETRY_INTERVAL - 1;
                    }
                }
                if !ok {
                    // The remaining fallbacks start unshifted.
                    trial_shift = 0.0;
                    self.plane_proximal = true;
                    ok = self.shifted_step(x, x0, true, 0.0, &mut step)?;
                    self.plane_proximal = false;
                }
            }
            self.convexify = true;
            while !ok && trial_shift <= 1e4 * w {
                if self.shifted_step(x, x0, true, trial_shift, &mut step)? {
                    ok = true;
                    break;
                }
                trial_shift = if trial_shift == 0.0 {
                    1e-2 * w
                } else {
                    4.0 * trial_shift
                };
            }
            if !ok && !self.shifted_step(x, x0, false, 0.0, &mut step)? {
                break;
            }
            shift = if ok { trial_shift } else { 1e4 * w };
            // Plain planarizer: a trust region on the step. Every point at least as good
            // as x (E ≤ E(x), E = ½ w_c Σ|d|² + fairness) lies within ‖d‖ ≤ √(2E(x)/w_c)
            // of x0, as x itself does, so within twice that of x: a longer step overshoots
            // every better point. It comes from a shifted matrix that only just factors
            // (nearly singular; hex_mesh.obj: ‖step‖ 0.32 against a bound of 0.20, where
            // the accepted steps are ≤ 0.03), and its retraction and each halving cost
            // several factorizations (29 in that iteration). A larger shift shortens the
            // step in the weak directions only, at one factorization per try. If such a
            // shift does not factor, the step's factorization is gone, and the
            // retraction's chord starts from the projection's.
            let mut step_factored = true;
            if ok && self.springs.is_empty() {
                let radius = 2.0 * (2.0 * self.objective(x, x0) / self.closeness_weight).sqrt();
                while step_norm(&self.free_vertices, &step) > radius && shift < 1e4 * w {
                    let mu = 4.0 * shift.max(1e-2 * w);
                    self.convexify = false;
                    if !self.shifted_step(x, x0, true, mu, &mut step)? {
                        step_factored = false;
                        break;
                    }
                    shift = mu;
                }
            }
            by_cause[3] += self.factorizations - f_conv;
            let mut trials = 0usize;
            // The step is tangent to the linearised constraints; a projection takes it back
            // onto the planar set, which also avoids the Maratos effect of a penalty merit.
            // The projection reuses a factorization for all its solves and trials (chord
            // method, `project_chord`: the trial points are close to x): the step's own,
            // else the snap projection's at x (one factorization), and only if neither
            // converges it refactors at the trial point (`project`, at most 8).
            // The merit is the Lagrangian E + λ⁺ᵀc with the step's multipliers: on the
            // planar set it is E itself, and off it the λ⁺ᵀc term cancels, to first order,
            // the change of E caused by the violation the retraction leaves (up to `tol`),
            // which near the solution is larger than the decrease of E to be measured. The
            // step is kept if the merit decreased (allowing round-off), else halved.
            let rho = self.penalty;
            let new_lambda: Vec<f64> = (0..self.lambda.len())
                .map(|h| self.lambda[h] + rho * self.lin_residual[h])
                .collect();
            let saved_planes = self.planes.clone();
            let current_e = self.objective(x, x0);
            let current_merit = current_e + self.constraint_term(x, &saved_planes, &new_lambda);
            let noise = self.merit_noise(x, x0, &new_lambda);
            let mut accepted = None;
            let mut alpha = 1.0;
            // Which factorization the chord retraction uses (see `Chord`).
            self.chord_penalty = self.penalty;
            // Only for the plain planarizer: with springs (the planar-space deformer) the
            // steps are long and the chord's landing points, which differ from the snap
            // projection's at third order in the step, cost iterations (quadmesh_planar bend:
            // 34 instead of 23, with the projection's matrix as well as the step's).
            let mut chord = if !self.springs.is_empty() {
                Chord::None
            } else if step_factored {
                Chord::Step
            } else if self.factor_projection_at(x)? {
                Chord::Projection
            } else {
                Chord::None
            };
            for _ in 0..20 {
                trials += 1;
                let f_ls = self.factorizations;
                for &v in &self.free_vertices {
                    trial[v] = x[v] + step[v] * alpha;
                }
                let mut feasible =
                    chord != Chord::None && self.project_chord(&mut trial, alpha, tol)?;
                if !feasible && chord == Chord::Step {
                    // The step's matrix (Lagrangian curvature, convexified) did not serve:
                    // the projection's matrix at x, from the same trial point.
                    chord = if self.factor_projection_at(x)? {
                        Chord::Projection
                    } else {
                        Chord::None
                    };
                    for &v in &self.free_vertices {
                        trial[v] = x[v] + step[v] * alpha;
                    }
                    feasible =
                        chord == Chord::Projection && self.project_chord(&mut trial, alpha, tol)?;
                }
                // Neither converged (a long step): the refactoring projection, which
                // overwrites the chord's factorization. With springs, the projection factored
                // once at the trial point (`project_one_factorization`): a trial it cannot
                // retract is too long for one linearization and is halved.
                if !feasible {
                    chord = Chord::None;
                    feasible = if self.springs.is_empty() {
                        self.project(&mut trial, tol)?
                    } else {
                        self.project_one_factorization(&mut trial, tol)?
                    };
                }
                by_cause[if trials == 1 { 4 } else { 5 }] += self.factorizations - f_ls;
                // With a local step, E at the trial point with its own best targets.
                let saved_targets = local.map(|l| {
                    let t = l.targets(&trial);
                    std::mem::replace(&mut self.spring_targets, t)
                });
                let e = self.objective(&trial, x0)
                    + self.constraint_term(&trial, &self.planes, &new_lambda);
                // A change within the merit's rounding noise cannot show descent (on meshes
                // that move by 1e-6 of the diagonal the noise is ~1e-11 of E, while a Newton
                // step at stationarity r decreases E by ~r²E): the step is then kept if it
                // lowers the stationarity residual (with λ⁺ and the trial's planes).
                let decreased = e < current_merit + 1e-13 * current_e.abs();
                let within_noise = !decreased && e <= current_merit + noise && {
                    let saved = std::mem::replace(&mut self.lambda, new_lambda.clone());
                    let r = self.stationarity(&trial, x0);
                    self.lambda = saved;
                    r < kkt
                };
                if feasible && (decreased || within_noise) {
                    accepted = Some(alpha);
                    break;
                }
                if let Some(t) = saved_targets {
                    self.spring_targets = t;
                }
                self.planes.copy_from_slice(&saved_planes);
                alpha *= 0.5;
            }
            let Some(alpha) = accepted else {
                self.planes.copy_from_slice(&saved_planes);
                if trace {
                    eprintln!("planarize optimality iter {iterations}: no decrease");
                }
                break;
            };
            std::mem::swap(x, &mut trial);
            // As in Levenberg–Marquardt, a step that had to be cut below half raises the
            // shift of the next one (4× this one's, after the quarter taken at the top),
            // instead of lowering it: the model was too optimistic, and each halving costs
            // a retraction (hex_mesh.obj: 69 → 42 retraction factorizations, 192 → 156 ms).
            if self.springs.is_empty() && alpha < 0.5 {
                shift = shift.max(1e-2 * w) * 16.0;
            }
            // λ⁺ of the full step; for a shorter one, interpolate (λ⁺ is the Newton
            // estimate at the new point, so only full steps converge quadratically).
            for (l, nl) in self.lambda.iter_mut().zip(&new_lambda) {
                *l += alpha * (nl - *l);
            }
            // The spring targets are already the trial's, i.e. the local step at x: only
            // the Hessian corrections are new.
            if let Some(l) = local {
                self.face_hessian = l.hessian_corrections(x, &self.spring_targets);
            }
            // The plain planarizer stops on the measure it reports (the exact fit, planes
            // eliminated). The residual with the step's multipliers and planes as unknowns
            // weighs the planes' rows by the face size, so it can read 30× lower
            // (eight-smoothed-quads.off: 9.8e-8 against 2.9e-6), and stopping on it left
            // the reported residual above the 1e-6 of the KKT tests. The fit's λ also
            // replaces λ⁺ (a least-squares multiplier estimate, as in SQP). With springs
            // (the planar space, whose tolerance is 1e-3) the step's residual is kept.
            kkt = if self.springs.is_empty() {
                let before = self.factorizations;
                let r = self.reported_stationarity(x, x0)?;
                by_cause[7] += self.factorizations - before;
                fitted_kkt = Some(r);
                r
            } else {
                self.stationarity(x, x0)
            };
            if trace {
                eprintln!(
                    "planarize optimality iter {iterations}: curvature {ok} shift {shift:.2e} alpha {alpha} \
                     E {:.9e} stationarity {kkt:.3e} max {:.3e} % factorizations {}",
                    self.objective(x, x0),
                    self.movable_planarity(x).max,
                    self.factorizations
                );
            }
        }
        self.convexify = false;
        let f_end = self.factorizations;
        if self.movable_planarity(x).max > tol {
            // Feasibility polish: the snap projection moves the vertices by the order of
            // the remaining violation.
            self.project(x, tol)?;
            self.apply_local_step(local, x);
            fitted_kkt = None;
        }
        // The reported residual uses multipliers re-estimated at the final mesh with its
        // best-fit planes (λ⁺ of the last step belongs to the step's planes), so it bounds
        // the least-squares residual from above. A rejected last step leaves x, its planes
        // and the fit's λ as they were, so a fit at this x is not repeated.
        let reported = match fitted_kkt {
            Some(r) => r,
            None => self.reported_stationarity(x, x0)?,
        };
        by_cause[6] = self.factorizations - f_end;
        if trace {
            eprintln!(
                "planarize optimality factorizations: start multipliers {}, exact step ok {}, exact step failed {}, convexified/shifted step {}, retraction of the first trial {}, retraction of backtracked trials {}, final polish and multipliers {}, multiplier refits per iteration {}",
                by_cause[0],
                by_cause[1],
                by_cause[2],
                by_cause[3],
                by_cause[4],
                by_cause[5],
                by_cause[6],
                by_cause[7]
            );
        }
        Ok((iterations, reported))
    }

    /// The stationarity residual that solves report: multipliers from the exact
    /// least-squares fit with the planes eliminated (`multipliers`) at the planar `x` and
    /// its best-fit planes, which become `self.lambda`.
    pub(super) fn reported_stationarity(&mut self, x: &[Vec3], x0: &[Vec3]) -> Result<f64> {
        self.fit_planes(x)?;
        let mut g = vec![Vec3::zeros(); self.num_vertices];
        self.objective_gradient(x, x0, &mut g);
        self.factorizations += 1;
        // A failed fit (its factorization broke down) must not fail the solve it reports
        // on: λ = 0 then gives the trivial bound 1.
        self.lambda = self
            .multiplier_fit
            .solve(
                &self.faces,
                &self.planes,
                &self.free_index,
                &self.free_vertices,
                x,
                &g,
            )
            .unwrap_or_else(|_| vec![0.0; self.faces.num_corners()]);
        Ok(self.stationarity(x, x0))
    }

    /// Relative KKT stationarity residual at (x, planes, λ): ‖∇E + Jᵀλ‖ / ‖∇E‖ over the
    /// free positions and the plane parameters, with c_i = n_f·x_i − d_f. The plane part
    /// is Σ_i λ_i ∂c_i/∂(a, b, e) = Σ_i λ_i (t₁·(x_i − m), t₂·(x_i − m), −1). The least-
    /// squares multipliers could only do better, so this bounds the first-order optimality
    /// error (0 when ∇E is 0, i.e. nothing moved).
    pub(super) fn stationarity(&self, x: &[Vec3], x0: &[Vec3]) -> f64 {
        let mut g = vec![Vec3::zeros(); self.num_vertices];
        self.objective_gradient(x, x0, &mut g);
        let grad_norm2: f64 = self
            .free_vertices
            .iter()
            .map(|&v| g[v].norm_squared())
            .sum();
        let mut plane_part = 0.0;
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let n = self.planes[f].n;
            let (t1, t2) = tangent_basis(n);
            let m = face.iter().map(|&v| x[v]).sum::<Vec3>() / face.len() as f64;
            let mut gq = Vector3::zeros();
            for (i, &v) in face.iter().enumerate() {
                let l = self.lambda[s + i];
                g[v] += n * l;
                gq += Vector3::new(t1.dot(&(x[v] - m)), t2.dot(&(x[v] - m)), -1.0) * l;
            }
            plane_part += gq.norm_squared();
        }
        let res2: f64 = self
            .free_vertices
            .iter()
            .map(|&v| g[v].norm_squared())
            .sum::<f64>()
            + plane_part;
        if grad_norm2 > 0.0 {
            (res2 / grad_norm2).sqrt()
        } else {
            0.0
        }
    }
}

/// The factorization the chord retraction of a line search reuses: the SQP step's, the
/// snap projection's at the current iterate, or none (the refactoring projection).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Chord {
    Step,
    Projection,
    None,
}

/// The local variables of an objective with springs (the rotations of the planar-space
/// deformer): E(x) = min over them of the springs' energy, with targets r(x).
pub(crate) trait LocalStep {
    /// Spring targets at x that minimise the springs' energy over the local variables.
    fn targets(&self, x: &[Vec3]) -> Vec<Vec3>;
    /// Per mesh face (and polygon), a correction added to the springs' Hessian at x with
    /// these targets (dense over the face's vertices in face order, 3k × 3k), or None.
    fn hessian_corrections(&self, x: &[Vec3], targets: &[Vec3]) -> Vec<Option<DMatrix<f64>>>;
    /// Penalty factor of the optimality phase for this objective (relative to the optimize
    /// phase), if it needs another than `OPTIMALITY_PENALTY_FACTOR`.
    fn penalty_factor(&self) -> Option<f64> {
        None
    }
}

/// Entry points for solvers that drive the SQP themselves with their own objective
/// (springs with targets they update, see [`Planarizer::with_springs`]), on normalized
/// coordinates they own.
impl Planarizer {
    /// Starts a solve at `x`: best-fit planes, zero multipliers, the optimize-phase penalty.
    pub(crate) fn start_at(&mut self, x: &[Vec3]) -> Result<()> {
        self.lambda.iter_mut().for_each(|l| *l = 0.0);
        self.penalty = self.base_penalty;
        self.fit_planes(x)
    }

    /// Planarity (percent) of the faces and polygons with at least one free vertex.
    pub(crate) fn movable_planarity_of(&self, x: &[Vec3]) -> PlanaritySummary {
        self.movable_planarity(x)
    }

    /// Retraction onto the planar set (minimum-displacement Gauss–Newton projections);
    /// true if every movable face reached `tol`. Multipliers and penalty are kept.
    pub(crate) fn retract(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        self.project(x, tol)
    }
}

/// Euclidean norm of a step over the free vertices.
fn step_norm(free: &[usize], step: &[Vec3]) -> f64 {
    free.iter()
        .map(|&v| step[v].norm_squared())
        .sum::<f64>()
        .sqrt()
}
