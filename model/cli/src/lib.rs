//! The `headneck` command line: every analysis of the case study as a subcommand, on the
//! built-in thesis cases or a TOML parameter file, with readable tables on the terminal and
//! CSV/JSON files on request. `src/main.rs` only calls [`main_with_args`].
//!
//! Layers point down: [`args`] defines the arguments, [`commands`] has one file per subcommand
//! that asks `thesis::study` for typed results and formats them, [`report`] and [`plot`] format
//! the same results as HTML and SVG, and [`config`] turns a parameter file into the study's
//! [`Inputs`].

#![warn(missing_docs)]

pub mod args;
pub mod commands;
pub mod config;
mod error;
pub mod model_params;
pub mod output;
pub mod plot;
pub mod report;
pub mod selection;
pub mod table;
pub mod units;

use std::ffi::OsString;

use clap::Parser;
use thesis::study::Inputs;

pub use args::{Cli, Command};
pub use error::CliError;
pub use output::write;

/// Parses arguments and runs; returns the process exit code (0 success, 1 failure, 2 usage).
pub fn main_with_args<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(c) => c,
        Err(e) => {
            // `--help` and `--version` are "errors" that print to stdout; their output must
            // reach it like any other.
            let code = e.exit_code();
            let printed = if e.use_stderr() {
                e.print()
            } else {
                write_stdout(&e.render().to_string())
            };
            return match printed {
                Ok(()) => code,
                Err(e) => stdout_failure(&e),
            };
        }
    };
    let command_line: Vec<String> = args
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    match run(&cli, &command_line) {
        Ok(text) => match write_stdout(&text) {
            Ok(()) => 0,
            Err(e) => stdout_failure(&e),
        },
        Err(e) if e.is_rendered() => {
            eprintln!("{e}");
            1
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// Exit status of a process whose standard output was closed by its reader: 128 + SIGPIPE,
/// what a shell reports for a program the signal ended (Rust ignores SIGPIPE, so the write
/// returns `BrokenPipe` instead).
pub const EXIT_BROKEN_PIPE: i32 = 141;

/// Writes `text` to standard output (locked, flushed), returning any failure.
fn write_stdout(text: &str) -> std::io::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()
}

/// What a failed write to standard output ends with: a closed pipe (`headneck ... | head`)
/// quietly with [`EXIT_BROKEN_PIPE`]; anything else (a full disk) with a message and status 1.
fn stdout_failure(e: &std::io::Error) -> i32 {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        EXIT_BROKEN_PIPE
    } else {
        eprintln!("error: cannot write to standard output: {e}");
        1
    }
}

/// The inputs of a run: the parameter file applied to the thesis's data, or the data as is.
pub fn inputs(cli: &Cli) -> Result<Inputs, CliError> {
    match &cli.params {
        None => Ok(Inputs::default()),
        Some(p) => config::parse(&output::read(p, "parameter file")?)
            .map_err(|e| CliError::context(p.display(), e)),
    }
}

/// What every command of a run may need beside its own arguments: the parameter file, and
/// whether to stay quiet.
#[derive(Debug, Clone, Copy)]
pub struct Run<'a> {
    /// `--params`, if given.
    pub params: Option<&'a std::path::Path>,
    /// `--quiet`.
    pub quiet: bool,
}

impl Run<'_> {
    /// The parameter file's path and text, if one was given.
    pub fn params_text(&self) -> Result<Option<(&std::path::Path, String)>, CliError> {
        match self.params {
            None => Ok(None),
            Some(p) => Ok(Some((p, output::read(p, "parameter file")?))),
        }
    }
}

/// Whether the command analyses a model other than a thesis case model, whose parameter file
/// is a model's (`[parameters]`, ...) rather than the thesis's.
fn generic_model(command: &Command) -> bool {
    use selection::is_generic;
    match command {
        Command::Equations(a) => is_generic(&a.model),
        Command::Linearize(a) => is_generic(&a.case.model),
        Command::Modes(a) => is_generic(&a.case.model),
        Command::Frf(a) => is_generic(&a.case.model),
        Command::Simulate(a) => is_generic(&a.case.model),
        Command::Sensitivity(a) => is_generic(&a.case.model),
        Command::Fit(a) => is_generic(&a.model),
        Command::Report(a) => is_generic(&a.model),
        _ => false,
    }
}

/// Runs a parsed command and returns what it prints; `command_line` (the arguments it was
/// parsed from, the program first) is what a report records as having made it.
pub fn run(cli: &Cli, command_line: &[String]) -> Result<String, CliError> {
    use output::emit;
    let run = Run {
        params: cli.params.as_deref(),
        quiet: cli.quiet,
    };
    // A thesis run reads the parameter file before anything else, as it always did; a
    // model's parameter file is read against the model, once it is known.
    let inp = if generic_model(&cli.command) {
        Inputs::default()
    } else {
        inputs(cli)?
    };
    match &cli.command {
        Command::Equations(a) => commands::equations::run(a),
        Command::Linearize(a) => commands::linearize::run(a, &inp, &run),
        Command::Derive(a) => commands::derive::run(a),
        Command::Cases(out) => emit(&commands::cases::table(&inp)?, out),
        Command::Statics(out) => emit(&commands::statics::table(&inp)?, out),
        Command::Modes(a) => commands::modes::run(a, &inp, &run),
        Command::Frf(a) => commands::frf::run(a, &inp, &run),
        Command::Simulate(a) => commands::simulate::run(a, &inp, &run),
        Command::Spectra(a) => commands::spectra::run(a),
        Command::Oneeq(a) => commands::oneeq::run(a, &inp),
        Command::Fit(a) => commands::fit::run(a, &inp),
        Command::Sensitivity(a) => commands::sensitivity::run(a, &inp),
        Command::Report(a) => {
            let provenance = report::Provenance::new(command_line.to_vec(), cli.params.as_deref())?;
            commands::report::run(a, &inp, &provenance, cli.quiet)
        }
        Command::Sweep(a) => {
            let file = match &cli.params {
                Some(p) => Some(output::read(p, "parameter file")?),
                None => None,
            };
            commands::sweep::run(a, &inp, file.as_deref())
        }
        Command::Merge(a) => commands::merge::run(a),
    }
}
