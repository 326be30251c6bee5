//! polyaffine: modelling polyhedral (planar-face) meshes with per-face affine maps, after
//! Vaxman, "Modeling Polyhedral Meshes with Affine Maps" (SGP 2012).
//!
//! Convention throughout: row vectors, as in the paper. A face's affine map sends a rest
//! point p to q = p A_f + t_f, with A_f a 3×3 matrix acting from the right.
//!
//! # Quick start
//!
//! Generate an exactly planar quad vase, hold its bottom ring, lift its top ring, and check
//! that every face stays planar; then drag the top ring with per-handle transforms, as an
//! editor would (factored once, warm-started, no refactorization):
//!
//! ```
//! use polyaffine::deform::{DeformOptions, Deformer, Energy};
//! use polyaffine::generate::RevolutionParams;
//! use polyaffine::setup::{HandleTransform, Setup};
//! use polyaffine::{Topology, Vec3};
//!
//! # fn main() -> polyaffine::Result<()> {
//! let vase = RevolutionParams::default().build()?;
//! let topo = Topology::new(vase.faces(), vase.num_vertices());
//! // Boundary loops are numbered as `polyaffine info` lists them: 0 is the bottom ring.
//! let setup = Setup::from_json(
//!     r#"{"handles": [{"boundary_loop": 0},
//!                     {"boundary_loop": 1, "translate": [0, 0, 0.5]}]}"#,
//! )?
//! .resolve(&vase, &topo)?;
//! let options = DeformOptions { energy: Energy::Asap, ..Default::default() };
//! let mut deformer = Deformer::new(&vase, &setup, &options)?;
//!
//! let solution = deformer.solve_current()?; // the setup's targets
//! assert!(solution.report.output_planarity.max < 1e-8); // percent
//! let lifted = vase.with_positions(solution.positions)?;
//! assert_eq!(lifted.num_faces(), vase.num_faces());
//!
//! // Interactive use: move one handle group, solve again.
//! for k in 1..=3 {
//!     let mut lift = HandleTransform::identity(Vec3::zeros());
//!     lift.translation = Vec3::new(0.0, 0.0, 0.2 * k as f64);
//!     deformer.set_handle_transform(1, &lift)?;
//!     let step = deformer.solve_current()?;
//!     assert!(step.report.max_handle_error < 1e-9);
//! }
//! # Ok(())
//! # }
//! ```
//!
//! Files: [`io::read_mesh`] reads OBJ, OFF and PLY (by extension) and [`io::write_mesh`]
//! writes them atomically. [`setup::Setup::load`] reads a setup file.
//!
//! # Modules
//!
//! - [`mesh`]: [`PolyMesh`] (positions and faces of any degree) and [`Topology`]; repairs.
//! - [`io`]: reading and writing meshes; [`info`]: the `polyaffine info` summary;
//!   [`quality`]: the paper's planarity and other measures.
//! - [`setup`]: deformation setups (region of interest, handles, planar curves).
//! - [`deform`]: handle-driven ARAP/ASAP editing ([`deform::Deformer`], paper §3).
//! - [`planarize`]: making any polygon mesh exactly planar ([`planarize::Planarizer`]).
//! - [`interp`]: interpolation, extrapolation and blending ([`interp::Interpolator`], §4).
//! - [`shape_space`]: modes and navigation ([`shape_space::ShapeSpace`], §5).
//! - [`generate`]: exactly planar meshes; [`baselines`]: the comparison methods of Fig. 1.
//! - [`affine`]: the per-face map operators and compatibility rows (eq. 2, App. B) that
//!   the solvers share; public for analysis and tests, not needed for editing. So are the
//!   building blocks [`deform::local`], [`deform::weights`], [`shape_space::energy`] and
//!   [`shape_space::null_space`]. The sparse factorization wrapper is private; only its
//!   counters are public ([`factorization_counts`]), to check that solves reuse the
//!   analysis and factor of `new`.
//!
//! # Errors
//!
//! Every fallible call returns [`Result`] with the one [`Error`] type. Its variants say what
//! kind of problem it is, and their fields say where:
//!
//! ```
//! use polyaffine::{Element, Error, PolyMesh, Vec3};
//!
//! let points = vec![Vec3::zeros(), Vec3::x(), Vec3::y()];
//! match PolyMesh::from_faces(points, &[vec![0, 1]]) {
//!     Err(Error::InvalidMesh { element: Element::Face(f), message }) => {
//!         assert_eq!(f, 0);
//!         assert_eq!(message, "face 0 has 2 vertices; a face needs at least 3");
//!     }
//!     other => panic!("unexpected: {other:?}"),
//! }
//! ```

// Numerical kernels walk several parallel per-face/per-vertex arrays by index; iterator
// zips over four arrays would hide the maths. `!(x > 0.0)` is used on purpose: it also
// rejects NaN, which `x <= 0.0` would let through.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
#![warn(missing_docs)]

pub mod affine;
pub mod baselines;
pub mod deform;
pub mod error;
pub mod generate;
pub mod info;
pub mod interp;
pub mod io;
// The sparse LDLᵀ wrapper is an implementation detail of the solvers, not API.
pub(crate) mod linalg;
pub mod mesh;
pub mod planarize;
pub mod quality;
pub mod setup;
pub mod shape_space;

pub use error::{Element, Error, Location, Result};
pub use linalg::{
    FactorizationCounts, FillOrdering, FillOrderingPolicy, factorization_counts,
    fill_ordering_policy, set_fill_ordering_policy,
};
pub use mesh::{FaceList, PolyMesh, Topology, Vec3};
