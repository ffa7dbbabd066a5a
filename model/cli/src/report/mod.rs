//! `headneck report --out DIR`: the case study as files - CSV tables, SVG plots in the style of
//! the thesis's Figures 3 and 4, time histories, the ONEEQ comparison - and a self-contained
//! `index.html` (every plot embedded inline, viewable offline) that links them all.
//!
//! The numbers come from `thesis::study`; `sections` formats them, one function per section
//! of the page, with the page's HTML text in `templates/` ([`page`]).

mod charts;
pub mod page;
mod sections;

use std::path::Path;

use thesis::study::Inputs;

use crate::output::progress;
use crate::{write, CliError};
use page::Page;

/// Writes the report and returns a summary for the terminal.
pub fn write_report(out: &Path, inp: &Inputs, quiet: bool) -> Result<String, CliError> {
    std::fs::create_dir_all(out).map_err(|e| {
        CliError::context(
            format!("cannot create the output directory `{}`", out.display()),
            e,
        )
    })?;
    // Fail early, before any work, if the directory is not writable.
    write(&out.join(".write-test"), "")?;
    let _ = std::fs::remove_file(out.join(".write-test"));
    let pb = progress(quiet, Some(sections::STEPS), "report");
    let mut page = Page::new(out.to_path_buf());
    sections::write_all(&mut page, inp, &|| pb.inc(1))?;
    pb.finish_and_clear();
    let assumptions = assumptions(inp);
    let values: Vec<(&str, &str)> = assumptions.iter().map(|(k, v)| (*k, v.as_str())).collect();
    write(&out.join("index.html"), &page.index(&values))?;
    Ok(format!(
        "report written to {} ({} files and index.html)\n",
        out.display(),
        page.file_count()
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
