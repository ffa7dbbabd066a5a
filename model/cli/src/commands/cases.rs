//! `headneck cases`: the combined head/helmet properties of every case (Tables 5 and 6).

use thesis::data::HelmetCase;
use thesis::study::Inputs;
use thesis::units::{kg_m2_to_kg_cm2, m_to_cm};

use crate::table::{num, Table};
use crate::CliError;

/// The combined-properties table of every case.
pub fn table(inp: &Inputs) -> Result<Table, CliError> {
    let mut t = Table::new(&[
        "case",
        "mass_kg",
        "cg_x_cm",
        "cg_y_cm",
        "cg_z_cm",
        "l_h_cm",
        "theta_h0_deg",
        "phi_h0_deg",
        "iyy_cg_kg_cm2",
        "iyy_p_kg_cm2",
    ]);
    for c in HelmetCase::ALL {
        let p = inp.case_properties(c)?;
        let cg = p.head_helmet.cg * 100.0;
        t.push(vec![
            c.name().into(),
            num(p.head_helmet.mass, 3),
            num(cg.x, 3),
            num(cg.y, 3),
            num(cg.z, 3),
            num(m_to_cm(p.len_h), 3),
            num(p.theta_h0.to_degrees(), 2),
            num(p.phi_h0.to_degrees(), 2),
            num(kg_m2_to_kg_cm2(p.head_helmet.inertia_cg[(1, 1)]), 1),
            num(kg_m2_to_kg_cm2(p.inertia_at_pivot[(1, 1)]), 1),
        ]);
    }
    Ok(t)
}
