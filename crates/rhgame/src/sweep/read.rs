//! Reading a sweep file (TOML) into a checked [`Sweep`]: its keys, axes
//! (lists and exact ranges), derived keys, initial states and report steps,
//! then every grid point built from the base scenario and validated, with
//! messages naming the file, the key and the line.

use std::fmt::Write as _;
use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::exact::{Expr, Ratio};
use super::rng;
use super::types::{Axis, Derived, InitialStates, Point, Sweep, SweepError, column_value, describe};
use crate::input::{self, a_type, in_file_order};
use crate::scenario::{self, Origin, Scenario};
use crate::text;

/// The most grid points a sweep may have.
pub const MAX_POINTS: usize = 1_000_000;
/// The most cases a sweep may have (grid points times initial states).
pub const MAX_CASES: u64 = 100_000_000;
/// The most values one range axis may have.
pub const MAX_AXIS_VALUES: usize = 1_000_000;
/// More agents than a valid scenario has: caps the state drawn to validate
/// a grid point, so that an absurd `graph.n` allocates nothing before the
/// scenario checker refuses it.
const MAX_DRAWN_AGENTS: usize = crate::graph::MAX_EDGES + 2;

impl Sweep {
    /// Reads and checks a sweep file and its base scenario.
    ///
    /// # Errors
    /// [`SweepError::Definition`] naming the file, the key and the problem,
    /// for the first problem found (grid points in order).
    pub fn load(path: &Path) -> Result<Self, SweepError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| SweepError::Definition {
            file: file.clone(),
            key: None,
            message: format!("cannot read sweep file: {}", input::io_reason(&e)),
        })?;
        let dir = path.parent().unwrap_or(Path::new(""));
        Self::from_toml_str(&text, &file, dir)
    }

    /// Checks sweep text; `file` names it in messages and `dir` is the
    /// directory its `base` is relative to.
    ///
    /// # Errors
    /// As [`Sweep::load`].
    pub fn from_toml_str(text: &str, file: &str, dir: &Path) -> Result<Self, SweepError> {
        Self::from_toml_str_with_base(text, file, |base| {
            let path = dir.join(base);
            (path.display().to_string(), std::fs::read_to_string(&path))
        })
    }

    /// Checks sweep text whose base scenario comes from `read_base` instead
    /// of a directory (a copy held in memory, say): given the sweep's `base`
    /// value, it returns the name the base goes by in messages and results,
    /// and the base's text or why it cannot be read.
    ///
    /// # Errors
    /// As [`Sweep::load`].
    pub fn from_toml_str_with_base<F>(text: &str, file: &str, read_base: F) -> Result<Self, SweepError>
    where
        F: FnOnce(&str) -> (String, std::io::Result<String>),
    {
        Reader { text, file }.read(read_base)
    }

    /// Checks a sweep file already parsed: `table` is the file's table as
    /// [`DeTable::parse`] gives it, perhaps with keys set or removed since
    /// (entries are taken in the order of their key spans), and `text` the
    /// text its spans point into, which the line numbers of messages count
    /// in. `file` and `read_base` are as for
    /// [`Sweep::from_toml_str_with_base`].
    ///
    /// # Errors
    /// As [`Sweep::load`].
    pub fn from_table<F>(table: &DeTable<'_>, text: &str, file: &str, read_base: F) -> Result<Self, SweepError>
    where
        F: FnOnce(&str) -> (String, std::io::Result<String>),
    {
        Reader { text, file }.read_table(table, read_base)
    }
}

type Value<'i> = Spanned<DeValue<'i>>;

/// Top-level keys of a sweep file, for messages.
const TOP_KEYS: [&str; 5] = ["base", "axes", "initial_states", "derive", "report_steps"];
const RANGE_KEYS: [&str; 3] = ["from", "to", "step"];
const STATE_KEYS: [&str; 4] = ["count", "low", "high", "seed"];

