//! The check tool's tests, in one binary so the workspace links one test program for them, not
//! five: the adapter renders as the chapters do, correct pictures match, each mistake is named
//! first, a JPEG is judged by what survives compression, bad input is refused in one line, and mutated files never panic.

mod adapter;
mod cli;
mod edition_programs;
mod editions;
mod fuzz;
mod inner;
mod jpeg;
mod matches;
mod mistakes;
mod support;
