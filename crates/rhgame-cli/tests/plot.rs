//! `rhgame plot` on a small sweep: line charts and heatmaps of aggregate
//! columns, and clear refusals of unknown axes and columns.

mod common;

use common::rhgame;

use std::path::{Path, PathBuf};

/// A 3 x 2 x 2 sweep of the 4-agent path, 3 initial states per point.
fn sweep(tmp: &Path) -> PathBuf {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
    let file = tmp.join("small.sweep.toml");
    std::fs::write(
        &file,
        format!(
            "base = {:?}\n[axes]\n\"game.a\" = {{ from = 0.0, to = 1.0, step = 0.5 }}\n\"attacker.rho\" = [1.0, 3.0]\n\
             \"game.horizon\" = [1, 2]\n[derive]\n\"game.b\" = \"1 - game.a\"\n\
             [initial_states]\ncount = 3\nlow = -1.0\nhigh = 1.0\nseed = 5\n",
            base.display().to_string()
        ),
    )
    .unwrap();
    let out = tmp.join("out");
    let o = rhgame(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

#[test]
fn line_and_heatmap_plots_of_a_sweep() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sweep(tmp.path());
    let d = dir.to_str().unwrap();
    let o = rhgame(&["plot", d, "--x", "game.a", "--y", "total_applied_utility"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("plot-total_applied_utility-vs-game.a.svg")).unwrap();
    assert!(svg.contains("game.a") && svg.contains("total_applied_utility"));
    // One line per (attacker.rho, game.horizon); b = 1 - a follows from a and splits nothing.
    assert_eq!(svg.matches("game.horizon = ").count(), 4, "one legend entry per series");
    assert!(!svg.contains("game.b ="));
    let png = std::fs::read(dir.join("plot-total_applied_utility-vs-game.a.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG"));

    // Three independent axes: a heatmap over two of them is refused...
    let o = rhgame(&["plot", d, "--x", "game.a", "--x2", "attacker.rho", "--y", "consensus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("game.horizon"));
    // ... and unknown names are named with the valid ones.
    let o = rhgame(&["plot", d, "--x", "game.aa", "--y", "consensus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("game.a, attacker.rho, game.horizon"));
    let o = rhgame(&["plot", d, "--x", "game.a", "--y", "consensu"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("consensus"));
}

#[test]
fn heatmap_over_two_axes() {
    let tmp = tempfile::tempdir().unwrap();
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
    let file = tmp.path().join("two.sweep.toml");
    std::fs::write(
        &file,
        format!(
            "base = {:?}\n[axes]\n\"game.a\" = [0.1, 0.9]\n\"attacker.rho\" = [1.0, 2.0, 3.0]\n",
            base.display().to_string()
        ),
    )
    .unwrap();
    let out = tmp.path().join("out");
    assert!(rhgame(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]).status.success());
    let target = tmp.path().join("fig/heat.svg");
    let o = rhgame(&[
        "plot",
        out.to_str().unwrap(),
        "--x",
        "attacker.rho",
        "--x2",
        "game.a",
        "--y",
        "final_z",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&target).unwrap();
    assert!(svg.contains("attacker.rho") && svg.contains("game.a") && svg.contains("final_z"));
    assert!(tmp.path().join("fig/heat.png").exists());
}
