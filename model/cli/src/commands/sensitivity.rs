//! `headneck sensitivity`: the exact parameter sensitivities of a case's natural frequencies,
//! its peak transmissibility (and the peak's frequency), its response at one frequency and
//! its static equilibrium, as absolute derivatives in the convention units and as
//! elasticities, largest first.
//!
//! Everything is computed in SI by `model::analysis::sensitivity` from the derivatives that
//! `lagrangian!` generates, and converted at the edge by the parameter's declared unit
//! ([`convention_unit`]). What the derivatives are derivatives of:
//! - at the geometric operating point (the default, what `modes` and `frf` analyse), the
//!   posture is fixed by the case's geometry and held by preloaded springs, so it does not
//!   move with the model's parameters: the partial derivatives at fixed `q0` are the total
//!   derivatives of what those commands compute;
//! - at `--operating-point equilibrium` (zero-neutral springs, equilibrium by Newton) the
//!   equilibrium moves with the parameters, and every derivative is the total one,
//!   `model::analysis::sensitivity::total` (partial plus the equilibrium's motion by the
//!   implicit function theorem); the equilibrium's own derivatives are listed too.
//!
//! The peak transmissibility's derivative is the envelope theorem's: `d|T(f*)|/dp` at the
//! fixed peak frequency `f*`, since `d|T|/df = 0` there (the run prints the remaining slope);
//! `df*/dp` follows from the implicit function theorem on `d|T|/df = 0`
//! (`model::analysis::sensitivity::peak`). Damping is modal by default, as in `modes` and
//! `frf`: every damping ratio is the constant `--damping`, so their derivatives are zero by
//! construction and not listed; the modal damping matrix's derivatives enter the response
//! exactly. With `--rayleigh F1,F2` the damping is Rayleigh's `alpha M0 + beta K0` with the
//! ratio `--damping` at `F1` and `F2` Hz, `alpha` and `beta` then held fixed, so the modal
//! damping ratios move with the parameters and `--outputs damping` lists their derivatives
//! (`model::analysis::sensitivity::damping`).

use clap::ValueEnum;
use nalgebra::SVector;

use model::analysis::modal::Damping;
use model::analysis::sensitivity::{
    damped_sensitivity, damping_sensitivity, frequency_sensitivity, response_sensitivity_with_dyn,
    total_sensitivity, transmissibility_peak_sensitivity, transmissibility_sensitivity, PeakChoice,
    TotalSensitivity,
};
use model::analysis::stability::stability;
use model::analysis::statics::static_equilibrium;
use model::dynamic::DynLinearization;
use model::runtime::{LinearSensitivity, Linearization, OutputLinearization};
use model::ParameterSet;
use thesis::study::{Axis, CaseModel, Inputs, ModelKind, ModelVisitor};
use thesis::units::n_m_to_n_cm;

use super::{damping_ratio, frequency_flag, spring_of};
use crate::args::SensitivityArgs;
use crate::output::write_files;
use crate::table::Table;
use crate::units::{quantity, readable, Dimension};
use crate::CliError;

/// What `--outputs` can ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SensitivityOutput {
    /// Every undamped natural frequency.
    Frequencies,
    /// The peak of the head's transmissibility along --channel and its frequency.
    Peak,
    /// The damped modes' damping ratios (only with --rayleigh: under modal damping they are
    /// constant).
    Damping,
    /// The static equilibrium (only at --operating-point equilibrium; the geometric point
    /// does not move).
    Equilibrium,
}

/// Which local maximum of the transmissibility is "the peak".
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PeakArg {
    /// The largest in the band.
    Largest,
    /// The one nearest the head mode's natural frequency.
    HeadMode,
}

/// Where the model is linearized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OperatingPointArg {
    /// The case's geometric posture, held by preloaded springs (what modes and frf use).
    Geometric,
    /// The static equilibrium of zero-neutral springs, found by Newton from the posture.
    Equilibrium,
}

