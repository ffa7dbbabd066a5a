//! Modal analysis of a linearization `M0 q'' + C0 q' + K0 q = 0`.
//!
//! Undamped modes solve the symmetric-definite generalized problem `K0 phi = omega^2 M0 phi` by
//! the Cholesky reduction `M0 = L L^T`, `L^-1 K0 L^-T v = omega^2 v`, `phi = L^-T v`, so the
//! shapes are mass-normalised (`phi^T M0 phi = I`). Damped modes are the complex eigenvalues of
//! the first-order state matrix `[[0, I], [-M0^-1 K0, -M0^-1 C]]` (faer's non-symmetric
//! eigensolver), with `C` the model's C0, Rayleigh damping `alpha M0 + beta K0`, or a modal
//! damping ratio (the thesis recommends about 19%).

use nalgebra::{DMatrix, SMatrix};

use super::dense::dmatrix;
use super::error::AnalysisError;

/// Undamped normal modes, ascending in frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Eigenvalues `omega^2`, 1/s².
    pub eigenvalues: Vec<f64>,
    /// Natural frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Mass-normalised mode shapes, one per column.
    pub shapes: DMatrix<f64>,
}

/// How damping enters the damped modal analysis and the frequency response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Damping {
    /// The model's own C0 (zero for the undamped thesis model).
    Model,
    /// `C = alpha M0 + beta K0`.
    Rayleigh {
        /// Mass-proportional coefficient, 1/s.
        alpha: f64,
        /// Stiffness-proportional coefficient, s.
        beta: f64,
    },
    /// The same damping ratio in every undamped mode: `C = M0 Phi diag(2 zeta omega) Phi^T M0`.
    Modal {
        /// Damping ratio (0.19 is the thesis's recommendation).
        ratio: f64,
    },
}

fn check_finite(m: &DMatrix<f64>, what: &'static str) -> Result<(), AnalysisError> {
    if m.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(AnalysisError::NonFinite(what))
    }
}

/// Undamped modes of `(M0, K0)`. A non-positive-definite `M0` is an error; modes with negative
/// `omega^2` are kept (with frequency NaN-free: reported as the negative eigenvalue and a
/// frequency of 0) so a caller can name them; use [`super::stability::stability`] to decide.
pub fn undamped_modes<const N: usize>(
    m0: &SMatrix<f64, N, N>,
    k0: &SMatrix<f64, N, N>,
) -> Result<Modes, AnalysisError> {
    undamped_modes_dyn(&dmatrix(m0), &dmatrix(k0))
}

