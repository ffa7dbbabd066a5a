//! The peak of a transmissibility magnitude over a band, and its parameter sensitivities by
//! the envelope theorem.
//!
//! Let `m(f, p) = |T_oc(j 2 pi f; p)|` for one output `o` and channel `c`, and `f*(p)` its
//! largest interior maximum in the band, where `dm/df (f*) = 0`. Then
//!
//! ```text
//! d m(f*(p), p) / dp  =  dm/dp (f*, p)  +  dm/df (f*) df*/dp  =  dm/dp (f*, p)
//! ```
//!
//! (the envelope theorem): the peak's magnitude moves as the magnitude at the fixed frequency
//! `f*`, exactly, from [`super::frf::transmissibility_sensitivity`]. The peak's frequency
//! moves by the implicit function theorem on `dm/df (f*(p), p) = 0`:
//!
//! ```text
//! d f*/dp = - (d^2 m / df dp) / (d^2 m / df^2)
//! ```
//!
//! `dm/df` is exact: `dm/df = Re(conj(T) dT/df) / |T|` with `dT/dw = dG/dw H + G dH/dw`,
//! `dH/dw = -A^-1 (dA/dw) H`, `dA/dw = -2 w M0 + j C`, `dG/dw = -2 w A_qdd + j A_qd` (the
//! notation of [`super::frf`]). The peak is located by bisection on the sign of the exact
//! `dm/df` between the grid points either side of the grid's maximum, to a bracket of
//! `1e-13 f*`; [`PeakSensitivity::slope_at_peak`] reports what is left of `dm/df` there (the
//! premise of the envelope theorem, checked by the tests). The two second derivatives are
//! central differences in `f` alone of the exact `dm/df` and `dm/dp`, with the step
//! [`PEAK_FREQUENCY_STEP`]` f*`: near a resonance `m` varies on the relative scale of the
//! damping ratio `zeta`, so their truncation error is ~`(1e-5 / zeta)^2` relative (3e-9 at
//! `zeta = 0.19`) and their rounding ~`1e-16 / 1e-5`; `d f*/dp` inherits that accuracy.

use nalgebra::{Complex, DMatrix};

use super::error::SensitivityError;
use super::frf::{response_sensitivity_with_dyn, transmissibility_sensitivity_dyn};
use super::modal_damping::damping_sensitivity_dyn;
use super::sizes;
use crate::analysis::modal::Damping;
use crate::analysis::AnalysisError;
use crate::dynamic::{DynLinearization, DynOutputLinearization};
use crate::runtime::{Linearization, OutputLinearization};

/// The relative frequency step of the central differences in `f` (see the module
/// documentation).
pub const PEAK_FREQUENCY_STEP: f64 = 1e-5;

/// A transmissibility peak and its sensitivities in each of `p` parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakSensitivity {
    /// The peak's frequency `f*`, Hz.
    pub frequency_hz: f64,
    /// The peak magnitude `|T(f*)|` (dimensionless for an acceleration ratio).
    pub magnitude: f64,
    /// `d|T(f*)|/dp_k` (envelope theorem: the partial at fixed `f*`), per unit of the
    /// parameter, `p` entries.
    pub d_magnitude: Vec<f64>,
    /// `d f*/dp_k`, Hz per unit of the parameter, `p` entries.
    pub d_frequency_hz: Vec<f64>,
    /// `d|T|/df` at the located `f*`, 1/Hz: zero up to the bisection's bracket, the premise
    /// of the envelope theorem.
    pub slope_at_peak: f64,
    /// `d^2|T|/df^2` at `f*`, 1/Hz^2 (negative at a maximum).
    pub curvature: f64,
    /// The next interior local maximum in the order of the [`PeakChoice`] (frequency in Hz,
    /// magnitude), if any. For [`PeakChoice::Largest`], when it is nearly as high the peak
    /// can jump to it under a small parameter change, where `|T(f*)|` is continuous but not
    /// differentiable: compare the gap with the derivatives.
    pub runner_up: Option<(f64, f64)>,
}

/// Which interior local maximum of `|T|` is "the peak".
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PeakChoice {
    /// The largest (the band's supremum when it is interior).
    Largest,
    /// The one nearest to this frequency, Hz (e.g. a mode's resonance).
    Nearest(f64),
}

