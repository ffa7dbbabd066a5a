//! `headneck report --out DIR`: the case study as files - CSV tables, SVG plots in the style of
//! the thesis's Figures 3 and 4, time histories, the ONEEQ comparison - and a self-contained
//! `index.html` (every plot embedded inline, viewable offline) that links them all.
//!
//! The numbers come from `thesis::study`; `sections` formats them, one function per section
//! of the page, with the page's HTML text in `templates/` ([`page`]).

mod charts;
pub mod page;
mod sections;
pub mod staging;

use std::path::Path;

use thesis::study::Inputs;

use crate::output::progress;
use crate::{write, CliError};
use page::Page;
use staging::Staging;

/// Writes the report and returns a summary for the terminal. The report is built in a
/// staging directory and moved into `out` whole ([`staging`]); `force` replaces a non-empty
/// `out` that is not an earlier report.
pub fn write_report(
    out: &Path,
    inp: &Inputs,
    quiet: bool,
    force: bool,
) -> Result<String, CliError> {
    let staging = Staging::new(out, force)?;
    let dir = staging.dir().to_path_buf();
    let pb = progress(quiet, Some(sections::STEPS), "report");
    let mut page = Page::new(dir.clone());
    sections::write_all(&mut page, inp, &|| pb.inc(1))?;
    pb.finish_and_clear();
    let assumptions = assumptions(inp);
    let values: Vec<(&str, &str)> = assumptions.iter().map(|(k, v)| (*k, v.as_str())).collect();
    write(&dir.join("index.html"), &page.index(&values))?;
    let files = page.file_count();
    staging.commit()?;
    Ok(format!(
        "report written to {} ({files} files and index.html)\n",
        out.display()
    ))
}

/// The page's statement of the assumptions, as (placeholder, value) pairs.
fn assumptions(inp: &Inputs) -> Vec<(&'static str, String)> {
    let a = &inp.assumptions;
    vec![
        ("ear_x", format!("{:.1}", a.ear_canal_cm[0])),
        ("ear_y", format!("{:.1}", a.ear_canal_cm[1])),
        ("ear_z", format!("{:.1}", a.ear_canal_cm[2])),
        ("neck_inertia", a.neck_inertia.to_string()),
        ("beta_theta_n", a.beta_theta_n.to_string()),
        ("beta_phi_n", a.beta_phi_n.to_string()),
        ("beta_phi_h", a.beta_phi_h.to_string()),
        ("gravity", a.gravity.to_string()),
    ]
}
