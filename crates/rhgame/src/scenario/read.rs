//! The typed value readers of scenario files: one per [`Kind`] of the
//! schema, each checking the value's type, range and sign and naming the key
//! in its message (paper Secs. 2-4 parameters; docs/MODEL.md).
//!
//! Energies are read from the literal text of the number, so that a decimal
//! such as `1.1` means exactly 11/10 (docs/MODEL.md, "Energy").

use std::collections::BTreeMap;
use std::ops::Range;

use toml::de::DeValue;

use super::checker::{At, Checker, Res};
use super::schema::{DefaultValue, Items, KeySpec, Kind, Sign};
use crate::energy::{Energy, EnergyError, MAX_INPUT};
use crate::graph::{GraphError, MAX_AGENTS, MAX_EDGES};
use crate::input::{a_type, format_byte_size, nearest, parse_byte_size};
use crate::text::count;

/// Values read from an array, with the span of each item.
type Listed<T> = (Vec<T>, Vec<Range<usize>>);

/// One type as read: its name, prior and the energies it overrides (the
/// player's own value for the others).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TypeVal {
    pub name: String,
    pub prior: f64,
    /// The energy keys given, in file order, with their values.
    pub energies: Vec<(&'static str, Energy)>,
}

impl TypeVal {
    /// The energy `key` of the type: its own, or `own` (the player's).
    pub fn energy(&self, key: &str, own: Energy) -> Energy {
        self.energies.iter().find(|(k, _)| *k == key).map_or(own, |(_, e)| *e)
    }
}

/// A value after its own checks.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Val {
    Count(usize),
    Whole(u64),
    Real(f64),
    Reals(Vec<f64>),
    Energy(Energy),
    Choice(&'static str),
    /// 0-based endpoints.
    Edges(Vec<(usize, usize)>),
    Bytes(u64),
    Text(String),
    /// A player's private types, in the order listed.
    Types(Vec<TypeVal>),
}

/// A value and where it was written.
#[derive(Debug)]
struct Entry {
    val: Val,
    /// The span of the value; `None` for a default.
    span: Option<Range<usize>>,
    /// The span of each item of an array.
    items: Vec<Range<usize>>,
}

/// Every value read, by dotted key, with the defaults of the keys not given.
#[derive(Debug, Default)]
pub(crate) struct Values {
    entries: BTreeMap<String, Entry>,
}

impl Values {
    fn insert(&mut self, dotted: String, val: Val, span: Option<Range<usize>>, items: Vec<Range<usize>>) {
        self.entries.insert(dotted, Entry { val, span, items });
    }

    /// Puts in the default of every key of `keys` that was not given.
    pub fn fill_defaults(&mut self, section: &str, keys: &[KeySpec]) {
        for spec in keys {
            let val = match spec.default {
                DefaultValue::None | DefaultValue::SameAs(_) => continue,
                DefaultValue::Count(c) => Val::Count(c),
                DefaultValue::Whole(w) => Val::Whole(w),
                DefaultValue::Real(r) => Val::Real(r),
                DefaultValue::Choice(c) => Val::Choice(c),
                DefaultValue::Bytes(b) => Val::Bytes(b),
            };
            self.entries.entry(format!("{section}.{}", spec.name)).or_insert(Entry { val, span: None, items: vec![] });
        }
    }

    /// Puts in the defaults that are the values of other keys, once every
    /// plain default is in (sections in schema order, so a default may
    /// name a key whose own default names another).
    pub fn fill_same_as(&mut self, section: &str, keys: &[KeySpec]) {
        for spec in keys {
            let DefaultValue::SameAs(source) = spec.default else { continue };
            let dotted = format!("{section}.{}", spec.name);
            if self.entries.contains_key(&dotted) {
                continue;
            }
            if let Some(val) = self.entries.get(source).map(|e| e.val.clone()) {
                self.entries.insert(dotted, Entry { val, span: None, items: vec![] });
            }
        }
    }

    /// Sets a count that follows from other keys (a grid's n).
    pub fn set_count(&mut self, key: &str, count: usize) {
        self.insert(key.to_string(), Val::Count(count), None, Vec::new());
    }

    pub fn get(&self, key: &str) -> Option<&Val> {
        self.entries.get(key).map(|e| &e.val)
    }

    /// True when the file gives the key (not a default).
    pub fn given(&self, key: &str) -> bool {
        self.entries.get(key).is_some_and(|e| e.span.is_some())
    }

    /// Where the key's value is written, when it is.
    pub fn span(&self, key: &str) -> Option<&Range<usize>> {
        self.entries.get(key).and_then(|e| e.span.as_ref())
    }

    /// Where each item of an array value is written.
    pub fn items(&self, key: &str) -> &[Range<usize>] {
        self.entries.get(key).map_or(&[], |e| &e.items)
    }

