//! Classical methods the paper compares against (its Fig. 1), implemented for the
//! side-by-side comparison of `polyaffine compare`. Neither keeps faces planar: that is the
//! point of the comparison.
//!
//! - [`vertex_arap`]: vertex-based as-rigid-as-possible editing (Sorkine and Alexa 2007) of
//!   the triangulated mesh: every triangle stays flat, the polygons made of several do not.
//! - [`first_order`]: one step in the tangent space of the planarity constraints linearised
//!   at the rest shape (in the spirit of Yang et al. 2011): planar to first order only.
//!
//! Both read the same [`ResolvedSetup`] as [`crate::deform::Deformer`]: handle vertices go
//! to their targets, vertices outside the ROI stay at rest; planar curves are not used.

pub mod first_order;
pub mod vertex_arap;

use crate::error::{Error, Result};
use crate::mesh::{PolyMesh, Vec3};
use crate::setup::ResolvedSetup;

/// Per vertex: the prescribed position (handle target, or rest outside the ROI), if any.
pub(crate) fn prescribed_positions(
    mesh: &PolyMesh,
    setup: &ResolvedSetup,
) -> Result<Vec<Option<Vec3>>> {
    let nv = mesh.num_vertices();
    if setup.in_roi.len() != nv {
        return Err(Error::invalid_setup(format!(
            "the setup was resolved for {} vertices, the mesh has {nv}",
            setup.in_roi.len()
        )));
    }
    let mut fixed: Vec<Option<Vec3>> = (0..nv)
        .map(|v| (!setup.in_roi[v]).then_some(mesh.positions[v]))
        .collect();
    for h in &setup.handles {
        for (&v, t) in h.vertices.iter().zip(h.targets(&mesh.positions)) {
            fixed[v] = Some(t);
        }
    }
    if fixed.iter().all(Option::is_none) {
        return Err(Error::invalid_setup(
            "the baselines need at least one handle or a vertex outside the ROI",
        ));
    }
    Ok(fixed)
}

/// Fan triangulation of every face from its first corner (the polygons of polyhedral
/// meshes are convex or nearly so).
pub fn triangulate(mesh: &PolyMesh) -> Vec<[usize; 3]> {
    let mut tris = Vec::with_capacity(mesh.faces().num_corners());
    for face in mesh.faces().iter() {
        for k in 1..face.len().saturating_sub(1) {
            tris.push([face[0], face[k], face[k + 1]]);
        }
    }
    tris
}

/// Index of every free vertex among the free ones (`None` for prescribed vertices).
pub(crate) fn free_index(fixed: &[Option<Vec3>]) -> (Vec<Option<usize>>, usize) {
    let mut n = 0;
    let index = fixed
        .iter()
        .map(|f| {
            f.is_none().then(|| {
                n += 1;
                n - 1
            })
        })
        .collect();
    (index, n)
}
