//! Editing setups: region of interest (ROI), handles, planar curves. Parsed from the JSON
//! format of `polyaffine deform --setup` (also used by `planarize --fixed`) and resolved
//! against a mesh into vertex sets and target positions.
//!
//! ```json
//! { "roi": "all" | {"vertices":[...]} | {"box":{"min":[x,y,z],"max":[x,y,z]}},
//!   "handles": [ { "vertices":[...] | "box":{...} | "boundary_loop":k | "nearest":[[x,y,z],...]
//!                  | "plane":{"normal":[x,y,z],"point":[x,y,z],"side":"above"|"below"},
//!                  "translate":[x,y,z], "rotate":{"axis":[x,y,z],"degrees":a,"center":[x,y,z]},
//!                  "scale":s, "positions":[[x,y,z],...] } ],
//!   "planar_curves": [ { "vertices":[...] | "boundary_loop":k, "closed":bool,
//!                        "plane":{"normal":[...],"point":[...]} } ],
//!   "relative": true }
//! ```
//! With `"relative": true`, selector positions (box corners, `nearest` points, a selector
//! plane's `point`) are fractions (0–1 per axis) of the mesh's bounding box; everything else
//! (a selector plane's normal, translations, rotation centres, `positions`, planar-curve
//! planes) stays in mesh units. The ROI takes the same selectors as a handle. A handle transform applies scale, then rotation, then translation, about a centre that
//! defaults to the group's centroid. Boundary loops are numbered as `Topology` (and `info`)
//! orders them.

use crate::error::{Error, Result};
use crate::mesh::{PolyMesh, Topology, Vec3};
use crate::quality::bounding_box;
use nalgebra::{Rotation3, Unit};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A deformation setup as written in JSON (`deform --setup`): region of interest, handles,
/// planar curves. [`Setup::resolve`] turns it into vertex sets for one mesh.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Setup {
    /// The vertices free to move (default: every used vertex).
    #[serde(default)]
    pub roi: RoiSpec,
    /// Handle groups, each with a selector and a transform or explicit positions.
    #[serde(default)]
    pub handles: Vec<HandleSpec>,
    /// Vertex polylines kept planar (paper §3.4).
    #[serde(default)]
    pub planar_curves: Vec<CurveSpec>,
    /// Selector positions (box corners, `nearest` points, a selector plane's point) are
    /// fractions of the mesh's bounding box per axis.
    #[serde(default)]
    pub relative: bool,
}

/// The region of interest: `"all"` or one selector.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum RoiSpec {
    /// Every vertex a face uses.
    #[default]
    #[serde(with = "all_tag")]
    All,
    /// The vertices one selector picks.
    Select(Selection),
}

mod all_tag {
    use serde::{Deserialize, Deserializer, Serializer, de::Error};
    pub fn serialize<S: Serializer>(s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str("all")
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<(), D::Error> {
        let s = String::deserialize(d)?;
        if s == "all" {
            Ok(())
        } else {
            Err(D::Error::custom(format!("expected \"all\", found \"{s}\"")))
        }
    }
}

/// Exactly one of the selectors must be given.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Selection {
    /// `"vertices": [i, …]`: 0-based vertex indices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<usize>>,
    /// `"box": {"min", "max"}`: the vertices inside (boundary included).
    #[serde(default, rename = "box", skip_serializing_if = "Option::is_none")]
    pub bbox: Option<BoxSpec>,
    /// `"boundary_loop": k`: the vertices of boundary loop k, as `info` numbers them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary_loop: Option<usize>,
    /// The used vertex closest to each point (ties: the lowest index); a vertex picked by
    /// two points is selected once.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nearest: Option<Vec<[f64; 3]>>,
    /// The used vertices on one side of a plane (on the plane counts for both sides).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plane: Option<PlaneSelect>,
}

/// `"plane": {"normal": [x,y,z], "point": [x,y,z], "side": "above"|"below"}`: "above" is
/// the side the normal points to.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PlaneSelect {
    /// Plane normal (any length but zero).
    pub normal: [f64; 3],
    /// A point on the plane.
    pub point: [f64; 3],
    /// Which side to select.
    pub side: PlaneSide,
}

/// A side of a selector plane.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PlaneSide {
    /// Where the normal points (the plane included).
    Above,
    /// Against the normal (the plane included).
    Below,
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Smallest corner.
    pub min: [f64; 3],
    /// Largest corner.
    pub max: [f64; 3],
}

