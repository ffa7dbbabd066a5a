//! `headneck spectra`: Welch spectra, the H1 transfer estimate and the coherence of a measured
//! record.

use std::path::Path;

use model::analysis::csv::{read_numeric_csv, Columns};
use model::analysis::spectra::{cross_spectra, WelchOptions};

use crate::args::SpectraArgs;
use crate::output::{emit, read};
use crate::table::{num, Table};
use crate::CliError;

/// A uniformly sampled input/output record.
struct Samples {
    time: Vec<f64>,
    input: Vec<f64>,
    output: Vec<f64>,
    /// The file's 1-based line of each sample, for messages.
    lines: Vec<usize>,
}

/// How far an interval between samples may stray from the mean interval, relative to it:
/// times printed with a few digits (1024 Hz rounded to microseconds strays by up to 0.1%) are
/// uniform; a dropped or repeated sample (100%) is not. Welch's method uses the mean interval.
const SPACING_TOLERANCE: f64 = 0.01;

/// Runs `spectra`.
pub fn run(a: &SpectraArgs) -> Result<String, CliError> {
    let s = parse(&a.input, &read(&a.input, "record")?)?;
    let dt = sample_interval(&a.input, &s.time, &s.lines)?;
    let sp = cross_spectra(&s.input, &s.output, 1.0 / dt, &WelchOptions::new(a.segment))
        .map_err(CliError::from_source)?;
    let mut t = Table::new(&[
        "frequency_hz",
        "sxx",
        "syy",
        "h1_re",
        "h1_im",
        "h1_mag",
        "coherence",
    ]);
    for k in 0..sp.frequency.len() {
        t.push(vec![
            num(sp.frequency[k], 4),
            format!("{:.5e}", sp.sxx[k]),
            format!("{:.5e}", sp.syy[k]),
            format!("{:.5e}", sp.h1[k].re),
            format!("{:.5e}", sp.h1[k].im),
            format!("{:.5e}", sp.h1[k].norm()),
            num(sp.coherence[k], 4),
        ]);
    }
    Ok(format!(
        "{} segments of {} samples, fs = {:.3} Hz\n{}",
        sp.segments,
        a.segment,
        1.0 / dt,
        emit(&t, &a.out)?
    ))
}

/// The three columns of the CSV (time, input, output), read by the library's one numeric CSV
/// reader (`model::analysis::csv`: a header line naming the columns, `#` comments and blank
/// lines skipped, line-numbered errors naming the file).
fn parse(path: &Path, text: &str) -> Result<Samples, CliError> {
    let table = read_numeric_csv(text, &Columns::described(&["time", "input", "output"]))
        .map_err(|e| CliError::from_source(e.in_file(path.display().to_string())))?;
    let [time, input, output]: [Vec<f64>; 3] = table
        .columns
        .try_into()
        .map_err(|_| CliError::msg("the CSV reader returned other than 3 columns"))?;
    Ok(Samples {
        time,
        input,
        output,
        lines: table.lines,
    })
}

/// The record's sample interval, checked: at least two samples, increasing times, and every
/// interval within [`SPACING_TOLERANCE`] of the mean one. `lines` are the samples' file lines.
fn sample_interval(path: &Path, t: &[f64], lines: &[usize]) -> Result<f64, CliError> {
    if t.len() < 2 {
        return Err(CliError::msg(format!(
            "{}: fewer than 2 samples",
            path.display()
        )));
    }
    let at = |k: usize| lines.get(k).copied().unwrap_or(k + 1);
    if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
        return Err(CliError::msg(format!(
            "{} line {}: times must increase (time {} after {})",
            path.display(),
            at(k + 1),
            t[k + 1],
            t[k]
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if let Some(k) = t
        .windows(2)
        .position(|w| ((w[1] - w[0]) - dt).abs() > SPACING_TOLERANCE * dt)
    {
        return Err(CliError::msg(format!(
            "{} line {}: samples are not uniformly spaced (interval {} s before this sample, \
             mean {dt} s; at most {}% deviation is accepted)",
            path.display(),
            at(k + 1),
            t[k + 1] - t[k],
            SPACING_TOLERANCE * 100.0
        )));
    }
    Ok(dt)
}
