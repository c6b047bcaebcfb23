//! The progress bar's estimate of the time left, on the cover, whose rows differ most in cost:
//! the sky at the top is cheap, the spheres and ground below dear.
//!
//! No clock is read: the cover's cost of each row is measured once by counting its rays, and a
//! render is simulated as the render loop runs one (each thread takes the next row of
//! `row_order` when it is free). The estimate the bar shows when a quarter of the rows is done
//! must be within 30 % of the time that is really left; counting rows from the top, as the bar
//! once did, is shown failing the same test.

use ch12_cover::camera;
use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use common::accel::bvh::Bvh;
use common::book::trace::Tracer;
use common::plumbing::progress::{row_order, time_left};
use common::plumbing::render::{RenderSettings, render};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

/// Rays traced in each row of the cover at `width` x `height`, top row first.
fn cover_row_rays(width: u32, height: u32, samples: u32) -> Vec<u64> {
    let world = Bvh::from(world_on_grid(Layout::Book, BOOK_GRID));
    let settings = RenderSettings::new(width, height).jittered(samples);
    let camera = camera(settings.aspect());
    let rows: Vec<AtomicU64> = (0..height).map(|_| AtomicU64::new(0)).collect();
    render(&settings, |u, v, sampler| {
        let before = sampler.rays();
        let ray = camera.get_ray_through_lens(u, v, &mut sampler.rng);
        let color = Tracer::BOOK.ray_color(&ray, &world, sampler);
        // A jittered v stays inside its row j: v in [j/ny, (j+1)/ny); rows are stored top first.
        let j = ((v * f64::from(height)) as usize).min(height as usize - 1);
        rows[height as usize - 1 - j].fetch_add(sampler.rays() - before, Ordering::Relaxed);
        color
    });
    rows.into_iter().map(AtomicU64::into_inner).collect()
}

/// When each row is finished, in the order they finish, if `threads` workers each take the
/// next row of `order` as soon as they are free; a row costs its rays in nanoseconds.
fn finish_times(costs: &[u64], order: &[u32], threads: usize) -> Vec<u64> {
    let mut free = vec![0u64; threads];
    let mut done: Vec<u64> = order
        .iter()
        .map(|&row| {
            let worker = (0..threads).min_by_key(|&w| free[w]).unwrap();
            free[worker] += costs[row as usize];
            free[worker]
        })
        .collect();
    done.sort_unstable();
    done
}

/// The estimate shown when a quarter of the rows is done, and the time really left then.
fn at_a_quarter(done: &[u64]) -> (f64, f64) {
    let total = done.len() as u64;
    let k = done.len().div_ceil(4);
    let now = done[k - 1];
    let estimate = time_left(k as u64, total, Duration::from_nanos(now)).unwrap();
    let truth = done[done.len() - 1] - now;
    (estimate.as_secs_f64(), truth as f64 * 1e-9)
}

/// The estimate over the truth, for `order` on `threads` workers.
fn ratio(costs: &[u64], order: &[u32], threads: usize) -> f64 {
    let (estimate, truth) = at_a_quarter(&finish_times(costs, order, threads));
    estimate / truth
}

#[test]
fn the_estimate_at_a_quarter_is_within_30_percent_on_the_cover() {
    let (width, height) = (300, 200);
    let costs = cover_row_rays(width, height, 8);
    // The premise: the cover's rows differ a lot in cost.
    let (cheap, dear) = (costs.iter().min().unwrap(), costs.iter().max().unwrap());
    assert!(*dear > 3 * cheap, "rows cost {cheap} to {dear} rays");
    let order = row_order(height);
    for threads in [1, 2, 3, 8] {
        let r = ratio(&costs, &order, threads);
        eprintln!("{threads} threads: estimate / truth at a quarter {r:.3}");
        assert!((0.7..=1.3).contains(&r), "{threads} threads: {r:.3}");
    }
    // Rows from the top, on one thread, or on two taking a half each (as rayon split them).
    let top_down: Vec<u32> = (0..height).collect();
    let one = ratio(&costs, &top_down, 1);
    let mut halves: Vec<u64> = costs
        .chunks(costs.len() / 2)
        .flat_map(|half| {
            half.iter().scan(0, |t, c| {
                *t += c;
                Some(*t)
            })
        })
        .collect();
    halves.sort_unstable();
    let (estimate, truth) = at_a_quarter(&halves);
    let two = estimate / truth;
    eprintln!("top down: estimate / truth {one:.3} on one thread, {two:.3} on two halves");
    assert!(one < 0.7 && two < 0.7, "top down {one:.3}, halves {two:.3}");
}
