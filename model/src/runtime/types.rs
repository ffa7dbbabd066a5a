//! Plain data returned by generated models.

use nalgebra::{SMatrix, SVector};

/// Prescribed base motion of `C` channels (e.g. x, y, z of the thesis's point O) at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Base<const C: usize> {
    /// Time, for models whose energies name `t`.
    pub time: f64,
    /// Displacement of each channel.
    pub position: [f64; C],
    /// Velocity of each channel.
    pub velocity: [f64; C],
    /// Acceleration of each channel.
    pub acceleration: [f64; C],
}

impl<const C: usize> Base<C> {
    /// The base at rest at the origin.
    pub fn at_rest() -> Self {
        Base {
            time: 0.0,
            position: [0.0; C],
            velocity: [0.0; C],
            acceleration: [0.0; C],
        }
    }

    /// Whether every value is finite.
    pub fn is_finite(&self) -> bool {
        self.time.is_finite()
            && self
                .position
                .iter()
                .chain(&self.velocity)
                .chain(&self.acceleration)
                .all(|v| v.is_finite())
    }
}

/// Energies at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// Kinetic energy `T`.
    pub kinetic: f64,
    /// Potential energy `V`.
    pub potential: f64,
    /// Rayleigh dissipation function `D` (half the dissipated power).
    pub dissipation: f64,
}

/// `M0 dq'' + C0 dq' + K0 dq + B0 a + r0 = 0` about an operating point with the base at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearization<const N: usize, const C: usize> {
    /// Mass matrix.
    pub m0: SMatrix<f64, N, N>,
    /// Damping and gyroscopic matrix.
    pub c0: SMatrix<f64, N, N>,
    /// Stiffness matrix (including the geometric stiffness of gravity).
    pub k0: SMatrix<f64, N, N>,
    /// Input matrix of the base accelerations.
    pub b0: SMatrix<f64, N, C>,
    /// Static residual; zero exactly at a static equilibrium.
    pub r0: SVector<f64, N>,
}

impl<const N: usize, const C: usize> Linearization<N, C> {
    /// Every matrix and `r0` zero (the starting value of generated code that fills in only
    /// the non-zero entries).
    pub fn zeros() -> Self {
        Linearization {
            m0: SMatrix::zeros(),
            c0: SMatrix::zeros(),
            k0: SMatrix::zeros(),
            b0: SMatrix::zeros(),
            r0: SVector::zeros(),
        }
    }
}

/// Output values with their first and second time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs<const K: usize> {
    /// Values.
    pub value: SVector<f64, K>,
    /// First time derivatives.
    pub rate: SVector<f64, K>,
    /// Second time derivatives (absolute accelerations for position outputs).
    pub acceleration: SVector<f64, K>,
}

/// Linearized outputs about an operating point with the base at rest:
/// `acc(out) = A_qdd dq'' + A_qd dq' + A_q dq + A_base a`, `value(out) = value0 + P_q dq +
/// P_base x`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputLinearization<const N: usize, const C: usize, const K: usize> {
    /// Output values at the operating point.
    pub value0: SVector<f64, K>,
    /// d value / d q.
    pub p_q: SMatrix<f64, K, N>,
    /// d value / d base position.
    pub p_base: SMatrix<f64, K, C>,
    /// d acceleration / d q''.
    pub a_qdd: SMatrix<f64, K, N>,
    /// d acceleration / d q'.
    pub a_qd: SMatrix<f64, K, N>,
    /// d acceleration / d q.
    pub a_q: SMatrix<f64, K, N>,
    /// d acceleration / d base acceleration.
    pub a_base: SMatrix<f64, K, C>,
}

impl<const N: usize, const C: usize, const K: usize> OutputLinearization<N, C, K> {
    /// Every entry zero (the starting value of generated code that fills in only the
    /// non-zero entries).
    pub fn zeros() -> Self {
        OutputLinearization {
            value0: SVector::zeros(),
            p_q: SMatrix::zeros(),
            p_base: SMatrix::zeros(),
            a_qdd: SMatrix::zeros(),
            a_qd: SMatrix::zeros(),
            a_q: SMatrix::zeros(),
            a_base: SMatrix::zeros(),
        }
    }
}
