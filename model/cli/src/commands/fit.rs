//! `headneck fit`: any parameters of any of the study's models, plus damping and a gain,
//! fitted to a measured frequency response or transmissibility (`thesis::fit::fit_case` on
//! `model::analysis::fit::parametric`). Without `--model` and `--free` it is the 1-DOF fit of
//! the head spring and the damping ratio it always was.

use model::analysis::csv::{read_numeric_csv, Columns};
use model::analysis::fit::{
    band_weights, inverse_magnitude_weights, read_frf_csv, read_frf_csv_named, Complex64, FitError,
    FitOptions, MeasuredFrf, MultiStartOptions, ResidualForm, MIN_POINTS,
};
use model::analysis::modal::Damping;
use thesis::fit::{declared_unit, fit_case, fittable, CaseFit, CaseFitRequest, Measured};
use thesis::study::{Inputs, ModelKind};
use thesis::units::n_cm_to_n_m;

use super::MAX_BETA_N_CM_PER_RAD;
use crate::args::FitArgs;
use crate::output::{read, write_files};
use crate::table::Table;
use crate::units::{parse, readable, Dimension};
use crate::CliError;

/// How a declared (SI) unit is shown: the factor from SI to the convention unit, the column
/// suffix, the label, and the dimension a typed value may carry a unit of.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Shown {
    factor: f64,
    suffix: &'static str,
    label: &'static str,
    dimension: Option<Dimension>,
}

/// The convention (README, "Units") for a unit as a model declares it (`N * m / rad`).
fn shown(declared: &str) -> Result<Shown, CliError> {
    let d: String = declared.chars().filter(|c| !c.is_whitespace()).collect();
    let s = |factor, suffix, label, dimension| Shown {
        factor,
        suffix,
        label,
        dimension,
    };
    Ok(match d.as_str() {
        "" => s(1.0, "", "", None),
        "m" => s(100.0, "_cm", "cm", Some(Dimension::Length)),
        "kg" => s(1.0, "_kg", "kg", None),
        "kg*m^2" => s(1e4, "_kg_cm2", "kg*cm^2", None),
        "N*m/rad" => s(
            100.0,
            "_n_cm_per_rad",
            "N*cm/rad",
            Some(Dimension::RotationalStiffness),
        ),
        "N*m*s/rad" => s(100.0, "_n_cm_s_per_rad", "N*cm*s/rad", None),
        "m/s^2" => s(1.0, "_m_s2", "m/s^2", Some(Dimension::Acceleration)),
        "1/s" => s(1.0, "_per_s", "1/s", None),
        "s" => s(1.0, "_s", "s", Some(Dimension::Time)),
        other => {
            return Err(CliError::msg(format!(
                "the unit `{other}` has no convention unit (README, \"Units\")"
            )))
        }
    })
}

