//! Printers: plain text in the expression language (re-parseable), LaTeX, and common-factor
//! extraction so printed coefficients read like the thesis's bracketed groups.

mod factor;
mod latex;
mod plain;

pub use factor::Factored;
pub use latex::latex_symbol;

use crate::expr::{Id, Node, Pool};
use crate::number::{Number, Rational};

/// Deterministic float formatting (Rust's shortest round-trip form, always with a `.` or an
/// exponent so it re-parses as a float literal).
pub fn format_float(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// A term of a product split for printing: numerator and denominator factors.
pub(crate) struct Fraction {
    pub coeff: Number,
    pub num: Vec<Id>,
    pub den: Vec<Id>,
}

impl Fraction {
    /// Whether the coefficient is negative, and its magnitude: both printers write a negative
    /// product as `-` before the product of the magnitude.
    pub fn sign_and_magnitude(&self) -> (bool, Number) {
        let negative = self.coeff.is_negative();
        let magnitude = if negative {
            self.coeff.neg().unwrap_or(self.coeff)
        } else {
            self.coeff
        };
        (negative, magnitude)
    }
}

/// Precedence of a sum, the loosest operator either printer writes.
const SUM: u8 = 1;
/// Precedence of a product; a sum's terms stand at this level.
const PRODUCT: u8 = 2;

/// What is particular to a printer's format: how each node is written and which brackets group
/// an operand. The walk both formats share (bracketing by precedence, the order and signs of a
/// sum's terms) is written once, here, on top of them.
pub(crate) trait Syntax {
    /// The brackets around an operand that binds more loosely than its place requires.
    const BRACKETS: (&'static str, &'static str);

    /// `id` in this format, with the precedence of its top operator.
    fn expr_prec(p: &mut Pool, id: Id) -> (String, u8);

    /// `id` in a place that requires precedence `outer`, bracketed if it binds more loosely.
    fn expr(p: &mut Pool, id: Id, outer: u8) -> String {
        let (s, prec) = Self::expr_prec(p, id);
        if prec < outer {
            let (open, close) = Self::BRACKETS;
            format!("{open}{s}{close}")
        } else {
            s
        }
    }

    /// A sum's terms joined by ` + ` and ` - `, with the precedence of a sum. Positive terms
    /// come first: `b - a` rather than `-a + b`, so a listing's operations as written equal
    /// those of its evaluation shape (see `codegen::shape`). A negative first term gets a bare
    /// `-` (in the plain language `-a * b` parses as `(-a) * b`, the same value as `-(a * b)`).
    fn sum(p: &mut Pool, terms: &[Id]) -> (String, u8) {
        let mut c = terms.to_vec();
        c.sort_by_key(|&t| p.is_negative_form(t));
        let mut s = String::new();
        for (i, &t) in c.iter().enumerate() {
            let neg = p.is_negative_form(t);
            let shown = if neg { p.neg(t) } else { t };
            let body = Self::expr(p, shown, PRODUCT);
            if i == 0 {
                if neg {
                    s.push('-');
                }
            } else {
                s.push_str(if neg { " - " } else { " + " });
            }
            s.push_str(&body);
        }
        (s, SUM)
    }
}

impl Pool {
    pub(crate) fn fraction(&mut self, id: Id) -> Fraction {
        let (coeff, mono) = self.split_coeff(id);
        let mut num = Vec::new();
        let mut den = Vec::new();
        for f in self.factors(mono) {
            match self.node(f).clone() {
                Node::Pow(b, e) if e.is_negative() => {
                    let pe = e.neg().unwrap_or(Rational::ONE);
                    den.push(self.pow(b, pe));
                }
                _ => num.push(f),
            }
        }
        Fraction { coeff, num, den }
    }

    /// The expression in the plain expression language (parseable by [`crate::parse`]).
    pub fn to_plain(&mut self, id: Id) -> String {
        plain::Plain::expr(self, id, 0)
    }

    /// The expression as LaTeX math.
    pub fn to_latex(&mut self, id: Id) -> String {
        latex::Latex::expr(self, id, 0)
    }
}
