//! Our depth handling: a z-buffer of face ids at sub-pixel resolution (2 × 2 samples per pixel).
//!
//! Painter's order by face depth fails where faces interpenetrate or overlap cyclically, and
//! tiny-skia has no depth test, so faces are scan-converted here: every polygon is split into
//! a fan around its centroid (correct for the star-shaped panels of polyhedral meshes, planar
//! or not), and every sample keeps the id of the nearest face covering it. Coverage uses
//! inclusive edge tests at sample centres, so triangles that share an edge leave no gap
//! between them (no holes); the nearer face wins per sample, so occlusion is exact up to
//! the sample spacing. Anti-aliasing comes later from averaging the samples of each pixel.

/// Samples per pixel along each axis.
pub const SUPERSAMPLING: usize = 2;

/// Id of a sample that no face covers.
pub const NO_FACE: u32 = u32::MAX;

/// Depth and nearest-face id of every sample of one panel.
pub struct SampleBuffer {
    /// Samples per row.
    pub width: usize,
    /// Rows of samples.
    pub height: usize,
    depth: Vec<f32>,
    /// The nearest face of each sample (row-major), or [`NO_FACE`].
    pub ids: Vec<u32>,
}

impl SampleBuffer {
    /// An empty buffer: every sample infinitely far and [`NO_FACE`].
    pub fn new(width: usize, height: usize) -> Self {
        SampleBuffer {
            width,
            height,
            depth: vec![f32::NEG_INFINITY; width * height],
            ids: vec![NO_FACE; width * height],
        }
    }

    /// Scan-converts one polygon given in sample coordinates (x right, y down) with its
    /// view depth (larger is nearer).
    pub fn polygon(&mut self, points: &[[f64; 3]], id: u32) {
        let n = points.len();
        if n < 3 {
            return;
        }
        if n == 3 {
            self.triangle(points[0], points[1], points[2], id);
            return;
        }
        let mut c = [0.0; 3];
        for p in points {
            for k in 0..3 {
                c[k] += p[k] / n as f64;
            }
        }
        for i in 0..n {
            self.triangle(c, points[i], points[(i + 1) % n], id);
        }
    }

    fn triangle(&mut self, a: [f64; 3], b: [f64; 3], c: [f64; 3], id: u32) {
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if area.abs() <= 1e-12 || area.is_nan() {
            return; // edge-on or degenerate: covers no sample centre robustly
        }
        // Orient counter-clockwise so that inside means all three edge functions ≥ 0.
        let (b, c) = if area > 0.0 { (b, c) } else { (c, b) };
        let area = area.abs();
        let min_x = a[0].min(b[0]).min(c[0]).floor().max(0.0) as usize;
        let min_y = a[1].min(b[1]).min(c[1]).floor().max(0.0) as usize;
        let max_x = (a[0].max(b[0]).max(c[0]).ceil() as isize).min(self.width as isize - 1);
        let max_y = (a[1].max(b[1]).max(c[1]).ceil() as isize).min(self.height as isize - 1);
        if max_x < min_x as isize || max_y < min_y as isize {
            return;
        }
        let edge = |p: [f64; 3], q: [f64; 3], x: f64, y: f64| {
            (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])
        };
        for y in min_y..=max_y as usize {
            let sy = y as f64 + 0.5;
            let row = y * self.width;
            for x in min_x..=max_x as usize {
                let sx = x as f64 + 0.5;
                let wa = edge(b, c, sx, sy);
                let wb = edge(c, a, sx, sy);
                let wc = edge(a, b, sx, sy);
                if wa < 0.0 || wb < 0.0 || wc < 0.0 {
                    continue;
                }
                let z = ((wa * a[2] + wb * b[2] + wc * c[2]) / area) as f32;
                let i = row + x;
                if z > self.depth[i] {
                    self.depth[i] = z;
                    self.ids[i] = id;
                }
            }
        }
    }

    /// Marks the samples on a face boundary: where two horizontally or vertically adjacent
    /// samples show different faces (or a face and the background), one sample of the pair
    /// is marked, the face's one against the background, so lines are one sample (half a
    /// pixel) wide and silhouettes always show. Boundaries are found after depth resolution,
    /// so an edge hidden behind a nearer face is never drawn.
    pub fn edge_mask(&self) -> Vec<bool> {
        let (w, h) = (self.width, self.height);
        let mut edge = vec![false; w * h];
        let mut mark = |i: usize, j: usize, ids: &[u32]| {
            if ids[i] != ids[j] {
                edge[if ids[i] == NO_FACE { j } else { i }] = true;
            }
        };
        for y in 0..h {
            for x in 0..w {
                let i = y * w + x;
                if x + 1 < w {
                    mark(i, i + 1, &self.ids);
                }
                if y + 1 < h {
                    mark(i, i + w, &self.ids);
                }
            }
        }
        // Faces cut by the buffer's border get a boundary there too.
        for x in 0..w {
            for i in [x, (h - 1) * w + x] {
                edge[i] |= self.ids[i] != NO_FACE;
            }
        }
        for y in 0..h {
            for i in [y * w, y * w + w - 1] {
                edge[i] |= self.ids[i] != NO_FACE;
            }
        }
        edge
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_sharing_a_diagonal_leave_no_hole() {
        let mut buf = SampleBuffer::new(40, 40);
        let (a, b, c, d) = (
            [3.3, 2.7, 0.0],
            [37.1, 4.9, 0.0],
            [35.2, 36.6, 0.0],
            [1.7, 33.8, 0.0],
        );
        buf.triangle(a, b, c, 1);
        buf.triangle(a, c, d, 2);
        // Every sample on the shared diagonal's pixel row band strictly inside the quad is
        // covered by one of the two.
        for y in 8..30 {
            for x in 8..30 {
                assert_ne!(buf.ids[y * 40 + x], NO_FACE, "hole at {x},{y}");
            }
        }
    }
}
