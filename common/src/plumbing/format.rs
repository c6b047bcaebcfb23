//! Beyond the book: the file formats an image is written in besides the book's PPM (PNG, and
//! the Portable Float Map of linear colour that shards are merged from), and reading a PFM back.

use crate::book::image::{Gamma, Image};
use crate::book::vec3::Color;
use std::io::{self, Read, Write};

/// The file formats an image can be written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Plain-text PPM (P3), the book's output.
    Ppm,
    /// PNG, 8 bits a channel.
    Png,
    /// Portable Float Map: 32-bit linear colour, unclamped and before gamma, bottom row first.
    Pfm,
}

impl Format {
    /// The format for a file name's extension (`ppm`, `png` or `pfm`, in any case).
    #[must_use]
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "ppm" => Some(Format::Ppm),
            "png" => Some(Format::Png),
            "pfm" => Some(Format::Pfm),
            _ => None,
        }
    }
}

impl Image {
    /// Writes a PNG of 8-bit channels after `gamma`.
    pub fn write_png<W: Write>(&self, out: W, gamma: Gamma) -> io::Result<()> {
        use ::image::{ExtendedColorType, ImageEncoder, codecs::png::PngEncoder};
        PngEncoder::new(io::BufWriter::new(out))
            .write_image(
                &self.to_rgb8(gamma),
                self.width(),
                self.height(),
                ExtendedColorType::Rgb8,
            )
            .map_err(io::Error::other)
    }

    /// Writes a little-endian Portable Float Map of the linear colour (no gamma, no clamp),
    /// bottom row first as the format requires.
    pub fn write_pfm<W: Write>(&self, out: W) -> io::Result<()> {
        let mut out = io::BufWriter::new(out);
        // A negative scale marks little-endian samples.
        write!(out, "PF\n{} {}\n-1.0\n", self.width(), self.height())?;
        for row in self.pixels().chunks_exact(self.width() as usize).rev() {
            for c in row {
                for v in [c.x, c.y, c.z] {
                    out.write_all(&(v as f32).to_le_bytes())?;
                }
            }
        }
        out.flush()
    }

    /// Reads a Portable Float Map (colour `PF` or grey `Pf`, either byte order); the error says
    /// in a few words what is wrong. The data must be exactly width × height pixels.
    pub fn read_pfm<R: Read>(mut input: R) -> Result<Image, String> {
        let mut bytes = Vec::new();
        input
            .read_to_end(&mut bytes)
            .map_err(|e| format!("cannot read: {e}"))?;
        // Header: four whitespace-separated words, then exactly one whitespace byte.
        let mut at = 0;
        let mut word = || {
            while bytes.get(at).is_some_and(u8::is_ascii_whitespace) {
                at += 1;
            }
            let start = at;
            while bytes.get(at).is_some_and(|b| !b.is_ascii_whitespace()) {
                at += 1;
            }
            let w = std::str::from_utf8(&bytes[start..at]).unwrap_or("");
            at += 1;
            w.to_owned()
        };
        let channels = match word().as_str() {
            "PF" => 3,
            "Pf" => 1,
            _ => return Err("not a PFM file (it does not start with PF or Pf)".into()),
        };
        let (w, h, scale) = (word(), word(), word());
        let (Ok(width), Ok(height)) = (w.parse::<u32>(), h.parse::<u32>()) else {
            return Err(format!("bad PFM size '{w} {h}'"));
        };
        let scale: f32 = match scale.parse() {
            Ok(s) if s != 0.0 && f32::is_finite(s) => s,
            _ => return Err(format!("bad PFM scale '{scale}'")),
        };
        let want = u64::from(width) * u64::from(height) * channels * 4;
        let data = bytes.get(at..).unwrap_or_default();
        if width == 0 || height == 0 || data.len() as u64 != want {
            return Err(format!(
                "a {width}x{height} PFM needs {want} bytes of data; it has {}",
                data.len()
            ));
        }
        let floats = data.chunks_exact(4).map(|b| {
            let b = [b[0], b[1], b[2], b[3]];
            // A negative scale marks little-endian data; its size is a factor, usually 1.
            let v = if scale < 0.0 {
                f32::from_le_bytes(b)
            } else {
                f32::from_be_bytes(b)
            };
            f64::from(v * scale.abs())
        });
        let values: Vec<f64> = floats.collect();
        let row_len = width as usize * channels as usize;
        // Rows are stored bottom first; the image keeps the top first.
        let pixels = values
            .chunks_exact(row_len)
            .rev()
            .flat_map(|row| row.chunks_exact(channels as usize))
            .map(|c| match c {
                [r, g, b] => Color::new(*r, *g, *b),
                _ => Color::splat(c[0]),
            })
            .collect();
        Ok(Image::from_pixels(width, height, pixels))
    }

    /// Writes the image in `format`; `gamma` applies to the 8-bit formats only.
    pub fn write<W: Write>(&self, out: W, format: Format, gamma: Gamma) -> io::Result<()> {
        match format {
            Format::Ppm => self.write_ppm(out, gamma),
            Format::Png => self.write_png(out, gamma),
            Format::Pfm => self.write_pfm(out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_two() -> Image {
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
    fn pfm_is_written_bottom_row_first() {
        let mut out = Vec::new();
        two_by_two().write_pfm(&mut out).unwrap();
        let header = b"PF\n2 2\n-1.0\n";
        assert_eq!(&out[..header.len()], header);
        let floats: Vec<f32> = out[header.len()..]
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
            .collect();
        assert_eq!(&floats[..6], &[0.0, 0.0, 1.0, 1.0, 1.0, 1.0]);
        assert_eq!(floats.len(), 12);
    }

    #[test]
    fn pfm_round_trips_and_bad_files_are_refused() {
        let mut out = Vec::new();
        two_by_two().write_pfm(&mut out).unwrap();
        assert_eq!(Image::read_pfm(&out[..]), Ok(two_by_two()));
        // Big-endian, grey, scaled by 2.
        let mut grey = b"Pf\n2 1\n2.0\n".to_vec();
        for v in [0.25f32, 1.5] {
            grey.extend_from_slice(&v.to_be_bytes());
        }
        let g = Image::read_pfm(&grey[..]).unwrap();
        assert_eq!(g.get(1, 0), Color::splat(3.0));
        assert!(Image::read_pfm(&out[..out.len() - 1]).is_err());
        assert!(Image::read_pfm(&b"P3\n2 2\n255\n"[..]).is_err());
        assert!(Image::read_pfm(&b"PF\n2 x\n-1.0\n"[..]).is_err());
    }

    #[test]
    fn png_round_trips_the_bytes() {
        let mut out = Vec::new();
        two_by_two().write_png(&mut out, Gamma::Linear).unwrap();
        let decoded = ::image::load_from_memory(&out).unwrap().to_rgb8();
        assert_eq!(decoded.as_raw(), &two_by_two().to_rgb8(Gamma::Linear));
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(Format::from_extension("PNG"), Some(Format::Png));
        assert_eq!(Format::from_extension("pfm"), Some(Format::Pfm));
        assert_eq!(Format::from_extension("jpg"), None);
    }
}
