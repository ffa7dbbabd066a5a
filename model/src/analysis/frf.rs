//! Frequency response of a linearization to base acceleration, and transmissibility to the
//! model's output accelerations.
//!
//! With `M0 q'' + C q' + K0 q + B0 a = 0` and `a = A e^{j w t}`, the coordinates respond with
//! `Q = H(jw) A`, `H(jw) = -(K0 - w^2 M0 + j w C)^{-1} B0` (rad per m/s² of base acceleration).
//! An output's absolute acceleration is `A_qdd q'' + A_qd q' + A_q q + A_base a`, so its
//! transmissibility is `T(jw) = (-w^2 A_qdd + j w A_qd + A_q) H(jw) + A_base` (dimensionless for
//! a position output: output acceleration per base acceleration).

use nalgebra::{Complex, DMatrix, SMatrix};

use super::dense::solve_complex_rows;
use super::error::AnalysisError;
use crate::dynamic::{DynLinearization, DynOutputLinearization};
use crate::{Linearization, OutputLinearization};

/// Which entry of a model's frequency response is meant: a coordinate's response or an
/// output's transmissibility, per excitation channel (what a fit's data measure, what a
/// sweep's curve bands).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Response {
    /// Coordinate `coordinate`'s response to base acceleration of channel `channel` (e.g.
    /// rad per m/s²).
    Coordinate {
        /// Index into the model's coordinates.
        coordinate: usize,
        /// Index into the model's excitation channels.
        channel: usize,
    },
    /// The transmissibility from base acceleration of `channel` to output `output`'s absolute
    /// acceleration (dimensionless for a position output).
    Transmissibility {
        /// Index into the model's outputs.
        output: usize,
        /// Index into the model's excitation channels.
        channel: usize,
    },
}

/// `H(jw)` at each frequency: one `N x C` complex matrix per frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse<const N: usize, const C: usize> {
    /// Frequencies, Hz (strictly increasing, positive).
    pub frequency_hz: Vec<f64>,
    /// Coordinate response per unit base acceleration, rad/(m/s²).
    pub h: Vec<SMatrix<Complex<f64>, N, C>>,
}

/// Checks a frequency grid: finite, positive, strictly increasing.
pub fn check_frequencies(f: &[f64]) -> Result<(), AnalysisError> {
    if f.is_empty() {
        return Err(AnalysisError::Invalid("the frequency grid is empty".into()));
    }
    if let Some(bad) = f.iter().find(|v| !v.is_finite() || **v <= 0.0) {
        return Err(AnalysisError::Invalid(format!(
            "frequencies must be positive and finite, found {bad}"
        )));
    }
    if let Some(w) = f.windows(2).find(|w| w[1] <= w[0]) {
        return Err(AnalysisError::Invalid(format!(
            "frequencies must be strictly increasing, found {} then {}",
            w[0], w[1]
        )));
    }
    Ok(())
}

/// A uniform grid of `n` frequencies from `f0` to `f1` Hz (inclusive).
pub fn linear_grid(f0: f64, f1: f64, n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![f0];
    }
    (0..n)
        .map(|i| f0 + (f1 - f0) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The frequency response of the coordinates to base acceleration, with damping matrix `c`
/// (use C0, or a matrix from [`super::modal::damping_matrix`]).
pub fn frequency_response<const N: usize, const C: usize>(
    lin: &Linearization<N, C>,
    c: &SMatrix<f64, N, N>,
    frequency_hz: &[f64],
) -> Result<FrequencyResponse<N, C>, AnalysisError> {
    let system = System {
        n: N,
        c: C,
        m0: lin.m0.as_slice(),
        k0: lin.k0.as_slice(),
        damping: c.as_slice(),
        b0: lin.b0.as_slice(),
    };
    system.check(frequency_hz)?;
    let zero = Complex::new(0.0, 0.0);
    let mut h = Vec::with_capacity(frequency_hz.len());
    for &f in frequency_hz {
        let mut a = [[zero; N]; N];
        let mut b = [[zero; C]; N];
        system.solve(f, a.as_flattened_mut(), b.as_flattened_mut())?;
        h.push(SMatrix::<Complex<f64>, N, C>::from_fn(|i, j| b[i][j]));
    }
    Ok(FrequencyResponse {
        frequency_hz: frequency_hz.to_vec(),
        h,
    })
}

/// `H(jw)` at each frequency for a model whose sizes are known at run time: one `n x c`
/// complex matrix per frequency (see [`FrequencyResponse`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynFrequencyResponse {
    /// Frequencies, Hz (strictly increasing, positive).
    pub frequency_hz: Vec<f64>,
    /// Coordinate response per unit base acceleration.
    pub h: Vec<DMatrix<Complex<f64>>>,
}