/// Runs `fit`.
pub fn run(a: &FitArgs, inp: &Inputs) -> Result<String, CliError> {
    let kind = match crate::selection::select(&a.model, ModelKind::OneDof)? {
        crate::selection::Selected::Thesis(kind) => kind,
        crate::selection::Selected::Generic(g) => {
            return Err(CliError::msg(format!("fit of {}: pending", g.label())))
        }
    };
    if a.free.iter().any(|f| f == "help") {
        return Ok(format!(
            "the parameters of --model {} that --free accepts: {}\n",
            kind.name(),
            fittable(kind).join(", ")
        ));
    }
    let Some(data_path) = &a.data else {
        return Err(CliError::msg(
            "the required argument --data <FILE> was not provided (the measured response; \
             `--free help` lists the parameters without it)",
        ));
    };
    crate::output::refuse_overwriting_input(&a.out, "--data", Some(data_path))?;
    let case = super::case_of(&a.case)?;
    let axis = kind.axis_named(&a.channel).map_err(CliError::from_source)?;
    let mut free: Vec<String> = a.free.iter().map(|s| s.trim().to_string()).collect();
    if a.free_gain && !free.iter().any(|f| f == "input_gain") {
        free.push("input_gain".into());
    }
    let damping = damping(a, &free)?;
    check_start(a, damping)?;
    let starts = starts(a, kind)?;
    let p = inp.case_properties(case)?;
    let text = read(data_path, "frequency response")?;
    let (data, weight_column) =
        read_data(a, &text).map_err(|e| CliError::context(data_path.display(), e))?;
    let form = if a.magnitude || a.magnitude_column.is_some() {
        ResidualForm::Magnitude
    } else {
        ResidualForm::Complex
    };
    let mut options = FitOptions::default();
    let mut weights = match (weight_column, a.relative) {
        (Some(w), _) => Some(w),
        (None, true) => Some(inverse_magnitude_weights(&data)),
        (None, false) => None,
    };
    if a.band_low.is_some() || a.band_high.is_some() {
        let band = band(a, &data)?;
        weights = Some(match weights {
            Some(w) => w.iter().zip(&band).map(|(w, b)| w * b).collect(),
            None => band,
        });
    }
    options.weights = weights;
    let measured = if a.response.contains('.') {
        Measured::Transmissibility(a.response.clone())
    } else {
        Measured::Coordinate(a.response.clone())
    };
    let request = CaseFitRequest {
        kind,
        beta_theta_h: n_cm_to_n_m(a.beta0),
        starts,
        free,
        damping,
        axis,
        measured,
        form,
        options,
        multistart: MultiStartOptions {
            max_starts: a.max_starts.max(1),
        },
    };
    let r = fit_case(&p, &inp.assumptions, &request, &data).map_err(|e| match e {
        FitError::NonPhysical { reason, .. } => {
            CliError::msg(format!("no start gave a physical estimate: {reason}"))
        }
        e => CliError::from_source(e),
    })?;
    let text = summary(a, kind, &r, form)?;
    if r.fit.best.is_poor() && !a.accept_poor {
        return Err(CliError::msg(format!(
            "{text}the fit is poor (see above): give --accept-poor to accept it"
        )));
    }
    write_files(&estimates(&r)?, &a.out)?;
    Ok(text)
}

/// The damping form: `--damping`, or Rayleigh when `alpha` or `beta` is free, modal otherwise.
fn damping(a: &FitArgs, free: &[String]) -> Result<Damping, CliError> {
    let rayleigh = || Damping::Rayleigh {
        alpha: a.alpha0,
        beta: a.rayleigh_beta0,
    };
    let modal = Damping::Modal { ratio: a.zeta0 };
    match a.damping.as_deref() {
        Some("modal") => Ok(modal),
        Some("rayleigh") => Ok(rayleigh()),
        Some("model") => Ok(Damping::Model),
        Some(other) => Err(CliError::msg(format!(
            "unknown --damping `{other}`: expected modal, rayleigh or model"
        ))),
        None if free.iter().any(|f| f == "alpha" || f == "beta") => Ok(rayleigh()),
        None => Ok(modal),
    }
}

/// The starts, checked before any fit: `--beta0` a positive finite spring, `--zeta0` a
/// damping ratio in (0, 1) (modal damping), `--alpha0`/`--rayleigh-beta0` positive (Rayleigh),
/// so that a message never quotes a converted or non-finite start.
fn check_start(a: &FitArgs, damping: Damping) -> Result<(), CliError> {
    if !(a.beta0.is_finite() && a.beta0 > 0.0 && a.beta0 <= MAX_BETA_N_CM_PER_RAD) {
        return Err(CliError::msg(format!(
            "--beta0 must be a spring between 0 and {} N*cm/rad, got {} N*cm/rad",
            readable(MAX_BETA_N_CM_PER_RAD),
            readable(a.beta0)
        )));
    }
    match damping {
        Damping::Modal { .. } if !(a.zeta0.is_finite() && a.zeta0 > 0.0 && a.zeta0 < 1.0) => {
            Err(CliError::msg(format!(
                "--zeta0 must be a damping ratio in (0, 1), got {}",
                readable(a.zeta0)
            )))
        }
        Damping::Rayleigh { alpha, .. } if !(alpha.is_finite() && alpha > 0.0) => {
            Err(CliError::msg(format!(
                "--alpha0 must be positive and finite, got {} 1/s",
                readable(alpha)
            )))
        }
        Damping::Rayleigh { beta, .. } if !(beta.is_finite() && beta > 0.0) => {
            Err(CliError::msg(format!(
                "--rayleigh-beta0 must be positive and finite, got {} s",
                readable(beta)
            )))
        }
        _ => Ok(()),
    }
}

