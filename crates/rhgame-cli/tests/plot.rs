//! `rhgame plot` on a small sweep: line charts and heatmaps of aggregate
//! columns, and clear refusals of unknown axes and columns.

use crate::common;

use common::rhgame;

use std::path::{Path, PathBuf};

use common::svg_texts as texts;

/// The texts of the SVG's y tick labels (right-aligned text).
fn y_ticks(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter(|t| t.split_once('>').is_some_and(|(attrs, _)| attrs.contains("text-anchor=\"end\"")))
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
        .collect()
}

fn has(svg: &str, text: &str) -> bool {
    texts(svg).iter().any(|t| t == text)
}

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
    assert!(has(&svg, "utility weight a") && has(&svg, "total applied utility sum_k r_k"), "{:?}", texts(&svg));
    // One line per (attacker.rho, game.horizon), named by their symbols;
    // b = 1 - a follows from a and splits nothing.
    let all = texts(&svg).join("\n");
    assert_eq!(all.matches("rho_A = 1, h = ").count() + all.matches("rho_A = 3, h = ").count(), 4);
    assert!(!svg.contains("b ="));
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
    assert!(has(&svg, "attacker recharge rho_A (energy/step)"), "x axis in words: {:?}", texts(&svg));
    assert!(has(&svg, "utility weight a") && has(&svg, "final state difference z_{K-1} (mean over initial states)"));
    assert!(!tmp.path().join("fig/heat.png").exists() && !tmp.path().join("fig/heat.svg.png").exists());
}

/// The files of `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

