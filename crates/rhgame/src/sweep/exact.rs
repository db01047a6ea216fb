//! Exact decimal arithmetic for sweep definitions: range grid values
//! `from + i * step` and the small `[derive]` expressions are computed in
//! reduced fractions of `i128`, so that a 0.05 step gives 0.35 and
//! `1 - game.a` gives 0.65, never 0.35000000000000003.
//!
//! A value goes back into a scenario as a TOML integer when it is whole
//! and wanted as one, and otherwise as the float whose shortest
//! representation is the exact decimal (or, for a fraction such as 1/3
//! without a finite decimal, the float nearest to it).

use std::fmt;

/// A reduced fraction `num / den` with `den > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ratio {
    num: i128,
    den: i128,
}

/// The greatest common divisor of |a| and |b| (1 when it does not fit).
fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(1)
}

/// The largest power of ten used when reading a decimal (`1e-30` .. `1e30`).
const MAX_EXPONENT: i32 = 30;

impl Ratio {
    /// The integer `v`.
    #[must_use]
    pub const fn int(v: i128) -> Self {
        Ratio { num: v, den: 1 }
    }

    /// `num / den` reduced; `None` when `den` is zero or on overflow.
    #[must_use]
    pub fn new(num: i128, den: i128) -> Option<Self> {
        if den == 0 {
            return None;
        }
        let g = gcd(num, den).max(1);
        let (num, den) = (num / g, den / g);
        if den < 0 {
            Some(Ratio { num: num.checked_neg()?, den: den.checked_neg()? })
        } else {
            Some(Ratio { num, den })
        }
    }

    /// Reads a decimal number as written (`0.05`, `-3`, `1e-3`, `+2.5E2`),
    /// exactly; `None` when it is not one or is out of range.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let text = text.trim().replace('_', "");
        let (mantissa, exp) = match text.find(['e', 'E']) {
            Some(pos) => (&text[..pos], text[pos + 1..].parse::<i32>().ok()?),
            None => (text.as_str(), 0),
        };
        let (negative, digits) = match mantissa.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int_part, frac_part) = digits.split_once('.').unwrap_or((digits, ""));
        if (int_part.is_empty() && frac_part.is_empty())
            || !int_part.bytes().chain(frac_part.bytes()).all(|b| b.is_ascii_digit())
        {
            return None;
        }
        let mut num: i128 = 0;
        for b in int_part.bytes().chain(frac_part.bytes()) {
            num = num.checked_mul(10)?.checked_add(i128::from(b - b'0'))?;
        }
        let shift = exp.checked_sub(i32::try_from(frac_part.len()).ok()?)?;
        if !(-MAX_EXPONENT..=MAX_EXPONENT).contains(&shift) {
            return if num == 0 { Some(Ratio::int(0)) } else { None };
        }
        let power = 10i128.checked_pow(shift.unsigned_abs())?;
        let num = if negative { -num } else { num };
        if shift >= 0 { Some(Ratio::int(num.checked_mul(power)?)) } else { Ratio::new(num, power) }
    }

    /// The exact value of a float read from a file: the decimal of its
    /// shortest representation (`0.1` is 1/10).
    #[must_use]
    pub fn from_f64(v: f64) -> Option<Self> {
        if v.is_finite() { Ratio::parse(&format!("{v:e}")) } else { None }
    }

    /// `self + other`, `None` on overflow.
    #[must_use]
    pub fn checked_add(self, other: Self) -> Option<Self> {
        let den = self.den.checked_mul(other.den)?;
        let num = self.num.checked_mul(other.den)?.checked_add(other.num.checked_mul(self.den)?)?;
        Ratio::new(num, den)
    }

    /// `self - other`, `None` on overflow.
    #[must_use]
    pub fn checked_sub(self, other: Self) -> Option<Self> {
        self.checked_add(other.checked_neg()?)
    }

    /// `-self`, `None` on overflow.
    #[must_use]
    pub fn checked_neg(self) -> Option<Self> {
        Some(Ratio { num: self.num.checked_neg()?, den: self.den })
    }

    /// `self * other`, `None` on overflow.
    #[must_use]
    pub fn checked_mul(self, other: Self) -> Option<Self> {
        // Cross-reduce first to keep the products small.
        let g1 = gcd(self.num, other.den).max(1);
        let g2 = gcd(other.num, self.den).max(1);
        let num = (self.num / g1).checked_mul(other.num / g2)?;
        let den = (self.den / g2).checked_mul(other.den / g1)?;
        Ratio::new(num, den)
    }

    /// `self / other`, `None` when `other` is zero or on overflow.
    #[must_use]
    pub fn checked_div(self, other: Self) -> Option<Self> {
        if other.num == 0 {
            return None;
        }
        self.checked_mul(Ratio::new(other.den, other.num)?)
    }

    /// The largest integer `<= self`.
    #[must_use]
    pub fn floor(self) -> i128 {
        self.num.div_euclid(self.den)
    }

    /// True when the value is a whole number.
    #[must_use]
    pub fn is_integer(self) -> bool {
        self.den == 1
    }

    /// True when the value is zero.
    #[must_use]
    pub fn is_zero(self) -> bool {
        self.num == 0
    }

    /// True when the value is below zero.
    #[must_use]
    pub fn is_negative(self) -> bool {
        self.num < 0
    }

    /// The nearest float: parsed from the exact decimal (or 40 significant
    /// digits of it), so that it is correctly rounded (for denominators
    /// above 10^37, the quotient of the two floats).
    #[must_use]
    pub fn to_f64(self) -> f64 {
        if self.den.unsigned_abs() > u128::MAX / 10 {
            // Too large a denominator for the digits: the float quotient.
            #[expect(clippy::cast_precision_loss, reason = "no exact float exists anyway")]
            return self.num as f64 / self.den as f64 + 0.0;
        }
        self.to_string().parse::<f64>().unwrap_or(f64::NAN) + 0.0
    }

    /// The value as a TOML value: an integer when it is whole, fits, and
    /// `integer` asks for one; otherwise a float.
    #[must_use]
    pub fn to_toml(self, integer: bool) -> toml::Value {
        match i64::try_from(self.num) {
            Ok(i) if integer && self.is_integer() => toml::Value::Integer(i),
            _ => toml::Value::Float(self.to_f64()),
        }
    }
}

