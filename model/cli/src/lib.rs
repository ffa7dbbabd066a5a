//! The `headneck` command line: every analysis of the library as a subcommand, on the built-in
//! thesis cases or a TOML parameter file, with readable tables on the terminal and CSV/JSON
//! files on request. `src/bin/headneck.rs` only calls [`main_with_args`].

#![warn(missing_docs)]

pub mod config;
pub mod plot;
pub mod report;
pub mod table;

use std::ffi::OsString;
use std::fmt;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand, ValueEnum};
use nalgebra::SVector;

use config::Inputs;
use model::analysis::frf::{components, frequency_response, linear_grid};
use model::analysis::modal::{damped_modes, damping_matrix, Damping};
use model::analysis::simulate::{simulate, BaseMotion, Channel, Record, SimulationOptions};
use model::analysis::spectra::{band_limited_noise, cross_spectra, WelchOptions};
use model::models::{HeadNeck4, HeadNeck6, ThetaH1};
use model::Model;
use table::{num, Table};
use thesis::case::{properties_with, CaseProperties};
use thesis::data::{HelmetCase, TABLE7};
use thesis::helmet_study::{
    beta_for_frequency, modes_at, stability_threshold, ModelKind, OperatingPointKind,
};
use thesis::units::{kg_m2_to_kg_cm2, m_to_cm, n_cm_to_n_m, n_m_to_n_cm};

/// A failure of the command: a message for the user and the exit code.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

fn err(e: impl fmt::Display) -> CliError {
    CliError(e.to_string())
}

/// Head-neck-helmet vibration analyses of Hayes (1988), recomputed from the model's energies.
#[derive(Debug, Parser)]
#[command(name = "headneck", version)]
pub struct Cli {
    /// TOML parameter file overriding the thesis's data and the assumptions
    /// (see model/cli/examples/parameters.toml).
    #[arg(long, global = true, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// No progress bars.
    #[arg(long, short, global = true)]
    pub quiet: bool,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the derived equations of motion (Table 3 layout) or their linearization (Table 4).
    Equations(EquationsArgs),
    /// List the helmet cases and the combined head/helmet properties (Tables 5 and 6).
    Cases(OutputArgs),
    /// Static spring constants next to Table 7's printed values.
    Statics(OutputArgs),
    /// Stability, natural frequencies and damped modes of a case.
    Modes(ModesArgs),
    /// Frequency response to base acceleration, and the head's transmissibility.
    Frf(FrfArgs),
    /// Nonlinear time simulation under prescribed base motion.
    Simulate(SimulateArgs),
    /// Welch spectra, the H1 transfer estimate and coherence of a measured record (CSV).
    Spectra(SpectraArgs),
    /// Run the thesis's program ONEEQ.FOR for Table 7's rows, next to the consistent analysis.
    Oneeq(OneeqArgs),
    /// Fit the 1-DOF model's spring and damping to a measured frequency response (CSV).
    Fit(FitArgs),
    /// Write the full report (tables, SVG plots, self-contained HTML index) to a directory.
    Report(ReportArgs),
}

/// Where to write machine-readable output.
#[derive(Debug, Args, Clone, Default)]
pub struct OutputArgs {
    /// Also write the table as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Also write the table as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

/// Which model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The 1-DOF theta_H model of Section III.
    #[value(name = "1dof")]
    OneDof,
    /// The 4-DOF HeadNeck4 model.
    #[value(name = "4dof")]
    FourDof,
    /// The 6-DOF HeadNeck6 model with lateral bending.
    #[value(name = "6dof")]
    SixDof,
}

impl From<ModelArg> for ModelKind {
    fn from(m: ModelArg) -> Self {
        match m {
            ModelArg::OneDof => ModelKind::OneDof,
            ModelArg::FourDof => ModelKind::FourDof,
            ModelArg::SixDof => ModelKind::SixDof,
        }
    }
}

/// `equations`.
#[derive(Debug, Args)]
pub struct EquationsArgs {
    /// Which model.
    #[arg(long, value_enum, default_value = "4dof")]
    pub model: ModelArg,
    /// The linearized equations (Table 4 layout) instead of the nonlinear ones.
    #[arg(long)]
    pub linear: bool,
    /// LaTeX instead of plain text.
    #[arg(long)]
    pub latex: bool,
}

/// The case and spring selection shared by the dynamic analyses.
#[derive(Debug, Args, Clone)]
pub struct CaseArgs {
    /// Helmet case: center, high (top), front, side or heavy (2.95 kg).
    #[arg(long, default_value = "center")]
    pub case: String,
    /// Which model.
    #[arg(long, value_enum, default_value = "4dof")]
    pub model: ModelArg,
    /// Head flexion spring beta_thetaH in N*cm/rad (the thesis's unit); default: the value
    /// that puts the head-bobbing mode at 5 Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "N_CM_PER_RAD")]
    pub beta: Option<f64>,
}

