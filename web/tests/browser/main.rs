//! The live book in a real browser: each chapter page, rendered in headless Chromium, gives the
//! picture its chapter's binary gives for the command the page shows; the check page gives the
//! verdict the check command gives. Run after `book/build.sh`:
//! `cargo test -p web --release --test browser -- --ignored --nocapture` (the timings print,
//! against release binaries; `.ci/run` leaves out `--release` and reuses the test build).

mod chromium;
mod fixtures;
mod json;
mod native;
mod pages;
mod ppm;
mod scratch;
mod server;

use chromium::Browser;
use json::Json;
use pages::Case;
use server::Server;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;

/// How long a page may take to report: a small render takes a second or two.
const PATIENCE: Duration = Duration::from_secs(60);

/// The tests that open a browser take turns, so no page's time includes another's work.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// What one test's pages need: the built book served, the browser, and a folder of its own.
struct Site {
    server: Server,
    browser: PathBuf,
    dir: PathBuf,
}

impl Site {
    /// Serves the built book (and the fixtures folder `dir/fixtures`) for the test `name`.
    fn start(name: &str) -> Site {
        let book = native::root().join("book/book");
        for wasm in ["live/weekend.wasm", "live/weekend-simd.wasm"].map(|w| book.join(w)) {
            assert!(
                wasm.is_file(),
                "{} is missing: build the book first (bash book/build.sh)",
                wasm.display()
            );
        }
        let browser = chromium::binary().unwrap_or_else(|e| panic!("{e}"));
        let dir = scratch::dir(name);
        std::fs::create_dir_all(dir.join("fixtures")).unwrap();
        Site {
            server: Server::start(&book, &dir.join("fixtures")),
            browser,
            dir,
        }
    }

    /// Opens `path` in a fresh browser and returns the report of `page`, the `n`th opened.
    fn report(&self, path: &str, page: &str, n: usize) -> Result<Json, String> {
        let url = self.server.url(path);
        let profile = self.dir.join(format!("profile-{n}"));
        let log = self.dir.join(format!("browser-{n}.log"));
        let mut browser = Browser::open(&self.browser, &url, &profile, &log);
        let report = browser.report(&self.server.reports, page, PATIENCE);
        let missing = std::mem::take(&mut *self.server.missing.lock().unwrap());
        let report = report.map_err(|e| match missing.is_empty() {
            true => e,
            false => format!("{e}\n(the server had no {missing:?})"),
        })?;
        match report.str("error") {
            Some(error) => Err(format!("{url}: the page reported an error: {error}")),
            None => Ok(report),
        }
    }
}

/// A report's field, or an error naming what is missing.
fn field<'a>(report: &'a Json, key: &str) -> Result<&'a Json, String> {
    report
        .get(key)
        .ok_or_else(|| format!("the report has no {key:?}: {report:?}"))
}

/// A report's string field, or an error naming it.
fn string<'a>(report: &'a Json, key: &str) -> Result<&'a str, String> {
    report
        .str(key)
        .ok_or_else(|| format!("the report's {key:?} is not a string: {report:?}"))
}

/// A report's number field, or an error naming it.
fn number(report: &Json, key: &str) -> Result<f64, String> {
    report
        .number(key)
        .ok_or_else(|| format!("the report's {key:?} is not a number: {report:?}"))
}

