//! Measurements: error against a reference, fitted slopes, CPU time, and the machine.

use common::book::image::Image;

/// The root-mean-square difference of two images in linear colour, over every channel.
///
/// Panics if their sizes differ.
#[must_use]
pub fn rmse(a: &Image, b: &Image) -> f64 {
    assert_eq!(
        (a.width(), a.height()),
        (b.width(), b.height()),
        "sizes differ"
    );
    let sum: f64 = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .map(|(p, q)| (*p - *q).length_squared())
        .sum();
    (sum / (3 * a.pixels().len()) as f64).sqrt()
}

/// The least-squares slope of log y against log x.
#[must_use]
pub fn log_log_slope(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points.iter().map(|&(x, y)| (x.ln(), y.ln())).collect();
    let n = logs.len() as f64;
    let (mx, my) = logs
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) = logs.iter().fold((0.0, 0.0), |(a, b), &(x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    sxy / sxx
}

/// CPU seconds (user + system, all threads) this process has used so far, from /proc; `None`
/// where /proc is not there.
#[must_use]
pub fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name, which is in parentheses and may hold spaces.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i)?.parse::<f64>().ok();
    // utime and stime are fields 14 and 15 of stat(5), 12 and 13 after the name; Linux
    // reports them in USER_HZ, which is 100 on every architecture.
    Some((ticks(11)? + ticks(12)?) / 100.0)
}

/// The machine, for the charts and the README: cores and CPU model.
#[must_use]
pub fn machine() -> String {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    format!("{cores} cores, {model}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::book::vec3::Color;

    #[test]
    fn slope_of_a_power_law_is_its_exponent() {
        let points: Vec<(f64, f64)> = (1..10)
            .map(|i| (f64::from(i), 3.0 / f64::from(i).sqrt()))
            .collect();
        assert!((log_log_slope(&points) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn rmse_counts_every_channel() {
        let a = Image::from_pixels(2, 1, vec![Color::ZERO, Color::ZERO]);
        let b = Image::from_pixels(2, 1, vec![Color::new(0.3, 0.0, 0.0), Color::ZERO]);
        assert!((rmse(&a, &b) - (0.09f64 / 6.0).sqrt()).abs() < 1e-15);
        assert_eq!(rmse(&a, &a), 0.0);
    }

    #[test]
    fn this_process_has_used_some_cpu() {
        let before = cpu_seconds().unwrap();
        let mut x = 0u64;
        while cpu_seconds().unwrap() < before + 0.02 {
            x = x.wrapping_add(1);
        }
        assert!(x > 0);
    }
}
