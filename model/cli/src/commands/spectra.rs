//! `headneck spectra`: Welch spectra, the H1 transfer estimate and the coherence of a measured
//! record.

use std::path::Path;

use model::analysis::csv::{read_numeric_csv, Columns, NumericTable};
use model::analysis::spectra::{cross_spectra, WelchOptions};

use super::refuse_old_input;
use crate::args::SpectraArgs;
use crate::output::{emit, read};
use crate::table::{num, Table};
use crate::units::{readable, UNIT_SUFFIXES};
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
    refuse_old_input(&a.old_input, "--record")?;
    let path = a
        .record
        .as_deref()
        .ok_or_else(|| CliError::msg("give the record: --record FILE"))?;
    crate::output::refuse_overwriting_input(&a.out, "--record", Some(path))?;
    let (s, names) = parse(path, &read(path, "record")?, a)?;
    let dt = sample_interval(path, &s.time, &s.lines)?;
    let (lo, hi) = s
        .input
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    if lo == hi {
        return Err(CliError::msg(format!(
            "{}: the input column `{}` is constant ({}): it excites nothing, so no transfer \
             function can be estimated from it (name the excitation with --input-column)",
            path.display(),
            names.input,
            readable(lo)
        )));
    }
    let sp = cross_spectra(&s.input, &s.output, 1.0 / dt, &WelchOptions::new(a.segment))
        .map_err(CliError::from_source)?;
    let (input_unit, output_unit) = (unit_of(&names.input), unit_of(&names.output));
    let ratio = match (input_unit, output_unit) {
        (Some(i), Some(o)) => format!("_{o}_per_{i}"),
        _ => String::new(),
    };
    let sxx = format!("sxx{}", spectral_density_unit(input_unit));
    let syy = format!("syy{}", spectral_density_unit(output_unit));
    let (re, im, mag) = (
        format!("h1_re{ratio}"),
        format!("h1_im{ratio}"),
        format!("h1_mag{ratio}"),
    );
    let mut t = Table::new(&["frequency_hz", &sxx, &syy, &re, &im, &mag, "coherence"]);
    // The 0 Hz bin holds no estimate: Welch's segments have their mean removed. Leaving it out
    // also lets the table feed `fit --data`, which needs positive frequencies.
    for k in (0..sp.frequency.len()).filter(|&k| sp.frequency[k] > 0.0) {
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
        "H1 of `{}` over `{}`: {} segments of {} samples, fs = {} Hz (the 0 Hz bin is left \
         out: each segment's mean is removed)\n{}",
        names.output,
        names.input,
        sp.segments,
        a.segment,
        readable(1.0 / dt),
        emit(&t, &a.out)?
    ))
}

/// The unit suffix a column name ends in (the longest of [`UNIT_SUFFIXES`]), without its
/// leading `_`: `m_s2` for `base_ax_m_s2`.
fn unit_of(name: &str) -> Option<&'static str> {
    let lower = name.to_ascii_lowercase();
    UNIT_SUFFIXES
        .iter()
        .filter(|s| lower.ends_with(*s))
        .max_by_key(|s| s.len())
        .map(|s| &s[1..])
}

/// The suffix of a power spectral density of a quantity in `unit`: `_m2_s4_per_hz` for m/s^2,
/// `_rad2_per_hz` for rad; `_per_hz` alone when the column's unit is unknown.
fn spectral_density_unit(unit: Option<&str>) -> String {
    // Square every factor: `m_s2` -> `m2_s4`, `n_cm_per_rad` -> `n2_cm2_per_rad2`.
    let squared = unit.map(|u| {
        u.split('_')
            .map(|factor| {
                if factor == "per" {
                    return factor.to_string();
                }
                let base = factor.trim_end_matches(|c: char| c.is_ascii_digit());
                let power: u32 = factor[base.len()..].parse().unwrap_or(1);
                format!("{base}{}", 2 * power)
            })
            .collect::<Vec<_>>()
            .join("_")
    });
    match squared {
        Some(u) => format!("_{u}_per_hz"),
        None => "_per_hz".to_string(),
    }
}

/// The columns a run reads.
struct Names {
    input: String,
    output: String,
}

