use rhgame::Scenario;
use rhgame::format::run::EdgeStatus;
use rhgame::report::{Summary, write_steps_csv, write_trajectory_csv};
use rhgame::rolling::{self, Run};
use serde_json::Value;

use super::*;
use crate::color::{VIRIDIS, agent_color};

/// A 4-agent cycle with a chord whose attacker jams every kind of edge,
/// with a comment that would end a script element or open a tag.
const SCENARIO: &str = "# a </script> or <b> or & in a comment must not break the page\n\
[graph]\nn = 4\nedges = [[1, 2], [2, 3], [3, 4], [1, 4], [1, 3]]\nweight = 0.2\n\
[initial]\nx = [1.0, 0.5, -0.25, -1.0]\n\
[attacker]\nkappa = 3\nrho = 1.5\nbeta = 0.5\nbeta_strong = 1\n\
[defender]\nkappa = 1\nrho = 0.5\nbeta = 0.75\n\
[game]\na = 0.9\nb = 0.1\nhorizon = 2\nsteps = 8\n";

fn run_of(text: &str) -> (Scenario, Run) {
    let scenario = Scenario::from_toml_str(text, "cases/chord.toml").unwrap();
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
    (scenario, run)
}

/// The run's three files, as `rhgame run` writes them.
fn files_of(scenario: &Scenario, run: &Run) -> (String, String, String) {
    let mut steps = Vec::new();
    write_steps_csv(&mut steps, scenario, run).unwrap();
    let mut trajectory = Vec::new();
    write_trajectory_csv(&mut trajectory, run).unwrap();
    let summary = Summary::new("cases/chord.toml", scenario, run).to_json();
    (summary, String::from_utf8(steps).unwrap(), String::from_utf8(trajectory).unwrap())
}

fn from_files(scenario: &Scenario, summary: &str, steps: &str, trajectory: &str) -> Result<ReportData, ReportError> {
    let files = RunFiles {
        summary: FileText { name: "out/summary.json", text: summary },
        steps: FileText { name: "out/steps.csv", text: steps },
        trajectory: FileText { name: "out/trajectory.csv", text: trajectory },
    };
    ReportData::from_files(scenario, SCENARIO, &files)
}

/// The values of attribute `name` of the elements that have it, in order.
fn attributes<'a>(html: &'a str, name: &str) -> Vec<&'a str> {
    let key = format!(" {name}=\"");
    html.split(&key).skip(1).map(|rest| rest.split('"').next().unwrap()).collect()
}

/// The JSON data the page embeds.
fn embedded(html: &str) -> Value {
    let start = "<script type=\"application/json\" id=\"report-data\">";
    let json = html.split_once(start).unwrap().1.split_once("</script>").unwrap().0;
    serde_json::from_str(json).unwrap()
}

#[test]
fn every_edge_is_one_element_with_its_pair_and_status() {
    let (scenario, run) = run_of(SCENARIO);
    let html = report_html(&ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run));
    assert_eq!(attributes(&html, "data-edge"), ["1-2", "2-3", "3-4", "1-4", "1-3"]);
    let first: Vec<&str> = (0..5)
        .map(|e| match EdgeStatus::of(&run.steps[0].actions, e) {
            EdgeStatus::Up => "up",
            EdgeStatus::Recovered => "recovered",
            EdgeStatus::Normal => "normal",
            EdgeStatus::Strong => "strong",
        })
        .collect();
    assert_eq!(attributes(&html, "data-status"), first);
    assert_eq!(attributes(&html, "data-agent"), ["1", "2", "3", "4"]);
    assert!(html.contains("<input type=\"range\" id=\"step\" min=\"0\" max=\"7\""));
}

