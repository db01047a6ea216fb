//! The readings of the paper's open choices (docs/MODEL.md, "Model
//! variants") that the `gap`, `horizon` and `period` experiments are run
//! under, the user's own reading (`--reading KEY=VALUE`), and how a reading
//! is laid over a sweep.
//!
//! A reading is a set of scenario keys with fixed values. It is laid over a
//! sweep file's parsed table by replacing the sweep's axis or derived key
//! of the same name (if any) by a one-value axis, so that the reading wins over what the sweep
//! file says and every grid point is checked by the scenario checker as
//! usual. The built-in readings are the product of the two choices that
//! decide how much energy a player has and when it spends it: when a
//! step's supply arrives (`model.supply`) and whether the attacker spends
//! its energy at the last step of a game (`model.attacker_ties`). The
//! paper's "beta_strong = 2 beta = 1" (Sec. 8.2) is the third choice; the
//! horizon and period sweep files carry it as their `attacker.beta_strong`
//! axis.

use std::borrow::Cow;

use rhgame::sweep::column_value;
use rhgame::{Sweep, SweepError};
use toml::Spanned;
use toml::de::{DeArray, DeTable, DeValue};

use crate::LabError;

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

/// The reading under which `period` reproduces the paper's Table tab3
/// number by number, found by calibration against the table: the
/// attacker spends at the end of each game (`model.attacker_ties =
/// spend_at_end`), "beta_strong = 2 beta = 1" is beta_strong = 2, beta = 1,
/// the defender's recharge rate (not given by the paper) is rho_D = 1, and
/// kappa_A = 7.1 where the paper gives 7: with 7 the attacker makes one
/// strong attack fewer by k = 19 than the table counts. `period` runs it
/// beside the built-in readings.
const TAB3: (&str, &str, &[(&str, &str)]) = (
    "tab3",
    "tab3 calibration",
    &[
        ("attacker.kappa", "7.1"),
        ("defender.rho", "1.0"),
        ("model.attacker_ties", "\"spend_at_end\""),
        ("attacker.beta_strong", "2.0"),
    ],
);

impl Reading {
    fn new(tag: &str, values: Vec<(String, toml::Value)>, given: bool) -> Self {
        let label = if values.is_empty() {
            "defaults".to_string()
        } else {
            values.iter().map(|(k, v)| format!("{k} = {}", column_value(v))).collect::<Vec<_>>().join(", ")
        };
        Reading { label, tag: tag.to_string(), values, given }
    }

    /// The reading under which `period` reproduces Table tab3, labelled
    /// by its name and keys.
    pub(crate) fn tab3() -> Self {
        let (tag, name, pairs) = TAB3;
        let values: Vec<(String, toml::Value)> = pairs
            .iter()
            .map(|(k, v)| {
                let value = toml::from_str::<toml::Table>(&format!("v = {v}")).ok().and_then(|mut t| t.remove("v"));
                ((*k).to_string(), value.unwrap_or_else(|| toml::Value::String((*v).to_string())))
            })
            .collect();
        let mut reading = Reading::new(tag, values, false);
        reading.label = format!("{name} ({})", reading.label);
        reading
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
/// [`LabError::Input`] for an argument that is not `KEY=VALUE` with a scenario
/// key, or a key given twice.
pub(crate) fn readings(given: &[String]) -> Result<Vec<Reading>, LabError> {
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
                return Err(LabError::Input(format!("--reading {arg}: `{key}` is given twice; give each key once")));
            }
            values.push((key, value));
        }
        out.push(Reading::new(GIVEN_TAG, values, true));
    }
    Ok(out)
}

