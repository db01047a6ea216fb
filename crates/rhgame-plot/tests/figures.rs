//! Figures for print: the paper's notation typeset in the SVG text (Greek
//! letters, subscripts, superscripts as `<tspan>`s), PNGs at a chosen
//! resolution that record it, and vector PDFs that open (one page, the
//! chart's size) and are the same bytes on every render.

use rhgame::Scenario;
use rhgame::rolling::{self, Run};
use rhgame_plot::{Format, LineChart, PlotError, RunChart, Scale, Series, label, line_chart};

fn example(name: &str) -> (Scenario, Run) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    let scenario = Scenario::load(&path).unwrap();
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
    (scenario, run)
}

/// The text content of every `<text>` element, markup and all.
fn texts(svg: &str) -> Vec<&str> {
    svg.split("<text").skip(1).filter_map(|t| Some(&t[t.find('>')? + 1..t.find("</text>")?])).map(str::trim).collect()
}

#[test]
fn the_notation_is_typeset_in_every_run_chart() {
    let (scenario, run) = example("path4.toml");
    let title = |chart| rhgame_plot::run_title(chart, &scenario, None);
    let states = rhgame_plot::states_chart(&run, &title(RunChart::States)).svg().unwrap();
    let edges = rhgame_plot::edges_chart(&scenario, &run, &title(RunChart::Edges)).svg().unwrap();
    let network = rhgame_plot::network_chart(&scenario, &run, &[0, 19], &title(RunChart::Network)).svg().unwrap();
    for svg in [&states, &edges, &network] {
        for text in texts(svg) {
            for raw in ["x_i", "G^D", "^D_k", "rho_", "beta"] {
                assert!(!text.contains(raw), "{raw} left untypeset in {text:?}");
            }
        }
    }
    // x_i[k]: i lowered and smaller, then back to the baseline for [k].
    let axis = texts(&states).into_iter().find(|t| t.starts_with("agent state x")).unwrap();
    assert!(axis.starts_with("agent state x<tspan dy=\""), "{axis}");
    let sub = axis.split("<tspan").nth(1).unwrap();
    assert!(sub.contains("font-size") && sub.ends_with(">i</tspan>"), "{axis}");
    assert!(axis.ends_with(">[k]</tspan>"), "{axis}");
    // G^D_k: D raised (negative dy), k lowered.
    let title = texts(&edges).into_iter().find(|t| t.starts_with("Edges of G")).unwrap();
    let shifts: Vec<f64> = title.split("dy=\"").skip(1).map(|t| t[..t.find('"').unwrap()].parse().unwrap()).collect();
    assert!(shifts[0] < 0.0 && shifts[1] > 0.0, "{title}: {shifts:?}");
    assert!(title.contains(">D</tspan>") && title.contains(">k</tspan>"), "{title}");
    assert!(title.contains("4 agents, 3 edges, h = 2, T = 1, K = 20"), "{title}");
    assert!(network.contains("state x<tspan"));
}

#[test]
fn greek_letters_and_sums_reach_the_svg() {
    let chart = line_chart(&LineChart {
        title: label("total_defender_utility").text,
        x_label: label("attacker.rho").text,
        y_label: label("strong_to_9").text,
        series: vec![
            Series::new(format!("{} = 2", label("attacker.beta_strong").symbol), vec![(0.0, 1.0), (1.0, 2.0)]),
            Series::new(label("strong_to_9").symbol, vec![(0.0, 2.0), (1.0, 3.0)]),
        ],
        markers: Vec::new(),
        integer_x: false,
        y_scale: Scale::Auto,
        gradient: None,
    });
    let svg = chart.svg().unwrap();
    let all = texts(&svg).join("\n");
    assert!(all.contains("attacker recharge ρ<tspan"), "{all}");
    assert!(all.contains("Σ<tspan"), "{all}");
    assert!(all.contains("t≤9</tspan>"), "{all}");
    assert!(all.contains("β<tspan") && all.contains(">strong</tspan>"), "{all}");
    for raw in ["rho_A", "sum_", "beta_strong", "<="] {
        assert!(!all.contains(raw), "{raw} in {all}");
    }
}

