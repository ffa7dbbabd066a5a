//! `headneck statics`: Table 7 next to the computed static spring constants.

use thesis::study::{statics_rows, Inputs};
use thesis::units::n_m_to_n_cm;

use crate::table::{num, Table};
use crate::CliError;

/// Table 7 next to the computed static constants and the 1-DOF stability threshold.
pub fn table(inp: &Inputs) -> Result<Table, CliError> {
    let mut t = Table::new(&[
        "case",
        "treatment",
        "printed_static_n_cm_per_rad",
        "computed_static_n_cm_per_rad",
        "computed_4dof_n_cm_per_rad",
        "printed_dynamic_n_cm_per_rad",
        "stability_threshold_1dof_n_cm_per_rad",
    ]);
    for r in statics_rows(inp)? {
        t.push(vec![
            r.row.case.name().into(),
            r.row.treatment.into(),
            num(r.row.static_n_cm, 1),
            num(n_m_to_n_cm(r.stated), 1),
            num(n_m_to_n_cm(r.four_dof), 1),
            num(r.row.dynamic_n_cm, 1),
            num(n_m_to_n_cm(r.threshold_1dof), 1),
        ]);
    }
    Ok(t)
}
