//! The spectral estimator checked end to end: a damped pendulum on a moving base is simulated
//! with its full nonlinear equations under band-limited random base acceleration, and the H1
//! estimate of base acceleration -> angle equals the analytic frequency response of the
//! Jacobian linearization, to the random and resolution errors of the estimate.

use model::analysis::frf::frequency_response;
use model::analysis::simulate::{simulate, BaseMotion, Channel, Record, SimulationOptions};
use model::analysis::spectra::{band_limited_noise, cross_spectra, WelchOptions};
use model::lagrangian;
use nalgebra::SVector;

lagrangian! {
    /// A damped, spring-loaded pendulum hanging from a base moving in x.
    DampedPendulum {
        coordinates { theta }
        parameters { m > 0, l > 0, k >= 0, c >= 0, g >= 0 }
        excitation { x }
        let bob = [x + l * sin(theta), 0, -l * cos(theta)];
        kinetic = m / 2 * dot(dt(bob), dt(bob));
        potential = m * g * bob.z + k / 2 * theta^2;
        dissipation = c / 2 * dt(theta)^2;
    }
}

#[test]
fn h1_of_a_random_simulation_matches_the_analytic_frf() {
    let p: DampedPendulumParameters = DampedPendulumRequired {
        m: 1.0,
        l: 0.5,
        k: 80.0,
        c: 0.8,
        g: 9.81,
    }
    .into();
    let fs = 100.0;
    let n = 40_000;
    let acc = band_limited_noise(n, fs, 0.5, 12.0, 0.5, 2026).unwrap();
    let record = Record::uniform(0.0, 1.0 / fs, acc.clone()).unwrap();
    let base = BaseMotion {
        channels: [Channel::Record(record)],
    };
    let opts = SimulationOptions {
        t_end: (n - 1) as f64 / fs,
        output_step: 1.0 / fs,
        ..SimulationOptions::default()
    };
    let zero = SVector::<f64, 1>::zeros();
    let traj = simulate::<DampedPendulum, 1, 1, 0>(&p, zero, zero, &base, &opts).unwrap();
    let theta: Vec<f64> = traj.q.iter().map(|q| q[0]).collect();
    assert_eq!(theta.len(), acc.len());
    let max_angle = theta.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(
        max_angle < 0.05,
        "small motion keeps the response linear: {max_angle}"
    );
    let s = cross_spectra(&acc, &theta, fs, &WelchOptions::new(1024)).unwrap();
    let lin = DampedPendulum::linearize(&p, &zero);
    let band: Vec<usize> = (0..s.frequency.len())
        .filter(|&i| s.frequency[i] >= 1.0 && s.frequency[i] <= 10.0)
        .collect();
    let freqs: Vec<f64> = band.iter().map(|&i| s.frequency[i]).collect();
    let frf = frequency_response(&lin, &lin.c0, &freqs).unwrap();
    // The resonance of the linearization: f_n and the half-power bandwidth 2 zeta f_n.
    let (m0, c0, k0) = (lin.m0[(0, 0)], lin.c0[(0, 0)], lin.k0[(0, 0)]);
    let f_n = (k0 / m0).sqrt() / (2.0 * std::f64::consts::PI);
    let bandwidth = c0 / (2.0 * (k0 * m0).sqrt()) * 2.0 * f_n;
    let (mut worst_off, mut worst_near): (f64, f64) = (0.0, 0.0);
    for (k, &i) in band.iter().enumerate() {
        // The simulation integrates the record's piecewise-linear interpolant, whose
        // spectrum is the samples' times sinc^2(f / fs) (3% at 10 Hz): the estimate is of
        // H(f) sinc^2(f / fs).
        let x = std::f64::consts::PI * s.frequency[i] / fs;
        let h = frf.h[k][(0, 0)] * (x.sin() / x).powi(2);
        let err = (s.h1[i] - h).norm() / h.norm();
        if (s.frequency[i] - f_n).abs() <= bandwidth {
            worst_near = worst_near.max(err);
        } else {
            worst_off = worst_off.max(err);
        }
        assert!(
            s.coherence[i] > 0.95,
            "coherence {} at {} Hz",
            s.coherence[i],
            s.frequency[i]
        );
    }
    println!(
        "worst relative error of H1 in 1-10 Hz: {worst_off:.4} off, {worst_near:.4} within \
         {bandwidth:.2} Hz of f_n = {f_n:.2} Hz"
    );
    // Off the resonance the error is the random error of H1 averaged over the
    // (40000 - 1024) / 512 + 1 = 77 Hann segments: sqrt(1 - coh) / (sqrt(coh) sqrt(2 * 77))
    // <= 0.007 at the coherence there (>= 0.993), so 3 sigma = 2% (observed 1.3%). It still
    // admits a gain error (B0 or K0 off the resonance) of 2%; the former 8% admitted 8%.
    assert!(
        worst_off < 0.02,
        "H1 vs analytic FRF off the resonance: worst relative error {worst_off}"
    );
    // Within a half-power bandwidth of f_n the Hann window's resolution bias adds
    // (1.5 fs / 1024 / bandwidth)^2 / 3 ~ 3% (0.15 Hz against 0.51 Hz), and the coherence
    // drops to 0.96 (random error 3 sigma ~ 5%); observed 4.8%. With both bounds, an FRF
    // with 8% more damping, 0.6% more stiffness (f_n 0.3% higher) or 5% more gain fails
    // (each tried); the former single 8% bound, without the sinc^2, passed the first two.
    assert!(
        worst_near < 0.06,
        "H1 vs analytic FRF at the resonance: worst relative error {worst_near}"
    );
}
