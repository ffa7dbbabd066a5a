//! The sagittal sections: per helmet the theta_H response of the thesis's program and the
//! consistent 1-DOF and 4-DOF models (Figures 3 and 4), their modes, and the head's
//! vertical transmissibility.

use nalgebra::Complex;
use thesis::data::HelmetCase;
use thesis::oneeq::{Entry, OneeqRow};
use thesis::study::{
    case_response, first_table7_row, oneeq_run, tuned_case, Axis, CaseResponse, HeadSpring, Inputs,
    ModelKind, OneeqRun, TunedCase, HEAD_BOBBING_FREQUENCY_HZ, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_m_to_n_cm;

use super::frequency_list;
use crate::plot::{Chart, Style};
use crate::report::charts::{chart, normalised, series};
use crate::report::page::Page;
use crate::table::{num, Table};
use crate::CliError;

const FREQUENCY_RESPONSE: &str = include_str!("../templates/frequency_response.html");
const MODES: &str = include_str!("../templates/modes.html");
const TRANSMISSIBILITY: &str = include_str!("../templates/transmissibility.html");

/// The frequency axis of the thesis's Figures 3 and 4 is in Hz x 10.
const THESIS_FREQUENCY_SCALE: f64 = 10.0;

/// ONEEQ's response is plotted from its first excitation frequency that the thesis shows, Hz.
const ONEEQ_FIRST_PLOTTED_HZ: f64 = 1.0;

/// One helmet in the sagittal plane: the 1-DOF and 4-DOF models tuned for head bobbing, their
/// responses to base z acceleration, and the thesis's program at Table 7's spring.
pub(super) struct Sagittal {
    one: TunedCase,
    four: TunedCase,
    one_response: CaseResponse,
    four_response: CaseResponse,
    oneeq: OneeqRun,
}

/// The results of one helmet; the models' responses use the tuned springs, so each spring is
/// searched for once.
fn sagittal(inp: &Inputs, case: HelmetCase, grid: &[f64]) -> Result<Sagittal, CliError> {
    let response = |t: &TunedCase| {
        let spring = HeadSpring::Given(t.at_target.beta);
        let ratio = THESIS_MODAL_DAMPING_RATIO;
        case_response(inp, case, t.model, spring, ratio, Axis::Z, grid)
    };
    let one = tuned_case(inp, case, ModelKind::OneDof, HEAD_BOBBING_FREQUENCY_HZ)?;
    let four = tuned_case(inp, case, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ)?;
    Ok(Sagittal {
        one_response: response(&one)?,
        four_response: response(&four)?,
        oneeq: oneeq_run(inp, first_table7_row(case)?, Entry::Metres)?,
        one,
        four,
    })
}

/// The per-helmet charts of Figures 3 and 4; returns the results for the next sections.
pub(super) fn frequency_responses(
    page: &mut Page,
    inp: &Inputs,
    grid: &[f64],
    tick: &dyn Fn(),
) -> Result<Vec<Sagittal>, CliError> {
    page.text(FREQUENCY_RESPONSE);
    let mut cases = Vec::new();
    for c in HelmetCase::ALL {
        let s = sagittal(inp, c, grid)?;
        let name = c.name();
        page.chart(
            &format!("imag_{name}.svg"),
            &format!("{name} helmet: imaginary part of the theta_H response, thesis's program vs consistent models"),
            &imaginary_chart(&s),
        )?;
        page.chart(
            &format!("mag_{name}.svg"),
            &format!("{name} helmet: magnitude of the theta_H response"),
            &magnitude_chart(&s),
        )?;
        cases.push(s);
        tick();
    }
    Ok(cases)
}

/// ONEEQ's excitation frequencies (x 10) from the first plotted one, with `value` of each line.
fn oneeq_points(run: &OneeqRun, value: impl Fn(&OneeqRow) -> f64) -> (Vec<f64>, Vec<f64>) {
    run.rows
        .iter()
        .filter(|r| r.frequency >= ONEEQ_FIRST_PLOTTED_HZ)
        .map(|r| (r.frequency * THESIS_FREQUENCY_SCALE, value(r)))
        .unzip()
}

/// The frequencies of a response x 10 and `value` of its theta_H response.
fn flexion_points(r: &CaseResponse, value: impl Fn(&Complex<f64>) -> f64) -> (Vec<f64>, Vec<f64>) {
    let x = r
        .frequency_hz
        .iter()
        .map(|f| f * THESIS_FREQUENCY_SCALE)
        .collect();
    (x, r.head_flexion_response().iter().map(value).collect())
}

/// Figure 3's quantity: Im(theta_H / z''), each curve normalised (the program's units differ).
fn imaginary_chart(s: &Sagittal) -> Chart {
    let (ox, oim) = oneeq_points(&s.oneeq, |r| r.transfer.im);
    let (x1, im1) = flexion_points(&s.one_response, |v| v.im);
    let (x4, im4) = flexion_points(&s.four_response, |v| v.im);
    let pct = (THESIS_MODAL_DAMPING_RATIO * 100.0).round();
    let name = s.one.case.name();
    chart(
        &format!("{name} helmet, z excitation: Im(theta_H response), normalised"),
        "frequency x 10 (Hz x 10)",
        "imaginary part (normalised)",
        vec![
            series(
                &format!(
                    "thesis model (ONEEQ, beta {} N cm/rad)",
                    s.oneeq.row.dynamic_n_cm
                ),
                ox,
                normalised(&oim),
                Style::Points,
            ),
            series(
                &format!(
                    "consistent 1-DOF (beta {:.0} N cm/rad, {pct}%)",
                    n_m_to_n_cm(s.one.at_target.beta)
                ),
                x1,
                normalised(&im1),
                Style::Dashed,
            ),
            series(
                &format!(
                    "consistent 4-DOF (beta {:.0} N cm/rad, {pct}%)",
                    n_m_to_n_cm(s.four.at_target.beta)
                ),
                x4,
                normalised(&im4),
                Style::Solid,
            ),
        ],
        false,
    )
}

/// |theta_H / z''|, normalised, on a log axis.
fn magnitude_chart(s: &Sagittal) -> Chart {
    let (ox, omag) = oneeq_points(&s.oneeq, |r| r.amplitude);
    let (x1, m1) = flexion_points(&s.one_response, |v| v.norm());
    let (x4, m4) = flexion_points(&s.four_response, |v| v.norm());
    let name = s.one.case.name();
    chart(
        &format!("{name} helmet, z excitation: |theta_H response|, normalised"),
        "frequency x 10 (Hz x 10)",
        "magnitude (normalised, log scale)",
        vec![
            series("thesis model (ONEEQ)", ox, normalised(&omag), Style::Points),
            series("consistent 1-DOF", x1, normalised(&m1), Style::Dashed),
            series("consistent 4-DOF", x4, normalised(&m4), Style::Solid),
        ],
        true,
    )
}

/// "Modes": threshold, tuned spring and natural frequencies of the 1-DOF and 4-DOF models.
pub(super) fn modes(page: &mut Page, cases: &[Sagittal]) -> Result<(), CliError> {
    let mut t = Table::new(&[
        "case",
        "model",
        "threshold_N_cm",
        "beta_5Hz_N_cm",
        "mode_frequencies_hz",
    ]);
    for tuned in cases.iter().flat_map(|s| [&s.one, &s.four]) {
        t.push(vec![
            tuned.case.name().into(),
            tuned.model.label().into(),
            num(n_m_to_n_cm(tuned.threshold), 1),
            num(n_m_to_n_cm(tuned.at_target.beta), 1),
            frequency_list(&tuned.at_target.frequencies_hz),
        ]);
    }
    page.text(MODES);
    let what = "stability thresholds, beta for 5 Hz and natural frequencies";
    page.table("modes.csv", what, &t)
}

/// "Transmissibility": the 4-DOF head's vertical transmissibility of every helmet.
pub(super) fn transmissibility(page: &mut Page, cases: &[Sagittal]) -> Result<(), CliError> {
    let curves = cases
        .iter()
        .map(|s| {
            let r = &s.four_response;
            let y = r.head_transmissibility.iter().map(|v| v.norm()).collect();
            series(s.four.case.name(), r.frequency_hz.clone(), y, Style::Solid)
        })
        .collect();
    page.text(TRANSMISSIBILITY);
    page.chart(
        "transmissibility.svg",
        "head CG z acceleration per base z acceleration, all helmets",
        &chart(
            "Head transmissibility, z",
            "frequency (Hz)",
            "|a_head,z / a_base,z|",
            curves,
            false,
        ),
    )
}
