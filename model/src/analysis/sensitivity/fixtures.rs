//! Models the tests of the sensitivity analyses share: HeadNeck4 and HeadNeck6 at flexed
//! postures (their linearizations with derivatives, fixed-size and dynamic), and a chain of
//! seven masses built by hand as matrices, a size no generated model of the crate has.

use nalgebra::{DMatrix, SVector};

use crate::dynamic::{DynLinearization, DynOutputLinearization};
use crate::models::{HeadNeck4, HeadNeck4Parameters, HeadNeck6, HeadNeck6Parameters};
use crate::runtime::LinearSensitivity;
use crate::{Linearization, OutputLinearization};

/// Every bit of a value: its `Debug` text, which prints each `f64` as the shortest decimal
/// that reads back to the same bits (the sign of a zero included).
pub(crate) fn bits<T: std::fmt::Debug>(x: &T) -> String {
    format!("{x:?}")
}

/// A generated model's linearization and outputs at a point, with their derivatives.
pub(crate) struct Point<const N: usize, const C: usize, const K: usize, const P: usize> {
    pub lin: Linearization<N, C>,
    pub d: [Linearization<N, C>; P],
    pub out: OutputLinearization<N, C, K>,
    pub d_out: [OutputLinearization<N, C, K>; P],
}

impl<const N: usize, const C: usize, const K: usize, const P: usize> Point<N, C, K, P> {
    fn of<M: LinearSensitivity<N, C, K, P>>(p: &M::Parameters, q0: &SVector<f64, N>) -> Self {
        let (lin, d) = M::linearize_with_sensitivities(p, q0);
        let (out, d_out) = M::linearize_outputs_with_sensitivities(p, q0);
        Point { lin, d, out, d_out }
    }

    /// The same point as dynamic matrices.
    pub fn dynamic(&self) -> DynPoint {
        DynPoint {
            lin: DynLinearization::from(&self.lin),
            d: self.d.iter().map(DynLinearization::from).collect(),
            out: DynOutputLinearization::from(&self.out),
            d_out: self
                .d_out
                .iter()
                .map(DynOutputLinearization::from)
                .collect(),
        }
    }
}

/// A linearization and outputs with their derivatives, as dynamic matrices.
pub(crate) struct DynPoint {
    pub lin: DynLinearization,
    pub d: Vec<DynLinearization>,
    pub out: DynOutputLinearization,
    pub d_out: Vec<DynOutputLinearization>,
}

/// HeadNeck4's parameter count.
pub(crate) const P4: usize = HeadNeck4::PARAMETER_COUNT;
/// HeadNeck6's parameter count.
pub(crate) const P6: usize = HeadNeck6::PARAMETER_COUNT;

/// HeadNeck4's representative parameters and a flexed posture (not upright, where the
/// spherical angles' terms vanish).
pub(crate) fn head_neck4() -> (HeadNeck4Parameters, SVector<f64, 4>) {
    (
        HeadNeck4Parameters::representative(),
        SVector::<f64, 4>::new(0.1, 0.05, 0.15, 0.05),
    )
}

/// HeadNeck4 at [`head_neck4`].
pub(crate) fn head_neck4_point() -> Point<4, 3, 6, P4> {
    let (p, q0) = head_neck4();
    Point::of::<HeadNeck4>(&p, &q0)
}

/// HeadNeck6 with round-number parameters of the case study's size (products of inertia
/// included, springs stiff enough for a stable posture) and a flexed, bent posture.
pub(crate) fn head_neck6() -> (HeadNeck6Parameters, SVector<f64, 6>) {
    // Every value given, so the point does not depend on which parameters have defaults.
    let p = HeadNeck6Parameters {
        m_n: 1.06,
        m_h: 6.3,
        l_n: 0.051,
        len_n: 0.112,
        len_h: 0.045,
        i_xx_n: 0.0021,
        i_yy_n: 0.002,
        i_zz_n: 0.0018,
        i_xy_n: 0.0001,
        i_xz_n: -0.00005,
        i_yz_n: 0.0,
        i_xx_h: 0.034,
        i_yy_h: 0.035,
        i_zz_h: 0.025,
        i_xy_h: 0.0007,
        i_xz_h: 0.0011,
        i_yz_h: 0.001,
        beta_theta_n: 60.0,
        beta_phi_n: 40.0,
        beta_psi_n: 60.0,
        beta_theta_h: 15.0,
        beta_phi_h: 10.0,
        beta_psi_h: 15.0,
        g: 9.81,
    };
    (p, SVector::<f64, 6>::new(0.1, 0.05, 0.02, 0.15, 0.05, 0.03))
}

