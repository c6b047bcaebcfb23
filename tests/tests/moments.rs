//! Moments of the diffuse samplers: E[cos θ] and E[cos² θ] within 5 standard errors of theory.
//!
//! Lambert's cos θ/π has E[cos θ] = 2/3 and E[cos² θ] = 1/2; the book's in-ball density
//! (2/π)cos³θ has 4/5 and 2/3, so its bounces lean towards the normal.

use common::Vec3;
use common::book::diffuse::Diffuse;
use common::book::random::pixel_rng;
use weekend_tests::stats::Moments;

const SAMPLES: u64 = 200_000;

fn moments(diffuse: Diffuse, normal: Vec3) -> (Moments, Moments) {
    let mut rng = pixel_rng(0x303, normal.y.to_bits());
    let (mut c1, mut c2) = (Moments::default(), Moments::default());
    for _ in 0..SAMPLES {
        let c = diffuse.direction(normal, &mut rng).normalize().dot(normal);
        c1.push(c);
        c2.push(c * c);
    }
    (c1, c2)
}

fn within_5_errors(what: &str, m: &Moments, theory: f64) -> bool {
    let z = (m.mean() - theory) / m.standard_error();
    eprintln!(
        "{what}: {:.5} ± {:.5} (theory {theory:.5}, z = {z:.2})",
        m.mean(),
        m.standard_error()
    );
    z.abs() < 5.0
}

#[test]
fn diffuse_moments_match_their_densities() {
    for n in [
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(2.0, -1.0, 0.5).normalize(),
    ] {
        let (c1, c2) = moments(Diffuse::Lambertian, n);
        assert!(within_5_errors("Lambertian E[cos]", &c1, 2.0 / 3.0));
        assert!(within_5_errors("Lambertian E[cos²]", &c2, 0.5));
        let (c1, c2) = moments(Diffuse::InBall, n);
        assert!(within_5_errors("in-ball E[cos]", &c1, 0.8));
        assert!(within_5_errors("in-ball E[cos²]", &c2, 2.0 / 3.0));
        // The book's sampler is far from Lambert's moments: the known failure.
        assert!(!within_5_errors(
            "in-ball E[cos] vs Lambert",
            &c1,
            2.0 / 3.0
        ));
    }
}
