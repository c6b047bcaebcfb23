//! Converged reference images, rendered once and kept in `target/weekend-bench/` as raw
//! little-endian `f64` triples, so the charts and the figures do not render them every run.

use common::book::image::Image;
use common::book::vec3::Color;
use std::path::{Path, PathBuf};

/// Where the cache lives: `target/weekend-bench/` (or under `CARGO_TARGET_DIR`).
#[must_use]
pub fn dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(
            || Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"),
            PathBuf::from,
        )
        .join("weekend-bench")
}

/// The `w` × `h` image cached as `name`, or `render()`'s, which is then cached (through a
/// temporary file and a rename, so never half-written; a failure to cache is said, not fatal).
pub fn cached(name: &str, w: u32, h: u32, render: impl FnOnce() -> Image) -> Image {
    let Ok(image) = try_cached(name, w, h, || Ok::<_, std::convert::Infallible>(render()));
    image
}

/// As [`cached`], for a render that may fail: its error is returned and nothing is cached.
pub fn try_cached<E>(
    name: &str,
    w: u32,
    h: u32,
    render: impl FnOnce() -> Result<Image, E>,
) -> Result<Image, E> {
    let path = dir().join(name);
    if let Ok(bytes) = std::fs::read(&path)
        && bytes.len() == 24 * (w * h) as usize
    {
        let v: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
            .collect();
        let pixels = v
            .chunks_exact(3)
            .map(|c| Color::new(c[0], c[1], c[2]))
            .collect();
        return Ok(Image::from_pixels(w, h, pixels));
    }
    let image = render()?;
    let bytes: Vec<u8> = image
        .pixels()
        .iter()
        .flat_map(|c| [c.x, c.y, c.z])
        .flat_map(f64::to_le_bytes)
        .collect();
    let temp = path.with_extension("tmp");
    let written = std::fs::create_dir_all(dir())
        .and_then(|()| std::fs::write(&temp, bytes))
        .and_then(|()| std::fs::rename(&temp, &path));
    if let Err(e) = written {
        eprintln!("  not cached: {e}");
    }
    Ok(image)
}
