//! Beyond the book (chapter 12's closing suggestion): one image rendered as shards with streams
//! of their own, and the merge that averages them back.

pub mod merge;
pub mod shard;
