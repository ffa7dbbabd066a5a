//! Equations as text, in the layout of the thesis's Tables 3 and 4: per equation, the
//! acceleration terms, velocity products, dissipative terms, springs and gravity, excitation
//! terms and anything else, each term as `coefficient * variable` with the coefficient's common
//! factor pulled out (`m_h * len_n * len_h * (...)`). The order is canonical, so a snapshot diff
//! shows exactly which term changed.

use crate::expr::{Id, Pool, SymbolId};
use crate::lagrange::Equations;
use crate::linearize::Linearization;
use crate::symbol::SymbolKind;

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// The expression language (re-parseable terms).
    Plain,
    /// LaTeX, one `aligned` block per equation.
    Latex,
}

/// One term: a coefficient and the variable (or product of variables) it multiplies
/// (`None` for a term standing alone, such as gravity).
#[derive(Debug, Clone)]
pub struct Term {
    /// Coefficient.
    pub coefficient: Id,
    /// Variable part.
    pub variable: Option<Id>,
}

/// A named group of terms of one equation.
#[derive(Debug, Clone)]
pub struct Group {
    /// Group name (`acceleration`, `velocity products`, ...).
    pub name: &'static str,
    /// Terms in canonical order.
    pub terms: Vec<Term>,
}

/// One equation `sum of groups = 0`, labelled by its coordinate.
#[derive(Debug, Clone)]
pub struct Equation {
    /// The coordinate whose Lagrange equation this is.
    pub coordinate: SymbolId,
    /// Non-empty groups.
    pub groups: Vec<Group>,
}

impl Term {
    /// `coefficient * variable`.
    fn times(coefficient: Id, variable: Id) -> Term {
        Term {
            coefficient,
            variable: Some(variable),
        }
    }

    /// A term standing alone.
    fn alone(coefficient: Id) -> Term {
        Term {
            coefficient,
            variable: None,
        }
    }
}

fn push(groups: &mut Vec<Group>, name: &'static str, terms: Vec<Term>) {
    if !terms.is_empty() {
        groups.push(Group { name, terms });
    }
}

/// A group of the single term `value` standing alone, unless `value` is zero: like every
/// other group, an empty one is not listed.
fn push_alone(pool: &Pool, groups: &mut Vec<Group>, name: &'static str, value: Id) {
    if value != pool.zero() {
        push(groups, name, vec![Term::alone(value)]);
    }
}

/// One equation per coordinate, in order, with the groups `groups(i)` gives equation `i`.
fn per_coordinate(eq: &Equations, mut groups: impl FnMut(usize) -> Vec<Group>) -> Vec<Equation> {
    (0..eq.coordinates.len())
        .map(|i| Equation {
            groups: groups(i),
            coordinate: eq.coordinates[i],
        })
        .collect()
}

/// Splits `statics` into springs (terms linear in one coordinate with a coordinate-free
/// coefficient) and the rest (gravity, nonlinear springs).
fn statics_terms(pool: &mut Pool, statics: Id, coords: &[SymbolId]) -> (Vec<Term>, Vec<Term>) {
    let mut linear: Vec<Vec<Id>> = vec![Vec::new(); coords.len()];
    let mut rest = Vec::new();
    for t in pool.terms(statics) {
        let (_, mono) = pool.split_coeff(t);
        let mut hit = None;
        for f in pool.factors(mono) {
            if let Some(s) = pool.as_symbol(f) {
                if let Some(j) = coords.iter().position(|&c| c == s) {
                    hit = Some(j);
                }
            }
        }
        match hit {
            Some(j) => {
                let q = pool.sym(coords[j]);
                let inv = pool.powi(q, -1);
                let c = pool.mul(t, inv);
                if coords.iter().any(|&s| pool.contains(c, s)) {
                    rest.push(t);
                } else {
                    linear[j].push(c);
                }
            }
            None => rest.push(t),
        }
    }
    let mut springs = Vec::new();
    for (j, cs) in linear.into_iter().enumerate() {
        if !cs.is_empty() {
            let c = pool.sum(cs);
            let q = pool.sym(coords[j]);
            springs.push(Term::times(c, q));
        }
    }
    let rest = if rest.is_empty() {
        Vec::new()
    } else {
        vec![Term::alone(pool.sum(rest))]
    };
    (springs, rest)
}

/// Table 3's layout of derived nonlinear equations.
pub fn nonlinear_table(pool: &mut Pool, eq: &Equations) -> Vec<Equation> {
    let n = eq.coordinates.len();
    per_coordinate(eq, |i| {
        let mut groups = Vec::new();
        let zero = pool.zero();
        let acc: Vec<Term> = (0..n)
            .filter(|&j| eq.mass[i][j] != zero)
            .map(|j| Term::times(eq.mass[i][j], pool.sym(eq.accelerations[j])))
            .collect();
        push(&mut groups, "acceleration", acc);
        let vp: Vec<Term> = eq.velocity_products[i]
            .iter()
            .map(|(&(j, k), &c)| {
                let a = pool.sym(eq.velocities[j]);
                let b = pool.sym(eq.velocities[k]);
                Term::times(c, pool.mul(a, b))
            })
            .collect();
        push(&mut groups, "velocity products", vp);
        let gy: Vec<Term> = eq.gyroscopic[i]
            .iter()
            .map(|(&j, &c)| Term::times(c, pool.sym(eq.velocities[j])))
            .collect();
        push(&mut groups, "gyroscopic", gy);
        let diss = linear_terms(pool, eq.dissipative[i], &eq.velocities);
        push(&mut groups, "dissipation", diss);
        let (springs, gravity) = statics_terms(pool, eq.statics[i], &eq.coordinates);
        push(&mut groups, "springs", springs);
        push(&mut groups, "gravity and other static terms", gravity);
        let ex: Vec<Term> = eq.excitation[i]
            .iter()
            .map(|(&s, &c)| Term::times(c, pool.sym(s)))
            .collect();
        push(&mut groups, "excitation", ex);
        push_alone(pool, &mut groups, "other", eq.other[i]);
        groups
    })
}