/// [`frequency_response`] of a [`DynLinearization`] with the `n x n` damping matrix `c`
/// (C0, or a matrix from [`super::modal::damping_matrix_dyn`]).
pub fn frequency_response_dyn(
    lin: &DynLinearization,
    c: &DMatrix<f64>,
    frequency_hz: &[f64],
) -> Result<DynFrequencyResponse, AnalysisError> {
    let (n, nc) = (lin.dof(), lin.channels());
    if c.shape() != (n, n) || lin.k0.shape() != (n, n) || lin.b0.nrows() != n {
        return Err(AnalysisError::Invalid(format!(
            "the damping matrix is {}x{} for a {n}-coordinate linearization",
            c.nrows(),
            c.ncols()
        )));
    }
    let system = System {
        n,
        c: nc,
        m0: lin.m0.as_slice(),
        k0: lin.k0.as_slice(),
        damping: c.as_slice(),
        b0: lin.b0.as_slice(),
    };
    system.check(frequency_hz)?;
    let zero = Complex::new(0.0, 0.0);
    let mut a = vec![zero; n * n];
    let mut b = vec![zero; n * nc];
    let mut h = Vec::with_capacity(frequency_hz.len());
    for &f in frequency_hz {
        system.solve(f, &mut a, &mut b)?;
        h.push(DMatrix::from_fn(n, nc, |i, j| b[i * nc + j]));
    }
    Ok(DynFrequencyResponse {
        frequency_hz: frequency_hz.to_vec(),
        h,
    })
}

/// The matrices of `-(K0 - w^2 M0 + j w C) H = B0`, column-major as nalgebra stores them.
struct System<'a> {
    n: usize,
    c: usize,
    m0: &'a [f64],
    k0: &'a [f64],
    damping: &'a [f64],
    b0: &'a [f64],
}

impl System<'_> {
    /// The grid and the matrices, checked once for every frequency.
    fn check(&self, frequency_hz: &[f64]) -> Result<(), AnalysisError> {
        check_frequencies(frequency_hz)?;
        let finite = self
            .m0
            .iter()
            .chain(self.k0)
            .chain(self.damping)
            .chain(self.b0);
        if !finite.into_iter().all(|v| v.is_finite()) {
            return Err(AnalysisError::NonFinite("the linear matrices"));
        }
        Ok(())
    }

    /// `H(j 2 pi f)` into `b` (row-major `n x c`), with `a` (`n x n`) as work space.
    fn solve(
        &self,
        f: f64,
        a: &mut [Complex<f64>],
        b: &mut [Complex<f64>],
    ) -> Result<(), AnalysisError> {
        let (n, nc) = (self.n, self.c);
        let w = 2.0 * std::f64::consts::PI * f;
        for i in 0..n {
            for j in 0..n {
                let k = i + j * n;
                a[i * n + j] = Complex::new(self.k0[k] - w * w * self.m0[k], w * self.damping[k]);
            }
            for j in 0..nc {
                b[i * nc + j] = Complex::new(-self.b0[i + j * n], 0.0);
            }
        }
        if solve_complex_rows(a, n, b, nc) {
            Ok(())
        } else {
            Err(AnalysisError::Invalid(format!(
                "the dynamic stiffness is singular at {f} Hz (an undamped resonance on the grid)"
            )))
        }
    }
}

impl<const N: usize, const C: usize> FrequencyResponse<N, C> {
    /// The response of coordinate `i` to channel `j` at every frequency.
    pub fn series(&self, i: usize, j: usize) -> Vec<Complex<f64>> {
        self.h.iter().map(|m| m[(i, j)]).collect()
    }

    /// Transmissibility from base acceleration to the model's output accelerations.
    pub fn transmissibility<const K: usize>(
        &self,
        out: &OutputLinearization<N, C, K>,
    ) -> Vec<SMatrix<Complex<f64>, K, C>> {
        self.frequency_hz
            .iter()
            .zip(&self.h)
            .map(|(&f, h)| {
                let w = 2.0 * std::f64::consts::PI * f;
                let g = SMatrix::<Complex<f64>, K, N>::from_fn(|i, j| {
                    Complex::new(
                        out.a_q[(i, j)] - w * w * out.a_qdd[(i, j)],
                        w * out.a_qd[(i, j)],
                    )
                });
                g * h + out.a_base.map(|v| Complex::new(v, 0.0))
            })
            .collect()
    }
}

impl DynFrequencyResponse {
    /// The response of coordinate `i` to channel `j` at every frequency (`None` out of range).
    pub fn series(&self, i: usize, j: usize) -> Option<Vec<Complex<f64>>> {
        self.h.iter().map(|m| m.get((i, j)).copied()).collect()
    }