/// `modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Case and spring.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Modal damping ratio for the damped modes (the thesis recommends about 0.19).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.19)]
    pub damping: f64,
    /// Machine-readable output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `frf`.
#[derive(Debug, Args)]
pub struct FrfArgs {
    /// Case and spring.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Modal damping ratio.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.19)]
    pub damping: f64,
    /// Base excitation channel: x, y or z.
    #[arg(long, default_value = "z")]
    pub input: String,
    /// Lowest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.5)]
    pub from: f64,
    /// Highest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 25.0)]
    pub to: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Machine-readable output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Case and spring (the simulation uses the 4-DOF model).
    #[command(flatten)]
    pub case: CaseArgs,
    /// Base excitation channel: x, y or z. The run starts at rest in the static equilibrium of
    /// HeadNeck4's zero-neutral-angle springs, which is (nearly) upright, where z barely excites
    /// flexion (it enters through sin theta); hence the default x.
    #[arg(long, default_value = "x")]
    pub input: String,
    /// Sine excitation: peak base acceleration in g.
    #[arg(long, allow_negative_numbers = true, value_name = "G")]
    pub sine: Option<f64>,
    /// Sine frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 3.0)]
    pub frequency: f64,
    /// Band-limited random excitation: RMS base acceleration in m/s^2 (band --band-low..--band-high).
    #[arg(long, allow_negative_numbers = true, value_name = "M_PER_S2")]
    pub random: Option<f64>,
    /// Lower edge of the random band, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.5)]
    pub band_low: f64,
    /// Upper edge of the random band, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 20.0)]
    pub band_high: f64,
    /// Seed of the random excitation.
    #[arg(long, default_value_t = 1988)]
    pub seed: u64,
    /// A recorded base acceleration: CSV with columns time (s), acceleration (m/s^2).
    #[arg(long, value_name = "CSV")]
    pub record: Option<PathBuf>,
    /// Duration, s.
    #[arg(long, allow_negative_numbers = true, default_value_t = 5.0)]
    pub duration: f64,
    /// Output step, s.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.001)]
    pub step: f64,
    /// Machine-readable output (the time history).
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `spectra`.
#[derive(Debug, Args)]
pub struct SpectraArgs {
    /// CSV with columns time (s), input, output (uniformly sampled).
    #[arg(long, value_name = "CSV")]
    pub input: PathBuf,
    /// Welch segment length (samples).
    #[arg(long, default_value_t = 256)]
    pub segment: usize,
    /// Machine-readable output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// How ONEEQ's prompts are answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EntryArg {
    /// LH in cm and IYYP in kg*cm^2, as the program prompts.
    Prompted,
    /// LH in m and IYYP in kg*m^2 (the reading that makes B22 consistent).
    Metres,
}

/// `oneeq`.
#[derive(Debug, Args)]
pub struct OneeqArgs {
    /// How the case's properties are entered at the prompts.
    #[arg(long, value_enum, default_value = "prompted")]
    pub entry: EntryArg,
    /// Print the program's full output table for each row.
    #[arg(long)]
    pub table: bool,
    /// Machine-readable output (the summary).
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// Helmet case whose 1-DOF model is fitted.
    #[arg(long, default_value = "center")]
    pub case: String,
    /// Measured theta_H / z'' frequency response: CSV with columns frequency_hz, real, imag.
    #[arg(long, value_name = "CSV")]
    pub data: PathBuf,
    /// Also fit a free input gain (recommended for data from a model with a neck).
    #[arg(long)]
    pub free_gain: bool,
    /// Only fit frequencies at or above this (Hz).
    #[arg(long, allow_negative_numbers = true)]
    pub band_low: Option<f64>,
    /// Initial spring guess, N*cm/rad.
    #[arg(long, allow_negative_numbers = true, default_value_t = 3760.0)]
    pub beta0: f64,
    /// Initial damping guess.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.19)]
    pub zeta0: f64,
}

/// `report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// Parses arguments and runs; returns the process exit code (0 success, 1 failure, 2 usage).
pub fn main_with_args<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = e.exit_code();
            let _ = e.print();
            return code;
        }
    };
    match run(&cli) {
        Ok(text) => {
            print!("{text}");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

fn read(path: &Path, what: &str) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError(format!("cannot read {what} `{}`: {e}", path.display())))
}

/// Writes a file, naming it in the error.
pub fn write(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text)
        .map_err(|e| CliError(format!("cannot write `{}`: {e}", path.display())))
}

