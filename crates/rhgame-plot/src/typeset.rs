//! The notation of chart text: the paper's symbols (Sec. 2-4: x_i\[k\],
//! G^D_k, rho_A, beta, sum_k r_k) written in the ASCII of scenario keys and
//! set as mathematics in the SVG, with Greek letters, subscripts and
//! superscripts ([`pieces`], [`svg_text`]), so that every label, legend and
//! title reads as the paper prints it.
//!
//! The rules are narrow, so that key names and file names stay as written:
//! - the words `alpha`, `beta`, `gamma`, `delta`, `epsilon`, `kappa`,
//!   `lambda`, `mu`, `rho`, `sigma`, `tau` and `theta` are Greek letters;
//! - `sum` followed by a subscript is a summation sign;
//! - a Greek letter, `sum` or a single letter takes a subscript `_x` and a
//!   superscript `^x`, in any order and number: a braced group (`z_{K-1}`,
//!   `sum_{t<=9}`), or the letters and digits that follow (after a single
//!   letter, at most three: `a_ij`, `x_i[k]`, `h_A`; so `z_laplacian` and
//!   `max_nodes` stay words);
//! - in a braced group, `<=` and `>=` are the signs.

use std::fmt::Write as _;

/// How a piece of text sits on the line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// On the baseline, at the text's size.
    Base,
    /// Lowered and smaller.
    Sub,
    /// Raised and smaller.
    Sup,
}

/// A run of text at one [`Level`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Piece {
    /// The characters, Greek letters and signs already substituted.
    pub text: String,
    /// Where they sit.
    pub level: Level,
}

/// The Greek letters by name.
const GREEK: [(&str, char); 12] = [
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("theta", 'θ'),
];

/// A subscript or superscript after a single letter has at most this many
/// letters and digits unless braced.
const SHORT_SCRIPT: usize = 3;

fn greek(word: &str) -> Option<char> {
    GREEK.iter().find(|g| g.0 == word).map(|g| g.1)
}

/// `text` split into pieces by the rules of this module: `x_i[k]` is `x`,
/// a subscript `i`, then `[k]`; `rho_A` is `ρ` and a subscript `A`.
///
/// ```
/// use rhgame_plot::typeset::{Level, pieces};
/// let p = pieces("state x_i[k]");
/// assert_eq!(p.iter().map(|p| p.text.as_str()).collect::<Vec<_>>(), ["state x", "i", "[k]"]);
/// assert_eq!(p[1].level, Level::Sub);
/// assert_eq!(pieces("weights_scheme")[0].text, "weights_scheme");
/// assert_eq!(pieces("sum_{t<=9} r^D_t")[0].text, "Σ");
/// ```
#[must_use]
pub fn pieces(text: &str) -> Vec<Piece> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Pieces::default();
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_alphanumeric() {
            out.push(chars[i].to_string(), Level::Base);
            i += 1;
            continue;
        }
        let end = word_end(&chars, i);
        let word: String = chars[i..end].iter().collect();
        let scripted = matches!(chars.get(end), Some('_' | '^'));
        let (base, long_scripts) = if let Some(g) = greek(&word) {
            (Some(g.to_string()), true)
        } else if word == "sum" && chars.get(end) == Some(&'_') {
            (Some("Σ".to_string()), true)
        } else if word.len() == 1 && word.as_bytes()[0].is_ascii_alphabetic() && scripted {
            (Some(word.clone()), false)
        } else {
            (None, false)
        };
        let Some(base) = base else {
            out.push(word, Level::Base);
            i = end;
            continue;
        };
        out.push(base, Level::Base);
        i = end;
        while let Some((script, level, next)) = script_at(&chars, i, long_scripts) {
            out.push(script, level);
            i = next;
        }
    }
    out.0
}

/// The end of the run of ASCII letters and digits from `i`.
fn word_end(chars: &[char], i: usize) -> usize {
    chars[i..].iter().position(|c| !c.is_ascii_alphanumeric()).map_or(chars.len(), |p| i + p)
}

