//! The ONEEQ.FOR section: where the program's denominator changes sign, per Table 7 row.

use thesis::data::CENTER_OF_GRAVITY_EFFECTS;
use thesis::oneeq::Entry;
use thesis::study::{oneeq_runs, Inputs, OneeqRun};

use crate::plot::Style;
use crate::report::charts::{chart, series};
use crate::report::page::{Columns, Page};
use crate::table::{num, Table};
use crate::CliError;

const ONEEQ: &str = include_str!("../templates/oneeq.html");

/// The summary's statement: where the denominator changes sign under each reading.
fn oneeq_finding(runs: &[OneeqRun]) -> String {
    let reading = |entry: Entry| {
        let of: Vec<&OneeqRun> = runs.iter().filter(|r| r.entry == entry).collect();
        let edges: Vec<f64> = of
            .iter()
            .filter_map(|r| r.sign_change_band().map(|(_, last)| last))
            .collect();
        let range = match edges.iter().copied().reduce(f64::min) {
            Some(lo) => {
                let hi = edges.iter().copied().fold(lo, f64::max);
                format!(
                    ", at excitation frequencies up to {}-{} Hz",
                    num(lo, 1),
                    num(hi, 1)
                )
            }
            None => String::new(),
        };
        format!("in {} of {} rows{range}", edges.len(), of.len())
    };
    format!(
        "ONEEQ.FOR (oneeq.csv): entered as prompted (cm, kg cm^2) its denominator changes sign \
         {}; entered in metres {}, where its response RESPN is singular.",
        reading(Entry::AsPrompted),
        reading(Entry::Metres)
    )
}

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
        "btheth_n_cm_per_rad",
        "entry",
        "denominator_sign_change_up_to_hz",
    ]);
    let mut curves = Vec::new();
    let mut plotted = Vec::new();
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
            // Markers: the program's excitation frequencies are 0.5 Hz apart, and a line
            // would invent the response between them.
            curves.push(series(&label, f, r, Style::Points));
            plotted.push(format!(
                "{} ({} N*cm/rad)",
                row.case.name(),
                num(row.dynamic_n_cm, 1)
            ));
        }
    }
    page.finding(oneeq_finding(&runs));
    page.text(ONEEQ);
    page.table(
        "oneeq.csv",
        "where ONEEQ's denominator changes sign, per Table 7 row",
        &t,
    )?;
    let caption = format!(
        "The plot shows the {} rows of Table 7 '{CENTER_OF_GRAVITY_EFFECTS}' (Figure 4: {}), \
         entered in metres; the table above has every row under both readings. One marker per \
         excitation frequency of the program.",
        plotted.len(),
        plotted.join(", ")
    );
    page.chart(
        "oneeq.svg",
        "ONEEQ's largest |RESPN| per excitation frequency (entered in metres)",
        &chart(
            "ONEEQ.FOR: largest |RESPN| per excitation frequency",
            "excitation frequency (Hz)",
            "max |RESPN| (rad, log scale)",
            curves,
            true,
        ),
        Columns::new("frequency_hz", "max_abs_respn_rad"),
        &caption,
    )
}