fn emit(table: &Table, out: &OutputArgs) -> Result<String, CliError> {
    if let Some(p) = &out.csv {
        write(p, &table.csv())?;
    }
    if let Some(p) = &out.json {
        write(p, &table.json())?;
    }
    Ok(table.render())
}

/// The inputs of a run: the parameter file applied to the thesis's data, or the data as is.
pub fn inputs(cli: &Cli) -> Result<Inputs, CliError> {
    match &cli.params {
        None => Ok(Inputs::default()),
        Some(p) => config::parse(&read(p, "parameter file")?)
            .map_err(|e| CliError(format!("{}: {e}", p.display()))),
    }
}

/// The case named on the command line.
pub fn case_named(name: &str) -> Result<HelmetCase, CliError> {
    HelmetCase::from_name(name).ok_or_else(|| {
        CliError(format!(
            "unknown helmet case `{name}`: expected one of center, high (top), front, side, heavy"
        ))
    })
}

/// Combined properties of a case under the run's inputs (non-physical data is an error).
pub fn case_properties(inp: &Inputs, case: HelmetCase) -> Result<CaseProperties, CliError> {
    properties_with(&inp.aviator, &inp.helmets[case as usize], &inp.assumptions)
        .map_err(|e| CliError(format!("helmet case `{}`: {e}", case.name())))
}

fn channel_index(name: &str) -> Result<usize, CliError> {
    HeadNeck4::CHANNELS
        .iter()
        .position(|c| *c == name)
        .ok_or_else(|| {
            CliError(format!(
                "unknown excitation channel `{name}`: expected x, y or z"
            ))
        })
}

/// The spring constant of a run, N·m/rad: as given, or the one for a 5 Hz head-bobbing mode.
pub fn beta_of(args: &CaseArgs, props: &CaseProperties, inp: &Inputs) -> Result<f64, CliError> {
    match args.beta {
        Some(b) if b.is_finite() && b >= 0.0 => Ok(n_cm_to_n_m(b)),
        Some(b) => Err(CliError(format!("--beta must be finite and >= 0, got {b}"))),
        None => Ok(
            beta_for_frequency(props, args.model.into(), 5.0, &inp.assumptions)
                .map_err(err)?
                .beta,
        ),
    }
}

/// Runs a parsed command and returns what it prints.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    let inp = inputs(cli)?;
    match &cli.command {
        Command::Equations(a) => Ok(equations(a)),
        Command::Cases(out) => emit(&cases_table(&inp)?, out),
        Command::Statics(out) => emit(&statics_table(&inp)?, out),
        Command::Modes(a) => modes(a, &inp),
        Command::Frf(a) => frf(a, &inp),
        Command::Simulate(a) => simulate_cmd(a, &inp, cli.quiet),
        Command::Spectra(a) => spectra(a),
        Command::Oneeq(a) => oneeq(a, &inp),
        Command::Fit(a) => fit(a, &inp),
        Command::Report(a) => report::write_report(&a.out, &inp, cli.quiet),
    }
}

fn equations(a: &EquationsArgs) -> String {
    let text = match (a.model, a.linear, a.latex) {
        (ModelArg::FourDof, false, false) => HeadNeck4::EQUATIONS,
        (ModelArg::FourDof, false, true) => HeadNeck4::EQUATIONS_LATEX,
        (ModelArg::FourDof, true, false) => HeadNeck4::LINEAR_EQUATIONS,
        (ModelArg::FourDof, true, true) => HeadNeck4::LINEAR_EQUATIONS_LATEX,
        (ModelArg::OneDof, false, false) => ThetaH1::EQUATIONS,
        (ModelArg::OneDof, false, true) => ThetaH1::EQUATIONS_LATEX,
        (ModelArg::OneDof, true, false) => ThetaH1::LINEAR_EQUATIONS,
        (ModelArg::OneDof, true, true) => ThetaH1::LINEAR_EQUATIONS_LATEX,
        (ModelArg::SixDof, false, false) => HeadNeck6::EQUATIONS,
        (ModelArg::SixDof, false, true) => HeadNeck6::EQUATIONS_LATEX,
        (ModelArg::SixDof, true, false) => HeadNeck6::LINEAR_EQUATIONS,
        (ModelArg::SixDof, true, true) => HeadNeck6::LINEAR_EQUATIONS_LATEX,
    };
    text.to_string()
}

