//! Bad input, end to end: each mistake is one line on stderr in one pattern, `error: --flag VALUE:
//! what is allowed`, exit status 2, nothing on stdout, and no file created or changed.

use std::path::Path;
use std::process::Command;
use weekend_tests::{binary, files};

/// The bytes of the good image already at the output path, which no mistake may touch.
const EXISTING: &[u8] = b"P3\n1 1\n255\n1 2 3\n";

/// A mistake: the program, its arguments, and what its error line must contain.
struct Case {
    bin: &'static str,
    args: &'static [&'static str],
    /// Add `-o existing.ppm`, so the case also shows a good file survives it.
    to_existing: bool,
    says: &'static [&'static str],
}

const fn case(
    bin: &'static str,
    args: &'static [&'static str],
    to_existing: bool,
    says: &'static [&'static str],
) -> Case {
    Case {
        bin,
        args,
        to_existing,
        says,
    }
}

const CH6: &str = "ch06-antialiasing";
const SIDE: &str = "a whole number from 1 to 65536";
const SAMPLES: &str = "a whole number from 1 to 16777216";
const SEED: &str = "a whole number from 0 to 18446744073709551615";
const SHARD: &str = "INDEX from 0 to COUNT-1";

const CASES: &[Case] = &[
    case(CH6, &["--width", "0"], true, &["--width 0: ", SIDE]),
    case(CH6, &["--width", "-5"], true, &["--width -5: ", SIDE]),
    case(CH6, &["--width", "abc"], true, &["--width abc: ", SIDE]),
    case(CH6, &["--width", "70000"], true, &["--width 70000: ", SIDE]),
    case(CH6, &["--height", "0"], true, &["--height 0: ", SIDE]),
    case(CH6, &["--height", "-1"], true, &["--height -1: ", SIDE]),
    case(CH6, &["--height", "1e3"], true, &["--height 1e3: ", SIDE]),
    case(
        CH6,
        &["--width", "65536", "--height", "65536"],
        true,
        &[
            "--width 65536 --height 65536",
            "would not fit in memory",
            "at most 67108864",
        ],
    ),
    case(CH6, &["--samples", "0"], true, &["--samples 0: ", SAMPLES]),
    case(
        CH6,
        &["--samples", "-3"],
        true,
        &["--samples -3: ", SAMPLES],
    ),
    case(
        CH6,
        &["--samples", "many"],
        true,
        &["--samples many: ", SAMPLES],
    ),
    case(
        CH6,
        &["-s", "16777217"],
        true,
        &["--samples 16777217: ", SAMPLES],
    ),
    case(CH6, &["--seed", "abc"], true, &["--seed abc: ", SEED]),
    case(
        CH6,
        &["--sampler", "halton"],
        true,
        &[
            "--sampler halton: ",
            "expected one of random, stratified, sobol",
        ],
    ),
    case(CH6, &["--seed", "-1"], true, &["--seed -1: ", SEED]),
    case(
        CH6,
        &["--seed", "18446744073709551616"],
        true,
        &["--seed 18446744073709551616: ", SEED],
    ),
    case(
        CH6,
        &["--threads", "5000"],
        true,
        &["--threads 5000: ", "from 0 to 1024"],
    ),
    case(
        CH6,
        &["-o", "image.jpg"],
        false,
        &[
            "--output image.jpg",
            "unknown extension",
            "use .ppm, .png or .pfm",
        ],
    ),
    case(
        CH6,
        &["-o", "image"],
        false,
        &[
            "--output image:",
            "unknown extension",
            "use .ppm, .png or .pfm",
        ],
    ),
    case(
        CH6,
        &["-o", "missing/image.png"],
        false,
        &[
            "--output missing/image.png",
            "directory missing does not exist",
            "create it",
        ],
    ),
    case(
        CH6,
        &["-o", "existing.ppm/image.png"],
        false,
        &[
            "--output existing.ppm/image.png",
            "is not a directory",
            "inside a directory",
        ],
    ),
    // Not writable even for root, who ignores permission bits.
    case(
        CH6,
        &["-o", "/proc/weekend.png"],
        false,
        &[
            "--output /proc/weekend.png: no file can be made in directory /proc",
            "name a directory you can write to",
        ],
    ),
    case(
        CH6,
        &["-o", "adir.png"],
        false,
        &[
            "--output adir.png: is a directory",
            "such as adir.png/image.png",
        ],
    ),
    case(
        CH6,
        &["--bogus"],
        true,
        &["--bogus: no such flag", "--help lists the flags"],
    ),
    case(
        CH6,
        &["--widht", "10"],
        true,
        &["--widht: no such flag", "did you mean --width?"],
    ),
    case(
        CH6,
        &["stray"],
        true,
        &["stray: unexpected argument", "--help lists the flags"],
    ),
    case(CH6, &["--width"], true, &["--width: needs a value", SIDE]),
    case(
        CH6,
        &["--shard", "4/4", "-o", "s.pfm"],
        false,
        &["--shard 4/4: ", SHARD],
    ),
    case(
        CH6,
        &["--shard", "x/4", "-o", "s.pfm"],
        false,
        &["--shard x/4: ", SHARD],
    ),
    // Conflicts: a shard is for merging, so it must keep the linear colour; a flag given twice.
    case(
        CH6,
        &["--shard", "1/4"],
        true,
        &[
            "--shard 1/4: ",
            "needs --output ending in .pfm",
            "not 'existing.ppm'",
        ],
    ),
    case(
        CH6,
        &["--shard", "1/4"],
        false,
        &["--shard 1/4: ", "ending in .pfm", "not stdout"],
    ),
    case(
        CH6,
        &["-o", "a.ppm", "-o", "b.ppm"],
        false,
        &["--output: given more than once", "give each flag once"],
    ),
    case(
        "ch05-normals",
        &["--scene", "nope"],
        true,
        &["--scene nope: ", "expected one of single, world"],
    ),
    // Chapter 1 does not sample.
    case(
        "ch01-output-image",
        &["--samples", "10"],
        true,
        &[
            "--samples: this chapter does not sample",
            "chapters 6 to 12",
        ],
    ),
    case(
        "ch07-diffuse",
        &["--diffuse", "cosine"],
        true,
        &["--diffuse cosine: ", "expected one of in-ball, lambertian"],
    ),
    case(
        "ch10-camera",
        &["--scene", "wide"],
        true,
        &["--scene wide: ", "expected one of fov, look-at, zoom"],
    ),
    case(
        "ch12-cover",
        &["--scene-seed", "-1"],
        true,
        &["--scene-seed -1: ", SEED],
    ),
    case(
        "ch12-cover",
        &["--grid", "0"],
        true,
        &["--grid 0: ", "expected a whole number from 1 to 1000"],
    ),
    // The one side given keeps the chapter's 2:1 shape, so the other is too long.
    case(
        CH6,
        &["--height", "40000"],
        true,
        &["--height 40000 (so --width 80000): ", "at most 67108864"],
    ),
    // Common slips, each with its hint.
    case(
        CH6,
        &["out.png"],
        false,
        &["out.png: unexpected argument", "use -o out.png"],
    ),
    case(
        CH6,
        &["-o", "new/"],
        false,
        &["--output new/: names a directory", "such as new/image.png"],
    ),
    case(
        "ch05-normals",
        &["--seed", "3"],
        true,
        &["--seed: this chapter does not sample", "chapters 6 to 12"],
    ),
    // A mistake of another chapter's, and showing and fixing one at once.
    case(
        "ch07-diffuse",
        &["--bug", "fuzz-absorbed"],
        true,
        &["--bug fuzz-absorbed: ", "chapter 7 shows acne"],
    ),
    case(
        "ch07-diffuse",
        &["--bug", "acne", "--fix", "acne"],
        true,
        &["--bug: cannot be used with --fix", "give one of them"],
    ),
];