/// HeadNeck6 at [`head_neck6`].
pub(crate) fn head_neck6_point() -> Point<6, 3, 6, P6> {
    let (p, q0) = head_neck6();
    Point::of::<HeadNeck6>(&p, &q0)
}

/// Coordinates of [`chain7`].
pub(crate) const CHAIN: usize = 7;

/// The parameters of [`chain7`]: the springs `k_1..k_7` (N/m), then the masses `m_1..m_7`
/// (kg).
pub(crate) fn chain7_parameters() -> Vec<f64> {
    vec![
        900.0, 700.0, 850.0, 400.0, 650.0, 300.0, 500.0, 1.3, 0.8, 1.1, 0.6, 1.7, 0.9, 1.2,
    ]
}

/// Seven masses in a line on the base, spring `k_i` between mass `i - 1` and mass `i` (mass 0
/// to the base), in coordinates relative to the base: `M = diag(m)`, `K` the chain's
/// tridiagonal stiffness, `B0 = M 1` (the base acceleration's inertial load on each mass),
/// light dampers (`C0 = 0.002 K + 0.1 I`, so it moves with the springs). Returns the
/// linearization and its exact derivatives in the 14 parameters of [`chain7_parameters`].
pub(crate) fn chain7(p: &[f64]) -> (DynLinearization, Vec<DynLinearization>) {
    let (k, m) = (&p[..CHAIN], &p[CHAIN..]);
    // The stiffness of spring i alone: +1 on its two masses' diagonals, -1 between them.
    let spring = |i: usize| {
        let mut s = DMatrix::zeros(CHAIN, CHAIN);
        s[(i, i)] = 1.0;
        if i > 0 {
            s[(i - 1, i - 1)] += 1.0;
            s[(i - 1, i)] = -1.0;
            s[(i, i - 1)] = -1.0;
        }
        s
    };
    let mut lin = DynLinearization::zeros(CHAIN, 1);
    for i in 0..CHAIN {
        lin.k0 += spring(i) * k[i];
        lin.m0[(i, i)] = m[i];
        lin.b0[(i, 0)] = m[i];
    }
    lin.c0 = &lin.k0 * 0.002 + DMatrix::identity(CHAIN, CHAIN) * 0.1;
    let mut d = Vec::with_capacity(2 * CHAIN);
    for i in 0..CHAIN {
        let mut di = DynLinearization::zeros(CHAIN, 1);
        di.k0 = spring(i);
        di.c0 = spring(i) * 0.002;
        d.push(di);
    }
    for i in 0..CHAIN {
        let mut di = DynLinearization::zeros(CHAIN, 1);
        di.m0[(i, i)] = 1.0;
        di.b0[(i, 0)] = 1.0;
        d.push(di);
    }
    (lin, d)
}

/// The absolute accelerations of the seven masses as outputs of [`chain7`] (`q'' + a`, so
/// `A_qdd = I`, `A_base = 1`), with zero derivatives.
pub(crate) fn chain7_outputs() -> (DynOutputLinearization, Vec<DynOutputLinearization>) {
    let mut out = DynOutputLinearization::zeros(CHAIN, 1, CHAIN);
    out.a_qdd = DMatrix::identity(CHAIN, CHAIN);
    out.a_base = DMatrix::from_element(CHAIN, 1, 1.0);
    out.p_q = DMatrix::identity(CHAIN, CHAIN);
    let d = vec![DynOutputLinearization::zeros(CHAIN, 1, CHAIN); 2 * CHAIN];
    (out, d)
}
