//! The resolved inputs of a study: the assumptions, Table 5's aviator and Table 6's helmets,
//! each possibly overridden (the command line reads overrides from a parameter file; this
//! crate only holds the result).

use crate::case::{properties_with, Assumptions, CaseProperties};
use crate::data::{Aviator, Helmet, HelmetCase, AVIATOR_50TH};
use crate::helmet_study::StudyError;

/// The resolved inputs of a run: assumptions, aviator, and the five helmets.
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    /// Assumptions.
    pub assumptions: Assumptions,
    /// Table 5, possibly overridden.
    pub aviator: Aviator,
    /// Table 6, possibly overridden, one per case in [`HelmetCase::ALL`]'s order.
    pub helmets: [Helmet; 5],
}

impl Default for Inputs {
    /// The thesis's data as printed with the default assumptions.
    fn default() -> Self {
        Inputs {
            assumptions: Assumptions::default(),
            aviator: AVIATOR_50TH,
            helmets: HelmetCase::ALL.map(HelmetCase::helmet),
        }
    }
}

impl Inputs {
    /// The helmet of `case`.
    pub fn helmet(&self, case: HelmetCase) -> &Helmet {
        &self.helmets[case as usize]
    }

    /// The helmet of `case`, to override.
    pub fn helmet_mut(&mut self, case: HelmetCase) -> &mut Helmet {
        &mut self.helmets[case as usize]
    }

    /// The combined properties of `case` under these inputs (non-physical data is an error
    /// that names the case).
    pub fn case_properties(&self, case: HelmetCase) -> Result<CaseProperties, StudyError> {
        properties_with(&self.aviator, self.helmet(case), &self.assumptions)
            .map_err(|source| StudyError::Case { case, source })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::combine::PropertyError;
    use std::error::Error;

    #[test]
    fn a_non_physical_helmet_names_its_case_and_keeps_the_cause() {
        let mut inputs = Inputs::default();
        inputs.helmet_mut(HelmetCase::Side).mass_kg = -1.0;
        assert!(inputs.case_properties(HelmetCase::Center).is_ok());
        let e = inputs.case_properties(HelmetCase::Side).unwrap_err();
        assert!(e.to_string().starts_with("helmet case `side`: "), "{e}");
        let cause = e.source().expect("the property error");
        assert_eq!(cause.to_string(), PropertyError::Mass(-1.0).to_string());
    }
}
