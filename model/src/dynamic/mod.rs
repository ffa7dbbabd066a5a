//! Models whose sizes are known only at run time: the object-safe [`DynModel`] interface, the
//! one wrapper type that brings a generated model to it ([`Generated`]), and the data the
//! dynamic-size analyses take and return ([`DynLinearization`], [`DynOutputLinearization`],
//! [`DynOutputs`], [`DynBase`]), beside the fixed-size types generated models return.

mod base;
mod generated;
mod linearization;
mod model;

pub use base::DynBase;
pub use generated::{Generated, GeneratedWithoutSensitivities};
pub use linearization::{DynLinearization, DynOutputLinearization, DynOutputs};
pub use model::{check_batch, check_len, DynModel, Equations};
