//! Exact energy arithmetic for the players' budgets (paper Sec. 2.2, eqs. (3)-(4)).
//!
//! MODEL.md requires feasibility to be decided exactly: a decimal input means
//! its decimal value (1.1 is 11/10), so that kappa = rho = beta_strong allows
//! one strong attack at every step forever. Energies are therefore fixed-point
//! integers with [`SCALE`] units per unit of energy (18 decimal places), held
//! in an `i128`. Every input with at most 18 decimal places is represented
//! exactly, sums and integer multiples stay exact, and comparisons are integer
//! comparisons (cheap in the game-tree search).

use std::fmt;
use std::ops::{Add, AddAssign, Sub, SubAssign};

use thiserror::Error;

/// Number of decimal places an [`Energy`] keeps exactly.
pub const DECIMALS: u32 = 18;
/// Fixed-point units per unit of energy: `10^DECIMALS`.
pub const SCALE: i128 = 1_000_000_000_000_000_000;
/// The largest magnitude (in energy units) accepted as an input value.
/// It leaves room for `kappa + rho * K` over very long runs inside an `i128`.
pub const MAX_INPUT: i128 = 1_000_000_000_000_000; // 1e15

/// An exact amount of energy (fixed point, 18 decimal places).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Energy(i128);

/// Why a number could not be turned into an exact [`Energy`].
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum EnergyError {
    /// The value is NaN or infinite.
    #[error("must be a finite number")]
    NotFinite,
    /// The value has more decimal places than [`DECIMALS`].
    #[error("has more than {DECIMALS} decimal places and cannot be represented exactly")]
    TooPrecise,
    /// The value is larger in magnitude than [`MAX_INPUT`].
    #[error("is too large (at most 1e15 is accepted)")]
    TooLarge,
    /// The text is not a decimal number.
    #[error("is not a decimal number")]
    Syntax,
}

impl Energy {
    /// Zero energy.
    pub const ZERO: Energy = Energy(0);

    /// The raw fixed-point value (units of `1 / SCALE`).
    #[must_use]
    pub const fn raw(self) -> i128 {
        self.0
    }

    /// Builds an energy from raw fixed-point units.
    #[must_use]
    pub const fn from_raw(raw: i128) -> Self {
        Energy(raw)
    }

    /// An integer amount of energy.
    #[must_use]
    pub const fn from_int(v: i64) -> Self {
        Energy(v as i128 * SCALE)
    }

    /// Parses a plain decimal number such as `"2.6"`, `"-0.05"` or `"3"`
    /// (also `"1e-3"`), exactly.
    ///
    /// # Errors
    /// [`EnergyError`] when the text is not a number, has more than 18
    /// decimal places, or exceeds [`MAX_INPUT`].
    pub fn parse_decimal(text: &str) -> Result<Self, EnergyError> {
        let text = text.trim();
        let (mantissa, exp) = match text.find(['e', 'E']) {
            Some(pos) => {
                let exp: i32 = text[pos + 1..].parse().map_err(|_| EnergyError::Syntax)?;
                (&text[..pos], exp)
            }
            None => (text, 0),
        };
        let (negative, digits) = match mantissa.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int_part, frac_part) = digits.split_once('.').unwrap_or((digits, ""));
        if int_part.is_empty() && frac_part.is_empty() {
            return Err(EnergyError::Syntax);
        }
        if !int_part.bytes().chain(frac_part.bytes()).all(|b| b.is_ascii_digit()) {
            return Err(EnergyError::Syntax);
        }
        // value = all_digits * 10^(exp - frac_len)
        let all_digits = format!("{int_part}{frac_part}");
        let all_digits = all_digits.trim_start_matches('0');
        let frac_len = i32::try_from(frac_part.len()).map_err(|_| EnergyError::TooPrecise)?;
        let shift = exp - frac_len; // power of ten applied to the integer digits
        let mut digits_vec: Vec<u8> = all_digits.bytes().map(|b| b - b'0').collect();
        // Drop trailing zeros into the exponent so that "1.500" is as exact as "1.5".
        let mut shift = shift;
        while digits_vec.last() == Some(&0) {
            digits_vec.pop();
            shift += 1;
        }
        if digits_vec.is_empty() {
            return Ok(Energy::ZERO);
        }
        let decimals = i32::try_from(DECIMALS).unwrap_or(i32::MAX);
        if shift < -decimals {
            return Err(EnergyError::TooPrecise);
        }
        // raw = digits * 10^(shift + DECIMALS)
        let power = shift + decimals;
        if digits_vec.len() > 40 || power > 40 {
            return Err(EnergyError::TooLarge);
        }
        let mut raw: i128 = 0;
        for d in digits_vec {
            raw = raw.checked_mul(10).and_then(|r| r.checked_add(i128::from(d))).ok_or(EnergyError::TooLarge)?;
        }
        for _ in 0..power {
            raw = raw.checked_mul(10).ok_or(EnergyError::TooLarge)?;
        }
        if raw > MAX_INPUT * SCALE {
            return Err(EnergyError::TooLarge);
        }
        Ok(Energy(if negative { -raw } else { raw }))
    }

    /// The exact decimal value of a number read from a scenario file.
    ///
    /// A TOML float such as `1.1` arrives as the nearest `f64`; its shortest
    /// round-trip representation (`"1.1"`) is the decimal the user wrote
    /// whenever the literal has at most 15 significant digits, and that
    /// decimal is what is represented exactly.
    ///
    /// # Errors
    /// As [`Energy::parse_decimal`], plus [`EnergyError::NotFinite`].
    pub fn from_f64_literal(v: f64) -> Result<Self, EnergyError> {
        if !v.is_finite() {
            return Err(EnergyError::NotFinite);
        }
        Self::parse_decimal(&format!("{v}"))
    }

    /// Multiplies by a non-negative integer, `None` on overflow.
    #[must_use]
    pub fn checked_mul(self, k: u64) -> Option<Self> {
        self.0.checked_mul(i128::from(k)).map(Energy)
    }

    /// Multiplies by a non-negative integer, saturating at the `i128` bounds.
    #[must_use]
    pub fn saturating_mul(self, k: u64) -> Self {
        Energy(self.0.saturating_mul(i128::from(k)))
    }

    /// Adds, `None` on overflow.
    #[must_use]
    pub fn checked_add(self, other: Self) -> Option<Self> {
        self.0.checked_add(other.0).map(Energy)
    }

    /// How many whole multiples of `unit` fit in `self` (0 when `self < 0`).
    /// `unit` must be positive.
    #[must_use]
    pub fn units_of(self, unit: Energy) -> u64 {
        if self.0 <= 0 || unit.0 <= 0 {
            return 0;
        }
        u64::try_from(self.0 / unit.0).unwrap_or(u64::MAX)
    }

    /// `self / other` as a float (for reporting ratios, never for feasibility).
    #[must_use]
    #[expect(clippy::cast_precision_loss, reason = "reporting only")]
    pub fn ratio(self, other: Energy) -> f64 {
        self.0 as f64 / other.0 as f64
    }

    /// The nearest float (for reporting, never for feasibility).
    #[must_use]
    #[expect(clippy::cast_precision_loss, reason = "reporting only")]
    pub fn to_f64(self) -> f64 {
        self.0 as f64 / SCALE as f64
    }

    /// True when the amount is strictly below zero.
    #[must_use]
    pub const fn is_negative(self) -> bool {
        self.0 < 0
    }

    /// True when the amount is strictly above zero.
    #[must_use]
    pub const fn is_positive(self) -> bool {
        self.0 > 0
    }
}

