//! `headneck modes`: stability, natural frequencies and damped modes of a case.

use thesis::study::{case_modes, CaseModes, Inputs};
use thesis::units::n_m_to_n_cm;

use super::{case_named, damping_ratio, spring_of};
use crate::args::ModesArgs;
use crate::output::emit;
use crate::table::{num, Table};
use crate::units::{quantity, readable, Dimension::RotationalStiffness};
use crate::CliError;

/// Runs `modes`.
pub fn run(a: &ModesArgs, inp: &Inputs) -> Result<String, CliError> {
    let damping = damping_ratio(a.damping)?;
    let case = case_named(&a.case.case)?;
    let m = case_modes(inp, case, a.case.model.0, spring_of(&a.case)?, damping)?;
    let threshold = quantity(n_m_to_n_cm(m.threshold), RotationalStiffness);
    let head = format!(
        "case {}, {} model, beta_thetaH = {} (stable for beta > {threshold})\n",
        case.name(),
        m.model.name(),
        quantity(n_m_to_n_cm(m.beta), RotationalStiffness),
    );
    if let Some(u) = m.point.unstable.first() {
        return Err(CliError::msg(format!(
            "{head}the operating point is unstable: mode {} has omega^2 = {} 1/s^2 (dominated by \
             {}); raise --beta above {threshold}",
            u.mode,
            readable(u.eigenvalue),
            u.dominant,
        )));
    }
    Ok(format!("{head}{}", emit(&table(&m), &a.out)?))
}

/// One row per mode: natural and damped frequency, damping ratio, whether it is head bobbing.
fn table(m: &CaseModes) -> Table {
    let mut t = Table::new(&[
        "mode",
        "natural_hz",
        "damped_hz",
        "damping_ratio",
        "head_bobbing",
    ]);
    for (i, f) in m.point.frequencies_hz.iter().enumerate() {
        let d = m.damped.get(i);
        let bobbing = m.point.bobbing.map(|b| b.0) == Some(i);
        t.push(vec![
            i.to_string(),
            num(*f, 4),
            d.map_or("-".into(), |d| num(d.damped_hz, 4)),
            d.map_or("-".into(), |d| num(d.ratio, 4)),
            if bobbing { "yes".into() } else { "".into() },
        ]);
    }
    t
}
