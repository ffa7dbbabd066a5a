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

/// `Ok` if `m` is `rows x cols`, else an error naming it `what` (built only then: the checks
/// run on every call of an analysis, inside fits).
pub(crate) fn shape(
    m: &DMatrix<f64>,
    (rows, cols): (usize, usize),
    what: impl FnOnce() -> String,
) -> Result<(), SensitivityError> {
    if m.shape() == (rows, cols) {
        Ok(())
    } else {
        Err(mismatch(format!(
            "{} is {}x{}, expected {rows}x{cols}",
            what(),
            m.nrows(),
            m.ncols()
        )))
    }
}

/// Which linearization a message is about: `lin` itself or its derivative in a parameter.
fn of(k: Option<usize>) -> String {
    k.map_or(String::new(), |k| format!("'s derivative in parameter {k}"))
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
    let check = |l: &DynLinearization, k: Option<usize>| -> Result<(), SensitivityError> {
        shape(&l.m0, (n, n), || format!("M0{}", of(k)))?;
        shape(&l.c0, (n, n), || format!("C0{}", of(k)))?;
        shape(&l.k0, (n, n), || format!("K0{}", of(k)))?;
        shape(&l.b0, (n, c), || format!("B0{}", of(k)))?;
        if l.r0.len() != n {
            return Err(mismatch(format!(
                "r0{} has {} entries, expected {n}",
                of(k),
                l.r0.len()
            )));
        }
        Ok(())
    };
    check(lin, None)?;
    for (k, dk) in d.iter().enumerate() {
        check(dk, Some(k))?;
    }
    Ok((n, c))
}
