//! The sizes of dynamic linearizations and their derivatives, checked before any arithmetic:
//! nalgebra panics on a product or a factorization of mismatched shapes, and the dynamic-size
//! analyses return an error on such input instead.

use nalgebra::DMatrix;

use super::error::SensitivityError;
use crate::analysis::AnalysisError;
use crate::dynamic::DynLinearization;

/// An error naming a size mismatch.
pub(crate) fn mismatch(what: String) -> SensitivityError {
    SensitivityError::Analysis(AnalysisError::Invalid(what))
}

/// Whether `m` is `rows x cols`, as an error naming it otherwise.
pub(crate) fn shape(
    m: &DMatrix<f64>,
    (rows, cols): (usize, usize),
    what: &str,
) -> Result<(), SensitivityError> {
    if m.shape() == (rows, cols) {
        Ok(())
    } else {
        Err(mismatch(format!(
            "{what} is {}x{}, expected {rows}x{cols}",
            m.nrows(),
            m.ncols()
        )))
    }
}

/// The sizes `(n, c)` of `lin`, every matrix of it and of every derivative in `d` of the
/// shape `lin.m0` and `lin.b0` imply: `M0`, `C0`, `K0` `n x n`, `B0` `n x c`, `r0` `n`.
pub(crate) fn linearizations(
    lin: &DynLinearization,
    d: &[DynLinearization],
) -> Result<(usize, usize), SensitivityError> {
    let (n, c) = (lin.dof(), lin.channels());
    if n == 0 {
        return Err(mismatch(
            "a linearization with no coordinates has nothing to differentiate".into(),
        ));
    }
    let check = |l: &DynLinearization, of: &str| -> Result<(), SensitivityError> {
        shape(&l.m0, (n, n), &format!("M0{of}"))?;
        shape(&l.c0, (n, n), &format!("C0{of}"))?;
        shape(&l.k0, (n, n), &format!("K0{of}"))?;
        shape(&l.b0, (n, c), &format!("B0{of}"))?;
        if l.r0.len() != n {
            return Err(mismatch(format!(
                "r0{of} has {} entries, expected {n}",
                l.r0.len()
            )));
        }
        Ok(())
    };
    check(lin, "")?;
    for (k, dk) in d.iter().enumerate() {
        check(dk, &format!("'s derivative in parameter {k}"))?;
    }
    Ok((n, c))
}

/// Dynamic copies of fixed-size linearizations (exact).
pub(crate) fn dynamic<const N: usize, const C: usize>(
    d: &[crate::Linearization<N, C>],
) -> Vec<DynLinearization> {
    d.iter().map(DynLinearization::from).collect()
}