/// The time, input and output columns of the CSV, picked by name (`--time-column`,
/// `--input-column`, `--output-column`, or the defaults that match `simulate --csv`), read by
/// the library's one numeric CSV reader (`model::analysis::csv`: a header line naming the
/// columns, `#` comments and blank lines skipped, line-numbered errors naming the file).
fn parse(path: &Path, text: &str, a: &SpectraArgs) -> Result<(Samples, Names), CliError> {
    let table = read_numeric_csv(text, &Columns::any())
        .map_err(|e| CliError::from_source(e.in_file(path.display().to_string())))?;
    let header = table.header.join(",");
    let missing = |what: &str, name: &str| {
        CliError::msg(format!(
            "{} line {}: the header `{header}` has no {what} column `{name}`",
            path.display(),
            table.header_line
        ))
    };
    let by_position = |what: &str, k: usize, flag: &str| {
        table.header.get(k).cloned().ok_or_else(|| {
            CliError::msg(format!(
                "{} line {}: the header `{header}` has no {what} column: name it with {flag}",
                path.display(),
                table.header_line
            ))
        })
    };
    let time = match &a.time_column {
        Some(n) => n.clone(),
        None if table.index_of("time_s").is_some() => "time_s".into(),
        None => {
            let first = by_position("time", 0, "--time-column")?;
            // A first column that names a unit other than seconds (an `frf` CSV's
            // `frequency_hz`) is not a time, whatever its position.
            if crate::units::column_has_unit(&first) && !first.ends_with("_s") {
                return Err(CliError::msg(format!(
                    "{} line {}: the first column `{first}` is not a time (its unit is not s) \
                     and there is no `time_s` column; spectra needs a time history such as \
                     `simulate --csv` writes (an `frf` CSV feeds `fit --data`), or name the \
                     time column with --time-column",
                    path.display(),
                    table.header_line
                )));
            }
            first
        }
    };
    let input = match &a.input_column {
        Some(n) => n.clone(),
        None => {
            default_input(&table).map_or_else(|| by_position("input", 1, "--input-column"), Ok)?
        }
    };
    let output = match &a.output_column {
        Some(n) => n.clone(),
        None if table.index_of("theta_h_rad").is_some() => "theta_h_rad".into(),
        None => by_position("output", 2, "--output-column")?,
    };
    let column = |what: &str, name: &str| {
        table
            .column(name)
            .map(<[f64]>::to_vec)
            .ok_or_else(|| missing(what, name))
    };
    let samples = Samples {
        time: column("time", &time)?,
        input: column("input", &input)?,
        output: column("output", &output)?,
        lines: table.lines.clone(),
    };
    Ok((samples, Names { input, output }))
}

/// simulate's excitation: the one `base_a*_m_s2` column that is not all zero.
fn default_input(table: &NumericTable) -> Option<String> {
    let moving: Vec<&String> = table
        .header
        .iter()
        .zip(&table.columns)
        .filter(|(h, c)| {
            let h = h.to_ascii_lowercase();
            h.starts_with("base_a") && h.ends_with("_m_s2") && c.iter().any(|v| *v != 0.0)
        })
        .map(|(h, _)| h)
        .collect();
    match moving.as_slice() {
        [one] => Some((*one).clone()),
        _ => None,
    }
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
            "{} line {}: times must increase (time {} s after {} s)",
            path.display(),
            at(k + 1),
            readable(t[k + 1]),
            readable(t[k])
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if let Some(k) = t
        .windows(2)
        .position(|w| ((w[1] - w[0]) - dt).abs() > SPACING_TOLERANCE * dt)
    {
        return Err(CliError::msg(format!(
            "{} line {}: samples are not uniformly spaced (interval {} s before this sample, \
             mean {} s; at most {}% deviation is accepted)",
            path.display(),
            at(k + 1),
            readable(t[k + 1] - t[k]),
            readable(dt),
            SPACING_TOLERANCE * 100.0
        )));
    }
    Ok(dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectral_densities_name_the_squared_unit() {
        let psd = |name: &str| spectral_density_unit(unit_of(name));
        assert_eq!(psd("base_ax_m_s2"), "_m2_s4_per_hz");
        assert_eq!(psd("theta_h_rad"), "_rad2_per_hz");
        assert_eq!(psd("head_x_cm"), "_cm2_per_hz");
        assert_eq!(psd("input"), "_per_hz");
        assert_eq!(unit_of("theta_h_re_rad_per_m_s2"), Some("rad_per_m_s2"));
    }
}
