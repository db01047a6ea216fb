//! The private types of a scenario file (docs/MODEL.md, "Incomplete
//! information (private types)"): the tables of `[[attacker.types]]` and
//! `[[defender.types]]`, each a type's `name`, `prior` and the energy keys
//! it overrides, checked in the passes of the other keys (unknown keys,
//! missing keys, values) and assembled into [`PlayerTypes`]. The checks
//! that involve other keys (`attacker.type`, the energy ever available,
//! what private types are not covered with) are in `check.rs`.

use std::ops::Range;

use toml::de::{DeTable, DeValue};

use super::checker::{At, Checker, Res};
use super::read::{TypeVal, Values};
use super::schema::{
    Kind, MAX_TYPES, PRIOR_TOLERANCE, SECTIONS, Section, Sign, TypeField, type_field, type_name_problem,
    unknown_type_key,
};
use crate::energy::Energy;
use crate::incomplete::{PlayerTypes, TypeOf};
use crate::input::{a_type, in_file_order};
use crate::text::count;

/// What messages call item `i` (0-based) of `key` (`attacker.types`):
/// "`attacker.types` item 2", with the type's name when it has a valid one.
pub(crate) fn item_place(key: &str, i: usize, name: Option<&str>) -> String {
    match name {
        Some(name) => format!("`{key}` item {} (\"{name}\")", i + 1),
        None => format!("`{key}` item {}", i + 1),
    }
}

/// The valid name of a type's table, if it has one.
fn valid_name<'t>(table: &'t DeTable<'_>) -> Option<&'t str> {
    match table.get("name").map(toml::Spanned::get_ref) {
        Some(DeValue::String(s)) if type_name_problem(s).is_none() => Some(s.as_ref()),
        _ => None,
    }
}

