//! debug
use check::chapters::{self, Variant};
use check::expect::expected;
use check::judge::block_z;
use check::run::book_encoding;
use check::scene::Scene;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let pic = check::decode(&std::fs::read(&a[1]).unwrap()).unwrap();
    let scene = Scene::of_chapter(a[2].parse().unwrap(), None).unwrap();
    let s = chapters::settings(scene, pic.width, pic.height, 100, 5);
    let m = chapters::moments(scene, Variant::default(), &s);
    let e = expected(&m, book_encoding(scene, 255), 100);
    let side: u32 = a[3].parse().unwrap();
    let (bw, _bh, z) = block_z(&pic, &e, side);
    for (b, zs) in z.iter().enumerate() {
        if b as u32 % bw == 0 { println!(); }
        print!("{:5.1}", zs[2]);
    }
    println!();
}
