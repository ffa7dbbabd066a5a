//! The command line's arguments: what each subcommand accepts, with the thesis's defaults.

use std::path::PathBuf;

use clap::builder::PossibleValue;
use clap::{Args, Parser, Subcommand, ValueEnum};

use model::models::CATALOG;
use thesis::study::{
    ModelKind, FIT_INITIAL_BETA_N_CM, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};

use crate::units;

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
    /// The linear matrices M0, C0, K0, B0 and the static residual r0 at the operating point,
    /// with their units.
    Linearize(LinearizeArgs),
    /// Derive a model file (the lagrangian! language) and write what it generates: the Rust
    /// the macro would compile, the straight-line programs, or a summary.
    Derive(DeriveArgs),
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
    /// Fit any parameters of any model (plus damping) to a measured frequency response or
    /// transmissibility (CSV).
    Fit(FitArgs),
    /// Exact parameter sensitivities and elasticities of a case's natural frequencies, peak
    /// transmissibility and static equilibrium, largest first.
    Sensitivity(SensitivityArgs),
    /// Write the full report (tables, SVG plots, self-contained HTML index) to a directory.
    Report(ReportArgs),
    /// Grid or Monte Carlo sweep of a case's assumptions, anthropometry and model parameters:
    /// percentile bands of the natural frequencies, the stability margin and the response.
    Sweep(SweepArgs),
    /// Combine the shard files of one sweep (`sweep --shard K/N`) into its outputs.
    Merge(MergeArgs),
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

/// A model `--model` names: one of the thesis's models under its helmet cases
/// ([`ModelKind::ALL`]: `1dof`, `4dof`, `6dof`), or a catalog model by its name
/// (`model::models::CATALOG`: `HeadNeck4`, `Chain3`, ...; also in snake case, `chain3`) with
/// its declared defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelArg {
    /// A thesis model under the helmet cases.
    Thesis(ModelKind),
    /// The catalog model of this name.
    Catalog(&'static str),
}

/// The number of `--model` values.
const MODEL_ARG_COUNT: usize = ModelKind::ALL.len() + CATALOG.len();

/// Every `--model` value: the thesis's models, then the catalog's (a `const` loop:
/// `array::map` is not `const`).
const MODEL_ARGS: [ModelArg; MODEL_ARG_COUNT] = {
    let mut values = [ModelArg::Thesis(ModelKind::ALL[0]); MODEL_ARG_COUNT];
    let mut i = 0;
    while i < ModelKind::ALL.len() {
        values[i] = ModelArg::Thesis(ModelKind::ALL[i]);
        i += 1;
    }
    let mut k = 0;
    while k < CATALOG.len() {
        values[ModelKind::ALL.len() + k] = ModelArg::Catalog(CATALOG[k].name);
        k += 1;
    }
    values
};

impl ValueEnum for ModelArg {
    fn value_variants<'a>() -> &'a [Self] {
        &MODEL_ARGS
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            ModelArg::Thesis(kind) => PossibleValue::new(kind.name()).help(format!(
                "{} under the thesis's helmet cases (--case)",
                kind.describe()
            )),
            ModelArg::Catalog(name) => {
                let k = CATALOG.iter().position(|e| e.name == *name)?;
                PossibleValue::new(*name)
                    .alias(catalog_keys()[k].as_str())
                    .help(format!(
                        "{} coordinates, its declared defaults",
                        CATALOG[k].dof
                    ))
            }
        })
    }
}

/// The catalog's names in snake case (`head_neck4`), the aliases of `--model`'s values.
fn catalog_keys() -> &'static [String] {
    static KEYS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    KEYS.get_or_init(|| CATALOG.iter().map(|e| e.key()).collect())
}

/// Which model a command analyses: `--model NAME` or `--model-file FILE`.
#[derive(Debug, Args, Clone, Default)]
pub struct ModelArgs {
    /// The model: 1dof, 4dof or 6dof (the thesis's models under the helmet cases of --case;
    /// the command's default), or a catalog model by name (HeadNeck4, HeadNeck6,
    /// HeadNeck4Exact, ThetaH1, Chain1 to Chain4) with its declared defaults and operating
    /// point, overridden by --params.
    #[arg(
        long,
        value_enum,
        ignore_case = true,
        value_name = "NAME",
        hide_possible_values = true
    )]
    pub model: Option<ModelArg>,
    /// A model written in the lagrangian! language (docs/GRAMMAR.md), derived when the command
    /// runs: no Rust build. A Rust file with lagrangian! invocations is read too.
    #[arg(long, value_name = "FILE", conflicts_with = "model")]
    pub model_file: Option<PathBuf>,
    /// Which model of --model-file, when the file defines several.
    #[arg(long, value_name = "NAME", requires = "model_file")]
    pub model_name: Option<String>,
}

