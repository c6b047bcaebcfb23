//! Beyond the book (chapter 12's closing suggestion): averaging shards into one image, each
//! weighed by its samples per pixel.
//!
//! A shard is a `.pfm` with its record beside it (see `shard`). Shards of one image share a size,
//! a scene and a gamma, and no two share a random stream; anything else is refused, since its
//! average would be a picture of nothing in particular.

use crate::book::image::Image;
use crate::book::vec3::Color;
use crate::shards::shard::{Provenance, Record, record_path};
use std::path::{Path, PathBuf};

/// One shard, read and checked.
#[derive(Clone, Debug)]
pub struct Input {
    /// Where it was read from, for error lines.
    pub path: PathBuf,
    /// Its linear image.
    pub image: Image,
    /// Its record.
    pub record: Record,
}

/// Reads the shard at `path` and the record beside it; the error is a line naming the file.
pub fn read_input(path: &Path) -> Result<Input, String> {
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| format!("shard {shown}: cannot read: {e}"))?;
    let image = Image::read_pfm(&bytes[..]).map_err(|e| format!("shard {shown}: {e}"))?;
    let meta = record_path(path);
    let text = std::fs::read_to_string(&meta).map_err(|e| {
        format!(
            "shard {shown}: cannot read its record {}: {e}; shards are rendered with --shard K/N \
             -o NAME.pfm",
            meta.display()
        )
    })?;
    let record = Record::parse(&text)
        .map_err(|e| format!("shard {shown}: record {}: {e}", meta.display()))?;
    if let Some(k) = image.pixels().iter().position(|c| !c.is_finite()) {
        return Err(format!(
            "shard {shown}: pixel {k} is not finite; renders never write one, so the file is damaged"
        ));
    }
    Ok(Input {
        path: path.to_owned(),
        image,
        record,
    })
}

/// Averages `inputs` weighted by their samples per pixel; the result records the total, and
/// does not depend on the order of the inputs. The error is one line naming the culprit.
pub fn merge(mut inputs: Vec<Input>) -> Result<(Image, Record), String> {
    let Some(first) = inputs.first() else {
        return Err("no shards to merge".into());
    };
    let (w, h) = (first.image.width(), first.image.height());
    for input in &inputs[1..] {
        let (a, b) = (&first.path.display(), &input.path.display());
        let (iw, ih) = (input.image.width(), input.image.height());
        if (iw, ih) != (w, h) {
            return Err(format!(
                "shard {b} is {iw}x{ih} but {a} is {w}x{h}; shards of one image have one size"
            ));
        }
        let (s, t) = (&first.record.command, &input.record.command);
        if s != t {
            return Err(format!(
                "shard {b} renders '{t}' but {a} renders '{s}'; shards of one image have one scene"
            ));
        }
        if input.record.gamma != first.record.gamma {
            return Err(format!("shard {b} and {a} differ in gamma"));
        }
    }
    let base = first.record.clone();
    // Sorted, the sum runs in one order however the shell listed the files: repeatable bits.
    inputs.sort_by(|a, b| {
        a.record
            .provenance
            .streams
            .cmp(&b.record.provenance.streams)
    });
    let mut streams: Vec<(u64, &Path)> = inputs
        .iter()
        .flat_map(|i| {
            i.record
                .provenance
                .streams
                .iter()
                .map(|&s| (s, i.path.as_path()))
        })
        .collect();
    streams.sort_unstable();
    if let Some(pair) = streams.windows(2).find(|p| p[0].0 == p[1].0) {
        return Err(format!(
            "shards {} and {} hold the same samples (one random stream); give each its own \
             --shard K/N or --seed",
            pair[0].1.display(),
            pair[1].1.display()
        ));
    }
    let total: u64 = inputs.iter().map(|i| i.record.provenance.samples).sum();
    let mut sum = vec![Color::ZERO; w as usize * h as usize];
    for input in &inputs {
        let weight = input.record.provenance.samples as f64;
        for (s, p) in sum.iter_mut().zip(input.image.pixels()) {
            *s += weight * *p;
        }
    }
    let pixels = sum.into_iter().map(|s| s / total as f64).collect();
    let seeds: Vec<Option<u64>> = inputs.iter().map(|i| i.record.provenance.seed).collect();
    let provenance = Provenance {
        samples: total,
        // One seed split into shards is still that seed; a mixture of seeds has none.
        seed: seeds
            .iter()
            .all(|s| *s == seeds[0])
            .then_some(seeds[0])
            .flatten(),
        shard: None,
        streams: streams.iter().map(|s| s.0).collect(),
    };
    let record = Record { provenance, ..base };
    let image = Image::from_pixels(w, h, pixels);
    Ok((image, record))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::image::Gamma;

    fn input(name: &str, value: f64, samples: u64, stream: u64, size: u32) -> Input {
        Input {
            path: name.into(),
            image: Image::from_pixels(size, 1, vec![Color::splat(value); size as usize]),
            record: Record {
                command: "test 1".into(),
                gamma: Gamma::Linear,
                provenance: Provenance {
                    samples,
                    seed: Some(1),
                    shard: None,
                    streams: vec![stream],
                },
            },
        }
    }

    #[test]
    fn shards_are_weighed_by_their_samples() {
        let (image, record) =
            merge(vec![input("a", 1.0, 1, 10, 2), input("b", 4.0, 3, 20, 2)]).unwrap();
        assert_eq!(image.get(1, 0), Color::splat(3.25));
        assert_eq!(record.provenance.samples, 4);
        assert_eq!(record.provenance.streams, vec![10, 20]);
        assert_eq!(record.provenance.seed, Some(1));
        // One shard merges to itself.
        let (alone, _) = merge(vec![input("a", 0.3, 7, 10, 2)]).unwrap();
        assert_eq!(alone.pixels(), input("a", 0.3, 7, 10, 2).image.pixels());
    }

    #[test]
    fn mixtures_are_refused() {
        let err = |inputs| merge(inputs).unwrap_err();
        assert!(err(vec![]).contains("no shards"));
        let size = err(vec![input("a", 1.0, 1, 10, 2), input("b", 1.0, 1, 20, 3)]);
        assert!(size.contains("b is 3x1 but a is 2x1"), "{size}");
        let twice = err(vec![input("a", 1.0, 1, 10, 2), input("b", 1.0, 1, 10, 2)]);
        assert!(twice.contains("same samples"), "{twice}");
        let mut other = input("b", 1.0, 1, 20, 2);
        other.record.command = "test 2".into();
        let scene = err(vec![input("a", 1.0, 1, 10, 2), other]);
        assert!(scene.contains("one scene"), "{scene}");
    }
}
