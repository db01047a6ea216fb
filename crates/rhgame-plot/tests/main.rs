//! The charts and figures end to end: one test binary whose modules are the files beside it, so
//! that the tests build and link once.

mod charts;
mod figures;
mod network;