/// The combined-properties table of every case.
pub fn cases_table(inp: &Inputs) -> Result<Table, CliError> {
    let mut t = Table::new(&[
        "case",
        "mass_kg",
        "cg_x_cm",
        "cg_y_cm",
        "cg_z_cm",
        "L_H_cm",
        "theta_H0_deg",
        "phi_H0_deg",
        "Iyy_cg_kg_cm2",
        "Iyy_P_kg_cm2",
    ]);
    for c in HelmetCase::ALL {
        let p = case_properties(inp, c)?;
        let cg = p.head_helmet.cg * 100.0;
        t.push(vec![
            c.name().into(),
            num(p.head_helmet.mass, 3),
            num(cg.x, 3),
            num(cg.y, 3),
            num(cg.z, 3),
            num(m_to_cm(p.len_h), 3),
            num(p.theta_h0.to_degrees(), 2),
            num(p.phi_h0.to_degrees(), 2),
            num(kg_m2_to_kg_cm2(p.head_helmet.inertia_cg[(1, 1)]), 1),
            num(kg_m2_to_kg_cm2(p.inertia_at_pivot[(1, 1)]), 1),
        ]);
    }
    Ok(t)
}

/// Table 7 next to the computed static constants.
pub fn statics_table(inp: &Inputs) -> Result<Table, CliError> {
    use thesis::statics::{static_spring_constant, static_spring_constants_4dof};
    let mut t = Table::new(&[
        "case",
        "treatment",
        "printed_static_N_cm",
        "computed_static_N_cm",
        "computed_4dof_N_cm",
        "printed_dynamic_N_cm",
        "stability_threshold_1dof_N_cm",
    ]);
    for row in TABLE7 {
        let p = case_properties(inp, row.case)?;
        let g = inp.assumptions.gravity;
        let thr = stability_threshold(&p, ModelKind::OneDof, &inp.assumptions).map_err(err)?;
        t.push(vec![
            row.case.name().into(),
            row.treatment.into(),
            num(row.static_n_cm, 1),
            num(n_m_to_n_cm(static_spring_constant(&p, g)), 1),
            num(n_m_to_n_cm(static_spring_constants_4dof(&p, g).0), 1),
            num(row.dynamic_n_cm, 1),
            num(n_m_to_n_cm(thr), 1),
        ]);
    }
    Ok(t)
}

/// Damped modes with a modal damping ratio, for any model.
fn modal_damped<M, const N: usize, const C: usize, const K: usize>(
    params: &M::Parameters,
    q0: &SVector<f64, N>,
    ratio: f64,
) -> Result<Vec<model::analysis::modal::DampedMode>, CliError>
where
    M: Model<N, C, K>,
{
    let lin = M::linearize(params, q0);
    let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, Damping::Modal { ratio }).map_err(err)?;
    damped_modes(&lin.m0, &c, &lin.k0).map_err(err)
}

fn modes(a: &ModesArgs, inp: &Inputs) -> Result<String, CliError> {
    if !(a.damping.is_finite() && (0.0..1.0).contains(&a.damping)) {
        return Err(CliError(format!(
            "--damping must be a modal damping ratio in [0, 1) (underdamped modes), got {}",
            a.damping
        )));
    }
    let case = case_named(&a.case.case)?;
    let p = case_properties(inp, case)?;
    let kind: ModelKind = a.case.model.into();
    let beta = beta_of(&a.case, &p, inp)?;
    let point = modes_at(
        &p,
        kind,
        OperatingPointKind::Geometric,
        beta,
        &inp.assumptions,
    )
    .map_err(err)?;
    let thr = stability_threshold(&p, kind, &inp.assumptions).map_err(err)?;
    let mut s = format!(
        "case {}, {:?} model, beta_thetaH = {:.2} N cm/rad (stable for beta > {:.2} N cm/rad)\n",
        case.name(),
        kind,
        n_m_to_n_cm(beta),
        n_m_to_n_cm(thr)
    );
    if !point.is_stable() {
        let u = &point.unstable[0];
        return Err(CliError(format!(
            "{s}the operating point is unstable: mode {} has omega^2 = {:.4e} 1/s^2 (dominated by {}); \
             raise --beta above {:.2} N cm/rad",
            u.mode,
            u.eigenvalue,
            u.dominant,
            n_m_to_n_cm(thr)
        )));
    }
    let mut t = Table::new(&[
        "mode",
        "natural_hz",
        "damped_hz",
        "damping_ratio",
        "head_bobbing",
    ]);
    let damped = match kind {
        ModelKind::OneDof => modal_damped::<ThetaH1, 1, 2, 3>(
            &p.theta_h1(beta, &inp.assumptions),
            &SVector::<f64, 1>::new(p.theta_h0),
            a.damping,
        )?,
        ModelKind::FourDof => modal_damped::<HeadNeck4, 4, 3, 6>(
            &p.head_neck4(beta, &inp.assumptions),
            &p.operating_point(),
            a.damping,
        )?,
        ModelKind::SixDof => modal_damped::<HeadNeck6, 6, 3, 6>(
            &p.head_neck6(beta, &inp.assumptions),
            &p.operating_point6(),
            a.damping,
        )?,
    };
    for (i, f) in point.frequencies_hz.iter().enumerate() {
        let d = damped.get(i);
        t.push(vec![
            i.to_string(),
            num(*f, 4),
            d.map_or("-".into(), |d| num(d.damped_hz, 4)),
            d.map_or("-".into(), |d| num(d.ratio, 4)),
            if point.bobbing.map(|b| b.0) == Some(i) {
                "yes".into()
            } else {
                "".into()
            },
        ]);
    }
    s.push_str(&emit(&t, &a.out)?);
    Ok(s)
}