#[test]
fn the_embedded_statuses_are_the_sets_of_steps_csv() {
    let (scenario, run) = run_of(SCENARIO);
    let html = report_html(&ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run));
    let data = embedded(&html);
    let (_, steps, _) = files_of(&scenario, &run);
    let labels: Vec<String> =
        data["edges"].as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_string()).collect();
    let mut reader = csv::Reader::from_reader(steps.as_bytes());
    let mut seen = [0usize; 4];
    for (k, row) in reader.records().enumerate() {
        let row = row.unwrap();
        let set = |c: usize| row.get(c).unwrap().split_whitespace().map(str::to_string).collect::<Vec<_>>();
        let (strong, normal, recovered) = (set(1), set(2), set(3));
        let codes = data["status"][k].as_str().unwrap();
        assert_eq!(codes.len(), labels.len());
        for (label, code) in labels.iter().zip(codes.chars()) {
            let expected = if strong.contains(label) {
                '3'
            } else if normal.contains(label) && recovered.contains(label) {
                '1'
            } else if normal.contains(label) {
                '2'
            } else {
                '0'
            };
            assert_eq!(code, expected, "step {k}, edge {label}");
            seen[usize::from(u8::try_from(code).unwrap() - b'0')] += 1;
        }
        // The link clusters listed are the components of G^D_k: as many as `groups`.
        let groups: usize = row.get(10).unwrap().parse().unwrap();
        assert_eq!(data["clusters"][k].as_array().unwrap().len(), groups, "step {k}");
    }
    assert!(seen.iter().filter(|&&c| c > 0).count() >= 2, "the run shows too few statuses: {seen:?}");
}

/// The value of attribute `name` of each element that opens with `open`.
fn attribute_of<'a>(html: &'a str, open: &str, name: &str) -> Vec<&'a str> {
    let key = format!(" {name}=\"");
    html.split(open)
        .skip(1)
        .map(|rest| rest.split_once('>').unwrap().0)
        .map(|tag| tag.split_once(&key).unwrap().1.split('"').next().unwrap())
        .collect()
}

#[test]
fn agents_are_coloured_by_their_state_at_the_step_shown() {
    let (scenario, run) = run_of(SCENARIO);
    let html = report_html(&ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run));
    let all: Vec<f64> = run.trajectory.iter().flatten().copied().collect();
    let (min, max) = all.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let xs: Vec<f64> = attributes(&html, "data-x").iter().map(|s| s.parse().unwrap()).collect();
    assert_eq!(xs, run.trajectory[0]);
    let fills = attribute_of(&html, "<circle class=\"agent\"", "fill");
    let expected: Vec<String> = run.trajectory[0].iter().map(|&x| agent_color(x, min, max)).collect();
    assert_eq!(fills, expected);
    // The run's extremes take viridis' ends; the page's script gets the
    // same anchors and range.
    let [lo, hi] = [VIRIDIS[0], VIRIDIS[8]].map(|[r, g, b]| format!("rgb({r},{g},{b})"));
    assert_eq!(agent_color(min, min, max), lo);
    assert_eq!(agent_color(max, min, max), hi);
    assert_eq!(attributes(&html, "data-color-min"), [lo.as_str()]);
    assert_eq!(attributes(&html, "data-color-max"), [hi.as_str()]);
    let scale = &embedded(&html)["scale"];
    assert_eq!(scale["anchors"], serde_json::json!(VIRIDIS));
    assert_eq!((scale["min"].as_f64(), scale["max"].as_f64()), (Some(min), Some(max)));
    // The colour bar's gradient runs through the same anchors.
    let stops = attributes(&html, "stop-color");
    assert_eq!(stops.len(), VIRIDIS.len());
    assert_eq!((stops[0], stops[8]), (lo.as_str(), hi.as_str()));
}

