//! The descriptions against the files the writers make, the readers and
//! the README's lists of columns.

use std::path::Path;

use super::sweep::{self as sw, point_column};
use super::*;
use crate::report;
use crate::rolling::{self, Run};
use crate::scenario::Scenario;
use crate::sweep::Sweep;
use crate::sweep::results::{self, Manifest, ResultTable, TableError};

fn path3(extra: &[(&str, toml::Value)]) -> Scenario {
    let text = "[graph]\nn = 3\nkind = \"path\"\nweight = 0.2\n[initial]\nx = [1.0, 0.0, -1.0]\n\
                [attacker]\nkappa = 1\nrho = 1\nbeta = 0.5\nbeta_strong = 1\n\
                [defender]\nkappa = 1\nrho = 0.5\nbeta = 0.5\n\
                [game]\na = 1\nb = 0.5\nhorizon = 2\nsteps = 6\n";
    Scenario::from_toml_str(text, "p3.toml").unwrap().with_values(extra).unwrap()
}

fn run_of(scenario: &Scenario) -> Run {
    rolling::simulate(scenario, scenario.solver.build().as_ref(), &mut []).unwrap()
}

/// `scenario` with two attacker types (`high`, the true one, and `low`,
/// of less energy) and three defender types of prior 1/3 each, all of the
/// defender's own energies but the first.
fn with_types(mut scenario: Scenario) -> Scenario {
    use crate::incomplete::{PlayerTypes, TypeOf};
    let (a, d) = (scenario.model.attacker, scenario.model.defender);
    let low = crate::game::AttackerParams { kappa: crate::Energy::ZERO, ..a };
    let rich = crate::game::DefenderParams { kappa: d.kappa + d.kappa, ..d };
    let named = |name: &str| name.to_string();
    scenario.types.attacker = PlayerTypes {
        types: vec![
            TypeOf { name: named("high"), prior: 0.25, params: a },
            TypeOf { name: named("low"), prior: 0.75, params: low },
        ],
        truth: 0,
        declared: true,
    };
    scenario.types.defender = PlayerTypes {
        types: ["rich", "own", "same"]
            .iter()
            .zip([rich, d, d])
            .map(|(name, params)| TypeOf { name: named(name), prior: 1.0 / 3.0, params })
            .collect(),
        truth: 1,
        declared: true,
    };
    scenario.solver = crate::SolverKind::Exact;
    scenario
}

fn csv_rows(bytes: &[u8]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_reader(bytes);
    let header = reader.headers().unwrap().iter().map(str::to_string).collect();
    let rows = reader.records().map(|r| r.unwrap().iter().map(str::to_string).collect()).collect();
    (header, rows)
}

#[test]
fn steps_csv_has_the_described_columns_and_types() {
    let zero_sum = path3(&[]);
    let general = path3(&[("defender.cost_weight", toml::Value::Float(0.5))]);
    let private = with_types(path3(&[]));
    for (scenario, general_sum, beliefs) in [(&zero_sum, false, 0), (&general, true, 0), (&private, false, 5)] {
        let run = run_of(scenario);
        let columns = run::steps_columns(general_sum, &scenario.types);
        assert_eq!(columns.len(), 12 + usize::from(general_sum) + beliefs);
        let belief_names: Vec<String> =
            names(&columns[columns.len() - beliefs..]).iter().map(ToString::to_string).collect();
        if beliefs > 0 {
            let expected = ["attacker_high", "attacker_low", "defender_rich", "defender_own", "defender_same"];
            assert_eq!(belief_names, expected.map(|n| format!("belief_{n}")));
        }
        assert_eq!(run::belief_columns(&scenario.types).len(), beliefs);
        assert_eq!(report::steps_columns(scenario), columns);
        let mut out = Vec::new();
        report::write_steps_csv(&mut out, scenario, &run).unwrap();
        let (header, rows) = csv_rows(&out);
        assert_eq!(header, names(&columns));
        assert_eq!(rows.len(), run.steps.len());
        for (row, step) in rows.iter().zip(&run.steps) {
            let values = report::steps_row(scenario, &run, step);
            let types: Vec<ColumnType> = values.iter().map(Value::column_type).collect();
            assert_eq!(types, columns.iter().map(|c| c.ty).collect::<Vec<_>>());
            for ((cell, value), column) in row.iter().zip(&values).zip(&columns) {
                assert_eq!(*cell, value.text());
                assert_eq!(column.ty.parse(cell).as_ref(), Some(value), "{}", column.name);
            }
        }
    }
    let run = run_of(&zero_sum);
    let mut out = Vec::new();
    report::write_trajectory_csv(&mut out, &run).unwrap();
    let (header, rows) = csv_rows(&out);
    assert_eq!(header, names(&run::trajectory_columns(3)));
    assert_eq!(header, ["k", "x1", "x2", "x3"]);
    assert_eq!(rows.len(), run.trajectory.len());
}

