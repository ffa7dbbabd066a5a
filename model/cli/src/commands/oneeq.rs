//! `headneck oneeq`: the thesis's program ONEEQ.FOR for Table 7's rows, next to the consistent
//! 1-DOF analysis.

use thesis::oneeq::{format_printed, format_table, Entry};
use thesis::study::{oneeq_comparison, Inputs, OneeqComparison};
use thesis::units::n_m_to_n_cm;

use crate::args::{EntryArg, OneeqArgs};
use crate::output::emit;
use crate::table::{num, Table};
use crate::CliError;

/// Runs `oneeq`.
pub fn run(a: &OneeqArgs, inp: &Inputs) -> Result<String, CliError> {
    let entry = match a.entry {
        EntryArg::Prompted => Entry::AsPrompted,
        EntryArg::Metres => Entry::Metres,
    };
    let rows = oneeq_comparison(inp, entry)?;
    let mut full = String::new();
    if a.table {
        for c in &rows {
            let r = &c.run.row;
            full.push_str(&format!(
                "\n{} ({}), BTHETH = {} N*cm/rad: what ONEEQ printed (FTFREQ emulated)\n{}\n\
                 periodogram option, a transfer estimate (not what ONEEQ printed):\n{}",
                r.case.name(),
                r.treatment,
                r.dynamic_n_cm,
                format_printed(&c.run.printed),
                format_table(&c.run.rows)
            ));
        }
    }
    Ok(format!("{}{full}", emit(&summary(&rows), &a.out)?))
}

/// One line per Table 7 row: the program's resonance, singular band and peak, and the
/// consistent model's stability there.
fn summary(rows: &[OneeqComparison]) -> Table {
    let mut t = Table::new(&[
        "case",
        "treatment",
        "btheth_n_cm_per_rad",
        "formula_resonance_hz",
        "denom_sign_change_hz",
        "printed_largest_xspect_at_hz",
        "periodogram_largest_im_at_hz",
        "consistent_stable",
        "consistent_threshold_n_cm_per_rad",
    ]);
    for c in rows {
        let row = &c.run.row;
        t.push(vec![
            row.case.name().into(),
            row.treatment.into(),
            num(row.dynamic_n_cm, 1),
            c.run
                .formula_resonance_hz()
                .map_or("none".into(), |f| num(f, 3)),
            c.run
                .sign_change_band()
                .map_or("never".into(), |(x, y)| format!("{x:.1}-{y:.1}")),
            c.run
                .printed
                .largest_xspect()
                .map_or("-".into(), |(f, _)| num(f, 1)),
            c.run
                .imaginary_peak()
                .map_or("-".into(), |(f, _)| num(f, 1)),
            if c.consistent.is_stable() {
                "yes"
            } else {
                "no"
            }
            .into(),
            num(n_m_to_n_cm(c.threshold), 1),
        ]);
    }
    t
}
