//! Python values as TOML values: a scenario given as a dict, or keys set
//! with `Scenario.replace`, is checked by the very code that checks
//! scenario files, so it gets the same rules and the same messages.
//!
//! `bool`, `int`, `float`, `str`, lists and tuples, dicts with `str` keys
//! map to their TOML counterparts (a list of dicts is an array of tables,
//! such as a player's private types, `[[defender.types]]`); NumPy arrays
//! and scalars (anything with `tolist()`) are converted first, and other
//! objects with `__index__` or `__float__` count as integers or floats.
//!
//! A bad value inside a table of an array of tables is named as the
//! scenario checks name it: the key of the array (`defender.types`), and in
//! the message the field and the item (`` `prior` of `defender.types` item
//! 2 ("strong") ``).

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// A Python value that cannot be written in a scenario, with the dotted
/// key where it was found.
#[derive(Debug)]
pub struct BadValue {
    /// The dotted key (`game.a`, `graph.edges`), or "" at the top.
    pub key: String,
    /// What is wrong, naming the key.
    pub message: String,
}

fn child(key: &str, name: &str) -> String {
    if key.is_empty() { name.to_string() } else { format!("{key}.{name}") }
}

fn type_name(value: &Bound<'_, PyAny>) -> String {
    value.get_type().name().map_or_else(|_| "?".to_string(), |n| n.to_string())
}

/// A dict of sections as a TOML table.
///
/// # Errors
/// [`BadValue`] for a value with no TOML counterpart or a key that is not
/// a string.
pub fn table(value: &Bound<'_, PyAny>, key: &str) -> Result<toml::Table, BadValue> {
    match to_toml(value, key)? {
        toml::Value::Table(t) => Ok(t),
        _ => Err(BadValue {
            key: key.to_string(),
            message: format!(
                "expected a dict of sections such as {{\"graph\": {{...}}, \"game\": {{...}}}}, found {}",
                type_name(value)
            ),
        }),
    }
}

/// Nesting deeper than any scenario or sweep (and than a dict that
/// contains itself can reach).
const MAX_DEPTH: usize = 16;

/// Where a value is: the dotted key that errors name, and what messages
/// call the value.
struct At {
    /// The dotted key (`game.a`, `graph.edges[2]`, `defender.types`), or "".
    key: String,
    /// What messages call the value (`` `game.a` ``, "the scenario").
    label: String,
    /// Inside a table of an array of tables: what messages call the table
    /// (`` `defender.types` item 2 ("strong") ``), and the value's path in it.
    item: Option<(String, String)>,
}

impl At {
    /// The value of the dotted key `key` ("" for the whole scenario).
    fn key(key: &str) -> Self {
        let label = if key.is_empty() { "the scenario".to_string() } else { format!("`{key}`") };
        At { key: key.to_string(), label, item: None }
    }

    /// A value at `path` in the table `place` of the array `key`.
    fn in_item(key: &str, place: &str, path: String) -> Self {
        At { key: key.to_string(), label: format!("`{path}` of {place}"), item: Some((place.to_string(), path)) }
    }

    /// The value of the key `name` of this table.
    fn field(&self, name: &str) -> Self {
        match &self.item {
            None => At::key(&child(&self.key, name)),
            Some((place, path)) => At::in_item(&self.key, place, child(path, name)),
        }
    }

    /// Item `i` of this array, `item`: a table is named as the scenario
    /// checks name the tables of an array (`` `defender.types` item 1
    /// ("weak") ``), other values by their index (`graph.edges[0]`).
    fn index(&self, i: usize, item: &Bound<'_, PyAny>) -> Self {
        match &self.item {
            None => match item.cast::<PyDict>() {
                Ok(table) => {
                    let place = item_place(&self.key, i, table);
                    At { key: self.key.clone(), label: place.clone(), item: Some((place, String::new())) }
                }
                Err(_) => At::key(&format!("{}[{i}]", self.key)),
            },
            Some((place, path)) => At::in_item(&self.key, place, format!("{path}[{i}]")),
        }
    }
}

