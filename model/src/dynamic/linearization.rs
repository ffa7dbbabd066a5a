//! The linearization, the output linearization and the output values of a model whose sizes
//! are known at run time: [`crate::Linearization`], [`crate::OutputLinearization`] and
//! [`crate::Outputs`] with nalgebra's dynamic matrices, and the exact conversions both ways.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};

use crate::{Linearization, OutputLinearization, Outputs};

/// `M0 dq'' + C0 dq' + K0 dq + B0 a + r0 = 0` about an operating point with the base at rest,
/// for `n` coordinates and `c` excitation channels (see [`Linearization`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynLinearization {
    /// Mass matrix, `n x n`.
    pub m0: DMatrix<f64>,
    /// Damping and gyroscopic matrix, `n x n`.
    pub c0: DMatrix<f64>,
    /// Stiffness matrix (including the geometric stiffness of gravity), `n x n`.
    pub k0: DMatrix<f64>,
    /// Input matrix of the base accelerations, `n x c`.
    pub b0: DMatrix<f64>,
    /// Static residual, `n`; zero exactly at a static equilibrium.
    pub r0: DVector<f64>,
}

impl DynLinearization {
    /// Every matrix and `r0` zero.
    pub fn zeros(n: usize, c: usize) -> Self {
        DynLinearization {
            m0: DMatrix::zeros(n, n),
            c0: DMatrix::zeros(n, n),
            k0: DMatrix::zeros(n, n),
            b0: DMatrix::zeros(n, c),
            r0: DVector::zeros(n),
        }
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.m0.nrows()
    }

    /// Number of excitation channels.
    pub fn channels(&self) -> usize {
        self.b0.ncols()
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        [&self.m0, &self.c0, &self.k0, &self.b0]
            .iter()
            .all(|m| m.iter().all(|v| v.is_finite()))
            && self.r0.iter().all(|v| v.is_finite())
    }

    /// The fixed-size linearization, if the sizes are `N` and `C`.
    pub fn to_fixed<const N: usize, const C: usize>(&self) -> Option<Linearization<N, C>> {
        (self.dof() == N && self.channels() == C && self.b0.nrows() == N).then(|| Linearization {
            m0: SMatrix::from_column_slice(self.m0.as_slice()),
            c0: SMatrix::from_column_slice(self.c0.as_slice()),
            k0: SMatrix::from_column_slice(self.k0.as_slice()),
            b0: SMatrix::from_column_slice(self.b0.as_slice()),
            r0: SVector::from_column_slice(self.r0.as_slice()),
        })
    }

    /// Copies a fixed-size linearization into this one, reusing its storage when the sizes
    /// agree (no allocation in a loop over samples).
    pub fn assign<const N: usize, const C: usize>(&mut self, lin: &Linearization<N, C>) {
        if self.dof() != N || self.channels() != C || self.b0.nrows() != N {
            *self = DynLinearization::zeros(N, C);
        }
        self.m0.copy_from_slice(lin.m0.as_slice());
        self.c0.copy_from_slice(lin.c0.as_slice());
        self.k0.copy_from_slice(lin.k0.as_slice());
        self.b0.copy_from_slice(lin.b0.as_slice());
        self.r0.copy_from_slice(lin.r0.as_slice());
    }
}

impl<const N: usize, const C: usize> From<&Linearization<N, C>> for DynLinearization {
    fn from(lin: &Linearization<N, C>) -> Self {
        let mut d = DynLinearization::zeros(N, C);
        d.assign(lin);
        d
    }
}

/// Linearized outputs about an operating point with the base at rest, for `k` output
/// channels (see [`OutputLinearization`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynOutputLinearization {
    /// Output values at the operating point, `k`.
    pub value0: DVector<f64>,
    /// d value / d q, `k x n`.
    pub p_q: DMatrix<f64>,
    /// d value / d base position, `k x c`.
    pub p_base: DMatrix<f64>,
    /// d acceleration / d q'', `k x n`.
    pub a_qdd: DMatrix<f64>,
    /// d acceleration / d q', `k x n`.
    pub a_qd: DMatrix<f64>,
    /// d acceleration / d q, `k x n`.
    pub a_q: DMatrix<f64>,
    /// d acceleration / d base acceleration, `k x c`.
    pub a_base: DMatrix<f64>,
}

impl DynOutputLinearization {
    /// Every entry zero.
    pub fn zeros(n: usize, c: usize, k: usize) -> Self {
        DynOutputLinearization {
            value0: DVector::zeros(k),
            p_q: DMatrix::zeros(k, n),
            p_base: DMatrix::zeros(k, c),
            a_qdd: DMatrix::zeros(k, n),
            a_qd: DMatrix::zeros(k, n),
            a_q: DMatrix::zeros(k, n),
            a_base: DMatrix::zeros(k, c),
        }
    }

