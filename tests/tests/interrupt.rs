//! SIGINT and SIGTERM during a long render: a prompt exit with one clear line and the shell's
//! status for the signal, no temporary or partial file, and the file already there untouched.

use std::path::Path;
use std::process::{Command, Stdio};
use std::thread::sleep;
use std::time::{Duration, Instant};
use weekend_tests::{binary, files};

/// Whether `dir` holds a temporary file of ours (`.NAME.XXXXXX.tmp`).
fn has_temp(dir: &Path) -> bool {
    files(dir)
        .keys()
        .any(|n| n.starts_with('.') && n.ends_with(".tmp"))
}

/// Starts a render that would take hours, signals it once it is rendering, and checks the
/// aftermath; returns how long it took to exit after the signal.
fn interrupt(signal: &str, status: i32, args: &[&str], existing: &[&str]) -> Duration {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for name in existing {
        std::fs::write(d.join(name), format!("the good {name}")).unwrap();
    }
    let before = files(d);
    let mut child = Command::new(binary("ch06-antialiasing"))
        .args(["--samples", "16777216", "--threads", "2"])
        .args(args)
        .current_dir(d)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The temporary file is reserved just before rendering starts.
    let start = Instant::now();
    while !has_temp(d) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no temporary file appeared"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the render ended by itself"
        );
        sleep(Duration::from_millis(20));
    }
    sleep(Duration::from_millis(300));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the render ended by itself"
    );
    let sent = Instant::now();
    let kill = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    // A hang guard, not a timing target: the full render would take hours.
    while child.try_wait().unwrap().is_none() {
        if sent.elapsed() > Duration::from_secs(60) {
            // Don't leave an hours-long render behind a failed test.
            child.kill().unwrap();
            panic!("still running 60 s after {signal}");
        }
        sleep(Duration::from_millis(5));
    }
    let latency = sent.elapsed();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(status), "stderr: {stderr}");
    assert!(out.stdout.is_empty());
    let name = if signal == "-INT" {
        "SIGINT"
    } else {
        "SIGTERM"
    };
    let target = args[args.iter().position(|a| *a == "-o").unwrap() + 1];
    assert_eq!(
        stderr,
        format!(
            "interrupted by {name}: {target} not written (a file already there is left as it was)\n"
        )
    );
    assert!(!has_temp(d), "a temporary file was left behind");
    assert!(files(d) == before, "the directory changed");
    eprintln!("{signal}: exited {latency:?} after the signal; stderr: {stderr}");
    latency
}

#[test]
fn sigint_stops_a_render_and_keeps_the_old_image() {
    interrupt("-INT", 130, &["-o", "image.png"], &["image.png"]);
}

#[test]
fn sigterm_stops_a_shard_and_keeps_its_old_record() {
    let args = ["--shard", "1/4", "-o", "shard.pfm"];
    interrupt("-TERM", 143, &args, &["shard.pfm", "shard.pfm.meta"]);
}

#[test]
fn an_interrupted_render_to_a_new_path_creates_nothing() {
    interrupt("-INT", 130, &["-o", "new.ppm"], &[]);
}
