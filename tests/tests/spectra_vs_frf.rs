//! The spectral estimator checked end to end: a damped pendulum on a moving base is simulated
//! with its full nonlinear equations under band-limited random base acceleration, and the H1
//! estimate of base acceleration -> angle equals the analytic frequency response of the
//! Jacobian linearization.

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
    let mut worst: f64 = 0.0;
    for (k, &i) in band.iter().enumerate() {
        let h = frf.h[k][(0, 0)];
        let err = (s.h1[i] - h).norm() / h.norm();
        worst = worst.max(err);
        assert!(
            s.coherence[i] > 0.95,
            "coherence {} at {} Hz",
            s.coherence[i],
            s.frequency[i]
        );
    }
    println!("worst relative error of H1 in 1-10 Hz: {worst:.4}");
    assert!(
        worst < 0.08,
        "H1 vs analytic FRF: worst relative error {worst}"
    );
}
