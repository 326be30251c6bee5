//! Surfaces of revolution: a meridian polyline (r_k, z_k) swept around the z axis in n
//! equal angular steps.
//!
//! The quad between profile points k, k+1 and angles θ_j, θ_{j+1} has vertices
//! r_k·e(θ_j) + z_k ẑ, r_k·e(θ_{j+1}) + z_k ẑ, r_{k+1}·e(θ_{j+1}) + z_{k+1} ẑ,
//! r_{k+1}·e(θ_j) + z_{k+1} ẑ (e(θ) = (cos θ, sin θ, 0)). It is mirror-symmetric about the
//! plane through the axis at angle (θ_j + θ_{j+1})/2, and its two horizontal edges are
//! parallel (both ⟂ to that plane), so it is a planar isosceles trapezoid. Meridians and
//! parallels of a surface of revolution are a conjugate net; this is its standard PQ
//! discretization (the meshes of the paper's Fig. 1 and §6 are of this kind).
//!
//! A profile point with r = 0 (only allowed at the ends of an open profile, in
//! [`revolution_with_poles`]) is a pole: one vertex on the axis, and the adjacent ring of
//! quads collapses to a triangle fan.

use super::{check_count, check_positive, checked_faces, split_target};
use crate::error::{Error, Result};
use crate::mesh::{FaceList, PolyMesh, Vec3};
use std::f64::consts::{PI, TAU};

/// Sweeps an open profile with all radii > 0: an annulus (a "tube" with two boundary
/// circles) of planar trapezoids.
///
/// Vertex `j + k * segments` is profile point k at angle θ_j = 2π j / segments. Quad
/// `j + k * segments` is `[v(k, j), v(k, j+1), v(k+1, j+1), v(k+1, j)]`.
///
/// Counts: with m = profile.len() − 1, V = (m+1)·n and F = m·n quads (n = `segments`).
/// Topology: χ = 0, two boundary loops of n edges each.
///
/// Orientation: the normal of a face is the meridian's tangent (Δr, Δz) turned clockwise,
/// (Δz, −Δr) in the (r, z) half-plane: outward when the profile runs upward (Δz > 0).
///
/// Errors: fewer than 2 profile points or 3 segments, a non-finite value, a radius <= 0,
/// or two equal consecutive profile points.
pub fn revolution(profile: &[(f64, f64)], segments: usize) -> Result<PolyMesh> {
    revolve(profile, segments, Meridian::Open { poles: false })
}

/// Sweeps a closed meridian polygon (the last point connects back to the first), all
/// radii > 0: a closed PQ mesh of genus 1 (a torus when the profile is a circle).
///
/// Counts: with m = profile.len(), V = F = m·n quads, E = 2·m·n. Topology: closed, χ = 0,
/// genus 1. Orientation: outward when the profile runs counter-clockwise in the (r, z)
/// half-plane (r to the right, z up).
pub fn revolution_closed(profile: &[(f64, f64)], segments: usize) -> Result<PolyMesh> {
    revolve(profile, segments, Meridian::Closed)
}

/// Sweeps an open profile whose first and/or last point may lie on the axis (r = 0
/// exactly): each such pole becomes one vertex with a fan of n triangles, the rest are
/// planar trapezoids. A mixed triangle/quad mesh.
///
/// Counts (n = segments, m = profile.len() − 1 segments of the profile, p ∈ {0, 1, 2}
/// poles): V = (m + 1 − p)·n + p, F = m·n, of which p·n triangles. Topology: with one pole
/// a disk (χ = 1, one loop); with two poles a sphere (closed, χ = 2); with none as
/// [`revolution`]. Orientation as in [`revolution`].
pub fn revolution_with_poles(profile: &[(f64, f64)], segments: usize) -> Result<PolyMesh> {
    revolve(profile, segments, Meridian::Open { poles: true })
}

#[derive(Clone, Copy)]
enum Meridian {
    Open { poles: bool },
    Closed,
}

