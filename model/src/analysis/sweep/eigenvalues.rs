//! Eigenvalues of a small symmetric matrix held on the stack, by the cyclic Jacobi method:
//! the hot loop of a Monte Carlo sweep of natural frequencies, allocation-free (the general
//! [`crate::analysis::modal::undamped_modes`] allocates and also computes the shapes).
//!
//! Each rotation zeroes `a_pq` with `theta = (a_qq - a_pp) / 2 a_pq`,
//! `t = sgn(theta) / (|theta| + sqrt(theta^2 + 1))`, `c = 1 / sqrt(t^2 + 1)`, `s = t c`:
//! `a_pp -= t a_pq`, `a_qq += t a_pq`, and for the other rows `r`
//! `a_rp <- c a_rp - s a_rq`, `a_rq <- s a_rp + c a_rq` (Rutishauser's formulation). Sweeps
//! repeat until the off-diagonal sum of squares is below `(eps |A|_F)^2`; the method
//! converges quadratically and is accurate to a few ulps of `|A|`.

/// The most sweeps (convergence takes 5 to 8 for the matrices of the head-neck models).
const MAX_SWEEPS: usize = 60;

/// The eigenvalues of the symmetric matrix `a` (only its upper triangle and diagonal are
/// read), ascending.
pub fn symmetric_eigenvalues<const N: usize>(mut a: [[f64; N]; N]) -> [f64; N] {
    let mut d = [0.0; N];
    symmetric_eigenvalues_in_place(a.as_flattened_mut(), &mut d);
    d
}

/// [`symmetric_eigenvalues`] of the `n x n` row-major matrix `a` (overwritten), into `out`
/// (`n` values, ascending); `n` is `out.len()`. Nothing is allocated. A slice `a` of another
/// length than `n * n` leaves `out` NaN.
pub fn symmetric_eigenvalues_in_place(a: &mut [f64], out: &mut [f64]) {
    let n = out.len();
    if a.len() != n * n {
        out.fill(f64::NAN);
        return;
    }
    for i in 0..n {
        for j in 0..i {
            a[i * n + j] = a[j * n + i];
        }
    }
    let norm2: f64 = a.iter().map(|v| v * v).sum();
    let tolerance = (f64::EPSILON * f64::EPSILON) * norm2;
    for _ in 0..MAX_SWEEPS {
        let mut off = 0.0;
        for p in 0..n {
            for q in p + 1..n {
                off += a[p * n + q] * a[p * n + q];
            }
        }
        if off <= tolerance || !off.is_finite() {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                a[p * n + p] -= t * apq;
                a[q * n + q] += t * apq;
                a[p * n + q] = 0.0;
                a[q * n + p] = 0.0;
                for r in 0..n {
                    if r != p && r != q {
                        let (arp, arq) = (a[r * n + p], a[r * n + q]);
                        let rp = c * arp - s * arq;
                        let rq = s * arp + c * arq;
                        a[r * n + p] = rp;
                        a[p * n + r] = rp;
                        a[r * n + q] = rq;
                        a[q * n + r] = rq;
                    }
                }
            }
        }
    }
    for (i, v) in out.iter_mut().enumerate() {
        *v = a[i * n + i];
    }
    out.sort_by(f64::total_cmp);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::random::SplitMix64;
    use nalgebra::{DMatrix, Matrix4};

    #[test]
    fn agrees_with_nalgebra_on_random_symmetric_matrices() {
        let mut g = SplitMix64::new(5);
        for _ in 0..500 {
            let b = Matrix4::<f64>::from_fn(|_, _| g.uniform() * 2.0 - 1.0);
            let s = b + b.transpose();
            let mut a = [[0.0; 4]; 4];
            for (i, row) in a.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = s[(i, j)];
                }
            }
            let ours = symmetric_eigenvalues(a);
            let mut theirs: Vec<f64> = DMatrix::from_column_slice(4, 4, s.as_slice())
                .symmetric_eigen()
                .eigenvalues
                .iter()
                .copied()
                .collect();
            theirs.sort_by(f64::total_cmp);
            let scale = s.norm();
            for (x, y) in ours.iter().zip(&theirs) {
                assert!((x - y).abs() < 1e-13 * scale, "{ours:?} {theirs:?}");
            }
        }
    }

    #[test]
    fn diagonal_repeated_and_widely_scaled_matrices() {
        assert_eq!(symmetric_eigenvalues([[3.0, 0.0], [0.0, 1.0]]), [1.0, 3.0]);
        let e = symmetric_eigenvalues([[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 1.0]]);
        assert!((e[0] - 1.0).abs() < 1e-15 && (e[1] - 1.0).abs() < 1e-15);
        assert!((e[2] - 3.0).abs() < 1e-15, "{e:?}");
        // Eigenvalues 1e6 apart, as the axial and flexion modes of a stiff neck are.
        // Exactly (a + d) / 2 -+ sqrt(((a - d) / 2)^2 + b^2).
        let e = symmetric_eigenvalues([[1e6, 1.0], [1.0, 1.0]]);
        let (mid, half) = (
            0.5 * (1e6 + 1.0),
            (0.25f64 * (1e6 - 1.0) * (1e6 - 1.0) + 1.0).sqrt(),
        );
        assert!((e[1] - (mid + half)).abs() < 1e-9, "{e:?}");
        // The small one from the determinant ad - b^2, to 1e-9: a few ulps of the large one.
        assert!((e[0] - (1e6 - 1.0) / (mid + half)).abs() < 1e-9, "{e:?}");
    }
}
