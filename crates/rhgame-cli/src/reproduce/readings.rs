//! The readings of the paper's open choices (docs/MODEL.md, "Model
//! variants") that the `gap`, `horizon` and `period` experiments are run
//! under, the user's own reading (`--reading KEY=VALUE`), and how a reading
//! is laid over a sweep file.
//!
//! A reading is a set of scenario keys with fixed values. It is laid over a
//! sweep by replacing the sweep's axis or derived key of the same name (if
//! any) by a one-value axis, so that the reading wins over what the sweep
//! file says and every grid point is checked by the scenario checker as
//! usual. The built-in readings are the product of the two choices that
//! decide how much energy a player has and when it spends it: when a
//! step's supply arrives (`model.supply`) and whether the attacker spends
//! its energy at the last step of a game (`model.attacker_ties`). The
//! paper's "beta_strong = 2 beta = 1" (Sec. 8.2) is the third choice; the
//! horizon and period sweep files carry it as their `attacker.beta_strong`
//! axis.

use std::fmt::Write as _;

use anyhow::Result;
use rhgame::input::in_file_order;
use rhgame::sweep::column_value;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::input::InputError;

/// One reading: keys and values laid over every grid point.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Reading {
    /// "defaults", or the keys and values: "model.supply = before_step".
    pub(crate) label: String,
    /// What file names of its figures end with ("" for the defaults).
    pub(crate) tag: String,
    /// The keys set, in order.
    pub(crate) values: Vec<(String, toml::Value)>,
    /// Given on the command line (`--reading`).
    pub(crate) given: bool,
}

/// The built-in readings: their tag and the keys they set.
const BUILT_IN: [(&str, &[(&str, &str)]); 4] = [
    ("", &[]),
    ("before-step", &[("model.supply", "before_step")]),
    ("spend-at-end", &[("model.attacker_ties", "spend_at_end")]),
    ("before-step-spend-at-end", &[("model.supply", "before_step"), ("model.attacker_ties", "spend_at_end")]),
];

/// The tag of the reading given with `--reading`.
const GIVEN_TAG: &str = "given";

impl Reading {
    fn new(tag: &str, values: Vec<(String, toml::Value)>, given: bool) -> Self {
        let label = if values.is_empty() {
            "defaults".to_string()
        } else {
            values.iter().map(|(k, v)| format!("{k} = {}", column_value(v))).collect::<Vec<_>>().join(", ")
        };
        Reading { label, tag: tag.to_string(), values, given }
    }

    /// True for the reading of docs/MODEL.md (no key set).
    pub(crate) fn is_default(&self) -> bool {
        self.values.is_empty()
    }

    /// `stem` with the reading's tag: `stem` for the defaults, else
    /// `stem-TAG`.
    pub(crate) fn file(&self, stem: &str) -> String {
        if self.tag.is_empty() { stem.to_string() } else { format!("{stem}-{}", self.tag) }
    }
}

/// The built-in readings in order (the defaults first), then the one of
/// `given` (`KEY=VALUE` arguments), if any.
///
/// # Errors
/// [`InputError`] for an argument that is not `KEY=VALUE` with a scenario
/// key, or a key given twice.
pub(crate) fn readings(given: &[String]) -> Result<Vec<Reading>, InputError> {
    let mut out: Vec<Reading> = BUILT_IN
        .iter()
        .map(|(tag, values)| {
            let values = values.iter().map(|(k, v)| ((*k).to_string(), toml::Value::String((*v).to_string())));
            Reading::new(tag, values.collect(), false)
        })
        .collect();
    if !given.is_empty() {
        let mut values: Vec<(String, toml::Value)> = Vec::with_capacity(given.len());
        for arg in given {
            let (key, value) = parse_pair(arg)?;
            if values.iter().any(|(k, _)| *k == key) {
                return Err(InputError(format!("--reading {arg}: `{key}` is given twice; give each key once")));
            }
            values.push((key, value));
        }
        out.push(Reading::new(GIVEN_TAG, values, true));
    }
    Ok(out)
}

