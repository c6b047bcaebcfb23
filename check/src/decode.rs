//! Beyond the book: reading the learner's picture, PPM (P3 or P6, any maxval, comments in the
//! header), PNG or JPEG, through the `image` crate's decoders, into the file's own levels. A
//! JPEG's quantiser steps are read too: they say how far its compression may move a block.
//!
//! A 16-bit PNG or a PPM of maxval above 255 is converted, not refused: it is judged in its own
//! levels (0 to 65535, or 0 to maxval), with the book's quantisation scaled to them.

use image::codecs::jpeg::JpegDecoder;
use image::codecs::png::PngDecoder;
use image::codecs::pnm::PnmDecoder;
use image::{ColorType, ImageDecoder, Limits};
use std::io::{Cursor, Read};

/// The largest width or height the check accepts.
pub const MAX_SIDE: u32 = 8192;
/// The most pixels the check accepts: 2²², four times the book's cover.
pub const MAX_PIXELS: u64 = 1 << 22;

/// A decoded picture: its size, its levels (0 to `maxval`) as RGB, top row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Picture {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The largest level: 255 for the book's files.
    pub maxval: u32,
    /// Three levels a pixel, top row first, left to right, at most `maxval`.
    pub levels: Vec<u16>,
    /// How many values of a text file were maxval + 1 (the wrapping mistake written as text,
    /// int(256*c) giving 256), read as maxval, as a forgiving viewer shows them.
    pub past_maxval: u64,
    /// The compression of a JPEG, which is not noise: `None` for a lossless file.
    pub jpeg: Option<Jpeg>,
}

/// What a JPEG file says of its compression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Jpeg {
    /// The quantiser step of the mean (DC) of an 8x8 block: of the luma, and the largest of the
    /// two chroma channels'.
    pub steps: [u16; 2],
    /// Whether the chroma is kept at a lower resolution than the luma (4:2:0, 4:2:2).
    pub subsampled: bool,
}

impl Picture {
    /// The level of channel `k` of the pixel in column `x`, row `y` from the top.
    #[must_use]
    pub fn level(&self, x: u32, y: u32, k: usize) -> u16 {
        self.levels[3 * (y as usize * self.width as usize + x as usize) + k]
    }
}

/// Decodes a PPM, PNG or JPEG file's bytes; the error is one line saying what is wrong.
pub fn decode(bytes: &[u8]) -> Result<Picture, String> {
    if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        decode_png(bytes)
    } else if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        decode_jpeg(bytes)
    } else if bytes.len() >= 2 && bytes[0] == b'P' && (b'1'..=b'7').contains(&bytes[1]) {
        decode_pnm(bytes)
    } else {
        Err("not a PPM, PNG or JPEG image (it starts with none of P3/P6, the PNG signature and the JPEG marker)".into())
    }
}

/// Refuses sizes the check cannot judge before anything is allocated for the pixels.
fn check_size(width: u32, height: u32) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("the image is {width}x{height}: it has no pixels"));
    }
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(format!(
            "the image is {width}x{height}: the check takes at most {MAX_SIDE} pixels a side"
        ));
    }
    if u64::from(width) * u64::from(height) > MAX_PIXELS {
        return Err(format!(
            "the image is {width}x{height}: the check takes at most {MAX_PIXELS} pixels"
        ));
    }
    Ok(())
}

/// One line from a decoder's error, whatever it printed.
fn one_line(what: &str, e: &image::ImageError) -> String {
    let text = e.to_string().replace(['\n', '\r'], " ");
    format!("{what}: {text}")
}

fn decode_pnm(bytes: &[u8]) -> Result<Picture, String> {
    let decoder =
        PnmDecoder::new(Cursor::new(bytes)).map_err(|e| one_line("bad PPM header", &e))?;
    let (width, height) = decoder.dimensions();
    check_size(width, height)?;
    let maxval = decoder.header().maximal_sample();
    if matches!(bytes[1], b'2' | b'3') {
        // Text: its numbers are read as written, whatever the header's maxval says, so that
        // int(256*c) written as 256 is seen (the decoder would refuse it).
        let (cursor, _) = decoder.into_inner();
        let mut raw = format!("P{} {width} {height} 65535\n", char::from(bytes[1])).into_bytes();
        raw.extend_from_slice(&bytes[cursor.position() as usize..]);
        let (levels, _) = read_pnm(&raw, width, height)?;
        return past_maxval(width, height, maxval, levels);
    }
    let (values, color) = read_pnm(bytes, width, height)?;
    // The decoder scales every maxval to 8 or 16 bits; undo it to judge the file's own levels.
    let full = if color.bytes_per_pixel() / color.channel_count() == 2 {
        65535.0
    } else {
        255.0
    };
    let m = f64::from(maxval);
    let levels = values
        .iter()
        .map(|&v| {
            if m == full {
                v
            } else {
                (f64::from(v) * m / full).round() as u16
            }
        })
        .collect();
    Ok(Picture {
        width,
        height,
        maxval,
        levels,
        past_maxval: 0,
        jpeg: None,
    })
}

