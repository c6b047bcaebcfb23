//! The editions (beyond the 2016 book): a chapter's `--edition v3|v4 [--image N]`, which renders
//! the later edition's picture of the chapter's stage instead of 2016's, at the edition's size
//! and samples unless the flags say otherwise.

use crate::book::image::Gamma;
use crate::book::sampling::Sampling;
use crate::editions::Edition;
use crate::editions::picture::{height_for, render_stage};
use crate::editions::stage::{Levels, Stage, all, of_chapter};
use crate::plumbing::cli::{ImageArgs, Job, RenderArgs};
use crate::plumbing::error::Error;

/// The flags that choose a later edition's picture of chapter `C`'s stage.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct EditionArgs<const C: u32> {
    /// Render a later edition's picture of this chapter's stage instead of 2016's.
    #[arg(long, value_enum)]
    pub edition: Option<Edition>,
    /// With --edition: which of its numbered images [default: the last of this chapter's].
    #[arg(long, requires = "edition", value_name = "N")]
    pub image: Option<u32>,
}

impl Levels {
    /// How the edition writes a linear colour.
    #[must_use]
    pub fn gamma(self) -> Gamma {
        match self {
            Levels::Fine => Gamma::Fine,
            Levels::Clamped => Gamma::Clamped,
            Levels::ClampedGamma => Gamma::ClampedTwo,
            Levels::Book => Gamma::Two,
        }
    }
}

/// A later edition's picture to render, and where it goes.
#[derive(Debug)]
pub struct EditionJob {
    /// The render and its output.
    pub job: Job,
    /// The picture.
    pub stage: &'static Stage,
}

impl EditionJob {
    /// Renders the picture and writes it with the edition's levels.
    pub fn run(self) -> Result<(), Error> {
        let rendered = render_stage(self.stage, &self.job.settings);
        self.job.write(&rendered, self.stage.levels.gamma())
    }
}

impl<const C: u32> EditionArgs<C> {
    /// The stage asked for, if any: an error names the images the chapter has.
    pub fn stage(&self) -> Result<Option<&'static Stage>, Error> {
        let Some(edition) = self.edition else {
            return Ok(None);
        };
        // 2016's chapter 2 redraws chapter 1's gradient, as the editions' vec3 chapters do.
        let chapter = if C == 2 { 1 } else { C };
        let here: Vec<&'static Stage> = of_chapter(edition, chapter).collect();
        let numbers = || {
            here.iter()
                .map(|s| s.image.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self.image {
            None => here.last().copied().map(Some).ok_or_else(|| {
                Error::Usage(format!("{edition} has no picture of chapter {C}'s stage"))
            }),
            Some(n) => match here.iter().find(|s| s.image == n) {
                Some(s) => Ok(Some(*s)),
                None => {
                    let elsewhere = all()
                        .iter()
                        .find(|s| s.edition == edition && s.image == n)
                        .map_or(String::new(), |s| {
                            format!(" (Image {n} is chapter {}'s stage)", s.chapter)
                        });
                    Err(Error::Usage(format!(
                        "--image {n}: {edition}'s images of chapter {C}'s stage are {}{elsewhere}",
                        numbers()
                    )))
                }
            },
        }
    }

    /// The job for an unsampled chapter (1 to 5), if an edition was asked for.
    pub fn open_image<const W: u32, const H: u32>(
        &self,
        image: &ImageArgs<W, H>,
    ) -> Result<Option<EditionJob>, Error> {
        let Some(stage) = self.stage()? else {
            return Ok(None);
        };
        let job = image.open_sized(size(stage, image))?;
        Ok(Some(EditionJob { job, stage }))
    }

    /// The job for a sampled chapter (6 on), if an edition was asked for.
    pub fn open_render<const W: u32, const H: u32, const S: u32>(
        &self,
        render: &RenderArgs<W, H, S>,
    ) -> Result<Option<EditionJob>, Error> {
        let Some(stage) = self.stage()? else {
            return Ok(None);
        };
        let (image, noise) = (&render.image, &render.noise);
        let mut job = image.open_sized(size(stage, image))?;
        if let Some(book) = stage.samples {
            job.settings.sampling = Sampling::Jittered {
                samples: noise.samples.unwrap_or(book),
            };
        }
        job.settings.seed = noise.seed;
        job.settings.shard = noise.shard;
        Ok(Some(EditionJob { job, stage }))
    }
}

/// The size for `stage` from the flags: a width alone gets the edition's height for it
/// (`int(width / aspect)`); otherwise as for the chapter's own picture, from the text's size.
fn size<const W: u32, const H: u32>(stage: &Stage, image: &ImageArgs<W, H>) -> (u32, u32) {
    match (image.width, image.height) {
        (Some(w), None) => (w, height_for(stage, w).max(1)),
        _ => image.size_from(stage.size),
    }
}