#[test]
fn the_out_name_decides_the_format() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sweep(tmp.path());
    let d = dir.to_str().unwrap();
    let figs = tmp.path().join("figs");
    for name in ["p.png", "q.svg", "R.PNG", "s.pdf"] {
        let target = figs.join(name);
        let o = rhgame(&["plot", d, "--x", "game.a", "--y", "consensus", "--out", target.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(listing(&figs), ["R.PNG", "p.png", "q.svg", "s.pdf"], "one file each, no p.png.png");
    assert!(std::fs::read(figs.join("s.pdf")).unwrap().starts_with(b"%PDF-"));
    assert!(std::fs::read(figs.join("p.png")).unwrap().starts_with(b"\x89PNG"));
    assert!(std::fs::read(figs.join("R.PNG")).unwrap().starts_with(b"\x89PNG"));
    assert!(std::fs::read_to_string(figs.join("q.svg")).unwrap().starts_with("<svg"));
    // Any other name is refused before anything is written.
    for bad in ["p.jpg", "p", "p.svg.txt"] {
        let target = tmp.path().join("none").join(bad);
        let o = rhgame(&["plot", d, "--x", "game.a", "--y", "consensus", "--out", target.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--out") && err.contains(".svg, .png or .pdf"), "{err}");
        assert!(!tmp.path().join("none").exists());
    }
}

/// The font size of the SVG text whose body is `body`.
fn font_size(svg: &str, body: &str) -> Option<f64> {
    svg.split("<text ").skip(1).find_map(|t| {
        let (attrs, rest) = t.split_once('>')?;
        if rhgame_plot::typeset::read_back(rest.split_once("</text>")?.0.trim()) != body {
            return None;
        }
        attrs.split("font-size=\"").nth(1)?.split('"').next()?.parse().ok()
    })
}

#[test]
fn line_plots_shade_one_standard_deviation_and_long_titles_fit() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sweep(tmp.path());
    let target = tmp.path().join("spread.svg");
    let o =
        rhgame(&["plot", dir.to_str().unwrap(), "--x", "game.a", "--y", "final_z", "--out", target.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&target).unwrap();
    let title = "final state difference z_{K-1} (mean \u{b1} one std over initial states, shaded)";
    assert!(has(&svg, title), "{:?}", texts(&svg));
    // One band per line whose points spread over the initial states: the
    // four lines of (rho_A, h), each over three initial states.
    let aggregate = std::fs::read_to_string(dir.join("aggregate.csv")).unwrap();
    let header: Vec<&str> = aggregate.lines().next().unwrap().split(',').collect();
    let std_at = header.iter().position(|c| *c == "final_z_std").unwrap();
    let spread = aggregate.lines().skip(1).filter(|l| l.split(',').nth(std_at).unwrap() != "0").count();
    assert!(spread > 0, "the sweep spreads");
    let bands = svg.matches("<polygon opacity=\"0.15\"").count();
    assert_eq!(bands, 4, "one band per line");

    // A title too long for the plot is drawn smaller, not cut.
    let long = "a title long enough that at the default size it would run off the left edge of the plot, as some \
                column names with their words do";
    let target = tmp.path().join("long.svg");
    let o = rhgame(&[
        "plot",
        dir.to_str().unwrap(),
        "--x",
        "game.a",
        "--y",
        "final_z",
        "--title",
        long,
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let small = font_size(&std::fs::read_to_string(&target).unwrap(), long).expect("the long title");
    let usual = font_size(&svg, title).expect("the default title");
    assert!(small < usual, "{small} < {usual}");
}

#[test]
fn titles_and_axis_labels_can_be_given() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sweep(tmp.path());
    let target = tmp.path().join("c.svg");
    let o = rhgame(&[
        "plot",
        dir.to_str().unwrap(),
        "--x",
        "game.a",
        "--y",
        "consensus",
        "--title",
        "Consensus & a",
        "--x-label",
        "weight of z",
        "--y-label",
        "P(consensus)",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&target).unwrap();
    for text in ["Consensus & a", "weight of z", "P(consensus)"] {
        assert!(has(&svg, text), "{text}: {:?}", texts(&svg));
    }
    assert!(!has(&svg, "utility weight a"));
    // A fraction is drawn on 0..1: ticks 0 and 1, nothing beyond.
    let ticks = y_ticks(&svg);
    assert!(ticks.iter().any(|t| t == "0") && ticks.iter().any(|t| t == "1"), "{ticks:?}");
    assert!(!ticks.iter().any(|t| t.parse::<f64>().is_ok_and(|v| !(0.0..=1.0).contains(&v))), "{ticks:?}");
}

/// A 2 x 2 sweep over a reading (a string axis) and the attacker's
/// horizon, with a report step.
fn readings_sweep(tmp: &Path) -> PathBuf {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
    let file = tmp.join("readings.sweep.toml");
    std::fs::write(
        &file,
        format!(
            "base = {:?}\nreport_steps = [4]\n[axes]\n\"model.attacker_ties\" = [\"spend\", \"paper\"]\n\
             \"attacker.horizon\" = [1, 2]\n",
            base.display().to_string()
        ),
    )
    .unwrap();
    let out = tmp.join("readings");
    let o = rhgame(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// The number of `<rect>`s filled with `fill`.
fn rects(svg: &str, fill: &str) -> usize {
    svg.split("<rect ").skip(1).filter(|r| r.split_once("/>").is_some_and(|(a, _)| a.contains(fill))).count()
}

#[test]
fn a_string_axis_plots_as_categories() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = readings_sweep(tmp.path());
    let d = dir.to_str().unwrap();
    // Along x: bars, the categories in the sweep's order, one series per h_A.
    let o = rhgame(&["plot", d, "--x", "model.attacker_ties", "--y", "strong_to_4"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("plot-strong_to_4-vs-model.attacker_ties.svg")).unwrap();
    for text in [
        "spend",
        "paper",
        "tie-break of the attacker (attacker_ties)",
        "strong edge-steps by k = 4",
        "h_A = 1",
        "h_A = 2",
    ] {
        assert!(has(&svg, text), "{text}: {:?}", texts(&svg));
    }
    let all = texts(&svg);
    let (spend, paper) = (all.iter().position(|t| t == "spend"), all.iter().position(|t| t == "paper"));
    assert!(spend < paper, "categories in the order of the axis");
    // Two bars per series (blue and orange) and a legend box each.
    assert_eq!((rects(&svg, "fill=\"#1F77B4\""), rects(&svg, "fill=\"#FF7F0E\"")), (3, 3));

    // As the other axis: one line per option, named as in the file.
    let o = rhgame(&["plot", d, "--x", "attacker.horizon", "--y", "utility_to_4"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("plot-utility_to_4-vs-attacker.horizon.svg")).unwrap();
    for text in ["attacker_ties = paper", "attacker_ties = spend", "attacker's horizon h_A (steps)"] {
        assert!(has(&svg, text), "{text}: {:?}", texts(&svg));
    }

    // A heatmap with a category axis names its rows.
    let target = tmp.path().join("heat.svg");
    let o = rhgame(&[
        "plot",
        d,
        "--x",
        "attacker.horizon",
        "--x2",
        "model.attacker_ties",
        "--y",
        "recovered_to_4",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&target).unwrap();
    let ticks = y_ticks(&svg);
    assert!(ticks.iter().any(|t| t == "spend") && ticks.iter().any(|t| t == "paper"), "{ticks:?}");
}
