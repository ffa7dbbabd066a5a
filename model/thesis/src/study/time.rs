//! Time histories of the nonlinear 4-DOF model under prescribed base motion, from rest in the
//! static equilibrium of its zero-neutral springs.

use nalgebra::SVector;

use model::analysis::simulate::{simulate, BaseMotion, SimulationOptions, Trajectory};
use model::analysis::stability::stability;
use model::analysis::statics::static_equilibrium;
use model::models::HeadNeck4;
use model::Model;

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

    /// Whether a tilt angle (`theta_N` or `theta_H`) changes sign during the run: the spherical
    /// angles are singular at `theta = 0` (the rod vertical, `phi` undefined), where the mass
    /// matrix loses rank and the equations lose accuracy.
    pub fn crosses_vertical(&self) -> bool {
        [HeadNeck4::Q_THETA_N, HeadNeck4::Q_THETA_H]
            .iter()
            .any(|&i| {
                let s0 = self.equilibrium[i].signum();
                self.trajectory.q.iter().any(|q| q[i].signum() != s0)
            })
    }

    /// The largest deviation of any coordinate from the equilibrium, rad, for a check against
    /// [`SMALL_ANGLE_RAD`].
    pub fn largest_deviation(&self) -> f64 {
        (0..4).map(|i| self.peak_deviation(i)).fold(0.0, f64::max)
    }
}

/// The deviation from the equilibrium up to which a response still describes the linear
/// vibration the thesis analyses: 0.35 rad (20 degrees), where `sin x` differs from `x` by 2%.
/// The nonlinear run is right beyond it, but it is no longer the small-vibration response.
pub const SMALL_ANGLE_RAD: f64 = 0.35;

impl TimeHistory {
    /// Warnings about the run's validity, each a sentence for the user: the small-angle range
    /// left, the vertical crossed.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let peak = self.largest_deviation();
        if peak > SMALL_ANGLE_RAD {
            w.push(format!(
                "the motion leaves the small-angle range: peak deviation {peak:.3} rad from the \
                 equilibrium (beyond {SMALL_ANGLE_RAD} rad the run is no longer the small \
                 vibration the linear analyses describe)"
            ));
        }
        if self.crosses_vertical() {
            w.push(
                "a tilt angle crosses theta = 0, the singularity of the spherical coordinates: \
                 the run's accuracy there is not guaranteed"
                    .to_string(),
            );
        }
        w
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
    // The run starts at rest in this equilibrium: if it is unstable the trajectory shows the
    // posture falling away from it, whatever the base does (what `modes` and `frf` refuse).
    stability(
        &HeadNeck4::linearize(&params, &equilibrium),
        &HeadNeck4::COORDINATES,
    )
    .and_then(|s| s.require())
    .map_err(StudyError::UnstableStart)?;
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
