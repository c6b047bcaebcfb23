//! Beyond the book: a live page's settings, read from its URL's query (`samples=16&seed=3`),
//! held to the page's limits, and the command line that draws the same picture.

use check::scene::Scene;
use clap::ValueEnum;
use common::book::diffuse::Diffuse;
use common::museum::bug::{Bug, Exhibit};
pub use common::museum::flag::name;
use common::plumbing::cli::parse_seed;
use common::plumbing::render::RenderSettings;

/// The widest or tallest picture a page draws (the command line has no such limit).
pub const MAX_SIDE: u32 = 1200;
/// The most samples per pixel a page draws.
pub const MAX_SAMPLES: u32 = 10_000;
/// The most samples in all (pixels times samples per pixel) a page draws: minutes, not hours.
pub const MAX_WORK: u64 = 100_000_000;

/// What a chapter's live canvas draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Live {
    /// The chapter's picture (and so its package).
    pub scene: Scene,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Samples per pixel (ignored by chapters 1 to 5, which sample each pixel corner once).
    pub samples: u32,
    /// The seed of the sampling noise.
    pub seed: u64,
    /// Chapter 7's diffuse direction.
    pub diffuse: Diffuse,
    /// A mistake of the bug museum, or its fix.
    pub exhibit: Option<Exhibit>,
}

impl Live {
    /// The page's settings before its query changes any: the book's, but the cover at 300×200
    /// (the book's 1200×800 takes a browser minutes).
    #[must_use]
    pub fn book(scene: Scene) -> Live {
        let (width, height) = Live::default_size(scene);
        Live {
            scene,
            width,
            height,
            samples: scene.book_samples().unwrap_or(1),
            seed: 0,
            diffuse: Diffuse::InBall,
            exhibit: None,
        }
    }

    fn default_size(scene: Scene) -> (u32, u32) {
        match scene {
            Scene::Ch12 => (300, 200),
            s => s.book_size(),
        }
    }

    /// Reads the settings of `package`'s page (`ch07-diffuse`) from its URL's query; a setting
    /// the chapter does not have, or a value out of bounds, is an error in one sentence.
    pub fn parse(package: &str, query: &str) -> Result<Live, String> {
        let chapter = Scene::ALL
            .into_iter()
            .find(|s| s.package() == package)
            .ok_or_else(|| format!("no chapter is called {package}"))?
            .chapter();
        let pairs: Vec<(&str, &str)> = query
            .trim_start_matches('?')
            .split('&')
            .filter(|p| !p.is_empty())
            .map(|p| p.split_once('=').unwrap_or((p, "")))
            .collect();
        let named = pairs.iter().find(|(k, _)| *k == "scene").map(|(_, v)| *v);
        // Without a scene, the chapter's last picture, which its binary draws by default too.
        let scene = Scene::of_chapter(chapter, named)?;
        let mut live = Live::book(scene);
        let sampled = scene.book_samples().is_some();
        for &(key, value) in &pairs {
            let number = |lo: u64, hi: u64| match value.parse::<u64>() {
                Ok(n) if (lo..=hi).contains(&n) => Ok(n),
                _ => Err(format!(
                    "{key}={value}: expected a whole number from {lo} to {hi}"
                )),
            };
            match key {
                "scene" | "report" => {}
                "width" => live.width = number(1, MAX_SIDE.into())? as u32,
                "height" => live.height = number(1, MAX_SIDE.into())? as u32,
                "samples" if sampled => live.samples = number(1, MAX_SAMPLES.into())? as u32,
                "seed" if sampled => {
                    live.seed = parse_seed(value).map_err(|e| format!("seed={value}: {e}"))?;
                }
                "diffuse" if chapter == 7 => {
                    live.diffuse = Diffuse::from_str(value, false).map_err(|_| {
                        format!("diffuse={value}: chapter 7's are in-ball and lambertian")
                    })?;
                }
                "bug" | "fix" => {
                    let taught: Vec<Bug> = Bug::ALL
                        .into_iter()
                        .filter(|b| b.chapter() == chapter)
                        .collect();
                    let bug = Bug::from_str(value, false)
                        .ok()
                        .filter(|b| taught.contains(b))
                        .ok_or_else(|| {
                            let names: Vec<String> = taught.iter().map(|b| name(*b)).collect();
                            match names.is_empty() {
                                true => format!("chapter {chapter} has no mistakes to show"),
                                false => format!(
                                    "{key}={value}: chapter {chapter} shows {}",
                                    names.join(", ")
                                ),
                            }
                        })?;
                    if live.exhibit.is_some() {
                        return Err("one mistake at a time: bug or fix, not both".into());
                    }
                    live.exhibit = Some(if key == "fix" {
                        bug.fixed()
                    } else {
                        bug.shown()
                    });
                }
                _ => return Err(format!("chapter {chapter}'s page has no setting {key}")),
            }
        }
        let work = u64::from(live.width) * u64::from(live.height) * u64::from(live.samples);
        if work > MAX_WORK {
            return Err(format!(
                "{}x{} at {} spp is {work} samples, over the page's {MAX_WORK}: \
                 run the command line for pictures this big",
                live.width, live.height, live.samples
            ));
        }
        Ok(live)
    }

