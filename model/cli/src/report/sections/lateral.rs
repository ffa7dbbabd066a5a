//! The lateral section: the 6-DOF model under base y acceleration.

use model::models::HeadNeck6;
use thesis::data::HelmetCase;
use thesis::study::{
    case_response, tuned_case, Axis, HeadSpring, Inputs, ModelKind, HEAD_BOBBING_FREQUENCY_HZ,
    THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_m_to_n_cm;

use super::frequency_list;
use crate::report::charts::{chart, helmet_style, helmet_styles_text, series};
use crate::report::page::{Columns, Page};
use crate::table::{num, Table};
use crate::CliError;

const LATERAL: &str = include_str!("../templates/lateral.html");

/// "Lateral excitation": the 6-DOF modes of every helmet tuned for head bobbing, and its lateral
/// bending and head transmissibility under base y acceleration (the side helmet couples them).
pub(super) fn write(page: &mut Page, inp: &Inputs, grid: &[f64]) -> Result<(), CliError> {
    page.text(LATERAL);
    let mut t = Table::new(&[
        "case",
        "beta_5hz_n_cm_per_rad",
        "psi_h0_deg",
        "mode_frequencies_hz",
    ]);
    let (mut bending, mut trans) = (Vec::new(), Vec::new());
    let mut leans = Vec::new();
    for c in HelmetCase::ALL {
        let tuned = tuned_case(inp, c, ModelKind::SixDof, HEAD_BOBBING_FREQUENCY_HZ)?;
        let spring = HeadSpring::Given(tuned.at_target.beta);
        let ratio = THESIS_MODAL_DAMPING_RATIO;
        let r = case_response(inp, c, ModelKind::SixDof, spring, ratio, Axis::Y, grid)?;
        let lean_deg = tuned.at_target.q0[HeadNeck6::Q_PSI_H].to_degrees();
        // Rounded to the table's 2 decimals; a -0.00 would read as a lean.
        let lean_deg = if lean_deg.abs() < 0.005 {
            0.0
        } else {
            lean_deg
        };
        leans.push((c, lean_deg));
        t.push(vec![
            c.name().into(),
            num(n_m_to_n_cm(tuned.at_target.beta), 1),
            num(lean_deg, 2),
            frequency_list(&tuned.at_target.frequencies_hz),
        ]);
        let psi = r.coordinates[HeadNeck6::Q_PSI_H]
            .iter()
            .map(|v| v.norm())
            .collect();
        // The legend names the helmet only; the axis says what is drawn.
        bending.push(series(
            c.name(),
            r.frequency_hz.clone(),
            psi,
            helmet_style(c),
        ));
        let tr = r.head_transmissibility.iter().map(|v| v.norm()).collect();
        trans.push(series(
            c.name(),
            r.frequency_hz.clone(),
            tr,
            helmet_style(c),
        ));
    }
    let leaning: Vec<String> = leans
        .iter()
        .filter(|(_, d)| *d != 0.0)
        .map(|(c, d)| format!("the {} helmet by {} deg", c.name(), num(*d, 2)))
        .collect();
    let lean_text = if leaning.is_empty() {
        "no helmet leans the head sideways at rest".to_string()
    } else {
        format!("at rest the head leans sideways with {} (psi_H0, negative to the left), which couples lateral and sagittal motion; every other helmet leaves it upright", leaning.join(", "))
    };
    page.finding(format!(
        "Lateral excitation (6-DOF, lateral_modes.csv): {lean_text}."
    ));
    page.table(
        "lateral_modes.csv",
        "6-DOF natural frequencies of every helmet (beta for 5 Hz head bobbing)",
        &t,
    )?;
    let pct = (THESIS_MODAL_DAMPING_RATIO * 100.0).round();
    let styles = format!(
        "One line style per helmet ({}); where curves coincide the helmets respond alike.",
        helmet_styles_text()
    );
    page.chart(
        "lateral_frf.svg",
        &format!("lateral bending response to base y acceleration, all helmets (6-DOF, {pct}% modal damping)"),
        &chart("Lateral excitation: head lateral bending |psi_H / y''|", "frequency (Hz)", "|psi_H / y''| (rad per m/s^2, log scale)", bending, true),
        Columns::new("frequency_hz", "psi_h_mag_rad_per_m_s2"),
        &styles,
    )?;
    page.chart(
        "lateral_transmissibility.svg",
        &format!("head CG y acceleration per base y acceleration, all helmets (6-DOF, {pct}% modal damping)"),
        &chart("Lateral head transmissibility |a_head,y / a_base,y|", "frequency (Hz)", "|a_head,y / a_base,y|", trans, false),
        Columns::new("frequency_hz", "transmissibility"),
        &styles,
    )
}