    pub fn count(&self, key: &str) -> Option<usize> {
        match self.get(key) {
            Some(Val::Count(c)) => Some(*c),
            _ => None,
        }
    }

    pub fn whole(&self, key: &str) -> Option<u64> {
        match self.get(key) {
            Some(Val::Whole(w)) => Some(*w),
            _ => None,
        }
    }

    pub fn real(&self, key: &str) -> Option<f64> {
        match self.get(key) {
            Some(Val::Real(r)) => Some(*r),
            _ => None,
        }
    }

    pub fn reals(&self, key: &str) -> Option<&[f64]> {
        match self.get(key) {
            Some(Val::Reals(r)) => Some(r),
            _ => None,
        }
    }

    pub fn energy(&self, key: &str) -> Option<Energy> {
        match self.get(key) {
            Some(Val::Energy(e)) => Some(*e),
            _ => None,
        }
    }

    pub fn edges(&self, key: &str) -> Option<&[(usize, usize)]> {
        match self.get(key) {
            Some(Val::Edges(e)) => Some(e),
            _ => None,
        }
    }

    pub fn bytes(&self, key: &str) -> Option<u64> {
        match self.get(key) {
            Some(Val::Bytes(b)) => Some(*b),
            _ => None,
        }
    }

    pub fn text(&self, key: &str) -> Option<&str> {
        match self.get(key) {
            Some(Val::Text(t)) => Some(t),
            _ => None,
        }
    }

    pub fn types(&self, key: &str) -> Option<&[TypeVal]> {
        match self.get(key) {
            Some(Val::Types(t)) => Some(t),
            _ => None,
        }
    }

    /// The option chosen for a [`Kind::Choice`] key, as its value.
    pub fn choice<T: Copy>(&self, key: &str, options: &[(&str, T)]) -> Option<T> {
        match self.get(key) {
            Some(Val::Choice(name)) => options.iter().find(|(n, _)| n == name).map(|(_, t)| *t),
            _ => None,
        }
    }
}

/// A number as written: an integer, or a float with its literal text.
#[derive(Clone, Copy)]
enum Num<'a> {
    Int(i64),
    Float(f64, &'a str),
}

impl Num<'_> {
    #[expect(clippy::cast_precision_loss, reason = "a TOML integer used as a real number")]
    fn to_f64(self) -> f64 {
        match self {
            Num::Int(i) => i as f64,
            Num::Float(f, _) => f,
        }
    }

    fn text(self) -> String {
        match self {
            Num::Int(i) => i.to_string(),
            Num::Float(_, t) => t.to_string(),
        }
    }
}

/// What a message calls item `i` (0-based) of an array of reals: 1-based,
/// with the agent or the edge it belongs to.
fn item_label(at: &At<'_>, of: Items, i: usize, values: &Values) -> String {
    let item = i + 1;
    match of {
        Items::Agents => format!("{} item {item} (agent {item})", at.label),
        Items::Edges => match values.edges("graph.edges").and_then(|e| e.get(i)) {
            Some((a, b)) => format!("{} item {item} (edge {}-{})", at.label, a + 1, b + 1),
            None => format!("{} item {item} (the weight of edge {item})", at.label),
        },
    }
}