#[test]
fn the_link_clusters_of_the_first_step_are_drawn() {
    let (scenario, run) = run_of(SCENARIO);
    let data = ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run);
    let html = report_html(&data);
    let embedded = embedded(&html);
    let mut checked = 0;
    for (k, step) in data.steps.iter().enumerate() {
        let clusters = html::link_clusters(data.n, &data.edges, &step.status);
        assert_eq!(embedded["clusters"][k], serde_json::json!(clusters), "step {k}");
        assert_eq!(clusters.len(), step.groups, "step {k}");
        if k == 0 {
            let drawn = attributes(&html, "data-agents");
            let expected: Vec<String> = clusters
                .iter()
                .filter(|c| c.len() >= 2)
                .map(|c| c.iter().map(ToString::to_string).collect::<Vec<_>>().join(" "))
                .collect();
            assert_eq!(drawn, expected);
            assert!(!drawn.is_empty(), "the first step has a cluster to draw");
            checked += 1;
        }
    }
    assert_eq!(checked, 1);
    assert_eq!(html.matches("<g class=\"cluster\"").count(), attributes(&html, "data-agents").len());
}

#[test]
fn the_scenario_text_is_escaped() {
    let (scenario, run) = run_of(SCENARIO);
    let html = report_html(&ReportData::from_run("cases/<odd>.toml", SCENARIO, &scenario, &run));
    // Only the page's own two script elements end.
    assert_eq!(html.matches("</script>").count(), 2);
    assert_eq!(html.matches("<script").count(), 2);
    assert!(!html.contains("<b>"));
    assert!(html.contains("# a &lt;/script&gt; or &lt;b&gt; or &amp; in a comment must not break the page"));
    assert!(!html.contains("<odd>"));
    let pre = html.split_once("<pre id=\"scenario\">").unwrap().1.split_once("</pre>").unwrap().0;
    assert!(pre.contains("[graph]\nn = 4\n"));
}

#[test]
fn text_in_the_data_cannot_end_its_script() {
    // Scenario files allow no such type name, but the data type does.
    let (scenario, run) = run_of(SCENARIO);
    let mut data = ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run);
    data.beliefs.push(BeliefSeries {
        player: "defender".to_string(),
        name: "a</script><!--".to_string(),
        values: vec![0.5; data.steps.len()],
    });
    let html = report_html(&data);
    assert_eq!(html.matches("</script>").count(), 2);
    assert!(!html.contains("<!--"));
    assert_eq!(embedded(&html)["beliefs"][0]["label"], "defender a</script><!--");
    assert!(html.contains("id=\"plot-beliefs\""));
}

#[test]
fn the_files_of_a_run_give_the_report_of_the_run() {
    for text in [SCENARIO, include_str!("../../../../examples/private-types.toml")] {
        let (scenario, run) = run_of(text);
        let from_run = ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run);
        let (summary, steps, trajectory) = files_of(&scenario, &run);
        let read = from_files(&scenario, &summary, &steps, &trajectory).unwrap();
        assert_eq!(read, from_run);
        assert_eq!(report_html(&read), report_html(&from_run));
    }
}

#[test]
fn the_same_run_gives_the_same_bytes() {
    let (scenario, run) = run_of(SCENARIO);
    let (_, again) = run_of(SCENARIO);
    assert!(!run.steps.is_empty());
    let one = report_html(&ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &run));
    let two = report_html(&ReportData::from_run("cases/chord.toml", SCENARIO, &scenario, &again));
    assert_eq!(one, two);
    assert!(!one.contains(" s\n</pre>"), "the wall-clock seconds are left out");
}

