//! The physically consistent analysis of each helmet case (SI units, Jacobian linearization):
//! stability at Table 7's spring constants, the range of `beta_thetaH` for which the operating
//! point is stable, the `beta_thetaH` that puts the head-bobbing mode at a target frequency
//! (5 Hz in the thesis), and the modes there.
//!
//! Two kinds of operating point are supported:
//! * [`OperatingPointKind::Geometric`]: `q0` from the geometry (`theta_H0` from the CG
//!   location), each spring's preload (neutral angle) chosen so that `q0` is an equilibrium;
//!   the stiffness about `q0` is then `K0` (e.g. `beta - m g L cos theta0`) whatever the
//!   preload, and the preload torques are `-r0`.
//! * [`OperatingPointKind::Equilibrium`]: the thesis's springs with zero neutral angle, and
//!   `q0` solved by Newton's method from the geometric posture.

use std::fmt;

use crate::case::{properties, Assumptions, CaseProperties};
use crate::combine::PropertyError;
use crate::data::{HelmetCase, TABLE7};
use crate::oneeq::OneeqError;
use crate::statics::StaticsError;
use crate::study::model::{CaseModel, ModelVisitor};
use crate::units::n_cm_to_n_m;
use model::analysis::simulate::SimulationError;
use model::analysis::stability::{stability, Stability, UnstableMode};
use model::analysis::statics::static_equilibrium;
use model::analysis::AnalysisError;
use model::models::HeadNeck4Exact;
use model::Model;
use nalgebra::SVector;

pub use crate::study::model::ModelKind;

/// How the operating point is obtained (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OperatingPointKind {
    /// Geometric posture, springs preloaded to make it an equilibrium.
    Geometric,
    /// Zero-neutral springs, equilibrium by Newton.
    Equilibrium,
}

/// Why a study failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StudyError {
    /// Invalid properties.
    Properties(PropertyError),
    /// The properties of a helmet case (under the run's inputs) are not physical.
    Case {
        /// The case.
        case: HelmetCase,
        /// What is wrong with its properties.
        source: PropertyError,
    },
    /// A linear analysis failed.
    Analysis(AnalysisError),
    /// The operating point is unstable, so a base excitation has no steady response.
    NoSteadyResponse(AnalysisError),
    /// The static equilibrium a time history would start from is unstable: any disturbance
    /// grows, so the run would show the posture falling over, not a response to the base.
    UnstableStart(AnalysisError),
    /// The static equilibrium could not be found.
    Statics(StaticsError),
    /// The nonlinear simulation failed.
    Simulation(SimulationError),
    /// The thesis's program ONEEQ.FOR could not run.
    Oneeq(OneeqError),
    /// A named excitation channel the model does not have.
    UnknownChannel {
        /// The name asked for.
        name: String,
        /// The model.
        model: ModelKind,
    },
    /// No spring constant in the searched range meets the requirement.
    NotFound(String),
}

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StudyError::Properties(e) => write!(f, "{e}"),
            StudyError::Case { case, source } => {
                write!(f, "helmet case `{}`: {source}", case.name())
            }
            StudyError::Analysis(e) => write!(f, "{e}"),
            StudyError::NoSteadyResponse(e) => write!(f, "{e}: no steady frequency response"),
            StudyError::UnstableStart(e) => write!(
                f,
                "{e}: the static equilibrium a simulation would start from is unstable"
            ),
            StudyError::Statics(e) => write!(f, "{e}"),
            StudyError::Simulation(e) => write!(f, "{e}"),
            StudyError::Oneeq(e) => write!(f, "{e}"),
            StudyError::UnknownChannel { name, model } => write!(
                f,
                "unknown excitation channel `{name}`: this model has {}",
                model
                    .axes()
                    .iter()
                    .map(|a| a.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            StudyError::NotFound(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for StudyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StudyError::Properties(e) | StudyError::Case { source: e, .. } => Some(e),
            StudyError::Analysis(e)
            | StudyError::NoSteadyResponse(e)
            | StudyError::UnstableStart(e) => Some(e),
            StudyError::Statics(e) => Some(e),
            StudyError::Simulation(e) => Some(e),
            StudyError::Oneeq(e) => Some(e),
            StudyError::UnknownChannel { .. } | StudyError::NotFound(_) => None,
        }
    }
}

