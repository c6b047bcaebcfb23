//! Thousands of mutated files (bytes flipped, cut short, header numbers changed): the check
//! never panics and never hangs; it gives a verdict or refuses the file in one line.

use check::Request;
use common::book::image::{Gamma, Image};
use common::book::vec3::Color;
use common::plumbing::format::Format;

/// A small generator of our own, so the mutations are the same every run.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 33
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn seeds() -> Vec<Vec<u8>> {
    let mut p3 = b"P3\n# a comment\n4 2\n255\n".to_vec();
    let mut p6 = b"P6\n4 2\n255\n".to_vec();
    let mut pixels = Vec::new();
    for i in 0..8u8 {
        let px = [i * 30, 255 - i * 30, 51];
        p3.extend_from_slice(format!("{} {} {}\n", px[0], px[1], px[2]).as_bytes());
        p6.extend_from_slice(&px);
        let [r, g, b] = px.map(|l| f64::from(l) / 255.0);
        pixels.push(Color::new(r, g, b));
    }
    // Written as the chapters write theirs: another PNG encoder here would be compiled anew.
    let mut png = Vec::new();
    Image::from_pixels(4, 2, pixels)
        .write(&mut png, Format::Png, Gamma::Linear)
        .unwrap();
    vec![p3, p6, png]
}

fn mutate(seed: &[u8], rng: &mut Lcg) -> Vec<u8> {
    let mut f = seed.to_vec();
    match rng.below(4) {
        0 => {
            for _ in 0..=rng.below(4) {
                let at = rng.below(f.len());
                f[at] ^= 1 << rng.below(8);
            }
        }
        1 => f.truncate(rng.below(f.len())),
        2 => {
            // A header number changed: the first run of digits replaced.
            let start = f.iter().position(u8::is_ascii_digit).unwrap_or(0);
            let end = start + f[start..].iter().take_while(|b| b.is_ascii_digit()).count();
            let n = [
                "0",
                "1",
                "3",
                "9",
                "65535",
                "65536",
                "70000",
                "4294967296",
                "99999999999",
            ];
            f.splice(start..end, n[rng.below(n.len())].bytes());
        }
        _ => {
            let at = rng.below(f.len());
            f.insert(at, [b'#', b'\n', b' ', b'7', 0xff][rng.below(5)]);
        }
    }
    f
}

#[test]
fn mutated_files_give_a_verdict_or_one_line() {
    let seeds = seeds();
    let mut rng = Lcg(7);
    let (mut refused, mut judged) = (0, 0);
    let start = std::time::Instant::now();
    for n in 0..3000 {
        let file = mutate(&seeds[n % seeds.len()], &mut rng);
        let decoded = std::panic::catch_unwind(|| check::decode(&file));
        let Ok(decoded) = decoded else {
            panic!("decoding panicked on {file:?}");
        };
        match decoded {
            Err(e) => {
                assert!(!e.contains('\n') && !e.is_empty(), "{e:?}");
                refused += 1;
            }
            Ok(picture) => {
                // Judging every one would take minutes; every 25th is judged whole.
                if judged * 25 < n {
                    let request = Request::default();
                    let outcome = std::panic::catch_unwind(|| check::check(&picture, &request));
                    let outcome = outcome.unwrap_or_else(|_| panic!("check panicked on {file:?}"));
                    assert!(!check::report::verdict("f", &outcome).contains('\n'));
                    judged += 1;
                }
            }
        }
    }
    eprintln!(
        "{refused} refused, {judged} judged, in {:.1?}",
        start.elapsed()
    );
    assert!(
        refused > 500 && judged > 20,
        "{refused} refused, {judged} judged"
    );
    // A hang would never get here; this is not a timing test, only a bound far off.
    assert!(start.elapsed().as_secs() < 600);
}