#[test]
fn an_edge_status_is_read_from_the_three_sets() {
    use crate::bits::Bits as _;
    use crate::graph::EdgeSet;
    use run::EdgeStatus::{Normal, Recovered, Strong, Up};
    let set = |edges: &[usize]| edges.iter().fold(EdgeSet::default(), |s, &e| s | EdgeSet::bit(e));
    let actions = crate::game::StepActions { strong: set(&[0]), normal: set(&[1, 2]), recovered: set(&[2]) };
    let status: Vec<run::EdgeStatus> = (0..4).map(|e| run::EdgeStatus::of(&actions, e)).collect();
    assert_eq!(status, [Strong, Normal, Recovered, Up]);
    assert_eq!(status.iter().map(|s| s.code()).collect::<Vec<_>>(), [3, 2, 1, 0]);
}

#[test]
fn values_are_written_and_read_as_their_type_says() {
    let cases = [
        (Value::Integer(-3), "-3"),
        (Value::Float(-0.0), "0"),
        (Value::Float(0.1 + 0.2), "0.30000000000000004"),
        (Value::Decimal(crate::Energy::parse_decimal("2.6").unwrap()), "2.6"),
        (Value::Bool(true), "1"),
        (Value::Bool(false), "0"),
        (Value::Text("spend_at_end".to_string()), "spend_at_end"),
        (Value::EdgeSet("1-2 3-4".to_string()), "1-2 3-4"),
    ];
    for (value, text) in cases {
        assert_eq!(value.text(), text);
        let parsed = value.column_type().parse(text).unwrap();
        assert_eq!(parsed.text(), text);
    }
    assert_eq!(ColumnType::Integer.parse("1.5"), None);
    assert_eq!(ColumnType::Bool.parse("yes"), None);
    assert_eq!(ColumnType::Float.parse("x"), None);
    assert_eq!(Value::Bool(true).number(), Some(1.0));
    assert_eq!(Value::Text("1".to_string()).number(), None);
    let names: Vec<&str> = ColumnType::ALL.iter().map(|t| t.name()).collect();
    assert_eq!(names, ["integer", "float", "decimal", "bool", "text", "edge_set"]);
}

#[test]
fn point_columns_have_the_type_of_their_key() {
    for (key, ty) in [
        ("game.a", ColumnType::Float),
        ("attacker.rho", ColumnType::Float),
        ("attacker.kappa", ColumnType::Float),
        ("defender.cost_weight", ColumnType::Float),
        ("game.horizon", ColumnType::Integer),
        ("attacker.horizon", ColumnType::Integer),
        ("graph.n", ColumnType::Integer),
        ("model.attacker_ties", ColumnType::Text),
        ("graph.kind", ColumnType::Text),
        ("initial.x", ColumnType::Text),
        ("no.such_key", ColumnType::Text),
    ] {
        let column = point_column(key);
        assert_eq!((column.name.as_ref(), column.ty), (key, ty));
        assert!(column.meaning.contains(key), "{}", column.meaning);
    }
}

