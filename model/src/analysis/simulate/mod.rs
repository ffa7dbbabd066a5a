//! Nonlinear time simulation under prescribed base motion.
//!
//! [`simulate`] integrates the full nonlinear equations of motion of any generated
//! [`Model`](crate::Model) with the state `(q, q')` and the accelerations of
//! [`Model::accelerations`](crate::Model::accelerations) (a checked Cholesky solve of
//! `M(q) q'' = -rest`), using
//! `ode_solvers`' Dopri5: the adaptive explicit Dormand-Prince 5(4) pair with its order-4
//! dense output, evaluated at a uniform grid of output times. At every output time the
//! trajectory holds `q`, `q'`, `q''`, the energies and the model's named outputs.
//!
//! The base motion is one [`Channel`] per excitation channel of the model: at rest, a sine, a
//! linear chirp, or a sampled acceleration [`Record`].
//!
//! ```
//! use model::analysis::simulate::{simulate, BaseMotion, Channel, SimulationOptions};
//! use model::models::{ThetaH1, ThetaH1Parameters};
//! use nalgebra::SVector;
//!
//! // Upright head on a stiff flexion spring (natural frequency about 5 Hz).
//! let p = ThetaH1Parameters { m_h: 6.3, len_h: 0.045, i_yy_p: 0.035, beta_theta_h: 50.0, g: 9.81 };
//! // Base x: a 1 Hz sine of 1 cm amplitude; base z at rest.
//! let base = BaseMotion { channels: [Channel::sine(0.01, 1.0, 0.0)?, Channel::Zero] };
//! let opts = SimulationOptions { t_end: 2.0, ..SimulationOptions::default() };
//! let traj = simulate::<ThetaH1, 1, 2, 3>(&p, SVector::zeros(), SVector::zeros(), &base, &opts)?;
//! assert_eq!(traj.len(), 2001); // 0, 1 ms, ..., 2 s
//! // Quasi-static flexion m L A w^2 / (beta - m g L) = 2.4 mrad, plus the free vibration
//! // started from rest.
//! let peak = traj.q.iter().fold(0.0f64, |m, q| m.max(q[0].abs()));
//! assert!(peak > 2e-3 && peak < 4e-3, "{peak}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! One concept per file: `excitation` (channels and base motion), `record` (sampled
//! acceleration records and their CSV), `options`, `integration` (the Dopri5 driver and the
//! trajectory it returns) and `error`; everything is re-exported here.

mod error;
mod excitation;
mod integration;
mod options;
mod record;

pub use error::SimulationError;
pub use excitation::{BaseMotion, Channel, ChannelError, DynBaseMotion};
pub use integration::{simulate, simulate_dyn, DynTrajectory, SolverStats, Trajectory};
pub use options::{SimulationOptions, MAX_SAMPLES};
pub use record::Record;

/// Helpers shared by the tests of the simulation.
#[cfg(test)]
mod test_support {
    use super::SimulationOptions;
    use crate::models::ThetaH1Parameters;

    /// Upright is the equilibrium: beta = 50 > m g L = 2.78 N m/rad.
    pub fn theta_h1() -> ThetaH1Parameters {
        ThetaH1Parameters {
            m_h: 6.3,
            len_h: 0.045,
            i_yy_p: 0.035,
            beta_theta_h: 50.0,
            g: 9.81,
        }
    }

    pub fn opts(t_end: f64) -> SimulationOptions {
        SimulationOptions {
            t_end,
            ..SimulationOptions::default()
        }
    }

    /// Largest deviation of `d/dt f` (central difference) from `df` over `times`, relative to
    /// the largest `|df|`.
    pub fn derivative_error(f: impl Fn(f64) -> f64, df: impl Fn(f64) -> f64, times: &[f64]) -> f64 {
        let h = 1e-6;
        let scale = times.iter().map(|&t| df(t).abs()).fold(0.0, f64::max);
        times
            .iter()
            .map(|&t| ((f(t + h) - f(t - h)) / (2.0 * h) - df(t)).abs())
            .fold(0.0, f64::max)
            / scale
    }
}
