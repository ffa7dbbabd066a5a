//! LaTeX printer: Greek letters, subscripts, dots for time derivatives, `\frac`.

use super::{Syntax, PRODUCT, SUM};
use crate::expr::{Func, Id, Node, Pool};
use crate::number::{Number, Rational};
use crate::symbol::{Symbol, SymbolKind};

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega",
];

fn word(w: &str) -> String {
    if GREEK.contains(&w) {
        format!("\\{w}")
    } else if w.chars().count() == 1 {
        w.to_string()
    } else {
        format!("\\mathrm{{{w}}}")
    }
}

/// LaTeX of a symbol: `theta_n` -> `\theta_{n}`, `i_yy_o` -> `i_{yy,o}`, a derivative
/// -> `\dot{..}` / `\ddot{..}`, an operating point -> subscript `0` appended.
pub fn latex_symbol(s: &Symbol) -> String {
    if let Some(tex) = &s.latex {
        // Dots go over the head of the symbol, before its sub- and superscripts.
        let cut = tex.find(['_', '^']).unwrap_or(tex.len());
        let (head, tail) = tex.split_at(cut);
        let body = match s.order {
            0 => tex.clone(),
            1 => format!("\\dot{{{head}}}{tail}"),
            2 => format!("\\ddot{{{head}}}{tail}"),
            k => format!("{{{tex}}}^{{({k})}}"),
        };
        return if s.kind == SymbolKind::OperatingPoint {
            format!("{{{body}}}_{{0}}")
        } else {
            body
        };
    }
    let mut parts = s.name.split('_').filter(|p| !p.is_empty());
    let head = parts.next().map(word).unwrap_or_default();
    let mut subs: Vec<String> = parts
        .map(|p| {
            if GREEK.contains(&p) {
                format!("\\{p}")
            } else {
                p.to_string()
            }
        })
        .collect();
    if s.kind == SymbolKind::OperatingPoint {
        subs.push("0".into());
    }
    let body = match s.order {
        0 => head,
        1 => format!("\\dot{{{head}}}"),
        2 => format!("\\ddot{{{head}}}"),
        k => format!("{head}^{{({k})}}"),
    };
    if subs.is_empty() {
        body
    } else {
        format!("{body}_{{{}}}", subs.join(","))
    }
}

const ATOM: u8 = 5;

fn number(n: Number) -> (String, u8) {
    match n {
        Number::Rational(r) if r.is_integer() => (r.numer().to_string(), ATOM),
        Number::Rational(r) => {
            let sign = if r.is_negative() { "-" } else { "" };
            (
                format!("{sign}\\frac{{{}}}{{{}}}", r.numer().abs(), r.denom()),
                PRODUCT,
            )
        }
        Number::Float(x) => (super::format_float(x), ATOM),
    }
}

fn func(p: &mut Pool, f: Func, a: Id, power: Option<String>) -> String {
    let name = match f {
        Func::Sin => "\\sin",
        Func::Cos => "\\cos",
        Func::Exp => "\\exp",
        Func::Ln => "\\ln",
    };
    let pw = power.map(|e| format!("^{{{e}}}")).unwrap_or_default();
    let simple = matches!(p.node(a), Node::Symbol(_));
    let arg = Latex::expr(p, a, ATOM);
    if simple {
        format!("{name}{pw} {arg}")
    } else {
        format!("{name}{pw}\\left({}\\right)", Latex::expr(p, a, 0))
    }
}

/// The LaTeX format.
pub(crate) struct Latex;

impl Syntax for Latex {
    const BRACKETS: (&'static str, &'static str) = ("\\left(", "\\right)");

    fn expr_prec(p: &mut Pool, id: Id) -> (String, u8) {
        match p.node(id).clone() {
            Node::Rational(r) => number(Number::Rational(r)),
            Node::Float(b) => number(Number::Float(f64::from_bits(b))),
            Node::Symbol(s) => (latex_symbol(p.symbol(s)), ATOM),
            Node::Func(f, a) => (func(p, f, a, None), PRODUCT + 1),
            Node::Pow(b, e) => {
                if e == Rational::HALF {
                    return (format!("\\sqrt{{{}}}", Latex::expr(p, b, 0)), ATOM);
                }
                if e.is_negative() {
                    return product(p, id);
                }
                let ex = if e.is_integer() {
                    e.numer().to_string()
                } else {
                    format!("{}/{}", e.numer(), e.denom())
                };
                if let Node::Func(f, a) = p.node(b).clone() {
                    if matches!(f, Func::Sin | Func::Cos) {
                        return (func(p, f, a, Some(ex)), PRODUCT + 1);
                    }
                }
                // `{L_N}^{2}`: a base with scripts is braced so the power applies to all of it.
                let base = Latex::expr(p, b, ATOM);
                let base = if base.contains(['_', '^']) {
                    format!("{{{base}}}")
                } else {
                    base
                };
                (format!("{base}^{{{ex}}}"), ATOM)
            }
            Node::Mul(_) => product(p, id),
            Node::Add(c) => Self::sum(p, &c),
        }
    }
}

fn product(p: &mut Pool, id: Id) -> (String, u8) {
    let fr = p.fraction(id);
    let (negative, mag) = fr.sign_and_magnitude();
    let (cn, cd) = match mag {
        Number::Rational(r) => (Some(r.numer()), r.denom()),
        Number::Float(_) => (None, 1),
    };
    let mut num: Vec<String> = Vec::new();
    match (mag, cn) {
        (Number::Float(x), _) => num.push(super::format_float(x)),
        (_, Some(n)) if n != 1 || fr.num.is_empty() => num.push(n.to_string()),
        _ => {}
    }
    for &f in &fr.num {
        num.push(Latex::expr(p, f, PRODUCT + 1));
    }
    let mut den: Vec<String> = Vec::new();
    if cd != 1 {
        den.push(cd.to_string());
    }
    for &f in &fr.den {
        den.push(Latex::expr(p, f, PRODUCT + 1));
    }
    let numer = if num.is_empty() {
        "1".to_string()
    } else {
        num.join(" ")
    };
    let body = if den.is_empty() {
        numer
    } else {
        format!("\\frac{{{numer}}}{{{}}}", den.join(" "))
    };
    if negative {
        (format!("-{body}"), SUM)
    } else {
        (body, PRODUCT)
    }
}
