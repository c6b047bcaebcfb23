//! The command line a newcomer meets, end to end through the real binaries: no image scrolled
//! onto a terminal, `-o -` for stdout, one side keeping the picture's shape, the defaults in
//! `--help`, the line saying where the image went, `--quiet`, completions and the man page.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use weekend_tests::{binary, files};

const CH6: &str = "ch06-antialiasing";

/// Runs `bin` with `args` in `dir`, stdout and stderr piped.
fn run(dir: &Path, bin: &str, args: &[&str]) -> Output {
    Command::new(binary(bin))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .expect("running the binary")
}

/// Runs `bin` with stdin, stdout and stderr on a pseudo-terminal (util-linux's `script`); returns
/// the exit status and what the terminal showed.
fn on_terminal(dir: &Path, bin: &str, args: &[&str], env: &[(&str, &str)]) -> (i32, String) {
    let line = std::iter::once(binary(bin).display().to_string())
        .chain(args.iter().map(|a| (*a).to_owned()))
        .collect::<Vec<_>>()
        .join(" ");
    let out = Command::new("script")
        .args(["-qec", &line, "/dev/null"])
        .envs(env.iter().copied())
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .expect("this test needs `script` (util-linux) for a pseudo-terminal");
    let shown = String::from_utf8(out.stdout).expect("UTF-8 on the terminal");
    (out.status.code().expect("an exit status"), shown)
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).expect("UTF-8 on stderr")
}

/// The width and height in a PNG's header.
fn png_size(path: &Path) -> (u32, u32) {
    let image = image::open(path).expect("a PNG");
    (image.width(), image.height())
}

#[test]
fn a_terminal_on_stdout_gets_one_line_and_no_image() {
    let dir = tempfile::tempdir().unwrap();
    let before = files(dir.path());
    for bin in [CH6, "ch01-output-image", "ch12-cover"] {
        let (status, shown) = on_terminal(dir.path(), bin, &["--width", "8"], &[]);
        assert_eq!(status, 2, "{bin}: {shown}");
        // The terminal ends lines with \r\n, and `error:` is red and bold there, as clap's is.
        assert_eq!(
            shown,
            "\x1b[1;31merror:\x1b[0m stdout is a terminal: add > image.ppm, or -o image.png\r\n",
            "{bin}"
        );
    }
    let (status, shown) = on_terminal(dir.path(), CH6, &[], &[("NO_COLOR", "1")]);
    assert_eq!(status, 2);
    assert_eq!(
        shown,
        "error: stdout is a terminal: add > image.ppm, or -o image.png\r\n"
    );
    assert!(files(dir.path()) == before, "a file was written");
    // Asked for explicitly, stdout is written even on a terminal.
    let (status, shown) = on_terminal(
        dir.path(),
        "ch01-output-image",
        &["--width", "2", "--height", "1", "-o", "-"],
        &[],
    );
    assert_eq!(status, 0, "{shown}");
    assert!(shown.contains("P3\r\n2 1\r\n255\r\n"), "{shown:?}");
    // On a terminal, and only there, a progress bar comes first (then is cleared).
    assert!(shown.starts_with("00:00:00 [") && shown.contains(" 1/1 rows, eta "));
}

#[test]
fn dash_is_stdout_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--width", "16", "--height", "8", "--samples", "4"];
    let piped = run(dir.path(), CH6, &args);
    let dash = run(dir.path(), CH6, &[&args[..], &["-o", "-"]].concat());
    assert!(piped.status.success() && dash.status.success());
    assert!(piped.stdout.starts_with(b"P3\n16 8\n255\n"));
    assert_eq!(piped.stdout, dash.stdout);
    assert!(stderr(&dash).starts_with("wrote stdout: 16x8, 4 spp, seed 0: "));
}

#[test]
fn one_side_keeps_the_chapters_shape_and_two_are_taken_as_given() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: &[(&str, &[&str], (u32, u32))] = &[
        ("ch12-cover", &["--width", "300"], (300, 200)),
        ("ch12-cover", &["--height", "40"], (60, 40)),
        (CH6, &["--width", "30"], (30, 15)),
        (CH6, &["--height", "7"], (14, 7)),
        (CH6, &["--width", "9", "--height", "9"], (9, 9)),
        // Rounded to the nearest pixel, never below one.
        (CH6, &["--width", "1"], (1, 1)),
    ];
    for (bin, args, (w, h)) in cases {
        let out = run(
            d,
            bin,
            &[*args, &["--samples", "1", "-o", "image.png"]].concat(),
        );
        let said = stderr(&out);
        assert!(out.status.success(), "{bin} {args:?}: {said}");
        assert_eq!(png_size(&d.join("image.png")), (*w, *h), "{bin} {args:?}");
        // The statistics line says where the image went.
        let head = format!("wrote image.png: {w}x{h}, 1 spp, seed 0: ");
        assert!(said.starts_with(&head), "{bin} {args:?}: {said}");
    }
}

