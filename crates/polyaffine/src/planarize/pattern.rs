//! Setup of a [`Planarizer`]: checks, the unknowns, the sparsity pattern and its symbolic
//! factorization (everything that depends only on connectivity and the fixed set).

use super::*;

impl Planarizer {
    /// Precomputes everything that depends only on connectivity and the fixed set: checks,
    /// the sparsity pattern, and the symbolic factorization.
    ///
    /// Errors: non-manifold edges, faces that repeat a vertex, degenerate (zero-area or
    /// collinear) faces in `mesh`'s current positions, invalid options or fixed indices.
    pub fn new(mesh: &PolyMesh, options: &PlanarizeOptions) -> Result<Planarizer> {
        Planarizer::build(mesh, &[], options, Vec::new())
    }

    /// A planarizer whose objective also holds the edge springs `springs` (vertex pair
    /// (i, j) and weight w: ½ w |x_i − x_j − r|², with targets r set by
    /// [`Planarizer::set_spring_targets`], zero until then), and whose constraints also make
    /// each of `extra_polygons` planar (planar curves: a curve's vertices on one plane, the
    /// same bilinear constraint as a face). With springs, the closeness weight may be 0:
    /// the springs' stiffness then sets the scale of the proximal shifts, the penalty and
    /// the retraction (see `scale`). Used by the planar-space deformer
    /// (`deform::planar_space`); the coordinates are the normalized ones of its caller.
    pub(crate) fn with_springs(
        mesh: &PolyMesh,
        extra_polygons: &[Vec<usize>],
        options: &PlanarizeOptions,
        springs: Vec<(usize, usize, f64)>,
    ) -> Result<Planarizer> {
        Planarizer::build(mesh, extra_polygons, options, springs)
    }

