//! Studies of any model ([`DynModel`](crate::dynamic::DynModel)): what the command line, the
//! report and the Python package compute, as typed results they only format. A
//! [`Setup`] fixes a model's parameters and operating point; [`modes`], [`response`] and the
//! other functions of this module analyse it. The thesis's helmet cases are one layer above
//! (`thesis::study`), which builds a setup from a case.

mod error;
mod modes;
mod response;
mod setup;
mod time;

pub use error::StudyError;
pub use modes::{modes, ModesReport};
pub use response::{peak, response, Peak, ResponseReport, ResponseRequest};
pub use setup::{OperatingPoint, Setup, EQUILIBRIUM_RESIDUAL};
pub use time::{time_history, Start, TimeHistory};