/// The exact decimal when it is finite, else the first 40 significant
/// digits (enough for a correctly rounded float).
impl fmt::Display for Ratio {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.num < 0 {
            f.write_str("-")?;
        }
        let num = self.num.unsigned_abs();
        let den = self.den.unsigned_abs();
        write!(f, "{}", num / den)?;
        let mut rem = num % den;
        if rem == 0 {
            return Ok(());
        }
        f.write_str(".")?;
        let mut significant = if num / den == 0 { 0 } else { (num / den).ilog10() + 1 };
        while rem != 0 && significant < 40 {
            // Only a denominator near 2^127 could overflow: stop there.
            let Some(next) = rem.checked_mul(10) else { break };
            rem = next;
            let digit = rem / den;
            rem %= den;
            if digit != 0 || significant > 0 {
                significant += 1;
            }
            write!(f, "{digit}")?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------
// Derive expressions: + - * / parentheses, numbers and dotted keys.

/// A parsed `[derive]` expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number as written.
    Number(Ratio),
    /// The value of a dotted scenario key (`game.a`).
    Key(String),
    /// `-e`.
    Neg(Box<Expr>),
    /// `l op r`.
    Binary(Box<Expr>, Op, Box<Expr>),
}

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
}

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Number(Ratio),
    Key(String),
    Op(Op),
    Open,
    Close,
}

