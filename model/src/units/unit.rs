//! Units written as text (`kg*m^2`, `N * m / rad`, `m/s^2`, `1/s`, `deg`): parsed into their
//! dimension and their factor to SI.
//!
//! ```text
//! unit   := term (op term)*          op: `*`, `·`, `.`, a space (multiply) or `/` (divide
//!                                    the next term only: `a/b*c` is `(a/b) c`)
//! term   := atom power? | "(" unit ")" power?
//! power  := "^" ("-" | "+")? digits | "²" | "³" | digits    (`s2` is `s^2`)
//! atom   := kg | m | cm | mm | s | ms | N | J | rad | deg | Hz | g | 1 | Nm | Ncm
//! ```
//!
//! Atoms are read without regard to case (no two differ by case alone). `g` is standard
//! gravity, 9.80665 m/s^2 (`0.5g`), not the gram; `Nm` and `Ncm` are N*m and N*cm.

use std::fmt;

use super::dimension::Dimension;

/// Standard gravity, m/s^2 (the unit `g`).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// A unit: its dimension and the factor that turns a value in it into SI
/// (`value_si = value * factor`), with the text it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// The dimension.
    pub dimension: Dimension,
    /// SI value of one of this unit.
    pub factor: f64,
    /// The unit as written, spaces removed (`N*m/rad`); `1` for no unit.
    pub written: String,
}

