//! The interactive HTML report of one run: a self-contained page (inline
//! style, script and data; no network) with the network G^D_k at a step k
//! chosen with a slider, its edges drawn as the edge chart draws them, its
//! link clusters (the components of G^D_k) as tinted halos and its agents
//! coloured by x_i\[k\] on the viridis scale of network.svg
//! ([`crate::agent_color`]), and linked plots of the states, the
//! energies, the games' values and the beliefs over k, each with a cursor
//! at k; then the run's text summary, the model reading and the scenario.
//!
//! [`ReportData`] holds what the page shows, built from a run just after
//! it ([`ReportData::from_run`]) or from its directory's files
//! ([`ReportData::from_files`]), the two the same; [`report_html`] writes
//! the page. Each edge of the network is an element with `data-edge="i-j"`
//! (1-based, i < j, as in `steps.csv`) and `data-status` (`up`,
//! `recovered`, `normal` or `strong`) for the step shown; each agent an
//! element with `data-agent="i"`, `data-x` (its state x_i\[k\]) and its fill;
//! each drawn cluster (two or more agents) an element with `class="cluster"`
//! and `data-agents="1 2 5"`.
//!
//! `sweep.rs` writes the report of a parameter sweep ([`sweep_report_html`]
//! of a [`SweepReportData`]), the page over its `aggregate.csv`.

mod data;
mod error;
mod html;
mod read;
mod sweep;

pub use data::{BeliefSeries, GameValue, ReportData, StepData};
pub use error::ReportError;
pub use html::report_html;
pub use read::{FileText, RunFiles, read_summary};
pub use sweep::{CaseLink, SweepColumn, SweepPoint, SweepReportData, sweep_report_html};

#[cfg(test)]
mod tests;
