//! The report's sections, in page order, one function each (one file per group of sections):
//! ask `thesis::study` for the results, then add the section's text, tables and charts to the
//! page.

mod lateral;
mod oneeq;
mod sagittal;
mod time_histories;

use model::analysis::frf::linear_grid;
use thesis::data::HelmetCase;
use thesis::study::{Inputs, RESPONSE_BAND_HZ};

use super::page::Page;
use crate::commands;
use crate::table::num;
use crate::CliError;

const PROPERTIES: &str = include_str!("../templates/properties.html");
const STATICS: &str = include_str!("../templates/statics.html");

/// Progress steps of [`write_all`]: one per helmet and one per other section.
pub const STEPS: u64 = 7 + HelmetCase::ALL.len() as u64;

/// Frequencies of the report's responses: 0.1 Hz steps over the response band.
const GRID_POINTS: usize = 246;

/// Every section, in order; `tick` advances the progress bar.
pub fn write_all(page: &mut Page, inp: &Inputs, tick: &dyn Fn()) -> Result<(), CliError> {
    properties(page, inp)?;
    tick();
    statics(page, inp)?;
    tick();
    let grid = linear_grid(RESPONSE_BAND_HZ.0, RESPONSE_BAND_HZ.1, GRID_POINTS);
    let cases = sagittal::frequency_responses(page, inp, &grid, tick)?;
    sagittal::modes(page, &cases)?;
    sagittal::transmissibility(page, &cases)?;
    tick();
    lateral::write(page, inp, &grid)?;
    tick();
    time_histories::write(page, inp, tick)?;
    oneeq::write(page, inp)?;
    tick();
    Ok(())
}

/// "Head and helmet properties": the `cases` table.
fn properties(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
    page.text(PROPERTIES);
    let what = "combined head/helmet properties of each case";
    page.table("cases.csv", what, &commands::cases::table(inp)?)
}

/// "Statics: Table 7": the `statics` table.
fn statics(page: &mut Page, inp: &Inputs) -> Result<(), CliError> {
    page.text(STATICS);
    let what = "Table 7 next to the computed static spring constants";
    page.table("statics.csv", what, &commands::statics::table(inp)?)
}

/// Natural frequencies, space-separated, in Hz to 3 decimals.
fn frequency_list(f: &[f64]) -> String {
    f.iter().map(|f| num(*f, 3)).collect::<Vec<_>>().join(" ")
}