    /// The render settings: the same size, sampling and seed the command line would use.
    #[must_use]
    pub fn settings(&self) -> RenderSettings {
        let s = RenderSettings::new(self.width, self.height).threads(1);
        match self.scene.book_samples() {
            None => s,
            Some(_) => s.jittered(self.samples).seed(self.seed),
        }
    }

    /// The command that writes the same picture: only the flags that differ from the binary's
    /// defaults, in the order `--help` lists them.
    #[must_use]
    pub fn command(&self) -> String {
        let mut flags = Vec::new();
        if (self.width, self.height) != self.scene.book_size() {
            flags.push(format!("--width {} --height {}", self.width, self.height));
        }
        if let Some(book) = self.scene.book_samples() {
            if self.samples != book {
                flags.push(format!("--samples {}", self.samples));
            }
            if self.seed != 0 {
                flags.push(format!("--seed {}", self.seed));
            }
        }
        let default = Scene::of_chapter(self.scene.chapter(), None);
        if let (Some(name), false) = (self.scene.scene_name(), default == Ok(self.scene)) {
            flags.push(format!("--scene {name}"));
        }
        if self.diffuse != Diffuse::InBall {
            flags.push("--diffuse lambertian".into());
        }
        if let Some(e) = self.exhibit {
            let flag = if e.fixed { "--fix" } else { "--bug" };
            flags.push(format!("{flag} {}", name(e.bug)));
        }
        let mut line = format!("cargo run --release -p {}", self.scene.package());
        if !flags.is_empty() {
            line.push_str(" -- ");
            line.push_str(&flags.join(" "));
        }
        line
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_query_gives_the_settings_and_the_command_that_draws_them() {
        let live = Live::parse("ch07-diffuse", "?samples=16&seed=3&diffuse=lambertian").unwrap();
        assert_eq!(
            (live.samples, live.seed, live.diffuse),
            (16, 3, Diffuse::Lambertian)
        );
        assert_eq!(
            live.command(),
            "cargo run --release -p ch07-diffuse -- --samples 16 --seed 3 --diffuse lambertian"
        );
        let book = Live::parse("ch05-normals", "").unwrap();
        assert_eq!(book.command(), "cargo run --release -p ch05-normals");
        let single = Live::parse("ch05-normals", "scene=single&width=64&height=32").unwrap();
        assert_eq!(
            single.command(),
            "cargo run --release -p ch05-normals -- --width 64 --height 32 --scene single"
        );
        let cover = Live::parse("ch12-cover", "report=1").unwrap();
        assert_eq!(
            cover.command(),
            "cargo run --release -p ch12-cover -- --width 300 --height 200"
        );
        let fixed = Live::parse("ch09-dielectric", "fix=never-reflects").unwrap();
        assert_eq!(
            fixed.command(),
            "cargo run --release -p ch09-dielectric -- --fix never-reflects"
        );
    }

    #[test]
    fn settings_the_chapter_lacks_or_out_of_bounds_are_refused_in_words() {
        let refused = |page: &str, query: &str| Live::parse(page, query).unwrap_err();
        assert_eq!(
            refused("ch04-sphere", "samples=4"),
            "chapter 4's page has no setting samples"
        );
        assert_eq!(
            refused("ch07-diffuse", "width=0"),
            "width=0: expected a whole number from 1 to 1200"
        );
        assert!(refused("ch08-metal", "bug=acne").contains("chapter 8 shows fuzz-absorbed"));
        assert!(refused("ch07-diffuse", "bug=acne&fix=acne").contains("one mistake at a time"));
        assert!(
            refused("ch12-cover", "width=1200&height=800&samples=200").contains("over the page's")
        );
        assert!(refused("ch10-camera", "scene=wide").contains("its scenes are fov, look-at, zoom"));
        assert_eq!(
            refused("ch13-next-week", ""),
            "no chapter is called ch13-next-week"
        );
    }
}
