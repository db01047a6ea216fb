//! A table of strings, written as CSV (data files) or Markdown (the
//! report), and the verdict every experiment ends with.

use rhgame::text::float;

use crate::LabError;

/// Rows under a header; every cell already formatted.
#[derive(Clone, Debug, Default)]
pub(crate) struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    pub(crate) fn new(header: &[&str]) -> Self {
        Table { header: header.iter().map(ToString::to_string).collect(), rows: Vec::new() }
    }

    pub(crate) fn push(&mut self, row: Vec<String>) {
        debug_assert_eq!(row.len(), self.header.len());
        self.rows.push(row);
    }

    pub(crate) fn csv(&self) -> Result<Vec<u8>, LabError> {
        let failed = |e: csv::Error| LabError::Failed(e.to_string());
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.header).map_err(failed)?;
        for row in &self.rows {
            w.write_record(row).map_err(failed)?;
        }
        w.into_inner().map_err(|e| LabError::Failed(format!("cannot write a CSV table: {e}")))
    }

    /// The table in Markdown, `|` in cells escaped.
    pub(crate) fn markdown(&self) -> String {
        let line = |cells: &[String]| {
            format!("| {} |\n", cells.iter().map(|c| c.replace('|', "\\|")).collect::<Vec<_>>().join(" | "))
        };
        let mut s = line(&self.header);
        s.push('|');
        s.push_str(&"---|".repeat(self.header.len()));
        s.push('\n');
        for row in &self.rows {
            s.push_str(&line(row));
        }
        s
    }
}

/// A float for a data file: shortest round-trip digits.
pub(crate) fn num(v: f64) -> String {
    float(v)
}

/// A float for the report: `digits` decimals, no negative zero.
pub(crate) fn fixed(v: f64, digits: usize) -> String {
    let s = format!("{:.digits$}", v + 0.0);
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') { s[1..].to_string() } else { s }
}

/// `one` when `n` is 1, else `many`: the verb (or words) that agree with a
/// count ([`rhgame::text::count`] does the nouns).
pub(crate) fn verb(n: usize, one: &'static str, many: &'static str) -> &'static str {
    if n == 1 { one } else { many }
}

/// Words joined as in a sentence: "a", "a and b", "a, b and c".
pub(crate) fn and_list<S: AsRef<str>>(words: &[S]) -> String {
    match words {
        [] => String::new(),
        [one] => one.as_ref().to_string(),
        [init @ .., last] => {
            format!("{} and {}", init.iter().map(AsRef::as_ref).collect::<Vec<_>>().join(", "), last.as_ref())
        }
    }
}

/// A count as a float (for means and chart coordinates).
#[expect(clippy::cast_precision_loss, reason = "counts far below 2^52")]
pub(crate) fn count_f64(n: usize) -> f64 {
    n as f64
}

/// One statement of the paper checked against the data: what it says, the
/// threshold the check applies, what rhgame measured, and the outcome.
#[derive(Clone, Debug, PartialEq, Eq)]
#[expect(clippy::struct_field_names, reason = "a claim's own statement is its `claim`, beside its threshold")]
pub struct Claim {
    /// What the paper states (or, for an experiment the paper does not
    /// have, what the experiment expects).
    pub claim: String,
    /// The test applied to the data: "all 6 verdicts match", "within 0.05".
    pub threshold: String,
    /// What rhgame computed, with the numbers.
    pub rhgame: String,
    /// Whether the data pass the test.
    pub holds: bool,
}

impl Claim {
    pub(crate) fn new(
        claim: impl Into<String>,
        threshold: impl Into<String>,
        rhgame: impl Into<String>,
        holds: bool,
    ) -> Self {
        Claim { claim: claim.into(), threshold: threshold.into(), rhgame: rhgame.into(), holds }
    }
}

/// An experiment's conclusion: one word for the overview, a sentence
/// computed from the data, and the claims it rests on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Verdict {
    /// "agrees", "differs", "partly agrees", or "not in the paper".
    pub word: &'static str,
    /// Why, with the numbers.
    pub text: String,
    /// Each statement checked, with its threshold and outcome.
    pub claims: Vec<Claim>,
}

impl Verdict {
    /// "agrees" when every claim holds, "differs" when none does, else
    /// "partly agrees".
    pub(crate) fn of(claims: Vec<Claim>, text: String) -> Self {
        let word = if claims.iter().all(|c| c.holds) {
            "agrees"
        } else if claims.iter().any(|c| c.holds) {
            "partly agrees"
        } else {
            "differs"
        };
        Verdict { word, text, claims }
    }

    /// The verdict of an experiment the paper has no numbers for; its
    /// claims are what the experiment expects.
    pub(crate) fn not_in_paper(claims: Vec<Claim>, text: String) -> Self {
        Verdict { word: "not in the paper", text, claims }
    }

    /// The verdict in the report: its word and sentence, then the claims
    /// as a table of claim, threshold, rhgame and pass or fail.
    pub(crate) fn markdown(&self) -> String {
        let mut s = format!("**Verdict: {}.** {}.\n", self.word, sentence(&self.text));
        if self.claims.is_empty() {
            return s;
        }
        s.push_str("\nThe claims behind it:\n\n");
        let mut t = Table::new(&["claim", "threshold", "rhgame", "result"]);
        for c in &self.claims {
            t.push(vec![
                c.claim.clone(),
                c.threshold.clone(),
                c.rhgame.clone(),
                if c.holds { "pass".to_string() } else { "fail".to_string() },
            ]);
        }
        s.push_str(&t.markdown());
        s
    }
}

/// `text` with its first letter in upper case.
pub(crate) fn sentence(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// 1-based agents of a group, `{1,2,3}`.
pub(crate) fn group(g: &[usize]) -> String {
    format!("{{{}}}", g.iter().map(|v| (v + 1).to_string()).collect::<Vec<_>>().join(","))
}

/// Groups separated by spaces, `{1,2,3} {4}`.
pub(crate) fn groups(gs: &[Vec<usize>]) -> String {
    gs.iter().map(|g| group(g)).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats() {
        assert_eq!(fixed(-0.0001, 2), "0.00");
        assert_eq!(fixed(-1.5, 1), "-1.5");
        assert_eq!(groups(&[vec![0, 1], vec![2]]), "{1,2} {3}");
        assert_eq!(sentence("with a"), "With a");
        assert_eq!(and_list(&["a"]), "a");
        assert_eq!(and_list(&["a", "b", "c"]), "a, b and c");
        assert_eq!(sentence(""), "");
        let mut t = Table::new(&["a", "b"]);
        t.push(vec!["1".into(), "x|y".into()]);
        assert_eq!(t.markdown(), "| a | b |\n|---|---|\n| 1 | x\\|y |\n");
        assert_eq!(String::from_utf8(t.csv().unwrap()).unwrap(), "a,b\n1,x|y\n");
    }
}
