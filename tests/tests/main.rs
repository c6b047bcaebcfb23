//! The workspace's tests across the chapters, one module a file, in one binary: each test
//! binary links the whole workspace and its dependencies, so 27 of them made a cold
//! `cargo test --workspace` spend most of its time compiling and linking the same code again.
//! `allocation.rs` stays a binary of its own: its counting allocator would count every other
//! test running beside it.

mod acne;
mod bad_input;
mod book;
mod book_notes;
mod book_notes_7_to_12;
mod book_program;
mod book_program_7_to_11;
mod bvh;
mod chapter_12;
mod chapters_1_to_6;
mod chapters_7_to_11;
mod command_line;
mod cover_layout;
mod dielectric;
mod editions;
mod eta;
mod furnace;
mod interrupt;
mod metal;
mod moments;
mod msrv;
mod museum;
mod non_finite;
mod non_finite_user_scene;
mod precision;
mod sampling_chi2;
mod shards;
mod structure;