/// Runs `bin` in `dir` and checks the mistake's promises; returns its error line.
fn refused(dir: &Path, bin: &str, args: &[&str], says: &[&str]) -> String {
    let before = files(dir);
    let out = Command::new(binary(bin))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("running the binary");
    let stderr = String::from_utf8(out.stderr).expect("UTF-8 on stderr");
    let shown = format!("{bin} {}", args.join(" "));
    assert_eq!(
        out.status.code(),
        Some(2),
        "{shown}: status; stderr {stderr}"
    );
    assert!(out.stdout.is_empty(), "{shown}: wrote to stdout");
    assert_eq!(stderr.lines().count(), 1, "{shown}: not one line: {stderr}");
    assert!(
        stderr.ends_with('\n') && stderr.starts_with("error: "),
        "{shown}: {stderr}"
    );
    for part in says {
        assert!(stderr.contains(part), "{shown}: {stderr:?} lacks {part:?}");
    }
    assert_one_voice(&stderr, args, &shown);
    assert!(files(dir) == before, "{shown}: changed the directory");
    stderr.trim_end().to_owned()
}

/// Every refusal says `error: SUBJECT: what is allowed`, where the subject is what the user got
/// wrong: a flag as typed (`--width 0`, `--width`), an argument given (`out.png`), or a shard.
fn assert_one_voice(stderr: &str, args: &[&str], shown: &str) {
    let line = stderr
        .trim_end()
        .strip_prefix("error: ")
        .unwrap_or_default();
    let (subject, what) = line
        .split_once(": ")
        .unwrap_or_else(|| panic!("{shown}: no 'SUBJECT: ' in {stderr:?}"));
    let first = subject.split(' ').next().unwrap_or_default();
    let named = first.starts_with("--")
        || args.contains(&first)
        || args.iter().any(|a| subject == format!("shard {a}"))
        || subject == "SHARD.pfm";
    assert!(
        named,
        "{shown}: the subject {subject:?} is not what was given"
    );
    // Clap's own spellings (`'--width <PIXELS>'`, `invalid value`) are not the pattern.
    assert!(
        !subject.contains(['<', '\'']) && !line.contains("invalid value"),
        "{shown}: {stderr:?}"
    );
    assert!(!what.is_empty(), "{shown}: says nothing after the subject");
}