/// The most frequencies of the peak search.
const MAX_POINTS: usize = 100_000;

/// A parameter's convention unit (README, "Units"): its column suffix, its printed unit, and
/// the factor that turns a value in the declared SI unit into it. `None` for a unit the
/// convention does not name.
pub fn convention_unit(declared: &str) -> Option<(&'static str, &'static str, f64)> {
    let spelled: String = declared.chars().filter(|c| !c.is_whitespace()).collect();
    Some(match spelled.as_str() {
        "kg" => ("kg", "kg", 1.0),
        "m" => ("cm", "cm", 100.0),
        "kg*m^2" => ("kg_cm2", "kg*cm^2", 1e4),
        "N*m/rad" => ("n_cm_per_rad", "N*cm/rad", 100.0),
        "N*m*s/rad" => ("n_cm_s_per_rad", "N*cm*s/rad", 100.0),
        "m/s^2" => ("m_s2", "m/s^2", 1.0),
        "rad" => ("rad", "rad", 1.0),
        _ => return None,
    })
}

/// One derivative: an output, a parameter, both values and the derivative in the convention
/// units, and the elasticity `(p / y) dy/dp` (`None` when the output is zero).
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The output's name, ending in its unit (`frequency_mode_2_hz`).
    pub output: String,
    /// The output's value, in the unit its name ends in.
    pub output_value: f64,
    /// The output's printed unit (`Hz`, `rad`, empty for a ratio).
    pub output_unit: &'static str,
    /// The parameter's name with its convention unit suffix (`len_h_cm`).
    pub parameter: String,
    /// The parameter's value, in the unit its name ends in.
    pub parameter_value: f64,
    /// The parameter's printed unit (`cm`).
    pub parameter_unit: &'static str,
    /// `dy/dp`, output unit per parameter unit.
    pub derivative: f64,
    /// `(p / y) dy/dp`, dimensionless.
    pub elasticity: Option<f64>,
}

impl Row {
    /// What the rows of one output are sorted by, largest first: `|elasticity|`, or
    /// `|p dy/dp|` (the change per relative change of `p`) for an output equal to zero.
    pub fn rank_key(&self) -> f64 {
        match self.elasticity {
            Some(e) => e.abs(),
            None => (self.parameter_value * self.derivative).abs(),
        }
    }

    /// The derivative's unit as text: `Hz per cm`.
    pub fn derivative_unit(&self) -> String {
        let out = if self.output_unit.is_empty() {
            "1"
        } else {
            self.output_unit
        };
        format!("{out} per {}", self.parameter_unit)
    }
}

/// The sensitivities of one case: the rows of every output (each output's rows largest
/// first) and what the summary states.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSensitivity {
    /// The model.
    pub model: ModelKind,
    /// `beta_thetaH`, N·m/rad.
    pub beta: f64,
    /// The head mode (index, frequency in Hz): the study's head-bobbing rule, the mode with
    /// the largest flexion at the head pivot `|phi_thetaH - phi_thetaN|` (`theta_H` alone
    /// without a neck).
    pub head_mode: (usize, f64),
    /// The peak: frequency (Hz), magnitude, and `d|T|/df` left at it (1/Hz), if computed.
    pub peak: Option<(f64, f64, f64)>,
    /// The next local maximum of the transmissibility (frequency in Hz, magnitude), if any.
    pub runner_up: Option<(f64, f64)>,
    /// At the static equilibrium: the largest `|p_k dq0_j/dp_k|`, rad (how far the
    /// equilibrium moves per relative change of a parameter).
    pub equilibrium_motion_rad: Option<f64>,
    /// Every row, grouped by output, each group sorted by [`Row::rank_key`].
    pub rows: Vec<Row>,
}

