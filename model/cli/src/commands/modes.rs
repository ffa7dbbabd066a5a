//! `headneck modes`: stability, natural frequencies and damped modes of a case.

use thesis::study::{case_modes, CaseModes, Inputs};
use thesis::units::n_m_to_n_cm;

use super::{case_named, damping_ratio, spring_of};
use crate::args::ModesArgs;
use crate::output::emit;
use crate::table::{num, Table};
use crate::CliError;

/// Runs `modes`.
pub fn run(a: &ModesArgs, inp: &Inputs) -> Result<String, CliError> {
    let damping = damping_ratio(a.damping)?;
    let case = case_named(&a.case.case)?;
    let m = case_modes(inp, case, a.case.model.0, spring_of(&a.case)?, damping)?;
    let head = format!(
        "case {}, {:?} model, beta_thetaH = {:.2} N cm/rad (stable for beta > {:.2} N cm/rad)\n",
        case.name(),
        m.model,
        n_m_to_n_cm(m.beta),
        n_m_to_n_cm(m.threshold)
    );
    if let Some(u) = m.point.unstable.first() {
        return Err(CliError::msg(format!(
            "{head}the operating point is unstable: mode {} has omega^2 = {:.4e} 1/s^2 (dominated by {}); \
             raise --beta above {:.2} N cm/rad",
            u.mode,
            u.eigenvalue,
            u.dominant,
            n_m_to_n_cm(m.threshold)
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
