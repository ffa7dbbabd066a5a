//! `headneck simulate`: the nonlinear 4-DOF model under prescribed base motion.

use model::analysis::simulate::{BaseMotion, Channel, Record, SimulationError, SimulationOptions};
use model::analysis::spectra::band_limited_noise;
use model::models::HeadNeck4;
use thesis::study::{time_history, Axis, CaseModel, Inputs, ModelKind, StudyError, TimeHistory};
use thesis::units::{n_m_to_n_cm, STANDARD_GRAVITY};

use super::{case_named, spring_of};
use crate::args::SimulateArgs;
use crate::output::{progress, read, write_files};
use crate::table::Table;
use crate::CliError;

/// The highest sampling rate of the random excitation, Hz: above the band of interest, and it
/// bounds the record's length for small `--step`.
const MAX_RANDOM_RATE_HZ: f64 = 1000.0;

/// Runs `simulate`.
pub fn run(a: &SimulateArgs, inp: &Inputs, quiet: bool) -> Result<String, CliError> {
    if a.case.model.0 != ModelKind::FourDof {
        return Err(CliError::msg(
            "simulate runs the 4-DOF model (HeadNeck4): --model must be 4dof",
        ));
    }
    let case = case_named(&a.case.case)?;
    let spring = spring_of(&a.case)?;
    let (base, what) = base_motion(a)?;
    let spinner = progress(quiet, None, "simulating");
    let run = time_history(inp, case, spring, &base, &options(a));
    spinner.finish_and_clear();
    let h = run.map_err(|e| match e {
        StudyError::UnstableStart(_) => CliError::with_hint(e, "raise --beta"),
        e => CliError::from(e),
    })?;
    write_files(&table(&h), &a.out)?;
    let traj = &h.trajectory;
    Ok(format!(
        "case {}, beta_thetaH {:.2} N cm/rad, {what}, {} s\n{} samples, {} steps accepted, {} rejected\n\
         peak |theta_H - theta_H,eq| = {:.4e} rad (from rest in the static equilibrium)\n",
        case.name(),
        n_m_to_n_cm(h.beta),
        a.duration,
        traj.len(),
        traj.stats.accepted_steps,
        traj.stats.rejected_steps,
        h.peak_deviation(HeadNeck4::Q_THETA_H)
    ) + &h
        .warnings()
        .iter()
        .map(|w| format!("warning: {w}\n"))
        .collect::<String>())
}

fn options(a: &SimulateArgs) -> SimulationOptions {
    SimulationOptions {
        t_end: a.duration,
        output_step: a.step,
        ..SimulationOptions::default()
    }
}

/// The time history: the coordinates and the head's acceleration.
fn table(h: &TimeHistory) -> Table {
    let mut t = Table::new(&[
        "time_s", "theta_n", "phi_n", "theta_h", "phi_h", "head_ax", "head_ay", "head_az",
    ]);
    let traj = &h.trajectory;
    for k in 0..traj.len() {
        let q = traj.q[k];
        let acc = traj.outputs[k].acceleration;
        let mut row = vec![format!("{:.5}", traj.time[k])];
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
    let axis = ModelKind::FourDof.axis_named(&a.input)?;
    let ch = <HeadNeck4 as CaseModel<4, 3, 6>>::channel(axis)
        .ok_or_else(|| CliError::msg(format!("HeadNeck4 has no channel along {}", axis.name())))?;
    options(a).validate().map_err(flag_error)?;
    let given = [a.sine.is_some(), a.random.is_some(), a.record.is_some()]
        .iter()
        .filter(|b| **b)
        .count();
    if given != 1 {
        return Err(CliError::msg(
            "give exactly one excitation: --sine G, --random RMS or --record CSV",
        ));
    }
    let channel = excitation(a)?;
    let what = describe(a, axis, &channel);
    let mut channels = [Channel::Zero, Channel::Zero, Channel::Zero];
    channels[ch] = channel;
    Ok((BaseMotion { channels }, what))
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
            CliError::msg(format!("invalid {flag} {value} s: {reason}"))
        }
        e => CliError::from_source(e),
    }
}

/// The one excitation given: sine, random or record.
fn excitation(a: &SimulateArgs) -> Result<Channel, CliError> {
    if let Some(g) = a.sine {
        Channel::sine_acceleration(g * STANDARD_GRAVITY, a.frequency, 0.0)
            .map_err(CliError::from_source)
    } else if let Some(rms) = a.random {
        let fs = (1.0 / a.step).min(MAX_RANDOM_RATE_HZ);
        let n = (a.duration * fs).ceil() as usize + 2;
        let acc = band_limited_noise(n, fs, a.band_low, a.band_high, rms, a.seed)
            .map_err(CliError::from_source)?;
        let record = Record::uniform(0.0, 1.0 / fs, acc).map_err(CliError::from_source)?;
        Ok(Channel::Record(record))
    } else if let Some(path) = &a.record {
        let record = Record::from_csv(&read(path, "acceleration record")?)
            .map_err(|e| CliError::context(path.display(), e))?;
        check_overlap(path, &record, a.duration)?;
        Ok(Channel::Record(record))
    } else {
        Err(CliError::msg(
            "give exactly one excitation: --sine G, --random RMS or --record CSV",
        ))
    }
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
            "{}: the record covers t = {start} to {end} s, outside the simulated 0 to {duration} s \
             (--duration): the base would not move",
            path.display()
        )));
    }
    Ok(())
}

fn describe(a: &SimulateArgs, axis: Axis, channel: &Channel) -> String {
    let input = axis.name();
    if let Some(g) = a.sine {
        format!("{g} g sine at {} Hz in {input}", a.frequency)
    } else if let Some(r) = a.random {
        format!(
            "random {r} m/s^2 rms, {}-{} Hz, in {input}",
            a.band_low, a.band_high
        )
    } else {
        let mut notes = Vec::new();
        if let Some((start, end)) = record_span(channel) {
            if start > 0.0 {
                notes.push(format!("it starts at {start} s; zero acceleration before"));
            }
            if end < a.duration {
                notes.push(format!(
                    "it ends at {end} s; zero acceleration from there to {} s",
                    a.duration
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
