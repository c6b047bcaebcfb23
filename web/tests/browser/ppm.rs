//! The book's P3 image read back as RGB bytes, and the FNV-1a 64 hash the pages publish of them.

/// An image's size and its RGB bytes, top row first.
#[derive(Debug, PartialEq)]
pub struct Rgb {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Three bytes a pixel, rows from the top.
    pub bytes: Vec<u8>,
}

/// Reads a plain (P3) PPM of maxval 255, as the chapters write it; `#` comments are allowed
/// wherever whitespace is.
pub fn read_p3(text: &str) -> Result<Rgb, String> {
    let mut words = text
        .lines()
        .map(|line| line.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace);
    if words.next() != Some("P3") {
        return Err("not a P3 file".into());
    }
    let mut number = |what: &str| -> Result<usize, String> {
        let word = words.next().ok_or(format!("no {what}"))?;
        word.parse()
            .map_err(|_| format!("{what} {word:?} is not a number"))
    };
    let (width, height, maxval) = (number("width")?, number("height")?, number("maxval")?);
    if maxval != 255 {
        return Err(format!("maxval {maxval}, not 255"));
    }
    let count = width * height * 3;
    let mut bytes = Vec::with_capacity(count);
    for i in 0..count {
        let value = number(&format!("sample {i}"))?;
        bytes.push(u8::try_from(value).map_err(|_| format!("sample {i} is {value}"))?);
    }
    if words.next().is_some() {
        return Err(format!("more than the {count} samples of {width}x{height}"));
    }
    Ok(Rgb {
        width,
        height,
        bytes,
    })
}

/// FNV-1a 64 of `bytes`, as the pages write it: 16 lower-case hex digits.
pub fn fnv1a64(bytes: &[u8]) -> String {
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    format!("{hash:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_gives_the_published_values() {
        // The algorithm's own test vectors.
        assert_eq!(fnv1a64(b""), "cbf29ce484222325");
        assert_eq!(fnv1a64(b"a"), "af63dc4c8601ec8c");
        assert_eq!(fnv1a64(b"foobar"), "85944171f73967e8");
        // Leading zeros are kept: 16 digits always.
        assert_eq!(fnv1a64(&[0x9a, 0x8a, 0x7c, 0x3b]).len(), 16);
    }

    #[test]
    fn a_p3_file_reads_top_row_first() {
        let file = "P3\n# made by hand\n2 2\n255\n1 2 3  4 5 6\n7 8 9 # the last\n10 11 255\n";
        let rgb = read_p3(file).unwrap();
        assert_eq!((rgb.width, rgb.height), (2, 2));
        assert_eq!(rgb.bytes, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 255]);
    }

    #[test]
    fn a_wrong_file_is_refused_with_its_reason() {
        for (file, why) in [
            ("P6\n1 1\n255\n", "not a P3"),
            ("P3\n1 1\n65535\n1 2 3\n", "maxval 65535"),
            ("P3\n1 1\n255\n1 2\n", "no sample 2"),
            ("P3\n1 1\n255\n1 2 256\n", "sample 2 is 256"),
            ("P3\n1 1\n255\n1 2 3 4\n", "more than"),
            ("P3\nwide 1\n255\n", "width \"wide\""),
        ] {
            let err = read_p3(file).unwrap_err();
            assert!(err.contains(why), "{file:?}: {err}");
        }
    }
}
