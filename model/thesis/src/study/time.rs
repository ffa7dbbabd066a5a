//! Time histories of the nonlinear 4-DOF model under prescribed base motion, from rest in the
//! static equilibrium of its zero-neutral springs.

use nalgebra::SVector;

use model::analysis::simulate::{simulate, BaseMotion, SimulationOptions, Trajectory};
use model::analysis::statics::static_equilibrium;
use model::models::HeadNeck4;

use super::model::ModelKind;
use super::modes::HeadSpring;
use super::Inputs;
use crate::data::HelmetCase;
use crate::helmet_study::StudyError;

/// A nonlinear run of HeadNeck4 for one case.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistory {
    /// The case.
    pub case: HelmetCase,
    /// `beta_thetaH`, N·m/rad.
    pub beta: f64,
    /// The static equilibrium the run starts from, at rest.
    pub equilibrium: SVector<f64, 4>,
    /// The run.
    pub trajectory: Trajectory<4, 6>,
}

impl TimeHistory {
    /// Coordinate `q` (e.g. `HeadNeck4::Q_THETA_H`) minus its equilibrium value, per sample.
    pub fn deviation(&self, q: usize) -> Vec<f64> {
        let q0 = self.equilibrium[q];
        self.trajectory.q.iter().map(|v| v[q] - q0).collect()
    }

    /// The largest absolute deviation of coordinate `q` from its equilibrium value.
    pub fn peak_deviation(&self, q: usize) -> f64 {
        self.deviation(q).iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }
}

/// Simulates `case` (HeadNeck4 at `spring`) under `base` from rest in its static equilibrium.
///
/// HeadNeck4's springs have zero neutral angle, so the run starts in their equilibrium (Newton
/// from the geometric posture), where the base motion is the only input.
pub fn time_history(
    inputs: &Inputs,
    case: HelmetCase,
    spring: HeadSpring,
    base: &BaseMotion<3>,
    opts: &SimulationOptions,
) -> Result<TimeHistory, StudyError> {
    let p = inputs.case_properties(case)?;
    let a = &inputs.assumptions;
    let beta = spring.resolve(&p, ModelKind::FourDof, a)?;
    let params = p.head_neck4(beta, a);
    let equilibrium = static_equilibrium::<HeadNeck4, 4, 3, 6>(&params, p.operating_point())
        .map_err(|e| StudyError::Statics(e.into()))?
        .q;
    let trajectory =
        simulate::<HeadNeck4, 4, 3, 6>(&params, equilibrium, SVector::zeros(), base, opts)
            .map_err(StudyError::Simulation)?;
    Ok(TimeHistory {
        case,
        beta,
        equilibrium,
        trajectory,
    })
}