/// `"rotate"`: a rotation of a handle.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RotateSpec {
    /// Rotation axis (any length but zero).
    pub axis: [f64; 3],
    /// Angle in degrees (right-handed about `axis`).
    pub degrees: f64,
    /// Centre of the rotation (default: the handle's centroid), mesh units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<[f64; 3]>,
}

/// One handle as written in JSON: exactly one selector, and a transform or `positions`
/// (neither: the handle holds its vertices).
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HandleSpec {
    /// The selector (its keys sit in the handle object itself).
    #[serde(flatten)]
    pub select: Selection,
    /// `"translate": [x, y, z]`, mesh units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<[f64; 3]>,
    /// `"rotate"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<RotateSpec>,
    /// `"scale": s`, uniform, s > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// `"positions"`: one target per handle vertex, in ascending vertex order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub positions: Option<Vec<[f64; 3]>>,
}

/// A plane for a planar curve, mesh units.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// Plane normal (any length but zero).
    pub normal: [f64; 3],
    /// A point on the plane.
    pub point: [f64; 3],
}

/// One planar curve as written in JSON.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// `"vertices": [i, …]`: the polyline (give this or `boundary_loop`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<usize>>,
    /// `"boundary_loop": k`: the loop as the polyline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary_loop: Option<usize>,
    /// Whether the last vertex joins the first (default: false for `vertices`, true for a
    /// loop).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed: Option<bool>,
    /// Put the curve in this plane (default: a free plane).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plane: Option<PlaneSpec>,
}

/// A rigid-plus-scale transform of a handle group: q = c + R (s (p − c)) + t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandleTransform {
    /// Centre of scaling and rotation.
    pub center: Vec3,
    /// Uniform scale s.
    pub scale: f64,
    /// Rotation R.
    pub rotation: Rotation3<f64>,
    /// Translation t.
    pub translation: Vec3,
}

impl HandleTransform {
    /// The transform that leaves every point where it is.
    pub fn identity(center: Vec3) -> Self {
        HandleTransform {
            center,
            scale: 1.0,
            rotation: Rotation3::identity(),
            translation: Vec3::zeros(),
        }
    }
    /// The image of `p`.
    pub fn apply(&self, p: Vec3) -> Vec3 {
        self.center + self.rotation * ((p - self.center) * self.scale) + self.translation
    }
}

/// Where a handle's vertices go.
#[derive(Debug, Clone, PartialEq)]
pub enum HandleMotion {
    /// Every vertex moves by the transform of its rest position.
    Transform(HandleTransform),
    /// One target per vertex, in the handle's vertex order.
    Positions(Vec<Vec3>),
}

/// A resolved handle: its vertices and where they go.
#[derive(Debug, Clone, PartialEq)]
pub struct Handle {
    /// Vertex indices, ascending.
    pub vertices: Vec<usize>,
    /// Where they go.
    pub motion: HandleMotion,
}

impl Handle {
    /// Target positions of this handle's vertices, given the rest positions.
    pub fn targets(&self, rest: &[Vec3]) -> Vec<Vec3> {
        match &self.motion {
            HandleMotion::Transform(t) => self.vertices.iter().map(|&v| t.apply(rest[v])).collect(),
            HandleMotion::Positions(p) => p.clone(),
        }
    }
}

/// A vertex polyline to keep planar (paper §3.4): in a given plane, or in a free plane that
/// gets its own affine map.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarCurve {
    /// The polyline's vertices, in order.
    pub vertices: Vec<usize>,
    /// Whether the last vertex joins the first.
    pub closed: bool,
    /// (unit normal, point) of a prescribed plane.
    pub plane: Option<(Vec3, Vec3)>,
}

/// A setup resolved against one mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedSetup {
    /// Per vertex: inside the region of interest (free to move unless a handle holds it).
    pub in_roi: Vec<bool>,
    /// Handles in setup order.
    pub handles: Vec<Handle>,
    /// Planar curves in setup order.
    pub planar_curves: Vec<PlanarCurve>,
}