/// `--start NAME=VALUE`, each converted from the convention unit to SI.
fn starts(a: &FitArgs, kind: ModelKind) -> Result<Vec<(String, f64)>, CliError> {
    let mut out = Vec::new();
    for s in &a.start {
        let Some((name, value)) = s.split_once('=') else {
            return Err(CliError::msg(format!(
                "--start `{s}` is not NAME=VALUE (e.g. `--start beta_theta_n=2000`)"
            )));
        };
        let name = name.trim();
        let Some(unit) = declared_unit(kind, name) else {
            return Err(CliError::msg(format!(
                "--start: unknown parameter `{name}` of --model {}; its parameters are: {}",
                kind.name(),
                fittable(kind)
                    .iter()
                    .filter(|n| declared_unit(kind, n).is_some())
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        };
        let shown = shown(unit)?;
        let v = match shown.dimension {
            Some(d) => {
                parse(value, d, true).map_err(|e| CliError::msg(format!("--start {name}: {e}")))?
            }
            None => value.trim().parse::<f64>().map_err(|_| {
                CliError::msg(format!(
                    "--start {name}: `{}` is not a number (in {})",
                    value.trim(),
                    shown.label
                ))
            })?,
        };
        if !v.is_finite() {
            return Err(CliError::msg(format!(
                "--start {name}: the value must be finite, got {}",
                readable(v)
            )));
        }
        out.push((name.to_string(), v / shown.factor));
    }
    Ok(out)
}

/// The measured response and the weight column's values (`--weight-column`), if any. A
/// magnitude column (`--magnitude-column`) gives real data with the magnitudes; otherwise
/// the complex columns `--real-column`/`--imag-column` name, or the first of
/// [`COLUMN_PAIRS`] the header has (exactly `frequency_hz,real,imag` keeps its own reader).
fn read_data(a: &FitArgs, text: &str) -> Result<(MeasuredFrf, Option<Vec<f64>>), FitError> {
    let data = if let Some(mag) = &a.magnitude_column {
        let m = read_frf_csv_named(text, "frequency_hz", mag, mag)?;
        let value = m.value.iter().map(|v| Complex64::new(v.re, 0.0)).collect();
        MeasuredFrf::new(m.frequency_hz, value)?
    } else if a.real_column.is_none() && a.imag_column.is_none() {
        let header = read_numeric_csv(text, &Columns::any())
            .map(|t| t.header)
            .unwrap_or_default();
        let has = |name: &str| header.iter().any(|h| h.eq_ignore_ascii_case(name));
        let pair = COLUMN_PAIRS.iter().find(|(re, im)| has(re) && has(im));
        match pair {
            Some((re, im)) if (*re, *im) != ("real", "imag") => {
                read_frf_csv_named(text, "frequency_hz", re, im)?
            }
            _ if a.weight_column.is_some() => {
                read_frf_csv_named(text, "frequency_hz", "real", "imag")?
            }
            _ => read_frf_csv(text)?,
        }
    } else {
        let re = a.real_column.as_deref().unwrap_or("real");
        let im = a.imag_column.as_deref().unwrap_or("imag");
        read_frf_csv_named(text, "frequency_hz", re, im)?
    };
    let weights = match &a.weight_column {
        Some(w) => {
            let column = read_frf_csv_named(text, "frequency_hz", w, w)?;
            let bad = column
                .frequency_hz
                .iter()
                .zip(&column.value)
                .find(|(_, v)| !(v.re.is_finite() && v.re >= 0.0));
            if let Some((f, v)) = bad {
                return Err(FitError::InvalidInput(format!(
                    "--weight-column `{w}`: the weight at {} Hz is {}; weights must be finite \
                     and >= 0",
                    readable(*f),
                    readable(v.re)
                )));
            }
            Some(column.value.iter().map(|v| v.re).collect())
        }
        None => None,
    };
    Ok((data, weights))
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

/// A number with its unit for messages: readable, and `inf` for an undetermined error.
fn with_unit(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        readable(v)
    } else {
        format!("{} {unit}", readable(v))
    }
}

/// The printed result.
fn summary(
    a: &FitArgs,
    kind: ModelKind,
    r: &CaseFit,
    form: ResidualForm,
) -> Result<String, CliError> {
    let m = &r.fit;
    let b = &m.best;
    let mut s = format!(
        "fitted {} model, case {}, {} per base {} acceleration ({} residuals, {} points)\n",
        kind.title(),
        a.case.as_deref().unwrap_or("center"),
        a.response,
        a.channel,
        match form {
            ResidualForm::Complex => "complex",
            ResidualForm::Magnitude => "magnitude",
        },
        b.points
    );
    for e in &b.estimates {
        let u = shown(e.unit)?;
        s.push_str(&format!(
            "{} = {} +- {}\n",
            e.name,
            readable(e.value * u.factor),
            with_unit(e.std_error * u.factor, u.label)
        ));
    }
    if let (Some(f), Some(sf)) = (r.resonance_hz, r.resonance_std_hz) {
        s.push_str(&format!(
            "resonance {} +- {} Hz (the head-bobbing mode of the fitted model)\n",
            readable(f),
            readable(sf)
        ));
    }
    let freqs: Vec<String> = b
        .natural_frequencies_hz
        .iter()
        .map(|f| readable(*f))
        .collect();
    s.push_str(&format!("natural frequencies: {} Hz\n", freqs.join(", ")));
    if let Some((lambda, std)) = b.lowest_eigenvalue {
        s.push_str(&format!(
            "stability margin: lowest omega^2 = {} +- {} 1/s^2\n",
            readable(lambda),
            readable(std)
        ));
    }
    let id = &b.identifiability;
    for i in 0..id.names.len() {
        for j in i + 1..id.names.len() {
            s.push_str(&format!(
                "correlation({}, {}) = {:.3}\n",
                id.names[i],
                id.names[j],
                id.correlation[(i, j)]
            ));
        }
    }
    s.push_str(&format!(
        "condition number of the scaled J^T J: {}\n",
        readable(id.condition_number)
    ));
    if id.is_poor() {
        s.push_str(&format!(
            "WARNING: the data do not determine the parameters: identifiability {}\n",
            id.verdict()
        ));
    } else {
        s.push_str(&format!("identifiability: {}\n", id.verdict()));
    }
    if let Some(w) = b.systematic_residuals() {
        s.push_str(&format!("warning: {w}\n"));
    }
    s.push_str(&format!(
        "relative rms residual {:.4}\nstarts: {} of {} converged, {} agree with the best within \
         1%\ntermination: {}\nfit quality: {}\n",
        b.relative_rms,
        m.converged,
        m.starts,
        m.agreeing,
        b.termination,
        b.verdict()
    ));
    Ok(s)
}

/// The estimates as one row, every column named with its unit (README, "Units"): each free
/// parameter and its standard error (`beta_theta_h_n_cm_per_rad`,
/// `beta_theta_h_std_n_cm_per_rad`, `zeta`, `zeta_std`, ...), the head-bobbing resonance and
/// its standard error, every natural frequency (`mode1_hz`, ...), the correlation of every
/// pair (`correlation_<a>_<b>`), the condition number and R^2.
fn estimates(r: &CaseFit) -> Result<Table, CliError> {
    let b = &r.fit.best;
    let mut header: Vec<String> = Vec::new();
    let mut row: Vec<String> = Vec::new();
    let e6 = |v: f64| format!("{v:.6e}");
    for e in &b.estimates {
        let u = shown(e.unit)?;
        header.push(format!("{}{}", e.name, u.suffix));
        header.push(format!("{}_std{}", e.name, u.suffix));
        row.push(e6(e.value * u.factor));
        row.push(e6(e.std_error * u.factor));
    }
    if let (Some(f), Some(sf)) = (r.resonance_hz, r.resonance_std_hz) {
        header.extend(["resonance_hz".to_string(), "resonance_std_hz".to_string()]);
        row.extend([e6(f), e6(sf)]);
    }
    for (i, f) in b.natural_frequencies_hz.iter().enumerate() {
        header.push(format!("mode{}_hz", i + 1));
        row.push(e6(*f));
    }
    let id = &b.identifiability;
    for i in 0..id.names.len() {
        for j in i + 1..id.names.len() {
            header.push(format!("correlation_{}_{}", id.names[i], id.names[j]));
            row.push(e6(id.correlation[(i, j)]));
        }
    }
    header.extend(["condition_number".to_string(), "r_squared".to_string()]);
    row.extend([e6(id.condition_number), e6(b.r_squared())]);
    let names: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&names);
    t.push(row);
    Ok(t)
}
