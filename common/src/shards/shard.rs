//! Beyond the book (chapter 12's closing suggestion): one image rendered as shards on many
//! cores or machines, and the record each keeps.
//!
//! The book ends by suggesting copies of the program run with different seeds and averaged. A
//! shard is such a copy: `--shard K/N` gives it a random stream of its own, and a `.pfm` image
//! is written with a small text record beside it (`image.pfm.meta`) saying what was rendered,
//! with how many samples and which streams, so `merge` can weigh shards and refuse mixtures.
//!
//! Why a sidecar: the PFM format has no comment or metadata syntax, and the common readers
//! (netpbm, OpenCV, the numpy snippet everyone copies) read three header lines and then exactly
//! the floats, or the whole rest of the file, so extra header lines or a trailer break some of
//! them. A separate file breaks none, and a shard without its record is refused, never guessed.

use crate::book::image::Gamma;
use crate::book::random::splitmix64;
use std::fmt;
use std::path::{Path, PathBuf};

/// The most shards one image may be split into.
pub const MAX_SHARDS: u32 = 1 << 16;

/// The seed of shard `index`'s random stream: distinct for every shard of one seed (each step
/// is a bijection), and unrelated to the plain seed's stream, so shards add new samples.
#[must_use]
pub const fn shard_seed(seed: u64, index: u32) -> u64 {
    // The tag keeps shard 0 of seed s away from the stream of an unsharded render of seed s.
    const TAG: u64 = 0x7368_6172_6400_0000; // "shard" in ASCII
    splitmix64(seed ^ splitmix64(TAG | index as u64))
}

/// Shard `index` of `count`: which copy of the render this is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Shard {
    /// This shard's number, from 0.
    pub index: u32,
    /// How many shards the image is split into.
    pub count: u32,
}

impl Shard {
    /// Parses `K/N` with K below N, as the `--shard` flag takes it.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let allowed = || {
            format!(
                "expected INDEX/COUNT with COUNT from 1 to {MAX_SHARDS} and INDEX from 0 to \
                 COUNT-1, e.g. 0/4"
            )
        };
        let (k, n) = s.trim().split_once('/').ok_or_else(allowed)?;
        let (Ok(index), Ok(count)) = (k.trim().parse::<u32>(), n.trim().parse::<u32>()) else {
            return Err(allowed());
        };
        if count == 0 || count > MAX_SHARDS || index >= count {
            return Err(allowed());
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// How an image's pixels were provenance: what a merge needs to weigh it against others.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Provenance {
    /// Samples per pixel (the sum, for a merge).
    pub samples: u64,
    /// The `--seed` it was rendered with (none for a merge of several).
    pub seed: Option<u64>,
    /// The `--shard` it was rendered as, if any.
    pub shard: Option<Shard>,
    /// The seeds of the random streams its samples came from, sorted: one for a render, one per
    /// input for a merge. Two inputs sharing a stream hold the same samples, not new ones.
    pub streams: Vec<u64>,
}

/// The record kept beside a `.pfm` image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    /// What was rendered: the program, its version and every flag that changes the picture
    /// (kept under the key `scene:` in the text, as records already written have it).
    pub command: String,
    /// The gamma the program applies to 8-bit output, so a merge writes PNG and PPM alike.
    pub gamma: Gamma,
    /// How its pixels were sampled.
    pub provenance: Provenance,
}

/// The first line of every record, naming its format and version.
const MAGIC: &str = "weekend sample record 1";

/// Where the record of the image at `path` is kept: `image.pfm` → `image.pfm.meta`.
#[must_use]
pub fn record_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".meta");
    PathBuf::from(name)
}

impl Record {
    /// The record as text: a first line naming the format, then `key: value` lines.
    #[must_use]
    pub fn to_text(&self) -> String {
        let s = &self.provenance;
        let gamma = match self.gamma {
            Gamma::Linear => "linear",
            Gamma::Two => "2",
            Gamma::Fine => "fine",
            Gamma::Clamped => "clamped",
            Gamma::ClampedTwo => "clamped-2",
        };
        let mut out = format!(
            "{MAGIC}\nscene: {}\ngamma: {gamma}\nsamples: {}\n",
            self.command, s.samples
        );
        if let Some(seed) = s.seed {
            out += &format!("seed: {seed}\n");
        }
        if let Some(shard) = s.shard {
            out += &format!("shard: {shard}\n");
        }
        let streams: Vec<String> = s.streams.iter().map(u64::to_string).collect();
        out += &format!("streams: {}\n", streams.join(" "));
        out
    }

