//! The reference vectors: 30 scenarios whose `steps.csv` an independent
//! implementation of docs/MODEL.md wrote. Both solvers must reproduce every one:
//! edge sets, k, c and groups exactly, energies exactly, z and the
//! utilities within a relative 1e-6 (each column compared as its type in
//! [`rhgame::format::run::STEPS`] says).

use std::path::{Path, PathBuf};

use rhgame::format::{self, ColumnType};
use rhgame::{Energy, Scenario, SolverKind, report, rolling};

fn vector_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors")
}

fn cases() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(vector_dir())
        .expect("tests/vectors exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * 1f64.max(a.abs()).max(b.abs())
}

fn rows(text: &str) -> Vec<Vec<String>> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    r.records().map(|rec| rec.unwrap().iter().map(str::to_string).collect()).collect()
}

fn check(case: &Path, kind: SolverKind) -> Result<(), String> {
    let mut scenario = Scenario::load(case).map_err(|e| e.to_string())?;
    scenario.solver = kind;
    let run = rolling::simulate(&scenario, kind.build().as_ref(), &mut []).map_err(|e| e.to_string())?;
    let mut ours = Vec::new();
    report::write_steps_csv(&mut ours, &scenario, &run).unwrap();
    let ours = rows(&String::from_utf8(ours).unwrap());
    let expected = rows(&std::fs::read_to_string(case.with_extension("steps.csv")).unwrap());
    if ours.len() != expected.len() {
        return Err(format!("{} rows, expected {}", ours.len(), expected.len()));
    }
    for (k, (o, e)) in ours.iter().zip(&expected).enumerate() {
        for (col, column) in format::run::STEPS.iter().enumerate() {
            let (a, b, name) = (&o[col], &e[col], &column.name);
            let ok = match column.ty {
                ColumnType::Integer | ColumnType::EdgeSet | ColumnType::Bool | ColumnType::Text => a == b,
                ColumnType::Decimal => Energy::parse_decimal(a) == Energy::parse_decimal(b),
                // z and the utilities.
                ColumnType::Float => close(a.parse().unwrap(), b.parse().unwrap(), 1e-6),
            };
            if !ok {
                return Err(format!("step {k}, column {name}: ours {a:?}, expected {b:?}\n ours: {o:?}\n want: {e:?}"));
            }
        }
    }
    Ok(())
}

fn check_all(kind: SolverKind) {
    let cases = cases();
    assert_eq!(cases.len(), 30, "all 30 reference vectors are present");
    let failures: Vec<String> =
        cases.iter().filter_map(|c| check(c, kind).err().map(|e| format!("{}: {e}", c.display()))).collect();
    assert!(failures.is_empty(), "{} of 30 vectors differ with {kind}:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn brute_reproduces_every_reference_vector() {
    check_all(SolverKind::Brute);
}

#[test]
fn exact_reproduces_every_reference_vector() {
    check_all(SolverKind::Exact);
}