/// The levels of a PNM file's bytes and its layout, refusing a header that lies about its size.
fn read_pnm(bytes: &[u8], width: u32, height: u32) -> Result<(Vec<u16>, ColorType), String> {
    let mut cursor = Cursor::new(bytes);
    let decoder = PnmDecoder::new(&mut cursor).map_err(|e| one_line("bad PPM header", &e))?;
    let binary = matches!(bytes[1], b'4' | b'5' | b'6' | b'7');
    let color = decoder.color_type();
    let mut buf = vec![0u8; decoder.total_bytes() as usize];
    decoder
        .read_image(&mut buf)
        .map_err(|e| one_line("bad PPM data", &e))?;
    // A header that says less than the file holds lies as much as one that says more.
    let mut rest = Vec::new();
    let _ = cursor.read_to_end(&mut rest);
    let extra = if binary {
        rest.len().saturating_sub(1)
    } else {
        rest.iter().filter(|b| !b.is_ascii_whitespace()).count()
    };
    if extra > 0 {
        return Err(format!(
            "the file holds more data than its {width}x{height} header says"
        ));
    }
    Ok((widen(&buf, color)?, color))
}

/// A text file's levels against its maxval: one past it is the wrapping mistake written as
/// text (int(256*c) gives 256), read as maxval and counted; further past it, the file is refused.
fn past_maxval(
    width: u32,
    height: u32,
    maxval: u32,
    mut levels: Vec<u16>,
) -> Result<Picture, String> {
    let top = levels.iter().copied().max().map_or(0, u32::from);
    if top > maxval + 1 {
        return Err(format!(
            "a value of {top} is past the header's maxval {maxval}"
        ));
    }
    let mut over = 0;
    for v in levels.iter_mut().filter(|v| u32::from(**v) > maxval) {
        *v -= 1;
        over += 1;
    }
    Ok(Picture {
        width,
        height,
        maxval,
        levels,
        past_maxval: over,
        jpeg: None,
    })
}

/// A decoder's whole image, within the check's limits: its size, layout and bytes; `what`
/// names the format in an error.
fn read_all(
    mut decoder: impl ImageDecoder,
    what: &str,
) -> Result<(u32, u32, ColorType, Vec<u8>), String> {
    let mut limits = Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(MAX_PIXELS * 8 * 2);
    let (width, height) = decoder.dimensions();
    check_size(width, height)?;
    decoder
        .set_limits(limits)
        .map_err(|e| one_line(&format!("bad {what}"), &e))?;
    let color = decoder.color_type();
    let mut buf = vec![0u8; decoder.total_bytes() as usize];
    decoder
        .read_image(&mut buf)
        .map_err(|e| one_line(&format!("bad {what} data"), &e))?;
    Ok((width, height, color, buf))
}

fn decode_png(bytes: &[u8]) -> Result<Picture, String> {
    let decoder = PngDecoder::new(Cursor::new(bytes)).map_err(|e| one_line("bad PNG", &e))?;
    let (width, height, color, buf) = read_all(decoder, "PNG")?;
    let sixteen = color.bytes_per_pixel() / color.channel_count() == 2;
    Ok(Picture {
        width,
        height,
        maxval: if sixteen { 65535 } else { 255 },
        levels: widen(&buf, color)?,
        past_maxval: 0,
        jpeg: None,
    })
}

fn decode_jpeg(bytes: &[u8]) -> Result<Picture, String> {
    let jpeg = jpeg_tables(bytes)?;
    let decoder = JpegDecoder::new(Cursor::new(bytes)).map_err(|e| one_line("bad JPEG", &e))?;
    let (width, height, color, buf) = read_all(decoder, "JPEG")?;
    Ok(Picture {
        width,
        height,
        maxval: 255,
        levels: widen(&buf, color)?,
        past_maxval: 0,
        jpeg: Some(jpeg),
    })
}

