use check::expect::*;

const BOOK: Encoding = Encoding {
    power: 0.5,
    wrap: false,
    maxval: 255,
    quantiser: Quantiser::Book,
};

#[test]
fn the_tail_is_the_normals() {
    assert!((upper_tail(0.0) - 0.5).abs() < 1e-7);
    assert!((upper_tail(1.959_964) - 0.025).abs() < 1e-7);
    assert!((upper_tail(-3.0) - 0.998_650_1).abs() < 1e-7);
}

#[test]
fn a_sure_channel_has_the_books_level() {
    assert_eq!(level_moments(0.25, 0.0, BOOK), (127.0, 0.0));
    assert_eq!(level_moments(1.0, 0.0, BOOK), (255.0, 0.0));
    let wrap = Encoding { wrap: true, ..BOOK };
    assert_eq!(level_moments(1.0, 0.0, wrap), (0.0, 0.0));
    assert_eq!(level_moments(0.25, 0.0, wrap), (128.0, 0.0));
}

#[test]
fn levels_match_a_simulation() {
    // A simple generator: the mean and variance of int(255.99 √m) over many normal draws.
    let (mu, sd) = (0.2, 0.03);
    let mut state = 1u64;
    let mut uniform = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let (mut s, mut s2, n) = (0.0, 0.0, 200_000);
    for _ in 0..n {
        let z = (-2.0 * libm::log(uniform())).sqrt()
            * libm::cos(2.0 * std::f64::consts::PI * uniform());
        let q = BOOK.level(mu + sd * z);
        s += q;
        s2 += q * q;
    }
    let (e, v) = (
        s / f64::from(n),
        s2 / f64::from(n) - (s / f64::from(n)).powi(2),
    );
    let (me, mv) = level_moments(mu, sd, BOOK);
    assert!((me - e).abs() < 0.05, "{me} {e}");
    assert!((mv / v - 1.0).abs() < 0.02, "{mv} {v}");
    let (se, sv) = smooth_moments(mu, sd, BOOK);
    assert!(
        (se - e).abs() < 0.05 && (sv / v - 1.0).abs() < 0.05,
        "{se} {sv}"
    );
}
