//! Extraction of the common factor of a sum, for printing coefficients as the thesis does:
//! `m_H L_N L_H [cos θ_N cos θ_H cos(φ_N − φ_H) + sin θ_N sin θ_H]`.

use std::collections::HashMap;

use crate::expr::{Id, Pool};
use crate::number::{Number, Rational};

/// A sum written as `common * rest`, where `common` is the largest monomial (with the integer
/// content of the coefficients) dividing every term.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Factored {
    /// The common factor (`1` if none).
    pub common: Id,
    /// The remaining sum (`id` itself if nothing was extracted).
    pub rest: Id,
}

fn gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a as i64
}

impl Pool {
    /// Splits `id` into common factor and rest; a single term is all common factor.
    pub fn factor_common(&mut self, id: Id) -> Factored {
        let terms = self.terms(id);
        if terms.len() < 2 {
            return Factored {
                common: id,
                rest: self.one(),
            };
        }
        // Minimum positive exponent of each base present in every term.
        let mut mins: Option<HashMap<Id, Rational>> = None;
        let mut content: Option<i64> = None;
        let mut all_integer = true;
        for &t in &terms {
            let (c, mono) = self.split_coeff(t);
            match c {
                Number::Rational(r) if r.is_integer() => {
                    content = Some(match content {
                        None => r.numer(),
                        Some(g) => gcd(g, r.numer()),
                    })
                }
                _ => all_integer = false,
            }
            let here: HashMap<Id, Rational> = self
                .factors(mono)
                .into_iter()
                .map(|f| self.base_exp(f))
                .filter(|(_, e)| !e.is_negative())
                .collect();
            mins = Some(match mins {
                None => here,
                Some(m) => m
                    .into_iter()
                    .filter_map(|(b, e)| here.get(&b).map(|&h| (b, e.min(h))))
                    .collect(),
            });
        }
        let mut common_factors: Vec<Id> = Vec::new();
        if all_integer {
            if let Some(g) = content.filter(|&g| g > 1) {
                common_factors.push(self.int(g));
            }
        }
        let mut bases: Vec<(Id, Rational)> = mins.unwrap_or_default().into_iter().collect();
        // The map's order is discarded: the structural order decides.
        bases.sort_by(|a, b| self.cmp(a.0, b.0));
        for (b, e) in bases {
            common_factors.push(self.pow(b, e));
        }
        let common = self.product(common_factors);
        if common == self.one() {
            if terms.iter().all(|&t| self.is_negative_form(t)) {
                let m1 = self.int(-1);
                let rest = self.neg(id);
                return Factored { common: m1, rest };
            }
            return Factored { common, rest: id };
        }
        let inv = self.powi(common, -1);
        let divided: Vec<Id> = terms.into_iter().map(|t| self.mul(t, inv)).collect();
        let rest = self.sum(divided);
        // `-(a + b)` rather than `(-a - b)`: a sign shared by every term joins the factor.
        if self.terms(rest).iter().all(|&t| self.is_negative_form(t)) {
            let common = self.neg(common);
            let rest = self.neg(rest);
            return Factored { common, rest };
        }
        Factored { common, rest }
    }
}