/// The subscript or superscript at `i` (`_x`, `^{...}`), its level and
/// where the text goes on.
fn script_at(chars: &[char], i: usize, long: bool) -> Option<(String, Level, usize)> {
    let level = match chars.get(i)? {
        '_' => Level::Sub,
        '^' => Level::Sup,
        _ => return None,
    };
    let start = i + 1;
    if chars.get(start) == Some(&'{') {
        let close = chars[start..].iter().position(|&c| c == '}')? + start;
        let inner: String = chars[start + 1..close].iter().collect();
        return Some((signs(&inner), level, close + 1));
    }
    if !chars.get(start).is_some_and(char::is_ascii_alphanumeric) {
        return None;
    }
    let end = word_end(chars, start);
    let word: String = chars[start..end].iter().collect();
    if !long && word.len() > SHORT_SCRIPT && greek(&word).is_none() {
        return None;
    }
    Some((greek(&word).map_or(word, String::from), level, end))
}

/// A braced group's text with its Greek letters and signs substituted.
fn signs(inner: &str) -> String {
    let replaced = inner.replace("<=", "≤").replace(">=", "≥");
    let mut out = String::new();
    let chars: Vec<char> = replaced.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if chars[i].is_ascii_alphanumeric() {
            let end = word_end(&chars, i);
            let word: String = chars[i..end].iter().collect();
            out.push_str(&greek(&word).map_or(word, String::from));
            i = end;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// Pieces, neighbours at the same level merged.
#[derive(Default)]
struct Pieces(Vec<Piece>);

impl Pieces {
    fn push(&mut self, text: String, level: Level) {
        match self.0.last_mut() {
            Some(last) if last.level == level => last.text.push_str(&text),
            _ => self.0.push(Piece { text, level }),
        }
    }
}

/// `text` with its Greek letters and signs but without levels: what the
/// notation reads as on one line (`ρ_A` for `rho_A`), for a width estimate
/// or for text outside a chart.
#[must_use]
pub fn unicode(text: &str) -> String {
    pieces(text)
        .into_iter()
        .map(|p| match p.level {
            Level::Base => p.text,
            Level::Sub => format!("_{}", p.text),
            Level::Sup => format!("^{}", p.text),
        })
        .collect()
}

/// `text` as it reads once set, its pieces run together (`ρA` for
/// `rho_A`): about as wide as the typeset text, for fitting it.
pub(crate) fn flat(text: &str) -> String {
    pieces(text).into_iter().map(|p| p.text).collect()
}

/// A subscript's or superscript's size, as a fraction of the text's.
const SCRIPT_SIZE: f64 = 0.7;
/// How far a subscript is lowered, as a fraction of the text's size.
const SUB_SHIFT: f64 = 0.3;
/// How far a superscript is raised, as a fraction of the text's size.
const SUP_SHIFT: f64 = 0.38;

/// The content of an SVG `<text>` element of size `size` (user units) that
/// sets `text` (not yet escaped) by the rules of this module: plain
/// escaped text for plain words, `<tspan>`s that shift (`dy`) and shrink
/// the scripts otherwise. Shifts use `dy` rather than `baseline-shift`,
/// which every SVG reader follows.
///
/// ```
/// let svg = rhgame_plot::typeset::svg_text("rho_A", 20.0);
/// assert_eq!(svg, r#"ρ<tspan dy="6" font-size="14">A</tspan>"#);
/// ```
#[must_use]
pub fn svg_text(text: &str, size: f64) -> String {
    let mut out = String::new();
    let mut offset = 0.0;
    for piece in pieces(text) {
        let target = match piece.level {
            Level::Base => 0.0,
            Level::Sub => SUB_SHIFT * size,
            Level::Sup => -SUP_SHIFT * size,
        };
        let body = escape(&piece.text);
        if piece.level == Level::Base && offset == 0.0 {
            out.push_str(&body);
        } else if piece.level == Level::Base {
            let _ = write!(out, r#"<tspan dy="{}">{body}</tspan>"#, number(target - offset));
        } else {
            let _ = write!(
                out,
                r#"<tspan dy="{}" font-size="{}">{body}</tspan>"#,
                number(target - offset),
                number(SCRIPT_SIZE * size)
            );
        }
        offset = target;
    }
    out
}

/// A length in the SVG, with at most three decimals.
fn number(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".to_string() } else { s.to_string() }
}

/// `text` with the characters XML and HTML give a meaning escaped, for
/// element content and quoted attribute values (SVG text here, the HTML
/// report's page too).
pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

fn unescape(text: &str) -> String {
    text.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&#39;", "'")
        .replace("&amp;", "&")
}

/// `svg` (as plotters writes it: one `<text ...>` element per label, its
/// text escaped, with a `font-size` attribute) with every text set by the
/// rules of this module.
pub(crate) fn typeset_svg(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + svg.len() / 8);
    let mut rest = svg;
    while let Some(open) = rest.find("<text") {
        let Some(tag_end) = rest[open..].find('>').map(|p| open + p + 1) else { break };
        let Some(close) = rest[tag_end..].find("</text>").map(|p| tag_end + p) else { break };
        out.push_str(&rest[..tag_end]);
        let tag = &rest[open..tag_end];
        let size = attribute(tag, "font-size").and_then(|s| s.parse::<f64>().ok()).unwrap_or(16.0);
        let content = unescape(&rest[tag_end..close]);
        let trimmed = content.trim_matches('\n');
        let lead = if content.starts_with('\n') { "\n" } else { "" };
        let trail = if content.ends_with('\n') { "\n" } else { "" };
        out.push_str(lead);
        out.push_str(&svg_text(trimmed, size));
        out.push_str(trail);
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

/// The value of attribute `name` in the opening tag `tag`.
fn attribute<'t>(tag: &'t str, name: &str) -> Option<&'t str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// The notation an SVG text element's content (as [`svg_text`] writes it)
/// was set from: `ρ<tspan dy="6" font-size="14">A</tspan>` reads back as
/// `rho_A`, a script that is not one word as a braced group (`z_{K-1}`),
/// Σ as `sum`, ≤ and ≥ as `<=` and `>=`; entities are unescaped. For
/// searching a chart's SVG by the words of [`label`](crate::label).
///
/// ```
/// use rhgame_plot::typeset::{read_back, svg_text};
/// for text in ["agent state x_i[k]", "sum_{t<=9} |S_t|", "G^D_k: 2 clusters", "a < b"] {
///     assert_eq!(read_back(&svg_text(text, 16.0)), text);
/// }
/// ```
#[must_use]
pub fn read_back(content: &str) -> String {
    let mut out = String::new();
    let mut offset = 0.0_f64;
    let mut rest = content;
    loop {
        let (plain, tail) = rest.split_once("<tspan").unwrap_or((rest, ""));
        push_back(&mut out, &unescape(plain), level_of(offset));
        if tail.is_empty() {
            break;
        }
        let Some((attrs, after)) = tail.split_once('>') else { break };
        let Some((body, next)) = after.split_once("</tspan>") else { break };
        offset += attribute(attrs, "dy").and_then(|d| d.parse::<f64>().ok()).unwrap_or(0.0);
        push_back(&mut out, &unescape(body), level_of(offset));
        rest = next;
    }
    out
}

fn level_of(offset: f64) -> Level {
    if offset > 1e-9 {
        Level::Sub
    } else if offset < -1e-9 {
        Level::Sup
    } else {
        Level::Base
    }
}

/// Appends `text` at `level` in the notation's ASCII.
fn push_back(out: &mut String, text: &str, level: Level) {
    if text.is_empty() {
        return;
    }
    let mut ascii = String::new();
    for c in text.chars() {
        match (c, GREEK.iter().find(|g| g.1 == c)) {
            (_, Some(g)) => ascii.push_str(g.0),
            ('Σ', None) => ascii.push_str("sum"),
            ('≤', None) => ascii.push_str("<="),
            ('≥', None) => ascii.push_str(">="),
            (c, None) => ascii.push(c),
        }
    }
    let mark = match level {
        Level::Base => {
            out.push_str(&ascii);
            return;
        }
        Level::Sub => '_',
        Level::Sup => '^',
    };
    out.push(mark);
    if ascii.chars().all(|c| c.is_ascii_alphanumeric()) {
        out.push_str(&ascii);
    } else {
        out.push('{');
        out.push_str(&ascii);
        out.push('}');
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn levels(text: &str) -> Vec<(String, Level)> {
        pieces(text).into_iter().map(|p| (p.text, p.level)).collect()
    }

    fn p(text: &str, level: Level) -> (String, Level) {
        (text.to_string(), level)
    }

    #[test]
    fn the_paper_symbols_are_set() {
        use Level::{Base, Sub, Sup};
        assert_eq!(levels("G^D_k: 2 clusters"), [p("G", Base), p("D", Sup), p("k", Sub), p(": 2 clusters", Base)]);
        assert_eq!(
            levels("recharge rho_A (energy/step)"),
            [p("recharge ρ", Base), p("A", Sub), p(" (energy/step)", Base)]
        );
        assert_eq!(levels("beta_strong = 2, beta = 1"), [p("β", Base), p("strong", Sub), p(" = 2, β = 1", Base)]);
        assert_eq!(levels("sum_{t <= k} r_t"), [p("Σ", Base), p("t ≤ k", Sub), p(" r", Base), p("t", Sub)]);
        assert_eq!(levels("z_{K-1}"), [p("z", Base), p("K-1", Sub)]);
        assert_eq!(levels("|S_t|"), [p("|S", Base), p("t", Sub), p("|", Base)]);
        assert_eq!(levels("a_ij"), [p("a", Base), p("ij", Sub)]);
        assert_eq!(levels("belief mu_k"), [p("belief μ", Base), p("k", Sub)]);
    }

    #[test]
    fn words_and_names_stay_as_written() {
        for plain in [
            "z_laplacian",
            "max_nodes",
            "weights_scheme",
            "clusters_by_links",
            "path4_h2.toml",
            "rhombus",
            "the sum of",
            "1-12 4-13",
            "a_",
            "x^",
            "beta2",
            "x_{unclosed",
        ] {
            assert_eq!(levels(plain), [p(plain, Level::Base)], "{plain}");
        }
        assert_eq!(unicode("rho_A / beta_strong"), "ρ_A / β_strong");
    }

    #[test]
    fn svg_text_shifts_back_to_the_baseline() {
        let svg = svg_text("x_i[k] & G^D_k", 10.0);
        assert_eq!(
            svg,
            concat!(
                r#"x<tspan dy="3" font-size="7">i</tspan><tspan dy="-3">[k] &amp; G</tspan>"#,
                r#"<tspan dy="-3.8" font-size="7">D</tspan><tspan dy="6.8" font-size="7">k</tspan>"#
            )
        );
        assert_eq!(svg_text("plain <text>", 10.0), "plain &lt;text&gt;");
    }

    #[test]
    fn typeset_text_reads_back_as_its_notation() {
        for text in [
            "agent state x_i[k]",
            "recharge rho_A (energy/step)",
            "beta_strong = 2, beta = 1",
            "sum_{t <= k} r_t",
            "final state difference z_{K-1} (mean)",
            "G^D_k: {1,2} {3}",
            "r^D_k",
            "belief mu_k",
            "z_laplacian & max_nodes",
            "",
        ] {
            assert_eq!(read_back(&svg_text(text, 17.5)), text, "{text}");
        }
    }

    #[test]
    fn every_text_element_of_a_document_is_set() {
        let doc = "<svg>\n<text x=\"1\" font-size=\"20\" fill=\"#000\">\nrho_A &amp; a&lt;b\n</text>\n<rect/>\
                   <text font-size=\"10\">k</text></svg>";
        assert_eq!(
            typeset_svg(doc),
            "<svg>\n<text x=\"1\" font-size=\"20\" fill=\"#000\">\nρ<tspan dy=\"6\" font-size=\"14\">A</tspan>\
             <tspan dy=\"-6\"> &amp; a&lt;b</tspan>\n</text>\n<rect/><text font-size=\"10\">k</text></svg>"
        );
    }
}
