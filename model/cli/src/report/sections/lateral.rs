//! The lateral section: the 6-DOF model under base y acceleration.

use model::models::HeadNeck6;
use thesis::data::HelmetCase;
use thesis::study::{
    case_response, tuned_case, Axis, HeadSpring, Inputs, ModelKind, HEAD_BOBBING_FREQUENCY_HZ,
    THESIS_MODAL_DAMPING_RATIO,
};
use thesis::units::n_m_to_n_cm;

use super::frequency_list;
use crate::plot::Style;
use crate::report::charts::{chart, series};
use crate::report::page::Page;
use crate::table::{num, Table};
use crate::CliError;

const LATERAL: &str = include_str!("../templates/lateral.html");

/// The side-loaded helmet is drawn solid among dashed others.
fn lateral_style(c: HelmetCase) -> Style {
    if c == HelmetCase::Side {
        Style::Solid
    } else {
        Style::Dashed
    }
}

/// "Lateral excitation": the 6-DOF modes of every helmet tuned for head bobbing, and its lateral
/// bending and head transmissibility under base y acceleration (the side helmet couples them).
pub(super) fn write(page: &mut Page, inp: &Inputs, grid: &[f64]) -> Result<(), CliError> {
    page.text(LATERAL);
    let mut t = Table::new(&["case", "beta_5Hz_N_cm", "psi_H0_deg", "mode_frequencies_hz"]);
    let (mut bending, mut trans) = (Vec::new(), Vec::new());
    for c in HelmetCase::ALL {
        let tuned = tuned_case(inp, c, ModelKind::SixDof, HEAD_BOBBING_FREQUENCY_HZ)?;
        let spring = HeadSpring::Given(tuned.at_target.beta);
        let ratio = THESIS_MODAL_DAMPING_RATIO;
        let r = case_response(inp, c, ModelKind::SixDof, spring, ratio, Axis::Y, grid)?;
        t.push(vec![
            c.name().into(),
            num(n_m_to_n_cm(tuned.at_target.beta), 1),
            num(tuned.at_target.q0[HeadNeck6::Q_PSI_H].to_degrees(), 2),
            frequency_list(&tuned.at_target.frequencies_hz),
        ]);
        let psi = r.coordinates[HeadNeck6::Q_PSI_H]
            .iter()
            .map(|v| v.norm())
            .collect();
        let label = format!("{} helmet: |psi_H / y''|", c.name());
        bending.push(series(
            &label,
            r.frequency_hz.clone(),
            psi,
            lateral_style(c),
        ));
        let tr = r.head_transmissibility.iter().map(|v| v.norm()).collect();
        let label = format!("{} helmet", c.name());
        trans.push(series(&label, r.frequency_hz.clone(), tr, lateral_style(c)));
    }
    page.table(
        "lateral_modes.csv",
        "6-DOF natural frequencies of every helmet (beta for 5 Hz head bobbing)",
        &t,
    )?;
    page.chart(
        "lateral_frf.svg",
        "lateral bending response to base y acceleration, all helmets, the side-loaded one solid (6-DOF, 19% damping)",
        &chart("Lateral excitation: head lateral bending", "frequency (Hz)", "|psi_H / y''| (rad per m/s^2, log scale)", bending, true),
    )?;
    page.chart(
        "lateral_transmissibility.svg",
        "head CG y acceleration per base y acceleration, all helmets, the side-loaded one solid (6-DOF)",
        &chart("Lateral head transmissibility", "frequency (Hz)", "|a_head,y / a_base,y|", trans, false),
    )
}
