//! Beyond the book: the scenes a reader's choices ask for (`--chapter`, `--scene`, `--edition`,
//! `--image`), the same for the command and the live book's check page.

use crate::scene::Scene;
use common::editions::Edition;
use common::editions::stage;

/// What the reader said of their picture, each part optional.
#[derive(Clone, Copy, Debug, Default)]
pub struct Asked<'a> {
    /// The edition followed (`None`: the 2016 book, or found from the image).
    pub edition: Option<Edition>,
    /// The chapter: 2016's 1 to 12, or with an edition that edition's own number.
    pub chapter: Option<u32>,
    /// The chapter's scene, where a 2016 chapter has several.
    pub scene: Option<&'a str>,
    /// With an edition: the number of the image in its text.
    pub image: Option<u32>,
}

impl Asked<'_> {
    /// The one scene asked for, or the scenes to choose among (`None`: every scene the check
    /// knows); the error says what a reader may ask instead.
    pub fn scenes(&self) -> Result<(Option<Scene>, Option<Vec<Scene>>), String> {
        match (self.edition, self.chapter, self.image) {
            (None, Some(n), _) if n > 12 => Err(format!(
                "--chapter {n}: the 2016 book's chapters are 1 to 12 (an edition's own: --edition)"
            )),
            (None, Some(n), _) => Ok((Some(Scene::of_chapter(n, self.scene)?), None)),
            (None, None, _) => Ok((None, None)),
            (Some(e), _, Some(n)) => match stage::find(e, n) {
                Some(s) => Ok((Some(Scene::of_stage(s)), None)),
                None => Err(format!("--image {n}: {}", images_of(e))),
            },
            (Some(e), chapter, None) => {
                let of: Vec<Scene> = stage::all()
                    .iter()
                    .filter(|s| s.edition == e && chapter.is_none_or(|c| s.chapter_number() == c))
                    .map(Scene::of_stage)
                    .collect();
                if of.is_empty() {
                    let c = chapter.unwrap_or(0);
                    return Err(format!(
                        "--chapter {c}: {e} has no image in chapter {c}; {}",
                        images_of(e)
                    ));
                }
                Ok((None, Some(of)))
            }
        }
    }
}

/// "v4's images are 1 (chapter 2), 2 (chapter 4), …": what `--image` and `--chapter` accept.
fn images_of(e: Edition) -> String {
    let list: Vec<String> = stage::all()
        .iter()
        .filter(|s| s.edition == e)
        .map(|s| format!("{} (chapter {})", s.image, s.chapter_number()))
        .collect();
    format!("{e}'s images are {}", list.join(", "))
}
