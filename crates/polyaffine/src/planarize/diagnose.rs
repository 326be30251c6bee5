//! A cheap check of how far a mesh is from planar and whether the planarizer accepts it.

use super::*;

/// How far a mesh is from planar, and whether [`Planarizer`] can fix it (cheap: no solve).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// Planarity of the mesh as it is.
    pub planarity: PlanaritySummary,
    /// Faces of degree ≥ 4 above 1e-8 % (the default planarize tolerance).
    pub non_planar_faces: usize,
    /// Whether `planarize` (without fixed vertices) accepts this mesh.
    pub planarizable: bool,
    /// Why not, if it is not.
    pub reason: Option<String>,
}

/// How far `mesh` is from planar and whether `planarize` would accept it.
pub fn diagnose(mesh: &PolyMesh) -> Diagnosis {
    let planarity = PlanaritySummary::of_positions(mesh.faces(), &mesh.positions);
    let mut buf = Vec::new();
    let non_planar_faces = (0..mesh.num_faces())
        .filter(|&f| {
            buf.clear();
            buf.extend(mesh.face_points(f));
            buf.len() >= 4 && polygon_planarity(&buf) > PlanarizeOptions::default().tolerance
        })
        .count();
    let topo = Topology::new(mesh.faces(), mesh.num_vertices());
    let degenerate = mesh.degenerate_faces();
    let reason = if !topo.non_manifold_edges.is_empty() {
        Some(format!(
            "{} non-manifold edge(s)",
            topo.non_manifold_edges.len()
        ))
    } else if let Some(&f) = degenerate.first() {
        Some(format!(
            "{} degenerate face(s) (e.g. face {f}: a repeated vertex or zero area)",
            degenerate.len()
        ))
    } else {
        None
    };
    Diagnosis {
        planarity,
        non_planar_faces,
        planarizable: reason.is_none(),
        reason,
    }
}
