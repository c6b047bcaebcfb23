//! The cover rendered with its hits handed over: how long a render takes when finding what each
//! ray hits costs nothing, the floor under any acceleration structure.
//!
//! A first render through the list records, query by query, which sphere each ray hit and where.
//! A second render asks an [`Oracle`] instead, which answers each query from that record in
//! turn. Everything else (camera, sampling, scattering, the generators, the loop) runs as in a
//! real render, so the image comes out byte for byte the same, and its time is all the work
//! that is not the search. Both renders run on one thread, so the queries come in one order
//! (on more, they would interleave differently, and the image check would fail).

use common::book::hittable::{HitRecord, Hittable, HittableList};
use common::book::material::Material;
use common::book::ray::Ray;
use common::book::sphere::Sphere;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// One query's answer: the sphere hit (its index in the list) and the ray parameter there.
type Answer = Option<(u32, f64)>;

/// A list of spheres that writes down every answer it gives.
#[derive(Debug)]
pub struct Recorder<'a> {
    list: &'a HittableList<Sphere<Material>>,
    answers: Mutex<Vec<Answer>>,
}

impl<'a> Recorder<'a> {
    /// A recorder over `list`, with nothing recorded yet.
    #[must_use]
    pub fn new(list: &'a HittableList<Sphere<Material>>) -> Recorder<'a> {
        Recorder {
            list,
            answers: Mutex::new(Vec::new()),
        }
    }

    /// An oracle that gives the recorded answers again, in the order they were given.
    ///
    /// Panics if a thread panicked while recording.
    #[must_use]
    pub fn into_oracle(self) -> Oracle<'a> {
        Oracle {
            spheres: &self.list.objects,
            answers: self.answers.into_inner().expect("no panic while recording"),
            next: AtomicUsize::new(0),
            test: false,
        }
    }
}

impl Hittable for Recorder<'_> {
    type Material = Material;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, Material>> {
        let rec = self.list.hit(ray, t_min, t_max);
        let answer = rec.map(|r| {
            // The list's record points into its own spheres: the offset is the sphere's index.
            let offset = std::ptr::from_ref(r.material) as usize
                - std::ptr::from_ref(&self.list.objects[0].material) as usize;
            ((offset / size_of::<Sphere<Material>>()) as u32, r.t)
        });
        self.answers
            .lock()
            .expect("no panic while recording")
            .push(answer);
        rec
    }
}

/// Answers each query with the next recorded answer, doing only what every hit must: the point
/// and the normal of the sphere it names.
#[derive(Debug)]
pub struct Oracle<'a> {
    spheres: &'a [Sphere<Material>],
    answers: Vec<Answer>,
    // Atomic only to be `Sync`; a relaxed load and store is a plain move on x86-64.
    next: AtomicUsize,
    /// Whether to find the hit by testing the sphere named, as the best possible search would.
    test: bool,
}

impl Oracle<'_> {
    /// The same oracle, rewound, that tests the one sphere each answer names instead of being
    /// told where the ray meets it: the cost of a search that always goes straight to the right
    /// sphere (and proves a miss for free).
    #[must_use]
    pub fn testing(mut self, test: bool) -> Self {
        self.test = test;
        self.rewind();
        self
    }

    /// Rewinds to the first answer, to render again.
    pub fn rewind(&self) {
        self.next.store(0, Ordering::Relaxed);
    }

    /// How many queries were recorded, and how many have been answered since the last rewind.
    #[must_use]
    pub fn progress(&self) -> (usize, usize) {
        (self.answers.len(), self.next.load(Ordering::Relaxed))
    }
}

// ANCHOR: oracle_hit
impl Hittable for Oracle<'_> {
    type Material = Material;

    #[inline]
    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, Material>> {
        let next = self.next.load(Ordering::Relaxed);
        self.next.store(next + 1, Ordering::Relaxed);
        // Past the end is a miss: `progress` shows a replay that asked more than was recorded.
        let (index, t) = self.answers.get(next).copied().flatten()?;
        let sphere = &self.spheres[index as usize];
        if self.test {
            return sphere.hit(ray, t_min, t_max);
        }
        // As `Sphere::hit` makes its record; a byte-identical image shows it is the same.
        let p = ray.at(t);
        Some(HitRecord {
            t,
            p,
            normal: (p - sphere.center) / sphere.radius,
            material: &sphere.material,
        })
    }
}
// ANCHOR_END: oracle_hit

#[cfg(test)]
mod tests {
    use super::*;
    use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
    use ch12_cover::{Accel, render_cover, render_with};
    use common::book::vec3::Vec3;
    use common::plumbing::render::RenderSettings;

    #[test]
    fn the_oracle_renders_the_real_image() {
        let settings = RenderSettings::new(30, 20).jittered(3).threads(1);
        let list = world_on_grid(Layout::Book, BOOK_GRID);
        let real = render_with(list.clone(), Accel::Bvh, &settings);
        let recorder = Recorder::new(&list);
        let recorded = render_cover(&recorder, &settings);
        let oracle = recorder.into_oracle();
        let replayed = render_cover(&oracle, &settings);
        assert_eq!(recorded.image.pixels(), real.image.pixels());
        assert_eq!(replayed.image.pixels(), real.image.pixels());
        // Every recorded answer was asked for, one query per traced ray.
        let (recorded, answered) = oracle.progress();
        assert_eq!(recorded, answered);
        assert_eq!(answered as u64, real.stats.rays);
        // Testing the sphere named gives the same hits.
        let oracle = oracle.testing(true);
        let tested = render_cover(&oracle, &settings);
        assert_eq!(tested.image.pixels(), real.image.pixels());
        assert_eq!(oracle.progress().1, answered);
        let oracle = oracle.testing(false);
        // A replay out of step is another image: the oracle is not just passing the test.
        oracle.rewind();
        let _ = oracle.hit(&Ray::new(Vec3::ZERO, Vec3::ZERO), 0.0, 1.0);
        let shifted = render_cover(&oracle, &settings);
        assert_ne!(shifted.image.pixels(), real.image.pixels());
    }
}
