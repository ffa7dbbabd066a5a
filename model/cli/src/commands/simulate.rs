//! `headneck simulate`: the nonlinear 4-DOF model under prescribed base motion.

use model::analysis::csv::{read_numeric_csv, Columns};
use model::analysis::simulate::{BaseMotion, Channel, Record, SimulationError, SimulationOptions};
use model::analysis::spectra::band_limited_noise;
use model::models::HeadNeck4;
use thesis::study::{CaseModel, Inputs, ModelKind, StudyError, TimeHistory};
use thesis::units::n_m_to_n_cm;

use model::analysis::simulate::DynBaseMotion;
use model::study::{time_history, OperatingPoint, Start};

use super::generic;
use super::{frequency_flag, refuse_old_input, spring_of, MAX_BASE_ACCELERATION_M_S2};
use crate::args::{SimulateArgs, StartArg};
use crate::output::{progress, read, write_files};
use crate::selection::{refuse_case_flags, select, Generic, Selected};
use crate::table::Table;
use crate::units::{quantity, readable, Dimension, STANDARD_GRAVITY_M_S2};
use crate::{CliError, Run};

/// The highest sampling rate of the random excitation, Hz: above the band of interest, and it
/// bounds the record's length for small `--step`.
const MAX_RANDOM_RATE_HZ: f64 = 1000.0;

/// The thesis model's channel name, `--channel` or x.
fn thesis_channel(a: &SimulateArgs) -> &str {
    a.channel.as_deref().unwrap_or("x")
}

/// Runs `simulate`.
pub fn run(a: &SimulateArgs, inp: &Inputs, run: &Run) -> Result<String, CliError> {
    refuse_old_input(&a.old_input, "--channel")?;
    crate::output::refuse_overwriting_input(&a.out, "--record", a.record.as_deref())?;
    let kind = match select(&a.case.model, ModelKind::FourDof)? {
        Selected::Thesis(kind) => kind,
        Selected::Generic(g) => return generic_simulate(a, &g, run),
    };
    let quiet = run.quiet;
    if a.start.is_some() {
        return Err(CliError::msg(
            "--start applies to the catalog's models and model files; the thesis's 4dof run \
             starts at rest in its static equilibrium",
        ));
    }
    if kind != ModelKind::FourDof {
        return Err(CliError::msg(
            "simulate runs the 4-DOF model (HeadNeck4): --model must be 4dof",
        ));
    }
    let case = super::case_of(&a.case.case)?;
    let spring = spring_of(&a.case)?;
    let (base, what) = base_motion(a)?;
    let spinner = progress(quiet, None, "simulating");
    let history = thesis::study::time_history(inp, case, spring, &base, &options(a));
    spinner.finish_and_clear();
    let h = history.map_err(|e| match e {
        StudyError::UnstableStart(_) => CliError::with_hint(e, "raise --beta"),
        e => CliError::from(e),
    })?;
    write_files(&table(&h, &base), &a.out)?;
    let traj = &h.trajectory;
    Ok(format!(
        "case {}, beta_thetaH {}, {what}, {} s\n{} samples, {} steps accepted, {} rejected\n\
         peak |theta_H - theta_H,eq| = {} rad (from rest in the static equilibrium)\n",
        case.name(),
        quantity(n_m_to_n_cm(h.beta), Dimension::RotationalStiffness),
        readable(a.duration),
        traj.len(),
        traj.stats.accepted_steps,
        traj.stats.rejected_steps,
        readable(h.peak_deviation(HeadNeck4::Q_THETA_H))
    ) + &h
        .warnings()
        .iter()
        .map(|w| format!("warning: {w}\n"))
        .collect::<String>()
        + &still_warning(a, h.peak_deviation(HeadNeck4::Q_THETA_H)))
}

/// A head flexion this far below any excitation's is round-off, not a response.
const NO_RESPONSE_RAD: f64 = 1e-12;

/// The warning for a run whose excitation leaves theta_H at rest (a CSV of zeros would feed
/// `spectra` nothing but round-off): vertical (z) motion at the nearly upright static
/// equilibrium, where z enters flexion only through sin(theta), or an all-zero record.
fn still_warning(a: &SimulateArgs, peak: f64) -> String {
    if peak >= NO_RESPONSE_RAD {
        return String::new();
    }
    let why = if thesis_channel(a) == "z" {
        "the run starts at the nearly upright static equilibrium, where z motion enters head \
         flexion only through sin(theta); use --channel x for a flexion response"
    } else {
        "the excitation does not reach theta_H"
    };
    format!(
        "warning: theta_H barely moves (peak {} rad, round-off): {why}\n",
        readable(peak)
    )
}

