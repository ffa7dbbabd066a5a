//! The report's sections, in page order, one function each: ask `thesis::study` for the
//! results, then add the section's text, tables and charts to the page.

use model::analysis::frf::linear_grid;
use model::analysis::simulate::{BaseMotion, Channel, Record, SimulationOptions};
use model::analysis::spectra::band_limited_noise;
use model::models::{HeadNeck4, HeadNeck6};
use thesis::data::{HelmetCase, CENTER_OF_GRAVITY_EFFECTS};
use thesis::oneeq::Entry;
use thesis::study::{
    case_response, first_table7_row, oneeq_run, oneeq_runs, time_history, tuned_case, Axis,
    CaseResponse, HeadSpring, Inputs, ModelKind, OneeqRun, TimeHistory, TunedCase,
    HEAD_BOBBING_FREQUENCY_HZ, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::{n_m_to_n_cm, STANDARD_GRAVITY};

use super::charts::{chart, normalised, series};
use super::page::Page;
use crate::commands;
use crate::plot::{Chart, Style};
use crate::table::{num, Table};
use crate::CliError;

const PROPERTIES: &str = include_str!("templates/properties.html");
const STATICS: &str = include_str!("templates/statics.html");
const FREQUENCY_RESPONSE: &str = include_str!("templates/frequency_response.html");
const MODES: &str = include_str!("templates/modes.html");
const TRANSMISSIBILITY: &str = include_str!("templates/transmissibility.html");
const LATERAL: &str = include_str!("templates/lateral.html");
const TIME_HISTORIES: &str = include_str!("templates/time_histories.html");
const ONEEQ: &str = include_str!("templates/oneeq.html");

/// Progress steps of [`write_all`]: one per helmet and one per other section.
pub const STEPS: u64 = 7 + HelmetCase::ALL.len() as u64;

/// Frequencies of the report's responses: 0.1 Hz steps over the response band.
const GRID_POINTS: usize = 246;

/// The frequency axis of the thesis's Figures 3 and 4 is in Hz x 10.
const THESIS_FREQUENCY_SCALE: f64 = 10.0;

/// ONEEQ's response is plotted from its first excitation frequency that the thesis shows, Hz.
const ONEEQ_FIRST_PLOTTED_HZ: f64 = 1.0;

/// The time histories: a 0.5 g, 3 Hz fore-aft base sine ...
const SINE_PEAK_G: f64 = 0.5;
const SINE_FREQUENCY_HZ: f64 = 3.0;
/// ... and band-limited random fore-aft acceleration, 1 m/s² rms over 0.5-20 Hz, sampled at
/// 500 Hz (a fixed seed keeps the report reproducible) ...
const RANDOM_RMS: f64 = 1.0;
const RANDOM_BAND_HZ: (f64, f64) = (0.5, 20.0);
const RANDOM_RATE_HZ: f64 = 500.0;
const RANDOM_SAMPLES: usize = 2001;
const RANDOM_SEED: u64 = 1988;
/// ... each 4 s long, sampled every 2 ms.
const TIME_HISTORY_S: f64 = 4.0;
const TIME_STEP_S: f64 = 0.002;

/// Every section, in order; `tick` advances the progress bar.
pub fn write_all(page: &mut Page, inp: &Inputs, tick: &dyn Fn()) -> Result<(), CliError> {
    properties(page, inp)?;
    tick();
    statics(page, inp)?;
    tick();
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let cases = frequency_responses(page, inp, &grid, tick)?;
    modes(page, &cases)?;
    transmissibility(page, &cases)?;
    tick();
    lateral(page, inp, &grid)?;
    tick();
    time_histories(page, inp, tick)?;
    oneeq(page, inp)?;
    tick();
    Ok(())
}

fn properties(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
    page.text(PROPERTIES);
    let what = "combined head/helmet properties of each case";
    page.table("cases.csv", what, &commands::cases::table(inp)?)
}

fn statics(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
    page.text(STATICS);
    let what = "Table 7 next to the computed static spring constants";
    page.table("statics.csv", what, &commands::statics::table(inp)?)
}

/// One helmet in the sagittal plane: the 1-DOF and 4-DOF models tuned for head bobbing, their
/// responses to base z acceleration, and the thesis's program at Table 7's spring.
struct Sagittal {
    one: TunedCase,
    four: TunedCase,
    one_response: CaseResponse,
    four_response: CaseResponse,
    oneeq: OneeqRun,
}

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
fn frequency_responses(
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
fn oneeq_points(
    run: &OneeqRun,
    value: impl Fn(&thesis::oneeq::OneeqRow) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    run.rows
        .iter()
        .filter(|r| r.frequency >= ONEEQ_FIRST_PLOTTED_HZ)
        .map(|r| (r.frequency * THESIS_FREQUENCY_SCALE, value(r)))
        .unzip()
}

/// The frequencies of a response x 10 and `value` of its theta_H response.
fn flexion_points(
    r: &CaseResponse,
    value: impl Fn(&nalgebra::Complex<f64>) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let x = r
        .frequency_hz
        .iter()
        .map(|f| f * THESIS_FREQUENCY_SCALE)
        .collect();
    (x, r.head_flexion_response().iter().map(value).collect())
}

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

/// Natural frequencies, space-separated, in Hz to 3 decimals.
fn frequency_list(f: &[f64]) -> String {
    f.iter().map(|f| num(*f, 3)).collect::<Vec<_>>().join(" ")
}

fn modes(page: &mut Page, cases: &[Sagittal]) -> Result<(), CliError> {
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

fn transmissibility(page: &mut Page, cases: &[Sagittal]) -> Result<(), CliError> {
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

/// The side-loaded helmet is drawn solid among dashed others.
fn lateral_style(c: HelmetCase) -> Style {
    if c == HelmetCase::Side {
        Style::Solid
    } else {
        Style::Dashed
    }
}

fn lateral(page: &mut Page, inp: &Inputs, grid: &[f64]) -> Result<(), CliError> {
    page.text(LATERAL);
    let mut t = Table::new(&["case", "beta_5Hz_N_cm", "psi_H0_deg", "mode_frequencies_hz"]);
    let (mut bending, mut trans) = (Vec::new(), Vec::new());
    for c in HelmetCase::ALL {
        let tuned = tuned_case(inp, c, ModelKind::SixDof, HEAD_BOBBING_FREQUENCY_HZ)?;
        let spring = HeadSpring::Given(tuned.at_target.beta);
        let ratio = THESIS_MODAL_DAMPING_RATIO;
        let r = case_response(inp, c, ModelKind::SixDof, spring, ratio, Axis::Y, grid)?;
        t.push(vec![
            c.name().into(),
            num(n_m_to_n_cm(tuned.at_target.beta), 1),
            num(tuned.at_target.q0[HeadNeck6::Q_PSI_H].to_degrees(), 2),
            frequency_list(&tuned.at_target.frequencies_hz),
        ]);
        let psi = r.coordinates[HeadNeck6::Q_PSI_H]
            .iter()
            .map(|v| v.norm())
            .collect();
        let label = format!("{} helmet: |psi_H / y''|", c.name());
        bending.push(series(
            &label,
            r.frequency_hz.clone(),
            psi,
            lateral_style(c),
        ));
        let tr = r.head_transmissibility.iter().map(|v| v.norm()).collect();
        let label = format!("{} helmet", c.name());
        trans.push(series(&label, r.frequency_hz.clone(), tr, lateral_style(c)));
    }
    page.table(
        "lateral_modes.csv",
        "6-DOF natural frequencies of every helmet (beta for 5 Hz head bobbing)",
        &t,
    )?;
    page.chart(
        "lateral_frf.svg",
        "lateral bending response to base y acceleration, all helmets, the side-loaded one solid (6-DOF, 19% damping)",
        &chart("Lateral excitation: head lateral bending", "frequency (Hz)", "|psi_H / y''| (rad per m/s^2, log scale)", bending, true),
    )?;
    page.chart(
        "lateral_transmissibility.svg",
        "head CG y acceleration per base y acceleration, all helmets, the side-loaded one solid (6-DOF)",
        &chart("Lateral head transmissibility", "frequency (Hz)", "|a_head,y / a_base,y|", trans, false),
    )
}

/// Base motion along x only.
fn fore_aft(channel: Channel) -> BaseMotion<3> {
    let mut channels = [Channel::Zero, Channel::Zero, Channel::Zero];
    channels[HeadNeck4::CHANNEL_X] = channel;
    BaseMotion { channels }
}

fn time_histories(page: &mut Page, inp: &Inputs, tick: &dyn Fn()) -> Result<(), CliError> {
    let opts = SimulationOptions {
        t_end: TIME_HISTORY_S,
        output_step: TIME_STEP_S,
        ..SimulationOptions::default()
    };
    let sine = Channel::sine_acceleration(SINE_PEAK_G * STANDARD_GRAVITY, SINE_FREQUENCY_HZ, 0.0)
        .map_err(CliError::from_source)?;
    let tuned = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
    let run = time_history(inp, HelmetCase::Center, tuned, &fore_aft(sine), &opts)?;
    page.text(TIME_HISTORIES);
    page.chart(
        "time_sine.svg",
        "nonlinear response to a 0.5 g, 3 Hz base x sine",
        &sine_chart(&run),
    )?;
    tick();
    let (lo, hi) = RANDOM_BAND_HZ;
    let acc = band_limited_noise(
        RANDOM_SAMPLES,
        RANDOM_RATE_HZ,
        lo,
        hi,
        RANDOM_RMS,
        RANDOM_SEED,
    )
    .map_err(CliError::from_source)?;
    let record = Record::uniform(0.0, 1.0 / RANDOM_RATE_HZ, acc).map_err(CliError::from_source)?;
    let spring = HeadSpring::Given(run.beta);
    let random = fore_aft(Channel::Record(record));
    let run = time_history(inp, HelmetCase::Center, spring, &random, &opts)?;
    page.chart(
        "time_random.svg",
        "nonlinear response to band-limited random base x acceleration",
        &chart(
            "Center helmet, random x (1 m/s^2 rms, 0.5-20 Hz)",
            "time (s)",
            "deviation from equilibrium (rad)",
            vec![series(
                "theta_H - theta_H,eq",
                run.trajectory.time.clone(),
                run.deviation(HeadNeck4::Q_THETA_H),
                Style::Solid,
            )],
            false,
        ),
    )?;
    page.file(
        "time_random.csv",
        "random-run time history",
        &random_table(&run).csv(),
    )?;
    tick();
    Ok(())
}

fn sine_chart(run: &TimeHistory) -> Chart {
    let t = &run.trajectory.time;
    chart(
        "Center helmet, 0.5 g 3 Hz x sine",
        "time (s)",
        "deviation from equilibrium (rad)",
        vec![
            series(
                "theta_H - theta_H,eq",
                t.clone(),
                run.deviation(HeadNeck4::Q_THETA_H),
                Style::Solid,
            ),
            series(
                "theta_N - theta_N,eq",
                t.clone(),
                run.deviation(HeadNeck4::Q_THETA_N),
                Style::Dashed,
            ),
        ],
        false,
    )
}

fn random_table(run: &TimeHistory) -> Table {
    let mut t = Table::new(&["time_s", "theta_h_deviation_rad", "head_ax_m_s2"]);
    let th = run.deviation(HeadNeck4::Q_THETA_H);
    let traj = &run.trajectory;
    let samples = traj.time.iter().zip(&th).zip(&traj.outputs);
    for ((time, th), out) in samples {
        let ax = out.acceleration[HeadNeck4::OUTPUT_HEAD_X];
        t.push(vec![
            num(*time, 3),
            format!("{th:.6e}"),
            format!("{ax:.6e}"),
        ]);
    }
    t
}

fn oneeq(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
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
