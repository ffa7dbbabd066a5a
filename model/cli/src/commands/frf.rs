//! `headneck frf`: the frequency response to base acceleration and the head's
//! transmissibility.

use model::analysis::frf::{components, linear_grid};
use thesis::study::{case_response, CaseResponse, Inputs, Peak, StudyError};
use thesis::units::n_m_to_n_cm;

use super::{case_named, damping_ratio, spring_of};
use crate::args::FrfArgs;
use crate::output::write_files;
use crate::table::{num, Table};
use crate::CliError;

/// The most frequencies a run computes (a bound on memory and time).
const MAX_POINTS: usize = 1_000_000;

/// Runs `frf`.
pub fn run(a: &FrfArgs, inp: &Inputs) -> Result<String, CliError> {
    check(a)?;
    let case = case_named(&a.case.case)?;
    let model = a.case.model.0;
    let axis = model.axis_named(&a.input)?;
    let spring = spring_of(&a.case)?;
    let grid = linear_grid(a.from, a.to, a.points);
    let r =
        case_response(inp, case, model, spring, a.damping, axis, &grid).map_err(|e| match e {
            StudyError::NoSteadyResponse(_) => CliError::with_hint(e, "raise --beta"),
            e => CliError::from(e),
        })?;
    // The table of every frequency is only made when a file asks for it: at a million points
    // its text is over a gigabyte, and the terminal shows only the summary.
    if a.out.csv.is_some() || a.out.json.is_some() {
        write_files(&table(&r), &a.out)?;
    }
    Ok(summary(a, &r))
}

/// The option checks that need no computation.
fn check(a: &FrfArgs) -> Result<(), CliError> {
    if !(a.from.is_finite() && a.to.is_finite() && a.from > 0.0 && a.to > a.from) {
        return Err(CliError::msg(format!(
            "frequencies out of order: need 0 < --from < --to, got --from {} --to {}",
            a.from, a.to
        )));
    }
    damping_ratio(a.damping)?;
    if !(2..=MAX_POINTS).contains(&a.points) {
        return Err(CliError::msg(format!(
            "--points must be between 2 and {MAX_POINTS}, got {}",
            a.points
        )));
    }
    Ok(())
}

/// Per frequency: every coordinate's response (magnitude, phase, real and imaginary part) and
/// the head's transmissibility.
fn table(r: &CaseResponse) -> Table {
    let mut header = vec!["frequency_hz".to_string()];
    for n in &r.coordinate_names {
        for part in ["mag", "phase_deg", "re", "im"] {
            header.push(format!("{n}_{part}"));
        }
    }
    header.extend([
        "head_transmissibility_mag".to_string(),
        "head_transmissibility_phase_deg".to_string(),
    ]);
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&hdr);
    let comps: Vec<Vec<[f64; 4]>> = r.coordinates.iter().map(|s| components(s)).collect();
    let tc = components(&r.head_transmissibility);
    for (k, f) in r.frequency_hz.iter().enumerate() {
        let mut row = vec![num(*f, 4)];
        for c in &comps {
            row.extend(c[k].iter().map(|v| format!("{v:.6e}")));
        }
        row.push(format!("{:.6e}", tc[k][0]));
        row.push(format!("{:.3}", tc[k][1]));
        t.push(row);
    }
    t
}

/// The run and its two peaks.
fn summary(a: &FrfArgs, r: &CaseResponse) -> String {
    let show = |p: Option<Peak>| p.map_or((0.0, f64::NAN), |p| (p.value, p.frequency_hz));
    let (vpk, fpk) = show(r.head_flexion_peak());
    let (vt, ft) = show(r.transmissibility_peak());
    let axis = r.axis.name();
    format!(
        "case {}, beta_thetaH {:.2} N cm/rad, damping {:.2}, input {axis}\n\
         theta_H response peak: {vpk:.4e} rad/(m/s^2) at {fpk:.3} Hz\n\
         head {axis} transmissibility peak: {vt:.4} at {ft:.3} Hz\n\
         {} frequencies from {} to {} Hz{}\n",
        r.case.name(),
        n_m_to_n_cm(r.beta),
        r.damping_ratio,
        a.points,
        a.from,
        a.to,
        if a.out.csv.is_some() || a.out.json.is_some() {
            " (full table written)"
        } else {
            "; use --csv/--json for the full table"
        }
    )
}