/// The modes at one spring constant.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalPoint {
    /// `beta_thetaH`, N·m/rad.
    pub beta: f64,
    /// The operating point used.
    pub q0: Vec<f64>,
    /// Undamped natural frequencies, Hz (0 for unstable modes).
    pub frequencies_hz: Vec<f64>,
    /// The head-bobbing mode and its frequency, if stable: for the 1-DOF model its only mode;
    /// for the 4-DOF model the mode with the largest flexion at the head pivot,
    /// `|phi_thetaH - phi_thetaN|` of the mass-normalised shape (the motion `beta_thetaH`
    /// resists; the mode with the most fore-aft head travel is the whole head-neck pendulum on
    /// the neck spring, whose frequency `beta_thetaH` cannot raise).
    pub bobbing: Option<(usize, f64)>,
    /// Unstable modes, if any.
    pub unstable: Vec<UnstableMode>,
}

impl ModalPoint {
    /// Whether the operating point is stable.
    pub fn is_stable(&self) -> bool {
        self.unstable.is_empty()
    }
}

/// `weights[j]`: the combination of coordinates whose modal amplitude identifies head bobbing.
fn modal_point(beta: f64, q0: Vec<f64>, s: Stability, fore_aft: &[f64]) -> ModalPoint {
    let bobbing = if s.is_stable() {
        let n = s.modes.eigenvalues.len();
        let score = |m: usize| -> f64 {
            (0..fore_aft.len())
                .map(|j| fore_aft[j] * s.modes.shapes[(j, m)])
                .sum::<f64>()
                .abs()
        };
        (0..n)
            .max_by(|&a, &b| score(a).total_cmp(&score(b)))
            .map(|m| (m, s.modes.frequencies_hz[m]))
    } else {
        None
    };
    ModalPoint {
        beta,
        q0,
        frequencies_hz: s.modes.frequencies_hz.clone(),
        bobbing,
        unstable: s.unstable,
    }
}

/// The modes of a case at spring constant `beta` (N·m/rad).
pub fn modes_at(
    p: &CaseProperties,
    kind: ModelKind,
    op: OperatingPointKind,
    beta: f64,
    a: &Assumptions,
) -> Result<ModalPoint, StudyError> {
    kind.visit(ModesAt { p, op, beta, a })
}

/// [`modes_at`] for one model.
struct ModesAt<'a> {
    p: &'a CaseProperties,
    op: OperatingPointKind,
    beta: f64,
    a: &'a Assumptions,
}

impl ModelVisitor for ModesAt<'_> {
    type Output = Result<ModalPoint, StudyError>;

    fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
        self,
    ) -> Self::Output
    where
        M: CaseModel<N, C, K>,
    {
        let params = M::parameters(self.p, self.beta, self.a);
        modes_of::<M, N, C, K>(
            &params,
            M::operating_point(self.p),
            self.op,
            self.beta,
            &M::bobbing_weights(),
        )
    }
}

/// The modes of any model `M` with parameters `params` (at spring `beta`, N·m/rad) about the
/// geometric posture `q0`, or about the static equilibrium found from it; head bobbing is the
/// mode with the largest `weights`-combination of coordinates (see [`ModalPoint::bobbing`]).
fn modes_of<M, const N: usize, const C: usize, const K: usize>(
    params: &M::Parameters,
    q0: SVector<f64, N>,
    op: OperatingPointKind,
    beta: f64,
    weights: &[f64],
) -> Result<ModalPoint, StudyError>
where
    M: Model<N, C, K>,
{
    let mut q0 = q0;
    if op == OperatingPointKind::Equilibrium {
        q0 = static_equilibrium::<M, N, C, K>(params, q0)
            .map_err(|e| StudyError::Statics(e.into()))?
            .q;
    }
    let s = stability(&M::linearize(params, &q0), &M::COORDINATES).map_err(StudyError::Analysis)?;
    Ok(modal_point(beta, q0.as_slice().to_vec(), s, weights))
}

/// The smallest `beta` (N·m/rad) for which the geometric operating point is stable (bisection
/// to a relative 1e-10; stiffness grows with beta, so the boundary is unique).
pub fn stability_threshold(
    p: &CaseProperties,
    kind: ModelKind,
    a: &Assumptions,
) -> Result<f64, StudyError> {
    threshold_by(|b| modes_at(p, kind, OperatingPointKind::Geometric, b, a))
}