/// Coordinate names, their responses and the head's transmissibility over the grid.
type FrfSeries = (
    Vec<&'static str>,
    Vec<Vec<nalgebra::Complex<f64>>>,
    Vec<nalgebra::Complex<f64>>,
);

/// The coordinates' responses to one base channel and the head's transmissibility in it, for
/// any model with a `head` output.
fn model_frf<M, const N: usize, const C: usize, const K: usize>(
    params: &M::Parameters,
    q0: &SVector<f64, N>,
    input: &str,
    damping: f64,
    grid: &[f64],
) -> Result<FrfSeries, CliError>
where
    M: Model<N, C, K>,
{
    let ch = M::CHANNELS
        .iter()
        .position(|c| *c == input)
        .ok_or_else(|| {
            CliError(format!(
                "unknown excitation channel `{input}`: this model has {}",
                M::CHANNELS.join(", ")
            ))
        })?;
    let lin = M::linearize(params, q0);
    // An unstable operating point has no steady response: the finite numbers the linear
    // solve would still print describe nothing a base excitation can produce.
    model::analysis::stability::stability(&lin, &M::COORDINATES)
        .and_then(|s| s.require())
        .map_err(|e| CliError(format!("{e}: no steady frequency response (raise --beta)")))?;
    let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, Damping::Modal { ratio: damping })
        .map_err(err)?;
    let r = frequency_response(&lin, &c, grid).map_err(err)?;
    let out = M::linearize_outputs(params, q0);
    let head = M::OUTPUTS
        .iter()
        .position(|o| *o == format!("head.{input}"))
        .ok_or_else(|| CliError(format!("the model has no output `head.{input}`")))?;
    let t = r
        .transmissibility(&out)
        .iter()
        .map(|m| m[(head, ch)])
        .collect();
    Ok((
        M::COORDINATES.to_vec(),
        (0..N).map(|i| r.series(i, ch)).collect(),
        t,
    ))
}

