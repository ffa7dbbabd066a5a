//! The ONEEQ.FOR section: where the program's denominator changes sign, per Table 7 row.

use thesis::data::CENTER_OF_GRAVITY_EFFECTS;
use thesis::oneeq::Entry;
use thesis::study::{oneeq_runs, Inputs};

use crate::plot::Style;
use crate::report::charts::{chart, series};
use crate::report::page::Page;
use crate::table::{num, Table};
use crate::CliError;

const ONEEQ: &str = include_str!("../templates/oneeq.html");

/// "ONEEQ.FOR and the consistent analysis": for every Table 7 row and both readings of the
/// prompts, where the denominator changes sign, and its largest |RESPN| entered in metres.
pub(super) fn write(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
    let entries = [
        (Entry::AsPrompted, "as prompted"),
        (Entry::Metres, "metres"),
    ];
    let runs = oneeq_runs(inp, &entries.map(|e| e.0))?;
    let mut t = Table::new(&[
        "case",
        "treatment",
        "BTHETH_N_cm",
        "entry",
        "denominator_sign_change_up_to_hz",
    ]);
    let mut curves = Vec::new();
    for (run, (_, label)) in runs.iter().zip(entries.iter().cycle()) {
        let row = &run.row;
        t.push(vec![
            row.case.name().into(),
            row.treatment.into(),
            num(row.dynamic_n_cm, 1),
            (*label).into(),
            run.sign_change_band()
                .map_or("never".into(), |(_, last)| num(last, 1)),
        ]);
        if run.entry == Entry::Metres && row.treatment == CENTER_OF_GRAVITY_EFFECTS {
            let label = format!("{} (BTHETH {})", row.case.name(), row.dynamic_n_cm);
            let (f, r) = (run.time.frequencies.clone(), run.time.max_response.clone());
            curves.push(series(&label, f, r, Style::Solid));
        }
    }
    page.text(ONEEQ);
    page.table(
        "oneeq.csv",
        "where ONEEQ's denominator changes sign, per Table 7 row",
        &t,
    )?;
    page.chart(
        "oneeq.svg",
        "ONEEQ's largest |RESPN| per excitation frequency (entered in metres)",
        &chart(
            "ONEEQ.FOR: largest |RESPN| per excitation frequency",
            "excitation frequency (Hz)",
            "max |RESPN| (log scale)",
            curves,
            true,
        ),
    )
}