/// What one run asks for, checked.
#[derive(Debug, Clone)]
pub struct Request {
    /// The outputs.
    pub outputs: Vec<SensitivityOutput>,
    /// The response at one frequency, Hz, if asked.
    pub at_hz: Option<f64>,
    /// Modal damping ratio (with `rayleigh_hz`, the ratio at its two frequencies).
    pub damping: f64,
    /// Rayleigh damping with the ratio `damping` at these two frequencies, Hz, instead of
    /// modal damping.
    pub rayleigh_hz: Option<(f64, f64)>,
    /// The excitation axis of the peak and the response.
    pub axis: Axis,
    /// The peak search's band (Hz) and number of grid points.
    pub band: (f64, f64),
    /// Grid points of the peak search.
    pub points: usize,
    /// Where to linearize.
    pub operating_point: OperatingPointArg,
    /// Which transmissibility maximum is the peak.
    pub peak: PeakArg,
}

/// Runs `sensitivity`.
pub fn run(a: &SensitivityArgs, inp: &Inputs) -> Result<String, CliError> {
    let case = super::case_of(&a.case.case)?;
    let model = match crate::selection::select(&a.case.model, ModelKind::FourDof)? {
        crate::selection::Selected::Thesis(kind) => kind,
        crate::selection::Selected::Generic(g) => {
            return Err(CliError::msg(format!(
                "sensitivity of {}: pending",
                g.label()
            )))
        }
    };
    let request = request_of(a, model)?;
    let spring = spring_of(&a.case)?;
    let props = inp.case_properties(case)?;
    let beta = spring.resolve(&props, model, &inp.assumptions)?;
    let s = case_sensitivity(inp, case, model, beta, &request)?;
    if a.out.csv.is_some() || a.out.json.is_some() {
        write_files(&table(&s.rows, 0), &a.out)?;
    }
    Ok(summary(a, case.name(), &request, &s))
}

/// The option checks that need no computation.
fn request_of(a: &SensitivityArgs, model: ModelKind) -> Result<Request, CliError> {
    let damping = damping_ratio(a.damping)?;
    frequency_flag("--to", a.to, false)?;
    if !(a.from.is_finite() && a.from > 0.0 && a.to > a.from) {
        return Err(CliError::msg(format!(
            "frequencies out of order: need 0 < --from < --to, got --from {} --to {}",
            quantity(a.from, Dimension::Frequency),
            quantity(a.to, Dimension::Frequency)
        )));
    }
    if !(3..=MAX_POINTS).contains(&a.points) {
        return Err(CliError::msg(format!(
            "--points must be between 3 and {MAX_POINTS}, got {}",
            a.points
        )));
    }
    let at_hz = a
        .at_hz
        .map(|f| frequency_flag("--at-hz", f, false))
        .transpose()?;
    let mut outputs = a.outputs.clone();
    outputs.dedup();
    let rayleigh_hz = match a.rayleigh.as_slice() {
        [] => None,
        [f1, f2] => {
            frequency_flag("--rayleigh", *f1, false)?;
            frequency_flag("--rayleigh", *f2, false)?;
            if f1 == f2 {
                return Err(CliError::msg(format!(
                    "--rayleigh needs two different frequencies, got {} Hz twice",
                    readable(*f1)
                )));
            }
            Some((*f1, *f2))
        }
        other => {
            return Err(CliError::msg(format!(
                "--rayleigh takes two frequencies F1,F2 in Hz, got {} values",
                other.len()
            )))
        }
    };
    if outputs.contains(&SensitivityOutput::Damping) && rayleigh_hz.is_none() {
        return Err(CliError::msg(
            "--outputs damping needs --rayleigh F1,F2: under modal damping every damping ratio \
             is the constant --damping, whose derivatives are zero by construction",
        ));
    }
    if outputs.contains(&SensitivityOutput::Equilibrium)
        && a.operating_point == OperatingPointArg::Geometric
    {
        return Err(CliError::msg(
            "--outputs equilibrium needs --operating-point equilibrium: the geometric \
             operating point is held by preloaded springs and does not move with the parameters",
        ));
    }
    Ok(Request {
        outputs,
        at_hz,
        damping,
        rayleigh_hz,
        axis: model.axis_named(&a.channel)?,
        band: (a.from, a.to),
        points: a.points,
        operating_point: a.operating_point,
        peak: a.peak,
    })
}

