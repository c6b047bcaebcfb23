//! Chapter 12 (beyond the book): the hot path allocates nothing per ray. An allocator that counts
//! what it hands out watches two renders of the cover that trace eight times as many rays as each
//! other; the allocations must not follow the rays.

use ch12_cover::scene::{Layout, world};
use ch12_cover::{render_cover, render_in_pairs};
use common::accel::bvh::Bvh;
use common::book::hittable::HittableList;
use common::plumbing::render::RenderSettings;
use std::alloc::{GlobalAlloc, Layout as MemoryLayout, System};
use std::sync::atomic::{AtomicU64, Ordering};

/// The system allocator, counting its allocations.
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: every call is passed unchanged to the system allocator, which upholds the contract.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: MemoryLayout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: MemoryLayout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: MemoryLayout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

/// A render of the cover: the rays it traced.
type Render<'a> = &'a dyn Fn(&RenderSettings) -> u64;

/// Allocations made and rays traced by one `render` at `samples` per pixel.
fn allocations(render: Render<'_>, samples: u32, threads: usize) -> (u64, u64) {
    let settings = RenderSettings::new(48, 32)
        .jittered(samples)
        .seed(2)
        .threads(threads);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let rays = render(&settings);
    (ALLOCATIONS.load(Ordering::Relaxed) - before, rays)
}

/// Panics unless eight times the rays cost (almost) no more allocations.
fn assert_flat(name: &str, render: Render<'_>, threads: usize) {
    // A warm-up: each render's pool starts new threads, whose stacks grow once per render.
    let _ = allocations(render, 1, threads);
    let (few, few_rays) = allocations(render, 1, threads);
    let (many, many_rays) = allocations(render, 8, threads);
    let extra_rays = many_rays - few_rays;
    eprintln!(
        "{name}, {threads} thread(s): {few} allocations for {few_rays} rays, {many} for {many_rays}"
    );
    assert!(extra_rays > 20_000, "{name}: {extra_rays} more rays");
    // The thread pool and the image allocate per render, not per ray. Allow the pool's own
    // bookkeeping some slack: far below one allocation per thousand rays.
    assert!(
        many.abs_diff(few) < extra_rays / 1000,
        "{name}, {threads} thread(s): {few} allocations for {few_rays} rays, {many} for {many_rays}"
    );
}

#[test]
fn tracing_rays_through_the_list_and_the_bvh_allocates_nothing_per_ray() {
    let list: HittableList<_> = world(Layout::Book);
    let bvh = Bvh::from(list.clone());
    for threads in [1, 2] {
        assert_flat("list", &|s| render_cover(&list, s).stats.rays, threads);
        assert_flat("bvh", &|s| render_cover(&bvh, s).stats.rays, threads);
        let pairs = |s: &RenderSettings| render_in_pairs(&bvh, s).stats.rays;
        assert_flat("bvh in pairs", &pairs, threads);
    }
}
