//! `headneck fit`: the 1-DOF model's spring and damping fitted to a measured frequency
//! response.

use model::analysis::fit::{band_weights, read_frf_csv, MIN_POINTS};
use model::models::ThetaH1;
use thesis::fit::{fit_theta_h1_multistart, FitResult, ThetaH1FitOptions};

use crate::output::write_files;
use crate::table::Table;
use thesis::study::Inputs;
use thesis::units::{n_cm_to_n_m, n_m_to_n_cm};

use super::case_named;
use crate::args::FitArgs;
use crate::output::read;
use crate::CliError;

/// Runs `fit`.
pub fn run(a: &FitArgs, inp: &Inputs) -> Result<String, CliError> {
    let case = case_named(&a.case)?;
    let p = inp.case_properties(case)?;
    let data = read_frf_csv(&read(&a.data, "frequency response")?)
        .map_err(|e| CliError::context(a.data.display(), e))?;
    let mut opts = ThetaH1FitOptions {
        free_gain: a.free_gain,
        ..ThetaH1FitOptions::default()
    };
    if let Some(lo) = a.band_low {
        let weights = band_weights(&data, lo, f64::INFINITY);
        let inside = weights.iter().filter(|w| **w > 0.0).count();
        if inside < MIN_POINTS {
            let top = data
                .frequency_hz
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max);
            return Err(CliError::msg(format!(
                "--band-low {lo} Hz leaves {inside} of the data's {} points (the data end at \
                 {top} Hz); the fit needs at least {MIN_POINTS}",
                data.len()
            )));
        }
        opts.fit.weights = Some(weights);
    }
    let m = fit_theta_h1_multistart(
        &p,
        &inp.assumptions,
        &data,
        ThetaH1::CHANNEL_Z,
        (n_cm_to_n_m(a.beta0), a.zeta0),
        &opts,
    )
    .map_err(CliError::from_source)?;
    let r = &m.best;
    let gain = r.gain.map_or(String::new(), |(g, s)| {
        format!("input gain: {g:.4} +- {s:.4}\n")
    });
    let quality = r.quality();
    let text = format!(
        "fitted 1-DOF theta_H model, case {} ({} points)\nbeta_thetaH = {:.2} +- {:.2} N cm/rad\nzeta = {:.4} +- {:.4}\n{gain}\
         correlation(beta, zeta) = {:.3}\nresonance {:.3} +- {:.3} Hz\nrelative rms residual {:.4}\n\
         starts: {} of {} converged, {} agree with the best within 1%\ntermination: {}\nfit quality: {}\n",
        case.name(),
        r.points,
        n_m_to_n_cm(r.beta),
        n_m_to_n_cm(r.beta_std),
        r.zeta,
        r.zeta_std,
        r.correlation,
        r.natural_frequency_hz,
        r.natural_frequency_std_hz,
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

/// The estimates as a table: one row per quantity, with its standard error and unit.
fn estimates(r: &FitResult) -> Table {
    let mut t = Table::new(&["quantity", "value", "std_error", "unit"]);
    // A quantity without a standard error (R^2) leaves that cell empty.
    let mut row = |q: &str, v: f64, s: Option<f64>, unit: &str| {
        let s = s.map_or(String::new(), |s| format!("{s:.6e}"));
        t.push(vec![q.to_string(), format!("{v:.6e}"), s, unit.to_string()]);
    };
    let (beta, beta_std) = (n_m_to_n_cm(r.beta), n_m_to_n_cm(r.beta_std));
    row("beta_theta_h", beta, Some(beta_std), "N*cm/rad");
    row("zeta", r.zeta, Some(r.zeta_std), "1");
    if let Some((g, s)) = r.gain {
        row("input_gain", g, Some(s), "1");
    }
    let (f, f_std) = (r.natural_frequency_hz, r.natural_frequency_std_hz);
    row("resonance", f, Some(f_std), "Hz");
    row("r_squared", r.quality().explained, None, "1");
    t
}