/// `KEY=VALUE`: a scenario key (`model.supply`) and a TOML value; a value
/// that is not TOML (`before_step`) is a string.
fn parse_pair(arg: &str) -> Result<(String, toml::Value), InputError> {
    let fail = |why: String| InputError(format!("--reading {arg}: {why}"));
    let Some((key, value)) = arg.split_once('=') else {
        return Err(fail(
            "expected KEY=VALUE with a scenario key, such as model.supply=before_step or attacker.beta=0.5".to_string(),
        ));
    };
    let (key, value) = (key.trim(), value.trim());
    rhgame::scenario::check_key(key).map_err(fail)?;
    if value.is_empty() {
        return Err(fail(format!("no value for `{key}`; give KEY=VALUE")));
    }
    let parsed = toml::from_str::<toml::Table>(&format!("value = {value}")).ok().and_then(|mut t| t.remove("value"));
    Ok((key.to_string(), parsed.unwrap_or_else(|| toml::Value::String(value.to_string()))))
}

/// The sweep text `text` with `reading` laid over it: each of its keys
/// replaces the axis or derived key of that name by a one-value axis (after
/// the sweep's own axes, so that the order of the grid points stays). The
/// text is written anew from the file's own value texts, in file order.
/// Text that is not TOML is returned as it is, for the sweep reader to word
/// the error.
pub(crate) fn lay_over(text: &str, reading: &Reading) -> String {
    if reading.values.is_empty() {
        return text.to_string();
    }
    let Ok(doc) = DeTable::parse(text) else {
        return text.to_string();
    };
    let set = |key: &str| reading.values.iter().any(|(k, _)| k == key);
    let (mut top, mut axes, mut states, mut derive) = (String::new(), String::new(), String::new(), String::new());
    for (name, _, value) in in_file_order(doc.get_ref()) {
        match (name, value.get_ref()) {
            ("axes", DeValue::Table(t)) => {
                for (key, v) in flatten(text, "", t) {
                    if !set(&key) {
                        let _ = writeln!(axes, "{} = {v}", quoted(&key));
                    }
                }
            }
            ("derive", DeValue::Table(t)) => {
                for (key, v) in flatten(text, "", t) {
                    if !set(&key) {
                        let _ = writeln!(derive, "{} = {v}", quoted(&key));
                    }
                }
            }
            ("initial_states", DeValue::Table(t)) => {
                for (key, v) in flatten(text, "", t) {
                    let _ = writeln!(states, "{} = {v}", quoted(&key));
                }
            }
            // `base` and anything the sweep reader will refuse, as written.
            _ => {
                let _ = writeln!(top, "{} = {}", quoted(name), source(text, value));
            }
        }
    }
    for (key, value) in &reading.values {
        let _ = writeln!(axes, "{} = [{value}]", quoted(key));
    }
    let mut out = top;
    for (section, body) in [("axes", axes), ("initial_states", states), ("derive", derive)] {
        if !body.is_empty() {
            let _ = write!(out, "\n[{section}]\n{body}");
        }
    }
    out
}

/// The entries of a table as dotted keys and value texts, nested tables
/// flattened (a table with the range keys `from`, `to`, `step` is a value,
/// written inline).
fn flatten(text: &str, prefix: &str, table: &DeTable<'_>) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (name, _, value) in in_file_order(table) {
        let key = if prefix.is_empty() { name.to_string() } else { format!("{prefix}.{name}") };
        match value.get_ref() {
            DeValue::Table(inner) if inner.keys().any(|k| RANGE_KEYS.contains(&k.get_ref().as_ref())) => {
                let parts: Vec<String> =
                    flatten(text, "", inner).into_iter().map(|(k, v)| format!("{} = {v}", quoted(&k))).collect();
                out.push((key, format!("{{ {} }}", parts.join(", "))));
            }
            DeValue::Table(inner) => out.extend(flatten(text, &key, inner)),
            _ => out.push((key, source(text, value))),
        }
    }
    out
}

/// The keys of a range axis.
const RANGE_KEYS: [&str; 3] = ["from", "to", "step"];

/// The text of a value as the file writes it.
fn source(text: &str, value: &Spanned<DeValue<'_>>) -> String {
    text.get(value.span()).unwrap_or_default().trim().to_string()
}

