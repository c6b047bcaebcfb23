//! Beyond the book: the progress bar of a render, and the order its rows are rendered in, so
//! that the bar's estimate of the time left holds.
//!
//! Rows differ in cost (the cover's sky rows are cheap, its ground rows dear), so a bar counting
//! rows from the top is too hopeful. Rows are handed out instead in an order whose every stretch
//! spreads over the whole image: the rows done by any moment are a fair sample of all of them,
//! and the time so far scales to the time left.

#[cfg(not(target_family = "wasm"))]
use indicatif::{HumanDuration, ProgressBar, ProgressState, ProgressStyle};
#[cfg(not(target_family = "wasm"))]
use std::fmt::Write;
use std::time::Duration;

/// A progress bar on the terminal; hidden elsewhere, and nothing at all in the browser (which
/// has no terminal, and whose build leaves the terminal code out).
pub struct Bar {
    #[cfg(not(target_family = "wasm"))]
    bar: ProgressBar,
}

impl Bar {
    /// A bar that draws nothing.
    #[must_use]
    pub fn hidden() -> Bar {
        Bar {
            #[cfg(not(target_family = "wasm"))]
            bar: ProgressBar::hidden(),
        }
    }

    /// Counts `n` more steps done.
    pub fn inc(&self, n: u64) {
        #[cfg(not(target_family = "wasm"))]
        self.bar.inc(n);
        #[cfg(target_family = "wasm")]
        let _ = n;
    }

    /// Removes the bar from the terminal.
    pub fn finish_and_clear(&self) {
        #[cfg(not(target_family = "wasm"))]
        self.bar.finish_and_clear();
    }
}

/// A bar counting `len` steps, each a `unit` (`renders`), drawn only if `shown` (and only on a
/// terminal, which the caller checks).
#[must_use]
pub fn counting_bar(len: u64, unit: &str, shown: bool) -> Bar {
    #[cfg(not(target_family = "wasm"))]
    if shown {
        let bar = ProgressBar::new(len);
        let template = format!("{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit}");
        bar.set_style(
            ProgressStyle::with_template(&template)
                .expect("a valid progress template")
                .progress_chars("=> "),
        );
        return Bar { bar };
    }
    let _ = (len, unit, shown);
    Bar::hidden()
}

/// The order rows `0..rows` are rendered in: bit-reversed (0, n/2, n/4, 3n/4, …), so that the
/// first k rows of it, and every stretch a thread takes, spread evenly over the image.
#[must_use]
pub fn row_order(rows: u32) -> Vec<u32> {
    let bits = u32::BITS - rows.saturating_sub(1).leading_zeros();
    if bits == 0 {
        return (0..rows).collect();
    }
    (0..1u64 << bits)
        .map(|k| (k as u32).reverse_bits() >> (u32::BITS - bits))
        .filter(|&row| row < rows)
        .collect()
}

/// The time left once `done` of `total` rows took `elapsed`, assuming the rest cost as much a
/// row as those done; `None` before the first row is done.
#[must_use]
pub fn time_left(done: u64, total: u64, elapsed: Duration) -> Option<Duration> {
    if done == 0 {
        return None;
    }
    let left = total.saturating_sub(done) as f64 / done as f64;
    Some(elapsed.mul_f64(left))
}

/// A bar counting `rows` rows, with [`time_left`] as its estimate; hidden unless `shown`.
#[cfg(not(target_family = "wasm"))]
#[must_use]
pub fn progress_bar(rows: u32, shown: bool) -> Bar {
    if !shown {
        return Bar::hidden();
    }
    let eta = |state: &ProgressState, out: &mut dyn Write| {
        let left = time_left(state.pos(), state.len().unwrap_or(0), state.elapsed());
        let _ = match left {
            Some(d) => write!(out, "{:#}", HumanDuration(d)),
            None => write!(out, "?"),
        };
    };
    let bar = ProgressBar::new(u64::from(rows));
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} rows, eta {left}")
            .expect("a valid progress template")
            .with_key("left", eta)
            .progress_chars("=> "),
    );
    Bar { bar }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_is_every_row_once_spread_out() {
        for rows in [1, 2, 3, 7, 8, 100, 800, 1025] {
            let order = row_order(rows);
            let mut sorted = order.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (0..rows).collect::<Vec<_>>(), "{rows} rows");
        }
        assert_eq!(row_order(8), [0, 4, 2, 6, 1, 5, 3, 7]);
        // The first quarter of 800 rows reaches within a few rows of the bottom.
        let quarter = &row_order(800)[..200];
        assert!(quarter.iter().max().unwrap() - quarter.iter().min().unwrap() > 790);
    }

    #[test]
    fn time_left_scales_the_time_so_far() {
        let s = Duration::from_secs;
        assert_eq!(time_left(0, 10, s(5)), None);
        assert_eq!(time_left(1, 4, s(2)), Some(s(6)));
        assert_eq!(time_left(4, 4, s(2)), Some(s(0)));
    }
}
