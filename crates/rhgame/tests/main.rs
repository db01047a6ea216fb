//! The library's integration tests: one test binary whose modules are the files beside it, so
//! that the tests build and link once.

mod anytime;
mod bounded;
mod budget;
mod common;
mod cross_check;
mod properties;
mod rules;
mod solvers;
mod theory;
mod types;
mod vectors;
