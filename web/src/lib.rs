//! Beyond the book: the live book. The chapters' own render functions and the check tool's
//! library, compiled to WebAssembly and run in a Web Worker of each page, so a reader can watch a
//! chapter's picture converge, turn its knobs, and have their own render checked, with nothing
//! to install and nothing sent anywhere.
//!
//! - [`live`]: a page's settings, read from its URL, and the command line that draws the same;
//! - [`chapter`]: each chapter's picture drawn by that chapter's own code;
//! - [`judge`]: the check of a dropped file, as the `check` command gives it;
//! - [`fnv`]: the digest a finished canvas carries, so any tool can compare it;
//! - [`json`]: the few words of JSON the page reads;
//! - [`ffi`]: the functions the page's script calls (plain exports: no generated glue).

pub mod chapter;
pub mod ffi;
pub mod fnv;
pub mod json;
pub mod judge;
pub mod live;
