//! The later editions (beyond the 2016 book the chapters teach): version 3 (2020) and version 4
//! (2023-24), which most readers follow today. What they draw differently is described here as
//! data, beside the book's core, for the check, the chapters and the book to read:
//!
//! - `crt`: the two C libraries' `rand()`: glibc's, which the editions' programs draw from when
//!   built on Linux, and Microsoft's, which made every picture the editions publish;
//! - `cover`: the final scene's layout as v3's and v4's programs build it, draw for draw.
//!
//! The research behind it (every numbered image of both texts, and where a text, its pictures
//! and its author's program disagree) is in `docs/editions/`.

pub mod cover;
pub mod crt;
