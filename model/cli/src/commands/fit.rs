//! `headneck fit`: the 1-DOF model's spring and damping fitted to a measured frequency
//! response.

use model::analysis::csv::{read_numeric_csv, Columns};
use model::analysis::fit::{
    band_weights, read_frf_csv, read_frf_csv_named, FitError, MeasuredFrf, MIN_POINTS,
};
use model::models::ThetaH1;
use thesis::fit::{fit_theta_h1_multistart, FitResult, ThetaH1FitOptions};

use crate::output::write_files;
use crate::table::Table;
use thesis::study::Inputs;
use thesis::units::{n_cm_to_n_m, n_m_to_n_cm};

use super::{case_named, MAX_BETA_N_CM_PER_RAD};
use crate::args::FitArgs;
use crate::output::read;
use crate::units::readable;
use crate::CliError;

/// Runs `fit`.
pub fn run(a: &FitArgs, inp: &Inputs) -> Result<String, CliError> {
    crate::output::refuse_overwriting_input(&a.out, "--data", Some(&a.data))?;
    let case = case_named(&a.case)?;
    let channel = match a.channel.as_str() {
        "z" => ThetaH1::CHANNEL_Z,
        "x" => ThetaH1::CHANNEL_X,
        other => {
            return Err(CliError::msg(format!(
                "unknown --channel `{other}`: the 1-DOF model is excited along x or z"
            )))
        }
    };
    check_start(a)?;
    let p = inp.case_properties(case)?;
    let text = read(&a.data, "frequency response")?;
    let data = read_data(a, &text).map_err(|e| CliError::context(a.data.display(), e))?;
    let mut opts = ThetaH1FitOptions {
        free_gain: a.free_gain,
        ..ThetaH1FitOptions::default()
    };
    if a.band_low.is_some() || a.band_high.is_some() {
        opts.fit.weights = Some(band(a, &data)?);
    }
    let m = fit_theta_h1_multistart(
        &p,
        &inp.assumptions,
        &data,
        channel,
        (n_cm_to_n_m(a.beta0), a.zeta0),
        &opts,
    )
    .map_err(|e| match e {
        FitError::NonPhysical {
            parameter: "beta",
            reason,
            ..
        } => CliError::msg(format!("no start gave a physical estimate: {reason}")),
        e => CliError::from_source(e),
    })?;
    let r = &m.best;
    let gain = r.gain.map_or(String::new(), |(g, s)| {
        format!("input gain: {} +- {}\n", readable(g), readable(s))
    });
    let quality = r.quality();
    let stiffness = |v: f64| readable(n_m_to_n_cm(v));
    let text = format!(
        "fitted 1-DOF theta_H model, case {}, channel {} ({} points)\n\
         beta_thetaH = {} +- {} N*cm/rad\nzeta = {} +- {}\n{gain}\
         correlation(beta, zeta) = {:.3}\nresonance {} +- {} Hz\nrelative rms residual {:.4}\n\
         starts: {} of {} converged, {} agree with the best within 1%\ntermination: {}\nfit quality: {}\n",
        case.name(),
        a.channel,
        r.points,
        stiffness(r.beta),
        stiffness(r.beta_std),
        readable(r.zeta),
        readable(r.zeta_std),
        r.correlation,
        readable(r.natural_frequency_hz),
        readable(r.natural_frequency_std_hz),
        r.relative_rms,
        m.converged,
        m.starts,
        m.agreeing,
        r.termination,
        quality.verdict()
    );
    if quality.is_poor() && !a.accept_poor {
        return Err(CliError::msg(format!(
            "{text}the fit is poor (see above): give --accept-poor to accept it"
        )));
    }
    write_files(&estimates(r), &a.out)?;
    Ok(text)
}

/// `--beta0` and `--zeta0`, checked before any fit: a positive finite spring and a damping
/// ratio in (0, 1), so that a message never quotes a converted or non-finite start.
fn check_start(a: &FitArgs) -> Result<(), CliError> {
    if !(a.beta0.is_finite() && a.beta0 > 0.0 && a.beta0 <= MAX_BETA_N_CM_PER_RAD) {
        return Err(CliError::msg(format!(
            "--beta0 must be a spring between 0 and {} N*cm/rad, got {} N*cm/rad",
            readable(MAX_BETA_N_CM_PER_RAD),
            readable(a.beta0)
        )));
    }
    if !(a.zeta0.is_finite() && a.zeta0 > 0.0 && a.zeta0 < 1.0) {
        return Err(CliError::msg(format!(
            "--zeta0 must be a damping ratio in (0, 1), got {}",
            readable(a.zeta0)
        )));
    }
    Ok(())
}