fn frf(a: &FrfArgs, inp: &Inputs) -> Result<String, CliError> {
    if !(a.from.is_finite() && a.to.is_finite() && a.from > 0.0 && a.to > a.from) {
        return Err(CliError(format!(
            "frequencies out of order: need 0 < --from < --to, got --from {} --to {}",
            a.from, a.to
        )));
    }
    if !(2..=1_000_000).contains(&a.points) {
        return Err(CliError(format!(
            "--points must be between 2 and 1000000, got {}",
            a.points
        )));
    }
    let case = case_named(&a.case.case)?;
    let p = case_properties(inp, case)?;
    let beta = beta_of(&a.case, &p, inp)?;
    let grid = linear_grid(a.from, a.to, a.points);
    let (names, series, trans): FrfSeries = match a.case.model {
        ModelArg::FourDof => model_frf::<HeadNeck4, 4, 3, 6>(
            &p.head_neck4(beta, &inp.assumptions),
            &p.operating_point(),
            &a.input,
            a.damping,
            &grid,
        )?,
        ModelArg::SixDof => model_frf::<HeadNeck6, 6, 3, 6>(
            &p.head_neck6(beta, &inp.assumptions),
            &p.operating_point6(),
            &a.input,
            a.damping,
            &grid,
        )?,
        ModelArg::OneDof => model_frf::<ThetaH1, 1, 2, 3>(
            &p.theta_h1(beta, &inp.assumptions),
            &SVector::<f64, 1>::new(p.theta_h0),
            &a.input,
            a.damping,
            &grid,
        )?,
    };
    let mut header = vec!["frequency_hz".to_string()];
    for n in &names {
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
    let comps: Vec<Vec<[f64; 4]>> = series.iter().map(|s| components(s)).collect();
    let tc = components(&trans);
    for (k, f) in grid.iter().enumerate() {
        let mut row = vec![num(*f, 4)];
        for c in &comps {
            for v in c[k] {
                row.push(format!("{v:.6e}"));
            }
        }
        row.push(format!("{:.6e}", tc[k][0]));
        row.push(format!("{:.3}", tc[k][1]));
        t.push(row);
    }
    if let Some(pth) = &a.out.csv {
        write(pth, &t.csv())?;
    }
    if let Some(pth) = &a.out.json {
        write(pth, &t.json())?;
    }
    let ih = names.iter().position(|n| *n == "theta_h").unwrap_or(0);
    let (kpk, vpk) =
        comps[ih].iter().enumerate().fold(
            (0, 0.0f64),
            |acc, (k, v)| if v[0] > acc.1 { (k, v[0]) } else { acc },
        );
    let (kt, vt) =
        tc.iter().enumerate().fold(
            (0, 0.0f64),
            |acc, (k, v)| if v[0] > acc.1 { (k, v[0]) } else { acc },
        );
    Ok(format!(
        "case {}, beta_thetaH {:.2} N cm/rad, damping {:.2}, input {}\n\
         theta_H response peak: {:.4e} rad/(m/s^2) at {:.3} Hz\n\
         head {} transmissibility peak: {:.4} at {:.3} Hz\n\
         {} frequencies from {} to {} Hz{}\n",
        case.name(),
        n_m_to_n_cm(beta),
        a.damping,
        a.input,
        vpk,
        grid[kpk],
        a.input,
        vt,
        grid[kt],
        a.points,
        a.from,
        a.to,
        if a.out.csv.is_some() || a.out.json.is_some() {
            " (full table written)"
        } else {
            "; use --csv/--json for the full table"
        }
    ))
}

/// The base motion of a `simulate` run.
pub fn base_motion(a: &SimulateArgs) -> Result<(BaseMotion<3>, String), CliError> {
    let ch = channel_index(&a.input)?;
    let opts = SimulationOptions {
        t_end: a.duration,
        output_step: a.step,
        ..SimulationOptions::default()
    };
    opts.validate().map_err(err)?;
    let given = [a.sine.is_some(), a.random.is_some(), a.record.is_some()]
        .iter()
        .filter(|b| **b)
        .count();
    if given != 1 {
        return Err(CliError(
            "give exactly one excitation: --sine G, --random RMS or --record CSV".into(),
        ));
    }
    let channel = if let Some(g) = a.sine {
        Channel::sine_acceleration(g * 9.80665, a.frequency, 0.0).map_err(err)?
    } else if let Some(rms) = a.random {
        let fs = (1.0 / a.step).min(1000.0);
        let n = (a.duration * fs).ceil() as usize + 2;
        let acc = band_limited_noise(n, fs, a.band_low, a.band_high, rms, a.seed).map_err(err)?;
        Channel::Record(Record::uniform(0.0, 1.0 / fs, acc).map_err(err)?)
    } else {
        let path = a.record.as_ref().expect("exactly one excitation is given");
        Channel::Record(
            Record::from_csv(&read(path, "acceleration record")?)
                .map_err(|e| CliError(format!("{}: {e}", path.display())))?,
        )
    };
    let mut channels = [Channel::Zero, Channel::Zero, Channel::Zero];
    channels[ch] = channel;
    let what = if let Some(g) = a.sine {
        format!("{g} g sine at {} Hz in {}", a.frequency, a.input)
    } else if let Some(r) = a.random {
        format!(
            "random {r} m/s^2 rms, {}-{} Hz, in {}",
            a.band_low, a.band_high, a.input
        )
    } else {
        match record_end(&channels[ch]) {
            Some(end) if end < a.duration => format!(
                "record in {} (it ends at {end} s; zero acceleration from there to {} s)",
                a.input, a.duration
            ),
            _ => format!("record in {}", a.input),
        }
    };
    Ok((BaseMotion { channels }, what))
}

/// The last sample time of a recorded channel (after it the acceleration is zero).
fn record_end(c: &Channel) -> Option<f64> {
    match c {
        Channel::Record(r) => r.time().last().copied(),
        _ => None,
    }
}

fn simulate_cmd(a: &SimulateArgs, inp: &Inputs, quiet: bool) -> Result<String, CliError> {
    if a.case.model != ModelArg::FourDof {
        return Err(CliError(
            "simulate runs the 4-DOF model (HeadNeck4): --model must be 4dof".into(),
        ));
    }
    let case = case_named(&a.case.case)?;
    let p = case_properties(inp, case)?;
    let beta = beta_of(&a.case, &p, inp)?;
    let (base, what) = base_motion(a)?;
    let params = p.head_neck4(beta, &inp.assumptions);
    let opts = SimulationOptions {
        t_end: a.duration,
        output_step: a.step,
        ..SimulationOptions::default()
    };
    let spinner = progress(quiet, None, "simulating");
    // Zero-neutral springs: start at rest in the static equilibrium (Newton from the posture).
    let q0 = model::analysis::statics::static_equilibrium::<HeadNeck4, 4, 3, 6>(
        &params,
        p.operating_point(),
    )
    .map_err(err)?
    .q;
    let traj =
        simulate::<HeadNeck4, 4, 3, 6>(&params, q0, SVector::zeros(), &base, &opts).map_err(err);
    spinner.finish_and_clear();
    let traj = traj?;
    let mut t = Table::new(&[
        "time_s", "theta_n", "phi_n", "theta_h", "phi_h", "head_ax", "head_ay", "head_az",
    ]);
    for k in 0..traj.len() {
        let q = traj.q[k];
        let acc = traj.outputs[k].acceleration;
        t.push(vec![
            format!("{:.5}", traj.time[k]),
            format!("{:.6e}", q[0]),
            format!("{:.6e}", q[1]),
            format!("{:.6e}", q[2]),
            format!("{:.6e}", q[3]),
            format!("{:.6e}", acc[0]),
            format!("{:.6e}", acc[1]),
            format!("{:.6e}", acc[2]),
        ]);
    }
    if let Some(pth) = &a.out.csv {
        write(pth, &t.csv())?;
    }
    if let Some(pth) = &a.out.json {
        write(pth, &t.json())?;
    }
    let th: Vec<f64> = traj.q.iter().map(|q| q[2] - q0[2]).collect();
    let peak = th.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Ok(format!(
        "case {}, beta_thetaH {:.2} N cm/rad, {what}, {} s\n{} samples, {} steps accepted, {} rejected\n\
         peak |theta_H - theta_H,eq| = {:.4e} rad (from rest in the static equilibrium)\n",
        case.name(),
        n_m_to_n_cm(beta),
        a.duration,
        traj.len(),
        traj.stats.accepted_steps,
        traj.stats.rejected_steps,
        peak
    ))
}

/// A progress bar of `len` steps (a spinner for `None`) on stderr, hidden when quiet or when
/// stderr is not a terminal.
pub fn progress(quiet: bool, len: Option<u64>, msg: &'static str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let pb = match len {
        Some(n) => indicatif::ProgressBar::new(n),
        None => {
            let pb = indicatif::ProgressBar::new_spinner();
            pb.enable_steady_tick(std::time::Duration::from_millis(100));
            pb
        }
    };
    pb.set_message(msg);
    pb
}

