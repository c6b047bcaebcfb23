//! The later editions (beyond the 2016 book the chapters teach): version 3 (2020) and version 4
//! (2023-24), which most readers follow today. What they draw differently is described here as
//! data, beside the book's core, for the check, the chapters and the book to read:
//!
//! - `flag`: a chapter's `--edition` and `--image`;
//! - `stage`: every numbered image of both texts that a follower's program renders whole;
//! - `methods`: the methods the editions compute differently, each a named variant;
//! - `world`: the spheres of each traced image;
//! - `picture`: one image, sample by sample, through the book's own tracer;
//! - `printed`: the sphere solved as the listings print it, for the acne stages;
//! - `crt`: the two C libraries' `rand()`: glibc's, which the editions' programs draw from when
//!   built on Linux, and Microsoft's, which made every picture the editions publish;
//! - `cover`: the final scene's layout as v3's and v4's programs build it, draw for draw.
//!
//! The research behind it (every numbered image of both texts, and where a text, its pictures
//! and its author's program disagree) is in `docs/editions/`.

pub mod cover;
pub mod crt;
pub mod flag;
pub mod methods;
pub mod picture;
pub mod printed;
pub mod stage;
pub mod world;

/// A later edition of the book.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, clap::ValueEnum)]
pub enum Edition {
    /// Version 3.2.3 (2020).
    V3,
    /// Version 4 (2023-24), as its release branch (4.0.0-alpha.1).
    V4,
}

impl std::fmt::Display for Edition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Edition::V3 => "v3",
            Edition::V4 => "v4",
        })
    }
}
