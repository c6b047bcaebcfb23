//! Beyond the book: the check of a file dropped on the page, the `check` command's own steps
//! (decode, judge, explain, draw the difference), with its words and its exit status.

use check::{Asked, Request, decode, diff, report};

/// What the check page shows: the command's stdout (or its one line on stderr), its status, the
/// mistakes best first, and the difference picture.
#[derive(Clone, Debug, PartialEq)]
pub struct Judged {
    /// 0 for a match, 1 for a difference, 2 for bad input, as the command exits.
    pub status: u8,
    /// The verdict and the explanations, one a line; or the error line.
    pub lines: Vec<String>,
    /// The mistakes named, best first.
    pub mistakes: Vec<String>,
    /// The picture `--diff` writes, as (width, height, RGB bytes), unless the input was bad.
    pub diff: Option<(u32, u32, Vec<u8>)>,
}

/// Checks the file `name` holding `bytes`, against what the reader `asked` (chapter, scene,
/// edition, image), at `samples` per pixel if given, as `check NAME [--chapter N] [--scene S]
/// [--edition E [--image N]] [--samples N]` does.
#[must_use]
pub fn judge(name: &str, bytes: &[u8], asked: Asked<'_>, samples: Option<u32>) -> Judged {
    let bad = |message: String| Judged {
        status: 2,
        lines: vec![format!("check: {message}")],
        mistakes: Vec::new(),
        diff: None,
    };
    let (scene, among) = match asked.scenes() {
        Ok(s) => s,
        Err(e) => return bad(e),
    };
    let picture = match decode::decode(bytes) {
        Ok(p) => p,
        Err(e) => return bad(format!("{name}: {e}")),
    };
    let request = Request {
        scene,
        among,
        samples,
        progress: false,
    };
    let outcome = check::check(&picture, &request);
    let mut lines = vec![report::verdict(name, &outcome)];
    lines.extend(report::explanations(&outcome));
    Judged {
        status: u8::from(!outcome.right()),
        mistakes: outcome
            .explained
            .iter()
            .map(|r| r.mistake.name.to_string())
            .collect(),
        diff: Some(diff::render(&picture, &outcome.expected)),
        lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::editions::Edition;

    fn chapter(n: u32) -> Asked<'static> {
        Asked {
            chapter: Some(n),
            ..Asked::default()
        }
    }

    #[test]
    fn bad_input_is_one_line_and_status_two() {
        let j = judge("x.ppm", b"P3\n2 2\n255\n1 2", chapter(1), None);
        assert_eq!(j.status, 2);
        assert_eq!(j.lines.len(), 1);
        assert!(j.lines[0].starts_with("check: x.ppm: "), "{:?}", j.lines);
        // In the command's words, as the page shows its flags' choices.
        assert_eq!(
            judge("x.ppm", b"", chapter(13), None).lines[0],
            "check: --chapter 13: the 2016 book's chapters are 1 to 12 (an edition's own: --edition)"
        );
        let v4 = Asked {
            edition: Some(Edition::V4),
            image: Some(99),
            ..Asked::default()
        };
        assert!(
            judge("x.ppm", b"", v4, None).lines[0]
                .starts_with("check: --image 99: v4's images are")
        );
    }

    #[test]
    fn the_books_picture_matches_and_an_upside_down_one_is_named() {
        let live = crate::live::Live::parse("ch04-sphere", "width=40&height=20").unwrap();
        let (rendered, gamma) = crate::chapter::draw(&live, &live.settings());
        let rgb = rendered.image.to_rgb8(gamma);
        let ppm = |rgb: &[u8]| {
            let mut f = b"P6\n40 20\n255\n".to_vec();
            f.extend_from_slice(rgb);
            f
        };
        let right = judge("ok.ppm", &ppm(&rgb), chapter(4), None);
        assert_eq!(
            (right.status, right.mistakes.len()),
            (0, 0),
            "{:?}",
            right.lines
        );
        assert!(right.lines[0].starts_with("ok.ppm: matches ch04-sphere"));
        // The sphere is symmetric left to right, not top to bottom.
        let flipped: Vec<u8> = rgb.chunks(40 * 3).rev().flatten().copied().collect();
        let wrong = judge("f.ppm", &ppm(&flipped), chapter(4), None);
        assert_eq!(wrong.status, 1, "{:?}", wrong.lines);
        let first = wrong.mistakes.first().map(String::as_str);
        assert_eq!(first, Some("upside-down"), "{:?}", wrong.lines);
        let (w, h, bytes) = wrong.diff.unwrap();
        assert_eq!(bytes.len(), (w * h * 3) as usize);
    }
}
