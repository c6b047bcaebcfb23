//! The library's own tests, one file a module, run here beside the rest: a unit-test target
//! of the library would compile all of it a second time.

mod asked;
mod check_lib;
mod close;
mod decode;
mod expect;
mod judge;
mod kept;
mod later;
mod noise;
mod scene;
