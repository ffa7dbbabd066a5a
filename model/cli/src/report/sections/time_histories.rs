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
use crate::report::page::Page;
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

/// theta_H and theta_N about their equilibrium under the sine.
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

/// The random run's time, theta_H deviation and head fore-aft acceleration.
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
