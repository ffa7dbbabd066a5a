//! Conversions between the stack-allocated matrices of generated models and nalgebra's dynamic
//! ones. Generic code over `const N: usize` cannot call nalgebra's decompositions on
//! `SMatrix<f64, N, N>` (they need a `typenum` dimension that a const parameter cannot prove),
//! so the analyses factorize dynamic copies; the copies are small (N <= a dozen).

use nalgebra::{Complex, DMatrix, DVector, Dyn, Matrix, RawStorage, SMatrix, SVector, U1};

/// A dynamic copy of a static matrix.
pub fn dmatrix<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

/// A dynamic copy of a static vector.
pub fn dvector<const R: usize>(v: &SVector<f64, R>) -> DVector<f64> {
    DVector::from_column_slice(v.as_slice())
}

/// A static vector from a dynamic one of the same length (`None` if the lengths differ).
pub fn svector<const R: usize>(v: &DVector<f64>) -> Option<SVector<f64, R>> {
    (v.len() == R).then(|| SVector::<f64, R>::from_column_slice(v.as_slice()))
}

/// Solves `A X = B` for a small complex square `A` (`n x n`, row-major arrays) and `m`
/// right-hand sides, by Gaussian elimination with partial pivoting, in place and without
/// allocation ([`solve_complex_rows`] on the arrays' rows). Returns `false` when `A` is
/// singular to working precision.
///
/// nalgebra's LU cannot be called on `SMatrix<Complex<f64>, N, N>` for a generic `N` (see the
/// module docs), and the frequency response solves one such system per frequency, so this
/// allocation-free elimination is what keeps a 10,000-point response within milliseconds.
pub fn solve_complex_in_place<const N: usize, const M: usize>(
    a: &mut [[Complex<f64>; N]; N],
    b: &mut [[Complex<f64>; M]; N],
) -> bool {
    solve_complex_rows(a.as_flattened_mut(), N, b.as_flattened_mut(), M)
}

/// Solves `A X = B` in place for a complex `A` of `n x n` and `B` of `n x m`, both row-major
/// slices (`a[i * n + j]`, `b[i * m + j]`), by Gaussian elimination with partial pivoting;
/// `X` replaces `B`. Returns `false` when `A` is singular to working precision (a pivot below
/// `1e-14` times the largest entry) or when the slices do not have those lengths.
pub fn solve_complex_rows(
    a: &mut [Complex<f64>],
    n: usize,
    b: &mut [Complex<f64>],
    m: usize,
) -> bool {
    if a.len() != n * n || b.len() != n * m {
        return false;
    }
    let scale = a
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    for col in 0..n {
        let mut piv = col;
        for r in col + 1..n {
            if a[r * n + col].norm() > a[piv * n + col].norm() {
                piv = r;
            }
        }
        if a[piv * n + col].norm() <= 1e-14 * scale {
            return false;
        }
        if piv != col {
            for c in 0..n {
                a.swap(col * n + c, piv * n + c);
            }
            for c in 0..m {
                b.swap(col * m + c, piv * m + c);
            }
        }
        let inv = a[col * n + col].inv();
        for r in col + 1..n {
            let f = a[r * n + col] * inv;
            if f == Complex::new(0.0, 0.0) {
                continue;
            }
            for c in col..n {
                let v = a[col * n + c];
                a[r * n + c] -= f * v;
            }
            for c in 0..m {
                let v = b[col * m + c];
                b[r * m + c] -= f * v;
            }
        }
    }
    for col in (0..n).rev() {
        let inv = a[col * n + col].inv();
        for c in 0..m {
            let mut s = b[col * m + c];
            for k in col + 1..n {
                s -= a[col * n + k] * b[k * m + c];
            }
            b[col * m + c] = s * inv;
        }
    }
    true
}