    /// Transmissibility from base acceleration to the output accelerations, `k x c` per
    /// frequency; `None` if `out` does not belong to this response's model (sizes differ).
    pub fn transmissibility(
        &self,
        out: &DynOutputLinearization,
    ) -> Option<Vec<DMatrix<Complex<f64>>>> {
        let (n, c) = self
            .h
            .first()
            .map_or((out.a_q.ncols(), out.a_base.ncols()), |h| h.shape());
        if out.a_q.ncols() != n || out.a_base.ncols() != c {
            return None;
        }
        let k = out.outputs();
        Some(
            self.frequency_hz
                .iter()
                .zip(&self.h)
                .map(|(&f, h)| {
                    let w = 2.0 * std::f64::consts::PI * f;
                    let g = DMatrix::from_fn(k, n, |i, j| {
                        Complex::new(
                            out.a_q[(i, j)] - w * w * out.a_qdd[(i, j)],
                            w * out.a_qd[(i, j)],
                        )
                    });
                    g * h + out.a_base.map(|v| Complex::new(v, 0.0))
                })
                .collect(),
        )
    }
}

/// Magnitude, phase (degrees), real and imaginary part of a complex series.
pub fn components(z: &[Complex<f64>]) -> Vec<[f64; 4]> {
    z.iter()
        .map(|v| [v.norm(), v.arg().to_degrees(), v.re, v.im])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::ThetaH1;
    use crate::Model;
    use nalgebra::SVector;

    fn oscillator() -> Linearization<1, 1> {
        Linearization {
            m0: SMatrix::<f64, 1, 1>::new(2.0),
            c0: SMatrix::<f64, 1, 1>::new(0.0),
            k0: SMatrix::<f64, 1, 1>::new(800.0),
            b0: SMatrix::<f64, 1, 1>::new(2.0),
            r0: SVector::<f64, 1>::zeros(),
        }
    }

    #[test]
    fn one_dof_frf_is_exact() {
        // m x'' + c x' + k x + m a = 0: H = -m / (k - w^2 m + j w c).
        let lin = oscillator();
        let c = SMatrix::<f64, 1, 1>::new(8.0);
        let f = linear_grid(0.5, 10.0, 50);
        let frf = frequency_response(&lin, &c, &f).unwrap();
        for (k, &fk) in f.iter().enumerate() {
            let w = 2.0 * std::f64::consts::PI * fk;
            let exact = Complex::new(-2.0, 0.0) / Complex::new(800.0 - w * w * 2.0, w * 8.0);
            assert!((frf.h[k][(0, 0)] - exact).norm() < 1e-14 * exact.norm().max(1.0));
        }
    }

    #[test]
    fn transmissibility_of_the_1dof_head_matches_the_closed_form_at_low_frequency() {
        let p = crate::models::ThetaH1Parameters {
            m_h: 6.3,
            len_h: 0.04,
            i_yy_p: 0.03,
            beta_theta_h: 40.0,
            g: 9.81,
        };
        let q0 = SVector::<f64, 1>::new(0.0);
        let lin = ThetaH1::linearize(&p, &q0);
        let out = ThetaH1::linearize_outputs(&p, &q0);
        let frf = frequency_response(&lin, &lin.c0, &[0.01]).unwrap();
        let t = frf.transmissibility(&out);
        // Upright: the head CG's z acceleration follows the base z exactly.
        let z_out = ThetaH1::OUTPUTS
            .iter()
            .position(|n| *n == "head.z")
            .unwrap();
        let z_in = ThetaH1::CHANNELS.iter().position(|n| *n == "z").unwrap();
        assert!((t[0][(z_out, z_in)] - Complex::new(1.0, 0.0)).norm() < 1e-9);
        // Far below resonance the x transmissibility is 1 as well.
        let x_out = ThetaH1::OUTPUTS
            .iter()
            .position(|n| *n == "head.x")
            .unwrap();
        let x_in = ThetaH1::CHANNELS.iter().position(|n| *n == "x").unwrap();
        assert!((t[0][(x_out, x_in)] - Complex::new(1.0, 0.0)).norm() < 1e-3);
    }

    #[test]
    fn bad_grids_are_typed_errors() {
        let lin = oscillator();
        let c = SMatrix::<f64, 1, 1>::zeros();
        for bad in [
            vec![],
            vec![1.0, 1.0],
            vec![2.0, 1.0],
            vec![-1.0],
            vec![f64::NAN],
        ] {
            assert!(matches!(
                frequency_response(&lin, &c, &bad),
                Err(AnalysisError::Invalid(_))
            ));
        }
        // Exactly at the undamped resonance: a clear error, not infinity.
        let wn = 20.0 / (2.0 * std::f64::consts::PI);
        assert!(frequency_response(&lin, &c, &[wn]).is_err());
    }
}