/// The sensitivities of `case` under `model` at spring `beta` (N·m/rad): the one entry point
/// of the command and the report.
pub fn case_sensitivity(
    inp: &Inputs,
    case: thesis::data::HelmetCase,
    model: ModelKind,
    beta: f64,
    r: &Request,
) -> Result<CaseSensitivity, CliError> {
    let props = inp.case_properties(case)?;
    /// The case's parameters and geometric operating point under the visited model.
    struct OfCase<'a> {
        props: &'a thesis::case::CaseProperties,
        inp: &'a Inputs,
        beta: f64,
        r: &'a Request,
    }
    impl ModelVisitor for OfCase<'_> {
        type Output = Result<CaseSensitivity, CliError>;
        fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
            self,
        ) -> Self::Output
        where
            M: CaseModel<N, C, K> + LinearSensitivity<N, C, K, P>,
        {
            let p = M::parameters(self.props, self.beta, &self.inp.assumptions);
            of_model::<M, N, C, K, P>(&p, M::operating_point(self.props), self.beta, self.r)
        }
    }
    model.visit(OfCase {
        props: &props,
        inp,
        beta,
        r,
    })
}

/// The linearization and its derivatives (partial at the geometric point, total at the
/// equilibrium) and the equilibrium's motion.
type Linearized<const N: usize, const C: usize, const K: usize, const P: usize> = (
    Linearization<N, C>,
    [Linearization<N, C>; P],
    OutputLinearization<N, C, K>,
    [OutputLinearization<N, C, K>; P],
    Option<(SVector<f64, N>, nalgebra::SMatrix<f64, N, P>)>,
);

fn linearized<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q: SVector<f64, N>,
    op: OperatingPointArg,
) -> Result<Linearized<N, C, K, P>, CliError>
where
    M: CaseModel<N, C, K> + LinearSensitivity<N, C, K, P>,
{
    match op {
        OperatingPointArg::Geometric => {
            let (lin, d) = M::linearize_with_sensitivities(p, &q);
            let (out, d_out) = M::linearize_outputs_with_sensitivities(p, &q);
            Ok((lin, d, out, d_out, None))
        }
        OperatingPointArg::Equilibrium => {
            let q = static_equilibrium::<M, N, C, K>(p, q)
                .map_err(|e| CliError::context("the static equilibrium", e))?
                .q;
            let t = total_sensitivity::<M, N, C, K, P>(p, &q).map_err(sens_error)?;
            fixed_size(t, q).ok_or_else(|| {
                CliError::msg(format!(
                    "the total sensitivities do not have the {} model's sizes",
                    M::KIND.name()
                ))
            })
        }
    }
}

/// The total sensitivities as the model's fixed-size matrices (exact copies), if they have
/// its sizes.
fn fixed_size<const N: usize, const C: usize, const K: usize, const P: usize>(
    t: TotalSensitivity,
    q: SVector<f64, N>,
) -> Option<Linearized<N, C, K, P>> {
    let d: Vec<Linearization<N, C>> = t.d.iter().map(|x| x.to_fixed()).collect::<Option<_>>()?;
    let d_out: Vec<OutputLinearization<N, C, K>> = t
        .d_out
        .iter()
        .map(|x| x.to_fixed())
        .collect::<Option<_>>()?;
    let dq0 = (t.dq0.shape() == (N, P))
        .then(|| nalgebra::SMatrix::<f64, N, P>::from_column_slice(t.dq0.as_slice()))?;
    Some((
        t.lin.to_fixed()?,
        d.try_into().ok()?,
        t.out.to_fixed()?,
        d_out.try_into().ok()?,
        Some((q, dq0)),
    ))
}