impl Checker<'_> {
    /// Reads the value of key `at.key` as its `kind` says, into `values`.
    pub(crate) fn read_value(&self, values: &mut Values, at: &At<'_>, kind: Kind, v: &DeValue<'_>) -> Res<()> {
        let mut items = Vec::new();
        let val = match kind {
            Kind::Agents => {
                let n = self.count(at, v, 2, " (a game needs at least one edge, so at least 2 agents)")?;
                if n > MAX_AGENTS {
                    return Err(self.fail_at(
                        at,
                        &format!(
                            "{} = {n} is too large: a connected graph on n agents needs at least n - 1 edges and \
                             at most {MAX_EDGES} edges are supported, so n <= {MAX_AGENTS}",
                            at.label
                        ),
                    ));
                }
                Val::Count(n)
            }
            Kind::Count { min } => Val::Count(self.count(at, v, min, "")?),
            Kind::Whole { min } => Val::Whole(self.whole(at, v, min, "")?),
            Kind::Real(sign) => Val::Real(self.real(at, v, sign)?),
            Kind::Probability => {
                let p = self.real(at, v, Sign::Positive)?;
                if p > 1.0 {
                    return Err(self.fail_at(at, &format!("{} is a probability and must be <= 1, found {p}", at.label)));
                }
                Val::Real(p)
            }
            Kind::Reals(sign, of) => {
                let (reals, spans) = self.reals(at, v, sign, |i| item_label(at, of, i, values))?;
                items = spans;
                Val::Reals(reals)
            }
            Kind::Energy { cost } => Val::Energy(self.energy(at, v, cost)?),
            Kind::Choice(options) => Val::Choice(self.choice(at, v, options)?),
            Kind::Edges => {
                let (edges, spans) = self.edges(at, v)?;
                items = spans;
                Val::Edges(edges)
            }
            Kind::Bytes { min } => Val::Bytes(self.bytes(at, v, min)?),
            Kind::Path => match v {
                DeValue::String(s) if !s.trim().is_empty() => Val::Text(s.to_string()),
                DeValue::String(_) => return Err(self.fail_at(at, &format!("{} is empty; name a file", at.label))),
                other => {
                    return Err(self
                        .fail_at(at, &format!("{} must be a string, a file name, found {}", at.label, a_type(other))));
                }
            },
            Kind::Types { player } => {
                let (types, spans) = self.read_types(at, v, player)?;
                items = spans;
                Val::Types(types)
            }
            Kind::TypeName => Val::Text(self.type_name_value(at, v)?),
        };
        values.insert(at.key.to_string(), val, Some(at.span.clone()), items);
        Ok(())
    }

    /// Any number, finite.
    fn number<'v>(&self, at: &At<'_>, v: &'v DeValue<'_>) -> Res<Num<'v>> {
        match v {
            DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
                .map(Num::Int)
                .map_err(|_| self.fail_at(at, &format!("{} = {i} is too large", at.label))),
            DeValue::Float(f) => {
                let text = f.as_str();
                match text.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(Num::Float(x, text)),
                    _ => Err(self.fail_at(
                        at,
                        &format!("{} must be a finite number, found {text}; nan and inf are not allowed", at.label),
                    )),
                }
            }
            other => Err(self.fail_at(at, &format!("{} must be a number, found {}", at.label, a_type(other)))),
        }
    }

    /// A finite real number with a sign condition.
    pub(super) fn real(&self, at: &At<'_>, v: &DeValue<'_>, sign: Sign) -> Res<f64> {
        let num = self.number(at, v)?;
        let x = num.to_f64();
        let bad = match sign {
            Sign::Any => None,
            Sign::NonNegative => (x < 0.0).then_some(">= 0"),
            Sign::Positive => (x <= 0.0).then_some("> 0"),
            Sign::Fraction => (!(0.0..1.0).contains(&x)).then_some(">= 0 and < 1"),
        };
        match bad {
            Some(cond) => Err(self.fail_at(at, &format!("{} must be {cond}, found {}", at.label, num.text()))),
            None => Ok(x + 0.0),
        }
    }

    /// An array of finite reals, with the span of each.
    fn reals(&self, at: &At<'_>, v: &DeValue<'_>, sign: Sign, label: impl Fn(usize) -> String) -> Res<Listed<f64>> {
        let DeValue::Array(items) = v else {
            return Err(self.fail_at(at, &format!("{} must be an array of numbers, found {}", at.label, a_type(v))));
        };
        let mut values = Vec::with_capacity(items.len());
        let mut spans = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let label = label(i);
            let item_at = At { key: at.key, label: &label, span: item.span() };
            values.push(self.real(&item_at, item.get_ref(), sign)?);
            spans.push(item.span());
        }
        Ok((values, spans))
    }

    /// A whole number >= `min` (an integer, or a float with no fraction).
    fn whole(&self, at: &At<'_>, v: &DeValue<'_>, min: u64, hint: &str) -> Res<u64> {
        let num = self.number(at, v)?;
        let too_small =
            || self.fail_at(at, &format!("{} must be an integer >= {min}{hint}, found {}", at.label, num.text()));
        match num {
            Num::Int(i) => u64::try_from(i).ok().filter(|&u| u >= min).ok_or_else(too_small),
            Num::Float(x, text) => {
                if x.fract() != 0.0 {
                    return Err(self.fail_at(at, &format!("{} must be a whole number, found {text}", at.label)));
                }
                #[expect(clippy::cast_precision_loss, reason = "min is a small bound")]
                let min_f = min as f64;
                if x < min_f {
                    return Err(too_small());
                }
                if x >= 18_446_744_073_709_551_616.0 {
                    return Err(self.fail_at(at, &format!("{} = {text} is too large", at.label)));
                }
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "x is a whole number in [min, 2^64)"
                )]
                Ok(x as u64)
            }
        }
    }

    /// A whole number >= `min` that is a count of things.
    fn count(&self, at: &At<'_>, v: &DeValue<'_>, min: u64, hint: &str) -> Res<usize> {
        let u = self.whole(at, v, min, hint)?;
        usize::try_from(u).map_err(|_| self.fail_at(at, &format!("{} = {u} is too large", at.label)))
    }

    /// An exact energy: >= 0, or > 0 when it is a cost.
    pub(super) fn energy(&self, at: &At<'_>, v: &DeValue<'_>, cost: bool) -> Res<Energy> {
        let num = self.number(at, v)?;
        let parsed = match num {
            Num::Int(i) if u128::from(i.unsigned_abs()) > MAX_INPUT.unsigned_abs() => Err(EnergyError::TooLarge),
            Num::Int(i) => Ok(Energy::from_int(i)),
            // The literal text, not the nearest double: `1.1` is 11/10.
            Num::Float(_, text) => Energy::parse_decimal(text),
        };
        let e = parsed.map_err(|err| self.fail_at(at, &format!("{} = {} {err}", at.label, num.text())))?;
        if cost && !e.is_positive() {
            return Err(self.fail_at(
                at,
                &format!(
                    "{} must be > 0 (it is the cost of acting on one edge for one step), found {}",
                    at.label,
                    num.text()
                ),
            ));
        }
        if e.is_negative() {
            return Err(self.fail_at(at, &format!("{} must be >= 0, found {}", at.label, num.text())));
        }
        Ok(e)
    }

    /// A byte size: a string such as "4GiB", or a whole number of bytes.
    fn bytes(&self, at: &At<'_>, v: &DeValue<'_>, min: u64) -> Res<u64> {
        let (bytes, written) = match v {
            DeValue::String(s) => {
                let bytes = parse_byte_size(s).map_err(|reason| self.fail_at(at, &format!("{} {reason}", at.label)))?;
                (bytes, format!("\"{s}\""))
            }
            DeValue::Integer(_) | DeValue::Float(_) => {
                let bytes = self.whole(at, v, 0, "")?;
                (bytes, bytes.to_string())
            }
            other => {
                return Err(self.fail_at(
                    at,
                    &format!("{} must be a size such as \"4GiB\" or \"512MiB\", found {}", at.label, a_type(other)),
                ));
            }
        };
        if bytes < min {
            return Err(self.fail_at(
                at,
                &format!("{} must be at least {} ({min} bytes), found {written}", at.label, format_byte_size(min)),
            ));
        }
        Ok(bytes)
    }

    /// One of a fixed set of strings.
    fn choice(&self, at: &At<'_>, v: &DeValue<'_>, options: &'static [&'static str]) -> Res<&'static str> {
        let names: Vec<String> = options.iter().map(|n| format!("\"{n}\"")).collect();
        let DeValue::String(s) = v else {
            return Err(self.fail_at(
                at,
                &format!("{} must be a string, one of {}, found {}", at.label, names.join(", "), a_type(v)),
            ));
        };
        if let Some(n) = options.iter().find(|n| **n == s.as_ref()) {
            return Ok(n);
        }
        let hint = nearest(s, options.iter().copied()).map(|n| format!("; did you mean \"{n}\"?")).unwrap_or_default();
        Err(self.fail_at(at, &format!("{} must be one of {}, found \"{s}\"{hint}", at.label, names.join(", "))))
    }

    /// The edge list: pairs of 1-based agents, returned 0-based.
    fn edges(&self, at: &At<'_>, v: &DeValue<'_>) -> Res<Listed<(usize, usize)>> {
        let DeValue::Array(items) = v else {
            return Err(self.fail_at(
                at,
                &format!(
                    "{} must be an array of pairs of agents such as [[1, 2], [2, 3]], found {}",
                    at.label,
                    a_type(v)
                ),
            ));
        };
        if items.len() > MAX_EDGES {
            let err = GraphError::TooManyEdges(items.len());
            return Err(self.fail_at(at, &format!("{}: {err}; use a smaller network", at.label)));
        }
        if items.is_empty() {
            return Err(self.fail_at(at, &format!("{} is empty; a game needs at least one edge", at.label)));
        }
        let mut edges = Vec::with_capacity(items.len());
        let mut spans = Vec::with_capacity(items.len());
        for (index, item) in items.iter().enumerate() {
            let label = format!("edge {} of {}", index + 1, at.label);
            let pair_at = At { key: at.key, label: &label, span: item.span() };
            let pair = match item.get_ref() {
                DeValue::Array(pair) if pair.len() == 2 => pair,
                DeValue::Array(other) => {
                    return Err(self.fail_at(
                        &pair_at,
                        &format!(
                            "{label} must be a pair of agents such as [1, 2], found an array of {}",
                            count(other.len(), "item")
                        ),
                    ));
                }
                other => {
                    return Err(self.fail_at(
                        &pair_at,
                        &format!("{label} must be a pair of agents such as [1, 2], found {}", a_type(other)),
                    ));
                }
            };
            let mut ends = [0usize; 2];
            for (slot, end) in ends.iter_mut().zip(pair.iter()) {
                let end_at = At { key: at.key, label: &label, span: end.span() };
                *slot = self.count(&end_at, end.get_ref(), 1, " (agents are numbered from 1)")? - 1;
            }
            edges.push((ends[0], ends[1]));
            spans.push(item.span());
        }
        Ok((edges, spans))
    }
}