#[test]
fn files_that_do_not_fit_the_scenario_are_refused_with_their_name() {
    let (scenario, run) = run_of(SCENARIO);
    let (summary, steps, trajectory) = files_of(&scenario, &run);
    let err = |s: &str, st: &str, t: &str| from_files(&scenario, s, st, t).unwrap_err().to_string();
    assert!(err("{}", &steps, &trajectory).starts_with("out/summary.json: not the summary.json of a run"));
    let other = Scenario::from_toml_str(&SCENARIO.replace(", [1, 3]]", "]"), "cases/chord.toml").unwrap();
    let e = from_files(&other, &summary, &steps, &trajectory).unwrap_err().to_string();
    assert!(e.contains("out/summary.json: the run has n = 4 agents and m = 5 edges"), "{e}");
    assert!(e.contains("now has n = 4 and m = 4"), "{e}");
    let bad_edge = steps.replacen("\n0,", "\n0,2-4 ", 1);
    let e = err(&summary, &bad_edge, &trajectory);
    assert!(e.starts_with("out/steps.csv: line 2, column `strong`: `2-4` is not an edge"), "{e}");
    let short: String = steps.lines().take(3).flat_map(|l| [l, "\n"]).collect();
    assert!(
        err(&summary, &short, &trajectory)
            .starts_with("out/steps.csv: 2 rows of steps, but summary.json says steps = 8")
    );
    let e = err(&summary, &steps, "k,x1\n0,1\n");
    assert!(e.starts_with("out/trajectory.csv: the header is not `k,x1,...,x4`"), "{e}");
    let e = err(&summary, &steps, &trajectory.replacen("\n0,1,", "\n0,one,", 1));
    assert!(e.contains("out/trajectory.csv: line 2, column `x1`: `one` is not a number"), "{e}");
    assert!(err(&summary, "", &trajectory).starts_with("out/steps.csv: "));
}

#[test]
fn the_report_of_a_large_bounded_run_stays_small() {
    // The bench instance of 200 agents and 500 edges, laid out as a run lays
    // it out, over 20 steps of a bounded run (every game a bracket), built
    // without solving its games: a few edges attacked at each step.
    let text = include_str!("../../../../bench/bounded/geometric-n200-m500.toml");
    let scenario = Scenario::from_toml_str(text, "bench/bounded/geometric-n200-m500.toml").unwrap();
    let graph = &scenario.model.graph;
    let (n, m, steps) = (graph.n(), graph.m(), scenario.steps);
    assert_eq!((n, m, steps), (200, 500, 20));
    let placed = crate::layout(&scenario);
    let statuses = [EdgeStatus::Recovered, EdgeStatus::Normal, EdgeStatus::Strong];
    #[expect(clippy::cast_precision_loss, reason = "small test values")]
    let data = ReportData {
        name: "geometric-n200-m500".to_string(),
        scenario_file: "bench/bounded/geometric-n200-m500.toml".to_string(),
        n,
        edges: graph.edges().to_vec(),
        positions: placed.points,
        layout: placed.method,
        trajectory: (0..=steps)
            .map(|k| (0..n).map(|i| ((i * 7919 + k * 104_729) % 1000) as f64 / 997.0 - 0.5 + 1e-7 * i as f64).collect())
            .collect(),
        steps: (0..steps)
            .map(|k| {
                let status: Vec<EdgeStatus> = (0..m)
                    .map(|e| if (e * 31 + k * 7) % 23 == 0 { statuses[(e + k) % 3] } else { EdgeStatus::Up })
                    .collect();
                let groups = html::link_clusters(n, graph.edges(), &status).len();
                StepData {
                    k,
                    status,
                    attacker_energy: 5.0 + k as f64 / 7.0,
                    defender_energy: 3.0 - k as f64 / 11.0,
                    groups,
                }
            })
            .collect(),
        games: (0..steps)
            .map(|k| GameValue {
                k,
                player: None,
                value: None,
                lower: Some(k as f64 / 3.0 + 0.123_456_789),
                upper: Some(k as f64 / 2.0 + 0.987_654_321),
            })
            .collect(),
        beliefs: Vec::new(),
        summary: "summary line of a bounded run\n".repeat(40),
        model: "{}".to_string(),
        scenario_text: text.to_string(),
    };
    let html = report_html(&data);
    assert!(html.len() <= 5_000_000, "{} bytes", html.len());
    assert_eq!(html.matches("data-edge=").count(), m);
    assert_eq!(html.matches("data-agent=").count(), n);
    assert!(html.matches("class=\"cluster\"").count() >= 1);
}
