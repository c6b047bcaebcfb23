//! Chapter 6: seeded random numbers, one independent stream per pixel, and the book's samplers.
//!
//! Every sampling function takes the generator from its caller; there is no global generator,
//! so the same seed gives the same image whatever the thread count.

use crate::book::vec3::Vec3;
pub use rand::Rng;
use rand_pcg::Pcg64Mcg;

/// The generator every pixel samples with: PCG-64 (MCG variant), whose output `rand_pcg`
/// pins against the reference vectors, so an image is stable across crate versions.
pub type PixelRng = Pcg64Mcg;

/// One step of SplitMix64: a bijective mix that turns nearby integers into unrelated ones.
#[must_use]
pub const fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

// ANCHOR: pixel_rng
/// The generator for one pixel, a pure function of the image's seed and the pixel's index.
#[must_use]
pub fn pixel_rng(seed: u64, pixel: u64) -> PixelRng {
    let hi = splitmix64(seed ^ splitmix64(pixel));
    let lo = splitmix64(hi ^ pixel.rotate_left(32));
    PixelRng::new((u128::from(hi) << 64) | u128::from(lo))
}
// ANCHOR_END: pixel_rng

// ANCHOR: uniform
/// A uniform number in [0, 1): the book's `drand48()`, from the top 53 bits of one draw.
#[inline]
pub fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    // 53 bits fill an f64 mantissa exactly, so every value is equally likely and 1 never occurs.
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Two uniform numbers in [0, 1), 32 bits each from one draw: where the book calls
/// `drand48()` twice in a row, as for a point in the pixel, the disk or the ball.
#[inline]
pub fn uniform_pair<R: Rng + ?Sized>(rng: &mut R) -> (f64, f64) {
    // The book's numbers are floats, 24 bits; 32 lose nothing of them and halve the draws.
    let bits = rng.next_u64();
    let scale = 1.0 / (1u64 << 32) as f64;
    (
        (bits >> 32) as f64 * scale,
        (bits & 0xFFFF_FFFF) as f64 * scale,
    )
}
// ANCHOR_END: uniform

// ANCHOR: in_unit_sphere
/// A uniform point inside the unit ball, by rejection from the cube [-1, 1)³ as the book does.
pub fn random_in_unit_sphere<R: Rng + ?Sized>(rng: &mut R) -> Vec3 {
    loop {
        let (x, y) = uniform_pair(rng);
        let p = 2.0 * Vec3::new(x, y, uniform(rng)) - Vec3::ONE;
        if p.length_squared() < 1.0 {
            return p;
        }
    }
}
// ANCHOR_END: in_unit_sphere

// ANCHOR: in_unit_disk
/// A uniform point inside the unit disk in the z = 0 plane, by rejection from the square.
pub fn random_in_unit_disk<R: Rng + ?Sized>(rng: &mut R) -> Vec3 {
    loop {
        let (x, y) = uniform_pair(rng);
        let p = 2.0 * Vec3::new(x, y, 0.0) - Vec3::new(1.0, 1.0, 0.0);
        if p.length_squared() < 1.0 {
            return p;
        }
    }
}
// ANCHOR_END: in_unit_disk

// ANCHOR: unit_vector
/// A uniform direction on the unit sphere: a point of the ball pushed out to its surface.
///
/// Points too near the centre to normalise reliably are rejected and drawn again.
pub fn random_unit_vector<R: Rng + ?Sized>(rng: &mut R) -> Vec3 {
    loop {
        let p = random_in_unit_sphere(rng);
        let len2 = p.length_squared();
        // Below 1e-160 the square root can underflow and the division blow up; such points
        // carry no direction information anyway.
        if len2 > 1e-160 {
            return p / len2.sqrt();
        }
    }
}
// ANCHOR_END: unit_vector

/// Beyond the 2016 book: a uniform direction in the hemisphere about `normal`, a unit vector
/// turned to the normal's side (the later editions' first diffuse bounce).
pub fn random_on_hemisphere<R: Rng + ?Sized>(normal: Vec3, rng: &mut R) -> Vec3 {
    let d = random_unit_vector(rng);
    if d.dot(normal) < 0.0 { -d } else { d }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_streams_are_reproducible_and_distinct() {
        let a: Vec<u64> = (0..4).map(|_| pixel_rng(7, 3).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(pixel_rng(7, 3).next_u64(), pixel_rng(7, 4).next_u64());
        assert_ne!(pixel_rng(7, 3).next_u64(), pixel_rng(8, 3).next_u64());
    }

    #[test]
    fn uniform_stays_in_the_half_open_interval() {
        let mut rng = pixel_rng(1, 1);
        let mut sum = 0.0;
        for _ in 0..100_000 {
            let x = uniform(&mut rng);
            assert!((0.0..1.0).contains(&x));
            sum += x;
        }
        // Mean 1/2, standard error about 0.0009 at this count: 5 errors is 0.0046.
        assert!((sum / 100_000.0 - 0.5).abs() < 0.0046);
    }

    #[test]
    fn a_pair_is_the_two_halves_of_one_draw() {
        let (mut a, mut b) = (pixel_rng(3, 5), pixel_rng(3, 5));
        let bits = a.next_u64();
        let (x, y) = uniform_pair(&mut b);
        assert_eq!(x, f64::from((bits >> 32) as u32) / 4_294_967_296.0);
        assert_eq!(y, f64::from(bits as u32) / 4_294_967_296.0);
        // Both halves reach 0 and stay below 1.
        let mut lo = (1.0f64, 1.0f64);
        let mut hi = (0.0f64, 0.0f64);
        // 200 000 pairs: each extreme stays out of reach with probability e^-20.
        for _ in 0..200_000 {
            let (x, y) = uniform_pair(&mut b);
            assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y));
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
        assert!(lo.0 < 1e-4 && lo.1 < 1e-4 && hi.0 > 1.0 - 1e-4 && hi.1 > 1.0 - 1e-4);
    }

    #[test]
    fn samplers_land_where_they_promise() {
        let mut rng = pixel_rng(2, 9);
        for _ in 0..10_000 {
            assert!(random_in_unit_sphere(&mut rng).length_squared() < 1.0);
            let d = random_in_unit_disk(&mut rng);
            assert!(d.length_squared() < 1.0 && d.z == 0.0);
            assert!((random_unit_vector(&mut rng).length() - 1.0).abs() < 1e-15);
        }
    }
}