/// The `pHYs` chunk's pixels per metre of a PNG, and its size.
fn png_info(png: &[u8]) -> ((u32, u32), Option<u32>) {
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    let size = (be(&png[16..20]), be(&png[20..24]));
    let mut at = 8;
    while at + 8 <= png.len() {
        let len = be(&png[at..]) as usize;
        if &png[at + 4..at + 8] == b"pHYs" {
            return (size, Some(be(&png[at + 8..])));
        }
        at += 12 + len;
    }
    (size, None)
}

#[test]
fn pngs_take_a_resolution_and_record_it() {
    let (_, run) = example("path4.toml");
    let chart = rhgame_plot::states_chart(&run, "states").with_size(1000, 600);
    assert_eq!(png_info(&chart.png().unwrap()), ((1000, 600), Some(3780)));
    assert_eq!(png_info(&chart.png_at(300.0).unwrap()), ((3125, 1875), Some(11811)));
    let decoded = image::load_from_memory(&chart.png_at(300.0).unwrap()).unwrap();
    assert_eq!((decoded.width(), decoded.height()), (3125, 1875));
    for dpi in [0.0, 5.0, 1201.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(chart.png_at(dpi), Err(PlotError::Dpi { .. })), "{dpi}");
    }
    // 8192 units at 300 dpi would be 25600 pixels a side.
    let wide = chart.with_size(8192, 600);
    let err = wide.png_at(300.0).unwrap_err();
    assert!(err.to_string().contains("at most 20000 pixels"), "{err}");
    assert!(wide.png_at(200.0).is_ok());
}

/// The objects of a PDF whose dictionary has `/Type /Page` (not `/Pages`).
fn pages(pdf: &str) -> usize {
    pdf.matches("/Type /Page").count() - pdf.matches("/Type /Pages").count()
}

#[test]
fn pdfs_open_with_one_page_of_the_charts_size() {
    let (scenario, run) = example("path4.toml");
    for chart in [
        rhgame_plot::states_chart(&run, "x_i[k]"),
        rhgame_plot::network_chart(&scenario, &run, &[0, 10, 19], "network"),
        rhgame_plot::edges_chart(&scenario, &run, "edges").with_size(800, 400),
    ] {
        let pdf = chart.pdf().unwrap();
        for _ in 0..4 {
            assert!(pdf == chart.pdf().unwrap(), "the same bytes every time");
        }
        assert_eq!(chart.render(Format::Pdf, 300.0).unwrap(), pdf);
        let text = String::from_utf8_lossy(&pdf);
        assert!(text.starts_with("%PDF-1."), "header");
        assert!(text.trim_end().ends_with("%%EOF"), "trailer");
        assert_eq!(pages(&text), 1, "one page");
        // The page is the chart at 96 units per inch: 0.75 pt a unit.
        let (w, h) = chart.size();
        let media = format!("/MediaBox [0 0 {} {}]", f64::from(w) * 0.75, f64::from(h) * 0.75);
        assert!(text.contains(&media), "{media} in the PDF");
        assert!(text.contains("/FontFile2"), "the font is embedded");
    }
}

#[test]
fn formats_are_named_by_extension() {
    assert_eq!(Format::from_extension("PDF"), Some(Format::Pdf));
    assert_eq!(Format::from_extension("svg"), Some(Format::Svg));
    assert_eq!(Format::from_extension("jpg"), None);
    assert_eq!(Format::ALL.map(Format::extension), ["svg", "png", "pdf"]);
}

#[test]
fn the_edges_shown_join_the_titles_bracket() {
    let (scenario, run) = example("ten-graphml.toml");
    let title = rhgame_plot::run_title(RunChart::Edges, &scenario, None);
    let svg = rhgame_plot::edges_chart_of(&scenario, &run, &title, true).svg().unwrap();
    let shown = texts(&svg).into_iter().map(rhgame_plot::typeset::read_back).find(|t| t.starts_with("Edges of"));
    let shown = shown.unwrap();
    let m = scenario.model.graph.m();
    assert!(shown.starts_with(&title[..title.len() - 1]), "{shown}");
    assert!(shown.ends_with(&format!(" of {m} edges ever attacked)")) && shown.contains("; the "), "{shown}");
    assert_eq!(shown.matches('(').count(), 1, "{shown}");
    let plain = rhgame_plot::edges_chart_of(&scenario, &run, "edges", true).svg().unwrap();
    assert!(texts(&plain).iter().any(|t| t.starts_with("edges (the ")), "a title without brackets gets its own");
}
