//! The sizes of dynamic linearizations and their derivatives, checked before any arithmetic:
//! nalgebra panics on a product or a factorization of mismatched shapes, and the dynamic-size
//! analyses return an error on such input instead.

use nalgebra::DMatrix;

use super::error::SensitivityError;
use crate::analysis::AnalysisError;
use crate::dynamic::{DynLinearization, DynOutputLinearization};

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

/// `Ok` if every matrix of `l` has the shape of a linearization of `n` coordinates and `c`
/// channels (`M0`, `C0`, `K0` `n x n`, `B0` `n x c`, `r0` `n`), else an error naming the
/// matrix of `l`, which `of` describes (`"'s derivative in parameter 3"`, empty for the
/// linearization itself).
pub(crate) fn linearization(
    l: &DynLinearization,
    (n, c): (usize, usize),
    of: impl Fn() -> String,
) -> Result<(), SensitivityError> {
    shape(&l.m0, (n, n), || format!("M0{}", of()))?;
    shape(&l.c0, (n, n), || format!("C0{}", of()))?;
    shape(&l.k0, (n, n), || format!("K0{}", of()))?;
    shape(&l.b0, (n, c), || format!("B0{}", of()))?;
    if l.r0.len() != n {
        return Err(mismatch(format!(
            "r0{} has {} entries, expected {n}",
            of(),
            l.r0.len()
        )));
    }
    Ok(())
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
    linearization(lin, (n, c), String::new)?;
    for (k, dk) in d.iter().enumerate() {
        linearization(dk, (n, c), || format!("'s derivative in parameter {k}"))?;
    }
    Ok((n, c))
}

/// `Ok` if every matrix of `o` has the shape of `k` outputs of `n` coordinates and `c`
/// channels, else an error naming the matrix of `o`, which `of` describes.
pub(crate) fn output(
    o: &DynOutputLinearization,
    (n, c, k): (usize, usize, usize),
    of: impl Fn() -> String,
) -> Result<(), SensitivityError> {
    if o.value0.len() != k {
        return Err(mismatch(format!(
            "the output values{} have {} entries, expected {k}",
            of(),
            o.value0.len()
        )));
    }
    shape(&o.p_q, (k, n), || format!("P_q{}", of()))?;
    shape(&o.p_base, (k, c), || format!("P_base{}", of()))?;
    shape(&o.a_qdd, (k, n), || format!("A_qdd{}", of()))?;
    shape(&o.a_qd, (k, n), || format!("A_qd{}", of()))?;
    shape(&o.a_q, (k, n), || format!("A_q{}", of()))?;
    shape(&o.a_base, (k, c), || format!("A_base{}", of()))
}

/// The number of outputs `k` of `out`, every matrix of it and of every derivative in `d_out`
/// of the shape `n` coordinates and `c` channels imply; `d_out` must have `p` entries.
pub(crate) fn outputs(
    out: &DynOutputLinearization,
    d_out: &[DynOutputLinearization],
    (n, c, p): (usize, usize, usize),
) -> Result<usize, SensitivityError> {
    let k = out.outputs();
    if d_out.len() != p {
        return Err(mismatch(format!(
            "{} output derivatives for {p} parameters",
            d_out.len()
        )));
    }
    output(out, (n, c, k), String::new)?;
    for (q, dq) in d_out.iter().enumerate() {
        output(dq, (n, c, k), || {
            format!(" of the derivative in parameter {q}")
        })?;
    }
    Ok(k)
}

/// Dynamic copies of fixed-size linearizations (exact).
pub(crate) fn dynamic<const N: usize, const C: usize>(
    d: &[crate::Linearization<N, C>],
) -> Vec<DynLinearization> {
    d.iter().map(DynLinearization::from).collect()
}

/// Dynamic copies of fixed-size output linearizations (exact).
pub(crate) fn dynamic_outputs<const N: usize, const C: usize, const K: usize>(
    d: &[crate::OutputLinearization<N, C, K>],
) -> Vec<DynOutputLinearization> {
    d.iter().map(DynOutputLinearization::from).collect()
}