/// [`undamped_modes`] on dynamic matrices.
pub fn undamped_modes_dyn(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<Modes, AnalysisError> {
    check_finite(m, "the mass matrix")?;
    check_finite(k, "the stiffness matrix")?;
    let n = m.nrows();
    let sym_m = (m + m.transpose()) * 0.5;
    let sym_k = (k + k.transpose()) * 0.5;
    let chol = sym_m.clone().cholesky().ok_or_else(|| {
        let smallest = sym_m.clone().symmetric_eigen().eigenvalues.min();
        AnalysisError::MassNotPositiveDefinite { smallest }
    })?;
    let l = chol.l();
    let linv = l
        .clone()
        .try_inverse()
        .ok_or(AnalysisError::MassNotPositiveDefinite { smallest: 0.0 })?;
    let a = &linv * &sym_k * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let phi_all = linv.transpose() * &eig.eigenvectors;
    let mut shapes = DMatrix::zeros(n, n);
    let mut eigenvalues = Vec::with_capacity(n);
    for (c, &i) in order.iter().enumerate() {
        let mut col = phi_all.column(i).clone_owned();
        // A deterministic sign: the largest component positive.
        let imax = col.iamax();
        if col[imax] < 0.0 {
            col = -col;
        }
        shapes.set_column(c, &col);
        eigenvalues.push(eig.eigenvalues[i]);
    }
    let frequencies_hz = eigenvalues
        .iter()
        .map(|&l| {
            if l > 0.0 {
                l.sqrt() / (2.0 * std::f64::consts::PI)
            } else {
                0.0
            }
        })
        .collect();
    Ok(Modes {
        eigenvalues,
        frequencies_hz,
        shapes,
    })
}

/// The damping matrix of a [`Damping`] choice.
pub fn damping_matrix<const N: usize>(
    m0: &SMatrix<f64, N, N>,
    c0: &SMatrix<f64, N, N>,
    k0: &SMatrix<f64, N, N>,
    damping: Damping,
) -> Result<SMatrix<f64, N, N>, AnalysisError> {
    let c = damping_matrix_dyn(&dmatrix(m0), &dmatrix(c0), &dmatrix(k0), damping)?;
    Ok(SMatrix::<f64, N, N>::from_column_slice(c.as_slice()))
}

/// [`damping_matrix`] on dynamic matrices: `C0`, `alpha M0 + beta K0`, or the modal damping
/// matrix `M0 Phi diag(2 zeta omega_i) Phi^T M0` of the undamped modes.
pub fn damping_matrix_dyn(
    m0: &DMatrix<f64>,
    c0: &DMatrix<f64>,
    k0: &DMatrix<f64>,
    damping: Damping,
) -> Result<DMatrix<f64>, AnalysisError> {
    match damping {
        Damping::Model => Ok(c0.clone()),
        Damping::Rayleigh { alpha, beta } => Ok(m0 * alpha + k0 * beta),
        Damping::Modal { ratio } => {
            if !(ratio.is_finite() && ratio >= 0.0) {
                return Err(AnalysisError::Invalid(format!(
                    "a modal damping ratio must be finite and >= 0, got {ratio}"
                )));
            }
            let modes = undamped_modes_dyn(m0, k0)?;
            let phi = &modes.shapes;
            let d = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
                m0.nrows(),
                modes
                    .eigenvalues
                    .iter()
                    .map(|&l| 2.0 * ratio * l.max(0.0).sqrt()),
            ));
            Ok(m0 * phi * d * phi.transpose() * m0)
        }
    }
}

/// One damped (complex) mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// Eigenvalue `lambda = -zeta omega_n + j omega_d`, 1/s (positive imaginary part).
    pub eigenvalue: nalgebra::Complex<f64>,
    /// Undamped natural frequency `|lambda| / 2 pi`, Hz.
    pub natural_hz: f64,
    /// Damped frequency `Im(lambda) / 2 pi`, Hz.
    pub damped_hz: f64,
    /// Damping ratio `-Re(lambda) / |lambda|`.
    pub ratio: f64,
}

/// Damped modes: eigenvalues of the state matrix with positive imaginary part (one per
/// oscillatory mode), ascending in natural frequency; overdamped modes (real eigenvalues) are
/// reported with `damped_hz = 0`.
///
/// Real eigenvalues are paired in sorted order, `omega_n = sqrt(l1 l2)` and
/// `zeta = -(l1 + l2) / 2 omega_n`: exact for one overdamped mode of a proportionally damped
/// system, a convention beyond that (two overdamped modes' roots can interleave, and with
/// non-proportional damping real roots need not belong to modes in pairs). The CLI therefore
/// accepts only underdamped modal ratios.
pub fn damped_modes<const N: usize>(
    m0: &SMatrix<f64, N, N>,
    c: &SMatrix<f64, N, N>,
    k0: &SMatrix<f64, N, N>,
) -> Result<Vec<DampedMode>, AnalysisError> {
    damped_modes_dyn(&dmatrix(m0), &dmatrix(c), &dmatrix(k0))
}