fn spectra(a: &SpectraArgs) -> Result<String, CliError> {
    let text = read(&a.input, "record")?;
    let mut t_col = Vec::new();
    let mut x = Vec::new();
    let mut y = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split(',').map(str::trim).collect();
        if t_col.is_empty()
            && x.is_empty()
            && cols.first().is_some_and(|c| c.parse::<f64>().is_err())
        {
            continue;
        }
        if cols.len() != 3 {
            return Err(CliError(format!(
                "{} line {}: expected 3 columns (time, input, output), found {}",
                a.input.display(),
                i + 1,
                cols.len()
            )));
        }
        let v: Result<Vec<f64>, _> = cols.iter().map(|c| c.parse::<f64>()).collect();
        let v = v.map_err(|_| {
            CliError(format!(
                "{} line {}: not a number",
                a.input.display(),
                i + 1
            ))
        })?;
        t_col.push(v[0]);
        x.push(v[1]);
        y.push(v[2]);
    }
    if t_col.len() < 2 {
        return Err(CliError(format!(
            "{}: fewer than 2 samples",
            a.input.display()
        )));
    }
    let dt = (t_col[t_col.len() - 1] - t_col[0]) / (t_col.len() - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(CliError(format!(
            "{}: times must increase",
            a.input.display()
        )));
    }
    if let Some(k) = t_col
        .windows(2)
        .position(|w| ((w[1] - w[0]) - dt).abs() > 1e-6 * dt)
    {
        return Err(CliError(format!(
            "{}: samples are not uniformly spaced (interval {} at sample {}, mean {dt})",
            a.input.display(),
            t_col[k + 1] - t_col[k],
            k + 1
        )));
    }
    let s = cross_spectra(&x, &y, 1.0 / dt, &WelchOptions::new(a.segment)).map_err(err)?;
    let mut t = Table::new(&[
        "frequency_hz",
        "sxx",
        "syy",
        "h1_re",
        "h1_im",
        "h1_mag",
        "coherence",
    ]);
    for k in 0..s.frequency.len() {
        t.push(vec![
            num(s.frequency[k], 4),
            format!("{:.5e}", s.sxx[k]),
            format!("{:.5e}", s.syy[k]),
            format!("{:.5e}", s.h1[k].re),
            format!("{:.5e}", s.h1[k].im),
            format!("{:.5e}", s.h1[k].norm()),
            num(s.coherence[k], 4),
        ]);
    }
    Ok(format!(
        "{} segments of {} samples, fs = {:.3} Hz\n{}",
        s.segments,
        a.segment,
        1.0 / dt,
        emit(&t, &a.out)?
    ))
}

