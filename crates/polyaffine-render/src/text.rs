//! Captions and legend numbers, from the pre-rasterized Noto Sans Mono glyphs of
//! `noto-sans-mono-bitmap` (one coverage byte per pixel, so text is anti-aliased without a
//! font rasterizer or a font file at run time). Basic Latin only: other characters print
//! as '?'.

use noto_sans_mono_bitmap::{FontWeight, RasterHeight, get_raster, get_raster_width};
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// The two text sizes of a picture.
#[derive(Clone, Copy)]
pub enum TextSize {
    /// Legend numbers (16 px glyphs).
    Small,
    /// Captions (20 px glyphs).
    Caption,
}

impl TextSize {
    fn raster(self) -> RasterHeight {
        match self {
            TextSize::Small => RasterHeight::Size16,
            TextSize::Caption => RasterHeight::Size20,
        }
    }
    /// Line height in pixels.
    pub fn height(self) -> usize {
        self.raster().val()
    }
    /// Width of one (monospaced) character in pixels.
    pub fn char_width(self) -> usize {
        get_raster_width(FontWeight::Regular, self.raster())
    }
}

/// Width in pixels of `text` set in `size`.
pub fn text_width(text: &str, size: TextSize) -> usize {
    text.chars().count() * size.char_width()
}

/// `text` shortened with ".." so that it fits in `max_width` pixels.
pub fn fit_text(text: &str, size: TextSize, max_width: usize) -> String {
    let max_chars = max_width / size.char_width();
    let n = text.chars().count();
    if n <= max_chars {
        return text.to_string();
    }
    if max_chars < 3 {
        return String::new();
    }
    let mut s: String = text.chars().take(max_chars - 2).collect();
    s.push_str("..");
    s
}

/// Draws `text` with its top-left corner at (x, y), blending `rgb` over the opaque pixmap
/// by the glyph coverage. Pixels outside the pixmap are skipped.
pub fn draw_text(pixmap: &mut Pixmap, x: i64, y: i64, text: &str, size: TextSize, rgb: [u8; 3]) {
    let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
    let pixels = pixmap.pixels_mut();
    let mut cx = x;
    for ch in text.chars() {
        let glyph = get_raster(ch, FontWeight::Regular, size.raster())
            .or_else(|| get_raster('?', FontWeight::Regular, size.raster()));
        if let Some(glyph) = glyph {
            for (gy, row) in glyph.rows().enumerate() {
                for (gx, &cover) in row.iter().enumerate() {
                    let (px, py) = (cx + gx as i64, y + gy as i64);
                    if cover == 0 || px < 0 || py < 0 || px >= w || py >= h {
                        continue;
                    }
                    let p = &mut pixels[(py * w + px) as usize];
                    let a = cover as u32;
                    let mix = |dst: u8, src: u8| {
                        ((src as u32 * a + dst as u32 * (255 - a) + 127) / 255) as u8
                    };
                    *p = PremultipliedColorU8::from_rgba(
                        mix(p.red(), rgb[0]),
                        mix(p.green(), rgb[1]),
                        mix(p.blue(), rgb[2]),
                        255,
                    )
                    .expect("opaque colours are valid premultiplied colours");
                }
            }
        }
        cx += size.char_width() as i64;
    }
}