/// [`stability_threshold`] over the modes at each spring constant that `modes` gives.
fn threshold_by(modes: impl Fn(f64) -> Result<ModalPoint, StudyError>) -> Result<f64, StudyError> {
    let stable = |b: f64| -> Result<bool, StudyError> { Ok(modes(b)?.is_stable()) };
    let mut hi = 1.0;
    while !stable(hi)? {
        hi *= 2.0;
        if hi > 1e6 {
            return Err(StudyError::NotFound(
                "no beta_thetaH up to 1e8 N*cm/rad stabilizes the operating point: another \
                 mode stays unstable, so the other springs (beta_thetaN, ...) are too weak for \
                 the masses, lever arms and gravity given (in a parameter file: \
                 assumptions.beta_theta_n_n_cm_per_rad, beta_phi_n_n_cm_per_rad, \
                 beta_phi_h_n_cm_per_rad)"
                    .into(),
            ));
        }
    }
    if stable(0.0)? {
        return Ok(0.0);
    }
    let mut lo = 0.0;
    // An absolute floor too: with g = 0 the threshold is 0 itself (K0 = 0 counts as unstable).
    while hi - lo > 1e-10 * hi.max(1e-9) {
        let mid = 0.5 * (lo + hi);
        if stable(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// The `beta` (N·m/rad) that puts the head-bobbing mode at `target_hz` (geometric operating
/// point), with the modes there.
pub fn beta_for_frequency(
    p: &CaseProperties,
    kind: ModelKind,
    target_hz: f64,
    a: &Assumptions,
) -> Result<ModalPoint, StudyError> {
    beta_by(target_hz, |b| {
        modes_at(p, kind, OperatingPointKind::Geometric, b, a)
    })
}

/// [`beta_for_frequency`] for HeadNeck4Exact, the thesis's four coordinates with HeadNeck6's
/// exact kinematics: a catalog model, but not one of the study's [`ModelKind`]s. Its
/// parameters are [`CaseProperties::head_neck4_exact`]'s, its geometric operating point
/// HeadNeck4's ([`CaseProperties::operating_point`]: `Rz(phi) Ry(theta)` points a rod along
/// the same spherical angles), and head bobbing is, as for HeadNeck4, the mode of largest
/// `theta_H - theta_N`.
pub fn head_neck4_exact_beta_for_frequency(
    p: &CaseProperties,
    target_hz: f64,
    a: &Assumptions,
) -> Result<ModalPoint, StudyError> {
    let mut weights = [0.0; 4];
    weights[HeadNeck4Exact::Q_THETA_H] = 1.0;
    weights[HeadNeck4Exact::Q_THETA_N] = -1.0;
    beta_by(target_hz, |b| {
        modes_of::<HeadNeck4Exact, 4, 3, 3>(
            &p.head_neck4_exact(b, a),
            p.operating_point(),
            OperatingPointKind::Geometric,
            b,
            &weights,
        )
    })
}

/// [`beta_for_frequency`] over the modes (geometric operating point) at each spring constant
/// that `modes` gives.
fn beta_by(
    target_hz: f64,
    modes: impl Fn(f64) -> Result<ModalPoint, StudyError>,
) -> Result<ModalPoint, StudyError> {
    if !(target_hz.is_finite() && target_hz > 0.0) {
        return Err(StudyError::NotFound(format!(
            "invalid target frequency {target_hz} Hz"
        )));
    }
    let lo0 = threshold_by(&modes)?;
    let freq = |b: f64| -> Result<f64, StudyError> { Ok(modes(b)?.bobbing.map_or(0.0, |m| m.1)) };
    let mut lo = lo0 * (1.0 + 1e-9) + 1e-12;
    let mut hi = lo.max(1.0) * 2.0;
    while freq(hi)? < target_hz {
        hi *= 2.0;
        if hi > 1e7 {
            return Err(StudyError::NotFound(format!(
                "the head-bobbing mode does not reach {target_hz} Hz for beta_thetaH up to 1e9 \
                 N*cm/rad"
            )));
        }
    }
    if freq(lo)? > target_hz {
        return Err(StudyError::NotFound(format!(
            "the head-bobbing mode is above {target_hz} Hz already at the stability threshold"
        )));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if freq(mid)? < target_hz {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    let point = modes(0.5 * (lo + hi))?;
    match point.bobbing {
        Some((_, f)) if (f - target_hz).abs() <= 1e-6 * target_hz => Ok(point),
        other => Err(StudyError::NotFound(format!(
            "the head-bobbing mode jumps past {target_hz} Hz (it changes identity with another \
             mode near beta_thetaH = {:.6e} N*cm/rad, where it is at {:?} Hz)",
            crate::units::n_m_to_n_cm(point.beta),
            other.map(|o| o.1)
        ))),
    }
}

/// Everything the thesis asked about one helmet case, for one model.
#[derive(Debug, Clone, PartialEq)]
pub struct HelmetDynamics {
    /// The case.
    pub case: HelmetCase,
    /// The model.
    pub kind: ModelKind,
    /// The modes at each of Table 7's "required dynamic values" for this case (geometric
    /// operating point; converted to N·m/rad).
    pub at_table7: Vec<ModalPoint>,
    /// The same spring constants with zero-neutral springs and the equilibrium from Newton
    /// (an error string where no equilibrium is found near the geometric posture).
    pub at_table7_equilibrium: Vec<Result<ModalPoint, String>>,
    /// The stability threshold: the operating point is stable for `beta > beta_min` (N·m/rad).
    pub beta_min: f64,
    /// The spring constant and modes that put the head-bobbing mode at the target frequency.
    pub at_target: ModalPoint,
    /// The target frequency, Hz.
    pub target_hz: f64,
}

/// The full study of one case.
pub fn helmet_dynamics(
    case: HelmetCase,
    kind: ModelKind,
    target_hz: f64,
    a: &Assumptions,
) -> Result<HelmetDynamics, StudyError> {
    let p = properties(case, a).map_err(StudyError::Properties)?;
    let betas: Vec<f64> = TABLE7
        .iter()
        .filter(|r| r.case == case)
        .map(|r| n_cm_to_n_m(r.dynamic_n_cm))
        .collect();
    let at_table7 = betas
        .iter()
        .map(|&b| modes_at(&p, kind, OperatingPointKind::Geometric, b, a))
        .collect::<Result<Vec<_>, _>>()?;
    let at_table7_equilibrium = betas
        .iter()
        .map(|&b| {
            modes_at(&p, kind, OperatingPointKind::Equilibrium, b, a).map_err(|e| e.to_string())
        })
        .collect();
    Ok(HelmetDynamics {
        case,
        kind,
        at_table7,
        at_table7_equilibrium,
        beta_min: stability_threshold(&p, kind, a)?,
        at_target: beta_for_frequency(&p, kind, target_hz, a)?,
        target_hz,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::HEAD_BOBBING_FREQUENCY_HZ;

    #[test]
    fn one_dof_threshold_and_target_match_closed_forms() {
        let a = Assumptions::default();
        let p = properties(HelmetCase::Center, &a).unwrap();
        let m = p.head_helmet.mass;
        let gravity = m * a.gravity * p.len_h * p.theta_h0.cos();
        let b = stability_threshold(&p, ModelKind::OneDof, &a).unwrap();
        assert!((b - gravity).abs() < 1e-8 * gravity, "{b} vs {gravity}");
        let f = HEAD_BOBBING_FREQUENCY_HZ;
        let t = beta_for_frequency(&p, ModelKind::OneDof, f, &a).unwrap();
        let w = 2.0 * std::f64::consts::PI * f;
        let exact = w * w * (m * p.len_h.powi(2) + p.head_helmet.inertia_cg[(1, 1)]) + gravity;
        assert!(
            (t.beta - exact).abs() < 1e-8 * exact,
            "{} vs {exact}",
            t.beta
        );
        assert!((t.bobbing.unwrap().1 - f).abs() < 1e-9);
    }

    #[test]
    fn zero_gravity_threshold_terminates_at_zero_stiffness() {
        let a = Assumptions {
            gravity: 0.0,
            ..Assumptions::default()
        };
        let p = properties(HelmetCase::Center, &a).unwrap();
        let b = stability_threshold(&p, ModelKind::OneDof, &a).unwrap();
        assert!((0.0..1e-8).contains(&b), "{b}");
    }

    /// Checks of a case's study that do not go through the study's own modal code: the
    /// stability threshold is where the model's K0 (M0 is positive definite, C0 = 0) stops
    /// being positive definite, and the target spring puts `(2 pi f)^2` on the generalized
    /// eigenvalues of (K0, M0) with a shape whose head flexion `theta_H - theta_N` is the
    /// largest of all modes (what "head bobbing" means).
    fn check_independently<M, const N: usize, const C: usize, const K: usize>(
        case: HelmetCase,
        d: &HelmetDynamics,
        a: &Assumptions,
    ) where
        M: CaseModel<N, C, K>,
    {
        use nalgebra::{DMatrix, SymmetricEigen};
        let p = properties(case, a).unwrap();
        let q0 = M::operating_point(&p);
        let lin = |beta: f64| M::linearize(&M::parameters(&p, beta, a), &q0);
        let dm = |m: &nalgebra::SMatrix<f64, N, N>| DMatrix::from_fn(N, N, |i, j| m[(i, j)]);
        let smallest_k = |beta: f64| {
            let k = dm(&lin(beta).k0);
            assert!(
                (&k - k.transpose()).norm() < 1e-9 * k.norm(),
                "K0 is a Hessian"
            );
            SymmetricEigen::new(k).eigenvalues.min()
        };
        assert!(d.beta_min > 0.0, "{case:?}");
        let (below, above) = (
            smallest_k(d.beta_min * (1.0 - 1e-6)),
            smallest_k(d.beta_min * (1.0 + 1e-6)),
        );
        assert!(
            below < 0.0 && above > 0.0,
            "{case:?}: K0's smallest eigenvalue {below} -> {above}"
        );
        assert!(d.at_target.beta > d.beta_min);
        let l = lin(d.at_target.beta);
        let w2 = (2.0 * std::f64::consts::PI * d.target_hz).powi(2);
        let pencil = dm(&l.k0) - dm(&l.m0) * w2;
        let svd = pencil.clone().svd(false, true);
        let (imin, smin) = svd.singular_values.argmin();
        let smax = svd.singular_values.max();
        assert!(
            smin < 1e-9 * smax,
            "{case:?}: (2 pi f)^2 is an eigenvalue: {smin} of {smax}"
        );
        let v = svd.v_t.unwrap().row(imin).transpose();
        // theta_H - theta_N by the coordinates' names, not the study's own weights.
        let at = |name: &str| M::COORDINATES.iter().position(|c| *c == name).unwrap();
        let mut w = [0.0; N];
        w[at("theta_h")] = 1.0;
        w[at("theta_n")] = -1.0;
        let m0 = dm(&l.m0);
        let score = |x: &nalgebra::DVector<f64>| {
            (0..N).map(|j| w[j] * x[j]).sum::<f64>().abs()
                / (x.transpose() * &m0 * x)[(0, 0)].sqrt()
        };
        let bobbing = score(&v);
        let shapes = model::analysis::modal::undamped_modes(&l.m0, &l.k0)
            .unwrap()
            .shapes;
        for c in 0..N {
            let other = score(&shapes.column(c).clone_owned());
            assert!(
                other <= bobbing * (1.0 + 1e-6),
                "{case:?}: mode {c} flexes more: {other} > {bobbing}"
            );
        }
        assert!(bobbing > 0.0);
    }

    #[test]
    fn four_dof_study_threshold_and_target_mode_hold_independently() {
        let a = Assumptions::default();
        for c in HelmetCase::ALL {
            let d = match helmet_dynamics(c, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, &a) {
                Ok(d) => d,
                Err(e) => panic!("{c:?}: {e}"),
            };
            check_independently::<model::models::HeadNeck4, 4, 3, 6>(c, &d, &a);
            assert_eq!(
                d.at_table7.len(),
                TABLE7.iter().filter(|r| r.case == c).count()
            );
        }
    }

    #[test]
    fn six_dof_study_threshold_and_target_mode_hold_independently() {
        let a = Assumptions::default();
        for c in HelmetCase::ALL {
            let d = match helmet_dynamics(c, ModelKind::SixDof, HEAD_BOBBING_FREQUENCY_HZ, &a) {
                Ok(d) => d,
                Err(e) => panic!("{c:?}: {e}"),
            };
            assert_eq!(d.kind, ModelKind::SixDof);
            assert!(d.at_target.frequencies_hz.len() == 6 && d.at_target.q0.len() == 6);
            check_independently::<model::models::HeadNeck6, 6, 3, 6>(c, &d, &a);
            assert_eq!(
                d.at_table7.len(),
                TABLE7.iter().filter(|r| r.case == c).count()
            );
        }
    }
}