impl Setup {
    /// Reads a setup file; parse errors name the file and line.
    pub fn load(path: &Path) -> Result<Setup> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Setup::from_json(&text).map_err(|e| match e {
            Error::Parse {
                location, message, ..
            } => Error::parse(path, location, message),
            other => other,
        })
    }

    /// Parses setup JSON; parse errors name the line (the file as `<setup>`).
    pub fn from_json(text: &str) -> Result<Setup> {
        serde_json::from_str(text).map_err(|e| {
            Error::parse(
                Path::new("<setup>"),
                crate::error::Location::Line(e.line()),
                // The location is the error's own line: say it once, with the column.
                format!(
                    "invalid setup JSON: {} (column {})",
                    e.to_string().trim_end_matches(&format!(
                        " at line {} column {}",
                        e.line(),
                        e.column()
                    )),
                    e.column()
                ),
            )
        })
    }

    /// Resolves selections to vertex sets and checks the setup against `mesh`.
    pub fn resolve(&self, mesh: &PolyMesh, topo: &Topology) -> Result<ResolvedSetup> {
        let nv = mesh.num_vertices();
        let used = mesh.used_vertices();
        let bbox = bounding_box(&mesh.positions);
        let in_roi = match &self.roi {
            RoiSpec::All => used.clone(),
            RoiSpec::Select(sel) => {
                let mut flags = vec![false; nv];
                for v in self.select(sel, mesh, topo, bbox, "roi")? {
                    flags[v] = true;
                }
                flags
            }
        };
        if !in_roi.iter().any(|&b| b) {
            return Err(Error::invalid_setup_key(
                "roi",
                "the region of interest is empty",
            ));
        }
        let mut owner = vec![usize::MAX; nv];
        let mut handles = Vec::with_capacity(self.handles.len());
        for (k, h) in self.handles.iter().enumerate() {
            let what = format!("handle {k}");
            let vertices = self.select(&h.select, mesh, topo, bbox, &what)?;
            if vertices.is_empty() {
                return Err(Error::invalid_setup_key(
                    key(&what),
                    format!("{what} selects no vertices"),
                ));
            }
            for &v in &vertices {
                if !in_roi[v] {
                    return Err(Error::invalid_setup_key(
                        key(&what),
                        format!("{what}: vertex {v} is outside the region of interest"),
                    ));
                }
                if owner[v] != usize::MAX {
                    return Err(Error::invalid_setup_key(
                        key(&what),
                        format!("{what}: vertex {v} already belongs to handle {}", owner[v]),
                    ));
                }
                owner[v] = k;
            }
            let motion = if let Some(pos) = &h.positions {
                if h.translate.is_some() || h.rotate.is_some() || h.scale.is_some() {
                    return Err(Error::invalid_setup_key(
                        key(&what),
                        format!("{what}: give either \"positions\" or a transform, not both"),
                    ));
                }
                if pos.len() != vertices.len() {
                    return Err(Error::invalid_setup_key(
                        format!("{}.positions", key(&what)),
                        format!(
                            "{what}: {} positions for {} vertices",
                            pos.len(),
                            vertices.len()
                        ),
                    ));
                }
                let pos: Vec<Vec3> = pos.iter().map(|p| Vec3::from(*p)).collect();
                check_finite(
                    &what,
                    "positions",
                    pos.iter().flat_map(|p| p.iter().copied()),
                )?;
                HandleMotion::Positions(pos)
            } else {
                let centroid = vertices.iter().map(|&v| mesh.positions[v]).sum::<Vec3>()
                    / vertices.len() as f64;
                let mut t = HandleTransform::identity(centroid);
                if let Some(s) = h.scale {
                    if !(s.is_finite() && s > 0.0) {
                        return Err(Error::invalid_setup_key(
                            format!("{}.scale", key(&what)),
                            format!("{what}: scale must be a positive finite number, got {s}"),
                        ));
                    }
                    t.scale = s;
                }
                if let Some(r) = &h.rotate {
                    check_finite(&what, "rotate", r.axis.iter().copied().chain([r.degrees]))?;
                    let axis = Vec3::from(r.axis);
                    if axis.norm() == 0.0 {
                        return Err(Error::invalid_setup_key(
                            format!("{}.rotate.axis", key(&what)),
                            format!("{what}: rotation axis is zero"),
                        ));
                    }
                    t.rotation = Rotation3::from_axis_angle(
                        &Unit::new_normalize(axis),
                        r.degrees.to_radians(),
                    );
                    if let Some(c) = r.center {
                        check_finite(&what, "center", c.iter().copied())?;
                        t.center = Vec3::from(c);
                    }
                }
                if let Some(tr) = h.translate {
                    check_finite(&what, "translate", tr.iter().copied())?;
                    t.translation = Vec3::from(tr);
                }
                HandleMotion::Transform(t)
            };
            handles.push(Handle { vertices, motion });
        }
        let mut planar_curves = Vec::with_capacity(self.planar_curves.len());
        for (k, c) in self.planar_curves.iter().enumerate() {
            let what = format!("planar curve {k}");
            let (vertices, closed) = match (&c.vertices, c.boundary_loop) {
                (Some(vs), None) => {
                    for &v in vs {
                        check_vertex(&what, v, nv)?;
                    }
                    (vs.clone(), c.closed.unwrap_or(false))
                }
                (None, Some(l)) => (
                    boundary_loop(topo, l, &what)?.to_vec(),
                    c.closed.unwrap_or(true),
                ),
                _ => {
                    return Err(Error::invalid_setup_key(
                        key(&what),
                        format!("{what}: give exactly one of \"vertices\" or \"boundary_loop\""),
                    ));
                }
            };
            if vertices.len() < 3 {
                return Err(Error::invalid_setup_key(
                    key(&what),
                    format!(
                        "{what}: a planar curve needs at least 3 vertices, got {}",
                        vertices.len()
                    ),
                ));
            }
            let plane = match &c.plane {
                None => None,
                Some(p) => {
                    check_finite(&what, "plane", p.normal.iter().chain(&p.point).copied())?;
                    let n = Vec3::from(p.normal);
                    if n.norm() == 0.0 {
                        return Err(Error::invalid_setup_key(
                            format!("{}.plane.normal", key(&what)),
                            format!("{what}: plane normal is zero"),
                        ));
                    }
                    Some((n.normalize(), Vec3::from(p.point)))
                }
            };
            planar_curves.push(PlanarCurve {
                vertices,
                closed,
                plane,
            });
        }
        // Inputs within range can still combine to an overflow (a huge centre or scale):
        // the targets must be usable coordinates too.
        for (k, h) in handles.iter().enumerate() {
            let targets = h.targets(&mesh.positions);
            if let Some((v, problem)) = h.vertices.iter().zip(&targets).find_map(|(&v, p)| {
                p.iter()
                    .find_map(|&c| crate::mesh::coordinate_problem(c))
                    .map(|m| (v, m))
            }) {
                return Err(Error::invalid_setup_key(
                    format!("handles[{k}]"),
                    format!("handle {k}: the target of vertex {v} has {problem}"),
                ));
            }
        }
        Ok(ResolvedSetup {
            in_roi,
            handles,
            planar_curves,
        })
    }

    fn select(
        &self,
        sel: &Selection,
        mesh: &PolyMesh,
        topo: &Topology,
        bbox: (Vec3, Vec3),
        what: &str,
    ) -> Result<Vec<usize>> {
        let nv = mesh.num_vertices();
        let given = sel.vertices.is_some() as u8
            + sel.bbox.is_some() as u8
            + sel.boundary_loop.is_some() as u8
            + sel.nearest.is_some() as u8
            + sel.plane.is_some() as u8;
        if given != 1 {
            return Err(Error::invalid_setup_key(
                key(what),
                format!(
                    "{what}: give exactly one of \"vertices\", \"box\", \"boundary_loop\", \"nearest\" or \"plane\""
                ),
            ));
        }
        if let Some(vs) = &sel.vertices {
            let mut out = vs.clone();
            for &v in &out {
                check_vertex(what, v, nv)?;
            }
            out.sort_unstable();
            out.dedup();
            return Ok(out);
        }
        if let Some(l) = sel.boundary_loop {
            let mut out = boundary_loop(topo, l, what)?.to_vec();
            out.sort_unstable();
            return Ok(out);
        }
        // Selector positions (box corners, nearest points, the plane's point) are fractions
        // of the bounding box under "relative": true; directions (the plane's normal) are not.
        let to_mesh = |p: [f64; 3]| {
            let p = Vec3::from(p);
            if self.relative {
                bbox.0 + p.component_mul(&(bbox.1 - bbox.0))
            } else {
                p
            }
        };
        let used = mesh.used_vertices();
        if let Some(points) = &sel.nearest {
            if points.is_empty() {
                return Err(Error::invalid_setup_key(
                    format!("{}.nearest", key(what)),
                    format!("{what}: \"nearest\" needs at least one point"),
                ));
            }
            check_finite(what, "nearest", points.iter().flatten().copied())?;
            let mut out = Vec::with_capacity(points.len());
            for &p in points {
                let p = to_mesh(p);
                let closest = (0..nv)
                    .filter(|&v| used[v])
                    .min_by(|&a, &b| {
                        let (da, db) = (
                            (mesh.positions[a] - p).norm_squared(),
                            (mesh.positions[b] - p).norm_squared(),
                        );
                        da.total_cmp(&db).then(a.cmp(&b))
                    })
                    .ok_or_else(|| {
                        Error::invalid_setup_key(
                            format!("{}.nearest", key(what)),
                            format!("{what}: the mesh has no used vertices"),
                        )
                    })?;
                out.push(closest);
            }
            out.sort_unstable();
            out.dedup();
            return Ok(out);
        }
        let slack = 1e-12 * (bbox.1 - bbox.0).norm();
        if let Some(pl) = &sel.plane {
            check_finite(what, "plane", pl.normal.iter().chain(&pl.point).copied())?;
            let n = Vec3::from(pl.normal);
            if n.norm() == 0.0 {
                return Err(Error::invalid_setup_key(
                    format!("{}.plane.normal", key(what)),
                    format!("{what}: \"plane\" normal is zero"),
                ));
            }
            let (n, origin) = (n.normalize(), to_mesh(pl.point));
            let sign = match pl.side {
                PlaneSide::Above => 1.0,
                PlaneSide::Below => -1.0,
            };
            return Ok((0..nv)
                .filter(|&v| used[v] && sign * (mesh.positions[v] - origin).dot(&n) >= -slack)
                .collect());
        }
        let b = sel.bbox.expect("one selector");
        check_finite(what, "box", b.min.iter().chain(&b.max).copied())?;
        let (lo, hi) = (to_mesh(b.min), to_mesh(b.max));
        // The slack (above) lets relative boxes with corners at 0 or 1 include the extreme
        // vertices despite round-off.
        Ok((0..nv)
            .filter(|&v| {
                let p = mesh.positions[v];
                used[v] && (0..3).all(|i| p[i] >= lo[i] - slack && p[i] <= hi[i] + slack)
            })
            .collect())
    }
}

