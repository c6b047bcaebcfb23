//! Beyond the book: the run-time plumbing every chapter shares (the command line, image files,
//! signals, the progress bar, and the loop that runs a render on every core).

pub mod cli;
pub mod error;
pub mod format;
pub mod interrupt;
pub mod output;
pub mod passes;
pub mod progress;
pub mod render;
