//! `headneck modes`: stability, natural frequencies and damped modes of a case, or of any
//! model at its operating point.

use model::study::{modes, ModesReport};
use thesis::study::{case_modes, CaseModes, Inputs, ModelKind, THESIS_MODAL_DAMPING_RATIO};
use thesis::units::n_m_to_n_cm;

use super::generic;
use super::{case_of, damping_ratio, spring_of};
use crate::args::ModesArgs;
use crate::output::emit;
use crate::selection::{refuse_case_flags, select, Selected};
use crate::table::{num, Table};
use crate::units::{quantity, readable, Dimension::RotationalStiffness};
use crate::{CliError, Run};

/// Runs `modes`.
pub fn run(a: &ModesArgs, inp: &Inputs, run: &Run) -> Result<String, CliError> {
    match select(&a.case.model, ModelKind::FourDof)? {
        Selected::Thesis(kind) => thesis_modes(a, inp, kind),
        Selected::Generic(g) => {
            let m = g.model();
            refuse_case_flags(&g.label(), a.case.case.as_deref(), a.case.beta)?;
            let params = generic::parameters(m, run)?;
            let setup = generic::setup(m, &params)?;
            let damping = generic::damping(m, a.damping)?;
            let report = modes(&setup, damping).map_err(CliError::from_source)?;
            let head = format!(
                "{}damping: {}\n",
                generic::header(&setup, &g.label(), &params),
                generic::describe_damping(damping)
            );
            if let Some(u) = report.stability.unstable.first() {
                return Err(CliError::msg(format!(
                    "{head}the operating point is unstable: mode {} has omega^2 = {} 1/s^2 \
                     (dominated by {})",
                    u.mode,
                    readable(u.eigenvalue),
                    u.dominant,
                )));
            }
            Ok(format!(
                "{head}{}",
                emit(&generic_table(&report, &setup), &a.out)?
            ))
        }
    }
}

fn thesis_modes(a: &ModesArgs, inp: &Inputs, kind: ModelKind) -> Result<String, CliError> {
    let damping = damping_ratio(a.damping.unwrap_or(THESIS_MODAL_DAMPING_RATIO))?;
    let case = case_of(&a.case.case)?;
    let m = case_modes(inp, case, kind, spring_of(&a.case)?, damping)?;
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

/// One row per mode of any model: natural and damped frequency, damping ratio, and the
/// coordinate with the largest component of its mass-normalised shape.
fn generic_table(r: &ModesReport, setup: &model::study::Setup) -> Table {
    let names = setup.coordinate_names();
    let mut t = Table::new(&[
        "mode",
        "natural_hz",
        "damped_hz",
        "damping_ratio",
        "dominant_coordinate",
    ]);
    let modes = &r.stability.modes;
    for (i, f) in modes.frequencies_hz.iter().enumerate() {
        let d = r.damped.get(i);
        let dominant = names
            .get(modes.shapes.column(i).iamax())
            .copied()
            .unwrap_or("-");
        t.push(vec![
            i.to_string(),
            num(*f, 4),
            d.map_or("-".into(), |d| num(d.damped_hz, 4)),
            d.map_or("-".into(), |d| num(d.ratio, 4)),
            dominant.to_string(),
        ]);
    }
    t
}
