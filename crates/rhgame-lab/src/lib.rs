//! The paper's experiments and the solver benchmarks of rhgame, as a
//! library: what `rhgame reproduce` and `rhgame bench` run, callable from
//! any program (the command line and the Python package are thin glue over
//! it).
//!
//! - [`reproduce`]: every experiment of the paper's Secs. 5 and 8 (and the
//!   non-uniform games of Sec. 9), its data as CSV, its figures as SVG and
//!   PNG, and `REPRODUCTION.md`, the report that sets the paper's
//!   statements beside what rhgame computes.
//! - [`bench`](mod@bench): the exact solver against brute force, the "Solver
//!   benchmarks" section of `BENCHMARKS.md`.
//! - [`anytime`]: the bounded solver's anytime search, its bracket's gap
//!   against time per game, the "Anytime search" section of
//!   `BENCHMARKS.md`.
//! - [`output`]: the all-or-nothing writer of result files.
//! - [`progress`]: how the work reports its progress ([`progress::Quiet`]
//!   for none).
//!
//! Every failure is a [`LabError`] whose message is the one `rhgame`
//! prints, and which tells bad input from other failures.
//!
//! ```no_run
//! use rhgame_lab::{progress::Quiet, reproduce};
//!
//! let mut options = reproduce::Options::new("/tmp/repro");
//! options.names = vec!["gap".to_string()];
//! options.quick = true;
//! let done = reproduce::reproduce(&options, &Quiet)?;
//! for e in &done.experiments {
//!     println!("{}: {}", e.name, e.verdict.word);
//! }
//! # Ok::<(), rhgame_lab::LabError>(())
//! ```

pub mod anytime;
pub mod bench;
mod error;
pub mod output;
pub mod progress;
pub mod reproduce;

pub use error::LabError;