    /// Parses [`Record::to_text`]'s output; the error says what is wrong, in a few words.
    pub fn parse(text: &str) -> Result<Record, String> {
        let mut lines = text.lines();
        if lines.next() != Some(MAGIC) {
            return Err(format!(
                "not a sample record (its first line is not '{MAGIC}')"
            ));
        }
        let (mut command, mut gamma, mut samples) = (None, None, None);
        let (mut seed, mut shard, mut streams) = (None, None, None);
        for line in lines.filter(|l| !l.trim().is_empty()) {
            let (key, value) = line
                .split_once(": ")
                .ok_or_else(|| format!("line '{line}' is not 'key: value'"))?;
            let bad = |what: &str| format!("{key} '{value}' is not {what}");
            match key {
                "scene" => command = Some(value.to_owned()),
                "gamma" => {
                    gamma = Some(match value {
                        "linear" => Gamma::Linear,
                        "2" => Gamma::Two,
                        "fine" => Gamma::Fine,
                        "clamped" => Gamma::Clamped,
                        "clamped-2" => Gamma::ClampedTwo,
                        _ => return Err(bad("linear, 2, fine, clamped or clamped-2")),
                    });
                }
                "samples" => {
                    samples = Some(
                        value
                            .parse::<u64>()
                            .ok()
                            .filter(|&n| n > 0)
                            .ok_or_else(|| bad("a positive whole number"))?,
                    );
                }
                "seed" => seed = Some(value.parse().map_err(|_| bad("a whole number"))?),
                "shard" => shard = Some(Shard::parse(value).map_err(|_| bad("INDEX/COUNT"))?),
                "streams" => {
                    let mut list = value
                        .split_whitespace()
                        .map(str::parse)
                        .collect::<Result<Vec<u64>, _>>()
                        .map_err(|_| bad("a list of whole numbers"))?;
                    list.sort_unstable();
                    streams = Some(list).filter(|l| !l.is_empty());
                }
                _ => return Err(format!("unknown key '{key}'")),
            }
        }
        let missing = |key: &str| format!("no '{key}' line");
        Ok(Record {
            command: command.ok_or_else(|| missing("scene"))?,
            gamma: gamma.ok_or_else(|| missing("gamma"))?,
            provenance: Provenance {
                samples: samples.ok_or_else(|| missing("samples"))?,
                seed,
                shard,
                streams: streams.ok_or_else(|| missing("streams"))?,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_streams_differ_from_each_other_and_the_seed() {
        let seeds: Vec<u64> = (0..64).map(|k| shard_seed(9, k)).collect();
        for (a, x) in seeds.iter().enumerate() {
            assert_ne!(*x, 9);
            assert!(seeds[a + 1..].iter().all(|y| y != x));
        }
        assert_eq!(shard_seed(9, 3), shard_seed(9, 3));
        assert_ne!(shard_seed(9, 3), shard_seed(10, 3));
    }

    #[test]
    fn shards_parse_only_below_their_count() {
        assert_eq!(Shard::parse("3/4"), Ok(Shard { index: 3, count: 4 }));
        assert_eq!(Shard::parse("0/1").unwrap().to_string(), "0/1");
        for bad in ["4/4", "0/0", "1", "a/4", "-1/4", "1/70000", ""] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn records_round_trip_through_text() {
        let record = Record {
            command: "ch06-antialiasing 0.1.0 --scene world".into(),
            gamma: Gamma::Two,
            provenance: Provenance {
                samples: 400,
                seed: Some(u64::MAX),
                shard: Some(Shard { index: 2, count: 8 }),
                streams: vec![5, 17],
            },
        };
        let text = record.to_text();
        assert_eq!(Record::parse(&text), Ok(record.clone()));
        let merged = Record {
            provenance: Provenance {
                seed: None,
                shard: None,
                ..record.provenance
            },
            ..record
        };
        assert_eq!(Record::parse(&merged.to_text()), Ok(merged));
        assert!(Record::parse(&text.replace("samples: 400", "samples: 0")).is_err());
        assert!(Record::parse(&text.replace("gamma: 2\n", "")).is_err());
        assert!(Record::parse("P3\n").is_err());
        assert_eq!(
            record_path(Path::new("out/a.pfm")),
            PathBuf::from("out/a.pfm.meta")
        );
    }
}
