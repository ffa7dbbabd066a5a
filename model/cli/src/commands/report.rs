//! `headneck report`: the full report written to a directory (see [`crate::report`]).

use thesis::study::Inputs;

use crate::args::ReportArgs;
use crate::CliError;

/// Runs `report`.
pub fn run(a: &ReportArgs, inp: &Inputs, quiet: bool) -> Result<String, CliError> {
    crate::report::write_report(&a.out, inp, quiet, a.force)
}