/// `equations`.
#[derive(Debug, Args)]
pub struct EquationsArgs {
    /// Which model (default 4dof).
    #[command(flatten)]
    pub model: ModelArgs,
    /// The linearized equations (Table 4 layout) instead of the nonlinear ones.
    #[arg(long)]
    pub linear: bool,
    /// LaTeX instead of plain text.
    #[arg(long)]
    pub latex: bool,
}

/// The model, case and spring selection shared by the dynamic analyses.
#[derive(Debug, Args, Clone)]
pub struct CaseArgs {
    /// Helmet case of the thesis's models: center (the default), high (top), front, side or
    /// heavy (2.95 kg).
    #[arg(long)]
    pub case: Option<String>,
    /// Which model (default 4dof).
    #[command(flatten)]
    pub model: ModelArgs,
    /// Head flexion spring beta_thetaH, N*cm/rad; a unit may be given (`15N*m/rad`). Default:
    /// the value that puts the head-bobbing mode at 5 Hz.
    #[arg(long, allow_hyphen_values = true, value_name = "N*cm/rad",
          value_parser = units::rotational_stiffness)]
    pub beta: Option<f64>,
}

/// What `derive` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EmitArg {
    /// The Rust the `lagrangian!` macro generates from the definition (pretty-printed): paste
    /// the definition into a `lagrangian! { ... }` of a crate that depends on `model` to
    /// compile it.
    Rust,
    /// Every straight-line program as text (what the compiled code and the run-time tapes
    /// evaluate).
    Listing,
    /// The model's name, sizes, declarations and operation counts.
    Summary,
}

/// `derive`.
#[derive(Debug, Args)]
pub struct DeriveArgs {
    /// The model file.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Which model of the file, when it defines several.
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
    /// What to write.
    #[arg(long, value_enum, default_value = "summary")]
    pub emit: EmitArg,
    /// Write it to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `linearize`.
#[derive(Debug, Args)]
pub struct LinearizeArgs {
    /// Model, case and spring.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Machine-readable output: one row per matrix entry with its unit.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Case and spring.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Modal damping ratio for the damped modes (default 0.19, the thesis's recommendation;
    /// a model that declares a dissipation function is damped by it unless this is given).
    #[arg(long, allow_negative_numbers = true, value_name = "RATIO")]
    pub damping: Option<f64>,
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
    /// Modal damping ratio (default 0.19; a model that declares a dissipation function is
    /// damped by it unless this is given).
    #[arg(long, allow_negative_numbers = true, value_name = "RATIO")]
    pub damping: Option<f64>,
    /// Base excitation channel: x, y or z for the thesis's models (default z); a model's own
    /// channel name otherwise (default: `[analysis] channel` of --params, else its first).
    #[arg(long, value_name = "NAME")]
    pub channel: Option<String>,
    /// The outputs whose transmissibility to report, comma-separated (default: `[analysis]
    /// outputs` of --params, else every output; the thesis's models report the head's).
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// Refused: the old name of `--channel`.
    #[command(flatten)]
    pub old_input: OldInput,
    /// Lowest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = RESPONSE_BAND_HZ.0)]
    pub from: f64,
    /// Highest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = RESPONSE_BAND_HZ.1)]
    pub to: f64,
    /// Number of frequencies.
    #[arg(long, allow_negative_numbers = true, default_value_t = 200)]
    pub points: usize,
    /// Add complex Gaussian noise of this RMS size relative to |H| to every value the files
    /// get (synthetic measured data for `fit`; the summary stays the model's).
    #[arg(long, allow_negative_numbers = true, value_name = "RATIO")]
    pub noise: Option<f64>,
    /// Seed of --noise.
    #[arg(long, default_value_t = 1988, requires = "noise")]
    pub seed: u64,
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
    /// Base excitation channel: x, y or z for the thesis's model (default x: the run starts at
    /// rest in the static equilibrium of HeadNeck4's zero-neutral-angle springs, which is
    /// nearly upright, where z barely excites flexion, through sin theta); a model's own
    /// channel name otherwise (default: `[analysis] channel` of --params, else its first).
    #[arg(long, value_name = "NAME")]
    pub channel: Option<String>,
    /// Refused: the old name of `--channel`.
    #[command(flatten)]
    pub old_input: OldInput,
    /// Sine excitation: peak base acceleration with its unit, `0.5g` or `4.9m/s^2` (a bare
    /// number is refused: it used to mean g).
    #[arg(long, allow_hyphen_values = true, value_name = "m/s^2|g",
          value_parser = units::acceleration_with_unit)]
    pub sine: Option<f64>,
    /// Sine frequency, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = 3.0)]
    pub frequency: f64,
    /// Band-limited random excitation: RMS base acceleration, m/s^2 (or `0.05g`), in the band
    /// --band-low..--band-high.
    #[arg(long, allow_negative_numbers = true, value_name = "m/s^2",
          value_parser = units::acceleration)]
    pub random: Option<f64>,
    /// Lower edge of the random band, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = 0.5)]
    pub band_low: f64,
    /// Upper edge of the random band, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = 20.0)]
    pub band_high: f64,
    /// Seed of the random excitation.
    #[arg(long, allow_negative_numbers = true, default_value_t = 1988)]
    pub seed: u64,
    /// A recorded base acceleration: CSV with a time column (s) and an acceleration column
    /// (m/s^2), e.g. `time_s,acceleration_m_s2`; or any CSV with a `time_s` column, such as
    /// `simulate --csv`'s, with --record-column naming the acceleration.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// The acceleration column of --record (m/s^2); default: the second of a two-column file,
    /// else `base_a<channel>_m_s2` (simulate's base acceleration along --channel).
    #[arg(long, value_name = "NAME", requires = "record")]
    pub record_column: Option<String>,
    /// Where a catalog model or a model file starts, at rest: its static equilibrium found
    /// from its operating point (the default), or the operating point itself (a posture that
    /// is not an equilibrium then moves on its own).
    #[arg(long, value_enum, value_name = "equilibrium|operating-point")]
    pub start: Option<StartArg>,
    /// Duration, s.
    #[arg(long, allow_negative_numbers = true, value_name = "s",
          value_parser = units::time, default_value_t = 5.0)]
    pub duration: f64,
    /// Output step, s.
    #[arg(long, allow_negative_numbers = true, value_name = "s",
          value_parser = units::time, default_value_t = 0.001)]
    pub step: f64,
    /// Machine-readable output (the time history, with the base acceleration; it feeds
    /// `spectra --record`).
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Where `simulate` starts a model that is not a thesis case model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StartArg {
    /// At rest in the static equilibrium found from the operating point.
    Equilibrium,
    /// At rest at the operating point itself.
    OperatingPoint,
}

