//! One regularised SQP step of the planarizer: the best-fit planes, the reduced Newton
//! system with the per-face plane unknowns eliminated, its solve and back-substitution,
//! the objective and the augmented-Lagrangian merit, and the retraction onto the planar set.

use super::*;

impl Planarizer {
    /// One regularised Newton step at `x` (closeness anchored at `anchor`) with a proximal
    /// shift μ on the positions (matrix H + μI + ρJᵀJ, Lagrangian curvature iff `newton`):
    /// linearize, factor, solve, check the solve, and back-substitute the plane steps.
    /// Returns false if the matrix is not positive definite or the solve is inaccurate.
    pub(super) fn shifted_step(
        &mut self,
        x: &[Vec3],
        anchor: &[Vec3],
        newton: bool,
        shift: f64,
        step: &mut [Vec3],
    ) -> Result<bool> {
        let nf = self.free_vertices.len();
        let mut rhs = vec![0.0; 3 * nf];
        self.linearize(x, anchor, newton, &mut rhs)?;
        let w = self.current_closeness();
        for v in &mut self.values[self.closeness_offset..self.closeness_offset + 3 * nf] {
            *v = w + shift;
        }
        let matrix = self.pattern.matrix(&self.values)?;
        self.factorizations += 1;
        if let Err(e) = self.ldlt.factorize(&matrix) {
            if std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some() {
                eprintln!("    factorization failed (newton {newton}, shift {shift})");
            }
            return if newton { Ok(false) } else { Err(e) };
        }
        let mut sol = rhs.clone();
        self.ldlt
            .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                &mut sol,
                3 * nf,
                1,
            ));
        let res = residual_norm(&matrix, &sol, &rhs);
        let rhs_norm = rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(sol.iter().all(|v| v.is_finite()) && res <= 1e-6 * rhs_norm) {
            if std::env::var_os("POLYAFFINE_PLANARIZE_TRACE").is_some() {
                eprintln!("    step rejected: residual {res:.2e}, rhs {rhs_norm:.2e}");
            }
            return Ok(false);
        }
        step.iter_mut().for_each(|s| *s = Vec3::zeros());
        for (k, &v) in self.free_vertices.iter().enumerate() {
            step[v] = Vec3::new(sol[3 * k], sol[3 * k + 1], sol[3 * k + 2]);
        }
        self.back_substitute(step);
        Ok(true)
    }

    /// Closeness weight of the objective now: `scale` while retracting, else w_c.
    pub(super) fn current_closeness(&self) -> f64 {
        if self.projecting {
            self.scale
        } else {
            self.closeness_weight
        }
    }

    /// Switches between the objective (closeness, fairness, springs) and the retraction's
    /// objective (closeness of weight `scale` and fairness, no springs), rewriting the
    /// springs' matrix values. A no-op for the plain planarizer (no springs, scale = w_c).
    pub(super) fn set_projecting(&mut self, on: bool) {
        self.projecting = on;
        let k = self.spring_values.len();
        let dst = &mut self.values[self.spring_offset..self.spring_offset + k];
        if on {
            dst.iter_mut().for_each(|v| *v = 0.0);
        } else {
            dst.copy_from_slice(&self.spring_values);
        }
    }

    /// Sets the spring targets r (normalized units, one per spring, in the order given to
    /// [`Planarizer::with_springs`]): the settable linear term of the objective.
    pub(crate) fn set_spring_targets(&mut self, targets: &[Vec3]) {
        self.spring_targets.copy_from_slice(targets);
    }

    /// Objective E(x − x0) (closeness + fairness, plus the springs), without constraint
    /// terms.
    pub(super) fn objective(&self, x: &[Vec3], x0: &[Vec3]) -> f64 {
        let o = &self.options;
        let mut e = 0.0;
        let wc = self.current_closeness();
        for &v in &self.free_vertices {
            e += 0.5 * wc * (x[v] - x0[v]).norm_squared();
        }
        if !self.projecting {
            for (&(i, j, w), r) in self.springs.iter().zip(&self.spring_targets) {
                e += 0.5 * w * (x[i] - x[j] - r).norm_squared();
            }
        }
        if o.fairness > 0.0 {
            for (v, nb) in &self.laplacian {
                let w = 1.0 / nb.len() as f64;
                let lv = (x[*v] - x0[*v]) - nb.iter().map(|&u| x[u] - x0[u]).sum::<Vec3>() * w;
                e += 0.5 * o.fairness * lv.norm_squared();
            }
        }
        e
    }

    /// Retraction onto the planar set: minimum-displacement Gauss–Newton projections
    /// (closeness anchored at the current iterate, no multipliers, a large penalty), which
    /// take a few steps (at most `PROJECTION_MAX_ITERATIONS`) and move the vertices by the
    /// order of the violation. Returns
    /// whether every movable face reached `tol`. Multipliers and penalty are restored.
    pub(super) fn project(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        self.as_projection(|p| p.project_inner(x, tol))
    }

    /// Runs `retraction` with the retraction's objective (closeness anchored at the
    /// current iterate, no multipliers, the snap penalty), then restores the multipliers,
    /// the penalty and the objective.
    fn as_projection(
        &mut self,
        retraction: impl FnOnce(&mut Self) -> Result<bool>,
    ) -> Result<bool> {
        let saved_lambda = std::mem::take(&mut self.lambda);
        let saved_penalty = self.penalty;
        self.lambda = vec![0.0; saved_lambda.len()];
        self.penalty = self.base_penalty * SNAP_PENALTY_FACTOR;
        self.set_projecting(true);
        let result = retraction(self);
        self.set_projecting(false);
        self.lambda = saved_lambda;
        self.penalty = saved_penalty;
        result
    }

    /// A retraction onto the planar set with one factorization: the first minimum-
    /// displacement Gauss–Newton projection of [`Self::project`] factors the matrix at `x`,
    /// and the further corrections are chord solves with that factorization
    /// ([`Self::project_chord`] on the projection's own linearization). They converge
    /// linearly at a rate of the order of the Jacobian's change since the factorization,
    /// i.e. of the first correction, O(|c(x)|) (the chord at the SQP iterate contracts at a
    /// rate of the order of the whole trial step); `project` refactors at every correction
    /// instead. Returns whether every movable face reached `tol`; false also when the chord
    /// stalls (`x` is then the first projection's iterate), i.e. `x` is too far from the
    /// planar set for one linearization, so the caller shortens its step. Multipliers and
    /// penalty are restored.
    pub(super) fn project_one_factorization(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        self.as_projection(|p| p.project_one_factorization_inner(x, tol))
    }

    fn project_one_factorization_inner(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        self.fit_planes(x)?;
        if self.movable_planarity(x).max <= tol {
            return Ok(true);
        }
        let anchor = x.to_vec();
        let mut step = vec![Vec3::zeros(); self.num_vertices];
        if !self.shifted_step(x, &anchor, false, 0.0, &mut step)? {
            return Ok(false);
        }
        for &v in &self.free_vertices {
            x[v] += step[v];
        }
        // The planes are still those of the linearization and the plane steps are in
        // `face_local`, so the chord starts from the projection's first iterate.
        let first = x.to_vec();
        self.chord_penalty = self.penalty;
        // A chord predicted to stall gives up early: the line search halves the trial.
        if self.project_chord_with(x, 1.0, tol, true)? {
            return Ok(true);
        }
        x.copy_from_slice(&first);
        Ok(false)
    }

    /// Retraction by the chord method (a second-order correction repeated): right after an
    /// SQP step (`self.ldlt` holds its factorization and the face data its linearization at
    /// (x, planes)), takes `x` = x + α Δx, planes = planes + α Δq back onto the planar set by
    /// solves of the step's own system, (H + ρJᵀJ) δz = −ρJᵀc(z) with the step's J and the
    /// constraint values c at the current point z (plane steps in the step's chart). The
    /// right-hand side lies in the range of Jᵀ, so the large penalty cancels as in the step
    /// (a right-hand side built with the Jacobian at z would not: its component outside the
    /// old range would be amplified by ρ/w). Each solve contracts the violation by about the
    /// change of J since the factorization (O(|z − z_step|)) plus w/(w + ρσ²); the limit is
    /// c = 0, so the matrix changes the path of the projection, not the planar set it
    /// reaches. On success (every movable face within `tol`) the planes are set to the
    /// projected ones and true is returned; after `CHORD_MAX_SOLVES` solves, or when a solve
    /// does not halve the worst face's violation, false (x partly projected, planes
    /// untouched): the caller then uses [`Self::project`]. The step's factorization and
    /// linearization are kept either way, so further trial lengths can use it again.
    pub(super) fn project_chord(&mut self, x: &mut [Vec3], alpha: f64, tol: f64) -> Result<bool> {
        self.project_chord_with(x, alpha, tol, false)
    }

    /// [`Self::project_chord`]; with `stop_early`, it also stops as soon as the contraction
    /// rate of the last solve predicts that `tol` is out of reach within `CHORD_MAX_SOLVES`
    /// (the chord converges linearly), instead of after them.
    fn project_chord_with(
        &mut self,
        x: &mut [Vec3],
        alpha: f64,
        tol: f64,
        stop_early: bool,
    ) -> Result<bool> {
        let nf = self.free_vertices.len();
        let rho = self.chord_penalty;
        let mut q: Vec<Vector3<f64>> = self.face_local.iter().map(|l| l.dq * alpha).collect();
        let mut planes = self.planes.clone();
        let mut gq = vec![Vector3::zeros(); self.face_local.len()];
        let mut rhs = vec![0.0; 3 * nf];
        let mut dx = vec![Vec3::zeros(); self.num_vertices];
        let mut worst = self.movable_planarity(x).max;
        let mut solves = 0;
        while worst > tol {
            if solves == CHORD_MAX_SOLVES {
                break;
            }
            solves += 1;
            rhs.iter_mut().for_each(|v| *v = 0.0);
            for &f in &self.active_faces {
                let s = self.faces.first_corner(f);
                let face = self.faces.face(f);
                let loc = &self.face_local[f];
                let n0 = self.planes[f].n;
                let Plane { n, d } = loc.plane_at(n0, q[f]);
                let mut g = Vector3::zeros();
                for (i, &v) in face.iter().enumerate() {
                    g += self.corner_g[s + i] * (rho * (n.dot(&x[v]) - d));
                }
                gq[f] = g;
                let hinv_gq = loc.hinv * g;
                for (i, &v) in face.iter().enumerate() {
                    let k = self.free_index[v];
                    if k != NOT_FREE {
                        let y = rho * (n.dot(&x[v]) - d);
                        let r = n0 * y - self.corner_m[s + i] * hinv_gq;
                        for c in 0..3 {
                            rhs[3 * k + c] -= r[c];
                        }
                    }
                }
            }
            self.ldlt
                .solve_in_place(faer::MatMut::from_column_major_slice_mut(
                    &mut rhs,
                    3 * nf,
                    1,
                ));
            if !rhs.iter().all(|v| v.is_finite()) {
                return Ok(false);
            }
            for (k, &v) in self.free_vertices.iter().enumerate() {
                dx[v] = Vec3::new(rhs[3 * k], rhs[3 * k + 1], rhs[3 * k + 2]);
                x[v] += dx[v];
            }
            for &f in &self.active_faces {
                let s = self.faces.first_corner(f);
                let mut acc = gq[f];
                for (i, &v) in self.faces.face(f).iter().enumerate() {
                    if self.free_index[v] != NOT_FREE {
                        acc += self.corner_m[s + i].transpose() * dx[v];
                    }
                }
                q[f] -= self.face_local[f].hinv * acc;
            }
            let now = self.movable_planarity(x).max;
            let contracted = now <= CHORD_MIN_CONTRACTION * worst;
            // At the last solve's rate, the solves still needed to reach `tol`.
            let needed = if stop_early && now > tol && now < worst {
                (tol / now).ln() / (now / worst).ln()
            } else {
                0.0
            };
            worst = now;
            if !contracted || (solves as f64 + needed > CHORD_MAX_SOLVES as f64) {
                break;
            }
        }
        if !(worst <= tol) {
            return Ok(false);
        }
        for &f in &self.active_faces {
            planes[f] = self.face_local[f].plane_at(self.planes[f].n, q[f]);
        }
        self.planes = planes;
        Ok(true)
    }

    /// Replaces the factorization of the SQP step just taken at `x` by that of the snap
    /// projection's matrix at `x` (closeness of weight `scale` and fairness, no springs, no
    /// multipliers, the snap penalty), keeping the step's plane steps, for
    /// [`Self::project_chord`]. Its matrix is closer to the one of the snap projection
    /// started at a trial point than the step's (no Lagrangian curvature, no per-face
    /// convexification): only the Jacobian is the one at `x`, so the chord converges where
    /// the step's matrix does not (on the 4/6/8 mixed mesh of the tests, for one). Returns
    /// false if the factorization fails.
    pub(super) fn factor_projection_at(&mut self, x: &[Vec3]) -> Result<bool> {
        let saved_lambda = std::mem::take(&mut self.lambda);
        let saved_penalty = self.penalty;
        let saved_dq: Vec<Vector3<f64>> = self.face_local.iter().map(|l| l.dq).collect();
        self.lambda = vec![0.0; saved_lambda.len()];
        self.penalty = self.base_penalty * SNAP_PENALTY_FACTOR;
        self.chord_penalty = self.penalty;
        self.set_projecting(true);
        let nf = self.free_vertices.len();
        let mut rhs = vec![0.0; 3 * nf];
        let linearized = self.linearize(x, x, false, &mut rhs);
        let w = self.current_closeness();
        for v in &mut self.values[self.closeness_offset..self.closeness_offset + 3 * nf] {
            *v = w;
        }
        let factored = linearized.and_then(|_| {
            let matrix = self.pattern.matrix(&self.values)?;
            self.factorizations += 1;
            self.ldlt.factorize(&matrix)
        });
        self.set_projecting(false);
        self.lambda = saved_lambda;
        self.penalty = saved_penalty;
        for (l, dq) in self.face_local.iter_mut().zip(saved_dq) {
            l.dq = dq;
        }
        Ok(factored.is_ok())
    }

    fn project_inner(&mut self, x: &mut [Vec3], tol: f64) -> Result<bool> {
        self.fit_planes(x)?;
        let mut step = vec![Vec3::zeros(); self.num_vertices];
        let mut ok = self.movable_planarity(x).max <= tol;
        for _ in 0..PROJECTION_MAX_ITERATIONS {
            if ok {
                break;
            }
            let anchor = x.to_vec();
            self.lambda.iter_mut().for_each(|l| *l = 0.0);
            if !self.shifted_step(x, &anchor, false, 0.0, &mut step)? {
                break;
            }
            for &v in &self.free_vertices {
                x[v] += step[v];
            }
            let mut planes = self.planes.clone();
            self.trial_planes(1.0, &mut planes);
            self.planes = planes;
            ok = self.movable_planarity(x).max <= tol;
        }
        Ok(ok)
    }

    /// Best-fit planes of all active faces at `x` (normalized coordinates): the centroid
    /// and the eigenvector of the smallest eigenvalue of the scatter matrix. Fails on
    /// zero-area or collinear faces, which have no plane.
    pub(super) fn fit_planes(&mut self, x: &[Vec3]) -> Result<()> {
        for &f in &self.active_faces {
            let face = self.faces.face(f);
            let c = face.iter().map(|&v| x[v]).sum::<Vec3>() / face.len() as f64;
            let mut scatter = Matrix3::zeros();
            for &v in face {
                let d = x[v] - c;
                scatter += d * d.transpose();
            }
            let eig = scatter.symmetric_eigen();
            let mut order = [0usize, 1, 2];
            order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
            let (l1, l2) = (eig.eigenvalues[order[1]], eig.eigenvalues[order[2]]);
            if !(l1 > 1e-28 && l1 > 1e-14 * l2) {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!(
                        "face {f} is degenerate (zero area or collinear vertices); it has no plane"
                    ),
                ));
            }
            let n: Vec3 = eig.eigenvectors.column(order[0]).into();
            self.planes[f] = Plane { n, d: n.dot(&c) };
        }
        Ok(())
    }

    /// Builds the reduced Newton system at (x, planes): per face, the plane unknowns
    /// q = (a, b, e) (normal rotation n ← normalize(n + a t₁ + b t₂), offset e relative to
    /// the face centroid m) are eliminated by a 3×3 Schur complement, leaving a block on the
    /// face's free vertices. Writes the face blocks into `values` and the right-hand side
    /// −∇ (after elimination) into `rhs`. With `newton`, the Hessian includes the constraint
    /// curvature λ_i ∂²c_i with the current multipliers (the Hessian of the Lagrangian, as
    /// in SQP; the exact augmented-Lagrangian Hessian would weight it by λ + ρc, which is
    /// huge and indefinite far from feasibility and equal at a feasible point); without
    /// it, this is Gauss–Newton. The gradient is always the exact one.
    pub(super) fn linearize(
        &mut self,
        x: &[Vec3],
        x0: &[Vec3],
        newton: bool,
        rhs: &mut [f64],
    ) -> Result<()> {
        let rho = self.penalty;
        let mut g = std::mem::take(&mut self.grad);
        self.objective_gradient(x, x0, &mut g);
        self.grad = g;
        let wc = self.current_closeness();
        let g = &mut self.grad;
        for (a, &f) in self.active_faces.iter().enumerate() {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let k = face.len();
            let Plane { n, d } = self.planes[f];
            let (t1, t2) = tangent_basis(n);
            let m = face.iter().map(|&v| x[v]).sum::<Vec3>() / k as f64;
            let e = d - n.dot(&m);
            let mut hqq = Matrix3::zeros();
            let mut gq = Vector3::zeros();
            let (mut curv, mut spread) = (0.0, 0.0);
            for (i, &v) in face.iter().enumerate() {
                let xt = x[v] - m;
                let w = n.dot(&xt);
                let c = w - e;
                let (u, vv) = (t1.dot(&xt), t2.dot(&xt));
                let y = self.lambda[s + i] + rho * c;
                let gi = Vector3::new(u, vv, -1.0);
                hqq += gi * gi.transpose() * rho;
                gq += gi * y;
                curv += self.lambda[s + i] * w;
                spread += u * u + vv * vv;
                self.corner_g[s + i] = gi;
                self.corner_y[s + i] = y;
            }
            // A small proximal term δ on the plane step keeps the 3×3 plane block
            // invertible for any face shape; it changes the path, not the fixed point. It
            // is not small in its effect: tiny as δ = 1e-10 ρ is next to ρG (G = Σ g_i g_iᵀ),
            // the Schur complement below passes it on to the vertices as
            // ρ J_xᵀ J_q (G⁻¹ − (G + δ)⁻¹) J_qᵀ J_x, of the order of the closeness term itself
            // (up to 0.49 against 1 on eight-smoothed-quads.off at the optimality phase's ρ).
            // So the Newton step (`newton`, the Lagrangian curvature) goes without it unless
            // the block needs it or `plane_proximal` asks for it: with it, the SQP steps of
            // the optimality phase came out at 0.42 of the Newton step and converged only
            // linearly, at about 0.58 per iteration. The Gauss–Newton matrices (`newton`
            // false: the retraction's projections, the last level of `al_iteration`) keep
            // it: it stiffens the plane rotations they take. So does
            // the planar space (springs), which stops at a stationarity of 1e-3, where the
            // linear rate costs little: without it YasIsland's bend took 13 SQP iterations
            // instead of 11 (`scripts/compare_shapeop.py --no-shapeop`).
            let proximal = 1e-10 * rho;
            let mut reg = if newton && !self.plane_proximal && self.springs.is_empty() {
                0.0
            } else {
                proximal
            };
            let mut use_curv = newton;
            let hinv = loop {
                let mut h = hqq;
                h[(0, 0)] += reg * spread;
                h[(1, 1)] += reg * spread;
                h[(2, 2)] += reg * k as f64;
                if use_curv {
                    // ∂²c_i/∂a² = ∂²c_i/∂b² = −n·(x_i − m) (the normal moves on a sphere).
                    h[(0, 0)] -= curv;
                    h[(1, 1)] -= curv;
                }
                match h.cholesky() {
                    Some(ch) => break ch.inverse(),
                    None if reg == 0.0 => reg = proximal,
                    None if use_curv => use_curv = false,
                    None => {
                        return Err(Error::Numerical(format!(
                            "planarize: the plane system of face {f} is singular"
                        )));
                    }
                }
            };
            // M_i = ∂²Φ/∂x_i∂q = ρ n g_iᵀ + y_i [t₁ t₂ 0].
            for i in 0..k {
                let gi = self.corner_g[s + i];
                let mut mi = n * gi.transpose() * rho;
                if use_curv {
                    let y = self.lambda[s + i];
                    for r in 0..3 {
                        mi[(r, 0)] += y * t1[r];
                        mi[(r, 1)] += y * t2[r];
                    }
                }
                self.corner_m[s + i] = mi;
            }
            self.face_local[f] = FaceLocal {
                t1,
                t2,
                m,
                e,
                hinv,
                gq,
                dq: Vector3::zeros(),
            };
            // Schur complement blocks S_ij = δ_ij ρ n nᵀ − M_i H⁻¹ M_jᵀ (free vertices only),
            // assembled densely over the face's free vertices.
            let nn = n * n.transpose() * rho;
            let hinv_gq = hinv * gq;
            let local: Vec<usize> = (0..k)
                .filter(|&i| self.free_index[face[i]] != NOT_FREE)
                .collect();
            let kf = local.len();
            let mut block = DMatrix::<f64>::zeros(3 * kf, 3 * kf);
            for (li, &i) in local.iter().enumerate() {
                let vi = face[i];
                let mi_h = self.corner_m[s + i] * hinv;
                g[vi] += n * self.corner_y[s + i] - self.corner_m[s + i] * hinv_gq;
                for (lj, &j) in local.iter().enumerate().take(li + 1) {
                    let mut b = -(mi_h * self.corner_m[s + j].transpose());
                    if i == j {
                        b += nn;
                    }
                    block.fixed_view_mut::<3, 3>(3 * li, 3 * lj).copy_from(&b);
                    if li != lj {
                        block
                            .fixed_view_mut::<3, 3>(3 * lj, 3 * li)
                            .copy_from(&b.transpose());
                    }
                }
            }
            if !self.projecting
                && let Some(Some(h)) = self.face_hessian.get(f)
            {
                for (li, &i) in local.iter().enumerate() {
                    for (lj, &j) in local.iter().enumerate() {
                        let add = h.fixed_view::<3, 3>(3 * i, 3 * j);
                        let mut dst = block.fixed_view_mut::<3, 3>(3 * li, 3 * lj);
                        dst += add;
                    }
                }
            }
            // (A face with no free vertex has an empty block: nothing to project.)
            if self.convexify && use_curv && kf > 0 {
                // Projected Newton: the face's share of the closeness diagonal plus its
                // block, with negative eigenvalues clamped to zero, minus the share again.
                // The sum over faces stays ⪰ 0 (⪰ w_c I with the closeness term), so the
                // step is a descent direction without a global shift; faces whose local
                // Lagrangian Hessian is convex keep their exact curvature. It changes the
                // matrix, not the gradient, so not the fixed point.
                for (li, &i) in local.iter().enumerate() {
                    let share = wc / self.active_valence[face[i]] as f64;
                    for r in 0..3 {
                        block[(3 * li + r, 3 * li + r)] += share;
                    }
                }
                // A Cholesky factorization proves the block positive definite (nothing to
                // clamp) at a fraction of the cost of the eigen decomposition.
                let definite = block.clone().cholesky().is_some();
                let eig = (!definite).then(|| block.clone().symmetric_eigen());
                if let Some(eig) = eig.filter(|e| e.eigenvalues.iter().any(|&l| l < 0.0)) {
                    let clamped = eig.eigenvalues.map(|l| l.max(0.0));
                    block = &eig.eigenvectors
                        * DMatrix::from_diagonal(&clamped)
                        * eig.eigenvectors.transpose();
                }
                for (li, &i) in local.iter().enumerate() {
                    let share = wc / self.active_valence[face[i]] as f64;
                    for r in 0..3 {
                        block[(3 * li + r, 3 * li + r)] -= share;
                    }
                }
            }
            // Values in the order of `new`: for each free i, for each free j ≤ i, the
            // 3×3 block (lower half on the diagonal).
            let mut off = self.face_value_offset[a];
            for li in 0..kf {
                for lj in 0..=li {
                    if li == lj {
                        for r in 0..3 {
                            for c in 0..=r {
                                self.values[off] = block[(3 * li + r, 3 * li + c)];
                                off += 1;
                            }
                        }
                    } else {
                        for r in 0..3 {
                            for c in 0..3 {
                                self.values[off] = block[(3 * li + r, 3 * lj + c)];
                                off += 1;
                            }
                        }
                    }
                }
            }
        }
        for (k, &v) in self.free_vertices.iter().enumerate() {
            rhs[3 * k] = -g[v].x;
            rhs[3 * k + 1] = -g[v].y;
            rhs[3 * k + 2] = -g[v].z;
        }
        Ok(())
    }

    /// Plane steps dq = −H⁻¹ (g_q + Σ_i M_iᵀ Δx_i), and the linearized constraint values
    /// c_i + n·Δx_i + g_i·dq for the multiplier update.
    pub(super) fn back_substitute(&mut self, step: &[Vec3]) {
        let rho = self.penalty;
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let face = self.faces.face(f);
            let n = self.planes[f].n;
            let loc = &mut self.face_local[f];
            let mut acc = loc.gq;
            for (i, &v) in face.iter().enumerate() {
                if self.free_index[v] != NOT_FREE {
                    acc += self.corner_m[s + i].transpose() * step[v];
                }
            }
            let dq = -(loc.hinv * acc);
            loc.dq = dq;
            for (i, &v) in face.iter().enumerate() {
                let c = (self.corner_y[s + i] - self.lambda[s + i]) / rho;
                self.lin_residual[s + i] = c + n.dot(&step[v]) + self.corner_g[s + i].dot(&dq);
            }
        }
    }

    /// Planes after a step of length `alpha` along the last back-substituted plane steps.
    pub(super) fn trial_planes(&self, alpha: f64, out: &mut [Plane]) {
        for &f in &self.active_faces {
            let loc = &self.face_local[f];
            let n = self.planes[f].n;
            let nn = (n + (loc.t1 * loc.dq[0] + loc.t2 * loc.dq[1]) * alpha).normalize();
            out[f] = Plane {
                n: nn,
                d: nn.dot(&loc.m) + loc.e + alpha * loc.dq[2],
            };
        }
    }

    /// Gradient of E (closeness + fairness of the displacement x − x0) at `x`, on every
    /// vertex (fixed ones included; callers read the free ones).
    pub(super) fn objective_gradient(&self, x: &[Vec3], x0: &[Vec3], g: &mut [Vec3]) {
        let o = &self.options;
        g.iter_mut().for_each(|v| *v = Vec3::zeros());
        let wc = self.current_closeness();
        for &v in &self.free_vertices {
            g[v] = (x[v] - x0[v]) * wc;
        }
        if !self.projecting {
            for (&(i, j, w), r) in self.springs.iter().zip(&self.spring_targets) {
                let f = (x[i] - x[j] - r) * w;
                g[i] += f;
                g[j] -= f;
            }
        }
        if o.fairness > 0.0 {
            for (v, nb) in &self.laplacian {
                let w = 1.0 / nb.len() as f64;
                let lv = (x[*v] - x0[*v]) - nb.iter().map(|&u| x[u] - x0[u]).sum::<Vec3>() * w;
                let lv = lv * o.fairness;
                g[*v] += lv;
                for &u in nb {
                    g[u] -= lv * w;
                }
            }
        }
    }

    /// Σ λ_i c_i over the corners of the active faces, c_i = n_f·x_i − d_f with `planes`
    /// (the constraint part of the Lagrangian E + λᵀc).
    pub(super) fn constraint_term(&self, x: &[Vec3], planes: &[Plane], lambda: &[f64]) -> f64 {
        let mut t = 0.0;
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let Plane { n, d } = planes[f];
            for (i, &v) in self.faces.face(f).iter().enumerate() {
                t += lambda[s + i] * (n.dot(&x[v]) - d);
            }
        }
        t
    }

    /// Rounding noise of the Lagrangian E + λᵀc at `x`: the first-order change caused by
    /// rounding every coordinate by its unit roundoff, 16 ε Σ_v |x_v| (|∇E_v| + Σ_i |λ_i|)
    /// (the sum over v's corners). Differences of the merit below it do not show descent.
    pub(super) fn merit_noise(&self, x: &[Vec3], x0: &[Vec3], lambda: &[f64]) -> f64 {
        let mut g = vec![Vec3::zeros(); self.num_vertices];
        self.objective_gradient(x, x0, &mut g);
        let mut weight: Vec<f64> = g.iter().map(|v| v.abs().sum()).collect();
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            for (i, &v) in self.faces.face(f).iter().enumerate() {
                weight[v] += lambda[s + i].abs();
            }
        }
        let sum: f64 = self
            .free_vertices
            .iter()
            .map(|&v| weight[v] * x[v].abs().max())
            .sum();
        16.0 * f64::EPSILON * sum
    }

    /// Augmented-Lagrangian merit E(x) + Σ λ c + ½ ρ Σ c², c_i = n_f·x_i − d_f.
    pub(super) fn merit(&self, x: &[Vec3], x0: &[Vec3], planes: &[Plane]) -> f64 {
        let mut e = self.objective(x, x0);
        for &f in &self.active_faces {
            let s = self.faces.first_corner(f);
            let Plane { n, d } = planes[f];
            for (i, &v) in self.faces.face(f).iter().enumerate() {
                let c = n.dot(&x[v]) - d;
                e += self.lambda[s + i] * c + 0.5 * self.penalty * c * c;
            }
        }
        e
    }
}

/// An orthonormal basis of the plane orthogonal to the unit vector `n`.
pub(super) fn tangent_basis(n: Vec3) -> (Vec3, Vec3) {
    let a = if n.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let t1 = (a - n * n.dot(&a)).normalize();
    (t1, n.cross(&t1))
}

/// ‖K x − b‖ for K stored as its lower triangle (column-compressed).
pub(super) fn residual_norm(
    k: &faer::sparse::SparseColMat<usize, f64>,
    x: &[f64],
    b: &[f64],
) -> f64 {
    let k = k.as_ref();
    let sym = k.symbolic();
    let (ptr, rows, vals) = (sym.col_ptr(), sym.row_idx(), k.val());
    let nnz = sym.col_nnz();
    let mut y: Vec<f64> = b.iter().map(|v| -v).collect();
    for j in 0..x.len() {
        let end = nnz.map_or(ptr[j + 1], |c| ptr[j] + c[j]);
        for p in ptr[j]..end {
            let (i, v) = (rows[p], vals[p]);
            y[i] += v * x[j];
            if i != j {
                y[j] += v * x[i];
            }
        }
    }
    y.iter().map(|v| v * v).sum::<f64>().sqrt()
}
