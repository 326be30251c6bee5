//! The planarity colour scale: viridis (perceptually uniform, readable in grey and by most
//! colour-blind viewers), from 0 % (dark violet) to 1 % (yellow), the range of the paper's
//! figures; faces above 1 % are saturated at the top colour.
//!
//! [`VIRIDIS_STOPS`] is the one place the scale is defined. Anything else that draws the
//! scale (the editor's JavaScript, the HTML gallery) must use these eleven stops at t = 0,
//! 0.1, …, 1 with linear interpolation in sRGB between them, so a colour means the same
//! value everywhere.

/// Viridis at t = 0, 0.1, …, 1 (sRGB bytes; the published matplotlib values at those t).
pub const VIRIDIS_STOPS: [[u8; 3]; 11] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x24, 0x75],
    [0x41, 0x44, 0x87],
    [0x35, 0x5f, 0x8d],
    [0x2a, 0x78, 0x8e],
    [0x21, 0x91, 0x8c],
    [0x22, 0xa8, 0x84],
    [0x44, 0xbf, 0x70],
    [0x7a, 0xd1, 0x51],
    [0xbd, 0xdf, 0x26],
    [0xfd, 0xe7, 0x25],
];

/// Planarity (percent) at the top of the scale; larger values get the top colour.
pub const PLANARITY_SCALE_MAX_PERCENT: f64 = 1.0;

/// Viridis at `t` ∈ [0, 1] (clamped; NaN gives the top colour, so a broken face is never
/// mistaken for a perfect one), as linear-interpolated sRGB in [0, 1].
pub fn viridis(t: f64) -> [f32; 3] {
    let t = if t.is_nan() { 1.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (VIRIDIS_STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS_STOPS.len() - 2);
    let s = (x - i as f64) as f32;
    let (a, b) = (VIRIDIS_STOPS[i], VIRIDIS_STOPS[i + 1]);
    std::array::from_fn(|k| (a[k] as f32 * (1.0 - s) + b[k] as f32 * s) / 255.0)
}

/// The colour of a face of planarity `percent`.
pub fn planarity_color(percent: f64) -> [f32; 3] {
    viridis(percent / PLANARITY_SCALE_MAX_PERCENT)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_hits_its_stops_and_clamps() {
        for (i, stop) in VIRIDIS_STOPS.iter().enumerate() {
            let c = viridis(i as f64 / 10.0);
            for k in 0..3 {
                assert!((c[k] * 255.0 - stop[k] as f32).abs() < 1e-3, "stop {i}");
            }
        }
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(7.0), viridis(1.0));
        assert_eq!(viridis(f64::NAN), viridis(1.0));
        assert_eq!(planarity_color(2.5), viridis(1.0));
    }

    #[test]
    fn viridis_lightness_increases_monotonically() {
        // The point of a perceptual scale: a larger value always looks lighter.
        let luma = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        let mut last = -1.0;
        for i in 0..=100 {
            let l = luma(viridis(i as f64 / 100.0));
            assert!(l > last, "lightness drops at t = {}", i as f64 / 100.0);
            last = l;
        }
    }
}
