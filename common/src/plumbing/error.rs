//! Beyond the book: why a program could not do what it was asked, and the exit status that says so.

use crate::plumbing::interrupt::signal_name;
use std::fmt;

/// Why a chapter could not do what it was asked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// The user asked for something not allowed: exit status 2.
    Usage(String),
    /// The work itself failed (a write error, say): exit status 1.
    Failed(String),
    /// A signal stopped the work, and `what` says what was left undone: exit status 128 + signal.
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// What was not written, in a few words.
        what: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) | Error::Failed(m) => write!(f, "error: {m}"),
            Error::Interrupted { signal, what } => {
                write!(f, "interrupted by {}: {what}", signal_name(*signal))
            }
        }
    }
}

impl std::error::Error for Error {}
