use check::decode::*;

#[test]
fn plain_ppm_with_comments_and_another_maxval() {
    let p = decode(b"P3\n# made by hand\n2 1 # width height\n100\n0 50 100  100 0 7\n").unwrap();
    assert_eq!((p.width, p.height, p.maxval), (2, 1, 100));
    assert_eq!(p.levels, vec![0, 50, 100, 100, 0, 7]);
}

#[test]
fn binary_ppm_of_sixteen_bits_keeps_its_levels() {
    let mut f = b"P6\n1 1\n1000\n".to_vec();
    for v in [0u16, 999, 1000] {
        f.extend_from_slice(&v.to_be_bytes());
    }
    let p = decode(&f).unwrap();
    assert_eq!((p.maxval, p.levels.clone()), (1000, vec![0, 999, 1000]));
}

#[test]
fn text_one_past_maxval_is_read_as_maxval_and_counted() {
    // int(256*c) written as text: 256 for a full channel.
    let p = decode(b"P3\n2 1\n255\n0 128 256  256 255 3\n").unwrap();
    assert_eq!(p.levels, vec![0, 128, 255, 255, 255, 3]);
    assert_eq!(p.past_maxval, 2);
    let p = decode(b"P3\n1 1\n100\n101 100 0\n").unwrap();
    assert_eq!((p.levels.clone(), p.past_maxval), (vec![100, 100, 0], 1));
    // Further past it is no mistake the check knows: the file is wrong.
    let e = decode(b"P3\n1 1\n255\n257 0 0\n").unwrap_err();
    assert!(e.contains("257") && e.contains("maxval 255"), "{e}");
}

#[test]
fn bad_files_are_refused_in_one_line() {
    for bad in [
        &b"hello"[..],
        b"P3\n2 1\n255\n1 2 3\n",
        b"P3\n1 1\n0\n0 0 0\n",
        b"P3\n1 1\n70000\n0 0 0\n",
        b"P3\n0 0\n255\n",
        b"P3\n70000 1\n255\n0 0 0\n",
        b"P3\n1 1\n255\n1 2 3 4 5 6\n",
        b"P6\n2 2\n255\nabc",
    ] {
        let e = decode(bad).unwrap_err();
        assert!(!e.contains('\n'), "{e}");
    }
}
