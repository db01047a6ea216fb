//! Reading the user's input files (scenario and sweep TOML,
//! command-line settings): positions in the text, type names and typo
//! suggestions for messages, I/O error texts and byte sizes.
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

/// Byte-size units: the decimal ones (powers of 1000) and the binary ones
/// (powers of 1024), matched case-insensitively.
const BYTE_UNITS: [(&str, u64); 9] = [
    ("b", 1),
    ("kb", 1000),
    ("mb", 1000 * 1000),
    ("gb", 1000 * 1000 * 1000),
    ("tb", 1000 * 1000 * 1000 * 1000),
    ("kib", 1 << 10),
    ("mib", 1 << 20),
    ("gib", 1 << 30),
    ("tib", 1 << 40),
];

/// Reads a byte size such as `"4GiB"`, `"512MiB"`, `"1.5 GiB"`, `"2GB"` or
/// `"1048576"`: a decimal number, an optional space and an optional unit,
/// B, KB, MB, GB, TB (powers of 1000) or KiB, MiB, GiB, TiB (powers of
/// 1024), in any case; no unit means bytes. A fraction of a byte is
/// dropped (`"1.0001KiB"` is 1024 bytes).
///
/// # Errors
/// What is wrong, worded to follow the name of the setting:
/// `must be a size such as "4GiB" or "512MiB", found "4 gigs"`, or
/// `is too large: ...`.
pub fn parse_byte_size(text: &str) -> Result<u64, String> {
    let bad = || format!("must be a size such as \"4GiB\" or \"512MiB\", found \"{text}\"");
    let trimmed = text.trim();
    let number_end = trimmed.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(trimmed.len());
    let (number, unit) = trimmed.split_at(number_end);
    let unit = unit.trim_start();
    let scale = if unit.is_empty() {
        1
    } else {
        BYTE_UNITS.iter().find(|(name, _)| name.eq_ignore_ascii_case(unit)).map(|(_, s)| *s).ok_or_else(bad)?
    };
    let (whole, fraction) = number.split_once('.').unwrap_or((number, ""));
    if whole.is_empty() || (number.contains('.') && fraction.is_empty()) || fraction.contains('.') {
        return Err(bad());
    }
    // Digits past the 20th of the fraction are worth less than 1e-7 bytes.
    let fraction = &fraction[..fraction.len().min(20)];
    let too_large = || format!("is too large: \"{text}\" is more than {} bytes", u64::MAX);
    // Exact: (whole . fraction) x scale, dropping what is below one byte.
    let digits: String = format!("{whole}{fraction}");
    let mut value: u128 = 0;
    for d in digits.bytes() {
        value = value.checked_mul(10).and_then(|v| v.checked_add(u128::from(d - b'0'))).ok_or_else(too_large)?;
    }
    let bytes = value.checked_mul(u128::from(scale)).ok_or_else(too_large)?;
    let divisor = u32::try_from(fraction.len()).ok().and_then(|f| 10u128.checked_pow(f)).ok_or_else(bad)?;
    u64::try_from(bytes / divisor).map_err(|_| too_large())
}

/// A byte size in the largest binary unit that divides it (`4GiB`,
/// `1536MiB`, `100B`): the spelling [`parse_byte_size`] reads back.
#[must_use]
pub fn format_byte_size(bytes: u64) -> String {
    for (name, scale) in [("TiB", 1u64 << 40), ("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)] {
        if bytes >= scale && bytes % scale == 0 {
            return format!("{}{name}", bytes / scale);
        }
    }
    format!("{bytes}B")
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

    #[test]
    fn byte_sizes_in_every_unit() {
        let gib = 1u64 << 30;
        for (text, bytes) in [
            ("4GiB", 4 * gib),
            ("512MiB", 512 << 20),
            ("2GB", 2_000_000_000),
            ("1.5GiB", 3 * gib / 2),
            ("100MB", 100_000_000),
            ("64KiB", 64 << 10),
            ("1 TiB", 1 << 40),
            ("3tb", 3_000_000_000_000),
            ("4gib", 4 * gib),
            ("  7 kB ", 7000),
            ("123", 123),
            ("123B", 123),
            ("0.5KB", 500),
            ("1.0001KiB", 1024),
            ("1.000000000000000000000000000001KiB", 1024),
            ("18446744073709551615", u64::MAX),
        ] {
            assert_eq!(parse_byte_size(text), Ok(bytes), "{text}");
        }
    }

    #[test]
    fn bad_byte_sizes_say_what_is_expected() {
        for text in ["4 gigs", "", "GiB", "1.5.2GiB", "-1GiB", "1e9", "4G", ".5GiB", "4.GiB", "1,5GiB"] {
            let e = parse_byte_size(text).unwrap_err();
            assert_eq!(e, format!("must be a size such as \"4GiB\" or \"512MiB\", found \"{text}\""));
        }
        for text in ["18446744073709551616", "20000000TiB", "99999999999999999999999999999999999999999TiB"] {
            assert!(parse_byte_size(text).unwrap_err().starts_with("is too large"), "{text}");
        }
    }

    #[test]
    fn byte_sizes_format_and_read_back() {
        for bytes in [1, 100, 1024, 1536 << 20, 4 << 30, 5 << 40, (1 << 20) + 1, u64::MAX] {
            assert_eq!(parse_byte_size(&format_byte_size(bytes)), Ok(bytes), "{bytes}");
        }
        assert_eq!(format_byte_size(4 << 30), "4GiB");
        assert_eq!(format_byte_size(1536 << 20), "1536MiB");
        assert_eq!(format_byte_size(1000), "1000B");
    }
}