/// `T_oc` and `dT_oc/df` at `f` for damping matrix `c` (sizes checked by the caller).
fn value_and_slope(
    lin: &DynLinearization,
    c: &DMatrix<f64>,
    out: &DynOutputLinearization,
    (o, ch): (usize, usize),
    frequency_hz: f64,
) -> Result<(Complex<f64>, Complex<f64>), SensitivityError> {
    let n = lin.dof();
    let two_pi = 2.0 * std::f64::consts::PI;
    let w = two_pi * frequency_hz;
    let j = Complex::new(0.0, 1.0);
    let a = DMatrix::<Complex<f64>>::from_fn(n, n, |r, s| {
        Complex::new(lin.k0[(r, s)] - w * w * lin.m0[(r, s)], w * c[(r, s)])
    });
    let da = DMatrix::<Complex<f64>>::from_fn(n, n, |r, s| {
        Complex::new(-2.0 * w * lin.m0[(r, s)], 0.0) + j * c[(r, s)]
    });
    let b = DMatrix::<Complex<f64>>::from_fn(n, 1, |r, _| (-lin.b0[(r, ch)]).into());
    let singular = || {
        SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "the dynamic stiffness is singular at {frequency_hz} Hz (an undamped resonance)"
        )))
    };
    let lu = a.lu();
    let h = lu.solve(&b).ok_or_else(singular)?;
    let dh = lu.solve(&(-(&da * &h))).ok_or_else(singular)?;
    let (mut t, mut dt) = (
        Complex::new(out.a_base[(o, ch)], 0.0),
        Complex::new(0.0, 0.0),
    );
    for r in 0..n {
        let g = Complex::new(
            out.a_q[(o, r)] - w * w * out.a_qdd[(o, r)],
            w * out.a_qd[(o, r)],
        );
        let dg = Complex::new(-2.0 * w * out.a_qdd[(o, r)], out.a_qd[(o, r)]);
        t += g * h[r];
        dt += dg * h[r] + g * dh[r];
    }
    if !(t.re.is_finite() && t.im.is_finite() && dt.re.is_finite() && dt.im.is_finite()) {
        return Err(singular());
    }
    Ok((t, dt * two_pi))
}

/// `d|T|/df` from `T` and `dT/df`.
fn magnitude_slope(t: Complex<f64>, dt: Complex<f64>) -> f64 {
    (t.conj() * dt).re / t.norm()
}

