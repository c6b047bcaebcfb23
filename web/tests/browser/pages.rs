//! The chapter pages the test opens: each page with the URL settings it is given, pinned small
//! so a page renders in a moment, every flag a chapter has (scene, diffuse, bug, fix) exercised.

use std::collections::BTreeMap;

/// One page at one set of settings.
pub struct Case {
    /// The page's name, which is also its chapter's package and binary (`ch07-diffuse`).
    pub page: &'static str,
    /// The URL's settings, which the page must turn into the same flags of its command.
    pub settings: Vec<(&'static str, &'static str)>,
    /// The build the page must load: "simd" by default (Chromium runs WebAssembly's vectors),
    /// "plain" when the URL asks for it (`build=plain`, which is no flag of the command).
    pub build: &'static str,
}

/// Chapters 1 to 5: one ray through each pixel corner, so only the size (and 5's scene). Not the
/// book's size, so the page must pass it on; large enough that the times printed mean something.
const CORNERS: [(&str, &str); 2] = [("width", "160"), ("height", "80")];
/// Chapters 6 to 12: a seed other than the default 0, so it is seen passed on.
const SAMPLED: [(&str, &str); 4] = [
    ("width", "160"),
    ("height", "80"),
    ("samples", "16"),
    ("seed", "3"),
];

/// Every case: all twelve chapters, every scene of 5 and 10, the museum's flags, the cover at the
/// book's settings, and three pages on the plain build.
pub fn cases() -> Vec<Case> {
    let case = |page, base: &[(&'static str, &'static str)], extra: &[_]| Case {
        page,
        settings: base.iter().chain(extra).copied().collect(),
        build: "simd",
    };
    let plain = |page| Case {
        build: "plain",
        ..case(page, &SAMPLED, &[])
    };
    vec![
        // The plain build too, where the vector build's tree walk (the cover) and its
        // vectorised loops (every sampled chapter) differ from it: the same bytes.
        plain("ch07-diffuse"),
        plain("ch09-dielectric"),
        plain("ch12-cover"),
        case("ch01-output-image", &CORNERS, &[]),
        case("ch02-vec3", &CORNERS, &[]),
        case("ch03-rays-background", &CORNERS, &[]),
        case("ch04-sphere", &CORNERS, &[]),
        case("ch05-normals", &CORNERS, &[("scene", "single")]),
        case("ch05-normals", &CORNERS, &[("scene", "world")]),
        case("ch06-antialiasing", &SAMPLED, &[]),
        case("ch07-diffuse", &SAMPLED, &[]),
        case("ch07-diffuse", &SAMPLED, &[("diffuse", "lambertian")]),
        // The one exhibit written without gamma: the page must write what the binary writes.
        case("ch07-diffuse", &SAMPLED, &[("bug", "no-gamma")]),
        case("ch08-metal", &SAMPLED, &[("bug", "fuzz-absorbed")]),
        case("ch08-metal", &SAMPLED, &[("fix", "fuzz-absorbed")]),
        case("ch09-dielectric", &SAMPLED, &[("bug", "never-reflects")]),
        case("ch10-camera", &SAMPLED, &[("scene", "fov")]),
        case("ch10-camera", &SAMPLED, &[("scene", "look-at")]),
        case("ch10-camera", &SAMPLED, &[("scene", "zoom")]),
        case("ch11-defocus", &SAMPLED, &[]),
        case("ch11-defocus", &SAMPLED, &[("bug", "defocus-from-centre")]),
        case("ch12-cover", &SAMPLED, &[]),
        // The cover at the book's settings, the page's longest wait.
        case(
            "ch12-cover",
            &[("width", "1200"), ("height", "800"), ("samples", "10")],
            &[],
        ),
    ]
}

impl Case {
    /// The page's address on the server, asking for a report.
    pub fn path(&self) -> String {
        let query: Vec<String> = self
            .settings
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        let build = if self.build == "plain" {
            "&build=plain"
        } else {
            ""
        };
        format!("/{}.html?{}{build}&report=1", self.page, query.join("&"))
    }

    /// A short name for messages: the page and its settings.
    pub fn label(&self) -> String {
        let settings: Vec<String> = self
            .settings
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        format!("{} {} ({})", self.page, settings.join(" "), self.build)
    }

