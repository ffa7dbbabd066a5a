//! Exact parameter sensitivities of the linear analyses, built on the derivatives of the
//! linearization that `lagrangian!` generates for every model
//! ([`crate::runtime::LinearSensitivity`]): natural frequencies ([`frequencies`]), damped
//! modes and damping ratios ([`damping`]), the frequency response and the transmissibility
//! ([`frf`]), the static
//! equilibrium ([`statics`]) and relative sensitivities for reporting ([`elasticity`]).
//! Every derivative is a partial derivative at a fixed operating point `q0`, in the
//! parameters' declaration order.

pub mod damping;
pub mod elasticity;
pub mod error;
pub mod frequencies;
pub mod frf;
pub mod statics;

pub use damping::{damped_sensitivity, DampedSensitivity};
pub use elasticity::{elasticities, parameter_values};
pub use error::SensitivityError;
pub use frequencies::{
    frequency_sensitivity, natural_frequency_sensitivities, FrequencySensitivity,
    REPEATED_EIGENVALUE_GAP,
};
pub use frf::{response_sensitivity, transmissibility_sensitivity, ResponseSensitivity};
pub use statics::equilibrium_sensitivity;