/// One chapter page against its binary: the same pixels, the command the URL asked for.
fn chapter_page(site: &Site, case: &Case, n: usize) -> Result<(), String> {
    let report = site.report(&case.path(), case.page, n)?;
    if field(&report, "done")? != &Json::Bool(true) {
        return Err(format!("the report is not done: {report:?}"));
    }
    let hash = string(&report, "fnv1a64")?;
    let page_ms = number(&report, "ms")?;
    let build = string(&report, "build")?;
    if build != case.build {
        return Err(format!(
            "the page loaded the {build} build, not the {}",
            case.build
        ));
    }
    let flags = case.flags_of(string(&report, "command")?, &native::defaults(case.page))?;

    let file = site.dir.join(format!("native-{n}.ppm"));
    let rgb = native::render(case.page, &flags, &file);
    let (width, height) = (setting(case, "width"), setting(case, "height"));
    if (rgb.width, rgb.height) != (width, height) {
        return Err(format!("the binary wrote {}x{}", rgb.width, rgb.height));
    }
    let native_hash = ppm::fnv1a64(&rgb.bytes);
    if hash != native_hash {
        return Err(format!(
            "the page's pixels hash to {hash}, the binary's (`{} {}`) to {native_hash}",
            case.page,
            flags.join(" ")
        ));
    }

    let one = site.dir.join(format!("native-{n}-one-thread.ppm"));
    let (one_thread, native_ms) = native::render_one_thread(case.page, &flags, &one);
    assert_eq!(
        one_thread,
        rgb,
        "{}: one thread changed the picture",
        case.label()
    );
    // The binary states its time to the millisecond: a ratio of a few of them means nothing.
    let ratio = match native_ms >= 5.0 {
        true => format!("page/native {:.2}", page_ms / native_ms),
        false => "too quick to compare".to_owned(),
    };
    eprintln!(
        "{:<72} page {page_ms:>8.1} ms, native on 1 thread {native_ms:>7.1} ms: {ratio}",
        case.label()
    );
    Ok(())
}

/// A case's numeric setting (its width or height).
fn setting(case: &Case, key: &str) -> usize {
    let (_, value) = case.settings.iter().find(|(k, _)| *k == key).unwrap();
    value.parse().unwrap()
}

/// Runs `one` on each of `items`, then fails naming every item that failed, not just the first.
fn each<T>(
    items: &[T],
    label: impl Fn(&T) -> String,
    one: impl Fn(&T, usize) -> Result<(), String>,
) {
    let failures: Vec<String> = items
        .iter()
        .enumerate()
        .filter_map(|(n, item)| one(item, n).err().map(|e| format!("{}: {e}", label(item))))
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} failed:\n\n{}",
        failures.len(),
        items.len(),
        failures.join("\n\n")
    );
}

#[test]
#[ignore = "needs the built book (book/build.sh) and chromium"]
fn every_chapter_page_renders_its_binarys_picture() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let site = Site::start("pages");
    // Built before the first page, so the build is not inside any page's wait.
    native::exe("check");
    each(&pages::cases(), Case::label, |case, n| {
        chapter_page(&site, case, n)
    });
}

/// One picture for the check page: its file name, how a C++ program makes it, and what the
/// page is told (as the command's flags: `("chapter", "7")` is `--chapter 7`).
struct Fixture {
    name: &'static str,
    made: Made,
    size: (u32, u32, u32, u64),
    defines: &'static [&'static str],
    told: &'static [(&'static str, &'static str)],
    /// The mistake the check must name first, or None for a picture that matches.
    mistake: Option<&'static str>,
}