/// `KEY=VALUE`: a scenario key (`model.supply`) and a TOML value; a value
/// that is not TOML (`before_step`) is a string.
fn parse_pair(arg: &str) -> Result<(String, toml::Value), LabError> {
    let fail = |why: String| LabError::Input(format!("--reading {arg}: {why}"));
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

/// The sweep of file `file` (text `text`, its base read by `read_base`)
/// with `reading` laid over its parsed table ([`lay_over`]). Text that is
/// not TOML goes to the sweep reader as it is, which words the error.
///
/// # Errors
/// The sweep reader's, as for the file without the reading; line numbers
/// count in `text` (a value of the reading is placed at the line of the
/// file's `[axes]`).
pub(crate) fn sweep_under<F>(text: &str, file: &str, reading: &Reading, read_base: F) -> Result<Sweep, SweepError>
where
    F: FnOnce(&str) -> (String, std::io::Result<String>),
{
    let values: Vec<String> = reading.values.iter().map(|(_, v)| v.to_string()).collect();
    let Ok(mut doc) = DeTable::parse(text) else {
        return Sweep::from_toml_str_with_base(text, file, read_base);
    };
    lay_over(doc.get_mut(), text.len(), reading, &values);
    Sweep::from_table(doc.get_ref(), text, file, read_base)
}

/// Lays `reading` over the table of a sweep file whose text is `end` bytes
/// long: each of its keys replaces the axis or derived key of that name
/// (if any, nested tables such as `[axes.game]` included) by a one-value
/// axis, after the sweep's own axes so that the order of the grid points
/// stays. `values` are the reading's values as TOML text. An `axes` that
/// is not a table is left for the sweep reader to refuse.
fn lay_over<'i>(doc: &mut DeTable<'i>, end: usize, reading: &Reading, values: &'i [String]) {
    let set = |key: &str| reading.values.iter().any(|(k, _)| k == key);
    if let Some(DeValue::Table(derive)) = doc.get_mut(&name(0..0, "derive")).map(Spanned::get_mut) {
        remove_set(derive, "", &set);
    }
    let axes_key = name(end..end, "axes");
    let header = doc.get_key_value(&axes_key).map_or(end..end, |(k, _)| k.span());
    let axes = doc.entry(axes_key).or_insert_with(|| Spanned::new(end..end, DeValue::Table(DeTable::new())));
    let DeValue::Table(axes) = axes.get_mut() else {
        return;
    };
    remove_set(axes, "", &set);
    for (i, ((key, _), text)) in reading.values.iter().zip(values).enumerate() {
        let Ok(value) = DeValue::parse(text) else {
            continue;
        };
        let mut one = DeArray::new();
        one.push(Spanned::new(header.clone(), value.into_inner()));
        // Keys after every key of the file, in the reading's order.
        axes.insert(name(end + i..end + i, key), Spanned::new(header.clone(), DeValue::Array(one)));
    }
}

/// A table key at `span`.
fn name<'i>(span: std::ops::Range<usize>, key: &str) -> Spanned<Cow<'i, str>> {
    Spanned::new(span, Cow::Owned(key.to_string()))
}

/// Removes from `table` (keys below `prefix`) every entry whose dotted key
/// is `set`; nested tables are searched, a table with the range keys
/// `from`, `to`, `step` is a value.
fn remove_set(table: &mut DeTable<'_>, prefix: &str, set: &dyn Fn(&str) -> bool) {
    let mut gone = Vec::new();
    for (name, value) in table.iter_mut() {
        let key = if prefix.is_empty() { name.get_ref().to_string() } else { format!("{prefix}.{}", name.get_ref()) };
        match value.get_mut() {
            DeValue::Table(inner) if !inner.keys().any(|k| RANGE_KEYS.contains(&k.get_ref().as_ref())) => {
                remove_set(inner, &key, set);
            }
            _ if set(&key) => gone.push(name.clone()),
            _ => {}
        }
    }
    for name in gone {
        table.remove(&name);
    }
}