fn options(a: &SimulateArgs) -> SimulationOptions {
    SimulationOptions {
        t_end: a.duration,
        output_step: a.step,
        ..SimulationOptions::default()
    }
}

/// The columns of the time history: the base acceleration of every channel (the excitation,
/// so that the file feeds `spectra`), the coordinates and the head's acceleration.
pub const COLUMNS: [&str; 11] = [
    "time_s",
    "base_ax_m_s2",
    "base_ay_m_s2",
    "base_az_m_s2",
    "theta_n_rad",
    "phi_n_rad",
    "theta_h_rad",
    "phi_h_rad",
    "head_ax_m_s2",
    "head_ay_m_s2",
    "head_az_m_s2",
];

/// The time history: the base acceleration, the coordinates and the head's acceleration.
fn table(h: &TimeHistory, base: &BaseMotion<3>) -> Table {
    let mut t = Table::new(&COLUMNS);
    let traj = &h.trajectory;
    for k in 0..traj.len() {
        let q = traj.q[k];
        let acc = traj.outputs[k].acceleration;
        // Nine digits: 1024 Hz and finer steps stay uniform to well below `spectra`'s
        // spacing tolerance.
        let mut row = vec![format!("{:.9}", traj.time[k])];
        let b = base.at(traj.time[k]);
        for c in [
            HeadNeck4::CHANNEL_X,
            HeadNeck4::CHANNEL_Y,
            HeadNeck4::CHANNEL_Z,
        ] {
            row.push(format!("{:.6e}", b.acceleration[c]));
        }
        for i in [
            HeadNeck4::Q_THETA_N,
            HeadNeck4::Q_PHI_N,
            HeadNeck4::Q_THETA_H,
            HeadNeck4::Q_PHI_H,
        ] {
            row.push(format!("{:.6e}", q[i]));
        }
        for o in [
            HeadNeck4::OUTPUT_HEAD_X,
            HeadNeck4::OUTPUT_HEAD_Y,
            HeadNeck4::OUTPUT_HEAD_Z,
        ] {
            row.push(format!("{:.6e}", acc[o]));
        }
        t.push(row);
    }
    t
}

/// The base motion of a `simulate` run and its description.
pub fn base_motion(a: &SimulateArgs) -> Result<(BaseMotion<3>, String), CliError> {
    let axis = ModelKind::FourDof.axis_named(thesis_channel(a))?;
    let ch = <HeadNeck4 as CaseModel<4, 3, 6>>::channel(axis)
        .ok_or_else(|| CliError::msg(format!("HeadNeck4 has no channel along {}", axis.name())))?;
    let (channel, what) = excitation_of(a, axis.name())?;
    let mut channels = [Channel::Zero, Channel::Zero, Channel::Zero];
    channels[ch] = channel;
    Ok((BaseMotion { channels }, what))
}

/// The one excitation of the flags, checked, and its description along the channel named
/// `channel`.
fn excitation_of(a: &SimulateArgs, channel: &str) -> Result<(Channel, String), CliError> {
    options(a).validate().map_err(flag_error)?;
    let given = [a.sine.is_some(), a.random.is_some(), a.record.is_some()]
        .iter()
        .filter(|b| **b)
        .count();
    if given != 1 {
        return Err(CliError::msg(
            "give exactly one excitation: --sine PEAK (with its unit: 0.5g or 4.9m/s^2), \
             --random RMS (m/s^2) or --record FILE",
        ));
    }
    if let Some(peak) = a.sine {
        frequency_flag("--frequency", a.frequency, false)?;
        base_acceleration("--sine", peak)?;
    }
    if let Some(rms) = a.random {
        base_acceleration("--random", rms)?;
    }
    let excitation = excitation(a)?;
    let what = describe(a, channel, &excitation);
    Ok((excitation, what))
}