/// The retired `--input` flag, which meant a channel in `frf` and `simulate` and a file in
/// `spectra`: accepted by the parser only to be refused with the new flag's name.
#[derive(Debug, Args, Clone, Default)]
pub struct OldInput {
    /// Refused: `--channel` (frf, simulate) or `--record` (spectra).
    #[arg(long = "input", hide = true, value_name = "OLD")]
    pub input: Option<String>,
}

/// `spectra`.
#[derive(Debug, Args)]
pub struct SpectraArgs {
    /// The record: CSV with a time column (s) and the input and output columns, uniformly
    /// sampled; `simulate --csv` writes one.
    #[arg(long, value_name = "FILE", required_unless_present = "input")]
    pub record: Option<PathBuf>,
    /// Refused: the old name of `--record`.
    #[command(flatten)]
    pub old_input: OldInput,
    /// The time column's name (s); default: `time_s` when the record has it, else the first
    /// column.
    #[arg(long, value_name = "NAME")]
    pub time_column: Option<String>,
    /// The input (excitation) column's name; default: the record's one `base_a*_m_s2` column
    /// that is not all zero (simulate's base acceleration), else the second column.
    #[arg(long, value_name = "NAME")]
    pub input_column: Option<String>,
    /// The output (response) column's name; default: `theta_h_rad` when the record has it
    /// (simulate's head flexion), else the third column.
    #[arg(long, value_name = "NAME")]
    pub output_column: Option<String>,
    /// Welch segment length (samples).
    #[arg(
        long,
        allow_negative_numbers = true,
        default_value_t = 256,
        value_name = "SAMPLES"
    )]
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
    /// Helmet case whose model is fitted (its parameters are the start and the fixed values;
    /// default center), for the thesis's models.
    #[arg(long)]
    pub case: Option<String>,
    /// Which model (default 1dof: `fit` fitted only it before the general fit).
    #[command(flatten)]
    pub model: ModelArgs,
    /// The free parameters, comma-separated: any of the model's parameters (`headneck fit
    /// --model 4dof --free help` lists them), `zeta` (modal damping ratio), `alpha` and
    /// `beta` (Rayleigh damping, 1/s and s) and `input_gain` (a real factor on the response).
    #[arg(
        long,
        value_name = "NAMES",
        value_delimiter = ',',
        default_value = "beta_theta_h,zeta"
    )]
    pub free: Vec<String>,
    /// Measured response to base acceleration: CSV with a `frequency_hz` column and a real and
    /// an imaginary column, found by name: `real,imag`, or
    /// `theta_h_re_rad_per_m_s2,theta_h_im_rad_per_m_s2` (`frf --csv`), or
    /// `h1_re_rad_per_m_s2,h1_im_rad_per_m_s2` (`spectra --csv`); or named by
    /// --real-column/--imag-column; or a magnitude column (--magnitude-column). Required, except
    /// with `--free help`.
    #[arg(long, value_name = "FILE")]
    pub data: Option<PathBuf>,
    /// The real part's column (default: found by name, see --data).
    #[arg(long, value_name = "NAME")]
    pub real_column: Option<String>,
    /// The imaginary part's column (default: found by name, see --data).
    #[arg(long, value_name = "NAME")]
    pub imag_column: Option<String>,
    /// Magnitude-only data: fit the magnitude in this column (e.g. a measured
    /// transmissibility); implies --magnitude.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["real_column", "imag_column"])]
    pub magnitude_column: Option<String>,
    /// Fit magnitudes only (|model| against |data|), ignoring the data's phase.
    #[arg(long)]
    pub magnitude: bool,
    /// A column of per-point weights (>= 0) in the data file.
    #[arg(long, value_name = "NAME", conflicts_with = "relative")]
    pub weight_column: Option<String>,
    /// Weigh each point by 1/|data|, so that every frequency counts by its relative error.
    #[arg(long)]
    pub relative: bool,
    /// What the data measure: a coordinate of the model (`theta_h`: its response, rad per
    /// m/s^2) or an output (`head.x`: the transmissibility to its acceleration).
    #[arg(long, value_name = "NAME", default_value = "theta_h")]
    pub response: String,
    /// The base excitation channel of the data: x, y or z (the 1-DOF model has x and z).
    #[arg(long, default_value = "z", value_name = "x|y|z")]
    pub channel: String,
    /// The damping form: modal (one ratio zeta in every mode), rayleigh (alpha M + beta K) or
    /// model (the model's own, none for the thesis's models). Default: rayleigh when alpha or
    /// beta is free, modal otherwise.
    #[arg(long, value_name = "modal|rayleigh|model")]
    pub damping: Option<String>,
    /// Also fit a free input gain (`input_gain`; recommended for a 1-DOF fit of data from a
    /// model with a neck).
    #[arg(long)]
    pub free_gain: bool,
    /// Only fit frequencies at or above this, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency)]
    pub band_low: Option<f64>,
    /// Only fit frequencies at or below this, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency)]
    pub band_high: Option<f64>,
    /// Start of the head flexion spring beta_theta_h, N*cm/rad (or with a unit, `38N*m/rad`).
    #[arg(long, allow_hyphen_values = true, value_name = "N*cm/rad",
          value_parser = units::rotational_stiffness, default_value_t = FIT_INITIAL_BETA_N_CM)]
    pub beta0: f64,
    /// Start of the modal damping ratio zeta.
    #[arg(long, allow_negative_numbers = true, value_name = "RATIO",
          default_value_t = THESIS_MODAL_DAMPING_RATIO)]
    pub zeta0: f64,
    /// Start of Rayleigh's alpha, 1/s.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "1/s",
        default_value_t = 1.0
    )]
    pub alpha0: f64,
    /// Start of Rayleigh's beta, s.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "s",
        default_value_t = 0.001
    )]
    pub rayleigh_beta0: f64,
    /// Start (or fixed value) of any model parameter, `NAME=VALUE` in the convention unit of
    /// its dimension (springs N*cm/rad, lengths cm, inertias kg*cm^2, masses kg); a unit may
    /// be given for lengths and springs (`len_h=4.5cm`, `beta_theta_n=20N*m/rad`). Repeatable.
    #[arg(long, value_name = "NAME=VALUE")]
    pub start: Vec<String>,
    /// The most starts of the multi-start (a grid of half, once and twice each start).
    #[arg(long, value_name = "N", default_value_t = 81)]
    pub max_starts: usize,
    /// Accept a poor fit (R^2 below 0.8, a parameter at its bound or undetermined, or poor
    /// identifiability) with exit status 0; without it a poor fit prints its result and fails.
    #[arg(long)]
    pub accept_poor: bool,
    /// Machine-readable output: the estimates with their standard errors and units, the
    /// resonance, the correlations and the condition number.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityArgs {
    /// Case and spring.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Modal damping ratio (every mode's; a constant, so its derivatives are zero).
    #[arg(long, allow_negative_numbers = true, value_name = "RATIO",
          default_value_t = THESIS_MODAL_DAMPING_RATIO)]
    pub damping: f64,
    /// Rayleigh damping instead of modal: the ratio --damping at these two frequencies,
    /// `F1,F2` in Hz (the coefficients then held fixed, so the ratios move).
    #[arg(long, value_delimiter = ',', value_name = "Hz,Hz", value_parser = units::frequency)]
    pub rayleigh: Vec<f64>,
    /// Which outputs, comma-separated: frequencies, peak, damping, equilibrium (damping
    /// needs --rayleigh; equilibrium needs --operating-point equilibrium).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "frequencies,peak"
    )]
    pub outputs: Vec<crate::commands::sensitivity::SensitivityOutput>,
    /// Also the head flexion response and the transmissibility at this frequency, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency)]
    pub at_hz: Option<f64>,
    /// Base excitation channel of the transmissibility and the response: x, y or z.
    #[arg(long, default_value = "z", value_name = "x|y|z")]
    pub channel: String,
    /// Where to linearize: the geometric posture (as modes and frf) or the static
    /// equilibrium of zero-neutral springs (total derivatives).
    #[arg(long, value_enum, default_value = "geometric")]
    pub operating_point: crate::commands::sensitivity::OperatingPointArg,
    /// Lowest frequency of the peak search, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = RESPONSE_BAND_HZ.0)]
    pub from: f64,
    /// Highest frequency of the peak search, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "Hz",
          value_parser = units::frequency, default_value_t = RESPONSE_BAND_HZ.1)]
    pub to: f64,
    /// Frequencies of the peak search's grid (every local maximum is then refined).
    #[arg(long, allow_negative_numbers = true, default_value_t = 400)]
    pub points: usize,
    /// Which transmissibility maximum is the peak: the largest, or the one nearest the head
    /// mode's natural frequency.
    #[arg(long, value_enum, default_value = "largest")]
    pub peak: crate::commands::sensitivity::PeakArg,
    /// Rows printed per output (largest first); 0 for all. Files get every row.
    #[arg(long, default_value_t = 5)]
    pub top: usize,
    /// Machine-readable output (every row).
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Which model: without one, the report of the thesis's case study; with `--model NAME`
    /// (a catalog model) or `--model-file FILE`, the report of that model at its parameters
    /// (--params) and operating point.
    #[command(flatten)]
    pub model: ModelArgs,
    /// With a model: a sweep specification (TOML, as `sweep --spec`) whose population bands
    /// the report draws.
    #[arg(long, value_name = "FILE")]
    pub sweep: Option<PathBuf>,
    /// Output directory. The report is built beside it and moved into place whole; an empty
    /// directory or an earlier report there is replaced.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also replace a non-empty directory that is not an earlier report (its files are
    /// deleted).
    #[arg(long)]
    pub force: bool,
}

