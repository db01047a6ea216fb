//! Progress bars on stderr, for every long-running subcommand.
//!
//! One place decides whether a bar is drawn: only when stderr is a terminal
//! and `--quiet` was not given. Otherwise the bar is hidden (it still counts,
//! so callers can read its position), and in every case stdout is untouched:
//! what a command prints or writes never depends on whether a bar was shown.
//!
//! A bar reads `elapsed [=====>    ] pos/len UNIT  rate UNIT/s  ETA left  MESSAGE`.
//! The message slot is free for a second rate the position does not show
//! (nodes per second while games are counted, say): set it with
//! [`ProgressBar::set_message`] and [`rate`].

use std::io::IsTerminal as _;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressDrawTarget, ProgressState, ProgressStyle};
use rhgame::solver::Monitor;

pub use indicatif::ProgressBar;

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
                    bar.set_message(format!("{count} nodes, {}", rate(nodes, start.elapsed(), "nodes")));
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

/// The style of [`bar`]: a prefix (set with [`ProgressBar::set_prefix`],
/// e.g. the name of the current experiment), the bar, `pos/len UNIT`, the
/// rate in `UNIT/s`, the time left and the message.
#[must_use]
pub fn style(unit: &str) -> ProgressStyle {
    let template = format!(
        "{{elapsed_precise}} {{prefix}}[{{wide_bar}}] {{pos}}/{{len}} {unit}  {{rate}} {unit}/s  {{eta}} left  {{msg}}"
    );
    ProgressStyle::with_template(&template)
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .with_key("rate", |state: &ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = w.write_str(&number(state.per_sec()));
        })
        .progress_chars("=> ")
}

/// `count` things named `unit` over `elapsed`, as a rate for a bar's
/// message: `"2.50e6 nodes/s"`, `"12.3 games/s"`; `"- UNIT/s"` before any
/// time has passed.
#[expect(clippy::cast_precision_loss, reason = "a rate to show")]
#[must_use]
pub fn rate(count: u64, elapsed: Duration, unit: &str) -> String {
    let seconds = elapsed.as_secs_f64();
    if seconds <= 0.0 {
        return format!("- {unit}/s");
    }
    format!("{} {unit}/s", number(count as f64 / seconds))
}

/// A rate in three significant figures: plain below 10^5, scientific above.
fn number(x: f64) -> String {
    if !x.is_finite() {
        "-".to_string()
    } else if x < 100_000.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quiet_bars_are_hidden_but_still_count() {
        let b = bar(3, "runs", true);
        assert!(b.is_hidden());
        b.inc(2);
        b.inc_length(4);
        assert_eq!((b.position(), b.length()), (2, Some(7)));
    }

    #[test]
    fn rates_read_per_second() {
        assert_eq!(rate(25, Duration::from_secs(2), "games"), "12.5 games/s");
        assert_eq!(rate(5_000_000, Duration::from_secs(2), "nodes"), "2.50e6 nodes/s");
        assert_eq!(rate(1, Duration::ZERO, "nodes"), "- nodes/s");
        assert_eq!(number(f64::INFINITY), "-");
    }
}
