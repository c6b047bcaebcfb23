//! Beyond the book: stopping cleanly on SIGINT or SIGTERM, so an interrupted render writes nothing.
//!
//! A signal only sets a flag; the render loop polls it between samples and stops, and writing
//! an image checks it before the rename, so the temporary file is dropped (deleted) and a file
//! already at the output path is left as it was. A second signal ends the process at once.

#[cfg(not(target_family = "wasm"))]
use std::sync::atomic::AtomicBool;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// SIGINT, the signal Ctrl-C sends (POSIX's number, so the browser build has it too).
pub const SIGINT: i32 = 2;
/// SIGTERM, the signal `kill` and batch schedulers send.
pub const SIGTERM: i32 = 15;

/// A flag that a signal (or a caller) raises to ask a render to stop; clones share the flag.
#[derive(Clone, Debug, Default)]
pub struct Interrupt {
    /// The number of the signal that arrived, 0 while none has.
    signal: Arc<AtomicUsize>,
}

impl PartialEq for Interrupt {
    /// Two handles are equal when they share one flag.
    fn eq(&self, other: &Interrupt) -> bool {
        Arc::ptr_eq(&self.signal, &other.signal)
    }
}

impl Interrupt {
    /// A flag no signal raises: only [`Interrupt::raise`] does (for tests and embedders).
    #[must_use]
    pub fn new() -> Interrupt {
        Interrupt::default()
    }

    /// Raises the flag as if `signal` had arrived.
    pub fn raise(&self, signal: i32) {
        let _ =
            self.signal
                .compare_exchange(0, signal as usize, Ordering::Relaxed, Ordering::Relaxed);
    }

    /// Whether the flag is up: cheap enough to poll once a sample.
    #[inline]
    #[must_use]
    pub fn is_raised(&self) -> bool {
        self.signal.load(Ordering::Relaxed) != 0
    }

    /// The signal that raised the flag, if one has.
    #[must_use]
    pub fn signal(&self) -> Option<i32> {
        match self.signal.load(Ordering::Relaxed) {
            0 => None,
            s => Some(s as i32),
        }
    }
}

/// The name of a signal for the error line, or its number.
#[must_use]
pub fn signal_name(signal: i32) -> String {
    match signal {
        SIGINT => "SIGINT".into(),
        SIGTERM => "SIGTERM".into(),
        s => format!("signal {s}"),
    }
}

static PROCESS: OnceLock<Option<Interrupt>> = OnceLock::new();

/// Makes SIGINT and SIGTERM raise the process's flag (once; later calls do nothing).
///
/// Chapter binaries call this through `cli::parse`; tests that never call it keep the default
/// behaviour, so Ctrl-C still ends `cargo test`.
pub fn install() {
    #[cfg(not(target_family = "wasm"))]
    PROCESS.get_or_init(|| {
        let flag = Interrupt::new();
        let again = Arc::new(AtomicBool::new(false));
        for signal in [SIGINT, SIGTERM] {
            // Registered first, so it sees `again` as it was before this signal: a second
            // signal exits at once, the usual escape from a stuck program.
            let exit = 128 + signal;
            let ok = signal_hook::flag::register_conditional_shutdown(signal, exit, again.clone())
                .and_then(|_| signal_hook::flag::register(signal, again.clone()))
                .and_then(|_| {
                    signal_hook::flag::register_usize(signal, flag.signal.clone(), signal as usize)
                });
            if ok.is_err() {
                // Without a handler the signal keeps its default action: still no partial
                // file at the output path, because the image is only ever renamed into place.
                return None;
            }
        }
        Some(flag)
    });
}

/// The process's flag, if [`install`] has run.
#[must_use]
pub fn installed() -> Option<Interrupt> {
    PROCESS.get().cloned().flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_signal_is_kept() {
        let flag = Interrupt::new();
        assert!(!flag.is_raised() && flag.signal().is_none());
        let shared = flag.clone();
        shared.raise(SIGTERM);
        flag.raise(SIGINT);
        assert_eq!(flag.signal(), Some(SIGTERM));
        assert_eq!(shared, flag);
        assert_ne!(Interrupt::new(), flag);
        assert_eq!(signal_name(SIGINT), "SIGINT");
    }
}