/// The DC quantiser steps of a JPEG's components and its chroma subsampling, from its marker
/// segments (DQT, the quantisation tables; SOF, the frame's components and their tables).
fn jpeg_tables(bytes: &[u8]) -> Result<Jpeg, String> {
    let bad = |what: &str| format!("bad JPEG: {what}");
    let mut dc = [None::<u16>; 4];
    // (sampling factors, table) of each component, in the frame's order.
    let mut components = Vec::new();
    let mut at = 2;
    // The tables may come before or after the frame header; the scan's data follows both.
    while at + 4 <= bytes.len() && bytes[at + 1] != 0xDA {
        if bytes[at] != 0xFF {
            return Err(bad("a marker segment is cut short"));
        }
        let marker = bytes[at + 1];
        let len = usize::from(u16::from_be_bytes([bytes[at + 2], bytes[at + 3]]));
        let body = bytes
            .get(at + 4..at + 2 + len)
            .ok_or_else(|| bad("a marker segment runs past the end"))?;
        match marker {
            0xDB => {
                let mut t = body;
                while let Some((&pq_tq, rest)) = t.split_first() {
                    let wide = pq_tq >> 4 == 1;
                    let size = if wide { 128 } else { 64 };
                    let table = rest.get(..size).ok_or_else(|| bad("a short table"))?;
                    let first = if wide {
                        u16::from_be_bytes([table[0], table[1]])
                    } else {
                        u16::from(table[0])
                    };
                    dc[usize::from(pq_tq & 3)] = Some(first);
                    t = &rest[size..];
                }
            }
            // Baseline, extended and progressive frames.
            0xC0..=0xC2 => {
                let n = usize::from(*body.get(5).ok_or_else(|| bad("a short frame header"))?);
                for c in 0..n {
                    let comp = body
                        .get(6 + 3 * c..9 + 3 * c)
                        .ok_or_else(|| bad("a short frame header"))?;
                    components.push((comp[1], usize::from(comp[2] & 3)));
                }
            }
            0xC3 | 0xC5..=0xC7 | 0xCB | 0xCD..=0xCF => {
                return Err("a lossless or hierarchical JPEG: the check reads baseline and progressive JPEGs".into());
            }
            _ => {}
        }
        at += 2 + len;
    }
    let step = |c: &(u8, usize)| dc[c.1].ok_or_else(|| bad("a component's table is missing"));
    let luma = step(components.first().ok_or_else(|| bad("no frame header"))?)?;
    let mut chroma = 0;
    for c in components.iter().skip(1) {
        chroma = chroma.max(step(c)?);
    }
    let subsampled = components.iter().skip(1).any(|c| c.0 != components[0].0);
    Ok(Jpeg {
        steps: [luma, chroma],
        subsampled,
    })
}

/// Any grey or colour layout, 8 or 16 bits, as RGB values (alpha dropped, grey repeated).
fn widen(buf: &[u8], color: ColorType) -> Result<Vec<u16>, String> {
    let channels = usize::from(color.channel_count());
    let samples: Vec<u16> = match color.bytes_per_pixel() as usize / channels {
        1 => buf.iter().map(|&b| u16::from(b)).collect(),
        2 => buf
            .chunks_exact(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]))
            .collect(),
        _ => return Err(format!("unsupported sample layout {color:?}")),
    };
    let rgb = match channels {
        1 | 2 => samples
            .chunks_exact(channels)
            .flat_map(|p| [p[0], p[0], p[0]])
            .collect(),
        3 | 4 => samples
            .chunks_exact(channels)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect(),
        _ => return Err(format!("unsupported channel count {channels}")),
    };
    Ok(rgb)
}

/// Reads a whole file or standard input (`-`), refusing one far larger than any image the check
/// accepts could be.
pub fn read_input(path: &std::path::Path) -> Result<Vec<u8>, String> {
    // A P3 of the largest accepted image, at most 18 bytes a pixel, with room for comments.
    const MAX_BYTES: u64 = MAX_PIXELS * 3 * 6 + (1 << 20);
    let name = path.display();
    let mut bytes = Vec::new();
    let result = if path.as_os_str() == "-" {
        std::io::stdin()
            .lock()
            .take(MAX_BYTES + 1)
            .read_to_end(&mut bytes)
    } else {
        let file = std::fs::File::open(path).map_err(|e| format!("cannot open {name}: {e}"))?;
        std::io::BufReader::new(file)
            .take(MAX_BYTES + 1)
            .read_to_end(&mut bytes)
    };
    result.map_err(|e| format!("cannot read {name}: {e}"))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(format!("{name} is larger than any image the check accepts"));
    }
    Ok(bytes)
}
