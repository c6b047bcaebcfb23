//! Headless Chromium opening one page, and the wait for that page's report.

use crate::json::{self, Json};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

/// The names Debian and others give the browser, tried in turn on the PATH.
const NAMES: [&str; 2] = ["chromium", "chromium-browser"];

/// The browser to run: `$CHROMIUM` if set, else the first of [`NAMES`] on the PATH.
pub fn binary() -> Result<PathBuf, String> {
    if let Some(given) = std::env::var_os("CHROMIUM") {
        return Ok(given.into());
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    NAMES
        .iter()
        .flat_map(|name| std::env::split_paths(&path).map(move |dir| dir.join(name)))
        .find(|candidate| candidate.is_file())
        .ok_or_else(|| {
            format!(
                "no {} on the PATH (set CHROMIUM, or `apt-get install -y chromium`)",
                NAMES.join(" or ")
            )
        })
}

/// One headless browser showing one page; dropping it kills the browser.
pub struct Browser {
    child: Child,
    log: PathBuf,
}

impl Browser {
    /// Opens `url` in `binary` with a fresh profile in `profile`, its stderr (which carries the
    /// page's console) written to `log`.
    pub fn open(binary: &Path, url: &str, profile: &Path, log: &Path) -> Browser {
        let stderr = File::create(log).unwrap_or_else(|e| panic!("{}: {e}", log.display()));
        let child = Command::new(binary)
            .args(["--headless", "--no-sandbox", "--disable-gpu"])
            .arg(format!("--user-data-dir={}", profile.display()))
            // Containers give /dev/shm a few megabytes; the renderer's shared memory goes to /tmp.
            .arg("--disable-dev-shm-usage")
            // Nothing but the test's own server: no updates, sync, proxies or name lookups.
            .args([
                "--no-first-run",
                "--no-default-browser-check",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-extensions",
                "--disable-default-apps",
                "--no-proxy-server",
                "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
            ])
            // The page's console.log and uncaught errors, for a failure's message.
            .args(["--enable-logging=stderr", "--v=0"])
            .arg(url)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(stderr)
            .spawn()
            .unwrap_or_else(|e| panic!("starting {}: {e}", binary.display()));
        Browser {
            child,
            log: log.to_owned(),
        }
    }

    /// The first report from `page` within `timeout`. Reports of other pages are skipped (a
    /// page killed earlier may still have one in flight); the browser's exit ends the wait.
    pub fn report(
        &mut self,
        reports: &Receiver<String>,
        page: &str,
        timeout: Duration,
    ) -> Result<Json, String> {
        let deadline = Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(format!(
                    "no report from {page} within {} s{}",
                    timeout.as_secs(),
                    self.console()
                ));
            }
            match reports.recv_timeout(left.min(Duration::from_millis(100))) {
                Ok(body) => {
                    let report = json::parse(&body)
                        .map_err(|e| format!("{page}'s report {body:?} is not JSON: {e}"))?;
                    if report.str("page") == Some(page) {
                        return Ok(report);
                    }
                    eprintln!("(skipped a report not from {page}: {body})");
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return Err("the server stopped".into()),
            }
            if let Some(status) = self.child.try_wait().unwrap() {
                return Err(format!(
                    "the browser exited ({status}) before {page} reported{}",
                    self.console()
                ));
            }
        }
    }

    /// The browser's last lines of log, the page's console among them, to append to a failure.
    pub fn console(&self) -> String {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        let tail = &lines[lines.len().saturating_sub(30)..];
        format!(
            "\n--- the browser's last log lines ({}) ---\n{}",
            self.log.display(),
            tail.join("\n")
        )
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        // Its helper processes exit by themselves when the browser's end of their pipes closes.
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{scratch, server::Server};
    use std::sync::MutexGuard;

    /// A page that reports at once, or after a wait, or never.
    const PAGE: &str = r#"<!doctype html><title>dummy</title><script>
const q = new URLSearchParams(location.search);
const send = (body) => fetch('/report', {method: 'POST', body: JSON.stringify(body)});
if (q.get('stray')) send({page: 'other', done: true});
setTimeout(() => { if (!q.get('silent')) send({page: 'dummy', done: true, n: q.get('n')}); },
           Number(q.get('after') || 0));
</script>"#;

    /// The dummy site, its server and the browser binary, and the turn it takes with the pages'
    /// tests (whose timings a browser of its own would slow).
    fn setup(name: &str) -> (PathBuf, Server, PathBuf, MutexGuard<'static, ()>) {
        let turn = crate::ONE_AT_A_TIME
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        let binary = binary().unwrap();
        let dir = scratch::dir(name);
        std::fs::create_dir_all(dir.join("site")).unwrap();
        std::fs::write(dir.join("site/dummy.html"), PAGE).unwrap();
        let server = Server::start(&dir.join("site"), &dir.join("site"));
        (dir, server, binary, turn)
    }

    #[test]
    #[ignore = "needs chromium"]
    fn a_page_that_reports_is_heard_and_one_that_does_not_times_out() {
        let (dir, server, binary, _turn) = setup("chromium");
        let open = |query: &str, n: u32| {
            let url = server.url(&format!("/dummy.html?{query}"));
            let (profile, log) = (
                dir.join(format!("profile-{n}")),
                dir.join(format!("{n}.log")),
            );
            Browser::open(&binary, &url, &profile, &log)
        };
        let mut browser = open("n=7&after=300&stray=1", 1);
        let report = browser
            .report(&server.reports, "dummy", Duration::from_secs(60))
            .unwrap();
        assert_eq!(report.str("n"), Some("7"));
        drop(browser);

        let mut silent = open("silent=1", 2);
        let started = Instant::now();
        let err = silent
            .report(&server.reports, "dummy", Duration::from_secs(3))
            .unwrap_err();
        assert!(err.starts_with("no report from dummy within 3 s"), "{err}");
        assert!(started.elapsed() >= Duration::from_secs(3));
        assert!(started.elapsed() < Duration::from_secs(10));
    }

    #[test]
    #[ignore = "needs chromium"]
    fn a_browser_that_dies_ends_the_wait_at_once() {
        let (dir, server, binary, _turn) = setup("chromium-dies");
        // `--version` makes it print and exit: the wait must see that, not sit out the timeout.
        let mut browser = Browser::open(&binary, "--version", &dir.join("p"), &dir.join("v.log"));
        let started = Instant::now();
        let err = browser
            .report(&server.reports, "dummy", Duration::from_secs(60))
            .unwrap_err();
        assert!(err.contains("the browser exited"), "{err}");
        assert!(started.elapsed() < Duration::from_secs(30), "{err}");
    }
}