/// `sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The sweep specification (TOML): model, case, quantities and their distributions,
    /// percentiles, response grid (see model/cli/examples/sweep-helmets.toml).
    #[arg(long, value_name = "FILE")]
    pub spec: PathBuf,
    /// Monte Carlo sample count (overrides `sweep.samples`; with neither, the sweep is the
    /// grid of every quantity's levels).
    #[arg(long, value_name = "N")]
    pub samples: Option<u64>,
    /// Seed of the draws (overrides `sweep.seed`; default 1988). Sample i's draws depend on
    /// the seed and i alone.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Threads (0: one per core). The results are the same bits with any number.
    #[arg(long, default_value_t = 0, value_name = "T")]
    pub threads: usize,
    /// Compute only shard K of N, numbered from 0 (`--shard $SLURM_ARRAY_TASK_ID/N` with
    /// `--array=0-(N-1)`), and write DIR/shard-K-of-N.hnsweep for `headneck merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output directory (created if missing): frequencies.csv, stability_margin.csv,
    /// response.csv, summary.json; or the shard file.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also write samples.csv: every sample's quantities, natural frequencies, stability
    /// margin and failure reason (one row per sample: large for a big Monte Carlo).
    #[arg(long)]
    pub per_sample: bool,
}

/// `merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shard files of one sweep, all N of them (`sweep --shard K/N` writes
    /// `shard-K-of-N.hnsweep`), in any order.
    #[arg(required = true, value_name = "SHARD_FILES")]
    pub shards: Vec<PathBuf>,
    /// Output directory: the files an unsharded `sweep` writes, byte for byte.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also write samples.csv, as `sweep --per-sample` does.
    #[arg(long)]
    pub per_sample: bool,
}