/// A key as a quoted TOML key.
fn quoted(key: &str) -> String {
    toml::Value::String(key.to_string()).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_readings_are_the_product_of_supply_and_attacker_ties() {
        let r = readings(&[]).unwrap();
        let labels: Vec<&str> = r.iter().map(|r| r.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "defaults",
                "model.supply = before_step",
                "model.attacker_ties = spend_at_end",
                "model.supply = before_step, model.attacker_ties = spend_at_end"
            ]
        );
        assert!(r[0].is_default() && !r[1].is_default());
        assert_eq!(r[0].file("utility-bs1"), "utility-bs1");
        assert_eq!(r[2].file("utility-bs1"), "utility-bs1-spend-at-end");
    }

    #[test]
    fn a_given_reading_is_one_more_reading_of_all_its_pairs() {
        let r = readings(&["model.defender_ties=spend".to_string(), "attacker.beta = 0.25".to_string()]).unwrap();
        assert_eq!(r.len(), 5);
        let given = &r[4];
        assert!(given.given);
        assert_eq!(given.label, "model.defender_ties = spend, attacker.beta = 0.25");
        assert_eq!(given.values[1].1, toml::Value::Float(0.25));
        assert_eq!(given.file("x"), "x-given");
    }

    #[test]
    fn bad_pairs_are_refused_with_the_scenario_checkers_words() {
        let err = |arg: &str| readings(&[arg.to_string()]).unwrap_err().0;
        assert!(err("supply").contains("expected KEY=VALUE"), "{}", err("supply"));
        let e = err("supply=before_step");
        assert!(e.contains("did you mean `model.supply`?"), "{e}");
        let e = err("model.suply=before_step");
        assert!(e.contains("unknown key `model.suply`; did you mean `model.supply`?"), "{e}");
        assert!(err("model.supply=").contains("no value"));
        let e = readings(&["game.a=1".to_string(), "game.a=2".to_string()]).unwrap_err().0;
        assert!(e.contains("given twice"), "{e}");
    }

    #[test]
    fn values_are_toml_or_else_strings() {
        let value = |arg: &str| parse_pair(arg).unwrap().1;
        assert_eq!(value("model.supply=before_step"), toml::Value::String("before_step".into()));
        assert_eq!(value("model.supply=\"before_step\""), toml::Value::String("before_step".into()));
        assert_eq!(value("game.horizon=2"), toml::Value::Integer(2));
        assert_eq!(value("model.tie_tolerance=1e-6"), toml::Value::Float(1e-6));
    }

    #[test]
    fn a_reading_replaces_the_axis_or_derived_key_it_sets_and_keeps_the_order() {
        let text = "base = \"h.toml\"\n[axes]\n\"graph.kind\" = [\"path\", \"complete\"]  # a comment\n\
                    \"attacker.beta_strong\" = [1.0, 2.0]\n\"game.a\" = { from = 0.0, to = 1.0, step = 0.05 }\n\
                    [initial_states]\ncount = 10\nlow = -1.0\nhigh = 1.0\nseed = 1\n\
                    [derive]\n\"attacker.beta\" = \"attacker.beta_strong / 2\"\n";
        let reading = |pairs: &[&str]| {
            let r = readings(&pairs.iter().map(ToString::to_string).collect::<Vec<_>>()).unwrap();
            r.last().unwrap().clone()
        };
        assert_eq!(
            lay_over(text, &reading(&["attacker.beta=0.25", "model.supply=before_step"])),
            "\"base\" = \"h.toml\"\n\n[axes]\n\"graph.kind\" = [\"path\", \"complete\"]\n\
             \"attacker.beta_strong\" = [1.0, 2.0]\n\"game.a\" = { \"from\" = 0.0, \"to\" = 1.0, \"step\" = 0.05 }\n\
             \"attacker.beta\" = [0.25]\n\"model.supply\" = [\"before_step\"]\n\n\
             [initial_states]\n\"count\" = 10\n\"low\" = -1.0\n\"high\" = 1.0\n\"seed\" = 1\n"
        );
        let laid = lay_over(text, &reading(&["attacker.beta_strong=2.0"]));
        assert!(laid.contains("\"attacker.beta_strong\" = [2.0]\n"), "{laid}");
        assert!(!laid.contains("[1.0, 2.0]"), "{laid}");
        assert!(laid.contains("[derive]\n\"attacker.beta\" = \"attacker.beta_strong / 2\""), "the tie stays: {laid}");
        // Nested axes are flattened, and the one set goes.
        let nested = "base = \"h.toml\"\n[axes.game]\nhorizon = [1, 2]\na = [0.5]\n";
        assert_eq!(
            lay_over(nested, &reading(&["game.horizon=3"])),
            "\"base\" = \"h.toml\"\n\n[axes]\n\"game.a\" = [0.5]\n\"game.horizon\" = [3]\n"
        );
        // The defaults leave the text alone; text that is not TOML too.
        assert_eq!(lay_over(text, &readings(&[]).unwrap()[0]), text);
        assert_eq!(lay_over("not = [toml", &reading(&["game.a=1"])), "not = [toml");
    }
}
