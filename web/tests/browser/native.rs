//! The chapters' own binaries and the check command, built once and run as a reader runs them.

use crate::ppm::{self, Rgb};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;
use std::time::Instant;

/// The twelve chapter packages, whose binaries share their names: the check's list of them.
pub fn chapters() -> impl Iterator<Item = &'static str> {
    (1..=12).map(|n| {
        check::scene::Scene::of_chapter(n, None)
            .expect("a chapter of the book")
            .package()
    })
}

/// The workspace's root folder.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The profile folder this test binary was built in (it lives in `TARGET/PROFILE/deps`), and
/// the profile: `release` there, else the `test` profile.
fn profile() -> (PathBuf, &'static str) {
    let exe = std::env::current_exe().expect("the test's own path");
    let dir = exe.ancestors().nth(2).expect("TARGET/PROFILE/deps");
    let profile = match dir.file_name().and_then(|n| n.to_str()) {
        Some("release") => "release",
        _ => "test",
    };
    (dir.to_owned(), profile)
}

/// The binary `name`, built (with all the others) on first use, in the profile of this test:
/// `--release` for the timings the issues quote, the `test` profile in `.ci/run`, whose
/// `cargo test --workspace` has built it all already.
///
/// `env!("CARGO_BIN_EXE_…")` names only the binaries of the test's own package, so the
/// chapters' and the check's are built here, once, into the same target folder. The build
/// takes the whole workspace and names this test's own target, so that every package's
/// features resolve as in `cargo test --workspace`, and nothing already built is compiled again.
pub fn exe(name: &str) -> PathBuf {
    static BUILT: OnceLock<PathBuf> = OnceLock::new();
    let built = BUILT.get_or_init(|| {
        let (dir, profile) = profile();
        let target = dir
            .parent()
            .expect("the test binary sits in TARGET/PROFILE/deps");
        let mut cargo = Command::new(env!("CARGO"));
        cargo
            .args(["build", "--profile", profile, "--bins", "--manifest-path"])
            .arg(root().join("Cargo.toml"))
            .arg("--target-dir")
            .arg(target)
            .args(["--workspace", "--test", "browser"]);
        let started = Instant::now();
        let status = cargo.status().expect("running cargo");
        assert!(
            status.success(),
            "building the chapters and the check: {status}"
        );
        eprintln!(
            "built the chapters and the check ({profile} profile) in {:.1} s",
            started.elapsed().as_secs_f64()
        );
        dir
    });
    built.join(name)
}

