//! The trivial fields: the global affine maps of each component (module docs, "Trivial
//! modes").

use super::TrivialFilter;
use super::dense::range_basis;
use crate::error::Result;
use crate::mesh::{PolyMesh, Topology, Vec3};
use faer::Mat;

/// Trivial fields of every connected component (ambient 3|V|, coordinate-major),
/// orthonormalized. Rotations and scale are about the component's centroid.
pub(super) fn trivial_fields(
    mesh: &PolyMesh,
    topo: &Topology,
    filter: TrivialFilter,
) -> Result<Mat<f64>> {
    let nv = mesh.num_vertices();
    let mut comp = vec![usize::MAX; nv];
    for f in 0..mesh.num_faces() {
        for &v in mesh.face(f) {
            comp[v] = topo.face_component[f];
        }
    }
    let mut cols: Vec<Vec<f64>> = Vec::new();
    for k in 0..topo.num_components {
        let verts: Vec<usize> = (0..nv).filter(|&v| comp[v] == k).collect();
        let c = verts.iter().map(|&v| mesh.positions[v]).sum::<Vec3>() / verts.len() as f64;
        let field = |g: &dyn Fn(Vec3) -> Vec3| {
            let mut x = vec![0.0; 3 * nv];
            for &v in &verts {
                let d = g(mesh.positions[v] - c);
                for a in 0..3 {
                    x[a * nv + v] = d[a];
                }
            }
            x
        };
        let unit = |a: usize| {
            let mut e = Vec3::zeros();
            e[a] = 1.0;
            e
        };
        if filter.translations || filter.affine {
            for a in 0..3 {
                cols.push(field(&|_| unit(a)));
            }
        }
        if filter.rotations && !filter.affine {
            for a in 0..3 {
                cols.push(field(&|p| unit(a).cross(&p)));
            }
        }
        if filter.scale && !filter.affine {
            cols.push(field(&|p| p));
        }
        if filter.affine {
            for a in 0..3 {
                for b in 0..3 {
                    cols.push(field(&|p| unit(b) * p[a]));
                }
            }
        }
    }
    let t = Mat::from_fn(3 * nv, cols.len(), |i, j| cols[j][i]);
    range_basis(t.as_ref(), 1e-9)
}