/// An interior maximum of `|T_oc|` (the largest, or the one nearest a frequency: `choice`)
/// located on `points` equally spaced frequencies from `band.0` to `band.1` Hz, every grid
/// maximum refined before they are compared, with its sensitivities (see the module
/// documentation).
/// `output` and `channel` index the rows and columns of the transmissibility
/// ([`crate::analysis::frf::FrequencyResponse::transmissibility`]); `d` and `d_out` are the
/// derivatives of `lin` and `out` in `p` parameters (partial, or total ones from
/// [`super::total`]). The peak's sensitivities are the envelope theorem's and the implicit
/// function theorem's,
///
/// ```text
/// d|T(f*)|/dp_k = Re(conj(T) dT/dp_k) / |T|  at fixed f*,
/// d f*/dp_k     = -(d^2|T|/df dp_k) / (d^2|T|/df^2)
/// ```
///
/// # Errors
/// A bad band or index, sizes that do not agree, a maximum on the band's edge (no stationary
/// point, so the envelope theorem does not apply: widen the band), and the errors of
/// [`damping_sensitivity_dyn`].
pub fn transmissibility_peak_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    out: &DynOutputLinearization,
    d_out: &[DynOutputLinearization],
    damping: Damping,
    (output, channel): (usize, usize),
    (band, points, choice): ((f64, f64), usize, PeakChoice),
) -> Result<PeakSensitivity, SensitivityError> {
    let (n, channels) = sizes::linearizations(lin, d)?;
    let outputs = sizes::outputs(out, d_out, (n, channels, d.len()))?;
    let invalid = |m: String| SensitivityError::Analysis(AnalysisError::Invalid(m));
    if output >= outputs || channel >= channels {
        return Err(invalid(format!(
            "output {output} / channel {channel} out of range ({outputs} outputs, {channels} \
             channels)"
        )));
    }
    if !(band.0.is_finite() && band.1.is_finite() && band.0 > 0.0 && band.1 > band.0) {
        return Err(invalid(format!(
            "a peak's band needs 0 < low < high, got {} to {} Hz",
            band.0, band.1
        )));
    }
    if points < 3 {
        return Err(invalid(format!(
            "a peak search needs at least 3 frequencies, got {points}"
        )));
    }
    let (c, dc) = damping_sensitivity_dyn(lin, d, damping)?;
    let at = |f: f64| value_and_slope(lin, &c, out, (output, channel), f);
    let grid: Vec<f64> = (0..points)
        .map(|i| band.0 + (band.1 - band.0) * i as f64 / (points - 1) as f64)
        .collect();
    let magnitudes: Vec<f64> = grid
        .iter()
        .map(|&f| Ok(at(f)?.0.norm()))
        .collect::<Result<_, SensitivityError>>()?;
    // Bisection on the sign of the exact slope: positive before a peak, negative after.
    let slope = |f: f64| -> Result<f64, SensitivityError> {
        let (t, dt) = at(f)?;
        Ok(magnitude_slope(t, dt))
    };
    let refine = |k: usize| -> Result<(f64, f64), SensitivityError> {
        let (mut lo, mut hi) = (grid[k - 1], grid[k + 1]);
        if !(slope(lo)? > 0.0 && slope(hi)? < 0.0) {
            return Err(invalid(format!(
                "|T| has no single maximum between {lo} and {hi} Hz (two peaks closer than \
                 the grid): raise the number of points"
            )));
        }
        while hi - lo > 1e-13 * hi {
            let mid = 0.5 * (lo + hi);
            if slope(mid)? > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let f = 0.5 * (lo + hi);
        Ok((f, at(f)?.0.norm()))
    };
    // Every interior local maximum of the grid, refined: a coarse grid can rank two nearly
    // equal maxima wrongly, so they are compared after refinement.
    let mut maxima = Vec::new();
    for k in 1..points - 1 {
        if magnitudes[k] > magnitudes[k - 1] && magnitudes[k] >= magnitudes[k + 1] {
            maxima.push(refine(k)?);
        }
    }
    let edge = magnitudes[0].max(magnitudes[points - 1]);
    let top = maxima.iter().map(|m| m.1).fold(f64::NEG_INFINITY, f64::max);
    if maxima.is_empty() || (choice == PeakChoice::Largest && edge > top) {
        let at_edge = if magnitudes[0] >= magnitudes[points - 1] {
            grid[0]
        } else {
            grid[points - 1]
        };
        return Err(invalid(format!(
            "the largest |T| in {} to {} Hz is at the band's edge ({at_edge} Hz): it is not a \
             stationary peak, so it has no envelope-theorem sensitivity; widen the band",
            band.0, band.1
        )));
    }
    let key = |m: &(f64, f64)| match choice {
        PeakChoice::Largest => -m.1,
        PeakChoice::Nearest(f) => (m.0 - f).abs(),
    };
    maxima.sort_by(|a, b| key(a).total_cmp(&key(b)));
    let runner_up = maxima.get(1).copied();
    let f_star = maxima[0].0;
    let d_mag = |f: f64| -> Result<(f64, Vec<f64>), SensitivityError> {
        let r = response_sensitivity_with_dyn(lin, d, &c, &dc, f)?;
        let (t, d_t) = transmissibility_sensitivity_dyn(&r, out, d_out)?;
        let z = t[(output, channel)];
        Ok((
            z.norm(),
            d_t.iter()
                .map(|dt| (z.conj() * dt[(output, channel)]).re / z.norm())
                .collect(),
        ))
    };
    let (magnitude, d_magnitude) = d_mag(f_star)?;
    let h = PEAK_FREQUENCY_STEP * f_star;
    let curvature = (slope(f_star + h)? - slope(f_star - h)?) / (2.0 * h);
    let (up, down) = (d_mag(f_star + h)?.1, d_mag(f_star - h)?.1);
    let d_frequency_hz = up
        .iter()
        .zip(&down)
        .map(|(u, w)| -((u - w) / (2.0 * h)) / curvature)
        .collect();
    Ok(PeakSensitivity {
        runner_up,
        frequency_hz: f_star,
        magnitude,
        d_magnitude,
        d_frequency_hz,
        slope_at_peak: slope(f_star)?,
        curvature,
    })
}

/// [`transmissibility_peak_sensitivity_dyn`] of a fixed-size linearization and output
/// linearization with their derivatives in `P` parameters.
pub fn transmissibility_peak_sensitivity<
    const N: usize,
    const C: usize,
    const K: usize,
    const P: usize,
>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    out: &OutputLinearization<N, C, K>,
    d_out: &[OutputLinearization<N, C, K>; P],
    damping: Damping,
    io: (usize, usize),
    search: ((f64, f64), usize, PeakChoice),
) -> Result<PeakSensitivity, SensitivityError> {
    transmissibility_peak_sensitivity_dyn(
        &DynLinearization::from(lin),
        &sizes::dynamic(d),
        &DynOutputLinearization::from(out),
        &sizes::dynamic_outputs(d_out),
        damping,
        io,
        search,
    )
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;
    use crate::models::{HeadNeck4, HeadNeck4Parameters};
    use crate::ParameterSet;
    use nalgebra::Vector4;

    fn peak_of(p: &HeadNeck4Parameters, q0: &Vector4<f64>, damping: Damping) -> PeakSensitivity {
        let (lin, d) = HeadNeck4::linearize_with_sensitivities(p, q0);
        let (out, d_out) = HeadNeck4::linearize_outputs_with_sensitivities(p, q0);
        let io = (HeadNeck4::OUTPUT_HEAD_X, HeadNeck4::CHANNEL_X);
        transmissibility_peak_sensitivity(
            &lin,
            &d,
            &out,
            &d_out,
            damping,
            io,
            ((0.2, 25.0), 400, PeakChoice::Largest),
        )
        .unwrap()
    }

    /// The envelope theorem's premise and both derivatives against central differences of
    /// the re-located peak, for every parameter, under modal and Rayleigh damping. The
    /// parameter step `1e-4` of its size moves the peak by ~`1e-4 f*`, far above the
    /// bisection's `1e-13`; truncation ~`(1e-4 / zeta)^2 ~ 3e-7` relative at `zeta = 0.19`.
    /// The tolerance `1e-5 (value / s + |derivative|)` is above both and below any wrong
    /// term (a missing `dm/df df*/dp` term would be of the size of the derivative).
    #[test]
    fn peak_sensitivities_are_central_differences_of_the_relocated_peak() {
        let p = HeadNeck4Parameters::representative();
        let q0 = Vector4::new(0.1, 0.05, 0.15, 0.05);
        for damping in [
            Damping::Modal { ratio: 0.19 },
            Damping::Rayleigh {
                alpha: 0.8,
                beta: 0.004,
            },
        ] {
            let s = peak_of(&p, &q0, damping);
            assert!(s.curvature < 0.0, "{damping:?}: a maximum");
            assert!(
                s.slope_at_peak.abs() <= 1e-9 * s.magnitude / s.frequency_hz,
                "{damping:?}: d|T|/df at the peak is {:e}",
                s.slope_at_peak
            );
            for (k, name) in HeadNeck4Parameters::NAMES.iter().enumerate() {
                let v = p.value(k).unwrap();
                let sk = v.abs().max(1e-3);
                let h = 1e-4 * sk;
                let (mut up, mut down) = (p, p);
                up.set(name, v + h).unwrap();
                down.set(name, v - h).unwrap();
                let (a, b) = (peak_of(&up, &q0, damping), peak_of(&down, &q0, damping));
                let fd_mag = (a.magnitude - b.magnitude) / (2.0 * h);
                let fd_f = (a.frequency_hz - b.frequency_hz) / (2.0 * h);
                let tol_mag = 1e-5 * (s.magnitude / sk + s.d_magnitude[k].abs());
                let tol_f = 1e-5 * (s.frequency_hz / sk + s.d_frequency_hz[k].abs());
                assert!(
                    (fd_mag - s.d_magnitude[k]).abs() <= tol_mag,
                    "{damping:?} d|T*|/d{name}: {} vs {fd_mag}",
                    s.d_magnitude[k]
                );
                assert!(
                    (fd_f - s.d_frequency_hz[k]).abs() <= tol_f,
                    "{damping:?} df*/d{name}: {} vs {fd_f}",
                    s.d_frequency_hz[k]
                );
            }
        }
    }

    #[test]
    fn an_edge_maximum_and_bad_bands_are_errors() {
        let p = HeadNeck4Parameters::representative();
        let q0 = Vector4::new(0.1, 0.05, 0.15, 0.05);
        let (lin, d) = HeadNeck4::linearize_with_sensitivities(&p, &q0);
        let (out, d_out) = HeadNeck4::linearize_outputs_with_sensitivities(&p, &q0);
        let io = (HeadNeck4::OUTPUT_HEAD_X, HeadNeck4::CHANNEL_X);
        let modal = Damping::Modal { ratio: 0.19 };
        let run = |band, points| {
            transmissibility_peak_sensitivity(
                &lin,
                &d,
                &out,
                &d_out,
                modal,
                io,
                (band, points, PeakChoice::Largest),
            )
        };
        let e = run((40.0, 60.0), 50).unwrap_err().to_string();
        assert!(e.contains("band's edge"), "{e}");
        assert!(run((5.0, 1.0), 50).is_err());
        assert!(run((0.2, 25.0), 2).is_err());
        let bad = (HeadNeck4::OUTPUT_HEAD_X, 7);
        assert!(transmissibility_peak_sensitivity(
            &lin,
            &d,
            &out,
            &d_out,
            modal,
            bad,
            ((0.2, 25.0), 50, PeakChoice::Largest)
        )
        .is_err());
    }

    /// The dynamic core gives the fixed-size entry point's bits on HeadNeck4 and HeadNeck6
    /// (head fore-aft per base fore-aft), under modal and Rayleigh damping, for both choices
    /// of the peak.
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        fn check<const N: usize, const C: usize, const K: usize, const P: usize>(
            point: &Point<N, C, K, P>,
            io: (usize, usize),
        ) {
            let dy = point.dynamic();
            let rayleigh = Damping::Rayleigh {
                alpha: 0.8,
                beta: 0.004,
            };
            for damping in [Damping::Modal { ratio: 0.19 }, rayleigh] {
                for choice in [PeakChoice::Largest, PeakChoice::Nearest(2.0)] {
                    let search = ((0.2, 25.0), 120, choice);
                    let fixed = transmissibility_peak_sensitivity(
                        &point.lin,
                        &point.d,
                        &point.out,
                        &point.d_out,
                        damping,
                        io,
                        search,
                    )
                    .unwrap();
                    let dynamic = transmissibility_peak_sensitivity_dyn(
                        &dy.lin, &dy.d, &dy.out, &dy.d_out, damping, io, search,
                    )
                    .unwrap();
                    assert_eq!(bits(&dynamic), bits(&fixed), "{damping:?} {choice:?}");
                    assert_eq!(fixed.d_magnitude.len(), P);
                }
            }
        }
        check(
            &head_neck4_point(),
            (HeadNeck4::OUTPUT_HEAD_X, HeadNeck4::CHANNEL_X),
        );
        check(
            &head_neck6_point(),
            (
                crate::models::HeadNeck6::OUTPUT_HEAD_X,
                crate::models::HeadNeck6::CHANNEL_X,
            ),
        );
    }

    /// Sizes that do not agree, and an output or channel the dynamic model does not have,
    /// are errors, never panics.
    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, d) = chain7(&chain7_parameters());
        let (out, d_out) = chain7_outputs();
        let modal = Damping::Modal { ratio: 0.19 };
        let search = ((0.05, 20.0), 400, PeakChoice::Largest);
        let run = |d: &[DynLinearization], d_out: &[DynOutputLinearization], io| {
            transmissibility_peak_sensitivity_dyn(&lin, d, &out, d_out, modal, io, search)
        };
        assert!(run(&d, &d_out, (0, 0)).is_ok());
        assert!(run(&d, &d_out, (CHAIN, 0)).is_err());
        assert!(run(&d, &d_out, (0, 1)).is_err());
        assert!(run(&d, &d_out[1..], (0, 0)).is_err());
        assert!(run(&d[1..], &d_out, (0, 0)).is_err());
        let mut bad = d_out.clone();
        bad[3].a_qd = DMatrix::zeros(CHAIN, 2);
        assert!(run(&d, &bad, (0, 0)).is_err());
    }
}
