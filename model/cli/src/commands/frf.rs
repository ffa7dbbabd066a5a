//! `headneck frf`: the frequency response to base acceleration and the head's
//! transmissibility.

use model::analysis::frf::{components, linear_grid};
use model::analysis::random::proportional_noise;
use model::study::{response, ResponseReport, ResponseRequest};
use thesis::study::{
    case_response, CaseResponse, Inputs, ModelKind, Peak, StudyError, THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_m_to_n_cm;

use super::generic;
use super::{case_of, damping_ratio, frequency_flag, refuse_old_input, spring_of};
use crate::args::FrfArgs;
use crate::output::write_files;
use crate::selection::{refuse_case_flags, select, Generic, Selected};
use crate::table::{num, Table};
use crate::units::{quantity, readable, Dimension};
use crate::{CliError, Run};

/// The most frequencies a run computes (a bound on memory and time).
const MAX_POINTS: usize = 1_000_000;

/// Runs `frf`.
pub fn run(a: &FrfArgs, inp: &Inputs, run: &Run) -> Result<String, CliError> {
    refuse_old_input(&a.old_input, "--channel")?;
    check(a)?;
    match select(&a.case.model, ModelKind::FourDof)? {
        Selected::Thesis(kind) => thesis_frf(a, inp, kind),
        Selected::Generic(g) => generic_frf(a, &g, run),
    }
}

fn thesis_frf(a: &FrfArgs, inp: &Inputs, model: ModelKind) -> Result<String, CliError> {
    if a.noise.is_some() {
        return Err(CliError::msg(
            "--noise applies to the catalog's models and model files (the thesis's fit fixture \
             is shipped: model/thesis/tests/fixtures/)",
        ));
    }
    if !a.outputs.is_empty() {
        return Err(CliError::msg(format!(
            "--outputs applies to the catalog's models and model files; the thesis's {} model \
             reports the head's transmissibility",
            model.name()
        )));
    }
    let case = case_of(&a.case.case)?;
    let axis = model.axis_named(a.channel.as_deref().unwrap_or("z"))?;
    let spring = spring_of(&a.case)?;
    let grid = linear_grid(a.from, a.to, a.points);
    let damping = a.damping.unwrap_or(THESIS_MODAL_DAMPING_RATIO);
    let r = case_response(inp, case, model, spring, damping, axis, &grid).map_err(|e| match e {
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

/// `frf` of a catalog model or a model file: every coordinate's response and the chosen
/// outputs' transmissibility to base acceleration of one channel.
fn generic_frf(a: &FrfArgs, g: &Generic, run: &Run) -> Result<String, CliError> {
    let m = g.model();
    refuse_case_flags(&g.label(), a.case.case.as_deref(), a.case.beta)?;
    let params = generic::parameters(m, run)?;
    let setup = generic::setup(m, &params)?;
    let request = ResponseRequest {
        channel: generic::channel(m, a.channel.as_deref(), &params)?,
        grid_hz: linear_grid(a.from, a.to, a.points),
        damping: generic::damping(m, a.damping)?,
        outputs: generic::outputs(m, &a.outputs, &params)?,
    };
    let r = response(&setup, &request).map_err(|e| match e {
        model::study::StudyError::Unstable(_) => CliError::with_hint(
            e,
            "stiffen the model's springs in --params, or linearize elsewhere",
        ),
        e => CliError::from_source(e),
    })?;
    let d = m.description();
    let channel = &d.channels[r.channel];
    let mut text = format!(
        "{}damping: {}, channel {}\n",
        generic::header(&setup, &g.label(), &params),
        generic::describe_damping(request.damping),
        channel.name
    );
    let show = |p: Option<model::study::Peak>, factor: f64, unit: &str| {
        p.map_or("none in the band".to_string(), |p| {
            if p.value == 0.0 {
                return format!("none: zero along channel {}", channel.name);
            }
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            format!(
                "{}{unit} at {} Hz",
                readable(p.value * factor),
                readable(p.frequency_hz)
            )
        })
    };
    for (i, c) in d.coordinates.iter().enumerate() {
        let u = generic::per_base_acceleration(&c.unit, &channel.unit);
        text.push_str(&format!(
            "{} response peak: {}\n",
            c.name,
            show(r.coordinate_peak(i), u.factor, &u.written)
        ));
    }
    for (k, (o, _)) in r.transmissibility.iter().enumerate() {
        let out = &d.outputs[*o];
        let u = generic::transmissibility_unit(&out.unit, &channel.unit);
        text.push_str(&format!(
            "{} transmissibility peak: {}\n",
            out.name,
            show(r.transmissibility_peak(k), u.factor, &u.written)
        ));
    }
    let written = a.out.csv.is_some() || a.out.json.is_some();
    if written {
        let mut noisy = r.clone();
        if let Some(level) = a.noise {
            // one stream per series, seeded from --seed and the series' index
            let all = noisy
                .coordinates
                .iter_mut()
                .chain(noisy.transmissibility.iter_mut().map(|(_, t)| t));
            for (k, series) in all.enumerate() {
                *series = proportional_noise(series, level, a.seed.wrapping_add(k as u64));
            }
            text.push_str(&format!(
                "the files' values carry complex noise of {} times |H| (RMS), seed {}\n",
                readable(level),
                a.seed
            ));
        }
        write_files(&generic_table(m, &noisy), &a.out)?;
    }
    text.push_str(&format!(
        "{} frequencies from {} to {} Hz{}\n",
        a.points,
        readable(a.from),
        readable(a.to),
        if written {
            " (full table written)"
        } else {
            "; use --csv/--json for the full table"
        }
    ));
    Ok(text)
}

/// Per frequency: every coordinate's response (magnitude, phase, real and imaginary part, in
/// the unit its column names) and every reported output's transmissibility.
fn generic_table(m: &dyn model::dynamic::DynModel, r: &ResponseReport) -> Table {
    let d = m.description();
    let channel = &d.channels[r.channel];
    let mut header = vec!["frequency_hz".to_string()];
    let mut series: Vec<(Vec<[f64; 4]>, f64)> = Vec::new();
    for (c, h) in d.coordinates.iter().zip(&r.coordinates) {
        let u = generic::per_base_acceleration(&c.unit, &channel.unit);
        for part in ["mag", "phase", "re", "im"] {
            header.push(if part == "phase" {
                format!("{}_phase_deg", generic::column(&c.name))
            } else {
                format!("{}_{part}{}", generic::column(&c.name), u.suffix)
            });
        }
        series.push((components(h), u.factor));
    }
    for (o, t) in &r.transmissibility {
        let out = &d.outputs[*o];
        let u = generic::transmissibility_unit(&out.unit, &channel.unit);
        for part in ["mag", "phase", "re", "im"] {
            header.push(if part == "phase" {
                format!("{}_transmissibility_phase_deg", generic::column(&out.name))
            } else {
                format!(
                    "{}_transmissibility_{part}{}",
                    generic::column(&out.name),
                    u.suffix
                )
            });
        }
        series.push((components(t), u.factor));
    }
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&hdr);
    for (k, f) in r.frequency_hz.iter().enumerate() {
        let mut row = vec![num(*f, 4)];
        for (s, factor) in &series {
            let [mag, phase, re, im] = s[k];
            row.push(format!("{:.6e}", mag * factor));
            row.push(format!("{phase:.3}"));
            row.push(format!("{:.6e}", re * factor));
            row.push(format!("{:.6e}", im * factor));
        }
        t.push(row);
    }
    t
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
    if let Some(d) = a.damping {
        damping_ratio(d)?;
    }
    if let Some(n) = a.noise {
        if !(n.is_finite() && (0.0..=1.0).contains(&n)) {
            return Err(CliError::msg(format!(
                "--noise must be a ratio between 0 and 1 (of |H|), got {}",
                readable(n)
            )));
        }
    }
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
