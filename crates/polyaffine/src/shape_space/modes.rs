//! The modes: the lowest eigenvectors of H^I off the trivial fields (the dense solver here,
//! the sparse one in [`super::sparse`]), normalized.

use super::dense::{complement, par_for, symmetrize};
use super::hessian::{intrinsic_hessian, split_hessian};
use super::sparse::sparse_modes;
use super::{Basis, Mode, ShapeSpace};
use crate::error::{Error, Result};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par, Side};
use std::time::Instant;

impl ShapeSpace {
    pub(super) fn compute_modes(&mut self) -> Result<()> {
        let t_h = Instant::now();
        let nv = self.rest.num_vertices();
        let nf = self.rest.num_faces();
        let x = self.ambient();
        let h = self.energy().hessian(&x);
        self.report.projected_faces = h.projected_faces;
        let blocks = split_hessian(&h.triplets, 3 * nv, 3 * nf);
        drop(h);
        let want = self.options.modes;
        let (values, vectors, coefficients) = match &self.basis {
            Basis::Dense(e) => {
                let hi = intrinsic_hessian(e.as_ref(), &blocks, nv, nf)?;
                self.report.timings_ms.hessian = t_h.elapsed().as_secs_f64() * 1e3;
                let t_e = Instant::now();
                let k = e.ncols();
                // Trivial fields in basis coordinates: Tc = Ẽᵀ T.
                let t = self.trivial.ncols();
                let mut tc = Mat::<f64>::zeros(3 * k, t);
                for c in 0..3 {
                    let tb = self.trivial.as_ref().subrows(c * nv, nv);
                    matmul(
                        tc.as_mut().subrows_mut(c * k, k),
                        Accum::Replace,
                        e.as_ref().transpose(),
                        tb,
                        1.0,
                        par_for(9 * (nv + nf) * k * k),
                    );
                }
                let (z, nt) = complement(tc.as_ref())?;
                self.report.trivial_modes = nt;
                let mut hz = Mat::<f64>::zeros(z.ncols(), z.ncols());
                let mut tmp = Mat::<f64>::zeros(3 * k, z.ncols());
                matmul(
                    tmp.as_mut(),
                    Accum::Replace,
                    hi.as_ref(),
                    z.as_ref(),
                    1.0,
                    par_for(9 * (nv + nf) * k * k),
                );
                matmul(
                    hz.as_mut(),
                    Accum::Replace,
                    z.as_ref().transpose(),
                    tmp.as_ref(),
                    1.0,
                    par_for(9 * (nv + nf) * k * k),
                );
                let hz = symmetrize(hz);
                if hz.nrows() == 0 {
                    // Nothing but trivial fields: the space has no modes to explore.
                    self.report.timings_ms.eigen = t_e.elapsed().as_secs_f64() * 1e3;
                    self.modes.clear();
                    self.report.eigenvalues.clear();
                    return Ok(());
                }
                let eig = hz
                    .self_adjoint_eigen(Side::Lower)
                    .map_err(|e| Error::Numerical(format!("eigen-decomposition failed: {e:?}")))?;
                let s = eig.S().column_vector();
                let u = eig.U();
                let n = want.min(z.ncols());
                let mut vals = Vec::with_capacity(n);
                let mut vecs = Vec::with_capacity(n);
                let mut coefs = Vec::with_capacity(n);
                for i in 0..n {
                    let mut coef = vec![0.0; 3 * k];
                    for (r, cf) in coef.iter_mut().enumerate() {
                        let mut acc = 0.0;
                        for j in 0..z.ncols() {
                            acc += z[(r, j)] * u[(j, i)];
                        }
                        *cf = acc;
                    }
                    let cm = MatRef::from_column_major_slice(&coef, k, 3);
                    let mut d = Mat::<f64>::zeros(nv, 3);
                    matmul(d.as_mut(), Accum::Replace, e.as_ref(), cm, 1.0, Par::Seq);
                    let mut disp = vec![0.0; 3 * nv];
                    for c in 0..3 {
                        for v in 0..nv {
                            disp[c * nv + v] = d[(v, c)];
                        }
                    }
                    vals.push(s[i]);
                    vecs.push(disp);
                    coefs.push(coef);
                }
                self.report.timings_ms.eigen = t_e.elapsed().as_secs_f64() * 1e3;
                (vals, vecs, coefs)
            }
            Basis::Full | Basis::Implicit => {
                let (vals, vecs, t_hess, nt) = sparse_modes(
                    &blocks,
                    &self.constraints,
                    self.trivial.as_ref(),
                    nv,
                    nf,
                    want,
                )?;
                self.report.trivial_modes = nt;
                self.report.timings_ms.hessian = t_h.elapsed().as_secs_f64() * 1e3 - t_hess.1;
                self.report.timings_ms.eigen = t_hess.1;
                let full = matches!(self.basis, Basis::Full);
                let coefs = vecs
                    .iter()
                    .map(|v| if full { v.clone() } else { Vec::new() })
                    .collect();
                (vals, vecs, coefs)
            }
        };
        // Normalize: largest vertex displacement = 1 (one bbox diagonal), sign fixed so the
        // largest-magnitude coordinate is positive (deterministic output).
        self.modes = values
            .into_iter()
            .zip(vectors)
            .zip(coefficients)
            .map(|((eigenvalue, mut d), mut coef)| {
                let mut best = 0.0f64;
                let mut sign = 1.0;
                let mut maxc = 0.0f64;
                for v in 0..nv {
                    let n = (d[v].powi(2) + d[nv + v].powi(2) + d[2 * nv + v].powi(2)).sqrt();
                    best = best.max(n);
                }
                for &c in &d {
                    if c.abs() > maxc {
                        maxc = c.abs();
                        sign = c.signum();
                    }
                }
                let s = if best > 0.0 { sign / best } else { 1.0 };
                d.iter_mut().for_each(|x| *x *= s);
                coef.iter_mut().for_each(|x| *x *= s);
                Mode {
                    eigenvalue,
                    displacement: d,
                    coefficients: coef,
                }
            })
            .collect();
        self.report.eigenvalues = self.modes.iter().map(|m| m.eigenvalue).collect();
        if let Some(m) = self.modes.iter().position(|m| {
            !m.eigenvalue.is_finite() || m.displacement.iter().any(|d| !d.is_finite())
        }) {
            return Err(Error::Numerical(format!(
                "mode {m} is not finite (the energy may vanish on this mesh, e.g. dirichlet \
                 alone on a mesh without interior edges)"
            )));
        }
        Ok(())
    }
}
