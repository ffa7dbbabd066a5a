//! Measured frequency-response data `H_meas(f_k)` and its CSV form
//! (`frequency_hz,real,imag`, read by the shared [`crate::analysis::csv`] reader).

use super::{Complex64, FitError};
use crate::analysis::csv::{read_numeric_csv, Columns, CsvError, CsvErrorKind, NumericTable};

/// The CSV header [`read_frf_csv`] requires (case-insensitive, spaces around names allowed).
pub const CSV_HEADER: [&str; 3] = ["frequency_hz", "real", "imag"];

/// The fewest frequencies a measured response may have.
pub const MIN_POINTS: usize = 3;

/// A measured frequency response: one complex value per frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredFrf {
    /// Frequencies, Hz (positive, strictly increasing).
    pub frequency_hz: Vec<f64>,
    /// The response at each frequency (e.g. rad per m/s² of base acceleration).
    pub value: Vec<Complex64>,
}

impl MeasuredFrf {
    /// Checked construction (see [`MeasuredFrf::validate`]).
    pub fn new(frequency_hz: Vec<f64>, value: Vec<Complex64>) -> Result<Self, FitError> {
        let d = MeasuredFrf {
            frequency_hz,
            value,
        };
        d.validate()?;
        Ok(d)
    }

    /// Number of frequencies.
    pub fn len(&self) -> usize {
        self.frequency_hz.len()
    }

    /// Whether there are no frequencies.
    pub fn is_empty(&self) -> bool {
        self.frequency_hz.is_empty()
    }

    /// Checks equal lengths, at least [`MIN_POINTS`] points, finite values and positive,
    /// strictly increasing frequencies. The `line` of an error is the 0-based point index.
    pub fn validate(&self) -> Result<(), FitError> {
        if self.frequency_hz.len() != self.value.len() {
            return Err(FitError::InvalidData(format!(
                "{} frequencies but {} values",
                self.frequency_hz.len(),
                self.value.len()
            )));
        }
        let mut previous: Option<f64> = None;
        for (k, (&f, v)) in self.frequency_hz.iter().zip(&self.value).enumerate() {
            check_point(k, f, v.re, v.im, previous)?;
            previous = Some(f);
        }
        if self.len() < MIN_POINTS {
            return Err(FitError::TooFewPoints {
                found: self.len(),
                required: MIN_POINTS,
            });
        }
        Ok(())
    }

    /// The data as CSV in the format [`read_frf_csv`] reads: each line of `comment` as a `# `
    /// comment, the header, then one row per frequency (shortest round-trip number format).
    pub fn to_csv(&self, comment: &str) -> String {
        let mut s = String::new();
        for line in comment.lines() {
            if line.is_empty() {
                s.push_str("#\n");
            } else {
                s.push_str("# ");
                s.push_str(line);
                s.push('\n');
            }
        }
        s.push_str(&CSV_HEADER.join(","));
        s.push('\n');
        for (f, v) in self.frequency_hz.iter().zip(&self.value) {
            s.push_str(&format!("{f},{:e},{:e}\n", v.re, v.im));
        }
        s
    }
}

/// The checks shared by the CSV reader and [`MeasuredFrf::validate`].
fn check_point(
    line: usize,
    f: f64,
    re: f64,
    im: f64,
    previous: Option<f64>,
) -> Result<(), FitError> {
    for (value, column) in [(f, CSV_HEADER[0]), (re, CSV_HEADER[1]), (im, CSV_HEADER[2])] {
        if !value.is_finite() {
            return Err(FitError::NonFiniteValue { line, column });
        }
    }
    if f <= 0.0 {
        return Err(FitError::NonPositiveFrequency { line, value: f });
    }
    if let Some(previous) = previous {
        if f <= previous {
            return Err(FitError::NonIncreasingFrequency {
                line,
                previous,
                value: f,
            });
        }
    }
    Ok(())
}

/// Reads a measured frequency response from CSV text with the columns
/// `frequency_hz,real,imag`.
///
/// Format: that of [`crate::analysis::csv`] (a header line, `#` comments and blank lines
/// skipped anywhere, `\r\n` accepted, a byte-order mark dropped), with the header exactly
/// `frequency_hz,real,imag` (case-insensitive, spaces around the names allowed) and three
/// numbers per row. Frequencies must be positive and strictly increasing, every value finite,
/// and there must be at least [`MIN_POINTS`] rows. Errors name the 1-based line.
pub fn read_frf_csv(text: &str) -> Result<MeasuredFrf, FitError> {
    let table = read_numeric_csv(text, &Columns::exact(&CSV_HEADER)).map_err(reader_error)?;
    measured_from_table(table)
}