/// Which program draws a fixture.
enum Made {
    /// The 2016 book's, of a scene (`7`, `10-zoom`).
    Book(&'static str),
    /// The editions', of an edition's (`v4`) numbered image.
    Edition(&'static str, u32),
}

/// The check page against the check command on the same file.
fn check_page(site: &Site, fixture: &Fixture, n: usize) -> Result<(), String> {
    let dirs = (site.dir.as_path(), &*site.dir.join("fixtures"));
    let (name, size, defines) = (fixture.name, fixture.size, fixture.defines);
    match fixture.made {
        Made::Book(scene) => fixtures::book_image(dirs, name, scene, size, defines),
        Made::Edition(e, image) => fixtures::edition_image(dirs, name, (e, image), size, defines),
    };
    let mut path = format!("/check.html?file=/fixtures/{name}&report=1");
    let mut args = Vec::new();
    for (flag, value) in fixture.told {
        path.push_str(&format!("&{flag}={value}"));
        args.extend([format!("--{flag}"), (*value).to_owned()]);
    }
    let report = site.report(&path, "check", n)?;
    let build = string(&report, "build")?;
    if build != "simd" {
        return Err(format!(
            "the check page loaded the {build} build, not the simd one"
        ));
    }
    let verdict = string(&report, "verdict")?;
    let status = number(&report, "status")?;
    let mistakes: Vec<&str> = match field(&report, "mistakes")? {
        Json::Array(items) => items
            .iter()
            .map(|m| match m {
                Json::String(s) => Ok(s.as_str()),
                _ => Err(format!("a mistake that is not a name: {m:?}")),
            })
            .collect::<Result<_, _>>()?,
        other => return Err(format!("mistakes is not an array: {other:?}")),
    };

    let native = native::check(&site.dir.join("fixtures"), fixture.name, &args);
    if verdict != native.line || status != f64::from(native.status) {
        return Err(format!(
            "the page says {verdict:?} (status {status}); the command {:?} (status {})",
            native.line, native.status
        ));
    }
    if mistakes != native.mistakes {
        return Err(format!(
            "the page names {mistakes:?}; the command {:?}",
            native.mistakes
        ));
    }
    let expected_status = if fixture.mistake.is_some() { 1.0 } else { 0.0 };
    if status != expected_status || mistakes.first().copied() != fixture.mistake {
        return Err(format!(
            "{verdict:?} (status {status}) names {mistakes:?} first; {:?} was made",
            fixture.mistake
        ));
    }
    // The protocol does not promise the page's time; it is printed where the page gives it.
    let page_ms = report
        .number("ms")
        .map_or("?".to_owned(), |ms| format!("{ms:.1}"));
    eprintln!(
        "check {:<50} page {page_ms:>8} ms, native on 1 thread {:>7.1} ms (the whole process): \
         status {status}, {mistakes:?}",
        fixture_label(fixture),
        native.ms
    );
    Ok(())
}

/// A fixture's name and what the page is told, for the timing lines.
fn fixture_label(fixture: &Fixture) -> String {
    let told: Vec<String> = fixture
        .told
        .iter()
        .map(|(f, v)| format!(" {f}={v}"))
        .collect();
    format!("{}{}", fixture.name, told.concat())
}

#[test]
#[ignore = "needs the built book (book/build.sh) and chromium"]
fn the_check_page_says_what_the_check_command_says() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let site = Site::start("check");
    native::exe("check");
    // The book's own picture and three mistakes; two of them with the chapter left for the
    // check to find, as a reader who does not say which chapter they rendered. Then v4's: a
    // mistake told its edition and image, and a picture told only its edition and chapter.
    let fixture = |name, scene, defines, told, mistake| Fixture {
        name,
        made: Made::Book(scene),
        size: (100, 50, 100, 11),
        defines,
        told,
        mistake,
    };
    let v4 = |name, image, defines, told, mistake| Fixture {
        name,
        made: Made::Edition("v4", image),
        size: (96, 54, 100, 11),
        defines,
        told,
        mistake,
    };
    let fixtures = [
        fixture("book-ch07.ppm", "7", &[], &[("chapter", "7")], None),
        fixture(
            "acne-ch07.ppm",
            "7",
            &["LEARNER_ACNE"],
            &[("chapter", "7")],
            Some("acne"),
        ),
        fixture(
            "no-gamma-ch07.ppm",
            "7",
            &["LEARNER_NO_GAMMA"],
            &[],
            Some("no-gamma"),
        ),
        fixture(
            "upside-down-ch09.ppm",
            "9",
            &["LEARNER_UPSIDE_DOWN"],
            &[],
            Some("upside-down"),
        ),
        v4(
            "acne-v4-9.ppm",
            9,
            &["LEARNER_ACNE"],
            &[("edition", "v4"), ("image", "9")],
            Some("acne"),
        ),
        v4(
            "v4-18.ppm",
            18,
            &[],
            &[("edition", "v4"), ("chapter", "11")],
            None,
        ),
    ];
    each(&fixtures, fixture_label, |f, n| check_page(&site, f, n));
}

/// A file the check cannot use, and what the page must answer as the command does: status 2
/// and the command's one line on stderr.
fn bad_file_page(site: &Site, name: &str, bytes: &[u8], n: usize) -> Result<(), String> {
    let dir = site.dir.join("fixtures");
    std::fs::write(dir.join(name), bytes).map_err(|e| format!("{name}: {e}"))?;
    let report = site.report(
        &format!("/check.html?file=/fixtures/{name}&report=1"),
        "check",
        n,
    )?;
    let verdict = string(&report, "verdict")?;
    let status = number(&report, "status")?;
    let out = std::process::Command::new(native::exe("check"))
        .current_dir(&dir)
        .arg(name)
        .output()
        .map_err(|e| format!("check: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let line = stderr.lines().next().unwrap_or("");
    if out.status.code() != Some(2) || status != 2.0 || verdict != line {
        return Err(format!(
            "the page says {verdict:?} (status {status}); the command {line:?} (status {:?})",
            out.status.code()
        ));
    }
    eprintln!("check {name:<50} bad input, as the command: {line}");
    Ok(())
}

/// A PNG of a few dozen bytes whose header claims `side` × `side` pixels (10 000 × 10 000 is
/// the 100-megapixel file a page must refuse in words, not by running out of memory).
fn huge_png(side: u32) -> Vec<u8> {
    // The data is a zlib header and nothing more: the header alone must be refused, before
    // anything is decoded.
    let chunk = |kind: &[u8], data: &[u8]| {
        let mut c = (data.len() as u32).to_be_bytes().to_vec();
        c.extend_from_slice(kind);
        c.extend_from_slice(data);
        let crc = crc32(&c[4..]);
        c.extend_from_slice(&crc.to_be_bytes());
        c
    };
    let mut header = side.to_be_bytes().to_vec();
    header.extend_from_slice(&side.to_be_bytes());
    header.extend_from_slice(&[8, 2, 0, 0, 0]);
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(chunk(b"IHDR", &header));
    png.extend(chunk(b"IDAT", &[0x78, 0x01]));
    png.extend(chunk(b"IEND", &[]));
    png
}

/// CRC-32 (ISO-HDLC), as PNG's chunks carry it.
fn crc32(bytes: &[u8]) -> u32 {
    !bytes.iter().fold(!0u32, |mut c, &b| {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 == 1 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
        c
    })
}

#[test]
fn the_crc_of_png_is_the_published_one() {
    assert_eq!(crc32(b"123456789"), 0xcbf4_3926);
    assert_eq!(crc32(b"IEND"), 0xae42_6082);
}

#[test]
#[ignore = "needs the built book (book/build.sh) and chromium"]
fn the_check_page_refuses_bad_files_in_the_commands_words() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let site = Site::start("bad-files");
    native::exe("check");
    let files: [(&str, Vec<u8>); 3] = [
        ("notes.ppm", b"these are my notes, not a picture\n".to_vec()),
        ("cut-short.ppm", b"P3\n4 2\n255\n255 0 0  0 255".to_vec()),
        ("huge.png", huge_png(10_000)),
    ];
    each(
        &files,
        |f| f.0.to_owned(),
        |f, n| bad_file_page(&site, f.0, &f.1, n),
    );
}

#[test]
#[ignore = "needs the built book (book/build.sh) and chromium"]
fn a_setting_over_the_pages_limits_is_refused_in_words() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let site = Site::start("limits");
    let cases = [
        (
            "/ch07-diffuse.html?width=5000&report=1",
            "width=5000: expected a whole number from 1 to 1200",
        ),
        (
            "/ch04-sphere.html?samples=4&report=1",
            "chapter 4's page has no setting samples",
        ),
        (
            "/ch08-metal.html?bug=acne&report=1",
            "bug=acne: chapter 8 shows fuzz-absorbed",
        ),
    ];
    each(
        &cases,
        |c| c.0.to_owned(),
        |&(path, said), n| {
            let page = path.trim_start_matches('/').split('.').next().unwrap_or("");
            match site.report(path, page, n) {
                Ok(report) => Err(format!("the page rendered instead: {report:?}")),
                Err(e) if e.ends_with(&format!("the page reported an error: {said}")) => Ok(()),
                Err(e) => Err(e),
            }
        },
    );
}
