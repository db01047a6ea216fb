//! Helpers for reading the user's input files (scenario and sweep TOML,
//! command-line settings): positions in the text, type names and typo
//! suggestions for messages, I/O error texts, byte sizes and plurals.
//!
//! No section of the paper: this is the plumbing that lets [`crate::scenario`]
//! and [`crate::sweep`] word their messages the same way.

use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// "a string", "an integer", ... for type errors.
#[must_use]
pub fn a_type(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// Entries of a table in the order they appear in the file: the name, the
/// span of the name and the value.
#[must_use]
pub fn in_file_order<'t, 'i>(table: &'t DeTable<'i>) -> Vec<(&'t str, Range<usize>, &'t Spanned<DeValue<'i>>)> {
    let mut out: Vec<_> = table.iter().map(|(k, v)| (k.get_ref().as_ref(), k.span(), v)).collect();
    out.sort_by_key(|e| e.1.start);
    out
}

/// The 1-based line and column (in characters) of byte `offset` of `text`.
#[must_use]
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |p| p + 1);
    (line, before[line_start..].chars().count() + 1)
}

/// The text of an I/O error without the trailing "(os error N)".
#[must_use]
pub fn io_reason(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(pos) => text[..pos].to_string(),
        None => text,
    }
}

/// Edit distance between two words (characters, case-insensitive).
#[must_use]
pub fn levenshtein(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitute = prev[j] + usize::from(ca != cb);
            cur[j + 1] = substitute.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// The candidate closest to `word`, if it is close enough to be a typo:
/// at most 3 edits, and at most half the length of the longer word.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = levenshtein(word, c);
        let longest = word.chars().count().max(c.chars().count());
        if d <= 3 && 2 * d <= longest && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_characters() {
        let text = "ab\nçd\n";
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, 3), (2, 1));
        assert_eq!(line_col(text, 5), (2, 2)); // after the 2-byte 'ç'
        assert_eq!(line_col(text, 4), (2, 1)); // inside 'ç': clamped to its start
        assert_eq!(line_col(text, 100), (3, 1));
    }

    #[test]
    fn levenshtein_and_nearest() {
        assert_eq!(levenshtein("kapa", "kappa"), 1);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("flaw", "lawn"), 2);
        assert_eq!(nearest("kapa", ["kappa", "rho"]), Some("kappa"));
        assert_eq!(nearest("foo", ["kappa", "rho"]), None);
    }
}