/// What the scenario checks call the table of item `i` (0-based) of the
/// array `key`: "`defender.types` item 2", with the table's `name` when it
/// is a valid type name (letters, digits, `_` and `-`).
fn item_place(key: &str, i: usize, table: &Bound<'_, PyDict>) -> String {
    let name = table
        .get_item("name")
        .ok()
        .flatten()
        .and_then(|n| n.cast::<PyString>().ok().map(ToString::to_string))
        .filter(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-'));
    match name {
        Some(name) => format!("`{key}` item {} (\"{name}\")", i + 1),
        None => format!("`{key}` item {}", i + 1),
    }
}

/// One Python value as a TOML value; `key` names it in messages.
///
/// # Errors
/// [`BadValue`] for a value with no TOML counterpart.
pub fn to_toml(value: &Bound<'_, PyAny>, key: &str) -> Result<toml::Value, BadValue> {
    nested(value, &At::key(key), 0)
}

fn nested(value: &Bound<'_, PyAny>, at: &At, depth: usize) -> Result<toml::Value, BadValue> {
    let label = &at.label;
    let bad = |message: String| BadValue { key: at.key.clone(), message };
    if depth > MAX_DEPTH {
        return Err(bad(format!(
            "{label} is nested more than {MAX_DEPTH} levels deep; a scenario has sections of keys"
        )));
    }
    if value.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(value.is_truthy().unwrap_or(false)));
    }
    if value.is_instance_of::<PyInt>() {
        return value
            .extract::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| bad(format!("{label} = {value} is too large")));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(value.extract::<f64>().unwrap_or(f64::NAN)));
    }
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_string()));
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        let mut out = toml::Table::new();
        for (k, v) in dict.iter() {
            let Ok(name) = k.cast::<PyString>() else {
                return Err(bad(format!(
                    "{label} has the key {} of type {}; keys must be strings",
                    k.repr().map_or_else(|_| "?".to_string(), |r| r.to_string()),
                    type_name(&k)
                )));
            };
            let name = name.to_string();
            let inner = at.field(&name);
            out.insert(name, nested(&v, &inner, depth + 1)?);
        }
        return Ok(toml::Value::Table(out));
    }
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in value.try_iter().map_err(|e| bad(e.to_string()))?.enumerate() {
            let item = item.map_err(|e| bad(e.to_string()))?;
            items.push(nested(&item, &at.index(i, &item), depth + 1)?);
        }
        return Ok(toml::Value::Array(items));
    }
    if value.is_none() {
        return Err(bad(format!("{label} is None; give a value, or leave the key out")));
    }
    // NumPy arrays and scalars, and anything else that converts itself.
    if let Ok(listed) = value.call_method0("tolist") {
        if !listed.is(value) {
            return nested(&listed, at, depth + 1);
        }
    }
    if value.hasattr("__index__").unwrap_or(false) {
        if let Ok(i) = value.call_method0("__index__") {
            return nested(&i, at, depth + 1);
        }
    }
    if value.hasattr("__float__").unwrap_or(false) {
        if let Ok(f) = value.call_method0("__float__") {
            return nested(&f, at, depth + 1);
        }
    }
    Err(bad(format!(
        "{label} is a {}, which a scenario cannot hold; use a number, a string, a boolean, a list or a dict",
        type_name(value)
    )))
}

/// A TOML value as a Python value (tables as dicts, arrays as lists).
pub fn to_python<'py>(py: Python<'py>, value: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_python(py, item)?)?;
            }
            list.into_any()
        }
        toml::Value::Table(t) => {
            let dict = PyDict::new(py);
            for (k, v) in t {
                dict.set_item(k, to_python(py, v)?)?;
            }
            dict.into_any()
        }
    })
}