fn revolve(profile: &[(f64, f64)], n: usize, meridian: Meridian) -> Result<PolyMesh> {
    let len = profile.len();
    let closed = matches!(meridian, Meridian::Closed);
    let poles_allowed = matches!(meridian, Meridian::Open { poles: true });
    check_count("the number of angular segments", n, 3)?;
    check_count(
        "the number of profile points",
        len,
        if closed { 3 } else { 2 },
    )?;
    let spans = if closed { len } else { len - 1 };
    checked_faces(&[spans, n])?;

    for (k, &(r, z)) in profile.iter().enumerate() {
        if !(r.is_finite() && z.is_finite()) {
            return Err(Error::invalid_setup(format!(
                "profile point {k} ({r}, {z}) is not finite"
            )));
        }
        let end = k == 0 || k == len - 1;
        if r == 0.0 && poles_allowed && end {
            continue;
        }
        if r <= 0.0 {
            let why = if r == 0.0 && end && !closed {
                " (a pole on the axis needs revolution_with_poles)"
            } else if r == 0.0 && !closed {
                " (only the first and last points may lie on the axis)"
            } else {
                ""
            };
            return Err(Error::invalid_setup(format!(
                "profile point {k} has radius {r}; radii must be > 0{why}"
            )));
        }
    }
    for k in 0..spans {
        let (a, b) = (profile[k], profile[(k + 1) % len]);
        if a == b {
            return Err(Error::invalid_setup(format!(
                "profile points {k} and {} coincide; the faces between them would be \
                 degenerate",
                (k + 1) % len
            )));
        }
    }
    if profile.iter().all(|&(r, _)| r == 0.0) {
        return Err(Error::invalid_setup(
            "the profile lies on the axis; nothing to revolve",
        ));
    }

    // cos/sin once per angle; every vertex on ring k at angle j is then r_k·(c_j, s_j, 0)
    // + z_k ẑ with one rounding per coordinate, so the trapezoids' mirror symmetry (hence
    // planarity) is preserved to an ulp.
    let trig: Vec<(f64, f64)> = (0..n)
        .map(|j| {
            let (s, c) = (TAU * j as f64 / n as f64).sin_cos();
            (c, s)
        })
        .collect();
    let is_pole = |k: usize| profile[k].0 == 0.0;
    let mut ring_start = Vec::with_capacity(len);
    let mut positions = Vec::new();
    for &(r, z) in profile {
        ring_start.push(positions.len());
        if r == 0.0 {
            positions.push(Vec3::new(0.0, 0.0, z));
        } else {
            positions.extend(trig.iter().map(|&(c, s)| Vec3::new(r * c, r * s, z)));
        }
    }
    let v = |k: usize, j: usize| {
        if is_pole(k) {
            ring_start[k]
        } else {
            ring_start[k] + j % n
        }
    };
    let mut faces = FaceList::with_capacity(spans * n, 4 * spans * n);
    for k in 0..spans {
        let k1 = (k + 1) % len;
        for j in 0..n {
            // Ordered as the quad (k, j) → (k, j+1) → (k+1, j+1) → (k+1, j); a pole
            // collapses one of its two horizontal edges, leaving a consistently wound
            // triangle.
            if is_pole(k) {
                faces.push(&[v(k, j), v(k1, j + 1), v(k1, j)]);
            } else if is_pole(k1) {
                faces.push(&[v(k, j), v(k, j + 1), v(k1, j)]);
            } else {
                faces.push(&[v(k, j), v(k, j + 1), v(k1, j + 1), v(k1, j)]);
            }
        }
    }
    PolyMesh::new(positions, faces)
}

