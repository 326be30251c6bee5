//! Exactly planar mesh generators.
//!
//! Every generator here produces a mesh whose faces are planar *by construction*: the
//! vertices of a face are computed so that, in exact arithmetic, they lie in one plane, and
//! the floating-point construction is arranged so that round-off stays at the level of a
//! few ulps of the coordinates (each vertex is computed exactly once, from precomputed
//! per-row / per-column / per-angle terms). Measured with the paper's planarity
//! ([`crate::quality::face_planarity`]: distance between the diagonal lines over the mean
//! diagonal length, in percent) every face is far below 1e-10 %, even at 10^5..10^6 faces
//! (tests/generate.rs checks 1e-10 % on every generator, `hundred_thousand_faces` at 10^5;
//! at 10^6, `polyaffine generate KIND --faces 1000000 -o m.ply --json` gives at most
//! 1.1e-11 % over the six kinds, polygon-mix being the largest).
//!
//! These are the default meshes for tests, benchmarks and the demo. Each generator comes
//! as a parameter struct with `Default`, a `build()` that returns a [`PolyMesh`] (or
//! [`Error::InvalidSetup`] for bad parameters: zero or negative sizes, NaN, too few
//! segments; never a panic), closed-form `num_faces()` / `num_vertices()`, and
//! `with_target_faces(n)`, which picks the size parameters so that the mesh has at least
//! `n` faces (for benchmarks: a 100k-face mesh is `with_target_faces(100_000)`). The
//! general forms are free functions:
//!
//! | generator | faces | topology |
//! |---|---|---|
//! | [`translational_net`], [`TranslationalParams`] | planar parallelogram quads | disk, χ = 1 |
//! | [`revolution`], [`RevolutionParams`] | planar isosceles trapezoids | annulus, χ = 0, 2 loops |
//! | [`revolution_closed`], [`TorusParams`] | planar trapezoids | closed torus, χ = 0, genus 1 |
//! | [`revolution_with_poles`], [`MixedParams`] | trapezoids + triangle fans | dome (disk) or sphere |
//! | [`PlanarHexParams`] | planar convex hexagons | disk, χ = 1 |
//! | [`PolygonMixParams`] | regular octagons, squares, half-octagon hexagons | disk, χ = 1 |
//!
//! All meshes are connected, manifold, consistently oriented, and have no unused vertices.

mod planar_hex;
mod polygon_mix;
mod revolution;
mod translational;

pub use planar_hex::{ConvexSurface, PlanarHexParams};
pub use polygon_mix::PolygonMixParams;
pub use revolution::{
    MixedParams, RevolutionParams, TorusParams, revolution, revolution_closed,
    revolution_with_poles,
};
pub use translational::{TranslationalParams, translational_net};

use crate::error::{Error, Result};
#[cfg(doc)]
use crate::mesh::PolyMesh;

/// Upper bound on the faces a generator will build. Far above any benchmark (10^5..10^6),
/// it turns an absurd request (a typo'd `--nx`) into an error instead of an allocation
/// failure, which would abort rather than report.
pub const MAX_FACES: usize = 50_000_000;

/// `value` must be finite and > 0.
pub(crate) fn check_positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid_setup(format!(
            "{name} must be a finite number > 0, got {value}"
        )))
    }
}

/// `value` must be finite (any sign).
pub(crate) fn check_finite(name: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid_setup(format!(
            "{name} must be a finite number, got {value}"
        )))
    }
}

/// An integer size parameter must be at least `min`.
pub(crate) fn check_count(name: &str, value: usize, min: usize) -> Result<()> {
    if value >= min {
        Ok(())
    } else {
        Err(Error::invalid_setup(format!(
            "{name} must be at least {min}, got {value}"
        )))
    }
}

/// The product of two size parameters as a face count, refusing overflow and anything
/// above [`MAX_FACES`].
pub(crate) fn checked_faces(counts: &[usize]) -> Result<usize> {
    let mut total: usize = 1;
    for &c in counts {
        total = total.checked_mul(c).ok_or_else(too_many)?;
    }
    if total > MAX_FACES {
        return Err(too_many());
    }
    Ok(total)
}

pub(crate) fn too_many() -> Error {
    Error::invalid_setup(format!(
        "the requested mesh would have more than {MAX_FACES} faces"
    ))
}

/// Smallest n >= 1 with n * n >= target (integer, no floating-point edge cases).
pub(crate) fn ceil_sqrt(target: usize) -> usize {
    let mut n = (target as f64).sqrt() as usize;
    while n.saturating_mul(n) < target {
        n += 1;
    }
    while n > 1 && (n - 1) * (n - 1) >= target {
        n -= 1;
    }
    n.max(1)
}

/// Splits a face-count target into two factors (a, b), a ≈ ratio · b, with a · b >= target
/// and both at least `min`.
pub(crate) fn split_target(target: usize, ratio: f64, min: usize) -> (usize, usize) {
    let target = target.clamp(1, MAX_FACES);
    let b = (((target as f64) / ratio).sqrt().ceil() as usize).max(min);
    let a = target.div_ceil(b).max(min);
    (a, b)
}
