//! What the CLI tests share: running the built binary and naming the
//! shipped examples.

#![allow(dead_code, reason = "each test file uses a different subset")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `rhgame` binary built for these tests.
pub fn rhgame(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rhgame")).args(args).output().expect("rhgame runs")
}

/// Runs the `rhgame` binary in working directory `dir`.
pub fn rhgame_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rhgame")).current_dir(dir).args(args).output().expect("rhgame runs")
}

/// The repository's `examples/` directory.
pub fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The path of a shipped example, as a string argument.
pub fn example(name: &str) -> String {
    examples_dir().join(name).display().to_string()
}

/// The bodies of an SVG chart's `<text>` elements, trimmed, read back from
/// their typeset form to the notation (`rho_A`, `x_i[k]`) and unescaped.
pub fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| Some(rhgame_plot::typeset::read_back(t.split_once('>')?.1.split_once("</text>")?.0.trim())))
        .collect()
}