/// A vase-like surface of revolution (open at both ends) with `rings` bands of trapezoids
/// and `segments` around: the profile is r(t) = radius·(1 − 0.35 sin(πt) + 0.15 t),
/// z(t) = height·t at t = k/rings. See [`revolution`] for counts (F = rings·segments,
/// V = (rings+1)·segments) and topology (annulus, χ = 0, two loops); normals point outward.
#[derive(Debug, Clone, PartialEq)]
pub struct RevolutionParams {
    /// Bands along the meridian (>= 1).
    pub rings: usize,
    /// Angular segments (>= 3).
    pub segments: usize,
    /// Base radius of the profile (> 0).
    pub radius: f64,
    /// Height along z (> 0).
    pub height: f64,
}

impl Default for RevolutionParams {
    fn default() -> Self {
        RevolutionParams {
            rings: 12,
            segments: 32,
            radius: 1.0,
            height: 2.0,
        }
    }
}

impl RevolutionParams {
    /// Faces the parameters give (rings · segments).
    pub fn num_faces(&self) -> usize {
        self.rings.saturating_mul(self.segments)
    }
    /// Vertices the parameters give ((rings + 1) · segments).
    pub fn num_vertices(&self) -> usize {
        self.rings.saturating_add(1).saturating_mul(self.segments)
    }
    /// Same shape with segments ≈ 2·rings and at least `target` faces.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let (segments, rings) = split_target(target, 2.0, 1);
        RevolutionParams {
            rings,
            segments: segments.max(3),
            ..self.clone()
        }
    }
    /// The meridian polyline (r_k, z_k), k = 0..=rings.
    pub fn profile(&self) -> Vec<(f64, f64)> {
        (0..=self.rings)
            .map(|k| {
                let t = k as f64 / self.rings as f64;
                let r = self.radius * (1.0 - 0.35 * (PI * t).sin() + 0.15 * t);
                (r, self.height * t)
            })
            .collect()
    }
    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("rings", self.rings, 1)?;
        check_count("segments", self.segments, 3)?;
        checked_faces(&[self.rings, self.segments])?;
        check_positive("radius", self.radius)?;
        check_positive("height", self.height)?;
        revolution(&self.profile(), self.segments)
    }
}

/// A torus: the circle of radius `minor_radius` at distance `major_radius` from the axis,
/// as a regular `minor_segments`-gon, swept in `segments` steps. A closed PQ mesh of
/// genus 1: V = F = segments·minor_segments quads, E = 2F, χ = 0, no boundary. Normals
/// point outward.
#[derive(Debug, Clone, PartialEq)]
pub struct TorusParams {
    /// Angular segments around the z axis (>= 3).
    pub segments: usize,
    /// Segments of the meridian circle (>= 3).
    pub minor_segments: usize,
    /// Distance of the tube's centre circle from the z axis (> 0).
    pub major_radius: f64,
    /// Must be < major_radius, so the tube does not touch the axis.
    pub minor_radius: f64,
}

impl Default for TorusParams {
    fn default() -> Self {
        TorusParams {
            segments: 32,
            minor_segments: 16,
            major_radius: 1.0,
            minor_radius: 0.4,
        }
    }
}

impl TorusParams {
    /// Faces the parameters give (segments · minor_segments).
    pub fn num_faces(&self) -> usize {
        self.segments.saturating_mul(self.minor_segments)
    }
    /// Vertices the parameters give (segments · minor_segments).
    pub fn num_vertices(&self) -> usize {
        self.num_faces()
    }
    /// Same shape with segments ≈ 2·minor_segments and at least `target` faces.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let (segments, minor) = split_target(target, 2.0, 3);
        TorusParams {
            segments,
            minor_segments: minor,
            ..self.clone()
        }
    }
    /// The closed meridian polygon, counter-clockwise in the (r, z) half-plane.
    pub fn profile(&self) -> Vec<(f64, f64)> {
        (0..self.minor_segments)
            .map(|k| {
                let (s, c) = (TAU * k as f64 / self.minor_segments as f64).sin_cos();
                (
                    self.major_radius + self.minor_radius * c,
                    self.minor_radius * s,
                )
            })
            .collect()
    }
    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("segments", self.segments, 3)?;
        check_count("minor_segments", self.minor_segments, 3)?;
        checked_faces(&[self.segments, self.minor_segments])?;
        check_positive("major_radius", self.major_radius)?;
        check_positive("minor_radius", self.minor_radius)?;
        if self.minor_radius >= self.major_radius {
            return Err(Error::invalid_setup(format!(
                "minor_radius ({}) must be smaller than major_radius ({})",
                self.minor_radius, self.major_radius
            )));
        }
        revolution_closed(&self.profile(), self.segments)
    }
}