impl Add for Energy {
    type Output = Energy;
    fn add(self, rhs: Energy) -> Energy {
        Energy(self.0 + rhs.0)
    }
}

impl Sub for Energy {
    type Output = Energy;
    fn sub(self, rhs: Energy) -> Energy {
        Energy(self.0 - rhs.0)
    }
}

impl AddAssign for Energy {
    fn add_assign(&mut self, rhs: Energy) {
        self.0 += rhs.0;
    }
}

impl SubAssign for Energy {
    fn sub_assign(&mut self, rhs: Energy) {
        self.0 -= rhs.0;
    }
}

/// Exact plain decimal: `2.6`, `-0.05`, `3` (never an exponent, never a
/// trailing zero).
impl fmt::Display for Energy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sign = if self.0 < 0 { "-" } else { "" };
        let abs = self.0.unsigned_abs();
        let scale = SCALE.unsigned_abs();
        let int = abs / scale;
        let frac = abs % scale;
        if frac == 0 {
            return write!(f, "{sign}{int}");
        }
        let frac = format!("{frac:018}");
        write!(f, "{sign}{int}.{}", frac.trim_end_matches('0'))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_exact() {
        let a = Energy::parse_decimal("1.1").unwrap();
        assert_eq!(a.raw(), 11 * SCALE / 10);
        assert_eq!(Energy::from_f64_literal(1.1).unwrap(), a);
        // 0.1 + 0.2 == 0.3 exactly, unlike f64.
        let s = Energy::from_f64_literal(0.1).unwrap() + Energy::from_f64_literal(0.2).unwrap();
        assert_eq!(s, Energy::parse_decimal("0.3").unwrap());
    }

    #[test]
    fn parses_exponents_and_signs() {
        assert_eq!(Energy::parse_decimal("1e-3").unwrap().to_string(), "0.001");
        assert_eq!(Energy::parse_decimal("2.5E2").unwrap().to_string(), "250");
        assert_eq!(Energy::parse_decimal("-0.050").unwrap().to_string(), "-0.05");
        assert_eq!(Energy::parse_decimal("+3").unwrap().to_string(), "3");
        assert_eq!(Energy::parse_decimal("0").unwrap(), Energy::ZERO);
        assert_eq!(Energy::parse_decimal("abc"), Err(EnergyError::Syntax));
        assert_eq!(Energy::parse_decimal("."), Err(EnergyError::Syntax));
        assert_eq!(Energy::parse_decimal("1e-19"), Err(EnergyError::TooPrecise));
        assert_eq!(Energy::parse_decimal("1e16"), Err(EnergyError::TooLarge));
        assert_eq!(Energy::from_f64_literal(f64::NAN), Err(EnergyError::NotFinite));
    }

    #[test]
    fn display_is_plain_decimal() {
        assert_eq!(Energy::from_int(0).to_string(), "0");
        assert_eq!(Energy::parse_decimal("2.6").unwrap().to_string(), "2.6");
        assert_eq!((Energy::parse_decimal("0.5").unwrap() - Energy::from_int(2)).to_string(), "-1.5");
        assert_eq!(Energy::from_raw(1).to_string(), "0.000000000000000001");
    }

    #[test]
    fn units_of_counts_whole_multiples() {
        let e = Energy::parse_decimal("2.6").unwrap();
        assert_eq!(e.units_of(Energy::from_int(1)), 2);
        assert_eq!(e.units_of(Energy::parse_decimal("1.3").unwrap()), 2);
        assert_eq!(Energy::from_int(-1).units_of(Energy::from_int(1)), 0);
    }
}