impl ResolvedSetup {
    /// Target positions of all handle vertices, handle by handle, given rest positions.
    pub fn handle_targets(&self, rest: &[Vec3]) -> Vec<Vec<Vec3>> {
        self.handles.iter().map(|h| h.targets(rest)).collect()
    }

    /// Vertices that may not move freely: every handle vertex and every vertex outside the
    /// ROI. Returned sorted.
    pub fn constrained_vertices(&self) -> Vec<usize> {
        let mut held = vec![false; self.in_roi.len()];
        for h in &self.handles {
            for &v in &h.vertices {
                held[v] = true;
            }
        }
        (0..self.in_roi.len())
            .filter(|&v| held[v] || !self.in_roi[v])
            .collect()
    }

    /// The vertices to hold fixed when planarizing with this setup
    /// ([`Self::constrained_vertices`]) and where they go: handle vertices to their targets
    /// (where they are for an untransformed handle), vertices outside the ROI where they are.
    pub fn fixed_targets(&self, rest: &[Vec3]) -> (Vec<usize>, Vec<Vec3>) {
        let fixed = self.constrained_vertices();
        let mut target: Vec<Vec3> = rest.to_vec();
        for (h, t) in self.handles.iter().zip(self.handle_targets(rest)) {
            for (&v, p) in h.vertices.iter().zip(t) {
                target[v] = p;
            }
        }
        let targets = fixed.iter().map(|&v| target[v]).collect();
        (fixed, targets)
    }
}

