//! Beyond the book: the run-time plumbing every chapter shares (the command line, image files,
//! signals, and the loop that runs a render on every core with a progress bar).

pub mod cli;
pub mod error;
pub mod format;
pub mod interrupt;
pub mod output;
pub mod render;
