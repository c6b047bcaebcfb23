//! The live book (beyond the book).