/// A mixed triangle/quad mesh: a sphere of `radius` centred at the origin, by latitude
/// bands, with triangle fans at the poles and planar trapezoids elsewhere. With
/// `closed = false` it is the lower hemisphere (a dome/bowl: one pole at the bottom, the
/// equator as boundary); with `closed = true` the whole sphere.
///
/// Counts (n = segments, m = rings): F = m·n in both cases.
/// - dome: n triangles + (m−1)·n quads, V = m·n + 1, disk (χ = 1, one loop of n edges);
/// - sphere: 2n triangles + (m−2)·n quads, V = (m−1)·n + 2, closed (χ = 2).
///
/// Normals point away from the centre.
#[derive(Debug, Clone, PartialEq)]
pub struct MixedParams {
    /// Latitude bands (>= 2 for the dome, >= 3 for the sphere, so that quads remain).
    pub rings: usize,
    /// Angular segments (>= 3).
    pub segments: usize,
    /// Sphere radius (> 0).
    pub radius: f64,
    /// The whole sphere (true) or the lower hemisphere (false).
    pub closed: bool,
}

impl Default for MixedParams {
    fn default() -> Self {
        MixedParams {
            rings: 8,
            segments: 24,
            radius: 1.0,
            closed: false,
        }
    }
}

impl MixedParams {
    /// Faces the parameters give (rings · segments).
    pub fn num_faces(&self) -> usize {
        self.rings.saturating_mul(self.segments)
    }
    /// Vertices the parameters give.
    pub fn num_vertices(&self) -> usize {
        if self.closed {
            self.rings
                .saturating_sub(1)
                .saturating_mul(self.segments)
                .saturating_add(2)
        } else {
            self.num_faces().saturating_add(1)
        }
    }
    /// Triangles among the faces (the pole fans).
    pub fn num_triangles(&self) -> usize {
        self.segments * if self.closed { 2 } else { 1 }
    }
    /// Same shape with at least `target` faces: segments ≈ 4·rings for the dome (a quarter
    /// meridian), ≈ 2·rings for the sphere (a half meridian), so the quads stay roughly
    /// square.
    pub fn with_target_faces(&self, target: usize) -> Self {
        let ratio = if self.closed { 2.0 } else { 4.0 };
        let (segments, rings) = split_target(target, ratio, if self.closed { 3 } else { 2 });
        MixedParams {
            rings,
            segments: segments.max(3),
            ..self.clone()
        }
    }
    /// The meridian from the south pole (0, −radius) upward, with exact zeros at the poles
    /// (sin π is not 0 in floating point).
    pub fn profile(&self) -> Vec<(f64, f64)> {
        let span = if self.closed { PI } else { 0.5 * PI };
        (0..=self.rings)
            .map(|k| {
                if k == 0 {
                    (0.0, -self.radius)
                } else if k == self.rings && self.closed {
                    (0.0, self.radius)
                } else if k == self.rings {
                    (self.radius, 0.0)
                } else {
                    let (s, c) = (span * k as f64 / self.rings as f64).sin_cos();
                    (self.radius * s, -self.radius * c)
                }
            })
            .collect()
    }
    /// The mesh; an error names the parameter that is out of range.
    pub fn build(&self) -> Result<PolyMesh> {
        check_count("rings", self.rings, if self.closed { 3 } else { 2 })?;
        check_count("segments", self.segments, 3)?;
        checked_faces(&[self.rings, self.segments])?;
        check_positive("radius", self.radius)?;
        revolution_with_poles(&self.profile(), self.segments)
    }
}