#[test]
fn help_shows_each_chapters_defaults() {
    let dir = tempfile::tempdir().unwrap();
    let help = |bin: &str| String::from_utf8(run(dir.path(), bin, &["-h"]).stdout).unwrap();
    let cover = help("ch12-cover");
    assert!(
        cover.contains("Image width in pixels [default: 1200;"),
        "{cover}"
    );
    assert!(
        cover.contains("Image height in pixels [default: 800;"),
        "{cover}"
    );
    assert!(cover.contains("Samples per pixel [default: 10]"), "{cover}");
    let six = help(CH6);
    assert!(
        six.contains("Image width in pixels [default: 200;"),
        "{six}"
    );
    assert!(six.contains("Samples per pixel [default: 100]"), "{six}");
    assert!(!six.contains("the chapter's]"), "{six}");
}

#[test]
fn the_statistics_line_says_what_was_done() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let line = |bin: &str, args: &[&str]| {
        let out = run(d, bin, args);
        assert!(out.status.success(), "{bin}: {}", stderr(&out));
        stderr(&out)
    };
    // Chapter 1 traces no ray and takes no sample: it says so, and no rays or seed.
    let one = line("ch01-output-image", &["-o", "one.ppm"]);
    assert!(
        one.starts_with("wrote one.ppm: 200x100, one sample at each pixel's corner: "),
        "{one}"
    );
    assert!(
        !one.contains("rays") && !one.contains("seed") && !one.contains("non-finite"),
        "{one}"
    );
    assert_eq!(one.lines().count(), 1);
    // Chapter 5 traces one ray a pixel; the count is grouped in thousands.
    let five = line("ch05-normals", &["-o", "five.png"]);
    assert!(five.contains(", 20 000 rays, "), "{five}");
    let shard = |k| {
        let name = format!("s{k}.pfm");
        let args = ["--width", "8", "--height", "4", "-s", "2", "--shard"];
        line(
            CH6,
            &[&args[..], &[&format!("{k}/2"), "-o", &name]].concat(),
        )
    };
    let s0 = shard(0);
    assert!(
        s0.starts_with("wrote s0.pfm: 8x4, 2 spp, seed 0, shard 0/2: "),
        "{s0}"
    );
    assert!(!s0.contains("non-finite"), "a clean render: {s0}");
    shard(1);
    let merged = line("merge", &["-o", "m.png", "s0.pfm", "s1.pfm"]);
    assert_eq!(
        merged,
        "wrote m.png: merged 2 shards of ch06-antialiasing 0.1.0: 8x4, 4 spp\n"
    );
}

#[test]
fn quiet_prints_nothing_but_writes_the_image() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (bin, args) in [
        (CH6, &["-q", "--width", "8", "-s", "2", "-o", "q.png"][..]),
        ("ch05-normals", &["--quiet", "-o", "q.ppm"][..]),
    ] {
        let out = run(d, bin, args);
        assert!(out.status.success());
        assert_eq!(stderr(&out), "", "{bin}");
    }
    assert_eq!(png_size(&d.join("q.png")), (8, 4));
    assert!(
        std::fs::read(d.join("q.ppm"))
            .unwrap()
            .starts_with(b"P3\n200 100\n")
    );
    let quiet_merge = run(d, "merge", &["-q", "-o", "-", "missing.pfm"]);
    assert_eq!(quiet_merge.status.code(), Some(2), "errors are still said");
    assert!(stderr(&quiet_merge).starts_with("error: shard missing.pfm: cannot read"));
}

#[test]
fn completions_and_the_man_page_come_from_the_flags() {
    let dir = tempfile::tempdir().unwrap();
    for (shell, mark) in [
        ("bash", "complete -F"),
        ("zsh", "#compdef"),
        ("fish", "complete -c"),
    ] {
        for bin in [CH6, "merge"] {
            let out = run(dir.path(), bin, &["--completions", shell]);
            let script = String::from_utf8(out.stdout.clone()).unwrap();
            assert!(out.status.success(), "{bin} {shell}: {}", stderr(&out));
            assert!(script.contains(mark), "{bin} {shell}");
            assert!(
                script.contains("quiet") && script.contains("output"),
                "{bin} {shell}"
            );
        }
    }
    let bash = run(dir.path(), CH6, &["--completions", "bash"]).stdout;
    assert!(String::from_utf8(bash).unwrap().contains("--samples"));
    let man = run(dir.path(), "ch12-cover", &["--man"]);
    let page = String::from_utf8(man.stdout).unwrap();
    assert!(man.status.success());
    assert!(page.contains(".TH ch12-cover 1"), "{page}");
    assert!(
        page.contains("scene\\-seed") && page.contains("default: 1200"),
        "{page}"
    );
    // Neither mixes with a render.
    let both = run(dir.path(), CH6, &["--man", "--width", "3"]);
    assert_eq!(both.status.code(), Some(2));
    assert!(both.stdout.is_empty());
}
