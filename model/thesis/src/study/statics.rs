//! Table 7 under the run's inputs: the printed static and dynamic spring constants next to
//! the computed static constants and the 1-DOF stability threshold.

use super::model::ModelKind;
use super::Inputs;
use crate::case::CaseProperties;
use crate::data::{Table7Row, TABLE7};
use crate::helmet_study::{stability_threshold, StudyError};
use crate::statics::{static_spring_constant, static_spring_constants_4dof};

/// One row of Table 7 with the computed values, SI (N·m/rad).
#[derive(Debug, Clone, PartialEq)]
pub struct StaticsRow {
    /// The printed row (N·cm/rad).
    pub row: Table7Row,
    /// The case's combined properties.
    pub properties: CaseProperties,
    /// The thesis's stated 1-DOF static condition solved for beta.
    pub stated: f64,
    /// The 4-DOF static condition on the relative angle (negative: no zero-neutral spring
    /// holds the posture).
    pub four_dof: f64,
    /// The 1-DOF stability threshold `m_H g L_H cos theta_H0`.
    pub threshold_1dof: f64,
}

/// Table 7's rows under `inputs`.
pub fn statics_rows(inputs: &Inputs) -> Result<Vec<StaticsRow>, StudyError> {
    let a = &inputs.assumptions;
    TABLE7
        .iter()
        .map(|row| {
            let p = inputs.case_properties(row.case)?;
            Ok(StaticsRow {
                row: *row,
                stated: static_spring_constant(&p, a.gravity),
                four_dof: static_spring_constants_4dof(&p, a.gravity).0,
                threshold_1dof: stability_threshold(&p, ModelKind::OneDof, a)?,
                properties: p,
            })
        })
        .collect()
}