    /// Number of output channels.
    pub fn outputs(&self) -> usize {
        self.value0.len()
    }

    /// The fixed-size output linearization, if the sizes are `N`, `C` and `K`.
    pub fn to_fixed<const N: usize, const C: usize, const K: usize>(
        &self,
    ) -> Option<OutputLinearization<N, C, K>> {
        let sizes_agree = self.value0.len() == K
            && self.p_q.shape() == (K, N)
            && self.p_base.shape() == (K, C)
            && self.a_qdd.shape() == (K, N)
            && self.a_qd.shape() == (K, N)
            && self.a_q.shape() == (K, N)
            && self.a_base.shape() == (K, C);
        sizes_agree.then(|| OutputLinearization {
            value0: SVector::from_column_slice(self.value0.as_slice()),
            p_q: SMatrix::from_column_slice(self.p_q.as_slice()),
            p_base: SMatrix::from_column_slice(self.p_base.as_slice()),
            a_qdd: SMatrix::from_column_slice(self.a_qdd.as_slice()),
            a_qd: SMatrix::from_column_slice(self.a_qd.as_slice()),
            a_q: SMatrix::from_column_slice(self.a_q.as_slice()),
            a_base: SMatrix::from_column_slice(self.a_base.as_slice()),
        })
    }
}

impl<const N: usize, const C: usize, const K: usize> From<&OutputLinearization<N, C, K>>
    for DynOutputLinearization
{
    fn from(o: &OutputLinearization<N, C, K>) -> Self {
        DynOutputLinearization {
            value0: DVector::from_column_slice(o.value0.as_slice()),
            p_q: DMatrix::from_column_slice(K, N, o.p_q.as_slice()),
            p_base: DMatrix::from_column_slice(K, C, o.p_base.as_slice()),
            a_qdd: DMatrix::from_column_slice(K, N, o.a_qdd.as_slice()),
            a_qd: DMatrix::from_column_slice(K, N, o.a_qd.as_slice()),
            a_q: DMatrix::from_column_slice(K, N, o.a_q.as_slice()),
            a_base: DMatrix::from_column_slice(K, C, o.a_base.as_slice()),
        }
    }
}

/// Output values with their first and second time derivatives (see [`Outputs`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynOutputs {
    /// Values.
    pub value: DVector<f64>,
    /// First time derivatives.
    pub rate: DVector<f64>,
    /// Second time derivatives (absolute accelerations for position outputs).
    pub acceleration: DVector<f64>,
}

impl<const K: usize> From<&Outputs<K>> for DynOutputs {
    fn from(o: &Outputs<K>) -> Self {
        DynOutputs {
            value: DVector::from_column_slice(o.value.as_slice()),
            rate: DVector::from_column_slice(o.rate.as_slice()),
            acceleration: DVector::from_column_slice(o.acceleration.as_slice()),
        }
    }
}

impl DynOutputs {
    /// The fixed-size outputs, if there are `K`.
    pub fn to_fixed<const K: usize>(&self) -> Option<Outputs<K>> {
        (self.value.len() == K && self.rate.len() == K && self.acceleration.len() == K).then(|| {
            Outputs {
                value: SVector::from_column_slice(self.value.as_slice()),
                rate: SVector::from_column_slice(self.rate.as_slice()),
                acceleration: SVector::from_column_slice(self.acceleration.as_slice()),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_are_exact_both_ways() {
        let mut lin = Linearization::<2, 3>::zeros();
        lin.m0 = SMatrix::<f64, 2, 2>::new(1.0, 0.25, 0.25, 2.0);
        lin.c0[(0, 1)] = -0.5;
        lin.k0 = SMatrix::<f64, 2, 2>::new(300.0, -1e-17, 3.0, 7.0);
        lin.b0[(1, 2)] = 0.1 + 0.2;
        lin.r0[1] = -4.0;
        let d = DynLinearization::from(&lin);
        assert_eq!((d.dof(), d.channels()), (2, 3));
        assert_eq!((d.k0[(0, 1)], d.k0[(1, 0)]), (-1e-17, 3.0));
        assert_eq!(d.to_fixed::<2, 3>(), Some(lin));
        assert_eq!(d.to_fixed::<3, 2>(), None);
        let mut again = DynLinearization::zeros(5, 1);
        again.assign(&lin);
        assert_eq!(again, d);
        let mut out = OutputLinearization::<2, 3, 1>::zeros();
        out.a_q[(0, 1)] = 9.0;
        out.a_base[(0, 2)] = 1.0;
        let o = DynOutputLinearization::from(&out);
        assert_eq!(o.a_q[(0, 1)], 9.0);
        assert_eq!(o.to_fixed::<2, 3, 1>(), Some(out));
        assert_eq!(o.to_fixed::<2, 2, 1>(), None);
    }
}
