//! Helpers shared by the workspace tests: a reviewable text summary of a rendered image, and
//! (in `stats`) the statistics of the accuracy tests.

pub mod bins;
pub mod dd;
pub mod scenes;
pub mod scripted;
pub mod stats;

use common::book::image::{Gamma, Image};
use common::plumbing::render::RenderSettings;
use std::fmt::Write;

/// Columns of the thumbnail in a snapshot.
pub const THUMB_COLS: u32 = 16;
/// Rows of the thumbnail in a snapshot.
pub const THUMB_ROWS: u32 = 8;

/// FNV-1a, 64-bit: a digest that pins every byte without a dependency.
#[must_use]
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The book's P3 text of an image.
#[must_use]
pub fn ppm_bytes(image: &Image, gamma: Gamma) -> Vec<u8> {
    let mut out = Vec::new();
    image.write_ppm(&mut out, gamma).expect("writing to memory");
    out
}

/// The mean 8-bit colour of each cell of a coarse grid, top row first, as `rrggbb` hex.
#[must_use]
pub fn thumbnail(image: &Image, gamma: Gamma) -> String {
    let (w, h) = (image.width(), image.height());
    let bytes = image.to_rgb8(gamma);
    let mut out = String::new();
    for ty in 0..THUMB_ROWS.min(h) {
        let (y0, y1) = (ty * h / THUMB_ROWS.min(h), (ty + 1) * h / THUMB_ROWS.min(h));
        let cells: Vec<String> = (0..THUMB_COLS.min(w))
            .map(|tx| {
                let (x0, x1) = (tx * w / THUMB_COLS.min(w), (tx + 1) * w / THUMB_COLS.min(w));
                let mut sum = [0u64; 3];
                for y in y0..y1 {
                    for x in x0..x1 {
                        let k = 3 * (y * w + x) as usize;
                        for c in 0..3 {
                            sum[c] += u64::from(bytes[k + c]);
                        }
                    }
                }
                let n = u64::from((y1 - y0) * (x1 - x0));
                format!("{:02x}{:02x}{:02x}", sum[0] / n, sum[1] / n, sum[2] / n)
            })
            .collect();
        writeln!(out, "{}", cells.join(" ")).unwrap();
    }
    out
}

/// The snapshot text of a render: its settings, a digest of its PPM, and a thumbnail.
#[must_use]
pub fn summary(settings: &RenderSettings, image: &Image, gamma: Gamma) -> String {
    let ppm = ppm_bytes(image, gamma);
    format!(
        "size: {}x{}\nsampling: {:?}\nseed: {}\ngamma: {:?}\nppm fnv1a64: {:016x}\n\
         thumbnail {}x{} (mean 8-bit rrggbb per cell, top row first):\n{}",
        image.width(),
        image.height(),
        settings.sampling,
        settings.seed,
        gamma,
        fnv1a64(&ppm),
        THUMB_COLS,
        THUMB_ROWS,
        thumbnail(image, gamma),
    )
}

/// The largest difference in any channel between two P3 files of the same size, and how many
/// channels differ at all; panics if the headers differ.
#[must_use]
pub fn ppm_difference(a: &[u8], b: &[u8]) -> (u32, usize) {
    let parse = |t: &[u8]| -> Vec<u32> {
        std::str::from_utf8(t)
            .expect("P3 is text")
            .split_whitespace()
            .skip(1)
            .map(|w| w.parse().expect("P3 numbers"))
            .collect()
    };
    let (a, b) = (parse(a), parse(b));
    assert_eq!(a[..3], b[..3], "image headers differ");
    assert_eq!(a.len(), b.len(), "pixel counts differ");
    let diffs = a[3..].iter().zip(&b[3..]).map(|(x, y)| x.abs_diff(*y));
    diffs.fold((0, 0), |(max, n), d| (max.max(d), n + usize::from(d > 0)))
}

/// The path of a workspace binary, built on first use in the profile these tests run in.
///
/// `cargo test` builds the binaries of only the package under test, so the chapters' and
/// `merge` are built here, once per test process, sharing the test build's dependencies.
///
/// The build names this test's own target too (built already, so nothing to do): that turns on
/// this package's dev-dependencies, so their features reach the shared dependencies as in the
/// test build. Without it `once_cell` resolves differently (insta asks for its defaults), and a
/// cold `cargo test` compiled tempfile, common and every chapter a second time.
#[must_use]
pub fn binary(name: &str) -> std::path::PathBuf {
    static PROFILE_DIR: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    let dir = PROFILE_DIR.get_or_init(|| {
        // target/<profile>/deps/<this test's name>-<hash>
        let exe = std::env::current_exe().expect("the test's own path");
        let profile_dir = exe.parent().and_then(std::path::Path::parent).unwrap();
        let profile = match profile_dir.file_name().and_then(|n| n.to_str()) {
            Some("release") => "release",
            _ => "test",
        };
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap();
        let own = exe
            .file_stem()
            .and_then(|n| n.to_str())
            .and_then(|n| n.rsplit_once('-'))
            .map(|(name, _)| name.to_owned())
            // This package's test binaries (`Cargo.toml`).
            .filter(|name| ["all", "allocation"].contains(&name.as_str()));
        let mut build = std::process::Command::new(cargo);
        build
            .current_dir(root)
            .args(["build", "--quiet", "--profile", profile, "--bins"]);
        if let Some(own) = own {
            build.args(["-p", "weekend-tests", "--test", &own]);
        }
        let out = build
            .args([
                "-p",
                "common",
                "-p",
                "ch01-output-image",
                "-p",
                "ch05-normals",
            ])
            .args([
                "-p",
                "ch06-antialiasing",
                "-p",
                "ch07-diffuse",
                "-p",
                "ch10-camera",
            ])
            .args(["-p", "ch12-cover", "--target-dir"])
            .arg(profile_dir.parent().unwrap())
            .output()
            .expect("running cargo build");
        assert!(
            out.status.success(),
            "cargo build failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        profile_dir.to_owned()
    });
    dir.join(format!("{name}{}", std::env::consts::EXE_SUFFIX))
}

/// Every file under `dir` (names relative to it) with its bytes, to show nothing changed.
#[must_use]
pub fn files(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    let mut out = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("a readable directory") {
            let path = entry.expect("a directory entry").path();
            let name = path.strip_prefix(dir).unwrap().display().to_string();
            if path.is_dir() {
                out.insert(format!("{name}/"), Vec::new());
                stack.push(path);
            } else {
                out.insert(name, std::fs::read(&path).expect("a readable file"));
            }
        }
    }
    out
}

/// Compiles the independent reference program `tests/reference/<stem>.cc` with the system's C++
/// compiler (`$CXX`, else `c++`) into `out_dir`, and returns the executable's path.
///
/// Floating-point contraction is off so the program's float32 arithmetic is the book's, one
/// rounding per operation.
#[must_use]
pub fn compile_reference(stem: &str, out_dir: &std::path::Path) -> std::path::PathBuf {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("reference")
        .join(format!("{stem}.cc"));
    let exe = out_dir.join(stem);
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    let status = std::process::Command::new(&cxx)
        .args(["-O2", "-ffp-contract=off", "-o"])
        .arg(&exe)
        .arg(&src)
        .status()
        .unwrap_or_else(|e| panic!("this test needs a C++ compiler ({cxx}): {e}"));
    assert!(status.success(), "compiling {}", src.display());
    exe
}
