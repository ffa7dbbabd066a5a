//! `headneck frf`: the frequency response to base acceleration and the head's
//! transmissibility.

use model::analysis::frf::{components, linear_grid};
use thesis::study::{case_response, CaseResponse, Inputs, Peak, StudyError};
use thesis::units::n_m_to_n_cm;

use super::{case_named, damping_ratio, frequency_flag, refuse_old_input, spring_of};
use crate::args::FrfArgs;
use crate::output::write_files;
use crate::table::{num, Table};
use crate::units::{quantity, readable, Dimension};
use crate::CliError;

/// The most frequencies a run computes (a bound on memory and time).
const MAX_POINTS: usize = 1_000_000;

/// Runs `frf`.
pub fn run(a: &FrfArgs, inp: &Inputs) -> Result<String, CliError> {
    refuse_old_input(&a.old_input, "--channel")?;
    check(a)?;
    let case = case_named(&a.case.case)?;
    let model = a.case.model.0;
    let axis = model.axis_named(&a.channel)?;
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
    frequency_flag("--to", a.to, false)?;
    if !(a.from.is_finite() && a.to.is_finite() && a.from > 0.0 && a.to > a.from) {
        return Err(CliError::msg(format!(
            "frequencies out of order: need 0 < --from < --to, got --from {} --to {}",
            quantity(a.from, Dimension::Frequency),
            quantity(a.to, Dimension::Frequency)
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

/// Per frequency: every coordinate's response to the base acceleration (magnitude, phase,
/// real and imaginary part; every coordinate is an angle, so rad per m/s^2) and the head's
/// transmissibility. `fit --data` reads the `theta_h_re_*`/`theta_h_im_*` columns.
fn table(r: &CaseResponse) -> Table {
    let mut header = vec!["frequency_hz".to_string()];
    for n in &r.coordinate_names {
        for part in ["mag", "phase", "re", "im"] {
            let unit = if part == "phase" {
                "deg"
            } else {
                "rad_per_m_s2"
            };
            header.push(format!("{n}_{part}_{unit}"));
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
    let show = |p: Option<Peak>, unit: &str| {
        p.map_or("none in the band".to_string(), |p| {
            format!(
                "{}{unit} at {} Hz",
                readable(p.value),
                readable(p.frequency_hz)
            )
        })
    };
    let axis = r.axis.name();
    format!(
        "case {}, beta_thetaH {}, damping ratio {}, channel {axis}\n\
         theta_H response peak: {}\n\
         head {axis} transmissibility peak: {}\n\
         {} frequencies from {} to {} Hz{}\n",
        r.case.name(),
        quantity(n_m_to_n_cm(r.beta), Dimension::RotationalStiffness),
        readable(r.damping_ratio),
        show(r.head_flexion_peak(), " rad/(m/s^2)"),
        show(r.transmissibility_peak(), ""),
        a.points,
        readable(a.from),
        readable(a.to),
        if a.out.csv.is_some() || a.out.json.is_some() {
            " (full table written)"
        } else {
            "; use --csv/--json for the full table"
        }
    )
}