/// The keys of a range axis.
const RANGE_KEYS: [&str; 3] = ["from", "to", "step"];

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
        let err = |arg: &str| readings(&[arg.to_string()]).unwrap_err().to_string();
        assert!(err("supply").contains("expected KEY=VALUE"), "{}", err("supply"));
        let e = err("supply=before_step");
        assert!(e.contains("did you mean `model.supply`?"), "{e}");
        let e = err("model.suply=before_step");
        assert!(e.contains("unknown key `model.suply`; did you mean `model.supply`?"), "{e}");
        assert!(err("model.supply=").contains("no value"));
        let e = readings(&["game.a=1".to_string(), "game.a=2".to_string()]).unwrap_err().to_string();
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

    /// The sweep of `text` (base: the built-in horizon.toml) under the
    /// reading of `pairs`.
    fn laid(text: &str, pairs: &[&str]) -> Result<Sweep, SweepError> {
        let all = readings(&pairs.iter().map(ToString::to_string).collect::<Vec<_>>()).unwrap();
        sweep_under(text, "s.toml", all.last().unwrap(), |_| {
            ("horizon.toml".to_string(), Ok(include_str!("../../../../examples/paper/horizon.toml").to_string()))
        })
    }

    fn axes(sweep: &Sweep) -> Vec<(String, Vec<String>)> {
        sweep.axes.iter().map(|a| (a.key.clone(), a.values.iter().map(column_value).collect())).collect()
    }

    #[test]
    fn a_reading_replaces_the_axis_or_derived_key_it_sets_and_keeps_the_order() {
        let text = "base = \"horizon.toml\"\n[axes]\n\"graph.kind\" = [\"path\", \"complete\"]  # a comment\n\
                    \"attacker.beta_strong\" = [1.0, 2.0]\n\"game.a\" = { from = 0.5, to = 0.6, step = 0.05 }\n\
                    [initial_states]\ncount = 10\nlow = -1.0\nhigh = 1.0\nseed = 1\n\
                    [derive]\n\"attacker.beta\" = \"attacker.beta_strong / 2\"\n";
        let strings = |v: &[&str]| v.iter().map(ToString::to_string).collect::<Vec<_>>();
        let sweep = laid(text, &["attacker.beta=0.25", "model.supply=before_step"]).unwrap();
        assert_eq!(
            axes(&sweep),
            [
                ("graph.kind".to_string(), strings(&["path", "complete"])),
                ("attacker.beta_strong".to_string(), strings(&["1", "2"])),
                ("game.a".to_string(), strings(&["0.5", "0.55", "0.6"])),
                ("attacker.beta".to_string(), strings(&["0.25"])),
                ("model.supply".to_string(), strings(&["before_step"])),
            ]
        );
        assert!(sweep.derived.is_empty(), "the derived key set goes");
        assert_eq!(sweep.states.count(), 10);
        let sweep = laid(text, &["attacker.beta_strong=2.0"]).unwrap();
        let keys: Vec<String> = axes(&sweep).into_iter().map(|(k, _)| k).collect();
        assert_eq!(keys, ["graph.kind", "game.a", "attacker.beta_strong"]);
        assert_eq!(sweep.axes[2].values, [toml::Value::Float(2.0)]);
        assert_eq!(sweep.derived[0].key, "attacker.beta", "the tie stays");
        assert!(sweep.points.iter().all(|p| p.scenario.model.attacker.beta.to_string() == "1"));
        // Nested axes are searched, and the one set goes.
        let nested = "base = \"horizon.toml\"\n[axes.game]\nhorizon = [1, 2]\na = [0.5]\n";
        let sweep = laid(nested, &["game.horizon=3"]).unwrap();
        assert_eq!(
            axes(&sweep),
            [("game.a".to_string(), strings(&["0.5"])), ("game.horizon".to_string(), strings(&["3"]))]
        );
        // A sweep without axes gets them.
        let sweep = laid("base = \"horizon.toml\"\n", &["game.horizon=2"]).unwrap();
        assert_eq!(axes(&sweep), [("game.horizon".to_string(), strings(&["2"]))]);
    }

    #[test]
    fn errors_count_lines_in_the_file() {
        let text = "base = \"horizon.toml\"\n\n[axes]\n\"game.horizon\" = [1, 2]\n";
        let message = |e: SweepError| e.to_string();
        // A value of the reading that is no axis value: at the line of [axes].
        let e = message(laid(text, &["game.a={x=1}"]).unwrap_err());
        assert_eq!(
            e,
            "s.toml: value 1 of axis `game.a` must be a number, string, boolean or array, found a table (line 3)"
        );
        // The file's own entries keep their lines.
        let bad = "base = \"horizon.toml\"\n[axes]\n\"game.horizon\" = []\n";
        let e = message(laid(bad, &["game.a=0.5"]).unwrap_err());
        assert!(e.ends_with("axis `game.horizon` is empty; give at least one value (line 3)"), "{e}");
        // Text that is not TOML: the sweep reader's syntax error.
        let e = message(laid("base = [", &["game.a=0.5"]).unwrap_err());
        assert!(e.starts_with("s.toml: TOML syntax error at line 1"), "{e}");
    }
}