/// The setup key an error message's subject ("roi", "handle 2", "planar curve 0") is about,
/// as a path into the JSON ("roi", "handles[2]", "planar_curves[0]"), for
/// [`Error::InvalidSetup`]'s `key`.
fn key(what: &str) -> String {
    if let Some(k) = what.strip_prefix("handle ") {
        format!("handles[{k}]")
    } else if let Some(k) = what.strip_prefix("planar curve ") {
        format!("planar_curves[{k}]")
    } else {
        what.to_string()
    }
}

fn check_vertex(what: &str, v: usize, nv: usize) -> Result<()> {
    if v >= nv {
        return Err(Error::invalid_setup_key(
            format!("{}.vertices", key(what)),
            format!("{what}: vertex {v} does not exist (the mesh has {nv} vertices)"),
        ));
    }
    Ok(())
}

/// Every number of a setup must be finite and at most [`crate::mesh::MAX_COORDINATE`] in
/// magnitude (beyond that, positions computed from it would overflow).
fn check_finite(what: &str, field: &str, values: impl IntoIterator<Item = f64>) -> Result<()> {
    if let Some(problem) = values.into_iter().find_map(crate::mesh::coordinate_problem) {
        return Err(Error::invalid_setup_key(
            format!("{}.{field}", key(what)),
            format!("{what}: \"{field}\" contains {problem}"),
        ));
    }
    Ok(())
}