fn tokens(text: &str) -> Result<Vec<Token>, String> {
    let mut out = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let start = i;
        i += 1;
        match c {
            ' ' | '\t' => {}
            '+' => out.push(Token::Op(Op::Add)),
            '-' => out.push(Token::Op(Op::Sub)),
            '*' => out.push(Token::Op(Op::Mul)),
            '/' => out.push(Token::Op(Op::Div)),
            '(' => out.push(Token::Open),
            ')' => out.push(Token::Close),
            '0'..='9' | '.' => {
                while i < chars.len() {
                    let d = chars[i];
                    let exponent_sign = matches!(d, '+' | '-') && matches!(chars[i - 1], 'e' | 'E');
                    if d.is_ascii_digit() || matches!(d, '.' | 'e' | 'E' | '_') || exponent_sign {
                        i += 1;
                    } else {
                        break;
                    }
                }
                let word: String = chars[start..i].iter().collect();
                let value = Ratio::parse(&word).ok_or_else(|| format!("`{word}` is not a number"))?;
                out.push(Token::Number(value));
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                while i < chars.len() && (chars[i].is_ascii_alphanumeric() || matches!(chars[i], '_' | '.')) {
                    i += 1;
                }
                out.push(Token::Key(chars[start..i].iter().collect()));
            }
            other => return Err(format!("unexpected character `{other}`; use numbers, dotted keys, + - * / and ( )")),
        }
    }
    Ok(out)
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.pos)
    }

    fn expr(&mut self) -> Result<Expr, String> {
        let mut left = self.term()?;
        while let Some(Token::Op(op @ (Op::Add | Op::Sub))) = self.peek().cloned() {
            self.pos += 1;
            left = Expr::Binary(Box::new(left), op, Box::new(self.term()?));
        }
        Ok(left)
    }

    fn term(&mut self) -> Result<Expr, String> {
        let mut left = self.unary()?;
        while let Some(Token::Op(op @ (Op::Mul | Op::Div))) = self.peek().cloned() {
            self.pos += 1;
            left = Expr::Binary(Box::new(left), op, Box::new(self.unary()?));
        }
        Ok(left)
    }

    fn unary(&mut self) -> Result<Expr, String> {
        match self.peek() {
            Some(Token::Op(Op::Sub)) => {
                self.pos += 1;
                Ok(Expr::Neg(Box::new(self.unary()?)))
            }
            Some(Token::Op(Op::Add)) => {
                self.pos += 1;
                self.unary()
            }
            _ => self.primary(),
        }
    }

    fn primary(&mut self) -> Result<Expr, String> {
        let token = self.peek().cloned();
        self.pos += 1;
        match token {
            Some(Token::Number(v)) => Ok(Expr::Number(v)),
            Some(Token::Key(k)) => Ok(Expr::Key(k)),
            Some(Token::Open) => {
                let inner = self.expr()?;
                if self.peek() == Some(&Token::Close) {
                    self.pos += 1;
                    Ok(inner)
                } else {
                    Err("a `(` is not closed".to_string())
                }
            }
            Some(Token::Close) => Err("unexpected `)`".to_string()),
            Some(Token::Op(_)) => Err("an operator is missing its left operand".to_string()),
            None => Err("the expression ends too early".to_string()),
        }
    }
}

impl Expr {
    /// Parses an expression such as `1 - game.a` or `2 * (attacker.rho + 0.5)`.
    ///
    /// # Errors
    /// A message saying what is wrong with the text.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut p = Parser { tokens: tokens(text)?, pos: 0 };
        if p.tokens.is_empty() {
            return Err("the expression is empty".to_string());
        }
        let e = p.expr()?;
        match p.peek() {
            None => Ok(e),
            Some(Token::Close) => Err("unexpected `)`".to_string()),
            Some(_) => Err("an operator is missing between two operands".to_string()),
        }
    }

    /// The dotted keys the expression reads, in order of appearance.
    #[must_use]
    pub fn keys(&self) -> Vec<&str> {
        let mut out = Vec::new();
        self.collect_keys(&mut out);
        out
    }

    fn collect_keys<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Number(_) => {}
            Expr::Key(k) => out.push(k),
            Expr::Neg(e) => e.collect_keys(out),
            Expr::Binary(l, _, r) => {
                l.collect_keys(out);
                r.collect_keys(out);
            }
        }
    }

    /// Evaluates exactly, reading keys through `lookup`.
    ///
    /// # Errors
    /// The message of `lookup`, a division by zero, or an overflow.
    pub fn eval(&self, lookup: &dyn Fn(&str) -> Result<Ratio, String>) -> Result<Ratio, String> {
        let overflow = || "the result is out of range".to_string();
        match self {
            Expr::Number(v) => Ok(*v),
            Expr::Key(k) => lookup(k),
            Expr::Neg(e) => e.eval(lookup)?.checked_neg().ok_or_else(overflow),
            Expr::Binary(l, op, r) => {
                let (l, r) = (l.eval(lookup)?, r.eval(lookup)?);
                match op {
                    Op::Add => l.checked_add(r).ok_or_else(overflow),
                    Op::Sub => l.checked_sub(r).ok_or_else(overflow),
                    Op::Mul => l.checked_mul(r).ok_or_else(overflow),
                    Op::Div if r.is_zero() => Err("division by zero".to_string()),
                    Op::Div => l.checked_div(r).ok_or_else(overflow),
                }
            }
        }
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "the values must be exact, bit for bit")]
mod tests {
    use super::*;