impl Checker<'_> {
    /// The type tables of the key `key` of `section`, with their spans, when
    /// it is a [`Kind::Types`] key given as an array (its value's own checks
    /// come with the other values).
    fn type_tables<'t, 'i>(
        section: &Section,
        name: &str,
        value: &'t DeValue<'i>,
    ) -> Vec<(usize, Range<usize>, &'t DeTable<'i>)> {
        let is_types = section.key(name).is_some_and(|k| matches!(k.kind, Kind::Types { .. }));
        match value {
            DeValue::Array(items) if is_types => items
                .iter()
                .enumerate()
                .filter_map(|(i, item)| match item.get_ref() {
                    DeValue::Table(t) => Some((i, item.span(), t)),
                    _ => None,
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// Pass 2 inside the types of `section` (`table`): every key of a type
    /// is its name, its prior or one of the player's energy keys.
    pub(crate) fn check_unknown_type_keys(&self, section: &'static Section, table: &DeTable<'_>) -> Res<()> {
        for (name, _, value) in in_file_order(table) {
            let key = format!("{}.{name}", section.name);
            for (i, _, t) in Self::type_tables(section, name, value.get_ref()) {
                for (field, span, _) in in_file_order(t) {
                    if type_field(section, field).is_none() {
                        let place = item_place(&key, i, valid_name(t));
                        return Err(self.fail(&key, Some(&span), &unknown_type_key(section, field, &place, "")));
                    }
                }
            }
        }
        Ok(())
    }

    /// Pass 3 inside the types of `section` (`table`): every type has a
    /// name and a prior.
    pub(crate) fn check_missing_type_keys(&self, section: &'static Section, table: &DeTable<'_>) -> Res<()> {
        for (name, _, value) in in_file_order(table) {
            let key = format!("{}.{name}", section.name);
            for (i, span, t) in Self::type_tables(section, name, value.get_ref()) {
                if t.get("name").is_none() {
                    let message = format!(
                        "{} has no `name`; give each type a name (letters, digits, `_` and `-`)",
                        item_place(&key, i, None)
                    );
                    return Err(self.fail(&key, Some(&span), &message));
                }
                if t.get("prior").is_none() {
                    let message = format!(
                        "{} has no `prior`; give each type its prior probability, a number > 0 (the priors of \
                         `{key}` sum to 1)",
                        item_place(&key, i, valid_name(t))
                    );
                    return Err(self.fail(&key, Some(&span), &message));
                }
            }
        }
        Ok(())
    }

    /// Reads the types of `at.key` (`attacker.types`), those of the section
    /// `player`: an array of tables, at most [`MAX_TYPES`], with unique
    /// names and priors that sum to 1.
    pub(crate) fn read_types(
        &self,
        at: &At<'_>,
        v: &DeValue<'_>,
        player: &str,
    ) -> Res<(Vec<TypeVal>, Vec<Range<usize>>)> {
        let key = at.key;
        let section = SECTIONS.iter().find(|s| s.name == player).ok_or_else(|| self.missing(key))?;
        let not_tables = |found: &str| {
            format!(
                "{} must be an array of tables, one [[{key}]] section per type (with its name, prior and energies), \
                 found {found}",
                at.label
            )
        };
        let DeValue::Array(items) = v else {
            return Err(self.fail_at(at, &not_tables(a_type(v))));
        };
        if items.is_empty() {
            let message = format!("{} is empty; list at least one type, or drop `{key}`", at.label);
            return Err(self.fail_at(at, &message));
        }
        if items.len() > MAX_TYPES {
            let message = format!(
                "{} lists {}; at most {MAX_TYPES} types per player are supported",
                at.label,
                count(items.len(), "type")
            );
            return Err(self.fail_at(at, &message));
        }
        let mut types: Vec<TypeVal> = Vec::with_capacity(items.len());
        let mut spans = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let DeValue::Table(table) = item.get_ref() else {
                let message = format!(
                    "{} must be a table (a [[{key}]] section), found {}",
                    item_place(key, i, None),
                    a_type(item.get_ref())
                );
                return Err(self.fail(key, Some(&item.span()), &message));
            };
            let name = self.type_name(key, i, table, item.span())?;
            if let Some(first) = types.iter().position(|t| t.name == name) {
                let message = format!(
                    "{} repeats the name \"{name}\" of item {}; give each type its own name",
                    item_place(key, i, None),
                    first + 1
                );
                return Err(self.fail(key, Some(&item.span()), &message));
            }
            let place = item_place(key, i, Some(&name));
            let mut prior = None;
            let mut energies = Vec::new();
            for (field, _, value) in in_file_order(table) {
                let label = format!("`{field}` of {place}");
                let field_at = At { key, label: &label, span: value.span() };
                match type_field(section, field) {
                    Some(TypeField::Name) => {}
                    Some(TypeField::Prior) => prior = Some(self.real(&field_at, value.get_ref(), Sign::Positive)?),
                    Some(TypeField::Energy(spec)) => {
                        let Kind::Energy { cost } = spec.kind else { continue };
                        energies.push((spec.name, self.energy(&field_at, value.get_ref(), cost)?));
                    }
                    None => {
                        let message = unknown_type_key(section, field, &place, "");
                        return Err(self.fail(key, Some(&value.span()), &message));
                    }
                }
            }
            let Some(prior) = prior else {
                let message = format!("{place} has no `prior`; give each type its prior probability, a number > 0");
                return Err(self.fail(key, Some(&item.span()), &message));
            };
            types.push(TypeVal { name, prior, energies });
            spans.push(item.span());
        }
        let sum: f64 = types.iter().map(|t| t.prior).sum();
        if (sum - 1.0).abs() > PRIOR_TOLERANCE {
            let priors: Vec<String> = types.iter().map(|t| t.prior.to_string()).collect();
            let message = format!(
                "the priors of {} ({}) sum to {sum}, not 1; make them sum to 1 (within {PRIOR_TOLERANCE:e})",
                at.label,
                priors.join(", ")
            );
            return Err(self.fail(key, spans.first(), &message));
        }
        Ok((types, spans))
    }

    /// The name of type `i` of `key`: a non-empty string of letters, digits,
    /// `_` and `-`.
    fn type_name(&self, key: &str, i: usize, table: &DeTable<'_>, span: Range<usize>) -> Res<String> {
        let place = item_place(key, i, None);
        let Some(value) = table.get("name") else {
            let message = format!("{place} has no `name`; give each type a name (letters, digits, `_` and `-`)");
            return Err(self.fail(key, Some(&span), &message));
        };
        let DeValue::String(name) = value.get_ref() else {
            let message = format!(
                "`name` of {place} must be a string of letters, digits, `_` and `-`, found {}",
                a_type(value.get_ref())
            );
            return Err(self.fail(key, Some(&value.span()), &message));
        };
        if let Some(problem) = type_name_problem(name) {
            let message = format!("`name` of {place} = \"{name}\" {problem}");
            return Err(self.fail(key, Some(&value.span()), &message));
        }
        Ok(name.to_string())
    }

    /// A type's name as the value of a key (`attacker.type`).
    pub(crate) fn type_name_value(&self, at: &At<'_>, v: &DeValue<'_>) -> Res<String> {
        let DeValue::String(name) = v else {
            let message = format!("{} must be a string, the name of a type, found {}", at.label, a_type(v));
            return Err(self.fail_at(at, &message));
        };
        if let Some(problem) = type_name_problem(name) {
            return Err(self.fail_at(at, &format!("{} = \"{name}\" {problem}", at.label)));
        }
        Ok(name.to_string())
    }

    /// The types of `player` (`"attacker"`): those of `player.types`, each
    /// with `own` (the player's parameters) where it overrides nothing,
    /// and the true type `player.type` (default the first); or the one
    /// known type `own` without `player.types`.
    pub(crate) fn player_types<P: Copy>(
        &self,
        v: &Values,
        player: &str,
        own: P,
        set: impl Fn(&mut P, &str, Energy),
    ) -> Res<PlayerTypes<P>> {
        let key = format!("{player}.types");
        let Some(listed) = v.types(&key) else { return Ok(PlayerTypes::known(own)) };
        let types: Vec<TypeOf<P>> = listed
            .iter()
            .map(|t| {
                let mut params = own;
                for (name, e) in &t.energies {
                    set(&mut params, name, *e);
                }
                TypeOf { name: t.name.clone(), prior: t.prior, params }
            })
            .collect();
        let truth_key = format!("{player}.type");
        let truth = match v.text(&truth_key) {
            Some(name) => listed.iter().position(|t| t.name == name).ok_or_else(|| self.missing(&truth_key))?,
            None => 0,
        };
        Ok(PlayerTypes { types, truth, declared: true })
    }
}