#[test]
fn result_columns_are_found_by_name() {
    let all = sw::result_columns(&[3, 19], true);
    assert_eq!(all.len(), 9 + 1 + 2 * 5);
    for column in &all {
        assert_eq!(sw::result_column(&column.name).as_ref(), Some(column));
        for (statistic, _) in sw::STATISTICS {
            let named = sw::statistic_column_named(&format!("{}_{statistic}", column.name)).unwrap();
            assert_eq!(named.ty, ColumnType::Float);
            assert!(named.meaning.contains(column.name.as_ref()));
        }
    }
    for name in ["final", "strong_to_", "strong_to_03", "strong_to_x", "z_to_3", "final_z_median", "game.a"] {
        assert_eq!(sw::result_column(name), None, "{name}");
        assert_eq!(sw::statistic_column_named(name), None, "{name}");
    }
    assert_eq!(sw::result_column("strong_to_3").unwrap().ty, ColumnType::Integer);
    assert_eq!(sw::result_column("utility_to_3").unwrap().ty, ColumnType::Float);
    assert_eq!(sw::result_column("consensus").unwrap().ty, ColumnType::Bool);
}

fn forms_sweep() -> Sweep {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let text = "base = \"path4.toml\"\nreport_steps = [2]\n\
                [axes]\n\"model.attacker_ties\" = [\"paper\", \"spend_at_end\"]\n\
                \"defender.cost_weight\" = [0, 0.5]\n\"game.steps\" = [4]\n\
                [derive]\n\"game.b\" = \"1 - game.a\"\n\
                [initial_states]\ncount = 2\nlow = -1.0\nhigh = 1.0\nseed = 5\n";
    Sweep::from_toml_str(text, "forms.sweep.toml", &examples).unwrap()
}

#[test]
fn sweep_files_have_the_described_columns_and_read_back_by_name() {
    use ColumnType::{Bool, Float, Integer, Text};
    let sweep = forms_sweep();
    assert!(sweep.general_sum);
    let manifest = Manifest::new(&sweep, crate::sweep::Shard::WHOLE);
    let records: Vec<_> = (0..sweep.cases()).map(|c| sweep.run_case(c).unwrap()).collect();
    let columns = manifest.cases_columns();
    let types: Vec<ColumnType> = columns.iter().map(|c| c.ty).collect();
    assert_eq!(types[..7], [Integer, Integer, Integer, Text, Float, Integer, Float]);
    assert!(types.contains(&Bool));
    // Every result cell is of its column's type.
    for r in &records {
        let cells: Vec<ColumnType> = r.cells().iter().map(Value::column_type).collect();
        assert_eq!(cells, types[3 + manifest.columns.len()..]);
    }

    let mut cases = Vec::new();
    results::write_cases_csv(&mut cases, &manifest, &records).unwrap();
    let (header, rows) = csv_rows(&cases);
    assert_eq!(header, names(&columns));
    // The table the Python package gets is the file, value for value.
    let table = results::cases_table(&manifest, &records);
    assert_eq!(table.iter().map(|(c, _)| c.clone()).collect::<Vec<_>>(), columns);
    for (c, (column, values)) in table.iter().enumerate() {
        assert!(values.iter().all(|v| v.column_type() == column.ty), "{}", column.name);
        let text: Vec<String> = values.iter().map(Value::text).collect();
        let file: Vec<String> = rows.iter().map(|row| row[c].clone()).collect();
        assert_eq!(text, file, "{}", column.name);
    }
    let read = ResultTable::read_cases(cases.as_slice(), "cases.csv").unwrap();
    assert_eq!(read.columns(), columns);
    assert_eq!(names(read.point_columns()), ["model.attacker_ties", "defender.cost_weight", "game.steps", "game.b"]);
    assert_eq!(read.len(), records.len());
    for (row, r) in read.rows().zip(&records) {
        assert_eq!(row.value("case"), Some(Value::Integer(i128::from(r.case))));
        assert_eq!(row.value("consensus"), Some(Value::Bool(r.consensus)));
        assert_eq!(row.value("total_defender_utility"), r.total_defender_utility.map(Value::Float));
        assert_eq!(row.value("utility_to_2"), Some(Value::Float(r.to_steps[0].utility)));
        assert_eq!(row.number("nodes"), Value::Integer(i128::from(r.nodes)).number());
        assert_eq!(row.text("no_such_column"), None);
    }

    let mut aggregate = Vec::new();
    results::write_aggregate_csv(&mut aggregate, &manifest, &records).unwrap();
    let (header, rows) = csv_rows(&aggregate);
    let columns = manifest.aggregate_columns();
    assert_eq!(header, names(&columns));
    let read = ResultTable::read_aggregate(aggregate.as_slice(), "aggregate.csv").unwrap();
    assert_eq!(read.columns(), columns);
    assert_eq!(read.point_columns(), &manifest.cases_columns()[3..7]);
    assert_eq!(read.len(), sweep.points.len());
    for (row, text) in read.rows().zip(&rows) {
        assert_eq!(row.text("model.attacker_ties"), Some(text[1].as_str()));
        assert_eq!(row.value("cases"), Some(Value::Integer(2)));
        let mean = row.value("consensus_mean").unwrap();
        assert_eq!(mean.column_type(), Float);
    }

    let mut timings = Vec::new();
    results::write_timings_csv(&mut timings, &records).unwrap();
    assert_eq!(csv_rows(&timings).0, names(&sw::TIMINGS));
}

