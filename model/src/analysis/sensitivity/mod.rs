//! Exact parameter sensitivities of the linear analyses, built on the derivatives of the
//! linearization that `lagrangian!` generates for every model
//! ([`crate::runtime::LinearSensitivity`]): natural frequencies ([`frequencies`]), damped
//! modes and damping ratios ([`damping`]), the frequency response and the transmissibility
//! ([`frf`]), the static
//! equilibrium ([`statics`]), relative sensitivities for reporting ([`elasticity`]), the
//! modal damping matrix's derivatives ([`modal_damping`]), a transmissibility peak's
//! sensitivities by the envelope theorem ([`peak`]), and total derivatives at a static
//! equilibrium that moves with the parameters ([`total`]).
//! Every derivative of the first five is a partial derivative at a fixed operating point
//! `q0`, in the parameters' declaration order; [`total`] turns them into total ones.
//!
//! Each analysis is one implementation on nalgebra's dynamic matrices, for a model whose
//! sizes are known only at run time: a core named `*_dyn` taking a
//! [`crate::dynamic::DynLinearization`] and its derivatives, one per parameter (and
//! [`crate::dynamic::DynOutputLinearization`]s where outputs enter), which checks their sizes
//! and returns an error, not a panic, when they do not agree. The fixed-size functions of
//! generated models keep their names and parameters and call the core on exact copies of
//! their matrices; every result type is dynamic (`n x p` derivative matrices, `n`
//! coordinates, `p` parameters). The cores form their products with
//! [`crate::analysis::dense::product`] and [`crate::analysis::dense::dot`], in the order the
//! fixed-size arithmetic formed them, so a generated model gives the same bits through either
//! path.

pub mod damping;
pub mod elasticity;
pub mod error;
#[cfg(test)]
mod fixtures;
pub mod frequencies;
pub mod frf;
pub mod modal_damping;
pub mod peak;
mod sizes;
pub mod statics;
pub mod total;

pub use damping::{damped_sensitivity, damped_sensitivity_dyn, DampedSensitivity};
pub use elasticity::{elasticities, elasticities_dyn, parameter_values};
pub use error::SensitivityError;
pub use frequencies::{
    frequency_sensitivity, frequency_sensitivity_dyn, natural_frequency_sensitivities,
    FrequencySensitivity, REPEATED_EIGENVALUE_GAP,
};
pub use frf::{
    response_sensitivity, response_sensitivity_dyn, response_sensitivity_with,
    response_sensitivity_with_dyn, transmissibility_sensitivity, transmissibility_sensitivity_dyn,
    ResponseSensitivity, TransmissibilitySensitivity,
};
pub use modal_damping::{damping_sensitivity, damping_sensitivity_dyn};
pub use peak::{
    transmissibility_peak_sensitivity, transmissibility_peak_sensitivity_dyn, PeakChoice,
    PeakSensitivity, PEAK_FREQUENCY_STEP,
};
pub use statics::{equilibrium_sensitivity, equilibrium_sensitivity_dyn};
pub use total::{
    total_sensitivity, total_sensitivity_dyn, LinearizeAt, TotalSensitivity, COORDINATE_STEP,
};