    /// The flags of the page's `command` (after `--`), checked to run this chapter with exactly
    /// the URL's settings, in any order; a setting equal to the chapter's `defaults` (flag →
    /// value, as its `--help` states them) may be left out, as a command a reader copies is
    /// shortest without it.
    pub fn flags_of(
        &self,
        command: &str,
        defaults: &BTreeMap<String, String>,
    ) -> Result<Vec<String>, String> {
        let words: Vec<&str> = command.split_whitespace().collect();
        let prefix = ["cargo", "run", "--release", "-p", self.page];
        let flags = match (words.get(..prefix.len()), words.get(prefix.len()..)) {
            (Some(start), Some([])) if start == prefix => &[][..],
            (Some(start), Some(["--", flags @ ..])) if start == prefix && !flags.is_empty() => {
                flags
            }
            _ => {
                return Err(format!(
                    "{command:?} is not `{} [-- FLAGS]`",
                    prefix.join(" ")
                ));
            }
        };
        let mut given = Vec::new();
        for pair in flags.chunks(2) {
            match pair {
                [flag, value] if flag.starts_with("--") && !value.starts_with("--") => {
                    given.push((flag.trim_start_matches("--"), *value));
                }
                _ => return Err(format!("{command:?}: {pair:?} is not a flag and its value")),
            }
        }
        let is_default =
            |(key, value): &(&str, &str)| defaults.get(*key).is_some_and(|d| d == value);
        let mut asked: Vec<(&str, &str)> = self
            .settings
            .iter()
            .copied()
            .filter(|s| !is_default(s) || given.contains(s))
            .collect();
        asked.sort_unstable();
        given.sort_unstable();
        if given != asked {
            return Err(format!(
                "{command:?} has {given:?}; the URL asked {asked:?} (and the defaults \
                 {defaults:?})"
            ));
        }
        Ok(flags.iter().map(|f| (*f).to_owned()).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ch07() -> Case {
        Case {
            page: "ch07-diffuse",
            settings: vec![("width", "64"), ("seed", "3"), ("diffuse", "lambertian")],
            build: "simd",
        }
    }

    /// Chapter 7's defaults, as its `--help` states them.
    fn defaults() -> BTreeMap<String, String> {
        [("diffuse", "in-ball"), ("seed", "0"), ("width", "200")]
            .into_iter()
            .map(|(k, v)| (k.to_owned(), v.to_owned()))
            .collect()
    }

    #[test]
    fn the_path_carries_every_setting_and_asks_for_a_report() {
        assert_eq!(
            ch07().path(),
            "/ch07-diffuse.html?width=64&seed=3&diffuse=lambertian&report=1"
        );
        let plain = Case {
            build: "plain",
            ..ch07()
        };
        assert_eq!(
            plain.path(),
            "/ch07-diffuse.html?width=64&seed=3&diffuse=lambertian&build=plain&report=1"
        );
    }

    #[test]
    fn a_command_with_exactly_the_settings_gives_its_flags() {
        let command = "cargo run --release -p ch07-diffuse -- --diffuse lambertian --width 64 \
                       --seed 3";
        let flags = ch07().flags_of(command, &defaults()).unwrap();
        assert_eq!(flags.join(" "), "--diffuse lambertian --width 64 --seed 3");
    }

    #[test]
    fn a_setting_at_its_default_may_be_left_out_or_given() {
        let at_defaults = Case {
            page: "ch07-diffuse",
            settings: vec![("width", "64"), ("seed", "0"), ("diffuse", "in-ball")],
            build: "simd",
        };
        for (command, flags) in [
            (
                "cargo run --release -p ch07-diffuse -- --width 64",
                "--width 64",
            ),
            (
                "cargo run --release -p ch07-diffuse -- --width 64 --seed 0",
                "--width 64 --seed 0",
            ),
        ] {
            let got = at_defaults.flags_of(command, &defaults()).unwrap();
            assert_eq!(got.join(" "), flags);
        }
        let book = Case {
            page: "ch07-diffuse",
            settings: vec![("width", "200"), ("seed", "0")],
            build: "simd",
        };
        let got = book.flags_of("cargo run --release -p ch07-diffuse", &defaults());
        assert_eq!(got, Ok(vec![]));
    }

    #[test]
    fn a_command_that_differs_from_the_url_is_refused() {
        for command in [
            // A setting dropped, one added, one changed.
            "cargo run --release -p ch07-diffuse -- --width 64 --seed 3",
            "cargo run --release -p ch07-diffuse -- --width 64 --seed 3 --diffuse lambertian \
             --samples 8",
            "cargo run --release -p ch07-diffuse -- --width 64 --seed 4 --diffuse lambertian",
            // A default given that the URL did not ask for.
            "cargo run --release -p ch07-diffuse -- --width 64 --seed 3 --diffuse lambertian \
             --height 100",
            // Another chapter, no `--`, nothing after it, a flag without its value.
            "cargo run --release -p ch08-metal -- --width 64 --seed 3 --diffuse lambertian",
            "cargo run --release -p ch07-diffuse --width 64 --seed 3 --diffuse lambertian",
            "cargo run --release -p ch07-diffuse --",
            "cargo run --release -p ch07-diffuse -- --width 64 --seed 3 --diffuse lambertian -q",
            "cargo run --release -p ch07-diffuse",
        ] {
            assert!(ch07().flags_of(command, &defaults()).is_err(), "{command}");
        }
    }

    #[test]
    fn every_chapter_is_opened() {
        let cases = cases();
        for chapter in crate::native::chapters() {
            assert!(cases.iter().any(|c| c.page == chapter), "{chapter}");
        }
    }
}