/// `simulate` of a catalog model or a model file: from rest at its static equilibrium (found
/// from its operating point), one channel excited.
fn generic_simulate(a: &SimulateArgs, g: &Generic, run: &Run) -> Result<String, CliError> {
    let m = g.model();
    refuse_case_flags(&g.label(), a.case.case.as_deref(), a.case.beta)?;
    let params = generic::parameters(m, run)?;
    let guess = match &params.operating_point {
        OperatingPoint::Declared => m.description().operating_point.to_vec(),
        OperatingPoint::Given(q) | OperatingPoint::Equilibrium { guess: q } => q.clone(),
    };
    let c = generic::channel(m, a.channel.as_deref(), &params)?;
    let d = m.description();
    let (excitation, what) = excitation_of(a, &d.channels[c].name)?;
    let mut base = DynBaseMotion::at_rest(m.channel_count());
    base.channels[c] = excitation;
    let spinner = progress(run.quiet, None, "simulating");
    let start = match a.start {
        Some(StartArg::OperatingPoint) => Start::Given,
        _ => Start::Equilibrium,
    };
    let h = time_history(m, &params.values, &guess, start, &base, &options(a));
    spinner.finish_and_clear();
    let h = h.map_err(|e| match e {
        model::study::StudyError::Unstable(_) => CliError::with_hint(
            e,
            "the static equilibrium near the operating point is unstable: stiffen the springs \
             in --params",
        ),
        e => CliError::from_source(e),
    })?;
    write_files(&generic_table(m, &h, &base), &a.out)?;
    let traj = &h.trajectory;
    let mut text = format!(
        "{}: from rest at {} q = ({}), {what}, {} s\n{} samples, {} steps accepted, {} \
         rejected\n",
        g.label(),
        match start {
            Start::Equilibrium => "its static equilibrium",
            Start::Given => "its operating point",
        },
        d.coordinates
            .iter()
            .zip(&h.equilibrium)
            .map(|(c, v)| format!("{} {}", c.name, generic::with_unit(*v, &c.unit)))
            .collect::<Vec<_>>()
            .join(", "),
        readable(a.duration),
        traj.len(),
        traj.stats.accepted_steps,
        traj.stats.rejected_steps,
    );
    for (i, c) in d.coordinates.iter().enumerate() {
        text.push_str(&format!(
            "peak |{} - {}_start| = {}\n",
            c.name,
            c.name,
            generic::with_unit(h.peak_deviation(i), &c.unit)
        ));
    }
    Ok(text)
}

/// The time history of any model: the base acceleration of every channel, the coordinates and
/// the outputs' accelerations, each column named with its unit.
fn generic_table(
    m: &dyn model::dynamic::DynModel,
    h: &model::study::TimeHistory,
    base: &DynBaseMotion,
) -> Table {
    let d = m.description();
    // the unit of a declared unit per s^2, as a column suffix and a factor
    let acceleration = |unit: &str| generic::shown_unit(&format!("{unit}/s^2"));
    let mut header = vec!["time_s".to_string()];
    let mut factors = Vec::new();
    for c in d.channels.iter() {
        let a = acceleration(&c.unit);
        header.push(format!("base_a{}{}", generic::column(&c.name), a.suffix));
        factors.push(a.per_declared);
    }
    for c in d.coordinates.iter() {
        let s = generic::shown_unit(&c.unit);
        header.push(format!("{}{}", generic::column(&c.name), s.suffix));
        factors.push(s.per_declared);
    }
    for o in d.outputs.iter() {
        let a = acceleration(&o.unit);
        header.push(format!(
            "{}_acceleration{}",
            generic::column(&o.name),
            a.suffix
        ));
        factors.push(a.per_declared);
    }
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&hdr);
    let traj = &h.trajectory;
    for k in 0..traj.len() {
        let b = base.at(traj.time[k]);
        let values = b
            .acceleration
            .iter()
            .chain(traj.q[k].iter())
            .chain(traj.outputs[k].acceleration.iter());
        let mut row = vec![format!("{:.9}", traj.time[k])];
        row.extend(values.zip(&factors).map(|(v, f)| format!("{:.6e}", v * f)));
        t.push(row);
    }
    t
}

/// A base acceleration flag, checked against [`MAX_BASE_ACCELERATION_M_S2`].
fn base_acceleration(flag: &str, v: f64) -> Result<(), CliError> {
    if v.is_finite() && v.abs() <= MAX_BASE_ACCELERATION_M_S2 {
        Ok(())
    } else {
        Err(CliError::msg(format!(
            "{flag} {} m/s^2 is beyond {} m/s^2 (about 10,000 g): not a motion this \
             small-vibration model describes",
            readable(v),
            readable(MAX_BASE_ACCELERATION_M_S2)
        )))
    }
}

/// A simulation option's error in the words of the flags the user typed (`--duration`,
/// `--step`) rather than the library's option names.
fn flag_error(e: SimulationError) -> CliError {
    match e {
        SimulationError::InvalidOption {
            name,
            value,
            reason,
        } => {
            let flag = match name {
                "t_end" => "--duration",
                "output_step" => "--step",
                other => other,
            };
            let reason = reason
                .replace("t_end", "--duration")
                .replace("output_step", "--step");
            CliError::msg(format!("invalid {flag} {} s: {reason}", readable(value)))
        }
        e => CliError::from_source(e),
    }
}

