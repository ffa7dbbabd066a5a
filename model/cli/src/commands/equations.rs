//! `headneck equations`: the derived equations of motion or their linearization, of any
//! model.

use model::dynamic::Equations;
use thesis::study::{CaseModel, ModelKind, ModelVisitor};

use crate::args::EquationsArgs;
use crate::selection::{select, Selected};
use crate::CliError;

/// The equations the arguments ask for.
pub fn run(a: &EquationsArgs) -> Result<String, CliError> {
    let text = |e: Equations| pick(e, a.linear, a.latex).to_string();
    Ok(match select(&a.model, ModelKind::FourDof)? {
        Selected::Thesis(kind) => text(kind.visit(Texts)),
        Selected::Generic(g) => text(g.model().equations()),
    })
}

/// One of a model's four texts.
fn pick(e: Equations<'_>, linear: bool, latex: bool) -> &str {
    match (linear, latex) {
        (false, false) => e.plain,
        (false, true) => e.latex,
        (true, false) => e.linear_plain,
        (true, true) => e.linear_latex,
    }
}

/// A thesis model's four generated texts.
struct Texts;

impl ModelVisitor for Texts {
    type Output = Equations<'static>;

    fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
        self,
    ) -> Equations<'static>
    where
        M: CaseModel<N, C, K>,
    {
        Equations {
            plain: M::EQUATIONS,
            latex: M::EQUATIONS_LATEX,
            linear_plain: M::LINEAR_EQUATIONS,
            linear_latex: M::LINEAR_EQUATIONS_LATEX,
        }
    }
}
