//! The text of the equations, in the layout of [`crate::equation_layout`]: the
//! `EQUATIONS*` and `LINEAR_EQUATIONS*` constants of the `Model` implementation.

use super::super::derive::Built;
use crate::equation_layout::{linear_table, nonlinear_table, render, Format};

/// The equations as plain text and LaTeX, nonlinear and linearized.
pub struct EquationText {
    /// Lagrange's equations, plain text.
    pub plain: String,
    /// Lagrange's equations, LaTeX.
    pub latex: String,
    /// The linearized equations, plain text.
    pub linear_plain: String,
    /// The linearized equations, LaTeX.
    pub linear_latex: String,
}

/// Renders the derived equations.
pub fn equations(b: &mut Built) -> EquationText {
    let eq = &b.derived.equations;
    let nonlinear = nonlinear_table(&mut b.pool, eq);
    let linear = linear_table(&mut b.pool, eq, &b.derived.linear);
    EquationText {
        plain: render(&mut b.pool, &nonlinear, Format::Plain),
        latex: render(&mut b.pool, &nonlinear, Format::Latex),
        linear_plain: render(&mut b.pool, &linear, Format::Plain),
        linear_latex: render(&mut b.pool, &linear, Format::Latex),
    }
}