/// Runs `command`, failing with its stderr unless it exits with a status in `allowed`.
fn run(mut command: Command, allowed: &[i32]) -> Output {
    let out = command.output().expect("running a native binary");
    let code = out.status.code().unwrap_or(-1);
    assert!(
        allowed.contains(&code),
        "{command:?} exited {code}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Chapter `package`'s picture with `args`, written to `file` and read back.
pub fn render(package: &str, args: &[String], file: &Path) -> Rgb {
    let mut command = Command::new(exe(package));
    command.args(args).arg("-o").arg(file).arg("-q");
    run(command, &[0]);
    read(file)
}

/// The same render on one thread, and its time in milliseconds as the binary measured it (the
/// render alone, as the page's `data-ms` is), else as the wall clock saw the process.
pub fn render_one_thread(package: &str, args: &[String], file: &Path) -> (Rgb, f64) {
    let mut command = Command::new(exe(package));
    command.args(args).args(["--threads", "1", "-o"]).arg(file);
    let started = Instant::now();
    let out = run(command, &[0]);
    let wall = started.elapsed().as_secs_f64() * 1e3;
    let stats = String::from_utf8_lossy(&out.stderr);
    (read(file), measured_ms(&stats).unwrap_or(wall))
}

/// The render time of a chapter's statistics line (`wrote x.ppm: 48x24, 4 spp, seed 3: 0.012
/// s, …`), in milliseconds.
pub fn measured_ms(stats: &str) -> Option<f64> {
    let line = stats.lines().find(|l| l.starts_with("wrote "))?;
    let seconds = line.split(": ").find_map(|part| {
        let number = part.split(',').next()?.strip_suffix(" s")?;
        number.parse::<f64>().ok()
    })?;
    Some(seconds * 1e3)
}

/// The defaults chapter `package` declares for its flags, as its `--help` states them
/// (`scene` → `world`), so a page may leave a setting at its default out of its command.
pub fn defaults(package: &str) -> BTreeMap<String, String> {
    let mut command = Command::new(exe(package));
    command.arg("--help");
    help_defaults(&String::from_utf8_lossy(&run(command, &[0]).stdout))
}

/// The `[default: VALUE]` of each `--flag` in clap's long help.
pub fn help_defaults(help: &str) -> BTreeMap<String, String> {
    let mut defaults = BTreeMap::new();
    let mut flag = None;
    for line in help.lines() {
        let words = line.trim_start();
        // An option's own line is indented less than its description (`  -s, --samples <N>`).
        if words.starts_with('-') && line.len() - words.len() < 10 {
            flag = words
                .split_whitespace()
                .find_map(|w| w.strip_prefix("--"))
                .map(|w| w.trim_end_matches(',').to_owned());
        }
        if let (Some(flag), Some(at)) = (&flag, line.find("[default: ")) {
            let value = line[at + "[default: ".len()..].split([']', ';']).next();
            defaults
                .entry(flag.clone())
                .or_insert_with(|| value.unwrap_or("").to_owned());
        }
    }
    defaults
}

fn read(file: &Path) -> Rgb {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    ppm::read_p3(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

/// What `check FILE [args]` says.
pub struct Verdict {
    /// The first line of stdout.
    pub line: String,
    /// The exit status.
    pub status: i32,
    /// The mistakes it names, best first.
    pub mistakes: Vec<String>,
    /// How long the process took, in milliseconds, on one thread as the page has.
    pub ms: f64,
}

/// Runs `check FILE [args]` on one thread, in `dir` so its verdict names the file as `file` is
/// written.
pub fn check(dir: &Path, file: &str, args: &[String]) -> Verdict {
    let mut command = Command::new(exe("check"));
    command.current_dir(dir).arg(file).args(args);
    // The check's work is in rayon's pool; one thread, to time it beside the page's one worker.
    command.env("RAYON_NUM_THREADS", "1");
    let started = Instant::now();
    let out = run(command, &[0, 1]);
    let ms = started.elapsed().as_secs_f64() * 1e3;
    let stdout = String::from_utf8_lossy(&out.stdout);
    Verdict {
        line: stdout.lines().next().unwrap_or("").to_owned(),
        status: out.status.code().unwrap_or(-1),
        mistakes: stdout
            .lines()
            .filter_map(|l| l.strip_prefix("mistake: "))
            .map(|l| l.split(':').next().unwrap_or("").to_owned())
            .collect(),
        ms,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_render_time_is_read_from_the_statistics_line() {
        let stats = "wrote a.ppm: 48x24, 4 spp, seed 3: 0.012 s, 4 608 rays, 1.20 Mrays/s\n";
        assert_eq!(measured_ms(stats), Some(12.0));
        let corners = "wrote b.ppm: 48x24, one sample at each pixel's corner: 1.500 s\n";
        assert_eq!(measured_ms(corners), Some(1500.0));
        assert_eq!(
            measured_ms("error: --width 0: expected a whole number\n"),
            None
        );
    }

    #[test]
    fn the_defaults_are_read_from_the_help() {
        let help = "Options:
  -o, --output <PATH>
          Write the image here
      --width <PIXELS>
          Image width in pixels [default: 200; with --height alone, the width]
  -s, --samples <SAMPLES>
          Samples per pixel [default: 100]
      --scene <SCENE>
          Which of the chapter's images to draw

          Possible values:
          - single: One sphere, shaded by its normal
          - world:  The list of two spheres

          [default: world]
      --bug <NAME>
          Show one of the chapter's classic mistakes
";
        let defaults = help_defaults(help);
        let pairs: Vec<(&str, &str)> = defaults
            .iter()
            .map(|(k, v)| (k.as_str(), v.as_str()))
            .collect();
        assert_eq!(
            pairs,
            [("samples", "100"), ("scene", "world"), ("width", "200")]
        );
    }
}