/// Terms of `e` linear in the given variables (coefficients free of them), the rest alone.
fn linear_terms(pool: &mut Pool, e: Id, vars: &[SymbolId]) -> Vec<Term> {
    if e == pool.zero() {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut remainder = e;
    for &v in vars {
        let c = pool.diff(e, v);
        let c = pool.simplify(c);
        if c == pool.zero() || pool.contains(c, v) {
            continue;
        }
        let x = pool.sym(v);
        let cx = pool.mul(c, x);
        let ncx = pool.neg(cx);
        remainder = pool.add(remainder, ncx);
        remainder = pool.simplify(remainder);
        out.push(Term::times(c, x));
    }
    if remainder != pool.zero() {
        out.push(Term::alone(remainder));
    }
    out
}

/// Table 4's layout of the linearized equations
/// `M0 dq'' + C0 dq' + K0 dq + B0 a + r0 = 0` (`dq` written as the coordinate itself).
pub fn linear_table(pool: &mut Pool, eq: &Equations, lin: &Linearization) -> Vec<Equation> {
    let zero = pool.zero();
    let matrix_terms = |pool: &mut Pool, row: &[Id], vars: &[SymbolId]| -> Vec<Term> {
        row.iter()
            .zip(vars)
            .filter(|(&c, _)| c != zero)
            .map(|(&c, &v)| Term::times(c, pool.sym(v)))
            .collect()
    };
    per_coordinate(eq, |i| {
        let mut groups = Vec::new();
        let g = matrix_terms(pool, &lin.m0[i], &eq.accelerations);
        push(&mut groups, "acceleration (M0)", g);
        let g = matrix_terms(pool, &lin.c0[i], &eq.velocities);
        push(&mut groups, "velocity (C0)", g);
        let g = matrix_terms(pool, &lin.k0[i], &eq.coordinates);
        push(&mut groups, "stiffness (K0)", g);
        let g = matrix_terms(pool, &lin.b0[i], &lin.channel_accelerations);
        push(&mut groups, "excitation (B0)", g);
        push_alone(pool, &mut groups, "static residual (r0)", lin.r0[i]);
        groups
    })
}

fn coefficient_text(pool: &mut Pool, c: Id, fmt: Format) -> (String, bool) {
    let f = pool.factor_common(c);
    let print = |pool: &mut Pool, e: Id| match fmt {
        Format::Plain => pool.to_plain(e),
        Format::Latex => pool.to_latex(e),
    };
    if f.rest == pool.one() || pool.terms(f.rest).len() < 2 {
        let neg = pool.is_negative_form(c);
        let shown = if neg { pool.neg(c) } else { c };
        return (print(pool, shown), neg);
    }
    let neg = pool.is_negative_form(f.common);
    let common = if neg { pool.neg(f.common) } else { f.common };
    let rest = print(pool, f.rest);
    let group = match fmt {
        Format::Plain => format!("({rest})"),
        Format::Latex => format!("\\left[{rest}\\right]"),
    };
    if common == pool.one() {
        (group, neg)
    } else if pool.terms(f.rest).len() >= 2 && common == pool.int(-1) {
        (group, true)
    } else {
        let sep = if fmt == Format::Plain { " * " } else { " " };
        (format!("{}{sep}{group}", print(pool, common)), neg)
    }
}

/// Renders equations in a format.
pub fn render(pool: &mut Pool, table: &[Equation], fmt: Format) -> String {
    let mut s = String::new();
    for eqn in table {
        let sym = pool.symbol(eqn.coordinate).clone();
        match fmt {
            Format::Plain => s.push_str(&format!("{}:\n", sym.source())),
            Format::Latex => s.push_str(&format!(
                "% {}\n\\begin{{aligned}}\n{}:\\quad",
                sym.source(),
                crate::print::latex_symbol(&sym)
            )),
        }
        let mut first_line = true;
        for g in &eqn.groups {
            if fmt == Format::Plain {
                s.push_str(&format!("  # {}\n", g.name));
            }
            for t in &g.terms {
                let (coef, neg) = coefficient_text(pool, t.coefficient, fmt);
                let var = t.variable.map(|v| match fmt {
                    Format::Plain => pool.to_plain(v),
                    Format::Latex => pool.to_latex(v),
                });
                let sign = if neg { "-" } else { "+" };
                let body = match (var, coef.as_str()) {
                    (Some(v), "1") => v,
                    (Some(v), c) => match fmt {
                        Format::Plain => format!("{c} * {v}"),
                        Format::Latex => format!("{c}\\,{v}"),
                    },
                    (None, c) => c.to_string(),
                };
                match fmt {
                    Format::Plain => s.push_str(&format!("  {sign} {body}\n")),
                    Format::Latex => {
                        if !first_line {
                            s.push_str(" \\\\\n  &");
                        } else {
                            s.push_str(" &");
                        }
                        s.push_str(&format!(" {sign} {body}"));
                    }
                }
                first_line = false;
            }
        }
        match fmt {
            Format::Plain => s.push_str("  = 0\n\n"),
            Format::Latex => s.push_str(" = 0\n\\end{aligned}\n\n"),
        }
    }
    s
}

/// Whether a symbol is an excitation acceleration (for callers grouping terms).
pub fn is_base_acceleration(pool: &Pool, s: SymbolId) -> bool {
    let sym = pool.symbol(s);
    sym.kind == SymbolKind::Excitation && sym.order == 2
}
