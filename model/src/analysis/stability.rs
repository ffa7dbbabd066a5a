//! Stability of an operating point: `M0` must be positive definite (else the posture or the
//! inertia is non-physical) and `K0` positive definite on it (every `omega^2 > 0`); an unstable
//! configuration is reported naming the offending mode and its dominant coordinate.

use nalgebra::DMatrix;

use super::dense::dmatrix;
use super::error::AnalysisError;
use super::modal::{undamped_modes_dyn, Modes};
use crate::Linearization;

/// A mode with negative (or zero) stiffness.
#[derive(Debug, Clone, PartialEq)]
pub struct UnstableMode {
    /// Index in ascending eigenvalue order.
    pub mode: usize,
    /// `omega^2` (<= 0), 1/s².
    pub eigenvalue: f64,
    /// The coordinate with the largest component in the (mass-normalised) shape.
    pub dominant: String,
}

/// The undamped modes at an operating point, with any unstable ones named.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability {
    /// All undamped modes.
    pub modes: Modes,
    /// Modes with `omega^2 <= 0` (relative to the largest eigenvalue's scale).
    pub unstable: Vec<UnstableMode>,
}

impl Stability {
    /// Whether every mode has positive stiffness.
    pub fn is_stable(&self) -> bool {
        self.unstable.is_empty()
    }

    /// The modes if stable, else [`AnalysisError::Unstable`] naming the first unstable mode.
    pub fn require(self) -> Result<Modes, AnalysisError> {
        match self.unstable.first() {
            None => Ok(self.modes),
            Some(u) => Err(AnalysisError::Unstable {
                mode: u.mode,
                eigenvalue: u.eigenvalue,
                dominant: u.dominant.clone(),
            }),
        }
    }
}

/// Stability of a linearization; `names` label the coordinates.
pub fn stability<const N: usize, const C: usize>(
    lin: &Linearization<N, C>,
    names: &[&str; N],
) -> Result<Stability, AnalysisError> {
    stability_dyn(&dmatrix(&lin.m0), &dmatrix(&lin.k0), names)
}

/// [`stability`] of the undamped modes of `(m0, k0)` on dynamic matrices; `names` label the
/// coordinates (one per row).
pub fn stability_dyn(
    m0: &DMatrix<f64>,
    k0: &DMatrix<f64>,
    names: &[&str],
) -> Result<Stability, AnalysisError> {
    if names.len() != m0.nrows() {
        return Err(AnalysisError::Invalid(format!(
            "{} coordinate names for a {}-coordinate model",
            names.len(),
            m0.nrows()
        )));
    }
    let modes = undamped_modes_dyn(m0, k0)?;
    let scale = modes
        .eigenvalues
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let unstable = modes
        .eigenvalues
        .iter()
        .enumerate()
        .filter(|(_, &l)| l <= 1e-12 * scale)
        .map(|(i, &l)| {
            let col = modes.shapes.column(i);
            let dominant = names[col.iamax()].to_string();
            UnstableMode {
                mode: i,
                eigenvalue: l,
                dominant,
            }
        })
        .collect();
    Ok(Stability { modes, unstable })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{ThetaH1, ThetaH1Parameters};
    use crate::Model;
    use nalgebra::SVector;

    #[test]
    fn inverted_pendulum_is_stable_only_above_the_gravity_stiffness() {
        let mut p = ThetaH1Parameters {
            m_h: 6.3,
            len_h: 0.04,
            i_yy_p: 0.03,
            beta_theta_h: 1.0,
            g: 9.81,
        };
        let q0 = SVector::<f64, 1>::new(0.0);
        let gravity = p.m_h * p.g * p.len_h;
        let s = stability(&ThetaH1::linearize(&p, &q0), &ThetaH1::COORDINATES).unwrap();
        assert!(!s.is_stable());
        assert_eq!(s.unstable[0].dominant, "theta_h");
        let err = s.require().unwrap_err();
        assert!(err.to_string().contains("unstable"), "{err}");
        p.beta_theta_h = gravity * 1.5;
        let s = stability(&ThetaH1::linearize(&p, &q0), &ThetaH1::COORDINATES).unwrap();
        assert!(s.is_stable());
        let f = s.modes.frequencies_hz[0];
        let exact = ((1.5 - 1.0) * gravity / (p.m_h * p.len_h.powi(2) + p.i_yy_p)).sqrt()
            / (2.0 * std::f64::consts::PI);
        assert!((f - exact).abs() < 1e-12);
    }
}