    fn r(text: &str) -> Ratio {
        Ratio::parse(text).unwrap()
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(r("0.05").checked_mul(Ratio::int(7)).unwrap().checked_add(Ratio::int(0)).unwrap(), r("0.35"));
        assert_eq!(r("0.35").to_f64().to_string(), "0.35");
        assert_eq!(Ratio::int(1).checked_sub(r("0.35")).unwrap().to_string(), "0.65");
        assert_eq!(r("1e-3"), Ratio::new(1, 1000).unwrap());
        assert_eq!(r("+2.5E2"), Ratio::int(250));
        assert_eq!(r("-0.050").to_string(), "-0.05");
        assert_eq!(r("1_000"), Ratio::int(1000));
        assert_eq!(Ratio::from_f64(0.1).unwrap(), Ratio::new(1, 10).unwrap());
        assert_eq!(Ratio::from_f64(1e-7).unwrap(), Ratio::new(1, 10_000_000).unwrap());
        assert_eq!(Ratio::from_f64(f64::NAN), None);
        assert_eq!(Ratio::parse("abc"), None);
        assert_eq!(Ratio::parse("."), None);
        assert_eq!(Ratio::parse("1e99"), None);
        assert_eq!(Ratio::parse("0e99"), Some(Ratio::int(0)));
    }

    #[test]
    fn non_terminating_fractions_round_correctly() {
        let third = Ratio::new(1, 3).unwrap();
        assert_eq!(third.to_f64(), 1.0 / 3.0);
        assert_eq!(Ratio::new(-2, 3).unwrap().to_f64(), -2.0 / 3.0);
        assert_eq!(Ratio::new(1, 7).unwrap().to_string(), "0.1428571428571428571428571428571428571428");
    }

    #[test]
    fn to_toml_keeps_integers_when_asked() {
        assert_eq!(Ratio::int(3).to_toml(true), toml::Value::Integer(3));
        assert_eq!(Ratio::int(3).to_toml(false), toml::Value::Float(3.0));
        assert_eq!(r("0.5").to_toml(true), toml::Value::Float(0.5));
    }

    #[test]
    fn extremes_do_not_panic() {
        let min = Ratio::int(-i128::MAX).checked_sub(Ratio::int(1)).unwrap();
        assert_eq!(min, Ratio::new(i128::MIN, 1).unwrap());
        assert_eq!(min.checked_neg(), None);
        assert_eq!(min.floor(), i128::MIN);
        assert!(min.to_string().starts_with("-1701411834604692317316873037158841057"));
        assert_eq!(min.checked_div(min), None, "1 / i128::MIN overflows");
        assert_eq!(Ratio::new(i128::MIN, i128::MIN), None, "the sign cannot be moved: overflow");
        assert_eq!(Ratio::int(i128::MAX).checked_add(Ratio::int(1)), None);
        assert_eq!(Ratio::int(i128::MAX).checked_mul(Ratio::int(2)), None);
        let tiny = Ratio::new(1, i128::MAX).unwrap().to_f64();
        assert!((tiny * 1.701_411_834_604_692_3e38 - 1.0).abs() < 1e-15, "{tiny}");
    }

    #[test]
    fn floor_rounds_down() {
        assert_eq!(r("2.5").floor(), 2);
        assert_eq!(r("-2.5").floor(), -3);
        assert_eq!(Ratio::int(4).floor(), 4);
    }

    #[test]
    fn expressions_follow_precedence() {
        let lookup = |k: &str| match k {
            "game.a" => Ok(r("0.35")),
            "attacker.rho" => Ok(r("1.1")),
            other => Err(format!("no {other}")),
        };
        let eval = |t: &str| Expr::parse(t).unwrap().eval(&lookup);
        assert_eq!(eval("1 - game.a").unwrap(), r("0.65"));
        assert_eq!(eval("1 + 2 * 3").unwrap(), Ratio::int(7));
        assert_eq!(eval("(1 + 2) * 3").unwrap(), Ratio::int(9));
        assert_eq!(eval("-2 - -3").unwrap(), Ratio::int(1));
        assert_eq!(eval("2 * attacker.rho / 4").unwrap(), r("0.55"));
        assert_eq!(eval("1e-3 * 2").unwrap(), r("0.002"));
        assert_eq!(eval("8 / 2 / 2").unwrap(), Ratio::int(2));
        assert_eq!(eval("1 / 0").unwrap_err(), "division by zero");
        assert_eq!(eval("game.x").unwrap_err(), "no game.x");
        assert_eq!(Expr::parse("1 - game.a * attacker.rho").unwrap().keys(), ["game.a", "attacker.rho"]);
    }

    #[test]
    fn bad_expressions_are_explained() {
        for (text, needle) in [
            ("", "empty"),
            ("1 +", "ends too early"),
            ("(1 + 2", "not closed"),
            ("1 + 2)", "unexpected `)`"),
            ("1 2", "missing between"),
            ("* 2", "left operand"),
            ("1 % 2", "unexpected character `%`"),
            ("1.2.3", "not a number"),
        ] {
            let e = Expr::parse(text).unwrap_err();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }
}