/// The one excitation given: sine, random or record.
fn excitation(a: &SimulateArgs) -> Result<Channel, CliError> {
    if let Some(peak) = a.sine {
        Channel::sine_acceleration(peak, a.frequency, 0.0).map_err(CliError::from_source)
    } else if let Some(rms) = a.random {
        if !(rms.is_finite() && rms >= 0.0) {
            return Err(CliError::msg(format!(
                "--random must be a non-negative finite RMS base acceleration (m/s^2), found {}",
                readable(rms)
            )));
        }
        let fs = (1.0 / a.step).min(MAX_RANDOM_RATE_HZ);
        let n = (a.duration * fs).ceil() as usize + 2;
        let acc = band_limited_noise(n, fs, a.band_low, a.band_high, rms, a.seed)
            .map_err(CliError::from_source)?;
        let record = Record::uniform(0.0, 1.0 / fs, acc).map_err(CliError::from_source)?;
        Ok(Channel::Record(record))
    } else if let Some(path) = &a.record {
        let record = read_record(a, path)?;
        check_overlap(path, &record, a.duration)?;
        let peak = record
            .acceleration()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        base_acceleration(&format!("{}: the record's peak", path.display()), peak)?;
        Ok(Channel::Record(record))
    } else {
        Err(CliError::msg(
            "give exactly one excitation: --sine PEAK, --random RMS or --record FILE",
        ))
    }
}

/// The `--record` file: two columns (time, acceleration) as the library reads them, or the
/// `time_s` column and the acceleration column by name (`--record-column`, default
/// `base_a<channel>_m_s2`), so that `simulate --csv` output can be replayed.
fn read_record(a: &SimulateArgs, path: &std::path::Path) -> Result<Record, CliError> {
    let text = read(path, "acceleration record")?;
    let in_file = |e: model::analysis::csv::CsvError| {
        CliError::from_source(e.in_file(path.display().to_string()))
    };
    let table = read_numeric_csv(&text, &Columns::any()).map_err(in_file)?;
    if a.record_column.is_none() && table.header.len() == 2 {
        return Record::from_csv(&text).map_err(|e| CliError::context(path.display(), e));
    }
    let wanted = a
        .record_column
        .clone()
        .unwrap_or_else(|| format!("base_a{}_m_s2", a.channel.as_deref().unwrap_or("x")));
    let column = |name: &str| {
        table.column(name).map(<[f64]>::to_vec).ok_or_else(|| {
            CliError::msg(format!(
                "{} line {}: the header `{}` has no column `{name}` (name the acceleration \
                 with --record-column; the time column must be `time_s`)",
                path.display(),
                table.header_line,
                table.header.join(",")
            ))
        })
    };
    Record::new(column("time_s")?, column(&wanted)?)
        .map_err(|e| CliError::context(path.display(), e))
}

/// What the run's excitation is, for the summary.
/// A record that does not overlap the simulated interval `[0, duration]` would leave the base
/// at rest for the whole run (the acceleration outside a record is zero): that is an error,
/// not a quiet zero response.
fn check_overlap(path: &std::path::Path, r: &Record, duration: f64) -> Result<(), CliError> {
    let (Some(&start), Some(&end)) = (r.time().first(), r.time().last()) else {
        return Ok(());
    };
    if start >= duration || end <= 0.0 {
        return Err(CliError::msg(format!(
            "{}: the record covers t = {} to {} s, outside the simulated 0 to {} s \
             (--duration): the base would not move",
            path.display(),
            readable(start),
            readable(end),
            readable(duration)
        )));
    }
    Ok(())
}

fn describe(a: &SimulateArgs, input: &str, channel: &Channel) -> String {
    if let Some(peak) = a.sine {
        format!(
            "{} m/s^2 ({} g) sine at {} Hz in {input}",
            readable(peak),
            readable(peak / STANDARD_GRAVITY_M_S2),
            readable(a.frequency)
        )
    } else if let Some(r) = a.random {
        format!(
            "random {} m/s^2 rms, {}-{} Hz, in {input}",
            readable(r),
            readable(a.band_low),
            readable(a.band_high)
        )
    } else {
        let mut notes = Vec::new();
        if let Some((start, end)) = record_span(channel) {
            if start > 0.0 {
                notes.push(format!(
                    "it starts at {} s; zero acceleration before",
                    readable(start)
                ));
            }
            if end < a.duration {
                notes.push(format!(
                    "it ends at {} s; zero acceleration from there to {} s",
                    readable(end),
                    readable(a.duration)
                ));
            }
        }
        if notes.is_empty() {
            format!("record in {input}")
        } else {
            format!("record in {input} ({})", notes.join("; "))
        }
    }
}

/// The first and last sample times of a recorded channel (outside them the acceleration is
/// zero).
fn record_span(c: &Channel) -> Option<(f64, f64)> {
    match c {
        Channel::Record(r) => Some((*r.time().first()?, *r.time().last()?)),
        _ => None,
    }
}
