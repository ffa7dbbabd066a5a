//! `headneck report`: the full report written to a directory (see [`crate::report`]).

use thesis::study::Inputs;

use crate::args::ReportArgs;
use crate::report::Provenance;
use crate::CliError;

/// Runs `report`; `provenance` is what the page records as having made it.
pub fn run(
    a: &ReportArgs,
    inp: &Inputs,
    provenance: &Provenance,
    quiet: bool,
) -> Result<String, CliError> {
    crate::report::write_report(&a.out, inp, provenance, quiet, a.force)
}