/// Entries of `[axes]` or `[derive]`, flattening nested tables
/// (`[axes.game] a = [...]`) into dotted keys; a table with range keys is
/// a value.
fn flatten<'t, 'i>(prefix: &str, table: &'t DeTable<'i>, out: &mut Vec<(String, Range<usize>, &'t Value<'i>)>) {
    for (name, span, value) in in_file_order(table) {
        let key = if prefix.is_empty() { name.to_string() } else { format!("{prefix}.{name}") };
        match value.get_ref() {
            DeValue::Table(inner) if !inner.keys().any(|k| RANGE_KEYS.contains(&k.get_ref().as_ref())) => {
                flatten(&key, inner, out);
            }
            _ => out.push((key, span, value)),
        }
    }
}

/// A number's exact value and whether it was written as an integer.
fn exact_number(v: &DeValue<'_>) -> Option<(Ratio, bool)> {
    match v {
        DeValue::Integer(i) => {
            let parsed = i128::from_str_radix(&i.as_str().replace('_', ""), i.radix()).ok()?;
            Some((Ratio::int(parsed), true))
        }
        DeValue::Float(f) => Ratio::parse(f.as_str()).map(|r| (r, false)),
        _ => None,
    }
}

/// A TOML value as `toml::Value` (datetimes and tables are refused by the
/// caller).
fn to_value(v: &DeValue<'_>) -> Option<toml::Value> {
    Some(match v {
        DeValue::String(s) => toml::Value::String(s.to_string()),
        DeValue::Integer(i) => toml::Value::Integer(i64::from_str_radix(&i.as_str().replace('_', ""), i.radix()).ok()?),
        DeValue::Float(f) => toml::Value::Float(f.as_str().replace('_', "").parse().ok()?),
        DeValue::Boolean(b) => toml::Value::Boolean(*b),
        DeValue::Array(items) => {
            toml::Value::Array(items.iter().map(|item| to_value(item.get_ref())).collect::<Option<Vec<_>>>()?)
        }
        DeValue::Datetime(_) | DeValue::Table(_) => return None,
    })
}

/// A warning for every axis value given more than once: its grid points
/// repeat the same cases.
fn repeated_values(axes: &[Axis]) -> Vec<String> {
    let mut out = Vec::new();
    for axis in axes {
        // Each written value with the 1-based places it appears at, in the
        // order of first appearance; linear in the axis's length.
        let mut places: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
        let mut seen: Vec<(String, Vec<usize>)> = Vec::new();
        for (i, value) in axis.values.iter().map(column_value).enumerate() {
            if let Some(&slot) = places.get(&value) {
                seen[slot].1.push(i + 1);
            } else {
                places.insert(value.clone(), seen.len());
                seen.push((value, vec![i + 1]));
            }
        }
        for (value, at) in seen.into_iter().filter(|(_, at)| at.len() > 1) {
            let at: Vec<String> = at.iter().map(ToString::to_string).collect();
            out.push(format!(
                "axis `{}` has the value {value} {} times (values {}); its grid points repeat the same cases",
                axis.key,
                at.len(),
                at.join(", ")
            ));
        }
    }
    out
}

/// FNV-1a, 64 bits: a hash that is the same on every platform and release.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// What every grid point is built from.
struct Parts<'a> {
    base: &'a Origin,
    axes: &'a [Axis],
    derived: &'a [Derived],
    states: &'a InitialStates,
    /// The point columns: the axis keys then the derived keys.
    names: &'a [String],
}

struct Reader<'t> {
    text: &'t str,
    file: &'t str,
}

type Res<T> = Result<T, SweepError>;