fn scratch() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary directory");
    std::fs::write(dir.path().join("existing.ppm"), EXISTING).unwrap();
    std::fs::create_dir(dir.path().join("adir.png")).unwrap();
    dir
}

#[test]
fn every_chapter_mistake_is_one_line_and_touches_nothing() {
    assert!(CASES.len() >= 20);
    let dir = scratch();
    for c in CASES {
        let mut args = c.args.to_vec();
        if c.to_existing {
            args.extend(["-o", "existing.ppm"]);
        }
        let line = refused(dir.path(), c.bin, &args, c.says);
        eprintln!("{} {}\n    {line}", c.bin, args.join(" "));
    }
    assert_eq!(
        std::fs::read(dir.path().join("existing.ppm")).unwrap(),
        EXISTING
    );
}

#[test]
fn every_merge_mistake_is_one_line_and_touches_nothing() {
    let dir = scratch();
    let d = dir.path();
    let render = |args: &[&str]| {
        let out = Command::new(binary(CH6))
            .args(["--samples", "2"])
            .args(args)
            .current_dir(d)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    render(&[
        "--width", "8", "--height", "4", "--shard", "0/2", "-o", "a.pfm",
    ]);
    render(&[
        "--width", "8", "--height", "4", "--shard", "1/2", "-o", "b.pfm",
    ]);
    render(&[
        "--width",
        "6",
        "--height",
        "4",
        "--shard",
        "1/2",
        "-o",
        "small.pfm",
    ]);
    render(&[
        "--width",
        "8",
        "--height",
        "4",
        "--seed",
        "9",
        "-o",
        "other.pfm",
    ]);
    // Another scene's shard: the same pixels, recorded as rendered by another program.
    let meta = std::fs::read_to_string(d.join("other.pfm.meta")).unwrap();
    let meta = meta.replace("scene: ch06-antialiasing", "scene: ch07-diffuse");
    std::fs::write(d.join("other.pfm.meta"), meta).unwrap();
    std::fs::copy(d.join("a.pfm"), d.join("bare.pfm")).unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["a.pfm", "small.pfm"],
            &["shard small.pfm: is 6x4 but a.pfm is 8x4", "one size"],
        ),
        (
            &["a.pfm", "other.pfm"],
            &["shard other.pfm: renders 'ch07-diffuse", "one scene"],
        ),
        (
            &["a.pfm", "b.pfm", "a.pfm"],
            &["shard a.pfm: holds the same samples as a.pfm", "--shard"],
        ),
        (
            &["a.pfm", "bare.pfm"],
            &[
                "shard bare.pfm: cannot read its record bare.pfm.meta",
                "--shard K/N",
            ],
        ),
        (
            &["existing.ppm"],
            &["shard existing.ppm: not a PFM file", "PF or Pf"],
        ),
        (&["a.pfm", "gone.pfm"], &["shard gone.pfm: cannot read"]),
        (&[], &["SHARD.pfm: required, and none was given"]),
    ];
    for (args, says) in cases {
        let mut args = args.to_vec();
        args.extend(["-o", "existing.ppm"]);
        let line = refused(d, "merge", &args, says);
        eprintln!("merge {}\n    {line}", args.join(" "));
    }
    let line = refused(
        d,
        "merge",
        &["-o", "m.jpg", "a.pfm"],
        &["--output m.jpg: unknown extension"],
    );
    eprintln!("merge -o m.jpg a.pfm\n    {line}");
}