    fn build(
        mesh: &PolyMesh,
        extra_polygons: &[Vec<usize>],
        options: &PlanarizeOptions,
        springs: Vec<(usize, usize, f64)>,
    ) -> Result<Planarizer> {
        let o = options;
        if !(o.tolerance.is_finite() && o.tolerance > 0.0) {
            return Err(Error::invalid_setup(format!(
                "planarize: tolerance must be a positive number of percent, got {}",
                o.tolerance
            )));
        }
        let closeness_ok = if springs.is_empty() {
            o.closeness > 0.0
        } else {
            o.closeness >= 0.0
        };
        if !(o.closeness.is_finite() && closeness_ok) {
            return Err(Error::invalid_setup(format!(
                "planarize: closeness weight must be positive and finite, got {}",
                o.closeness
            )));
        }
        if !(o.fairness.is_finite() && o.fairness >= 0.0) {
            return Err(Error::invalid_setup(format!(
                "planarize: fairness weight must be non-negative and finite, got {}",
                o.fairness
            )));
        }
        let nv = mesh.num_vertices();
        let mut faces = mesh.faces().clone();
        let topo = Topology::new(&faces, nv);
        if let Some(&e) = topo.non_manifold_edges.first() {
            let [a, b] = topo.edges[e].vertices;
            return Err(Error::invalid_mesh(
                Element::Edge(a, b),
                format!(
                    "planarize needs a manifold mesh: edge ({a}, {b}) and {} more edges have more \
                 than two faces",
                    topo.non_manifold_edges.len() - 1
                ),
            ));
        }
        for (f, face) in faces.iter().enumerate() {
            if face
                .iter()
                .enumerate()
                .any(|(i, v)| face[i + 1..].contains(v))
            {
                return Err(Error::invalid_mesh(
                    Element::Face(f),
                    format!(
                        "face {f} repeats a vertex ({face:?}); planarize needs simple polygons"
                    ),
                ));
            }
        }
        for (k, p) in extra_polygons.iter().enumerate() {
            if let Some(&v) = p.iter().find(|&&v| v >= nv) {
                return Err(Error::invalid_setup(format!(
                    "planar curve {k}: vertex {v} does not exist (the mesh has {nv} vertices)"
                )));
            }
            if p.iter().enumerate().any(|(i, v)| p[i + 1..].contains(v)) {
                return Err(Error::invalid_setup(format!(
                    "planar curve {k} repeats a vertex ({p:?})"
                )));
            }
            faces.push(p);
        }
        let used = mesh.used_vertices();
        let mut is_fixed = vec![false; nv];
        for &v in &o.fixed {
            if v >= nv {
                return Err(Error::invalid_setup(format!(
                    "planarize: fixed vertex {v} does not exist (the mesh has {nv} vertices)"
                )));
            }
            is_fixed[v] = true;
        }
        let mut free_index = vec![NOT_FREE; nv];
        let mut free_vertices = Vec::new();
        for v in 0..nv {
            if used[v] && !is_fixed[v] {
                free_index[v] = free_vertices.len();
                free_vertices.push(v);
            }
        }
        let active_faces: Vec<usize> = (0..faces.len()).filter(|&f| faces.degree(f) >= 4).collect();
        let frozen_faces: Vec<usize> = active_faces
            .iter()
            .copied()
            .filter(|&f| faces.face(f).iter().all(|&v| free_index[v] == NOT_FREE))
            .collect();

        // Sparsity pattern. The value order produced here is mirrored exactly by `assemble`.
        let n = 3 * free_vertices.len();
        let mut entries: Vec<(usize, usize)> = Vec::new();
        let mut face_value_offset = Vec::with_capacity(active_faces.len());
        for &f in &active_faces {
            face_value_offset.push(entries.len());
            let face = faces.face(f);
            for i in 0..face.len() {
                let a = free_index[face[i]];
                if a == NOT_FREE {
                    continue;
                }
                for &vj in &face[..=i] {
                    let b = free_index[vj];
                    if b == NOT_FREE {
                        continue;
                    }
                    push_block(&mut entries, a, b);
                }
            }
        }
        let closeness_offset = entries.len();
        let mut constant_values = Vec::new();
        for k in 0..free_vertices.len() {
            for r in 0..3 {
                entries.push((3 * k + r, 3 * k + r));
                constant_values.push(o.closeness);
            }
        }
        let mut laplacian = Vec::new();
        if o.fairness > 0.0 {
            let on_boundary = topo.boundary_vertex_mask();
            let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); nv];
            for e in &topo.edges {
                let [a, b] = e.vertices;
                neighbours[a].push(b);
                neighbours[b].push(a);
            }
            // LᵀL restricted to the free unknowns, accumulated per vertex pair.
            let mut ltl: HashMap<(usize, usize), f64> = HashMap::new();
            for v in 0..nv {
                if !used[v] || on_boundary[v] || neighbours[v].is_empty() {
                    continue;
                }
                let w = 1.0 / neighbours[v].len() as f64;
                let row: Vec<(usize, f64)> = std::iter::once((v, 1.0))
                    .chain(neighbours[v].iter().map(|&u| (u, -w)))
                    .collect();
                for &(x, cx) in &row {
                    for &(y, cy) in &row {
                        let (a, b) = (free_index[x], free_index[y]);
                        if a != NOT_FREE && b != NOT_FREE && a >= b {
                            *ltl.entry((a, b)).or_insert(0.0) += cx * cy;
                        }
                    }
                }
                // Each row reads only its own centre's list, so it can be moved out.
                laplacian.push((v, std::mem::take(&mut neighbours[v])));
            }
            let mut pairs: Vec<_> = ltl.into_iter().collect();
            pairs.sort_by_key(|&(k, _)| k);
            for ((a, b), c) in pairs {
                for r in 0..3 {
                    entries.push((3 * a + r, 3 * b + r));
                    constant_values.push(o.fairness * c);
                }
            }
        }
        // Springs: w (e_i − e_j)(e_i − e_j)ᵀ ⊗ I₃ on the free unknowns; its pattern lies in
        // the face blocks (the pairs share a face), the entries are kept apart so the
        // retraction can switch them off (`set_projecting`).
        let spring_offset = closeness_offset + constant_values.len();
        let mut spring_values = Vec::new();
        let mut stiffness = vec![0.0; free_vertices.len()];
        for &(i, j, w) in &springs {
            if i >= nv || j >= nv || !(w.is_finite() && w > 0.0) {
                return Err(Error::invalid_setup(format!(
                    "planarize: invalid spring ({i}, {j}, {w})"
                )));
            }
            let (a, b) = (free_index[i], free_index[j]);
            for (u, other) in [(a, b), (b, a)] {
                if u == NOT_FREE {
                    continue;
                }
                stiffness[u] += w;
                for r in 0..3 {
                    entries.push((3 * u + r, 3 * u + r));
                    spring_values.push(w);
                }
                if other != NOT_FREE && u > other {
                    for r in 0..3 {
                        entries.push((3 * u + r, 3 * other + r));
                        spring_values.push(-w);
                    }
                }
            }
        }
        constant_values.extend_from_slice(&spring_values);
        // The scale of the objective's Hessian: w_c for closeness, else the mean spring
        // stiffness of a free vertex (the diagonal of the spring Laplacian).
        let scale = if springs.is_empty() || o.closeness > 0.0 {
            o.closeness
        } else if stiffness.is_empty() {
            1.0
        } else {
            stiffness.iter().sum::<f64>() / stiffness.len() as f64
        };
        let pattern = SymmetricPattern::new(n, &entries)?;
        let mut ldlt = SparseLdlt::analyze_blocked(&pattern, vec![1; n])?;
        // The matrix is ⪰ w_c I (or the SPD spring Laplacian, every free vertex linked to a
        // fixed one), so a pivot below this can only come from round-off.
        ldlt.set_regularization(1e-9 * scale, scale);
        let penalty = 1e6 * (scale + 16.0 * o.fairness);
        let nc = faces.num_corners();
        let mut active_valence = vec![0u32; nv];
        for &f in &active_faces {
            for &v in faces.face(f) {
                active_valence[v] += 1;
            }
        }
        let multiplier_fit =
            multipliers::MultiplierFit::new(&faces, &active_faces, &free_index, &free_vertices)?;
        let mut values = vec![0.0; entries.len()];
        values[closeness_offset..].copy_from_slice(&constant_values);
        let planarizer = Planarizer {
            num_vertices: nv,
            options: o.clone(),
            free_index,
            free_vertices,
            used,
            planes: vec![Plane::default(); faces.len()],
            face_local: vec![FaceLocal::default(); faces.len()],
            lambda: vec![0.0; nc],
            corner_y: vec![0.0; nc],
            corner_g: vec![Vector3::zeros(); nc],
            corner_m: vec![Matrix3::zeros(); nc],
            lin_residual: vec![0.0; nc],
            grad: vec![Vec3::zeros(); nv],
            faces,
            active_faces,
            frozen_faces,
            face_value_offset,
            closeness_offset,
            values,
            pattern,
            ldlt,
            laplacian,
            base_penalty: penalty,
            penalty,
            factorizations: 0,
            convexify: false,
            plane_proximal: false,
            active_valence,
            spring_targets: vec![Vec3::zeros(); springs.len()],
            springs,
            spring_offset,
            spring_values,
            closeness_weight: o.closeness,
            scale,
            projecting: false,
            face_hessian: Vec::new(),
            chord_penalty: penalty,
            multiplier_fit,
        };
        // Degenerate faces are rejected up front, in the mesh's own positions.
        let (centre, scale) = normalization(&mesh.positions);
        let x: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|p| (p - centre) / scale)
            .collect();
        let mut probe = planarizer;
        probe.fit_planes(&x)?;
        Ok(probe)
    }
}

/// Pattern entries of the 3×3 block between unknown vertices a and b (a's row block ≥ b's
/// in local face order; `SymmetricPattern` mirrors everything into the lower triangle). A
/// diagonal block contributes only its lower half, so no entry is counted twice.
fn push_block(entries: &mut Vec<(usize, usize)>, a: usize, b: usize) {
    if a == b {
        for r in 0..3 {
            for c in 0..=r {
                entries.push((3 * a + r, 3 * a + c));
            }
        }
    } else {
        for r in 0..3 {
            for c in 0..3 {
                entries.push((3 * a + r, 3 * b + c));
            }
        }
    }
}
