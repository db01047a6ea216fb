//! The command line end to end: one test binary whose modules are the files beside it, so
//! that the tests build and link once.

mod analyze;
mod bench;
mod budgets;
mod cli;
mod common;
mod pipes;
mod plot;
mod report;
mod reproduce;
mod sweep;
mod sweep_report;
mod types;
