//! Plain-text printer: the expression language itself, so the output parses back.

use super::{Syntax, PRODUCT};
use crate::expr::{Id, Node, Pool};
use crate::number::{Number, Rational};

const UNARY: u8 = 3;
const POWER: u8 = 4;

fn number(n: Number) -> (String, u8) {
    match n {
        Number::Rational(r) if r.is_integer() => {
            let s = r.numer().to_string();
            let prec = if r.is_negative() { UNARY } else { POWER + 1 };
            (s, prec)
        }
        Number::Rational(r) => {
            let s = format!("{}/{}", r.numer(), r.denom());
            let prec = if r.is_negative() { UNARY } else { PRODUCT };
            (s, prec)
        }
        Number::Float(x) => {
            let s = super::format_float(x);
            let prec = if x < 0.0 { UNARY } else { POWER + 1 };
            (s, prec)
        }
    }
}

/// The plain-text format.
pub(crate) struct Plain;

impl Syntax for Plain {
    const BRACKETS: (&'static str, &'static str) = ("(", ")");

    fn expr_prec(p: &mut Pool, id: Id) -> (String, u8) {
        match p.node(id).clone() {
            Node::Rational(r) => number(Number::Rational(r)),
            Node::Float(b) => number(Number::Float(f64::from_bits(b))),
            Node::Symbol(s) => (p.symbol(s).source(), POWER + 1),
            Node::Func(f, a) => (format!("{}({})", f.name(), Plain::expr(p, a, 0)), POWER + 1),
            Node::Pow(b, e) => {
                if e == Rational::HALF {
                    return (format!("sqrt({})", Plain::expr(p, b, 0)), POWER + 1);
                }
                if e.is_negative() {
                    return product(p, id);
                }
                let base = Plain::expr(p, b, POWER + 1);
                let ex = if e.is_integer() {
                    e.numer().to_string()
                } else {
                    format!("({}/{})", e.numer(), e.denom())
                };
                (format!("{base}^{ex}"), POWER)
            }
            Node::Mul(_) => product(p, id),
            Node::Add(c) => Self::sum(p, &c),
        }
    }
}

fn product(p: &mut Pool, id: Id) -> (String, u8) {
    let fr = p.fraction(id);
    let (negative, mag) = fr.sign_and_magnitude();
    let mut parts: Vec<String> = Vec::new();
    let (num_coeff, den_coeff) = match mag {
        Number::Rational(r) if !r.is_integer() && !fr.den.is_empty() => {
            // `3/4 * a / c`: one folded constant, so the listing costs what it evaluates.
            parts.push(format!("{}/{}", r.numer(), r.denom()));
            (1, None)
        }
        Number::Rational(r) if !r.is_integer() => (r.numer(), Some(r.denom())),
        Number::Rational(r) => (r.numer(), None),
        Number::Float(_) => (0, None),
    };
    match mag {
        Number::Float(x) => parts.push(super::format_float(x)),
        _ if num_coeff != 1 || (fr.num.is_empty() && parts.is_empty()) => {
            parts.push(num_coeff.to_string())
        }
        _ => {}
    }
    for &f in &fr.num {
        parts.push(Plain::expr(p, f, PRODUCT + 1));
    }
    let mut s = parts.join(" * ");
    let mut dens: Vec<String> = Vec::new();
    if let Some(d) = den_coeff {
        dens.push(d.to_string());
    }
    for &f in &fr.den {
        dens.push(Plain::expr(p, f, PRODUCT + 1));
    }
    if !dens.is_empty() {
        let d = if dens.len() == 1 {
            dens.pop().unwrap_or_default()
        } else {
            format!("({})", dens.join(" * "))
        };
        s = format!("{s} / {d}");
    }
    if negative {
        (format!("-{s}"), UNARY)
    } else {
        (s, PRODUCT)
    }
}
