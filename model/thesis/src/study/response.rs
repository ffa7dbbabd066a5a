//! A case's frequency response to base acceleration along one axis: every coordinate's
//! response, the head's transmissibility, and their peaks.

use nalgebra::Complex;

use model::analysis::frf::frequency_response;
use model::analysis::modal::{damping_matrix, Damping};
use model::analysis::stability::stability;

use super::model::{Axis, CaseModel, ModelKind, ModelVisitor};
use super::modes::HeadSpring;
use super::Inputs;
use crate::case::{Assumptions, CaseProperties};
use crate::data::HelmetCase;
use crate::helmet_study::StudyError;

pub use model::study::{peak, Peak};

/// The frequency response of one case and model to base acceleration along one axis.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResponse {
    /// The case.
    pub case: HelmetCase,
    /// The model.
    pub model: ModelKind,
    /// `beta_thetaH`, N·m/rad.
    pub beta: f64,
    /// The modal damping ratio.
    pub damping_ratio: f64,
    /// The excitation axis.
    pub axis: Axis,
    /// The frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// The model's coordinate names, in the order of [`CaseResponse::coordinates`].
    pub coordinate_names: Vec<&'static str>,
    /// Per coordinate, its response per unit base acceleration, rad/(m/s²).
    pub coordinates: Vec<Vec<Complex<f64>>>,
    /// The index of `theta_H` in [`CaseResponse::coordinates`].
    pub head_flexion: usize,
    /// The head CG's acceleration along the axis per unit base acceleration along it.
    pub head_transmissibility: Vec<Complex<f64>>,
}

impl CaseResponse {
    /// The response of the head's flexion angle `theta_H`.
    pub fn head_flexion_response(&self) -> &[Complex<f64>] {
        &self.coordinates[self.head_flexion]
    }

    /// The peak of `|theta_H / base acceleration|`.
    pub fn head_flexion_peak(&self) -> Option<Peak> {
        let h = self.head_flexion_response();
        peak(&self.frequency_hz, h.iter().map(|v| v.norm()))
    }

    /// The peak of `|Im(theta_H / base acceleration)|`, what the thesis's Figures 3-4 plot.
    pub fn head_flexion_imaginary_peak(&self) -> Option<Peak> {
        let h = self.head_flexion_response();
        peak(&self.frequency_hz, h.iter().map(|v| v.im.abs()))
    }

    /// The peak of the head's transmissibility magnitude.
    pub fn transmissibility_peak(&self) -> Option<Peak> {
        let t = &self.head_transmissibility;
        peak(&self.frequency_hz, t.iter().map(|v| v.norm()))
    }
}

/// The frequency response of `case` under `model` at `spring`, with modal damping
/// `damping_ratio`, to base acceleration along `axis`, at the frequencies `grid` (Hz).
///
/// # Errors
/// [`StudyError::UnknownChannel`] when the model cannot be excited along `axis`,
/// [`StudyError::NoSteadyResponse`] at an unstable operating point, and the errors of the
/// properties, the spring and the linear analyses.
pub fn case_response(
    inputs: &Inputs,
    case: HelmetCase,
    model: ModelKind,
    spring: HeadSpring,
    damping_ratio: f64,
    axis: Axis,
    grid: &[f64],
) -> Result<CaseResponse, StudyError> {
    let p = inputs.case_properties(case)?;
    let a = &inputs.assumptions;
    let beta = spring.resolve(&p, model, a)?;
    let r = model.visit(Response {
        p: &p,
        a,
        beta,
        ratio: damping_ratio,
        axis,
        grid,
    })?;
    Ok(CaseResponse {
        case,
        model,
        beta,
        damping_ratio,
        axis,
        frequency_hz: grid.to_vec(),
        coordinate_names: r.names,
        coordinates: r.coordinates,
        head_flexion: r.head_flexion,
        head_transmissibility: r.transmissibility,
    })
}

/// What [`Response`] computes for one model.
struct ModelResponse {
    names: Vec<&'static str>,
    coordinates: Vec<Vec<Complex<f64>>>,
    head_flexion: usize,
    transmissibility: Vec<Complex<f64>>,
}