/// `a b` for dynamic matrices, computed as nalgebra computes the product of *fixed-size*
/// matrices: column by column, each a matrix-vector product (`gemv`). nalgebra multiplies
/// dynamic matrices larger than 5 x 5 with `matrixmultiply`'s blocked kernels instead, whose
/// sums run in another order; the analyses that take a model of any size use this product so
/// that a generated model reached through the dynamic interface gives the bits its fixed-size
/// path gave (the golden outputs of `headneck`).
pub fn product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let mut c = DMatrix::zeros(a.nrows(), b.ncols());
    for j in 0..b.ncols() {
        c.column_mut(j).gemv(1.0, a, &b.column(j), 0.0);
    }
    c
}

/// `a . b` for dynamic vectors, summed as nalgebra sums the dot product of *fixed-size* ones.
/// nalgebra unrolls the fixed-size dot product of 2, 3 and 4 entries, `a0 b0 + a1 b1`,
/// `(a0 b0 + a1 b1) + a2 b2` and `(a0 b0 + a2 b2) + (a1 b1 + a3 b3)`, while a dynamic vector
/// of those lengths is summed in order from zero (another rounding at 4 entries, and `+0`
/// for a sum of negative zeros at 2 and 3); at every other length both run the same loop.
/// The analyses that take a model of any size use this dot product for the reason
/// [`product`] gives. The lengths must agree (nalgebra's `dot` panics otherwise).
pub fn dot<S1, S2>(a: &Matrix<f64, Dyn, U1, S1>, b: &Matrix<f64, Dyn, U1, S2>) -> f64
where
    S1: RawStorage<f64, Dyn, U1>,
    S2: RawStorage<f64, Dyn, U1>,
{
    match (a.len(), b.len()) {
        (2, 2) => a[0] * b[0] + a[1] * b[1],
        (3, 3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
        (4, 4) => (a[0] * b[0] + a[2] * b[2]) + (a[1] * b[1] + a[3] * b[3]),
        _ => a.dot(b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// For every size up to 9 the product equals the fixed-size product bit for bit (at 6 and
    /// above nalgebra's own dynamic product sums in another order).
    #[test]
    fn product_is_the_fixed_size_product() {
        fn check<const N: usize>() {
            let a = SMatrix::<f64, N, N>::from_fn(|i, j| ((i * 7 + j * 3) as f64).sin() / 3.0);
            let b = SMatrix::<f64, N, N>::from_fn(|i, j| ((i * 5 + j * 11) as f64).cos() * 1.7);
            let fixed = a * b;
            let dynamic = product(&dmatrix(&a), &dmatrix(&b));
            assert_eq!(dynamic.as_slice(), fixed.as_slice(), "{N}");
        }
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
        check::<5>();
        check::<6>();
        check::<7>();
        check::<8>();
        check::<9>();
    }

    /// For every length up to 9 the dot product equals the fixed-size one bit for bit (at 4
    /// nalgebra's own dynamic dot product sums in another order), negative zeros included.
    #[test]
    fn dot_is_the_fixed_size_dot_product() {
        fn check<const N: usize>() {
            let a = SVector::<f64, N>::from_fn(|i, _| ((i * 7 + 3) as f64).sin() / 3.0);
            let b = SVector::<f64, N>::from_fn(|i, _| ((i * 5 + 11) as f64).cos() * 1.7);
            let fixed = a.dot(&b);
            let dynamic = dot(&dvector(&a), &dvector(&b));
            assert_eq!(dynamic.to_bits(), fixed.to_bits(), "{N}");
            let (z, w) = (
                SVector::<f64, N>::repeat(-0.0),
                SVector::<f64, N>::repeat(1.0),
            );
            let fixed = z.dot(&w);
            let dynamic = dot(&dvector(&z), &dmatrix(&w).column(0));
            assert_eq!(dynamic.to_bits(), fixed.to_bits(), "-0 at {N}");
        }
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
        check::<5>();
        check::<6>();
        check::<7>();
        check::<8>();
        check::<9>();
    }
}