/// The measured response: the columns `--real-column`/`--imag-column` name, or the first of
/// [`COLUMN_PAIRS`] the header has (exactly `frequency_hz,real,imag` keeps its own reader).
fn read_data(a: &FitArgs, text: &str) -> Result<MeasuredFrf, FitError> {
    if a.real_column.is_none() && a.imag_column.is_none() {
        let header = read_numeric_csv(text, &Columns::any())
            .map(|t| t.header)
            .unwrap_or_default();
        let has = |name: &str| header.iter().any(|h| h.eq_ignore_ascii_case(name));
        let pair = COLUMN_PAIRS.iter().find(|(re, im)| has(re) && has(im));
        return match pair {
            Some((re, im)) if (*re, *im) != ("real", "imag") => {
                read_frf_csv_named(text, "frequency_hz", re, im)
            }
            _ => read_frf_csv(text),
        };
    }
    let re = a.real_column.as_deref().unwrap_or("real");
    let im = a.imag_column.as_deref().unwrap_or("imag");
    read_frf_csv_named(text, "frequency_hz", re, im)
}

/// The real and imaginary columns `fit` looks for, in order: its own format, `frf --csv`'s
/// head flexion, and `spectra --csv`'s H1 of theta_H over the base acceleration.
pub const COLUMN_PAIRS: [(&str, &str); 3] = [
    ("real", "imag"),
    ("theta_h_re_rad_per_m_s2", "theta_h_im_rad_per_m_s2"),
    ("h1_re_rad_per_m_s2", "h1_im_rad_per_m_s2"),
];

/// The weights of `--band-low`/`--band-high`, checked: the band must keep enough points.
fn band(a: &FitArgs, data: &MeasuredFrf) -> Result<Vec<f64>, CliError> {
    let lo = a.band_low.unwrap_or(0.0);
    let hi = a.band_high.unwrap_or(f64::INFINITY);
    if lo.is_nan() || hi.is_nan() || hi <= lo {
        return Err(CliError::msg(format!(
            "the band --band-low {} Hz to --band-high {} Hz is empty",
            readable(lo),
            readable(hi)
        )));
    }
    let weights = band_weights(data, lo, hi);
    let inside = weights.iter().filter(|w| **w > 0.0).count();
    if inside < MIN_POINTS {
        let first = data.frequency_hz.first().copied().unwrap_or(f64::NAN);
        let last = data.frequency_hz.last().copied().unwrap_or(f64::NAN);
        let what = match (a.band_low, a.band_high) {
            (Some(lo), None) => format!("--band-low {} Hz", readable(lo)),
            (None, Some(hi)) => format!("--band-high {} Hz", readable(hi)),
            _ => format!("the band {} to {} Hz", readable(lo), readable(hi)),
        };
        return Err(CliError::msg(format!(
            "{what} leaves {inside} of the data's {} points (the data cover {} to {} Hz); the \
             fit needs at least {MIN_POINTS}",
            data.len(),
            readable(first),
            readable(last)
        )));
    }
    Ok(weights)
}

/// The estimates as one row, every column named with its unit: the spring in N*cm/rad, the
/// damping ratio, the input gain (when fitted), the resonance in Hz, each with its standard
/// error, the beta-zeta correlation and R^2.
fn estimates(r: &FitResult) -> Table {
    let mut header = vec![
        "beta_theta_h_n_cm_per_rad",
        "beta_theta_h_std_n_cm_per_rad",
        "zeta",
        "zeta_std",
    ];
    let mut row = vec![
        format!("{:.6e}", n_m_to_n_cm(r.beta)),
        format!("{:.6e}", n_m_to_n_cm(r.beta_std)),
        format!("{:.6e}", r.zeta),
        format!("{:.6e}", r.zeta_std),
    ];
    if let Some((g, s)) = r.gain {
        header.extend(["input_gain", "input_gain_std"]);
        row.extend([format!("{g:.6e}"), format!("{s:.6e}")]);
    }
    header.extend([
        "resonance_hz",
        "resonance_std_hz",
        "correlation_beta_zeta",
        "r_squared",
    ]);
    row.extend([
        format!("{:.6e}", r.natural_frequency_hz),
        format!("{:.6e}", r.natural_frequency_std_hz),
        format!("{:.6e}", r.correlation),
        format!("{:.6e}", r.quality().explained),
    ]);
    let mut t = Table::new(&header);
    t.push(row);
    t
}