/// The frequency response of one model (see [`case_response`]).
struct Response<'a> {
    p: &'a CaseProperties,
    a: &'a Assumptions,
    beta: f64,
    ratio: f64,
    axis: Axis,
    grid: &'a [f64],
}

impl ModelVisitor for Response<'_> {
    type Output = Result<ModelResponse, StudyError>;

    fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
        self,
    ) -> Self::Output
    where
        M: CaseModel<N, C, K>,
    {
        let unknown = || StudyError::UnknownChannel {
            name: self.axis.name().to_string(),
            model: M::KIND,
        };
        let ch = M::channel(self.axis).ok_or_else(unknown)?;
        let head = M::head_output(self.axis).ok_or_else(unknown)?;
        let params = M::parameters(self.p, self.beta, self.a);
        let q0 = M::operating_point(self.p);
        let lin = M::linearize(&params, &q0);
        // An unstable operating point has no steady response: the finite numbers the linear
        // solve would still give describe nothing a base excitation can produce.
        stability(&lin, &M::COORDINATES)
            .and_then(|s| s.require())
            .map_err(StudyError::NoSteadyResponse)?;
        let damping = Damping::Modal { ratio: self.ratio };
        let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping).map_err(StudyError::Analysis)?;
        let r = frequency_response(&lin, &c, self.grid).map_err(StudyError::Analysis)?;
        let out = M::linearize_outputs(&params, &q0);
        Ok(ModelResponse {
            names: M::COORDINATES.to_vec(),
            coordinates: (0..N).map(|i| r.series(i, ch)).collect(),
            head_flexion: M::HEAD_FLEXION,
            transmissibility: r
                .transmissibility(&out)
                .iter()
                .map(|m| m[(head, ch)])
                .collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::{HEAD_BOBBING_FREQUENCY_HZ, THESIS_MODAL_DAMPING_RATIO};
    use model::analysis::frf::linear_grid;

    #[test]
    fn peak_is_the_first_largest_and_ignores_nan() {
        let f = [1.0, 2.0, 3.0, 4.0];
        let p = peak(&f, [0.5, f64::NAN, 2.0, 2.0]).unwrap();
        assert_eq!((p.index, p.frequency_hz, p.value), (2, 3.0, 2.0));
        assert_eq!(peak(&f, [0.0; 4]).unwrap().index, 0);
        assert_eq!(peak(&[], []), None);
    }

    #[test]
    fn vertical_head_transmissibility_is_near_one_at_low_frequency() {
        let grid = linear_grid(0.01, 25.0, 100);
        let spring = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
        for model in ModelKind::ALL {
            let r = case_response(
                &Inputs::default(),
                HelmetCase::Center,
                model,
                spring,
                THESIS_MODAL_DAMPING_RATIO,
                Axis::Z,
                &grid,
            )
            .unwrap();
            // The head rides on the base: at low frequency it follows the base acceleration.
            let t0 = r.head_transmissibility[0].norm();
            assert!((t0 - 1.0).abs() < 1e-2, "{model:?}: {t0}");
            assert_eq!(r.coordinate_names[r.head_flexion], "theta_h");
            assert!(r.head_flexion_peak().unwrap().value > 0.0);
        }
    }

    #[test]
    fn unstable_points_and_missing_axes_are_errors() {
        let grid = linear_grid(0.5, 25.0, 10);
        let run = |model, spring, axis| {
            let inputs = Inputs::default();
            case_response(
                &inputs,
                HelmetCase::Center,
                model,
                spring,
                THESIS_MODAL_DAMPING_RATIO,
                axis,
                &grid,
            )
        };
        let soft = HeadSpring::Given(1.5);
        assert!(matches!(
            run(ModelKind::FourDof, soft, Axis::Z),
            Err(StudyError::NoSteadyResponse(_))
        ));
        let tuned = HeadSpring::ForHeadBobbingAt(HEAD_BOBBING_FREQUENCY_HZ);
        assert!(matches!(
            run(ModelKind::OneDof, tuned, Axis::Y),
            Err(StudyError::UnknownChannel { .. })
        ));
    }
}
