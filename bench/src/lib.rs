//! Chapter 12 (beyond the book): what the benchmarks and the speed-against-accuracy charts
//! render and measure. Heavy tools (divan, plotters) stay in this crate, out of the chapters.

pub mod author;
pub mod cache;
pub mod cxx;
pub mod dispatch;
pub mod efficiency;
pub mod measure;
pub mod oracle;
pub mod scenes;