fn sens_error(e: model::analysis::sensitivity::SensitivityError) -> CliError {
    CliError::context("sensitivity", e)
}

/// Builds the rows of one output from its value and derivatives (SI parameters).
/// An equilibrium angle smaller than this, rad, is zero: the static solve's tolerance
/// (`model::analysis::statics`, a residual of 1e-12 relative) leaves angles of that size.
pub const ZERO_ANGLE_RAD: f64 = 1e-12;

/// Builds the rows of one output from its value and derivatives (SI parameters); an output
/// within `zero` of 0 has no elasticity.
fn rows_of<S: ParameterSet>(
    p: &S,
    output: String,
    (value, unit, zero): (f64, &'static str, f64),
    derivatives: impl Fn(usize) -> f64,
) -> Result<Vec<Row>, CliError> {
    let mut rows = Vec::with_capacity(S::NAMES.len());
    for (k, name) in S::NAMES.iter().enumerate() {
        let declared = S::UNITS[k];
        let (suffix, printed, factor) = convention_unit(declared).ok_or_else(|| {
            CliError::msg(format!(
                "parameter `{name}` is declared in `{declared}`, which the unit convention does \
                 not name"
            ))
        })?;
        let si = p.value(k).unwrap_or(f64::NAN);
        let d_si = derivatives(k);
        rows.push(Row {
            output: output.clone(),
            output_value: value,
            output_unit: unit,
            parameter: format!("{name}_{suffix}"),
            parameter_value: si * factor,
            parameter_unit: printed,
            // `+ 0.0` prints a negative zero as 0.
            derivative: d_si / factor + 0.0,
            elasticity: (value.abs() > zero && value.is_finite()).then(|| si / value * d_si),
        });
    }
    rows.sort_by(|a, b| b.rank_key().total_cmp(&a.rank_key()));
    Ok(rows)
}

fn of_model<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q: SVector<f64, N>,
    beta: f64,
    r: &Request,
) -> Result<CaseSensitivity, CliError>
where
    M: CaseModel<N, C, K> + LinearSensitivity<N, C, K, P>,
{
    p.validate()
        .map_err(|e| CliError::context("the case's parameters", e))?;
    let (lin, d, out, d_out, moved) = linearized::<M, N, C, K, P>(p, q, r.operating_point)?;
    let stable = stability(&lin, &M::COORDINATES).and_then(|s| s.require());
    if let Err(e) = stable {
        return Err(CliError::with_hint(e, "raise --beta"));
    }
    let f = frequency_sensitivity(&lin, &d).map_err(sens_error)?;
    let weights = M::bobbing_weights();
    let score = |m: usize| -> f64 {
        (0..N)
            .map(|j| weights[j] * f.shapes[(j, m)])
            .sum::<f64>()
            .abs()
    };
    let head = (0..N)
        .max_by(|&a, &b| score(a).total_cmp(&score(b)))
        .unwrap_or(0);
    let mut rows = Vec::new();
    if r.outputs.contains(&SensitivityOutput::Frequencies) {
        for i in 0..N {
            rows.extend(rows_of(
                p,
                format!("frequency_mode_{i}_hz"),
                (f.frequencies_hz[i], "Hz", 0.0),
                |k| f.d_frequencies_hz[(i, k)],
            )?);
        }
    }
    let damping = damping_of(r);
    if let (true, Damping::Rayleigh { .. }) =
        (r.outputs.contains(&SensitivityOutput::Damping), damping)
    {
        let s = damped_sensitivity(&lin, &d, damping).map_err(sens_error)?;
        for i in 0..N {
            rows.extend(rows_of(
                p,
                format!("damping_ratio_mode_{i}"),
                (s.ratios[i], "", 0.0),
                |k| s.d_ratios[(i, k)],
            )?);
        }
    }
    let unknown = || {
        CliError::msg(format!(
            "the {} model has no channel {}",
            M::KIND.name(),
            r.axis.name()
        ))
    };
    let io = (
        M::head_output(r.axis).ok_or_else(unknown)?,
        M::channel(r.axis).ok_or_else(unknown)?,
    );
    let (mut peak, mut runner_up) = (None, None);
    if r.outputs.contains(&SensitivityOutput::Peak) {
        let choice = match r.peak {
            PeakArg::Largest => PeakChoice::Largest,
            PeakArg::HeadMode => PeakChoice::Nearest(f.frequencies_hz[head]),
        };
        let s = transmissibility_peak_sensitivity(
            &lin,
            &d,
            &out,
            &d_out,
            damping,
            io,
            (r.band, r.points, choice),
        )
        .map_err(|e| {
            CliError::with_hint(
                e,
                "or choose another --channel: vertical motion barely excites an upright head",
            )
        })?;
        peak = Some((s.frequency_hz, s.magnitude, s.slope_at_peak));
        runner_up = s.runner_up;
        rows.extend(rows_of(
            p,
            "peak_transmissibility".into(),
            (s.magnitude, "", 0.0),
            |k| s.d_magnitude[k],
        )?);
        rows.extend(rows_of(
            p,
            "peak_transmissibility_frequency_hz".into(),
            (s.frequency_hz, "Hz", 0.0),
            |k| s.d_frequency_hz[k],
        )?);
    }
    if let Some(hz) = r.at_hz {
        let (c, dc) = damping_sensitivity(&lin, &d, damping).map_err(sens_error)?;
        let dynamic: Vec<DynLinearization> = d.iter().map(DynLinearization::from).collect();
        let resp =
            response_sensitivity_with_dyn(&DynLinearization::from(&lin), &dynamic, &c, &dc, hz)
                .map_err(sens_error)?;
        let (t, d_t) = transmissibility_sensitivity(&resp, &out, &d_out).map_err(sens_error)?;
        let magnitude = |z: nalgebra::Complex<f64>, dz: nalgebra::Complex<f64>| {
            (z.norm(), (z.conj() * dz).re / z.norm())
        };
        let theta = M::HEAD_FLEXION;
        let h = resp.h[(theta, io.1)];
        rows.extend(rows_of(
            p,
            "theta_h_mag_rad_per_m_s2".into(),
            (h.norm(), "rad/(m/s^2)", 0.0),
            |k| magnitude(h, resp.d_h[k][(theta, io.1)]).1,
        )?);
        let tz = t[io];
        rows.extend(rows_of(
            p,
            "transmissibility".into(),
            (tz.norm(), "", 0.0),
            |k| magnitude(tz, d_t[k][io]).1,
        )?);
    }
    if let (true, Some((q, dq))) = (
        r.outputs.contains(&SensitivityOutput::Equilibrium),
        moved.as_ref(),
    ) {
        for (j, name) in M::COORDINATES.iter().enumerate() {
            rows.extend(rows_of(
                p,
                format!("equilibrium_{name}_rad"),
                (q[j], "rad", ZERO_ANGLE_RAD),
                |k| dq[(j, k)],
            )?);
        }
    }
    let equilibrium_motion_rad = moved.map(|(_, dq)| {
        (0..P)
            .flat_map(|k| (0..N).map(move |j| (j, k)))
            .map(|(j, k)| (p.value(k).unwrap_or(0.0) * dq[(j, k)]).abs())
            .fold(0.0, f64::max)
    });
    Ok(CaseSensitivity {
        equilibrium_motion_rad,
        model: M::KIND,
        beta,
        head_mode: (head, f.frequencies_hz[head]),
        peak,
        runner_up,
        rows,
    })
}