/// Why a unit could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnitError {
    /// The text.
    pub text: String,
    /// What is wrong with it.
    pub reason: String,
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}` is not a unit: {}", self.text, self.reason)
    }
}

impl std::error::Error for UnitError {}

/// The atoms: spelling (lower case), dimension, factor to SI.
const ATOMS: &[(&str, Dimension, f64)] = &[
    ("kg", Dimension::MASS, 1.0),
    ("m", Dimension::LENGTH, 1.0),
    ("cm", Dimension::LENGTH, 0.01),
    ("mm", Dimension::LENGTH, 0.001),
    ("s", Dimension::TIME, 1.0),
    ("ms", Dimension::TIME, 0.001),
    ("n", Dimension::FORCE, 1.0),
    ("j", Dimension::ENERGY, 1.0),
    ("nm", Dimension::ENERGY, 1.0),
    ("ncm", Dimension::ENERGY, 0.01),
    ("rad", Dimension::ANGLE, 1.0),
    ("deg", Dimension::ANGLE, std::f64::consts::PI / 180.0),
    ("hz", Dimension::FREQUENCY, 1.0),
    ("g", Dimension::ACCELERATION, STANDARD_GRAVITY_M_S2),
    ("1", Dimension::NONE, 1.0),
];

/// The atoms as a person writes them, for messages.
pub const ATOM_LIST: &str = "kg, m, cm, mm, s, ms, N, J, Nm, Ncm, rad, deg, Hz, g (9.80665 m/s^2)";

impl Unit {
    /// No unit: a dimensionless number.
    pub fn none() -> Unit {
        Unit {
            dimension: Dimension::NONE,
            factor: 1.0,
            written: "1".into(),
        }
    }

    /// Reads a unit (see the module documentation).
    pub fn parse(text: &str) -> Result<Unit, UnitError> {
        let error = |reason: String| UnitError {
            text: text.trim().to_string(),
            reason,
        };
        let chars: Vec<char> = text.trim().chars().collect();
        if chars.is_empty() {
            return Err(error("it is empty".into()));
        }
        let mut p = Parser { chars, pos: 0 };
        let (dimension, factor) = p.unit().map_err(error)?;
        p.skip_spaces();
        if p.pos < p.chars.len() {
            return Err(error(format!(
                "unexpected `{}` (units are {ATOM_LIST}, joined by `*` and `/`, with `^` powers)",
                p.chars[p.pos]
            )));
        }
        Ok(Unit {
            dimension,
            factor,
            written: text.chars().filter(|c| !c.is_whitespace()).collect(),
        })
    }

    /// A column-name suffix for the unit, from its spelling: atoms in lower case joined by
    /// `_`, powers as digits, what follows a `/` after `_per_` (`N*m*s/rad` ->
    /// `_n_m_s_per_rad`, `kg*m^2` -> `_kg_m2`, `1/s` -> `_per_s`); empty for no unit.
    pub fn suffix(&self) -> String {
        suffix_of(&self.written)
    }
}

/// See [`Unit::suffix`].
fn suffix_of(written: &str) -> String {
    let mut numerator: Vec<String> = Vec::new();
    let mut denominator: Vec<String> = Vec::new();
    let mut divide = false;
    let mut word = String::new();
    let flush = |word: &mut String, divide: bool, num: &mut Vec<String>, den: &mut Vec<String>| {
        if !word.is_empty() && word != "1" {
            if divide {
                den.push(std::mem::take(word));
            } else {
                num.push(std::mem::take(word));
            }
        }
        word.clear();
    };
    for c in written.chars() {
        match c {
            '*' | '·' | '.' | '(' | ')' => {
                flush(&mut word, divide, &mut numerator, &mut denominator);
                divide = false;
            }
            '/' => {
                flush(&mut word, divide, &mut numerator, &mut denominator);
                divide = true;
            }
            '^' | '+' => {}
            '-' => word.push_str("minus"),
            '²' => word.push('2'),
            '³' => word.push('3'),
            c => word.push(c.to_ascii_lowercase()),
        }
    }
    flush(&mut word, divide, &mut numerator, &mut denominator);
    let mut s = String::new();
    for n in &numerator {
        s.push('_');
        s.push_str(n);
    }
    if !denominator.is_empty() {
        s.push_str("_per");
        for d in &denominator {
            s.push('_');
            s.push_str(d);
        }
    }
    s
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
}

impl Parser {
    fn skip_spaces(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    /// `term (op term)*`.
    fn unit(&mut self) -> Result<(Dimension, f64), String> {
        let (mut dim, mut factor) = self.term()?;
        loop {
            let before = self.pos;
            self.skip_spaces();
            let spaced = self.pos > before;
            let divide = match self.peek() {
                Some('*' | '·' | '.') => {
                    self.pos += 1;
                    false
                }
                Some('/') => {
                    self.pos += 1;
                    true
                }
                // a space between two terms multiplies (`kg m^2`)
                Some(c) if spaced && (c.is_alphanumeric() || c == '(') => false,
                _ => {
                    self.pos = before;
                    return Ok((dim, factor));
                }
            };
            self.skip_spaces();
            let (d, f) = self.term()?;
            let overflow = || "its exponents are too large".to_string();
            if divide {
                dim = dim.per(d).ok_or_else(overflow)?;
                factor /= f;
            } else {
                dim = dim.times(d).ok_or_else(overflow)?;
                factor *= f;
            }
        }
    }

    /// `atom power?` or `( unit ) power?`.
    fn term(&mut self) -> Result<(Dimension, f64), String> {
        self.skip_spaces();
        let (dim, factor) = match self.peek() {
            Some('(') => {
                self.pos += 1;
                let inner = self.unit()?;
                self.skip_spaces();
                if self.peek() != Some(')') {
                    return Err("a `(` is not closed".into());
                }
                self.pos += 1;
                inner
            }
            Some(c) if c.is_alphabetic() || c == '1' => self.atom()?,
            Some(c) => {
                return Err(format!(
                    "expected a unit, found `{c}` (units are {ATOM_LIST})"
                ))
            }
            None => return Err("it ends where a unit is expected".into()),
        };
        // `m ^ 2` (the token spelling of a declaration) as `m^2`
        let before = self.pos;
        self.skip_spaces();
        if self.peek() != Some('^') {
            self.pos = before;
        }
        let n = self.power()?;
        if n == 1 {
            return Ok((dim, factor));
        }
        let dim = dim.powi(n).ok_or("its exponents are too large")?;
        Ok((dim, factor.powi(n)))
    }

    /// The letters of an atom (and `1`), looked up.
    fn atom(&mut self) -> Result<(Dimension, f64), String> {
        let start = self.pos;
        if self.peek() == Some('1') {
            self.pos += 1;
        } else {
            while self.peek().is_some_and(|c| c.is_alphabetic()) {
                self.pos += 1;
            }
        }
        let word: String = self.chars[start..self.pos].iter().collect();
        let key = word.to_lowercase();
        match ATOMS.iter().find(|(name, _, _)| *name == key) {
            Some(&(_, dim, factor)) => Ok((dim, factor)),
            None => Err(format!("`{word}` is not a unit this reads ({ATOM_LIST})")),
        }
    }

    /// An optional integer power: `^-2`, `^3`, `²`, `³`, or digits right after an atom.
    fn power(&mut self) -> Result<i32, String> {
        match self.peek() {
            Some('²') => {
                self.pos += 1;
                Ok(2)
            }
            Some('³') => {
                self.pos += 1;
                Ok(3)
            }
            Some('^') => {
                self.pos += 1;
                self.skip_spaces();
                let sign = match self.peek() {
                    Some('-') => {
                        self.pos += 1;
                        -1
                    }
                    Some('+') => {
                        self.pos += 1;
                        1
                    }
                    _ => 1,
                };
                self.skip_spaces();
                let n = self.digits().ok_or("`^` needs an integer power")?;
                Ok(sign * n)
            }
            Some(c) if c.is_ascii_digit() => {
                self.digits().ok_or_else(|| "a power is too large".into())
            }
            _ => Ok(1),
        }
    }

    fn digits(&mut self) -> Option<i32> {
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        if start == self.pos {
            return None;
        }
        let s: String = self.chars[start..self.pos].iter().collect();
        s.parse::<i32>().ok().filter(|n| *n <= 64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(s: &str) -> Unit {
        Unit::parse(s).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_declared_units_of_the_models_parse() {
        assert_eq!(unit("kg * m ^ 2").dimension, Dimension::INERTIA);
        assert_eq!(
            unit("N * m / rad").dimension,
            Dimension::ROTATIONAL_STIFFNESS
        );
        assert_eq!(
            unit("N * m * s / rad").dimension,
            Dimension::ROTATIONAL_DAMPING
        );
        assert_eq!(unit("m / s^2").dimension, Dimension::ACCELERATION);
        assert_eq!(unit("rad").dimension, Dimension::ANGLE);
        assert_eq!(unit("1/s").dimension, Dimension::FREQUENCY);
        assert_eq!(unit("N/m").dimension, Dimension::STIFFNESS);
        assert_eq!(unit("N*s/m").dimension, Dimension::DAMPING);
    }

    #[test]
    fn factors_spellings_and_powers() {
        let k = unit("N*cm/rad");
        assert_eq!(k.dimension, Dimension::ROTATIONAL_STIFFNESS);
        assert!((k.factor - 0.01).abs() < 1e-18);
        assert_eq!(
            unit("Ncm/rad"),
            Unit {
                written: "Ncm/rad".into(),
                ..k.clone()
            }
        );
        assert_eq!(unit("kg·cm²").factor, 1e-4);
        assert_eq!(unit("kg cm^2").dimension, Dimension::INERTIA);
        assert_eq!(unit("m/s2").dimension, Dimension::ACCELERATION);
        assert_eq!(unit("m*s^-2").dimension, Dimension::ACCELERATION);
        assert_eq!(unit("g").factor, STANDARD_GRAVITY_M_S2);
        assert_eq!(unit("deg").factor, std::f64::consts::PI / 180.0);
        assert_eq!(unit("N*m/(rad*s)").dimension, Dimension::new(1, 2, -3, -1));
        // `/` divides the next term only
        assert_eq!(unit("kg/m*s").dimension, Dimension::new(1, -1, 1, 0));
        assert_eq!(unit("1").dimension, Dimension::NONE);
        assert_eq!(unit("HZ").dimension, Dimension::FREQUENCY);
    }

    #[test]
    fn mistakes_say_what_is_wrong() {
        for (bad, says) in [
            ("", "empty"),
            ("furlong", "`furlong` is not a unit"),
            ("kg*", "ends where a unit"),
            ("kg^", "integer power"),
            ("(kg", "not closed"),
            ("kg)", "unexpected `)`"),
            ("m^99", "integer power"),
            ("kg^64^64", "unexpected"),
        ] {
            let e = Unit::parse(bad).unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn suffixes() {
        assert_eq!(unit("N * m * s / rad").suffix(), "_n_m_s_per_rad");
        assert_eq!(unit("kg*m^2").suffix(), "_kg_m2");
        assert_eq!(unit("1/s").suffix(), "_per_s");
        assert_eq!(unit("N/m").suffix(), "_n_per_m");
        assert_eq!(unit("m/s^-2").suffix(), "_m_per_sminus2");
        assert_eq!(Unit::none().suffix(), "");
    }
}

/// The unit a key or column suffix names (`_cm`, `_n_cm_per_rad`, `_kg_m2`, `_per_s`): the
/// convention's suffixes first (so `_m_s2` is m/s^2, as the convention spells it), then any
/// suffix [`Unit::suffix`] writes: atoms joined by `_`, a trailing digit a power, what follows
/// `_per_` divided. `None` when it names no unit.
pub fn unit_of_suffix(suffix: &str) -> Option<Unit> {
    if let Some(c) = super::convention::CONVENTION
        .iter()
        .find(|c| !c.suffix.is_empty() && c.suffix == suffix)
    {
        return Unit::parse(c.written).ok();
    }
    let body = suffix.strip_prefix('_')?;
    let (num, den) = match body.split_once("per") {
        Some((n, d)) => (n.trim_end_matches('_'), Some(d.trim_start_matches('_'))),
        None => (body, None),
    };
    let term = |t: &str| -> Option<String> {
        let split = t.find(|c: char| c.is_ascii_digit()).unwrap_or(t.len());
        let (atom, power) = t.split_at(split);
        if atom.is_empty() || !power.chars().all(|c| c.is_ascii_digit()) {
            return None;
        }
        Some(if power.is_empty() {
            atom.to_string()
        } else {
            format!("{atom}^{power}")
        })
    };
    let join = |part: &str| -> Option<String> {
        part.split('_')
            .filter(|t| !t.is_empty())
            .map(term)
            .collect::<Option<Vec<_>>>()
            .map(|v| v.join("*"))
    };
    let n = join(num)?;
    let written = match den {
        Some(d) => {
            let d = join(d)?;
            if d.is_empty() {
                return None;
            }
            let n = if n.is_empty() { "1".to_string() } else { n };
            format!("{n}/({d})")
        }
        None if n.is_empty() => return None,
        None => n,
    };
    Unit::parse(&written).ok()
}

#[cfg(test)]
mod suffix_tests {
    use super::*;

    #[test]
    fn suffixes_name_units() {
        let dim = |s: &str| unit_of_suffix(s).map(|u| u.dimension);
        assert_eq!(dim("_cm"), Some(Dimension::LENGTH));
        assert_eq!(dim("_m_s2"), Some(Dimension::ACCELERATION));
        assert_eq!(dim("_n_cm_per_rad"), Some(Dimension::ROTATIONAL_STIFFNESS));
        assert_eq!(dim("_n_m_per_rad"), Some(Dimension::ROTATIONAL_STIFFNESS));
        assert_eq!(dim("_kg_m2"), Some(Dimension::INERTIA));
        assert_eq!(dim("_per_s"), Some(Dimension::FREQUENCY));
        assert_eq!(dim("_n_s_per_m"), Some(Dimension::DAMPING));
        assert_eq!(dim("_deg"), Some(Dimension::ANGLE));
        assert_eq!(unit_of_suffix("_n_m_per_rad").unwrap().factor, 1.0);
        assert!((unit_of_suffix("_n_cm_per_rad").unwrap().factor - 0.01).abs() < 1e-18);
        for bad in ["", "_", "_furlong", "_per", "cm", "_theta_n_cm"] {
            assert!(unit_of_suffix(bad).is_none(), "{bad}");
        }
        // every suffix the writer makes reads back as its unit
        for u in [
            "N * m * s / rad",
            "kg*m^2",
            "1/s",
            "N/m",
            "kg*cm^2",
            "m/s^2",
        ] {
            let unit = Unit::parse(u).unwrap();
            let back = unit_of_suffix(&unit.suffix()).unwrap();
            assert_eq!(back.dimension, unit.dimension, "{u}");
            assert!((back.factor / unit.factor - 1.0).abs() < 1e-12, "{u}");
        }
    }
}