fn boundary_loop<'a>(topo: &'a Topology, l: usize, what: &str) -> Result<&'a [usize]> {
    topo.boundary_loops
        .get(l)
        .map(|v| v.as_slice())
        .ok_or_else(|| {
            Error::invalid_setup_key(
                format!("{}.boundary_loop", key(what)),
                format!(
                    "{what}: boundary loop {l} does not exist (the mesh has {})",
                    topo.boundary_loops.len()
                ),
            )
        })
}

impl Setup {
    /// The benchmark setup used throughout the README: along the longest bounding-box
    /// axis, the 10 % slab at one end is held and the 10 % slab at the other end is rotated
    /// by `degrees` about the middle-length axis (through the slab's centroid), i.e. the
    /// mesh is bent.
    pub fn slab_bend(mesh: &PolyMesh, degrees: f64) -> Setup {
        let (lo, hi) = bounding_box(&mesh.positions);
        let ext = hi - lo;
        let mut axes = [0usize, 1, 2];
        axes.sort_by(|&a, &b| ext[b].total_cmp(&ext[a]));
        let (long, mid) = (axes[0], axes[1]);
        let slab = |from: f64, to: f64| {
            let mut min = [0.0; 3];
            let mut max = [1.0; 3];
            min[long] = from;
            max[long] = to;
            Selection {
                bbox: Some(BoxSpec { min, max }),
                ..Default::default()
            }
        };
        let mut axis = [0.0; 3];
        axis[mid] = 1.0;
        Setup {
            roi: RoiSpec::All,
            handles: vec![
                HandleSpec {
                    select: slab(0.0, 0.1),
                    ..Default::default()
                },
                HandleSpec {
                    select: slab(0.9, 1.0),
                    rotate: Some(RotateSpec {
                        axis,
                        degrees,
                        center: None,
                    }),
                    ..Default::default()
                },
            ],
            planar_curves: Vec::new(),
            relative: true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_documented_format() {
        let s = Setup::from_json(
            r#"{"roi":"all","relative":true,
                "handles":[{"box":{"min":[0,0,0],"max":[0.1,1,1]}},
                           {"vertices":[3,4],"rotate":{"axis":[0,0,1],"degrees":90},"scale":2,"translate":[1,0,0]}],
                "planar_curves":[{"boundary_loop":0,"plane":{"normal":[0,0,1],"point":[0,0,0]}}]}"#,
        )
        .unwrap();
        assert_eq!(s.roi, RoiSpec::All);
        assert_eq!(s.handles.len(), 2);
        assert_eq!(s.handles[1].scale, Some(2.0));
        let s2 = Setup::from_json(r#"{"roi":{"vertices":[1,2]}}"#).unwrap();
        assert!(matches!(
            s2.roi,
            RoiSpec::Select(Selection {
                vertices: Some(_),
                ..
            })
        ));
        assert!(Setup::from_json(r#"{"roi":"none"}"#).is_err());
        assert!(Setup::from_json(r#"{"handles":[{"vertices":[1],"bogus":1}]}"#).is_err());
    }

    #[test]
    fn transform_is_scale_then_rotate_then_translate_about_centre() {
        let t = HandleTransform {
            center: Vec3::new(1.0, 0.0, 0.0),
            scale: 2.0,
            rotation: Rotation3::from_axis_angle(&Vec3::z_axis(), std::f64::consts::FRAC_PI_2),
            translation: Vec3::new(0.0, 0.0, 5.0),
        };
        let q = t.apply(Vec3::new(2.0, 0.0, 0.0));
        assert!((q - Vec3::new(1.0, 2.0, 5.0)).norm() < 1e-15);
    }
}
