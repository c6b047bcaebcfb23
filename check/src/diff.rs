//! Beyond the book: `--diff`, one picture to read at a glance — the learner's image, the
//! expected one, and where they differ beyond the noise (each small block's z-score: red where
//! the learner's is lighter, blue where darker, full strength at the alarm threshold), with a
//! legend under each panel.

use crate::decode::Picture;
use crate::expect::Expected;
use crate::judge::{ALPHA, BLOCKS, block_z, sidak};
use image::ImageEncoder;
use image::codecs::png::PngEncoder;
use std::path::Path;

/// Pixels between panels, and the height of the legend band.
const GAP: u32 = 4;
const LEGEND: u32 = 22;
/// The background of the band and gaps.
const PAPER: [u8; 3] = [255, 255, 255];
const INK: [u8; 3] = [0, 0, 0];

/// An RGB canvas.
struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    fn new(width: u32, height: u32) -> Canvas {
        Canvas {
            width,
            height,
            rgb: PAPER
                .iter()
                .copied()
                .cycle()
                .take((3 * width * height) as usize)
                .collect(),
        }
    }

    fn set(&mut self, x: u32, y: u32, c: [u8; 3]) {
        if x < self.width && y < self.height {
            let p = 3 * (y * self.width + x) as usize;
            self.rgb[p..p + 3].copy_from_slice(&c);
        }
    }

    /// Text in a 3 × 5 font at `scale`, from its top-left corner.
    fn text(&mut self, x: u32, y: u32, s: &str, scale: u32) {
        let mut cx = x;
        for ch in s.chars() {
            let rows = glyph(ch);
            for (r, bits) in rows.iter().enumerate() {
                for c in 0..3 {
                    if bits & (0b100 >> c) != 0 {
                        for dy in 0..scale {
                            for dx in 0..scale {
                                self.set(cx + c * scale + dx, y + r as u32 * scale + dy, INK);
                            }
                        }
                    }
                }
            }
            cx += 4 * scale;
        }
    }
}

/// The 3 × 5 glyph of a character (rows top first, bits left first); unknown ones are blank.
fn glyph(c: char) -> [u8; 5] {
    match c.to_ascii_uppercase() {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 3, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 2, 2],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        '-' => [0, 0, 7, 0, 0],
        '+' => [0, 2, 7, 2, 0],
        '.' => [0, 0, 0, 0, 2],
        ':' => [0, 2, 0, 2, 0],
        'A' => [2, 5, 7, 5, 5],
        'B' => [6, 5, 6, 5, 6],
        'C' => [7, 4, 4, 4, 7],
        'D' => [6, 5, 5, 5, 6],
        'E' => [7, 4, 6, 4, 7],
        'G' => [7, 4, 5, 5, 7],
        'H' => [5, 5, 7, 5, 5],
        'I' => [7, 2, 2, 2, 7],
        'K' => [5, 5, 6, 5, 5],
        'L' => [4, 4, 4, 4, 7],
        'N' => [6, 5, 5, 5, 5],
        'O' => [7, 5, 5, 5, 7],
        'P' => [7, 5, 7, 4, 4],
        'R' => [6, 5, 6, 5, 5],
        'S' => [7, 4, 7, 1, 7],
        'T' => [7, 2, 2, 2, 2],
        'U' => [5, 5, 5, 5, 7],
        'X' => [5, 5, 2, 5, 5],
        'Y' => [5, 5, 2, 2, 2],
        'Z' => [7, 1, 2, 4, 7],
        _ => [0; 5],
    }
}

/// The colour of a z-score against the alarm threshold `limit`.
fn z_color(z: f64, limit: f64) -> [u8; 3] {
    let t = (z.abs() / limit).min(1.0);
    let faint = (255.0 * (1.0 - t)) as u8;
    if z > 0.0 {
        [255, faint, faint]
    } else {
        [faint, faint, 255]
    }
}

/// The side-by-side picture: learner | expected | z-map, over a legend band.
#[must_use]
pub fn render(picture: &Picture, expected: &Expected) -> (u32, u32, Vec<u8>) {
    let (w, h) = (picture.width, picture.height);
    // Small images are enlarged so the legend stays readable.
    let zoom = (120 / w.max(1)).clamp(1, 8);
    let (pw, ph) = (w * zoom, h * zoom);
    let mut canvas = Canvas::new(3 * pw + 2 * GAP, ph + LEGEND);
    let to8 = |v: f64| {
        (v * 255.0 / f64::from(picture.maxval))
            .round()
            .clamp(0.0, 255.0) as u8
    };
    let side = BLOCKS[0];
    let (bw, _, z) = block_z(picture, expected, side);
    let limit = sidak(3 * z.len(), ALPHA);
    for y in 0..ph {
        for x in 0..pw {
            let (sx, sy) = (x / zoom, y / zoom);
            let p = 3 * (sy * w + sx) as usize;
            let mine = [0, 1, 2].map(|k| to8(f64::from(picture.levels[p + k])));
            let ours = [0, 1, 2].map(|k| to8(expected.mean[p + k]));
            let b = ((sy / side) * bw + sx / side) as usize;
            // The channel that differs most shows, with its sign.
            let zb = z[b]
                .iter()
                .copied()
                .fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
            canvas.set(x, y, mine);
            canvas.set(pw + GAP + x, y, ours);
            canvas.set(2 * (pw + GAP) + x, y, z_color(zb, limit));
        }
    }
    // The legend: names under the first two panels, a colour bar with its scale under the third.
    let scale = 1;
    canvas.text(2, ph + 3, "YOURS", scale);
    canvas.text(pw + GAP + 2, ph + 3, "EXPECTED", scale);
    let x0 = 2 * (pw + GAP);
    for x in 0..pw {
        let zx = (f64::from(x) / f64::from(pw.max(2) - 1) * 2.0 - 1.0) * limit;
        for y in 0..5 {
            canvas.set(x0 + x, ph + 2 + y, z_color(zx, limit));
        }
    }
    let label = format!("-{limit:.1}");
    canvas.text(x0, ph + 9, &label, scale);
    canvas.text(x0 + pw / 2 - 1, ph + 9, "0", scale);
    let plus = format!("+{limit:.1}");
    canvas.text(x0 + pw - 4 * plus.len() as u32, ph + 9, &plus, scale);
    canvas.text(x0, ph + 16, "BLOCK Z: BLUE DARKER RED LIGHTER", scale);
    (canvas.width, canvas.height, canvas.rgb)
}

/// Writes the diff picture as a PNG, through a temporary file renamed into place.
pub fn write(path: &Path, picture: &Picture, expected: &Expected) -> Result<(), String> {
    let (w, h, rgb) = render(picture, expected);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path.display();
    let mut file =
        tempfile::NamedTempFile::new_in(dir).map_err(|e| format!("cannot write {name}: {e}"))?;
    PngEncoder::new(std::io::BufWriter::new(file.as_file_mut()))
        .write_image(&rgb, w, h, image::ExtendedColorType::Rgb8)
        .map_err(|e| format!("cannot write {name}: {e}"))?;
    file.persist(path)
        .map_err(|e| format!("cannot write {name}: {}", e.error))?;
    Ok(())
}