/// Rayleigh's `alpha` (1/s) and `beta` (s) with damping ratio `zeta` at the angular
/// frequencies of `f1` and `f2` Hz: `zeta(w) = alpha / 2w + beta w / 2` equal to `zeta` at
/// both gives `alpha = 2 zeta w1 w2 / (w1 + w2)`, `beta = 2 zeta / (w1 + w2)`.
pub fn rayleigh_coefficients(zeta: f64, (f1, f2): (f64, f64)) -> (f64, f64) {
    let (w1, w2) = (
        2.0 * std::f64::consts::PI * f1,
        2.0 * std::f64::consts::PI * f2,
    );
    (2.0 * zeta * w1 * w2 / (w1 + w2), 2.0 * zeta / (w1 + w2))
}

/// The damping of a request: modal, or Rayleigh through [`rayleigh_coefficients`].
fn damping_of(r: &Request) -> Damping {
    match r.rayleigh_hz {
        None => Damping::Modal { ratio: r.damping },
        Some(f) => {
            let (alpha, beta) = rayleigh_coefficients(r.damping, f);
            Damping::Rayleigh { alpha, beta }
        }
    }
}

/// The rows as a table; `top` > 0 keeps the first `top` rows of each output.
pub fn table(rows: &[Row], top: usize) -> Table {
    let mut t = Table::new(&[
        "output",
        "parameter",
        "elasticity",
        "derivative",
        "derivative_unit",
        "output_value",
        "parameter_value",
    ]);
    let mut shown = 0;
    let mut last: Option<&str> = None;
    for row in rows {
        if last != Some(row.output.as_str()) {
            shown = 0;
            last = Some(row.output.as_str());
        }
        shown += 1;
        if top > 0 && shown > top {
            continue;
        }
        t.push(vec![
            row.output.clone(),
            row.parameter.clone(),
            row.elasticity.map_or("-".into(), |e| format!("{e:.6}")),
            format!("{:.6e}", row.derivative),
            row.derivative_unit(),
            format!("{:.6e}", row.output_value),
            format!("{:.6e}", row.parameter_value),
        ]);
    }
    t
}

