//! The undamped and damped modes of a setup.

use super::{Setup, StudyError};
use crate::analysis::modal::{damped_modes_dyn, damping_matrix_dyn, DampedMode, Damping};
use crate::analysis::stability::{stability_dyn, Stability};

/// A setup's stability, undamped modes and damped modes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModesReport {
    /// The undamped modes, with the unstable ones named.
    pub stability: Stability,
    /// The damped modes under `damping` (empty when the operating point is unstable).
    pub damped: Vec<DampedMode>,
    /// The damping they were computed with.
    pub damping: Damping,
}

/// The modes of `setup` with `damping` (the model's C0, Rayleigh or modal). An unstable
/// operating point is not an error here: the report names its unstable modes and has no
/// damped modes.
pub fn modes(setup: &Setup, damping: Damping) -> Result<ModesReport, StudyError> {
    let lin = &setup.linearization;
    let names = setup.coordinate_names();
    let stability = stability_dyn(&lin.m0, &lin.k0, &names)?;
    let damped = if stability.is_stable() {
        let c = damping_matrix_dyn(&lin.m0, &lin.c0, &lin.k0, damping)?;
        damped_modes_dyn(&lin.m0, &c, &lin.k0)?
    } else {
        Vec::new()
    };
    Ok(ModesReport {
        stability,
        damped,
        damping,
    })
}
