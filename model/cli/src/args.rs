//! The command line's arguments: what each subcommand accepts, with the thesis's defaults.

use std::path::PathBuf;

use clap::builder::PossibleValue;
use clap::{Args, Parser, Subcommand, ValueEnum};

use thesis::study::{
    ModelKind, FIT_INITIAL_BETA_N_CM, RESPONSE_BAND_HZ, THESIS_MODAL_DAMPING_RATIO,
};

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

/// Which model: a [`ModelKind`] as `--model` spells it; the values are [`ModelKind::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelArg(pub ModelKind);

/// [`ModelKind::ALL`] as command-line values (a `const` loop: `array::map` is not `const`).
const MODEL_ARGS: [ModelArg; ModelKind::ALL.len()] = {
    let mut values = [ModelArg(ModelKind::ALL[0]); ModelKind::ALL.len()];
    let mut i = 0;
    while i < values.len() {
        values[i] = ModelArg(ModelKind::ALL[i]);
        i += 1;
    }
    values
};

impl ValueEnum for ModelArg {
    fn value_variants<'a>() -> &'a [Self] {
        &MODEL_ARGS
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()).help(self.0.describe()))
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
    #[arg(long, allow_negative_numbers = true, default_value_t = THESIS_MODAL_DAMPING_RATIO)]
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
    #[arg(long, allow_negative_numbers = true, default_value_t = THESIS_MODAL_DAMPING_RATIO)]
    pub damping: f64,
    /// Base excitation channel: x, y or z.
    #[arg(long, default_value = "z")]
    pub input: String,
    /// Lowest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = RESPONSE_BAND_HZ.0)]
    pub from: f64,
    /// Highest frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = RESPONSE_BAND_HZ.1)]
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
    #[arg(long, allow_negative_numbers = true, default_value_t = FIT_INITIAL_BETA_N_CM)]
    pub beta0: f64,
    /// Initial damping guess.
    #[arg(long, allow_negative_numbers = true, default_value_t = THESIS_MODAL_DAMPING_RATIO)]
    pub zeta0: f64,
    /// Accept a poor fit (R^2 below 0.8, or a parameter at its bound) with exit status 0;
    /// without it a poor fit prints its result and fails.
    #[arg(long)]
    pub accept_poor: bool,
    /// Machine-readable output: the estimates with their standard errors and units.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// `report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output directory. The report is built beside it and moved into place whole; an empty
    /// directory or an earlier report there is replaced.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also replace a non-empty directory that is not an earlier report (its files are
    /// deleted).
    #[arg(long)]
    pub force: bool,
}
