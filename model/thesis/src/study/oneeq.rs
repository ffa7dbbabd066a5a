//! The thesis's program ONEEQ.FOR run on Table 7's rows, next to the consistent 1-DOF analysis
//! at the same spring constants.

use super::model::ModelKind;
use super::Inputs;
use crate::data::{HelmetCase, Table7Row, TABLE7};
use crate::helmet_study::{
    modes_at, stability_threshold, ModalPoint, OperatingPointKind, StudyError,
};
use crate::oneeq::{
    formula_resonance_hz, imaginary_peak, inputs_for, run, Entry, OneeqInputs, OneeqRow, OneeqTime,
};
use crate::units::n_cm_to_n_m;

/// One run of ONEEQ.FOR for a Table 7 row.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqRun {
    /// The row (its `dynamic_n_cm` is the program's `BTHETH`).
    pub row: Table7Row,
    /// How the properties were entered at the prompts.
    pub entry: Entry,
    /// What was entered.
    pub inputs: OneeqInputs,
    /// The program's time-domain data.
    pub time: OneeqTime,
    /// The program's printed output lines.
    pub rows: Vec<OneeqRow>,
}

impl OneeqRun {
    /// The first and last excitation frequency (Hz) at which the program's denominator
    /// changes sign (where its response is singular), or `None` if it never does.
    pub fn sign_change_band(&self) -> Option<(f64, f64)> {
        let t = &self.time;
        let mut band = t
            .frequencies
            .iter()
            .zip(&t.denominator_changes_sign)
            .filter(|(_, changes)| **changes)
            .map(|(f, _)| *f);
        let first = band.next()?;
        Some((first, band.next_back().unwrap_or(first)))
    }

    /// The resonance of the program's response formula, Hz, if `B22 > 0`.
    pub fn formula_resonance_hz(&self) -> Option<f64> {
        formula_resonance_hz(&self.inputs)
    }

    /// The frequency (Hz) and value of the largest imaginary part of the printed transfer.
    pub fn imaginary_peak(&self) -> Option<(f64, f64)> {
        imaginary_peak(&self.rows)
    }
}

/// ONEEQ.FOR for `row` under `inputs`, entered as `entry`.
pub fn oneeq_run(inputs: &Inputs, row: &Table7Row, entry: Entry) -> Result<OneeqRun, StudyError> {
    let p = inputs.case_properties(row.case)?;
    let entered = inputs_for(&p, row.dynamic_n_cm, entry);
    let (time, rows) = run(&entered).map_err(StudyError::Oneeq)?;
    Ok(OneeqRun {
        row: *row,
        entry,
        inputs: entered,
        time,
        rows,
    })
}

/// ONEEQ.FOR for every Table 7 row, each entered in every way of `entries` (row-major).
pub fn oneeq_runs(inputs: &Inputs, entries: &[Entry]) -> Result<Vec<OneeqRun>, StudyError> {
    TABLE7
        .iter()
        .flat_map(|row| entries.iter().map(move |e| oneeq_run(inputs, row, *e)))
        .collect()
}

/// The first Table 7 row of `case` (the center helmet has two).
pub fn first_table7_row(case: HelmetCase) -> Result<&'static Table7Row, StudyError> {
    TABLE7.iter().find(|r| r.case == case).ok_or_else(|| {
        StudyError::NotFound(format!("Table 7 has no row for the {} helmet", case.name()))
    })
}

/// A ONEEQ run next to the consistent 1-DOF analysis at the same spring constant.
#[derive(Debug, Clone, PartialEq)]
pub struct OneeqComparison {
    /// The program's run.
    pub run: OneeqRun,
    /// The consistent 1-DOF modes at Table 7's spring (geometric operating point).
    pub consistent: ModalPoint,
    /// The consistent 1-DOF stability threshold, N·m/rad.
    pub threshold: f64,
}

/// ONEEQ.FOR and the consistent 1-DOF analysis for every Table 7 row.
pub fn oneeq_comparison(inputs: &Inputs, entry: Entry) -> Result<Vec<OneeqComparison>, StudyError> {
    let a = &inputs.assumptions;
    TABLE7
        .iter()
        .map(|row| {
            let p = inputs.case_properties(row.case)?;
            let beta = n_cm_to_n_m(row.dynamic_n_cm);
            let geometric = OperatingPointKind::Geometric;
            Ok(OneeqComparison {
                run: oneeq_run(inputs, row, entry)?,
                consistent: modes_at(&p, ModelKind::OneDof, geometric, beta, a)?,
                threshold: stability_threshold(&p, ModelKind::OneDof, a)?,
            })
        })
        .collect()
}
