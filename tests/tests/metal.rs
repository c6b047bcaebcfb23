//! Metal: reflection keeps length and undoes itself, fuzz 0 is the exact mirror, and no
//! scattered ray the material returns points below the surface.

use common::book::material::reflect;
use common::book::random::{pixel_rng, random_unit_vector, uniform};
use common::{HitRecord, Material, Ray, Vec3};

#[test]
fn reflection_keeps_length_and_is_its_own_inverse() {
    let mut rng = pixel_rng(0x3E7, 0);
    for _ in 0..100_000 {
        let n = random_unit_vector(&mut rng);
        let v = random_unit_vector(&mut rng) * (0.01 + 100.0 * uniform(&mut rng));
        let r = reflect(v, n);
        assert!((r.length() - v.length()).abs() <= 1e-14 * v.length());
        assert!((reflect(r, n) - v).length() <= 1e-14 * v.length());
        // The component along n flips; the tangential part stays.
        assert!((r.dot(n) + v.dot(n)).abs() <= 1e-14 * v.length());
    }
}

#[test]
fn fuzz_zero_is_the_exact_mirror_and_fuzz_never_goes_below() {
    let n = Vec3::new(0.0, 1.0, 0.0);
    let mut rng = pixel_rng(0x3E7, 1);
    for fuzz in [0.0, 0.3, 1.0] {
        let metal = Material::metal(Vec3::splat(0.9), fuzz);
        let rec = HitRecord {
            t: 1.0,
            p: Vec3::ZERO,
            normal: n,
            material: &metal,
        };
        let mut absorbed = 0;
        for k in 0..20_000 {
            // Incidence from head-on to grazing.
            let a = (k % 90) as f64 * 1f64.to_radians();
            let d = Vec3::new(a.sin(), -a.cos(), 0.0) * 3.0;
            let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), d);
            match metal.scatter(&ray, &rec, &mut rng) {
                Some(s) => {
                    assert!(s.ray.direction.dot(n) > 0.0, "scattered below the surface");
                    assert_eq!(s.attenuation, Vec3::splat(0.9));
                    if fuzz == 0.0 {
                        assert_eq!(s.ray.direction, reflect(d.normalize(), n));
                    }
                }
                None => absorbed += 1,
            }
        }
        eprintln!("fuzz {fuzz}: {absorbed} of 20000 absorbed");
        // Only fuzz can tip a ray under; at fuzz 1 near grazing it must happen.
        assert_eq!(absorbed == 0, fuzz == 0.0);
    }
}
