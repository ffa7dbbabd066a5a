//! `headneck report --out DIR`: the case study as files - CSV tables, SVG plots in the style of
//! the thesis's Figures 3 and 4 (each with the CSV of its curves beside it), time histories,
//! the ONEEQ comparison - and a self-contained `index.html` (every plot embedded inline,
//! viewable offline) that links them all.
//!
//! The page opens with a summary of findings (each computed by the section that shows it),
//! the report's provenance (tool version, command line, parameter file) and the assumptions
//! in force; every table is followed by the meaning of its columns ([`columns`]).
//!
//! The numbers come from `thesis::study`; `sections` formats them, one function per section
//! of the page, with the page's HTML text in `templates/` ([`page`]).

mod charts;
pub mod columns;
pub mod page;
mod provenance;
mod sections;
pub mod staging;

use std::path::Path;

use thesis::study::Inputs;

use crate::output::progress;
use crate::{write, CliError};
use page::Page;
pub use provenance::Provenance;
use staging::Staging;

/// Writes the report and returns a summary for the terminal. The report is built in a
/// staging directory and moved into `out` whole ([`staging`]); `force` replaces a non-empty
/// `out` that is not an earlier report. `provenance` is what the page says made it.
pub fn write_report(
    out: &Path,
    inp: &Inputs,
    provenance: &Provenance,
    quiet: bool,
    force: bool,
) -> Result<String, CliError> {
    provenance.check(inp)?;
    let staging = Staging::new(out, force)?;
    let dir = staging.dir().to_path_buf();
    let pb = progress(quiet, Some(sections::STEPS), "report");
    let mut page = Page::new(dir.clone());
    sections::write_all(&mut page, inp, &|| pb.inc(1))?;
    pb.finish_and_clear();
    let provenance_html = provenance.html();
    let assumptions = provenance::assumptions_html(inp);
    let values = [
        ("provenance", provenance_html.as_str()),
        ("assumptions", assumptions.as_str()),
    ];
    write(&dir.join("index.html"), &page.index(&values))?;
    let files = page.file_count();
    staging.commit()?;
    Ok(format!(
        "report written to {} ({files} files and index.html)\n",
        out.display()
    ))
}
