//! The time-history section: the nonlinear 4-DOF model under a base sine and random base
//! acceleration, fore-aft.

use model::analysis::simulate::{BaseMotion, Channel, Record, SimulationOptions};
use model::analysis::spectra::band_limited_noise;
use model::models::HeadNeck4;
use thesis::data::HelmetCase;
use thesis::study::{time_history, HeadSpring, Inputs, TimeHistory, HEAD_BOBBING_FREQUENCY_HZ};
use thesis::units::STANDARD_GRAVITY;

use crate::plot::{Chart, Style};
use crate::report::charts::{chart, series};
use crate::report::page::{escape, fill, Columns, Page};
use crate::table::{num, Table};
use crate::CliError;

const TIME_HISTORIES: &str = include_str!("../templates/time_histories.html");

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

/// Base motion along x only.
fn fore_aft(channel: Channel) -> BaseMotion<3> {
    let mut channels = [Channel::Zero, Channel::Zero, Channel::Zero];
    channels[HeadNeck4::CHANNEL_X] = channel;
    BaseMotion { channels }
}

/// "Time histories": the center helmet under the sine, then under the random record (at the
/// same tuned spring), with the random run's samples as CSV.
pub(super) fn write(page: &mut Page, inp: &Inputs, tick: &dyn Fn()) -> Result<(), CliError> {
    let opts = SimulationOptions {
        t_end: TIME_HISTORY_S,
        output_step: TIME_STEP_S,
        ..SimulationOptions::default()
    };
    let sine = Channel::sine_acceleration(SINE_PEAK_G * STANDARD_GRAVITY, SINE_FREQUENCY_HZ, 0.0)
        .map_err(CliError::from_source)?;
    let tuned = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
    let sine_motion = fore_aft(sine);
    let run = time_history(inp, HelmetCase::Center, tuned, &sine_motion, &opts)?;
    let (sine_g, sine_hz) = (SINE_PEAK_G.to_string(), SINE_FREQUENCY_HZ.to_string());
    let (band_low, band_high) = (RANDOM_BAND_HZ.0.to_string(), RANDOM_BAND_HZ.1.to_string());
    let rms = RANDOM_RMS.to_string();
    page.text(&fill(
        TIME_HISTORIES,
        &[
            ("sine_g", &sine_g),
            ("sine_hz", &sine_hz),
            ("band_low", &band_low),
            ("band_high", &band_high),
            ("rms", &rms),
        ],
    ));
    let peak = |run: &TimeHistory| {
        format!(
            "theta_H peaks at {} rad from equilibrium, theta_N at {} rad",
            num(run.peak_deviation(HeadNeck4::Q_THETA_H), 4),
            num(run.peak_deviation(HeadNeck4::Q_THETA_N), 4)
        )
    };
    let sine_peak = peak(&run);
    page.chart(
        "time_sine.svg",
        &format!("nonlinear response to a {SINE_PEAK_G} g, {SINE_FREQUENCY_HZ} Hz base x sine"),
        &sine_chart(&run, &sine_motion),
        Columns::new("time_s", "value_normalised"),
        &format!(
            "The excitation (the base's fore-aft acceleration, dotted) and the response, each \
             divided by its own peak (given in the legend); time_sine.csv has the \
             values in m/s^2 and rad. {sine_peak}.{}",
            warning_text(&run)
        ),
    )?;
    page.file(
        "time_sine.csv",
        "sine-run time history with its excitation",
        &history_table(&run, &sine_motion).csv(),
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
    let random_peak = peak(&run);
    page.chart(
        "time_random.svg",
        "nonlinear response to band-limited random base x acceleration",
        &chart(
            &format!("Center helmet, random x ({RANDOM_RMS} m/s^2 rms, {lo}-{hi} Hz)"),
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
        Columns::new("time_s", "theta_h_deviation_rad"),
        &format!(
            "The excitation (seed {RANDOM_SEED}, {RANDOM_RATE_HZ} Hz samples) is the column \
             base_ax_m_s2 of time_random.csv. {random_peak}.{}",
            warning_text(&run)
        ),
    )?;
    page.file(
        "time_random.csv",
        "random-run time history with its excitation",
        &history_table(&run, &random).csv(),
    )?;
    page.finding(format!(
        "Nonlinear 4-DOF time histories (center helmet, fore-aft base motion): under the \
         {SINE_PEAK_G} g, {SINE_FREQUENCY_HZ} Hz sine {sine_peak}; under the random record \
         {random_peak}."
    ));
    tick();
    Ok(())
}

/// The run's warnings (small-angle range, theta = 0 crossing) as caption text.
fn warning_text(run: &TimeHistory) -> String {
    run.warnings()
        .iter()
        .map(|w| format!(" Warning: {}.", escape(w)))
        .collect()
}

/// The base's fore-aft acceleration at the run's times.
fn base_acceleration(run: &TimeHistory, motion: &BaseMotion<3>) -> Vec<f64> {
    let x = &motion.channels[HeadNeck4::CHANNEL_X];
    run.trajectory.time.iter().map(|&t| x.at(t).2).collect()
}

/// `v` divided by its largest magnitude, and that magnitude.
fn by_peak(v: Vec<f64>) -> (Vec<f64>, f64) {
    let m = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if m > 0.0 {
        (v.iter().map(|x| x / m).collect(), m)
    } else {
        (v, m)
    }
}

/// The excitation and theta_H and theta_N about their equilibrium under the sine, each
/// divided by its own peak (one y axis cannot hold m/s² and rad); the legend gives the peaks
/// and `time_sine.csv` the values.
fn sine_chart(run: &TimeHistory, motion: &BaseMotion<3>) -> Chart {
    let t = &run.trajectory.time;
    let (base, base_peak) = by_peak(base_acceleration(run, motion));
    let (th, th_peak) = by_peak(run.deviation(HeadNeck4::Q_THETA_H));
    let (tn, tn_peak) = by_peak(run.deviation(HeadNeck4::Q_THETA_N));
    let sci = |v: f64| format!("{v:.3e}");
    chart(
        &format!(
            "Center helmet, {SINE_PEAK_G} g {SINE_FREQUENCY_HZ} Hz x sine: excitation and response"
        ),
        "time (s)",
        "value / its peak",
        vec![
            series(
                &format!("base x acceleration (peak {} m/s^2)", num(base_peak, 3)),
                t.clone(),
                base,
                Style::Dotted,
            ),
            series(
                &format!("theta_H - theta_H,eq (peak {} rad)", sci(th_peak)),
                t.clone(),
                th,
                Style::Solid,
            ),
            series(
                &format!("theta_N - theta_N,eq (peak {} rad)", sci(tn_peak)),
                t.clone(),
                tn,
                Style::Dashed,
            ),
        ],
        false,
    )
}

/// A run's time, base acceleration, theta_H and theta_N deviations and head fore-aft
/// acceleration.
fn history_table(run: &TimeHistory, motion: &BaseMotion<3>) -> Table {
    let mut t = Table::new(&[
        "time_s",
        "base_ax_m_s2",
        "theta_h_deviation_rad",
        "theta_n_deviation_rad",
        "head_ax_m_s2",
    ]);
    let th = run.deviation(HeadNeck4::Q_THETA_H);
    let tn = run.deviation(HeadNeck4::Q_THETA_N);
    let base = base_acceleration(run, motion);
    let traj = &run.trajectory;
    let samples = traj
        .time
        .iter()
        .zip(&base)
        .zip(&th)
        .zip(&tn)
        .zip(&traj.outputs);
    for ((((time, base), th), tn), out) in samples {
        let ax = out.acceleration[HeadNeck4::OUTPUT_HEAD_X];
        t.push(vec![
            num(*time, 3),
            format!("{base:.6e}"),
            format!("{th:.6e}"),
            format!("{tn:.6e}"),
            format!("{ax:.6e}"),
        ]);
    }
    t
}
