//! A nonlinear time history of any model: from rest at its static equilibrium, under
//! prescribed base motion.

use super::StudyError;
use crate::analysis::simulate::{simulate_dyn, DynBaseMotion, DynTrajectory, SimulationOptions};
use crate::analysis::stability::stability_dyn;
use crate::analysis::statics::static_equilibrium_dyn;
use crate::dynamic::DynModel;

/// A simulated run and where it started.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistory {
    /// Where the run starts, at rest (the static equilibrium, unless started elsewhere).
    pub equilibrium: Vec<f64>,
    /// The trajectory.
    pub trajectory: DynTrajectory,
}

impl TimeHistory {
    /// The largest `|q_i(t) - q_i,eq|` over the run.
    pub fn peak_deviation(&self, i: usize) -> f64 {
        let eq = self.equilibrium.get(i).copied().unwrap_or(f64::NAN);
        self.trajectory
            .q
            .iter()
            .map(|q| (q[i] - eq).abs())
            .fold(0.0, f64::max)
    }
}

/// Where a run starts, at rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The static equilibrium found from the given coordinates (Newton's method,
    /// [`static_equilibrium_dyn`]); an unstable one is [`StudyError::Unstable`]: the run would
    /// show the posture falling away, whatever the base does.
    Equilibrium,
    /// The given coordinates themselves (a posture that is not an equilibrium moves on its
    /// own).
    Given,
}

/// Simulates `model` with `parameters` from rest at `from` (or at the static equilibrium
/// found from it, see [`Start`]) under `base`.
pub fn time_history(
    model: &dyn DynModel,
    parameters: &[f64],
    from: &[f64],
    start: Start,
    base: &DynBaseMotion,
    options: &SimulationOptions,
) -> Result<TimeHistory, StudyError> {
    let equilibrium = match start {
        Start::Given => from.to_vec(),
        Start::Equilibrium => {
            let q = static_equilibrium_dyn(model, parameters, from)
                .map_err(StudyError::Equilibrium)?
                .q
                .as_slice()
                .to_vec();
            let lin = model.linearize(parameters, &q)?;
            stability_dyn(&lin.m0, &lin.k0, &model.coordinate_names())?
                .require()
                .map_err(StudyError::Unstable)?;
            q
        }
    };
    let rest = vec![0.0; model.dof()];
    let trajectory = simulate_dyn(model, parameters, &equilibrium, &rest, base, options)
        .map_err(StudyError::Simulation)?;
    Ok(TimeHistory {
        equilibrium,
        trajectory,
    })
}