fn oneeq(a: &OneeqArgs, inp: &Inputs) -> Result<String, CliError> {
    use thesis::oneeq::{
        format_table, formula_resonance_hz, imaginary_peak, inputs_for, run, Entry,
    };
    let entry = match a.entry {
        EntryArg::Prompted => Entry::AsPrompted,
        EntryArg::Metres => Entry::Metres,
    };
    let mut t = Table::new(&[
        "case",
        "treatment",
        "BTHETH",
        "formula_resonance_hz",
        "denom_sign_change_hz",
        "largest_im_at_hz",
        "consistent_stable",
        "consistent_threshold_N_cm",
    ]);
    let mut full = String::new();
    for row in TABLE7 {
        let p = case_properties(inp, row.case)?;
        let oi = inputs_for(&p, row.dynamic_n_cm, entry);
        let (time, rows) = run(&oi).map_err(err)?;
        let band: Vec<f64> = time
            .frequencies
            .iter()
            .zip(&time.denominator_changes_sign)
            .filter(|x| *x.1)
            .map(|x| *x.0)
            .collect();
        let consistent = modes_at(
            &p,
            ModelKind::OneDof,
            OperatingPointKind::Geometric,
            n_cm_to_n_m(row.dynamic_n_cm),
            &inp.assumptions,
        )
        .map_err(err)?;
        let thr = stability_threshold(&p, ModelKind::OneDof, &inp.assumptions).map_err(err)?;
        t.push(vec![
            row.case.name().into(),
            row.treatment.into(),
            num(row.dynamic_n_cm, 1),
            formula_resonance_hz(&oi).map_or("none".into(), |f| num(f, 3)),
            match (band.first(), band.last()) {
                (Some(x), Some(y)) => format!("{x:.1}-{y:.1}"),
                _ => "never".into(),
            },
            imaginary_peak(&rows).map_or("-".into(), |(f, _)| num(f, 1)),
            if consistent.is_stable() {
                "yes".into()
            } else {
                "no".into()
            },
            num(n_m_to_n_cm(thr), 1),
        ]);
        if a.table {
            full.push_str(&format!(
                "\n{} ({}), BTHETH = {}:\n{}",
                row.case.name(),
                row.treatment,
                row.dynamic_n_cm,
                format_table(&rows)
            ));
        }
    }
    Ok(format!("{}{full}", emit(&t, &a.out)?))
}

fn fit(a: &FitArgs, inp: &Inputs) -> Result<String, CliError> {
    use model::analysis::fit::{band_weights, read_frf_csv};
    use thesis::fit::{fit_theta_h1_with, ThetaH1FitOptions};
    let case = case_named(&a.case)?;
    let p = case_properties(inp, case)?;
    let data = read_frf_csv(&read(&a.data, "frequency response")?)
        .map_err(|e| CliError(format!("{}: {e}", a.data.display())))?;
    let mut opts = ThetaH1FitOptions {
        free_gain: a.free_gain,
        ..ThetaH1FitOptions::default()
    };
    if let Some(lo) = a.band_low {
        opts.fit.weights = Some(band_weights(&data, lo, f64::INFINITY));
    }
    let z = ThetaH1::CHANNELS
        .iter()
        .position(|c| *c == "z")
        .unwrap_or(1);
    let r = fit_theta_h1_with(
        &p,
        &inp.assumptions,
        &data,
        z,
        (n_cm_to_n_m(a.beta0), a.zeta0),
        &opts,
    )
    .map_err(err)?;
    let gain = r.gain.map_or(String::new(), |(g, s)| {
        format!("input gain: {g:.4} +- {s:.4}\n")
    });
    Ok(format!(
        "fitted 1-DOF theta_H model, case {} ({} points)\nbeta_thetaH = {:.2} +- {:.2} N cm/rad\nzeta = {:.4} +- {:.4}\n{gain}\
         resonance {:.3} +- {:.3} Hz\nrelative rms residual {:.4}\ntermination: {}\n",
        case.name(),
        r.points,
        n_m_to_n_cm(r.beta),
        n_m_to_n_cm(r.beta_std),
        r.zeta,
        r.zeta_std,
        r.natural_frequency_hz,
        r.natural_frequency_std_hz,
        r.relative_rms,
        r.termination
    ))
}
