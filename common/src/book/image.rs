//! Chapter 1: the image, a buffer of linear colours, and the book's PPM it is written as.

use crate::book::vec3::Color;
use std::io::{self, Write};

/// How linear colour becomes the numbers in an 8-bit file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gamma {
    /// Written as computed, as the book does up to chapter 6.
    Linear,
    /// Square root first (gamma 2), as the book does from chapter 7.
    Two,
    /// Beyond the 2016 book: the later editions' `int(255.999 · c)`, before their antialiasing.
    Fine,
    /// Beyond the 2016 book: the later editions' `int(256 · clamp(c, 0, 0.999))`, linear.
    Clamped,
    /// Beyond the 2016 book: the later editions' clamp after gamma 2.
    ClampedTwo,
}

// ANCHOR: gamma
impl Gamma {
    /// Applies the transfer function to one linear channel.
    #[inline]
    #[must_use]
    pub fn encode(self, c: f64) -> f64 {
        match self {
            Gamma::Linear | Gamma::Fine | Gamma::Clamped => c,
            // A negative channel has no square root: it is black.
            Gamma::Two | Gamma::ClampedTwo => c.max(0.0).sqrt(),
        }
    }

    /// The byte a linear channel is written as: the book's [`to_byte`] after the transfer
    /// function, or the later editions' own quantisation.
    #[inline]
    #[must_use]
    pub fn byte(self, c: f64) -> u8 {
        let e = self.encode(c);
        let e = if e.is_nan() { 0.0 } else { e };
        match self {
            Gamma::Linear | Gamma::Two => to_byte(e),
            Gamma::Fine => (255.999 * e.clamp(0.0, 1.0)) as u8,
            Gamma::Clamped | Gamma::ClampedTwo => (256.0 * e.clamp(0.0, 0.999)) as u8,
        }
    }
}
// ANCHOR_END: gamma

// ANCHOR: to_byte
/// The book's quantisation, `int(255.99 · c)`, for a channel already gamma-encoded.
///
/// Values outside [0, 1] (and NaN) are clamped first so a stray sample cannot wrap around.
#[inline]
#[must_use]
pub fn to_byte(c: f64) -> u8 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    (255.99 * c) as u8
}
// ANCHOR_END: to_byte

/// A width × height grid of linear colours, stored top row first (the order files are written in).
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    width: u32,
    height: u32,
    pixels: Vec<Color>,
}

impl Image {
    /// An image from its pixels, top row first; panics if the count is not width × height.
    #[must_use]
    pub fn from_pixels(width: u32, height: u32, pixels: Vec<Color>) -> Image {
        assert_eq!(
            pixels.len(),
            width as usize * height as usize,
            "pixel count"
        );
        Image {
            width,
            height,
            pixels,
        }
    }

    /// The width in pixels (the book's `nx`).
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The height in pixels (the book's `ny`).
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixels, top row first, left to right within a row.
    #[must_use]
    pub fn pixels(&self) -> &[Color] {
        &self.pixels
    }

    /// The pixel in column `i` and row `j`, with `j` counted from the bottom as the book counts.
    #[must_use]
    pub fn get(&self, i: u32, j: u32) -> Color {
        let row = (self.height - 1 - j) as usize;
        self.pixels[row * self.width as usize + i as usize]
    }

    /// The 8-bit RGB bytes of every pixel, top row first, after `gamma`.
    #[must_use]
    pub fn to_rgb8(&self, gamma: Gamma) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|c| [c.x, c.y, c.z])
            .map(|c| gamma.byte(c))
            .collect()
    }
}

// ANCHOR: write_ppm
impl Image {
    /// Writes the book's plain-text P3 file: a header, then one `r g b` line per pixel.
    pub fn write_ppm<W: Write>(&self, out: W, gamma: Gamma) -> io::Result<()> {
        let mut out = io::BufWriter::new(out);
        write!(out, "P3\n{} {}\n255\n", self.width, self.height)?;
        for rgb in self.to_rgb8(gamma).chunks_exact(3) {
            writeln!(out, "{} {} {}", rgb[0], rgb[1], rgb[2])?;
        }
        out.flush()
    }
}
// ANCHOR_END: write_ppm

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A 2 × 2 image: red, green on the top row; blue, white on the bottom.
    pub(crate) fn two_by_two() -> Image {
        // Top row: red, green; bottom row: blue, white.
        Image::from_pixels(
            2,
            2,
            vec![
                Color::new(1.0, 0.0, 0.0),
                Color::new(0.0, 1.0, 0.0),
                Color::new(0.0, 0.0, 1.0),
                Color::new(1.0, 1.0, 1.0),
            ],
        )
    }

    #[test]
    fn quantisation_is_the_books() {
        assert_eq!(to_byte(0.0), 0);
        assert_eq!(to_byte(1.0), 255);
        assert_eq!(to_byte(0.5), 127);
        assert_eq!(to_byte(2.0), 255);
        assert_eq!(to_byte(-1.0), 0);
        assert_eq!(to_byte(f64::NAN), 0);
        assert_eq!(Gamma::Two.encode(0.25), 0.5);
        assert_eq!(Gamma::Two.encode(-0.25), 0.0);
    }

    #[test]
    fn ppm_is_written_top_row_first() {
        let mut out = Vec::new();
        two_by_two().write_ppm(&mut out, Gamma::Linear).unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "P3\n2 2\n255\n255 0 0\n0 255 0\n0 0 255\n255 255 255\n"
        );
        assert_eq!(two_by_two().get(0, 0), Color::new(0.0, 0.0, 1.0));
    }
}
