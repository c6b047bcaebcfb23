//! The later editions' generators and cover (`common::editions`): glibc's `rand()` against the
//! C library itself, and the v3 and v4 covers, sphere for sphere and bit for bit, against the
//! layouts their own programs print (`docs/editions/layouts/`).

use common::book::sphere::Sphere;
use common::book::vec3::Vec3;
use common::editions::cover::{Surface, layout};
use common::editions::crt::{GlibcRand, MsvcRand};
use std::path::Path;
use std::process::Command;
use weekend_tests::compile_reference;

fn layouts() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/editions/layouts")
}

/// One sphere as the layout files print it: `index cx cy cz radius material params`.
fn parse(line: &str) -> Sphere<Surface> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let n = |k: usize| -> f64 { words[k].parse().unwrap_or_else(|e| panic!("{line}: {e}")) };
    let colour = || Vec3::new(n(6), n(7), n(8));
    let surface = match words[5] {
        "lambertian" => Surface::Diffuse(colour()),
        "metal" => {
            assert_eq!(words[9], "fuzz", "{line}");
            Surface::Metal(colour(), n(10))
        }
        "dielectric" => Surface::Glass(n(6)),
        other => panic!("{line}: no material {other}"),
    };
    Sphere::with_material(Vec3::new(n(1), n(2), n(3)), n(4), surface)
}

/// The spheres of a layout file, and the `rand()` value it says comes next.
fn layout_file(name: &str) -> (Vec<Sphere<Surface>>, u32) {
    let text = std::fs::read_to_string(layouts().join(name)).unwrap();
    let balls = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(parse)
        .collect();
    let next = text
        .lines()
        .find_map(|l| l.strip_prefix("# next rand() after layout: "))
        .and_then(|rest| rest.split_whitespace().next())
        .map(|v| v.parse().unwrap())
        .expect("the file says the next rand()");
    (balls, next)
}

#[test]
fn glibc_rand_is_the_c_librarys() {
    if !cfg!(all(target_os = "linux", target_env = "gnu")) {
        eprintln!("not glibc: the C library's rand() is another generator here");
        return;
    }
    let exe = compile_reference("crt_rand", Path::new(env!("CARGO_TARGET_TMPDIR")));
    let out = Command::new(exe).arg("100000").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut values = text.lines().map(|l| l.parse::<u32>().unwrap());
    assert_eq!(values.next(), Some(GlibcRand::MAX), "RAND_MAX");
    let mut ours = GlibcRand::new();
    let mut count = 0;
    for (k, theirs) in values.enumerate() {
        assert_eq!(ours.next_u32(), theirs, "value {k}");
        count += 1;
    }
    assert_eq!(count, 100_000);
}

#[test]
fn msvc_rand_gives_its_documented_first_values() {
    // The first values of an unseeded program, as Microsoft's C library documents them.
    let mut m = MsvcRand::new();
    let first: Vec<u32> = (0..5).map(|_| m.next_u32()).collect();
    assert_eq!(first, [41, 18467, 6334, 26500, 19169]);
}

#[test]
fn the_v3_and_v4_covers_are_laid_out_as_their_programs_lay_them_out() {
    for file in ["v3-cover-layout.txt", "v4-cover-layout.txt"] {
        let (theirs, next) = layout_file(file);
        let mut rand = GlibcRand::new();
        let ours = layout(&mut || rand.next_f64());
        assert_eq!(ours.len(), theirs.len(), "{file}: sphere count");
        for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            // Bit for bit: the files print every double to 17 digits, which reads back exactly.
            assert_eq!(a, b, "{file}: sphere {k}");
        }
        // The layout took as many draws as the program's: the pixels start where its do.
        assert_eq!(rand.next_u32(), next, "{file}: the next rand()");
    }
}

#[test]
fn the_published_covers_layout_is_microsofts_rand_drawn_the_same_way() {
    // A model's output, not a program's (docs/editions/disagreements.md says how the
    // published covers were found to show it); the same rules with the other generator.
    let (theirs, next) = layout_file("msvc-model-cover-layout.txt");
    let mut rand = MsvcRand::new();
    let ours = layout(&mut || rand.next_f64());
    assert_eq!(ours, theirs);
    assert_eq!(rand.next_u32(), next);
    // And the two generators' layouts differ, down to the sphere count.
    let mut glibc = GlibcRand::new();
    assert_ne!(layout(&mut || glibc.next_f64()).len(), ours.len());
}