impl Reader<'_> {
    fn line(&self, offset: usize) -> usize {
        input::line_col(self.text, offset).0
    }

    fn error(&self, key: Option<&str>, message: String) -> SweepError {
        SweepError::Definition { file: self.file.to_string(), key: key.map(str::to_string), message }
    }

    fn fail(&self, key: &str, span: &Range<usize>, message: &str) -> SweepError {
        self.error(Some(key), format!("{message} (line {})", self.line(span.start)))
    }

    fn table<'d, 'i>(&self, name: &str, span: &Range<usize>, value: &'d Value<'i>) -> Res<&'d DeTable<'i>> {
        match value.get_ref() {
            DeValue::Table(t) => Ok(t),
            other => Err(self.fail(
                name,
                span,
                &format!("`{name}` must be a table (a [{name}] section), found {}", a_type(other)),
            )),
        }
    }

    fn unknown(&self, key: &str, span: &Range<usize>, name: &str, known: &[&str], what: &str) -> SweepError {
        let hint = input::nearest(name, known.iter().copied()).map_or_else(
            || format!("; the keys of {what} are {}", known.join(", ")),
            |k| format!("; did you mean `{k}`?"),
        );
        self.fail(key, span, &format!("unknown key `{key}`{hint}"))
    }

    fn read(&self, read_base: impl FnOnce(&str) -> (String, std::io::Result<String>)) -> Res<Sweep> {
        let doc = DeTable::parse(self.text).map_err(|e| {
            let message = match e.span() {
                Some(span) => format!("TOML syntax error at line {}: {}", self.line(span.start), e.message()),
                None => format!("TOML syntax error: {}", e.message()),
            };
            self.error(None, message)
        })?;
        self.read_table(doc.get_ref(), read_base)
    }

    fn read_table(
        &self,
        doc: &DeTable<'_>,
        read_base: impl FnOnce(&str) -> (String, std::io::Result<String>),
    ) -> Res<Sweep> {
        let (mut base, mut axes, mut states, mut derived) = (None, Vec::new(), InitialStates::Base, Vec::new());
        let mut report_steps = Vec::new();
        for (name, span, value) in in_file_order(doc) {
            match name {
                "base" => match value.get_ref() {
                    DeValue::String(s) => base = Some(s.to_string()),
                    other => {
                        return Err(self.fail(
                            "base",
                            &span,
                            &format!("`base` must be a string, the base scenario file, found {}", a_type(other)),
                        ));
                    }
                },
                "axes" => axes = self.axes(self.table(name, &span, value)?)?,
                "initial_states" => states = self.states(self.table(name, &span, value)?, &span)?,
                "derive" => derived = self.derive(self.table(name, &span, value)?)?,
                "report_steps" => report_steps = self.report_steps(&span, value)?,
                other => return Err(self.unknown(other, &span, other, &TOP_KEYS, "a sweep file")),
            }
        }
        let Some(base) = base else {
            return Err(self.error(
                Some("base"),
                "missing key `base` (the base scenario file, relative to the sweep file's directory)".to_string(),
            ));
        };
        self.check_consistency(&axes, &derived, states)?;
        self.grid_size(&axes, states)?;
        let (base_file, base_text) = read_base(&base);
        let base_text = base_text.map_err(|e| {
            self.error(Some("base"), format!("cannot read base scenario {base_file}: {}", input::io_reason(&e)))
        })?;
        let Ok(base_table) = toml::from_str::<toml::Table>(&base_text) else {
            // Let the scenario checker word the syntax error, with its line.
            let message = match Scenario::from_toml_str(&base_text, &base_file) {
                Err(e) => format!("base scenario {e}"),
                Ok(_) => format!("base scenario {base_file} is not a TOML table"),
            };
            return Err(self.error(Some("base"), message));
        };
        let file_warnings = repeated_values(&axes);
        // Relative paths of the base (`graph.file`) resolve against the
        // directory of the name it goes by.
        let base = Origin::new(Arc::new(base_table), &base_file, Path::new(&base_file).parent());
        let mut sweep = self.expand(&base, axes, derived, states, &report_steps)?;
        sweep.file_warnings = file_warnings;
        Ok(sweep)
    }

    /// `report_steps = [9, 19]`: distinct whole numbers, steps counted from
    /// 0 (checked against each point's K once the points are known).
    fn report_steps(&self, span: &Range<usize>, value: &Value<'_>) -> Res<Vec<(usize, Range<usize>)>> {
        let DeValue::Array(items) = value.get_ref() else {
            return Err(self.fail(
                "report_steps",
                span,
                &format!(
                    "`report_steps` must be a list of steps such as [9, 19] (k counted from 0), found {}",
                    a_type(value.get_ref())
                ),
            ));
        };
        let mut out: Vec<(usize, Range<usize>)> = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let k = match exact_number(item.get_ref()) {
                Some((r, true)) if !r.is_negative() => usize::try_from(r.floor()).ok(),
                _ => None,
            };
            let Some(k) = k else {
                let found = match item.get_ref() {
                    DeValue::Integer(i) => i.as_str().to_string(),
                    DeValue::Float(f) => f.as_str().to_string(),
                    other => a_type(other).to_string(),
                };
                return Err(self.fail(
                    "report_steps",
                    &item.span(),
                    &format!("item {} of `report_steps` must be a step k, a whole number >= 0, found {found}", i + 1),
                ));
            };
            if let Some(first) = out.iter().position(|(seen, _)| *seen == k) {
                return Err(self.fail(
                    "report_steps",
                    &item.span(),
                    &format!(
                        "`report_steps` lists k = {k} twice (items {} and {}); give each step once",
                        first + 1,
                        i + 1
                    ),
                ));
            }
            out.push((k, item.span()));
        }
        Ok(out)
    }

    fn axes(&self, table: &DeTable<'_>) -> Res<Vec<Axis>> {
        let mut entries = Vec::new();
        flatten("", table, &mut entries);
        let mut axes: Vec<Axis> = Vec::new();
        for (key, span, value) in entries {
            let label = format!("axes.{key}");
            if let Err(message) = scenario::check_key(&key) {
                return Err(self.fail(&label, &span, &format!("axis `{key}` is not a scenario key: {message}")));
            }
            if axes.iter().any(|a| a.key == key) {
                return Err(self.fail(&label, &span, &format!("axis `{key}` is given twice")));
            }
            let values = match value.get_ref() {
                DeValue::Array(items) if items.is_empty() => {
                    return Err(self.fail(&label, &span, &format!("axis `{key}` is empty; give at least one value")));
                }
                DeValue::Array(items) => {
                    let mut values = Vec::with_capacity(items.len());
                    for (i, item) in items.iter().enumerate() {
                        let v = to_value(item.get_ref()).ok_or_else(|| {
                            self.fail(
                                &label,
                                &item.span(),
                                &format!(
                                    "value {} of axis `{key}` must be a number, string, boolean or array, found {}",
                                    i + 1,
                                    a_type(item.get_ref())
                                ),
                            )
                        })?;
                        values.push(v);
                    }
                    values
                }
                DeValue::Table(range) => self.range(&key, &label, &span, range)?,
                other => {
                    return Err(self.fail(
                        &label,
                        &span,
                        &format!(
                            "axis `{key}` must be a list of values such as [1, 2, 3] or a range such as \
                             {{ from = 0.0, to = 1.0, step = 0.05 }}, found {}",
                            a_type(other)
                        ),
                    ));
                }
            };
            axes.push(Axis { key, values });
        }
        Ok(axes)
    }

    /// `{ from, to, step }`: from, from + step, ... while within `to`.
    fn range(&self, key: &str, label: &str, span: &Range<usize>, table: &DeTable<'_>) -> Res<Vec<toml::Value>> {
        let mut parts: [Option<(Ratio, bool, String)>; 3] = [None, None, None];
        for (name, name_span, value) in in_file_order(table) {
            let Some(slot) = RANGE_KEYS.iter().position(|k| *k == name) else {
                return Err(self.unknown(&format!("{label}.{name}"), &name_span, name, &RANGE_KEYS, "a range"));
            };
            let (ratio, integer) = exact_number(value.get_ref()).ok_or_else(|| {
                self.fail(
                    label,
                    &value.span(),
                    &format!("`{name}` of axis `{key}` must be a finite number, found {}", a_type(value.get_ref())),
                )
            })?;
            let text = self.text.get(value.span()).unwrap_or("").trim().to_string();
            parts[slot] = Some((ratio, integer, text));
        }
        let [Some(from), Some(to), Some(step)] = parts else {
            let missing: Vec<&str> =
                RANGE_KEYS.iter().zip(&parts).filter(|(_, p)| p.is_none()).map(|(k, _)| *k).collect();
            return Err(self.fail(
                label,
                span,
                &format!("range axis `{key}` is missing {}; give from, to and step", missing.join(", ")),
            ));
        };
        if step.0.is_zero() {
            return Err(self.fail(
                label,
                span,
                &format!("range axis `{key}` has step = {}; the step must not be 0", step.2),
            ));
        }
        let distance =
            to.0.checked_sub(from.0)
                .ok_or_else(|| self.fail(label, span, &format!("range axis `{key}` is out of range")))?;
        if !distance.is_zero() && distance.is_negative() != step.0.is_negative() {
            return Err(self.fail(
                label,
                span,
                &format!(
                    "range axis `{key}` has step = {} but goes from {} to {}; the step must have the sign of to - from",
                    step.2, from.2, to.2
                ),
            ));
        }
        let too_many = || {
            self.fail(
                label,
                span,
                &format!("range axis `{key}` has more than {MAX_AXIS_VALUES} values; use a larger step"),
            )
        };
        let last = distance.checked_div(step.0).map(Ratio::floor).ok_or_else(too_many)?;
        let count = usize::try_from(last).ok().filter(|&l| l < MAX_AXIS_VALUES).ok_or_else(too_many)? + 1;
        let integer = from.1 && step.1;
        let mut values = Vec::with_capacity(count);
        for i in 0..count {
            let v =
                Ratio::int(i as i128).checked_mul(step.0).and_then(|d| from.0.checked_add(d)).ok_or_else(too_many)?;
            values.push(v.to_toml(integer));
        }
        Ok(values)
    }

    fn states(&self, table: &DeTable<'_>, span: &Range<usize>) -> Res<InitialStates> {
        if let Some(seeds) = table.get("seeds") {
            return self.seeds(table, seeds);
        }
        let mut got: [Option<(Ratio, bool, Range<usize>)>; 4] = [None, None, None, None];
        for (name, name_span, value) in in_file_order(table) {
            let label = format!("initial_states.{name}");
            let Some(slot) = STATE_KEYS.iter().position(|k| *k == name) else {
                return Err(self.unknown(&label, &name_span, name, &STATE_KEYS, "[initial_states]"));
            };
            let (ratio, integer) = exact_number(value.get_ref()).ok_or_else(|| {
                self.fail(
                    &label,
                    &value.span(),
                    &format!("`{label}` must be a finite number, found {}", a_type(value.get_ref())),
                )
            })?;
            got[slot] = Some((ratio, integer, value.span()));
        }
        let [Some(count), Some(low), Some(high), Some(seed)] = got else {
            let missing: Vec<&str> =
                STATE_KEYS.iter().zip(&got).filter(|(_, g)| g.is_none()).map(|(k, _)| *k).collect();
            return Err(self.fail(
                "initial_states",
                span,
                &format!("[initial_states] is missing {}; give count, low, high and seed", missing.join(", ")),
            ));
        };
        let whole = |(r, integer, span): &(Ratio, bool, Range<usize>), name: &str, min: u64| -> Res<u64> {
            let label = format!("initial_states.{name}");
            if !*integer {
                return Err(self.fail(&label, span, &format!("`{label}` must be an integer, found {r}")));
            }
            u64::try_from(r.floor())
                .ok()
                .filter(|&v| v >= min)
                .ok_or_else(|| self.fail(&label, span, &format!("`{label}` must be an integer >= {min}, found {r}")))
        };
        let count = whole(&count, "count", 1)?;
        let seed = whole(&seed, "seed", 0)?;
        let (low_f, high_f) = (low.0.to_f64(), high.0.to_f64());
        if low_f > high_f {
            return Err(self.fail(
                "initial_states.low",
                &low.2,
                &format!("`initial_states.low` = {} is above `initial_states.high` = {}", low.0, high.0),
            ));
        }
        Ok(InitialStates::Random { count, low: low_f, high: high_f, seed })
    }

    /// `[initial_states] seeds = N`: N cases per point, one per game seed.
    fn seeds(&self, table: &DeTable<'_>, seeds: &Spanned<DeValue<'_>>) -> Res<InitialStates> {
        if let Some((name, name_span, _)) = in_file_order(table).into_iter().find(|(name, _, _)| *name != "seeds") {
            return Err(self.fail(
                &format!("initial_states.{name}"),
                &name_span,
                &format!(
                    "`initial_states.seeds` runs every case from the base's initial.x; it cannot be given with \
                     `initial_states.{name}`"
                ),
            ));
        }
        let label = "initial_states.seeds";
        let count = match exact_number(seeds.get_ref()) {
            Some((r, true)) => u64::try_from(r.floor()).ok().filter(|&v| v >= 1),
            _ => None,
        };
        count.map(|count| InitialStates::Seeds { count }).ok_or_else(|| {
            self.fail(
                label,
                &seeds.span(),
                &format!("`{label}` must be an integer >= 1 (game seeds 0, 1, ..., N - 1), found {}", {
                    let v = seeds.get_ref();
                    match exact_number(v) {
                        Some((r, _)) => r.to_string(),
                        None => a_type(v).to_string(),
                    }
                }),
            )
        })
    }

    fn derive(&self, table: &DeTable<'_>) -> Res<Vec<Derived>> {
        let mut entries = Vec::new();
        flatten("", table, &mut entries);
        let mut out: Vec<Derived> = Vec::new();
        for (key, span, value) in entries {
            let label = format!("derive.{key}");
            if let Err(message) = scenario::check_key(&key) {
                return Err(self.fail(&label, &span, &format!("derived key `{key}` is not a scenario key: {message}")));
            }
            let DeValue::String(text) = value.get_ref() else {
                return Err(self.fail(
                    &label,
                    &span,
                    &format!(
                        "derived key `{key}` must be an expression in a string, such as \"1 - game.a\", found {}",
                        a_type(value.get_ref())
                    ),
                ));
            };
            let expr = Expr::parse(text)
                .map_err(|m| self.fail(&label, &span, &format!("derived key `{key}` = \"{text}\": {m}")))?;
            for used in expr.keys() {
                if let Err(message) = scenario::check_key(used) {
                    return Err(self.fail(
                        &label,
                        &span,
                        &format!("derived key `{key}` = \"{text}\" uses `{used}`: {message}"),
                    ));
                }
            }
            if out.iter().any(|d| d.key == key) {
                return Err(self.fail(&label, &span, &format!("derived key `{key}` is given twice")));
            }
            out.push(Derived { key, text: text.to_string(), expr });
        }
        // A derived key may use the ones above it, not itself or those below.
        for (i, d) in out.iter().enumerate() {
            for used in d.expr.keys() {
                if let Some(j) = out.iter().position(|o| o.key == used).filter(|&j| j >= i) {
                    let why =
                        if j == i { "itself".to_string() } else { format!("`{used}`, which is derived below it") };
                    return Err(self.error(
                        Some(&format!("derive.{}", d.key)),
                        format!("derived key `{}` = \"{}\" uses {why}; a derived key may use only the axes, the base scenario and derived keys above it", d.key, d.text),
                    ));
                }
            }
        }
        Ok(out)
    }

    fn check_consistency(&self, axes: &[Axis], derived: &[Derived], states: InitialStates) -> Res<()> {
        if let Some(d) = derived.iter().find(|d| axes.iter().any(|a| a.key == d.key)) {
            return Err(self.error(
                Some(&format!("derive.{}", d.key)),
                format!("`{}` is both an axis and a derived key; give it one way", d.key),
            ));
        }
        if let InitialStates::Seeds { .. } = states {
            if axes.iter().map(|a| &a.key).chain(derived.iter().map(|d| &d.key)).any(|k| k == "game.seed") {
                return Err(self.error(
                    Some("initial_states.seeds"),
                    "`game.seed` is set by an axis or derived key and also by `initial_states.seeds`; keep one"
                        .to_string(),
                ));
            }
        } else if states != InitialStates::Base {
            let sets_x = axes.iter().map(|a| &a.key).chain(derived.iter().map(|d| &d.key)).any(|k| k == "initial.x");
            if sets_x {
                return Err(self.error(
                    Some("initial_states"),
                    "`initial.x` is set by an axis or derived key and also drawn by [initial_states]; keep one"
                        .to_string(),
                ));
            }
        }
        Ok(())
    }

    /// The value of derived key `d` at grid point `p`, whose scenario so
    /// far is `point` and columns so far `columns`.
    fn derive_value(
        &self,
        p: usize,
        d: &Derived,
        point: &Origin,
        names: &[String],
        columns: &[String],
    ) -> Res<toml::Value> {
        let lookup = |key: &str| -> Result<Ratio, String> {
            match point.get(key) {
                Some(toml::Value::Integer(i)) => Ok(Ratio::int(i128::from(*i))),
                Some(toml::Value::Float(f)) => {
                    Ratio::from_f64(*f).ok_or_else(|| format!("`{key}` = {f} is not a finite number"))
                }
                Some(other) => Err(format!("`{key}` is {}, not a number", other.type_str())),
                None => Err(format!("`{key}` is not set by the base scenario, an axis or a derived key above")),
            }
        };
        let value = d.expr.eval(&lookup).map_err(|m| {
            self.error(
                Some(&format!("derive.{}", d.key)),
                format!("grid point {p} ({}): derived key `{}` = \"{}\": {m}", describe(names, columns), d.key, d.text),
            )
        })?;
        // An integer where the base has one (or nothing), so that counts stay counts.
        let integer = matches!(point.base_get(&d.key), Some(toml::Value::Integer(_)) | None) && value.is_integer();
        Ok(value.to_toml(integer))
    }

    /// The scenario at grid point `p` (indices `index` into the axes), its
    /// columns and its TOML text.
    fn point(&self, p: usize, index: &[usize], parts: &Parts<'_>) -> Res<(Point, String)> {
        let Parts { base, axes, derived, states, names } = parts;
        let mut point = Origin::clone(base);
        let mut columns = Vec::with_capacity(names.len());
        for (axis, &i) in axes.iter().zip(index) {
            point.set(&axis.key, axis.values[i].clone());
            columns.push(column_value(&axis.values[i]));
        }
        for d in *derived {
            let value = self.derive_value(p, d, &point, names, &columns)?;
            columns.push(column_value(&value));
            point.set(&d.key, value);
        }
        if let InitialStates::Random { low, high, seed, .. } = states {
            // Validate with a state of the right length; each case draws its own.
            if let Some(n) = point.get("graph.n").and_then(toml::Value::as_integer) {
                let n = usize::try_from(n).unwrap_or(0).min(MAX_DRAWN_AGENTS);
                let x = rng::initial_state(*seed, 0, n, *low, *high);
                point.set("initial.x", toml::Value::Array(x.into_iter().map(toml::Value::Float).collect()));
            }
        }
        let (scenario, text) = Scenario::from_origin(point).map_err(|e| {
            self.error(
                e.key.as_deref(),
                format!(
                    "grid point {p} ({}) is not a valid scenario: {}: {}",
                    describe(names, &columns),
                    e.file,
                    e.message
                ),
            )
        })?;
        Ok((Point { columns, scenario }, text))
    }

    /// The number of grid points of `axes`, refused when they or their
    /// cases with `states` are too many: counted from the axes' lengths
    /// before anything else is done with their values.
    fn grid_size(&self, axes: &[Axis], states: InitialStates) -> Res<usize> {
        let sizes: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        let total =
            sizes.iter().try_fold(1usize, |acc, &s| acc.checked_mul(s)).filter(|&t| t <= MAX_POINTS).ok_or_else(
                || {
                    self.error(
                        Some("axes"),
                        format!("the axes make more than {MAX_POINTS} grid points; sweep fewer values"),
                    )
                },
            )?;
        if (total as u64).checked_mul(states.count()).is_none_or(|cases| cases > MAX_CASES) {
            return Err(self.error(
                Some("initial_states.count"),
                format!(
                    "{} x {} is more than {MAX_CASES} cases; split the sweep",
                    text::count(total, "grid point"),
                    text::count(states.count(), "initial state"),
                ),
            ));
        }
        Ok(total)
    }

    /// Every grid point of `base` (the base scenario, unchecked) with the
    /// axes, derived keys and initial states set.
    fn expand(
        &self,
        base: &Origin,
        axes: Vec<Axis>,
        derived: Vec<Derived>,
        states: InitialStates,
        report_steps: &[(usize, Range<usize>)],
    ) -> Res<Sweep> {
        let total = self.grid_size(&axes, states)?;
        let sizes: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        let names: Vec<String> =
            axes.iter().map(|a| a.key.clone()).chain(derived.iter().map(|d| d.key.clone())).collect();
        let mut hashed = format!("rhgame-sweep 1\nrhgame {}\ncolumns {names:?}\n", env!("CARGO_PKG_VERSION"));
        match states {
            InitialStates::Base => hashed.push_str("states base\n"),
            InitialStates::Random { count, low, high, seed } => {
                let _ = writeln!(hashed, "states {count} {low:e} {high:e} {seed}");
            }
            InitialStates::Seeds { count } => {
                let _ = writeln!(hashed, "seeds {count}");
            }
        }
        for d in &derived {
            let _ = writeln!(hashed, "derive {} = {}", d.key, d.text);
        }
        let steps: Vec<usize> = report_steps.iter().map(|(k, _)| *k).collect();
        if !steps.is_empty() {
            let _ = writeln!(hashed, "report_steps {steps:?}");
        }
        let mut points = Vec::with_capacity(total);
        let mut warnings: Vec<String> = Vec::new();
        let mut index = vec![0usize; axes.len()];
        let parts = Parts { base, axes: &axes, derived: &derived, states: &states, names: &names };
        for p in 0..total {
            let mut rest = p;
            for (slot, size) in index.iter_mut().zip(&sizes).rev() {
                *slot = rest % size;
                rest /= size;
            }
            let (point, text) = self.point(p, &index, &parts)?;
            if let Some((i, (k, span))) = report_steps.iter().enumerate().find(|(_, (k, _))| *k >= point.scenario.steps)
            {
                let steps = point.scenario.steps;
                return Err(self.fail(
                    "report_steps",
                    span,
                    &format!(
                        "item {} of `report_steps`, k = {k}, is not a step of grid point {p}{}, whose run has \
                         K = {} (k = 0..={}); report steps count from 0 and must be below every point's game.steps",
                        i + 1,
                        if names.is_empty() {
                            String::new()
                        } else {
                            format!(" ({})", describe(&names, &point.columns))
                        },
                        text::count(steps, "step"),
                        steps - 1
                    ),
                ));
            }
            for w in &point.scenario.warnings {
                if !warnings.contains(w) {
                    warnings.push(w.clone());
                }
            }
            let _ = writeln!(hashed, "point {p} {:?}\n{text}", point.columns);
            points.push(point);
        }
        let general_sum = points.iter().any(|p| p.scenario.model.general.is_some());
        Ok(Sweep {
            file: self.file.to_string(),
            base: base.name().to_string(),
            axes,
            derived,
            states,
            points,
            report_steps: steps,
            general_sum,
            warnings,
            file_warnings: Vec::new(),
            fingerprint: format!("{:016x}", fnv1a(hashed.as_bytes())),
        })
    }
}