/// [`damped_modes`] on dynamic matrices.
pub fn damped_modes_dyn(
    m0: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k0: &DMatrix<f64>,
) -> Result<Vec<DampedMode>, AnalysisError> {
    let n = m0.nrows();
    check_finite(m0, "the mass matrix")?;
    let chol = m0
        .clone()
        .cholesky()
        .ok_or_else(|| AnalysisError::MassNotPositiveDefinite {
            smallest: m0.clone().symmetric_eigen().eigenvalues.min(),
        })?;
    let mk = chol.solve(k0);
    let mc = chol.solve(c);
    let a = faer::Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -mk[(i - n, j)],
        (false, false) => -mc[(i - n, j - n)],
    });
    let values = a
        .eigenvalues()
        .map_err(|e| AnalysisError::Eigen(format!("{e:?}")))?;
    let mut modes: Vec<DampedMode> = Vec::new();
    let mut real: Vec<f64> = Vec::new();
    for z in values {
        let (re, im) = (z.re, z.im);
        if im > 1e-9 * (re.abs() + im.abs()).max(1e-300) {
            let mag = (re * re + im * im).sqrt();
            modes.push(DampedMode {
                eigenvalue: nalgebra::Complex::new(re, im),
                natural_hz: mag / (2.0 * std::f64::consts::PI),
                damped_hz: im / (2.0 * std::f64::consts::PI),
                ratio: -re / mag,
            });
        } else if im.abs() <= 1e-9 * (re.abs() + im.abs()).max(1e-300) {
            real.push(re);
        }
    }
    // Real eigenvalues pair up into overdamped modes (two per mode).
    real.sort_by(f64::total_cmp);
    for pair in real.chunks(2) {
        let l = pair.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let wn = if pair.len() == 2 {
            (pair[0] * pair[1]).abs().sqrt()
        } else {
            l
        };
        modes.push(DampedMode {
            eigenvalue: nalgebra::Complex::new(pair[0], 0.0),
            natural_hz: wn / (2.0 * std::f64::consts::PI),
            damped_hz: 0.0,
            ratio: if wn > 0.0 {
                -(pair.iter().sum::<f64>()) / (2.0 * wn)
            } else {
                1.0
            },
        });
    }
    modes.sort_by(|a, b| a.natural_hz.total_cmp(&b.natural_hz));
    Ok(modes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix2;

    #[test]
    fn one_dof_oscillator_modes_are_exact() {
        let m = SMatrix::<f64, 1, 1>::new(2.0);
        let k = SMatrix::<f64, 1, 1>::new(800.0);
        let modes = undamped_modes(&m, &k).unwrap();
        let wn = 20.0f64;
        assert!((modes.frequencies_hz[0] - wn / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
        // Mass-normalised: phi^2 m = 1.
        assert!((modes.shapes[(0, 0)].powi(2) * 2.0 - 1.0).abs() < 1e-12);
        // 10% modal damping -> c = 2 zeta m wn, lambda = -zeta wn +- j wn sqrt(1 - zeta^2).
        let c = damping_matrix(&m, &SMatrix::zeros(), &k, Damping::Modal { ratio: 0.1 }).unwrap();
        assert!((c[(0, 0)] - 2.0 * 0.1 * 2.0 * wn).abs() < 1e-9);
        let d = damped_modes(&m, &c, &k).unwrap();
        assert_eq!(d.len(), 1);
        assert!((d[0].ratio - 0.1).abs() < 1e-9);
        assert!(
            (d[0].damped_hz * 2.0 * std::f64::consts::PI - wn * (1.0f64 - 0.01).sqrt()).abs()
                < 1e-8
        );
    }

    #[test]
    fn two_dof_modes_satisfy_the_eigenproblem_and_are_mass_orthonormal() {
        let m = Matrix2::new(2.0, 0.3, 0.3, 1.0);
        let k = Matrix2::new(300.0, -100.0, -100.0, 100.0);
        let modes = undamped_modes(&m, &k).unwrap();
        let (md, kd) = (dmatrix(&m), dmatrix(&k));
        let phi = &modes.shapes;
        let orth = phi.transpose() * &md * phi;
        assert!((orth - DMatrix::identity(2, 2)).norm() < 1e-10);
        for i in 0..2 {
            let r = &kd * phi.column(i) - &md * phi.column(i) * modes.eigenvalues[i];
            assert!(r.norm() < 1e-9);
        }
        assert!(modes.frequencies_hz[0] < modes.frequencies_hz[1]);
        // Rayleigh damping: every mode gets zeta = (alpha/omega + beta omega)/2.
        let c = damping_matrix(
            &m,
            &Matrix2::zeros(),
            &k,
            Damping::Rayleigh {
                alpha: 0.5,
                beta: 0.002,
            },
        )
        .unwrap();
        let d = damped_modes(&m, &c, &k).unwrap();
        for (dm, l) in d.iter().zip(&modes.eigenvalues) {
            let w = l.sqrt();
            assert!((dm.ratio - (0.5 / w + 0.002 * w) / 2.0).abs() < 1e-8);
            assert!((dm.natural_hz - w / (2.0 * std::f64::consts::PI)).abs() < 1e-8);
        }
    }

    /// `lambda^2 M + lambda C + K` is singular at an eigenvalue: its smallest singular value
    /// relative to its largest.
    fn quadratic_pencil_defect<const N: usize>(
        m: &SMatrix<f64, N, N>,
        c: &SMatrix<f64, N, N>,
        k: &SMatrix<f64, N, N>,
        l: nalgebra::Complex<f64>,
    ) -> f64 {
        let cx = |a: &SMatrix<f64, N, N>| a.map(|v| nalgebra::Complex::new(v, 0.0));
        let q = cx(m) * (l * l) + cx(c) * l + cx(k);
        let sv = DMatrix::from_fn(N, N, |i, j| q[(i, j)]).singular_values();
        sv.min() / sv.max()
    }

    #[test]
    fn non_proportional_damping_eigenvalues_solve_the_quadratic_eigenproblem() {
        // A 3-DOF chain with a damper on the first mass and one between the last two: not
        // proportional (the modal damping matrix has off-diagonal terms), so the modes are
        // complex and the state-space solve cannot be replaced by an undamped-mode one.
        let m = SMatrix::<f64, 3, 3>::from_diagonal(&nalgebra::Vector3::new(1.0, 2.0, 1.5));
        let k = SMatrix::<f64, 3, 3>::new(
            300.0, -100.0, 0.0, -100.0, 250.0, -150.0, 0.0, -150.0, 150.0,
        );
        let c = SMatrix::<f64, 3, 3>::new(4.0, 0.0, 0.0, 0.0, 1.5, -1.5, 0.0, -1.5, 1.5);
        let phi = undamped_modes(&m, &k).unwrap().shapes;
        let modal_c = phi.transpose() * dmatrix(&c) * &phi;
        let off = (0..3)
            .flat_map(|i| (0..3).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| modal_c[(i, j)].abs())
            .fold(0.0, f64::max);
        assert!(
            off > 0.1 * modal_c.diagonal().max(),
            "non-proportional: {modal_c}"
        );
        let d = damped_modes(&m, &c, &k).unwrap();
        assert_eq!(d.len(), 3);
        for dm in &d {
            let l = dm.eigenvalue;
            // Each eigenvalue (and so its conjugate) is a root of det(l^2 M + l C + K).
            let defect = quadratic_pencil_defect(&m, &c, &k, l);
            assert!(defect < 1e-12, "{l}: defect {defect:e}");
            assert!(l.im > 0.0 && dm.damped_hz > 0.0);
            let two_pi = 2.0 * std::f64::consts::PI;
            assert!((dm.natural_hz * two_pi - l.norm()).abs() < 1e-12 * l.norm());
            assert!((dm.ratio + l.re / l.norm()).abs() < 1e-12);
        }
        assert!(d.windows(2).all(|w| w[0].natural_hz < w[1].natural_hz));
        // The same eigenvalues from an independent solve (nalgebra's real Schur form of the
        // state matrix built here), and the trace: the sum of all six eigenvalues is
        // -trace(M^-1 C).
        let minv = m.try_inverse().unwrap();
        let mut a = nalgebra::DMatrix::<f64>::zeros(6, 6);
        a.view_mut((0, 3), (3, 3))
            .copy_from(&SMatrix::<f64, 3, 3>::identity());
        a.view_mut((3, 0), (3, 3)).copy_from(&(-minv * k));
        a.view_mut((3, 3), (3, 3)).copy_from(&(-minv * c));
        let mut upper: Vec<nalgebra::Complex<f64>> = a
            .complex_eigenvalues()
            .iter()
            .copied()
            .filter(|z| z.im > 0.0)
            .collect();
        upper.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
        assert_eq!(upper.len(), 3);
        for (dm, z) in d.iter().zip(&upper) {
            assert!(
                (dm.eigenvalue - z).norm() < 1e-10 * z.norm(),
                "{} vs {z}",
                dm.eigenvalue
            );
        }
        let sum: f64 = d.iter().map(|dm| 2.0 * dm.eigenvalue.re).sum();
        assert!((sum + (minv * c).trace()).abs() < 1e-10, "{sum}");
    }

    #[test]
    fn overdamped_roots_pair_into_one_mode_of_a_proportionally_damped_system() {
        // One DOF, zeta = 2: roots -omega (2 -+ sqrt 3), paired into omega_n = sqrt(l1 l2)
        // and zeta = -(l1 + l2) / (2 omega_n).
        let (m1, k1) = (
            SMatrix::<f64, 1, 1>::new(2.0),
            SMatrix::<f64, 1, 1>::new(800.0),
        );
        let c1 = SMatrix::<f64, 1, 1>::new(2.0 * 2.0 * 2.0 * 20.0);
        let d = damped_modes(&m1, &c1, &k1).unwrap();
        assert_eq!(d.len(), 1);
        assert!((d[0].natural_hz * 2.0 * std::f64::consts::PI - 20.0).abs() < 1e-9);
        assert!((d[0].ratio - 2.0).abs() < 1e-12);
        assert_eq!(d[0].damped_hz, 0.0);
        let fast = -20.0 * (2.0 + 3.0f64.sqrt());
        assert!((d[0].eigenvalue.re - fast).abs() < 1e-9 && d[0].eigenvalue.im == 0.0);
        // Two DOF, Rayleigh mass-proportional damping that overdamps the first mode
        // (zeta_1 = 1.5) and leaves the second underdamped (zeta_2 = 1.5 omega_1 / omega_2).
        let m = Matrix2::new(2.0, 0.3, 0.3, 1.0);
        let k = Matrix2::new(300.0, -100.0, -100.0, 100.0);
        let modes = undamped_modes(&m, &k).unwrap();
        let w: Vec<f64> = modes.eigenvalues.iter().map(|l| l.sqrt()).collect();
        let alpha = 3.0 * w[0];
        let zeta2 = alpha / (2.0 * w[1]);
        assert!(zeta2 < 1.0, "the second mode stays underdamped: {zeta2}");
        let c = m * alpha;
        let d = damped_modes(&m, &c, &k).unwrap();
        assert_eq!(d.len(), 2, "{d:?}");
        let two_pi = 2.0 * std::f64::consts::PI;
        assert_eq!(d[0].damped_hz, 0.0);
        assert!(
            (d[0].natural_hz * two_pi - w[0]).abs() < 1e-9 * w[0],
            "{d:?}"
        );
        assert!((d[0].ratio - 1.5).abs() < 1e-9, "{d:?}");
        assert!(d[1].damped_hz > 0.0);
        assert!(
            (d[1].natural_hz * two_pi - w[1]).abs() < 1e-9 * w[1],
            "{d:?}"
        );
        assert!((d[1].ratio - zeta2).abs() < 1e-9, "{d:?}");
    }

    #[test]
    fn non_physical_mass_is_a_typed_error() {
        let m = Matrix2::new(1.0, 2.0, 2.0, 1.0);
        let k = Matrix2::identity();
        assert!(matches!(
            undamped_modes(&m, &k),
            Err(AnalysisError::MassNotPositiveDefinite { .. })
        ));
        let nan = Matrix2::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(matches!(
            undamped_modes(&nan, &k),
            Err(AnalysisError::NonFinite(_))
        ));
        assert!(damping_matrix(&k, &k, &k, Damping::Modal { ratio: -1.0 }).is_err());
    }
}
