//! Beyond the book: the spheres a beam of camera rays may meet, found once for a tile of the
//! image (`accel::tiles`), and a camera ray's hit among them, tested nearest first, in place of
//! a walk through the tree.

use super::leaf::{next_up, wins};
use super::node::WIDTH;
use super::{Bvh, Found};
use crate::accel::beam::Beam;
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;

/// A sphere a beam may meet ([`Bvh::met_by`]): where it is in the tree, and the least ray
/// parameter at which a ray of the beam can reach it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Met {
    earliest: f64,
    sphere: u32,
}

impl<M> Bvh<M> {
    /// The spheres `beam` may meet, nearest first, for [`Bvh::hit_among`], found by walking the
    /// tree, a node's children tested by the balls around their boxes; `None` once there are
    /// more than `most` (then a ray of the beam is better off walking the tree).
    #[must_use]
    pub fn met_by(&self, beam: &Beam, most: usize) -> Option<Vec<Met>> {
        let mut met = Vec::new();
        let mut todo = vec![self.root];
        while let Some(child) = todo.pop() {
            if child.is_leaf() {
                for sphere in child.first..child.first + child.count {
                    let (s, _) = &self.spheres[sphere as usize];
                    if let Some(earliest) = beam.meets(s.center, s.radius) {
                        met.push(Met { earliest, sphere });
                    }
                }
                if met.len() > most {
                    return None;
                }
                continue;
            }
            let node = &self.nodes[child.first as usize];
            for k in 0..WIDTH {
                // An unused slot has no box; a used one's is padded, so the ball around it holds
                // every sphere of the subtree.
                let Some(bounds) = node.slot(k) else { continue };
                let half_diagonal = 0.5 * (bounds.max - bounds.min).length();
                if beam.meets(bounds.centroid(), half_diagonal).is_some() {
                    todo.push(node.children[k]);
                }
            }
        }
        met.sort_unstable_by(|a, b| {
            a.earliest
                .total_cmp(&b.earliest)
                .then(a.sphere.cmp(&b.sphere))
        });
        Some(met)
    }

    /// The hit [`Hittable::hit`] gives `ray` in `(t_min, ∞)`, for a ray that can meet no sphere
    /// but those in `among` (from [`Bvh::met_by`] for a beam the ray is in), tested nearest
    /// first until the rest are known to be no nearer.
    #[inline]
    #[must_use]
    pub fn hit_among(&self, ray: &Ray, t_min: f64, among: &[Met]) -> Option<Found<'_, M>> {
        let mut closest = f64::INFINITY;
        let mut best: Option<(u32, &Sphere<M>)> = None;
        for met in among {
            if met.earliest > closest {
                break;
            }
            let (sphere, index) = &self.spheres[met.sphere as usize];
            // Also take a hit at exactly the best t, to apply the list's tie rule.
            let Some(t) = sphere.nearest_root(ray, t_min, next_up(closest)) else {
                continue;
            };
            if wins(t, *index, closest, best) {
                closest = t;
                best = Some((*index, sphere));
            }
        }
        best.map(|(_, sphere)| Found { sphere, t: closest })
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::random_spheres;
    use super::*;
    use crate::book::hittable::{HitRecord, Hittable, HittableList};
    use crate::book::random::{pixel_rng, uniform};
    use crate::book::vec3::Vec3;

    #[test]
    fn a_camera_ray_finds_the_lists_hit_among_the_spheres_its_beam_meets() {
        use crate::book::camera::Camera;
        let spheres = random_spheres(300, 9);
        let list: HittableList<_> = spheres.iter().copied().collect();
        let bvh = Bvh::new(spheres);
        let up = Vec3::new(0.0, 1.0, 0.0);
        let camera = Camera::with_lens(
            Vec3::new(25.0, 6.0, 18.0),
            Vec3::splat(5.0),
            up,
            40.0,
            1.5,
            0.5,
            20.0,
        );
        let mut rng = pixel_rng(10, 3);
        let (mut hits, mut tested, mut met_at_all) = (0, 0, 0);
        let key = |r: Option<HitRecord<'_, u32>>| r.map(|r| (r.t.to_bits(), *r.material, r.p));
        // Patches of a 60 x 40 image, 1 to 16 pixels a side, at random places.
        for patch in 0..400 {
            let side = 1 + patch % 16;
            let (i, j) = (
                (uniform(&mut rng) * 44.0) as u32,
                (uniform(&mut rng) * 24.0) as u32,
            );
            let s = (f64::from(i) / 60.0, f64::from(i + side) / 60.0);
            let t = (f64::from(j) / 40.0, f64::from(j + side) / 40.0);
            let met = bvh
                .met_by(&Beam::through(&camera, s, t), usize::MAX)
                .expect("no limit");
            met_at_all += met.len();
            assert!(met.windows(2).all(|w| w[0].earliest <= w[1].earliest));
            // Equally near spheres in the other order (each twin's second first): the tie rule,
            // not the order, must give the hit to the first in the list.
            let mut swapped = met.clone();
            swapped.sort_by(|a, b| {
                a.earliest
                    .total_cmp(&b.earliest)
                    .then(b.sphere.cmp(&a.sphere))
            });
            for _ in 0..50 {
                let u = s.0 + (s.1 - s.0) * uniform(&mut rng);
                let v = t.0 + (t.1 - t.0) * uniform(&mut rng);
                let ray = camera.get_ray_through_lens(u, v, &mut rng);
                let among = bvh.hit_among(&ray, 0.001, &met).map(|f| f.record(&ray));
                assert_eq!(key(among), key(list.hit(&ray, 0.001, f64::INFINITY)));
                let swapped = bvh.hit_among(&ray, 0.001, &swapped).map(|f| f.record(&ray));
                assert_eq!(key(swapped), key(among));
                tested += 1;
                hits += usize::from(among.is_some());
            }
        }
        // Most rays hit (each a tie between twins, which the list gives to the first), and
        // each patch's list leaves out most of the 602 spheres of this crowded box.
        assert!(hits > tested / 2, "{hits} hits of {tested}");
        assert!(
            met_at_all < 400 * 602 / 4,
            "{met_at_all} met by 400 patches"
        );
    }
}