/// Reads a measured frequency response from CSV text whose header names, among any others,
/// the columns `frequency`, `real` and `imag` (case-insensitive): e.g. the
/// `frequency_hz,theta_h_re_rad_per_m_s2,theta_h_im_rad_per_m_s2` of a computed response, or
/// the H1 columns of an estimated one. The format and checks are [`read_frf_csv`]'s; a missing
/// column is [`FitError::MissingColumn`].
pub fn read_frf_csv_named(
    text: &str,
    frequency: &str,
    real: &str,
    imag: &str,
) -> Result<MeasuredFrf, FitError> {
    let table = read_numeric_csv(text, &Columns::any()).map_err(|e| match e.kind {
        CsvErrorKind::NonFinite { .. } => FitError::MalformedRow {
            line: e.line,
            error: e,
        },
        _ => reader_error(e),
    })?;
    let mut picked = Vec::new();
    for wanted in [frequency, real, imag] {
        let Some(i) = table.index_of(wanted) else {
            return Err(FitError::MissingColumn {
                line: table.header_line,
                wanted: wanted.to_string(),
                found: table.header.join(","),
            });
        };
        picked.push(table.columns[i].clone());
    }
    measured_from_table(NumericTable {
        columns: picked,
        ..table
    })
}

/// The points of a table read with the columns [`CSV_HEADER`], checked row by row so that an
/// error names the row's line.
fn measured_from_table(table: NumericTable) -> Result<MeasuredFrf, FitError> {
    // The reader returns one column per name of CSV_HEADER.
    let mut columns = table.columns.into_iter();
    let mut next = || columns.next().unwrap_or_default();
    let (frequency_hz, re, im) = (next(), next(), next());
    for k in 0..frequency_hz.len() {
        let previous = k.checked_sub(1).map(|j| frequency_hz[j]);
        check_point(table.lines[k], frequency_hz[k], re[k], im[k], previous)?;
    }
    if frequency_hz.len() < MIN_POINTS {
        return Err(FitError::TooFewPoints {
            found: frequency_hz.len(),
            required: MIN_POINTS,
        });
    }
    let value = re
        .into_iter()
        .zip(im)
        .map(|(re, im)| Complex64::new(re, im))
        .collect();
    Ok(MeasuredFrf {
        frequency_hz,
        value,
    })
}

/// The reader's error as a [`FitError`]: the header errors and non-finite values keep their
/// own variants, every other malformed line is wrapped whole.
fn reader_error(error: CsvError) -> FitError {
    let line = error.line;
    match &error.kind {
        CsvErrorKind::MissingHeader { .. } => FitError::MissingHeader,
        CsvErrorKind::HeaderIsData { found, .. } | CsvErrorKind::HeaderMismatch { found, .. } => {
            FitError::BadHeader {
                line,
                found: found.clone(),
            }
        }
        CsvErrorKind::NonFinite { column, .. } if *column < CSV_HEADER.len() => {
            FitError::NonFiniteValue {
                line,
                column: CSV_HEADER[*column],
            }
        }
        _ => FitError::MalformedRow { line, error },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_columns_are_picked_from_any_header() {
        let text = "frequency_hz,theta_n_re_rad_per_m_s2,theta_h_re_rad_per_m_s2,\
                    theta_h_im_rad_per_m_s2\n1,9,0.5,-0.25\n2,9,0.4,-0.2\n3,9,0.3,-0.1\n";
        let d = read_frf_csv_named(
            text,
            "frequency_hz",
            "theta_h_re_rad_per_m_s2",
            "THETA_H_IM_RAD_PER_M_S2",
        )
        .unwrap();
        assert_eq!(d.frequency_hz, [1.0, 2.0, 3.0]);
        assert_eq!(d.value[0], Complex64::new(0.5, -0.25));
        let e = read_frf_csv_named(text, "frequency_hz", "real", "imag").unwrap_err();
        assert!(
            matches!(&e, FitError::MissingColumn { line: 1, wanted, .. } if wanted == "real"),
            "{e}"
        );
        // A non-finite value in a fourth column names that column (not an index into the
        // three-column header).
        let e = read_frf_csv_named("a,f,r,i\n1,1,1,inf\n", "f", "r", "a").unwrap_err();
        assert!(e.to_string().contains("column `i`"), "{e}");
    }
}
