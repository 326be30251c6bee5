//! polyaffine: modelling polyhedral (planar-face) meshes with per-face affine maps, after
//! Vaxman, "Modeling Polyhedral Meshes with Affine Maps" (SGP 2012).
//!
//! Convention throughout: row vectors, as in the paper. A face's affine map sends a rest
//! point p to q = p A_f + t_f, with A_f a 3×3 matrix acting from the right.

// Numerical kernels walk several parallel per-face/per-vertex arrays by index; iterator
// zips over four arrays would hide the maths. `!(x > 0.0)` is used on purpose: it also
// rejects NaN, which `x <= 0.0` would let through.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

pub mod affine;
pub mod baselines;
pub mod deform;
pub mod error;
pub mod generate;
pub mod info;
pub mod interp;
pub mod io;
pub mod linalg;
pub mod mesh;
pub mod planarize;
pub mod quality;
pub mod setup;
pub mod shape_space;

pub use error::{Element, Error, Location, Result};
pub use mesh::{FaceList, PolyMesh, Topology, Vec3};
