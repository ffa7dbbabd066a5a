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
}

/// Runs `spectra`.
pub fn run(a: &SpectraArgs) -> Result<String, CliError> {
    let s = parse(&a.input, &read(&a.input, "record")?)?;
    let dt = sample_interval(&a.input, &s.time)?;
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
    })
}

/// The record's sample interval, checked: at least two samples, increasing and uniform times.
fn sample_interval(path: &Path, t: &[f64]) -> Result<f64, CliError> {
    if t.len() < 2 {
        return Err(CliError::msg(format!(
            "{}: fewer than 2 samples",
            path.display()
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(CliError::msg(format!(
            "{}: times must increase",
            path.display()
        )));
    }
    if let Some(k) = t
        .windows(2)
        .position(|w| ((w[1] - w[0]) - dt).abs() > 1e-6 * dt)
    {
        return Err(CliError::msg(format!(
            "{}: samples are not uniformly spaced (interval {} at sample {}, mean {dt})",
            path.display(),
            t[k + 1] - t[k],
            k + 1
        )));
    }
    Ok(dt)
}