/// The run's summary and its largest sensitivities.
fn summary(a: &SensitivityArgs, case: &str, r: &Request, s: &CaseSensitivity) -> String {
    let damping = match (r.rayleigh_hz, damping_of(r)) {
        (Some((f1, f2)), Damping::Rayleigh { alpha, beta }) => format!(
            "Rayleigh damping alpha = {} 1/s, beta = {} s (ratio {} at {} and {} Hz; alpha and \
             beta held fixed)",
            readable(alpha),
            readable(beta),
            readable(r.damping),
            readable(f1),
            readable(f2)
        ),
        _ => format!(
            "modal damping ratio {} (constant: its derivatives are zero and not listed)",
            readable(r.damping)
        ),
    };
    let mut text = format!(
        "case {case}, {} model, beta_thetaH = {}, {damping}, {} operating point{}\n",
        s.model.name(),
        quantity(n_m_to_n_cm(s.beta), Dimension::RotationalStiffness),
        match r.operating_point {
            OperatingPointArg::Geometric => "geometric",
            OperatingPointArg::Equilibrium => "static-equilibrium",
        },
        match r.operating_point {
            OperatingPointArg::Geometric =>
                " (held by preloaded springs: fixed q0, so partial = total derivatives)",
            OperatingPointArg::Equilibrium =>
                " (total derivatives: partial plus the equilibrium's motion)",
        }
    );
    text.push_str(&format!(
        "head mode: mode {} at {} Hz (largest flexion at the head pivot)\n",
        s.head_mode.0,
        readable(s.head_mode.1)
    ));
    if let Some(m) = s.equilibrium_motion_rad {
        text.push_str(&format!(
            "the equilibrium moves by at most {} rad per unit relative change of a parameter \
             (|p dq0/dp|){}\n",
            readable(m),
            if m <= ZERO_ANGLE_RAD {
                ": it does not move, so here the total derivatives equal the partial ones"
            } else {
                ""
            }
        ));
    }
    if let Some((f, m, slope)) = s.peak {
        text.push_str(&format!(
            "head {} transmissibility peak: {} at {} Hz; d|T|/df there {} 1/Hz (envelope \
             theorem: d|T(f*)|/dp at fixed f*)\n",
            r.axis.name(),
            readable(m),
            readable(f),
            readable(slope)
        ));
        if let Some((rf, rm)) = s.runner_up {
            text.push_str(&format!(
                "the next local maximum ({}): {} at {} Hz{}\n",
                match r.peak {
                    PeakArg::Largest => "by height",
                    PeakArg::HeadMode => "by distance from the head mode",
                },
                readable(rm),
                readable(rf),
                match r.peak {
                    PeakArg::Largest => format!(
                        ", {} lower relative to the peak (where the two swap, the peak is not \
                         differentiable)",
                        readable((m - rm) / m)
                    ),
                    _ => String::new(),
                }
            ));
        }
    }
    if let Some(hz) = r.at_hz {
        text.push_str(&format!(
            "theta_h_mag_rad_per_m_s2 and transmissibility at {} Hz\n",
            readable(hz)
        ));
    }
    text.push_str(&format!(
        "elasticity = (p / y) dy/dp; per output, largest |elasticity| first{}\n",
        if a.top > 0 {
            format!(" (first {} of each; --top 0 for all)", a.top)
        } else {
            String::new()
        }
    ));
    text.push_str(&table(&s.rows, a.top).render());
    if a.out.csv.is_some() || a.out.json.is_some() {
        text.push_str("(full table written)\n");
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(output: &str, parameter: &str, elasticity: Option<f64>, derivative: f64) -> Row {
        Row {
            output: output.into(),
            output_value: 2.0,
            output_unit: "Hz",
            parameter: parameter.into(),
            parameter_value: 10.0,
            parameter_unit: "cm",
            derivative,
            elasticity,
        }
    }

    /// `--top` keeps the first rows of each output; a zero output ranks by `|p dy/dp|`.
    #[test]
    fn the_table_keeps_the_first_rows_of_each_output() {
        let rows = [
            row("a_hz", "x_cm", Some(0.5), 0.1),
            row("a_hz", "y_cm", Some(-0.2), -0.04),
            row("b_hz", "x_cm", None, 0.3),
        ];
        assert_eq!(rows[2].rank_key(), 3.0);
        assert_eq!(rows[1].derivative_unit(), "Hz per cm");
        let t = table(&rows, 1);
        let cells: Vec<(&str, &str)> = t
            .rows
            .iter()
            .map(|r| (r[0].as_str(), r[1].as_str()))
            .collect();
        assert_eq!(cells, [("a_hz", "x_cm"), ("b_hz", "x_cm")]);
        assert_eq!(t.rows[1][2], "-", "no elasticity of a zero output");
        assert_eq!(table(&rows, 0).rows.len(), 3);
    }

    #[test]
    fn rayleigh_coefficients_give_the_ratio_at_both_frequencies() {
        let (alpha, beta) = rayleigh_coefficients(0.19, (1.0, 5.0));
        for f in [1.0, 5.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            assert!((alpha / (2.0 * w) + beta * w / 2.0 - 0.19).abs() < 1e-15);
        }
    }

    #[test]
    fn declared_units_convert_to_the_convention() {
        assert_eq!(convention_unit("m"), Some(("cm", "cm", 100.0)));
        assert_eq!(
            convention_unit("kg * m^2"),
            Some(("kg_cm2", "kg*cm^2", 1e4))
        );
        assert_eq!(
            convention_unit("N * m / rad"),
            Some(("n_cm_per_rad", "N*cm/rad", 100.0))
        );
        assert_eq!(convention_unit("furlong"), None);
        for name in model::models::HeadNeck6Parameters::UNITS {
            assert!(convention_unit(name).is_some(), "{name}");
        }
    }
}
