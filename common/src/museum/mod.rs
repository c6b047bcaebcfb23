//! Beyond the book: the bug museum, the classic mistakes of the book and its readers, each shown
//! beside its fix through the interfaces the core offers (a scatter rule, a camera ray).

pub mod bug;
pub mod flag;