#[test]
fn result_files_of_other_layouts_are_refused() {
    let columns = |e: TableError| match e {
        TableError::Columns { path, message } => format!("{path}: {message}"),
        TableError::Csv(e) => panic!("{e}"),
    };
    let e = ResultTable::read_aggregate("point,game.a\n0,1\n".as_bytes(), "dir/aggregate.csv").unwrap_err();
    assert_eq!(columns(e), "dir/aggregate.csv: no `cases` column");
    let e = ResultTable::read_aggregate("cases,point\n1,0\n".as_bytes(), "a.csv").unwrap_err();
    assert!(columns(e).contains("after"));
    let e = ResultTable::read_aggregate("point,cases\n0,1,2\n".as_bytes(), "a.csv").unwrap_err();
    assert!(matches!(e, TableError::Csv(_)), "{e}");
    let e = ResultTable::read_cases("case,state\n".as_bytes(), "c.csv").unwrap_err();
    assert_eq!(columns(e), "c.csv: the columns do not start with case,point,state");
    let e = ResultTable::read_cases("case,point,state,game.a\n".as_bytes(), "c.csv").unwrap_err();
    assert_eq!(columns(e), "c.csv: no `total_applied_utility` column");
    // Columns rhgame does not write are text; a file without `point` has axes from the start.
    let read = ResultTable::read_aggregate("game.a,cases,notes\n0.5,2,hi\n".as_bytes(), "a.csv").unwrap();
    assert_eq!(names(read.point_columns()), ["game.a"]);
    assert_eq!(read.row(0).value("notes"), Some(Value::Text("hi".to_string())));
    assert_eq!(read.row(0).value("game.a"), Some(Value::Float(0.5)));
    assert_eq!(read.row(0).number("notes"), None);
}

/// The README's lists of columns (`k,strong,...`) are those described here.
#[test]
fn the_readme_lists_the_described_columns() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md")).unwrap();
    let listed = |columns: &str| {
        let quoted = format!("`{columns}`");
        assert!(readme.contains(&quoted), "README.md does not list {quoted}");
    };
    listed(&names(&run::STEPS).join(","));
    listed(&run::DEFENDER_UTILITY.name);
    listed(&run::belief_column(crate::game::Player::Attacker, "NAME").name);
    listed(&run::belief_column(crate::game::Player::Defender, "NAME").name);
    let trajectory = names(&run::trajectory_columns(1)).join(",");
    listed(&format!("{trajectory},...,xn"));
    let results = names(&sw::RESULTS).join(",");
    listed(&format!("{},<axis keys>,<derived keys>,{results}", names(&sw::CASE_COLUMNS).join(",")));
    listed(&sw::DEFENDER_TOTAL.name);
    for column in sw::step_totals(1, true) {
        listed(&column.name.replace("_to_1", "_to_k"));
    }
    listed(&format!("{},<axis keys>,<derived keys>,{}", sw::AGGREGATE_POINT.name, sw::AGGREGATE_CASES.name));
    let statistics: Vec<String> = sw::STATISTICS.iter().map(|(s, _)| format!("`_{s}`")).collect();
    assert!(readme.contains(&statistics[1..].join(", ")), "README.md does not list {statistics:?}");
    assert!(readme.contains("`<column>_mean`"));
    listed(&names(&sw::TIMINGS).join(","));
}
