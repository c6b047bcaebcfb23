//! The `check` command end to end: the verdict line and exit status, `--list`, `--diff`, and
//! bad input refused in one line with exit status 2 and nothing written.

use crate::support;

use std::path::Path;
use std::process::{Command, Output};
use support::{book_image, early_image};

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_check"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn a_match_a_difference_and_the_list() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("good.ppm"), early_image(&["4"], &[])).unwrap();
    let out = run(
        dir.path(),
        &["good.ppm", "--chapter", "4", "--diff", "d.png"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.starts_with("good.ppm: matches ch04-sphere ("),
        "{stdout}"
    );
    assert_eq!(stdout.lines().count(), 1);
    // The diff: three panels of 200 pixels and two gaps, over a legend.
    // Read by the check's own decoder: `image::open` would compile every codec into this test.
    let diff = check::decode(&std::fs::read(dir.path().join("d.png")).unwrap()).unwrap();
    assert_eq!(diff.width, 3 * 200 + 2 * 4);

    let bad = book_image("9", 80, 40, 100, 1, &["LEARNER_UPSIDE_DOWN"]);
    std::fs::write(dir.path().join("bad.ppm"), bad).unwrap();
    let out = run(dir.path(), &["bad.ppm", "--chapter", "9"]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(
        lines[0].starts_with("bad.ppm: differs from ch09-dielectric: "),
        "{stdout}"
    );
    assert!(lines[1].starts_with("mistake: upside-down: "), "{stdout}");

    let out = run(dir.path(), &["--list"]);
    assert_eq!(out.status.code(), Some(0));
    let list = text(&out.stdout);
    for name in [
        "--chapter 10 --scene look-at",
        "acne:",
        "defocus-from-centre:",
        "wrap:",
        "channel-order:",
    ] {
        assert!(list.contains(name), "{name} missing from --list");
    }
}

#[test]
fn bad_input_is_one_line_exit_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let good = early_image(&["1"], &[]);
    let mut wide = b"P6\n70000 1\n255\n".to_vec();
    wide.extend(std::iter::repeat_n(0u8, 70000 * 3));
    let cases: Vec<(&str, Vec<u8>, Vec<&str>)> = vec![
        ("not an image", b"hello, world\n".to_vec(), vec![]),
        ("truncated", good[..good.len() / 2].to_vec(), vec![]),
        ("maxval 0", b"P3\n1 1\n0\n0 0 0\n".to_vec(), vec![]),
        (
            "maxval above 65535",
            b"P3\n1 1\n70000\n0 0 0\n".to_vec(),
            vec![],
        ),
        ("0x0", b"P3\n0 0\n255\n".to_vec(), vec![]),
        ("70000 wide", wide, vec![]),
        (
            "header says less",
            b"P3\n1 1\n255\n1 2 3 4 5 6\n".to_vec(),
            vec![],
        ),
        (
            "header says more",
            b"P6\n4 4\n255\n\x01\x02\x03".to_vec(),
            vec![],
        ),
        ("unknown chapter", good.clone(), vec!["--chapter", "13"]),
        (
            "unknown scene",
            good.clone(),
            vec!["--chapter", "10", "--scene", "wide"],
        ),
        (
            "scene of a chapter with one",
            good.clone(),
            vec!["--chapter", "7", "--scene", "x"],
        ),
        ("samples 0", good.clone(), vec!["--samples", "0"]),
        ("diff not png", good.clone(), vec!["--diff", "d.jpg"]),
    ];
    for (what, bytes, extra) in cases {
        std::fs::write(dir.path().join("in.ppm"), &bytes).unwrap();
        let mut args = vec!["in.ppm", "--diff", "out.png"];
        if extra.contains(&"--diff") {
            args.truncate(1);
        }
        args.extend(extra);
        let out = run(dir.path(), &args);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{what}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{what}: {stderr}");
        assert!(stderr.starts_with("check: "), "{what}: {stderr}");
        assert!(out.stdout.is_empty(), "{what}");
        let files: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(files.len(), 1, "{what}: something was written");
    }
    let out = run(dir.path(), &["missing.ppm"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_reader_who_closes_the_pipe_early_gets_the_status_not_a_panic() {
    // As `check my.ppm | head -1` does once it has the verdict.
    let dir = tempfile::tempdir().unwrap();
    let bad = book_image("9", 80, 40, 100, 2, &["LEARNER_MIRRORED"]);
    std::fs::write(dir.path().join("bad.ppm"), bad).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_check"))
        .current_dir(dir.path())
        .args(["bad.ppm", "--chapter", "9"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(out.stderr.is_empty(), "{}", text(&out.stderr));
}
