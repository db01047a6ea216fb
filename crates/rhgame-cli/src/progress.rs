//! Progress bars on stderr, for every long-running subcommand.
//!
//! One place decides whether a bar is drawn: only when stderr is a terminal
//! and `--quiet` was not given. Otherwise the bar is hidden (it still counts,
//! so callers can read its position), and in every case stdout is untouched:
//! what a command prints or writes never depends on whether a bar was shown.
//!
//! A bar reads `elapsed [=====>    ] pos/len UNIT  rate UNIT/s  ETA left  MESSAGE`,
//! the ETA `?` until the first unit is done.
//! The message slot is free for a second rate the position does not show
//! (nodes per second while games are counted, say): set it with
//! [`ProgressBar::set_message`] and [`rate`]. [`Bars`] shows the progress
//! of `reproduce` and `bench` ([`rhgame_lab::progress`]) this way.

use std::io::IsTerminal as _;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressDrawTarget, ProgressState, ProgressStyle};
use rhgame::solver::Monitor;
use rhgame_lab::progress::{Bar, Progress, number, rate};

pub use indicatif::ProgressBar;

/// The progress of the lab's work on stderr: each of its bars a [`bar`],
/// its notes lines; none of them when `quiet`.
pub struct Bars {
    /// `--quiet`.
    pub quiet: bool,
}

impl Progress for Bars {
    fn bar(&self, total: u64, unit: &str) -> Box<dyn Bar + '_> {
        Box::new(Shown { bar: bar(total, unit, self.quiet), quiet: self.quiet })
    }

    fn note(&self, line: &str) {
        if !self.quiet {
            eprintln!("{line}");
        }
    }
}

/// One bar of [`Bars`]; its notes are printed only where it is not drawn.
struct Shown {
    bar: ProgressBar,
    quiet: bool,
}

impl Bar for Shown {
    fn set_prefix(&self, prefix: &str) {
        self.bar.set_prefix(prefix.to_string());
    }

    fn set_message(&self, message: &str) {
        self.bar.set_message(message.to_string());
    }

    fn inc_length(&self, delta: u64) {
        self.bar.inc_length(delta);
    }

    fn inc(&self, delta: u64) {
        self.bar.inc(delta);
    }

    fn note(&self, line: &str) {
        if !self.quiet && self.bar.is_hidden() {
            eprintln!("{line}");
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// A bar on stderr counting `total` things named `unit` ("runs", "games",
/// ...), with elapsed time, rate per second and time left. Hidden when
/// `quiet` or when stderr is not a terminal. [`ProgressBar::inc_length`]
/// grows the total when it is only known as the work goes.
#[must_use]
pub fn bar(total: u64, unit: &str, quiet: bool) -> ProgressBar {
    let target = if quiet || !std::io::stderr().is_terminal() {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    };
    let bar = ProgressBar::with_draw_target(Some(total), target);
    bar.set_style(style(unit));
    if !bar.is_hidden() {
        bar.enable_steady_tick(Duration::from_millis(250));
    }
    bar
}

/// Work shorter than this shows no bar at all.
const DELAY: Duration = Duration::from_secs(2);

/// Runs `work` (a search watched by `monitor`) while a bar counting `total`
/// things named `unit` appears on stderr once it has run for a couple of
/// seconds, its message the search's node count and rate. No bar when
/// `quiet` or when stderr is not a terminal; `work` gets the bar to advance.
pub fn with_node_rate<T: Send>(
    total: u64,
    unit: &str,
    quiet: bool,
    monitor: &Monitor,
    work: impl FnOnce(&ProgressBar) -> T + Send,
) -> T {
    let shown = !quiet && std::io::stderr().is_terminal();
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
    bar.set_style(style(unit));
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        if shown {
            let (bar, done) = (&bar, &done);
            scope.spawn(move || {
                let start = Instant::now();
                while !done.load(Ordering::Relaxed) {
                    std::thread::sleep(Duration::from_millis(100));
                    if start.elapsed() < DELAY {
                        continue;
                    }
                    if bar.is_hidden() {
                        bar.set_draw_target(ProgressDrawTarget::stderr());
                    }
                    let nodes = monitor.nodes();
                    #[expect(clippy::cast_precision_loss, reason = "a count to show")]
                    let count = rhgame::solver::count_text(nodes as f64);
                    let mut message = format!("{count} nodes, {}", rate(nodes, start.elapsed(), "nodes"));
                    if let Some((lower, upper)) = monitor.bracket() {
                        message.push_str(&bracket_text(lower, upper));
                    }
                    bar.set_message(message);
                    bar.tick();
                }
            });
        }
        let out = work(&bar);
        done.store(true, Ordering::Relaxed);
        bar.finish_and_clear();
        out
    })
}

/// The bracket of the game being solved, for the bar's message: the
/// bounds and the relative gap (U - L) / max(1, |U|).
fn bracket_text(lower: f64, upper: f64) -> String {
    let gap = rhgame::solver::relative_gap(lower, upper);
    format!(", this game's value in [{lower:.4}, {upper:.4}] (gap {:.2}%)", 100.0 * gap)
}

/// The time left for the bar's ETA slot: `?` until a unit is done (no
/// rate to estimate from, where indicatif would say "0s"), then indicatif's
/// estimate `eta`, in its own words ("3m", "12s").
fn time_left(done: u64, eta: Duration) -> String {
    if done == 0 { "?".to_string() } else { format!("{:#}", indicatif::HumanDuration(eta)) }
}

/// The style of [`bar`]: a prefix (set with [`ProgressBar::set_prefix`],
/// e.g. the name of the current experiment), the bar, `pos/len UNIT`, the
/// rate in `UNIT/s`, the time left and the message.
#[must_use]
pub fn style(unit: &str) -> ProgressStyle {
    let template = format!(
        "{{elapsed_precise}} {{prefix}}[{{wide_bar}}] {{pos}}/{{len}} {unit}  {{rate}} {unit}/s  {{left}} left  {{msg}}"
    );
    ProgressStyle::with_template(&template)
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .with_key("rate", |state: &ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = w.write_str(&number(state.per_sec()));
        })
        .with_key("left", |state: &ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = w.write_str(&time_left(state.pos(), state.eta()));
        })
        .progress_chars("=> ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_text_gives_both_bounds_and_the_gap() {
        assert_eq!(bracket_text(222.536, 245.656), ", this game's value in [222.5360, 245.6560] (gap 9.41%)");
        assert_eq!(bracket_text(-0.5, 0.5), ", this game's value in [-0.5000, 0.5000] (gap 100.00%)");
    }

    #[test]
    fn the_time_left_is_unknown_until_a_unit_is_done() {
        assert_eq!(time_left(0, Duration::ZERO), "?");
        assert_eq!(time_left(0, Duration::from_secs(90)), "?");
        assert_eq!(time_left(1, Duration::from_secs(12)), "12s");
        let b = bar(5, "games", true);
        let template_left = |b: &ProgressBar| time_left(b.position(), b.eta());
        assert_eq!(template_left(&b), "?");
        b.inc(1);
        assert_ne!(template_left(&b), "?");
    }

    #[test]
    fn quiet_bars_are_hidden_but_still_count() {
        let b = bar(3, "runs", true);
        assert!(b.is_hidden());
        b.inc(2);
        b.inc_length(4);
        assert_eq!((b.position(), b.length()), (2, Some(7)));
    }

    #[test]
    fn quiet_lab_bars_are_hidden() {
        let bars = Bars { quiet: true };
        let b = bars.bar(1, "runs");
        b.inc(1);
        b.note("not printed");
        b.finish();
        bars.note("not printed either");
    }
}
