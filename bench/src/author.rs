//! Chapter 12 (beyond the book): the author's own 2016 program (`main.cc` of
//! `petershirley/raytracinginoneweekend` at aa4e58f) at other settings than its own. Its size,
//! samples and seed are constants in `main`; a copy is built with them read from the command
//! line instead, every other line as he wrote it, so it can be measured at the settings ours is.

use crate::cxx::compile;
use common::book::image::Image;
use common::book::vec3::Color;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The edits, each of a text that must occur exactly once in his `main.cc`: the settings from
/// the command line (`nx ny ns seed`), and `drand48` seeded after the scene is drawn, so that
/// every seed renders his scene.
const EDITS: [(&str, &str); 5] = [
    ("int main() {", "int main(int argc, char** argv) {"),
    ("int nx = 1200;", "int nx = atoi(argv[1]);"),
    ("int ny = 800;", "int ny = atoi(argv[2]);"),
    ("int ns = 10;", "int ns = atoi(argv[3]);"),
    (
        "world = random_scene();",
        "world = random_scene();\n    srand48(atol(argv[4]));",
    ),
];

/// The author's program, built with its settings on the command line (removed when dropped).
#[derive(Debug)]
pub struct AuthorProgram(PathBuf);

impl AuthorProgram {
    /// Builds the edited copy of `main_cc` (his headers are found beside it) with `$CXX`
    /// (default `c++`) `-O3 -march=native`, as his program is timed at its own settings; or
    /// says why it could not.
    pub fn build(main_cc: &Path) -> Result<AuthorProgram, String> {
        let text =
            std::fs::read_to_string(main_cc).map_err(|e| format!("{}: {e}", main_cc.display()))?;
        let mut edited = format!("#include <cstdlib>\n{text}");
        for (from, to) in EDITS {
            if edited.matches(from).count() != 1 {
                return Err(format!(
                    "{} is not the program of aa4e58f: `{from}` is not there exactly once",
                    main_cc.display()
                ));
            }
            edited = edited.replacen(from, to, 1);
        }
        let src = std::env::temp_dir().join(format!("weekend-author-{}.cc", std::process::id()));
        std::fs::write(&src, edited).map_err(|e| format!("{}: {e}", src.display()))?;
        let built = compile(&src, "weekend-author-edited", main_cc.parent())
            .map_err(|e| format!("{e} (the edited copy of {})", main_cc.display()));
        let _ = std::fs::remove_file(&src);
        built.map(AuthorProgram)
    }

    /// His cover at `width` x `height`, `samples` spp, `drand48` seeded with `seed` after the
    /// scene: the picture he writes (gamma 2, `int(255.99·c)`), as values in [0, 1], and the
    /// wall seconds of the whole process.
    pub fn render(
        &self,
        width: u32,
        height: u32,
        samples: u32,
        seed: u32,
    ) -> Result<(Image, f64), String> {
        let start = Instant::now();
        let out = Command::new(&self.0)
            .args([width, height, samples, seed].map(|n| n.to_string()))
            .output()
            .map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        if !out.status.success() {
            return Err(format!("the author's program exited with {}", out.status));
        }
        let ppm = String::from_utf8_lossy(&out.stdout);
        parse_p3(&ppm, width, height).map(|image| (image, seconds))
    }
}

impl Drop for AuthorProgram {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// A plain PPM (`P3`, maximum 255) of `width` x `height`, top row first, as values in [0, 1].
pub fn parse_p3(ppm: &str, width: u32, height: u32) -> Result<Image, String> {
    let mut words = ppm.split_whitespace();
    let header: Vec<&str> = words.by_ref().take(4).collect();
    let expected = [
        "P3".to_string(),
        width.to_string(),
        height.to_string(),
        "255".into(),
    ];
    if header != expected {
        return Err(format!("not a {width}x{height} P3 picture: {header:?}"));
    }
    let values: Vec<f64> = words
        .map(|w| w.parse::<u8>().map(|b| f64::from(b) / 255.0))
        .collect::<Result<_, _>>()
        .map_err(|e| format!("a value that is not a byte: {e}"))?;
    if values.len() != 3 * (width * height) as usize {
        return Err(format!(
            "{} values for {width}x{height} pixels",
            values.len()
        ));
    }
    let pixels = values
        .chunks_exact(3)
        .map(|c| Color::new(c[0], c[1], c[2]))
        .collect();
    Ok(Image::from_pixels(width, height, pixels))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plain_ppm_reads_as_fractions_of_255() {
        let image = parse_p3("P3\n2 1\n255\n255 0 51\n0 0 0\n", 2, 1).unwrap();
        assert_eq!(image.get(0, 0), Color::new(1.0, 0.0, 0.2));
        assert!(parse_p3("P3\n2 1\n255\n255 0 51\n", 2, 1).is_err());
        assert!(parse_p3("P3\n1 2\n255\n1 2 3 4 5 6\n", 2, 1).is_err());
        assert!(parse_p3("P3\n2 1\n255\n1 2 3 4 5 256\n", 2, 1).is_err());
    }
}
